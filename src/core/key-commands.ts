/**
 * The edits behind a graph editor's commands on keys (handle type, easing, delete, copy, paste, cycling a
 * choice), apart from key-edit.ts (which re-exports them: `trackEdit.setHandleType` …) so that a widget can load
 * them on first use. Each returns a new track or null, as in key-edit.ts.
 */
import { wrapAngle, wrapDelta } from './angle';
import { EASE_BEZIER, isDerivedHandle, type EasePreset, type HandleType } from './key-handles';
import { keyBezierHandles, round4, sameKey, setInterpolationAt, withHandles, withKey } from './key-edit';
import type { Keyframe, Track } from './keyframes';

type NumberTrack = Track<number>;

/**
 * Key i with a new handle type, the handles recomputed at once: Vector, Auto and Auto Clamped drop the stored
 * handles (they are derived), Free keeps the handles where they are drawn, Aligned turns the in handle onto the
 * out handle's line. Handles are Bezier handles: a key that was not Bezier becomes one. Null when nothing changes.
 */
export function setHandleType(track: NumberTrack, i: number, type: HandleType): NumberTrack | null {
  const k = track.keys[i];
  if (!k) return null;
  const base: Keyframe<number> = { frame: k.frame, value: k.value, interpolation: 'bezier', ...(k.handleType ? { handleType: k.handleType } : {}), ...(k.handleIn ? { handleIn: k.handleIn } : {}), ...(k.handleOut ? { handleOut: k.handleOut } : {}) };
  let key: Keyframe<number>;
  if (isDerivedHandle(type)) key = { frame: k.frame, value: k.value, interpolation: 'bezier', handleType: type };
  else {
    const h = keyBezierHandles(withKey(track, i, base), i);
    let handleIn = h.handleIn;
    const handleOut = h.handleOut;
    if (type === 'aligned' && handleIn && handleOut && handleOut.frames > 0) {
      const len = Math.abs(handleIn.frames) > 0 ? Math.abs(handleIn.frames) : handleOut.frames;
      handleIn = { frames: round4(-len), value: round4((-len * handleOut.value) / handleOut.frames) };
    }
    key = withHandles({ frame: k.frame, value: k.value, interpolation: 'bezier', handleType: type }, handleIn, handleOut);
  }
  return sameKey(k, key) ? null : withKey(track, i, key);
}

/** The track without the keys at `indices`; null when none is removed or none would be left (a track keeps one). */
export function deleteKeys(track: NumberTrack, indices: readonly number[]): NumberTrack | null {
  const drop = new Set(indices);
  const keys = track.keys.filter((_, j) => !drop.has(j));
  return keys.length === 0 || keys.length === track.keys.length ? null : { ...track, keys };
}

/** Keys copied for a paste: each frame relative to `base` (the earliest copied frame of every channel). */
export function copyKeys(track: NumberTrack, indices: readonly number[], base: number): Keyframe<number>[] {
  return indices.filter((j) => track.keys[j]).map((j) => ({ ...track.keys[j], frame: track.keys[j].frame - base }));
}

/**
 * Copied keys pasted with their first frame on `at`: each replaces a key on its frame or goes between the keys;
 * keys past the last frame are left out. Null when none fits or the track would hold more than maxKeys.
 */
export function pasteKeys(track: NumberTrack, clip: readonly Keyframe<number>[], at: number, frames: number, maxKeys: number): NumberTrack | null {
  const byFrame = new Map<number, Keyframe<number>>();
  for (const k of track.keys) byFrame.set(k.frame, k);
  let placed = 0;
  for (const c of clip) {
    const frame = at + c.frame;
    if (!Number.isInteger(frame) || frame < 0 || frame > frames - 1) continue;
    const value = track.period ? wrapAngle(c.value, track.period) : c.value;
    byFrame.set(frame, { ...c, frame, value });
    placed++;
  }
  if (placed === 0 || byFrame.size > maxKeys) return null;
  const keys = [...byFrame.values()].sort((a, b) => a.frame - b.frame);
  return { ...track, keys };
}

/**
 * An easing preset on the segment out of key i (src/core/key-handles.ts): 'linear' is the linear
 * interpolation; the eases make the segment Bezier with CSS's control points scaled to the segment (frames,
 * value change), both keys' handles Free (the other handles stay where they were). Null without a segment.
 */
export function applyEase(track: NumberTrack, i: number, preset: EasePreset): NumberTrack | null {
  const keys = track.keys;
  if (i < 0 || i + 1 >= keys.length) return null;
  if (preset === 'linear') return setInterpolationAt(track, i, 'linear');
  const [x1, y1, x2, y2] = EASE_BEZIER[preset];
  const a = keys[i];
  const b = keys[i + 1];
  const span = b.frame - a.frame;
  const dv = track.period ? wrapDelta(b.value - a.value, track.period) : b.value - a.value;
  const ha = keyBezierHandles(track, i);
  const hb = keyBezierHandles(track, i + 1);
  const keyA = withHandles({ frame: a.frame, value: a.value, interpolation: 'bezier', handleType: 'free' }, ha.handleIn, { frames: round4(x1 * span), value: round4(y1 * dv) });
  const keyB = withHandles({ ...b, handleType: 'free' }, { frames: round4((x2 - 1) * span), value: round4((y2 - 1) * dv) }, b.interpolation === 'bezier' ? hb.handleOut : b.handleOut);
  const next = keys.slice();
  next[i] = keyA;
  next[i + 1] = keyB;
  const t = { ...track, keys: next };
  return sameKey(a, keyA) && sameKey(b, keyB) ? null : t;
}

/** The entry after (dir 1) or before (dir −1) `current` in a list, round the end. */
export function cycle<T>(list: readonly T[], current: T, dir: 1 | -1): T {
  const i = list.indexOf(current);
  return list[(((i < 0 ? 0 : i + dir) % list.length) + list.length) % list.length];
}
