/**
 * Edits of a number keyframe track (src/core/keyframes.ts), as a graph editor and a key editor make them:
 * each returns a new track (keys stay immutable, so a store sees the change by reference) or null when the
 * edit is refused or changes nothing. Values are rounded to 1e-4 (what a link keeps); an angle track's
 * values are wrapped into (−period/2, period/2].
 */
import { wrapAngle } from './angle';
import { handleTypeOf } from './key-handles';
import { bezierHandlesInto, sampleTrack, segmentSlopesInto, type BezierHandle, type Interpolation, type Keyframe, type Track } from './keyframes';

type NumberTrack = Track<number>;

/** Rounded to 1e-4 (what a link keeps), −0 as 0. */
export const round4 = (x: number) => Math.round(x * 1e4) / 1e4 + 0;

/** The track with key i replaced. */
export function withKey(track: NumberTrack, i: number, key: Keyframe<number>): NumberTrack {
  const keys = track.keys.slice();
  keys[i] = key;
  return { ...track, keys };
}

/**
 * Key i moved to (frame, value): the frame rounded and kept between its neighbours (and within 0 … frames − 1),
 * the value wrapped (angles) or clamped to [min, max], rounded. Null when that is where it already is.
 */
export function moveKey(track: NumberTrack, i: number, frame: number, value: number, frames: number, min: number, max: number): NumberTrack | null {
  const keys = track.keys;
  const lo = i > 0 ? keys[i - 1].frame + 1 : 0;
  const hi = i + 1 < keys.length ? keys[i + 1].frame - 1 : frames - 1;
  const f = Math.min(Math.max(Math.round(frame), lo), hi);
  const v = round4(track.period ? wrapAngle(value, track.period) : Math.min(Math.max(value, min), max));
  const k = keys[i];
  return k.frame === f && k.value === v ? null : withKey(track, i, { ...k, frame: f, value: v });
}

/**
 * Key i's tangent handle on one side moved to the offset (df frames, dv value): a Bezier segment keeps it as a
 * handle, any other as a slope dv / df. Time runs forwards: an out handle points right, an in handle left, by
 * at least 1 % of the segment and at most all of it. Null for a side with no segment.
 * A Bezier key's handle type decides the other handle (src/core/key-handles.ts): Free and Vector keys' handles
 * move alone (a dragged Vector key becomes Free), Aligned keys' other handle turns to stay on the line through
 * the key (keeping its length in frames), and a dragged Auto or Auto Clamped key becomes Aligned.
 */
export function moveTangent(track: NumberTrack, i: number, side: 'in' | 'out', df: number, dv: number): NumberTrack | null {
  const keys = track.keys;
  // The segment a handle shapes: out of key i, or into key i (from key i − 1).
  const seg = side === 'out' ? i : i - 1;
  if (seg < 0 || seg + 1 >= keys.length) return null;
  const span = keys[seg + 1].frame - keys[seg].frame;
  const f = side === 'out' ? Math.min(Math.max(df, span * 0.01), span) : Math.max(Math.min(df, -span * 0.01), -span);
  const k = keys[i];
  if (keys[seg].interpolation === 'bezier') {
    const type = handleTypeOf(k);
    const handle = { frames: round4(f), value: round4(dv) };
    const current = keyBezierHandles(track, i);
    const aligned = type === 'aligned' || type === 'auto' || type === 'auto-clamped';
    const other = side === 'out' ? current.handleIn : current.handleOut;
    let otherHandle = other;
    if (aligned && other) {
      const sign = side === 'out' ? -1 : 1;
      const len = Math.abs(other.frames) > 0 ? Math.abs(other.frames) : Math.abs(f);
      otherHandle = { frames: round4(sign * len), value: round4((sign * len * dv) / f) };
    }
    const next: Keyframe<number> = { ...k, handleType: aligned ? 'aligned' : 'free' };
    const handles = side === 'out' ? { handleOut: handle, handleIn: otherHandle } : { handleIn: handle, handleOut: otherHandle };
    return withKey(track, i, withHandles(next, handles.handleIn, handles.handleOut));
  }
  return withKey(track, i, side === 'out' ? { ...k, tangentOut: round4(dv / f) } : { ...k, tangentIn: round4(dv / f) });
}

/** The key with these Bezier handles (an undefined one removed). */
export function withHandles(k: Keyframe<number>, handleIn: BezierHandle<number> | undefined, handleOut: BezierHandle<number> | undefined): Keyframe<number> {
  const { handleIn: _i, handleOut: _o, ...rest } = k;
  const out: Keyframe<number> = { ...rest };
  return { ...out, ...(handleIn ? { handleIn } : {}), ...(handleOut ? { handleOut } : {}) };
}

const HANDLES = new Float64Array(4);

/**
 * Key i's Bezier handles as the curve uses them (derived ones computed, stored ones clamped into their
 * segments), rounded like a link: the in handle when there is a key before, the out handle when one after.
 */
export function keyBezierHandles(track: NumberTrack, i: number): { handleIn?: BezierHandle<number>; handleOut?: BezierHandle<number> } {
  const n = track.keys.length;
  const out: { handleIn?: BezierHandle<number>; handleOut?: BezierHandle<number> } = {};
  if (i + 1 < n) {
    bezierHandlesInto(HANDLES, track, i);
    out.handleOut = { frames: round4(HANDLES[0]), value: round4(HANDLES[1]) };
  }
  if (i > 0) {
    bezierHandlesInto(HANDLES, track, i - 1);
    out.handleIn = { frames: round4(HANDLES[2]), value: round4(HANDLES[3]) };
  }
  return out;
}

/** Whether two keys are the same (every defined field equal). */
export function sameKey(a: Keyframe<number>, b: Keyframe<number>): boolean {
  const ka = Object.keys(a).filter((x) => (a as unknown as Record<string, unknown>)[x] !== undefined);
  const kb = Object.keys(b).filter((x) => (b as unknown as Record<string, unknown>)[x] !== undefined);
  if (ka.length !== kb.length) return false;
  return ka.every((x) => JSON.stringify((a as unknown as Record<string, unknown>)[x]) === JSON.stringify((b as unknown as Record<string, unknown>)[x]));
}

/**
 * The keys at `indices` (ascending) moved together by df frames (rounded) and dv value units, from `track` (the
 * track where the drag began, so that a move never accumulates rounding): the frames stay within 0 … frames − 1
 * and no moved key reaches or passes a key that stays (the offset shrinks towards 0 until it fits); values are
 * wrapped (angles) or clamped, rounded. Null when nothing moves.
 */
export function moveKeys(track: NumberTrack, indices: readonly number[], df: number, dv: number, frames: number, min: number, max: number): NumberTrack | null {
  const keys = track.keys;
  if (indices.length === 0) return null;
  if (MOVED.length < keys.length) MOVED = new Uint8Array(2 * keys.length);
  const moved = MOVED;
  moved.fill(0, 0, keys.length);
  for (const j of indices) if (j >= 0 && j < keys.length) moved[j] = 1;
  const frameAt = (j: number, d: number) => keys[j].frame + (moved[j] ? d : 0);
  const fits = (d: number) => {
    for (let j = 0; j < keys.length; j++) {
      const f = frameAt(j, d);
      if (moved[j] && (f < 0 || f > frames - 1)) return false;
      if (j > 0 && f <= frameAt(j - 1, d)) return false;
    }
    return true;
  };
  let d = Math.round(df);
  if (!fits(d)) {
    const sign = Math.sign(d);
    let s = Math.abs(d) - 1;
    while (s > 0 && !fits(sign * s)) s--;
    d = sign * s;
  }
  let changed = false;
  const next = keys.map((k, j) => {
    if (!moved[j]) return k;
    const v = round4(track.period ? wrapAngle(k.value + dv, track.period) : Math.min(Math.max(k.value + dv, min), max));
    if (d === 0 && v === k.value) return k;
    changed = true;
    return { ...k, frame: k.frame + d, value: v };
  });
  return changed ? { ...track, keys: next } : null;
}

/** Which keys a moveKeys call moves (reused: a drag calls it on every move). */
let MOVED = new Uint8Array(64);

/** Key i with a new interpolation (as setInterpolation, by index). */
export function setInterpolationAt(track: NumberTrack, i: number, mode: Interpolation): NumberTrack | null {
  const k = track.keys[i];
  return k ? setInterpolation(track, k.frame, mode) : null;
}

/** The track without key i; null when it is the last key (a track keeps one). */
export function deleteKey(track: NumberTrack, i: number): NumberTrack | null {
  return track.keys.length <= 1 ? null : { ...track, keys: track.keys.filter((_, j) => j !== i) };
}

/**
 * A new key at `frame` on the curve as it is (the value sampled there, rounded, wrapped), with the mode of the
 * key before it (or of the first key). Null when a key is there already or the track holds `maxKeys`.
 */
export function insertKey(track: NumberTrack, frame: number, maxKeys: number): NumberTrack | null {
  const keys = track.keys;
  if (keys.some((k) => k.frame === frame) || keys.length >= maxKeys) return null;
  const value = round4(sampleTrack(track, frame));
  const before = keys.filter((k) => k.frame < frame);
  const interpolation = (before.length ? before[before.length - 1] : keys[0]).interpolation;
  const key: Keyframe<number> = { frame, value: track.period ? wrapAngle(value, track.period) : value, interpolation };
  return { ...track, keys: [...before, key, ...keys.filter((k) => k.frame > frame)] };
}

/**
 * The key at `frame` with a new interpolation; its own parameters are dropped (TCB starts from the key's
 * tension, continuity and bias, or 0), its in handle and handle type kept (they shape the segment before it;
 * a Bezier key keeps its out handle too). Null when the track has no key there or nothing changes.
 */
export function setInterpolation(track: NumberTrack, frame: number, mode: Interpolation): NumberTrack | null {
  const i = track.keys.findIndex((k) => k.frame === frame);
  if (i < 0) return null;
  const k = track.keys[i];
  const tcb = mode === 'tcb' ? { tension: k.tension ?? 0, continuity: k.continuity ?? 0, bias: k.bias ?? 0 } : {};
  const kept = { ...(k.handleType ? { handleType: k.handleType } : {}), ...(k.handleIn ? { handleIn: k.handleIn } : {}), ...(mode === 'bezier' && k.handleOut ? { handleOut: k.handleOut } : {}) };
  const key: Keyframe<number> = { frame: k.frame, value: k.value, interpolation: mode, ...kept, ...tcb };
  return sameKey(k, key) ? null : withKey(track, i, key);
}

/** A frame of an animation of `from` frames at its place in one of `to` frames (rounded, within it). */
export function rescaleFrame(frame: number, from: number, to: number): number {
  return Math.min(Math.round((frame * (to - 1)) / Math.max(from - 1, 1)), to - 1);
}

/** The track's keys at their places in an animation of `to` frames instead of `from`; null when two fall on one frame. */
export function rescaleTrack(track: NumberTrack, from: number, to: number): NumberTrack | null {
  const keys = track.keys.map((k) => ({ ...k, frame: rescaleFrame(k.frame, from, to) }));
  return keys.some((k, i) => i > 0 && k.frame === keys[i - 1].frame) ? null : { ...track, keys };
}

/** The seconds (to 0.1 s, at most maxSeconds) an animation at fps needs to hold a key on `lastFrame`, or `seconds` if it already does. */
export function secondsToHold(lastFrame: number, seconds: number, fps: number, maxSeconds: number): number {
  return lastFrame < Math.round(seconds * fps) ? seconds : Math.min(maxSeconds, Math.ceil(((lastFrame + 1) / fps) * 10) / 10);
}

/** A key as a graph editor shows it: tangent handles as offsets (frames, value) from the key, where the segment has them. */
export interface KeyHandles {
  readonly frame: number;
  readonly value: number;
  handleIn?: [number, number];
  handleOut?: [number, number];
}

const SCRATCH = new Float64Array(4);

/**
 * The keys with the handles of their Hermite and Bezier segments: a Bezier segment's handles as used; a
 * Hermite segment's slopes drawn a third of the segment long (the Bezier handles of the same cubic).
 */
export function keyHandles(track: NumberTrack): KeyHandles[] {
  const keys = track.keys;
  const out: KeyHandles[] = keys.map((k) => ({ frame: k.frame, value: k.value }));
  for (let i = 0; i + 1 < keys.length; i++) {
    const mode = keys[i].interpolation;
    if (mode === 'bezier') {
      bezierHandlesInto(SCRATCH, track, i);
      out[i].handleOut = [SCRATCH[0], SCRATCH[1]];
      out[i + 1].handleIn = [SCRATCH[2], SCRATCH[3]];
    } else if (mode === 'hermite') {
      segmentSlopesInto(SCRATCH, track, i);
      const third = (keys[i + 1].frame - keys[i].frame) / 3;
      out[i].handleOut = [third, SCRATCH[0] * third];
      out[i + 1].handleIn = [-third, -SCRATCH[1] * third];
    }
  }
  return out;
}

// The edits of a selection's commands (their own module: the keyframes widget loads them with its key panel).
export { applyEase, copyKeys, cycle, deleteKeys, pasteKeys, setHandleType } from './key-commands';
