import { EPSILON } from './epsilon';
import { wrapAngle, wrapDelta } from './angle';
import { HANDLE_TYPES, derivedHandleInto, handleTypeOf, isDerivedHandle, tcbTangentsInto, type HandleType } from './key-handles';
import type { ReadonlyVec, Vec } from './types';
import { assertFinite, assertInteger, assertVector } from './validate';

/**
 * Keyframing ("what's the inbetween motion?"): a 60 s animation at 30 frames per second is 1800 frames;
 * with 6 key frames the system generates the other 1794. A track is a list of keys in time order, each
 * with a frame (a whole number: key times snap to frames), a value (a number or a vector) and the
 * interpolation out of it, which decides the inbetween frames up to the next key:
 *
 *   'step'         hold the key's value until the next key
 *   'linear'       Q(t) = (1 − t)p₀ + t p₁ (the slide's linear interpolation)
 *   'catmull-rom'  a cubic Hermite segment whose tangents follow the lecture's rule: the tangent at key i
 *                  is half the vector from key i−1 to key i+1, in (frame, value), so the slope is
 *                  (pᵢ₊₁ − pᵢ₋₁)/(tᵢ₊₁ − tᵢ₋₁); at the first and last key the neighbour is duplicated
 *                  (slope (p₁ − p₀)/(2Δt)), as `catmullRom(…, { ends: 'duplicate' })`
 *   'tcb'          Kochanek–Bartels: the Catmull-Rom tangents shaped by tension, continuity and bias (all
 *                  in [−1, 1]; (0, 0, 0) is Catmull-Rom), with the usual adjustment for uneven key spacing
 *   'hermite'      the key's own out tangent and the next key's in tangent (slopes, value per frame; a
 *                  missing tangent is the Catmull-Rom one)
 *   'bezier'       time–value handles (offsets from their key, in frames and value units): the segment is
 *                  a cubic Bezier curve in the (frame, value) plane, solved for the parameter at each
 *                  frame so that it stays a function of time; the handles' frame offsets are clamped into
 *                  the segment (direction kept), which keeps time from running backwards; a key's
 *                  `handleType` (src/core/key-handles.ts: Free, Aligned, Vector, Auto, Auto Clamped) says
 *                  whether its handles are its own (Free, Aligned) or derived from the neighbours
 *
 * Before the first key the first value holds, after the last key the last. A track with a `period`
 * (360 for degrees, 2π for radians) holds angles: consecutive keys are joined the short way round and the
 * result is wrapped into (−period/2, period/2] (its keys must lie there).
 */
export type Interpolation = 'step' | 'linear' | 'catmull-rom' | 'tcb' | 'hermite' | 'bezier';

/** Every interpolation, in the order a menu lists them. */
export const INTERPOLATIONS: readonly Interpolation[] = ['step', 'linear', 'catmull-rom', 'tcb', 'hermite', 'bezier'];

/** A key's value: a number (S.x, α) or a vector (S). */
export type KeyValue = number | ReadonlyVec;

/** A Bezier handle: an offset from its key, in frames (≥ 0 out of a key, ≤ 0 into it) and value units. */
export interface BezierHandle<V extends KeyValue = KeyValue> {
  readonly frames: number;
  readonly value: V;
}

export interface Keyframe<V extends KeyValue = KeyValue> {
  /** A whole frame number ≥ 0. */
  readonly frame: number;
  readonly value: V;
  /** How the inbetween frames up to the next key are generated. */
  readonly interpolation: Interpolation;
  /** Hermite: slope arriving at this key (value per frame). */
  readonly tangentIn?: V;
  /** Hermite: slope leaving this key (value per frame). */
  readonly tangentOut?: V;
  /** Bezier: the handle before the key (frames ≤ 0). */
  readonly handleIn?: BezierHandle<V>;
  /** Bezier: the handle after the key (frames ≥ 0). */
  readonly handleOut?: BezierHandle<V>;
  /** Bezier: how the handles are made (default: Free when the key has handles, else Auto). */
  readonly handleType?: HandleType;
  /** Kochanek–Bartels parameters of this key, each in [−1, 1] (default 0). */
  readonly tension?: number;
  readonly continuity?: number;
  readonly bias?: number;
}

export interface Track<V extends KeyValue = KeyValue> {
  /** In strictly increasing frame order (two keys on one frame are refused). */
  readonly keys: readonly Keyframe<V>[];
  /** Angles: the period (360 or 2π); absent for ordinary values. */
  readonly period?: number;
}

// ---- Frames ----------------------------------------------------------------------------------------

/** Frames of an animation `seconds` long at `fps` frames per second (60 s at 30 fps → 1800). */
export function frameCount(seconds: number, fps: number): number {
  assertFinite('seconds', seconds);
  assertFinite('fps', fps);
  if (seconds < 0) throw new RangeError(`seconds must be ≥ 0, got ${seconds}`);
  if (fps <= 0) throw new RangeError(`fps must be > 0, got ${fps}`);
  return Math.round(seconds * fps);
}

/** Frames the keyframe system generates: all but the key frames (1800 frames, 6 keys → 1794). */
export function inbetweenCount(frames: number, keys: number): number {
  assertInteger('frames', frames, 0);
  assertInteger('keys', keys, 0, frames);
  return frames - keys;
}

/** The time of frame k (seconds): k / fps. */
export function frameTime(frame: number, fps: number): number {
  assertFinite('frame', frame);
  assertFinite('fps', fps);
  if (fps <= 0) throw new RangeError(`fps must be > 0, got ${fps}`);
  return frame / fps;
}

/** The frame a time snaps to (the nearest one). */
export function snapToFrame(time: number, fps: number): number {
  assertFinite('time', time);
  assertFinite('fps', fps);
  if (fps <= 0) throw new RangeError(`fps must be > 0, got ${fps}`);
  return Math.round(time * fps);
}

/** The distinct key frames of several tracks, ascending (what a timeline marks and counts as keys). */
export function keyFrames(tracks: readonly Track[]): number[] {
  const set = new Set<number>();
  tracks.forEach((t, i) => {
    checkTrack(t, `tracks[${i}]`);
    for (const k of t.keys) set.add(k.frame);
  });
  return [...set].sort((a, b) => a - b);
}

// ---- Validation ------------------------------------------------------------------------------------

function dimOf(v: KeyValue): number {
  return typeof v === 'number' ? 0 : v.length;
}

function checkValue(name: string, v: unknown, dim: number): void {
  if (dim === 0) assertFinite(name, v);
  else assertVector(name, v, dim);
}

function checkUnit(name: string, x: unknown): void {
  if (x === undefined) return;
  assertFinite(name, x);
  if (x < -1 || x > 1) throw new RangeError(`${name} must be in [−1, 1], got ${x}`);
}

/**
 * Throws a RangeError naming the offending key unless the track is well formed: keys in strictly
 * increasing whole frames (two keys on one frame are refused), values of one kind, known interpolations,
 * tangents and handles of the value's kind, TCB in [−1, 1], angles inside (−period/2, period/2].
 * Returns the value dimension (0 for numbers).
 */
export function checkTrack(track: Track, name = 'track'): number {
  if (track == null || typeof track !== 'object' || !Array.isArray(track.keys)) throw new RangeError(`${name} must be an object { keys: Keyframe[] }`);
  const keys = track.keys;
  if (keys.length === 0) throw new RangeError(`${name}.keys must hold at least one key`);
  const period = track.period;
  if (period !== undefined) {
    assertFinite(`${name}.period`, period);
    if (period <= 0) throw new RangeError(`${name}.period must be > 0, got ${period}`);
  }
  const first = keys[0];
  if (first == null || typeof first !== 'object') throw new RangeError(`${name}.keys[0] must be a key { frame, value, interpolation }`);
  const v0 = first.value;
  if (typeof v0 !== 'number') assertVector(`${name}.keys[0].value`, v0);
  const dim = typeof v0 === 'number' ? 0 : dimOf(v0);
  if (period !== undefined && dim !== 0) throw new RangeError(`${name}.period applies to number tracks only (angles), not vectors`);
  for (let i = 0; i < keys.length; i++) {
    const k = keys[i];
    const kn = `${name}.keys[${i}]`;
    if (k == null || typeof k !== 'object') throw new RangeError(`${kn} must be a key { frame, value, interpolation }`);
    assertInteger(`${kn}.frame`, k.frame, 0);
    if (i > 0) {
      const prev = keys[i - 1].frame;
      if (k.frame === prev) throw new RangeError(`${kn}.frame: two keys on frame ${prev} (keys ${i - 1} and ${i}); a frame holds one key`);
      if (k.frame < prev) throw new RangeError(`${kn}.frame must come after key ${i - 1} (frame ${prev}), got ${k.frame}: keys are in time order`);
    }
    checkValue(`${kn}.value`, k.value, dim);
    if (!INTERPOLATIONS.includes(k.interpolation)) throw new RangeError(`${kn}.interpolation must be one of ${INTERPOLATIONS.join(', ')}, got ${String(k.interpolation)}`);
    if (period !== undefined) {
      const v = k.value as number;
      if (!(v > -period / 2 && v <= period / 2)) throw new RangeError(`${kn}.value must be an angle in (−${period / 2}, ${period / 2}], got ${v}`);
    }
    if (k.tangentIn !== undefined) checkValue(`${kn}.tangentIn`, k.tangentIn, dim);
    if (k.tangentOut !== undefined) checkValue(`${kn}.tangentOut`, k.tangentOut, dim);
    for (const side of ['handleIn', 'handleOut'] as const) {
      const h = k[side];
      if (h === undefined) continue;
      if (h == null || typeof h !== 'object') throw new RangeError(`${kn}.${side} must be { frames, value }`);
      assertFinite(`${kn}.${side}.frames`, h.frames);
      checkValue(`${kn}.${side}.value`, h.value, dim);
    }
    if (k.handleType !== undefined && !HANDLE_TYPES.includes(k.handleType)) throw new RangeError(`${kn}.handleType must be one of ${HANDLE_TYPES.join(', ')}, got ${String(k.handleType)}`);
    checkUnit(`${kn}.tension`, k.tension);
    checkUnit(`${kn}.continuity`, k.continuity);
    checkUnit(`${kn}.bias`, k.bias);
  }
  return dim;
}

// ---- Evaluation ------------------------------------------------------------------------------------

/** The key values around the segment being evaluated, unwrapped for angles: p[i−1], p[i], p[i+1], p[i+2]. */
const U = new Float64Array(4);

function comp(v: KeyValue, c: number): number {
  return typeof v === 'number' ? v : v[c];
}


/** Fills U with the values of keys i−1 … i+2 (component c), each joined to the one before the short way. */
function loadValues(keys: readonly Keyframe[], i: number, c: number, period: number | undefined): void {
  const n = keys.length;
  const p = (k: number) => comp(keys[k].value, c);
  U[1] = p(i);
  if (period === undefined) {
    U[0] = i > 0 ? p(i - 1) : NaN;
    U[2] = i + 1 < n ? p(i + 1) : NaN;
    U[3] = i + 2 < n ? p(i + 2) : NaN;
    return;
  }
  U[0] = i > 0 ? U[1] - wrapDelta(p(i) - p(i - 1), period) : NaN;
  U[2] = i + 1 < n ? U[1] + wrapDelta(p(i + 1) - p(i), period) : NaN;
  U[3] = i + 2 < n ? U[2] + wrapDelta(p(i + 2) - p(i + 1), period) : NaN;
}

/**
 * Kochanek–Bartels slopes (value per frame) at key k, whose neighbours' values are a (k−1), b (k), c (k+1)
 * (NaN where there is none), for (T, C, B); 'out' leaves the key, 'in' arrives. At an end the missing
 * neighbour duplicates the key (difference 0, same spacing), as Catmull-Rom's 'duplicate' ends.
 */
function tcbSlope(keys: readonly Keyframe[], k: number, a: number, b: number, c: number, side: 'in' | 'out', T: number, C: number, B: number): number {
  const n = keys.length;
  if (n < 2) return 0;
  const dtPrev = k > 0 ? keys[k].frame - keys[k - 1].frame : keys[1].frame - keys[0].frame;
  const dtNext = k + 1 < n ? keys[k + 1].frame - keys[k].frame : keys[k].frame - keys[k - 1].frame;
  const dPrev = k > 0 ? b - a : 0;
  const dNext = k + 1 < n ? c - b : 0;
  // Kochanek & Bartels (1984), src/core/key-handles.ts: the outgoing tangent weighs the previous chord by
  // (1 + C), the incoming one by (1 − C), so C = −1 gives each segment its own chord at both ends ("box
  // corners"). (The weights had C's signs swapped, unseen while every test used C = 0: issue 27.)
  tcbTangentsInto(TCB, T, C, B, dPrev, dNext);
  // The tangent in uniform parameter units, rescaled for uneven spacing and divided by the segment's
  // frames: 2·TD/(Δt₋ + Δt₊) on either side.
  return (2 * (side === 'out' ? TCB[1] : TCB[0])) / (dtPrev + dtNext);
}

const TCB = new Float64Array(6);

function crSlope(keys: readonly Keyframe[], k: number, a: number, b: number, c: number): number {
  return tcbSlope(keys, k, a, b, c, 'out', 0, 0, 0);
}

/** The slope with which the segment from key i leaves it (mode of key i), component c. */
function slopeOut(keys: readonly Keyframe[], i: number, c: number): number {
  const k = keys[i];
  switch (k.interpolation) {
    case 'tcb':
      return tcbSlope(keys, i, U[0], U[1], U[2], 'out', k.tension ?? 0, k.continuity ?? 0, k.bias ?? 0);
    case 'hermite':
      return k.tangentOut !== undefined ? comp(k.tangentOut, c) : crSlope(keys, i, U[0], U[1], U[2]);
    default:
      return crSlope(keys, i, U[0], U[1], U[2]);
  }
}

/** The slope with which the segment from key i arrives at key i+1, component c. */
function slopeIn(keys: readonly Keyframe[], i: number, c: number): number {
  const mode = keys[i].interpolation;
  const k = keys[i + 1];
  if (mode === 'tcb') return tcbSlope(keys, i + 1, U[1], U[2], U[3], 'in', k.tension ?? 0, k.continuity ?? 0, k.bias ?? 0);
  if (mode === 'hermite' && k.tangentIn !== undefined) return comp(k.tangentIn, c);
  return crSlope(keys, i + 1, U[1], U[2], U[3]);
}

/** Cubic Bezier coordinate at s of (0, x1, x2, x3). */
function bez(x1: number, x2: number, x3: number, s: number): number {
  const r = 1 - s;
  return 3 * r * r * s * x1 + 3 * r * s * s * x2 + s * s * s * x3;
}

function bezDerivative(x1: number, x2: number, x3: number, s: number): number {
  const r = 1 - s;
  return 3 * (r * r * x1 + 2 * r * s * (x2 - x1) + s * s * (x3 - x2));
}

/**
 * The parameter s ∈ [0, 1] at which a non-decreasing Bezier time curve (0, x1, x2, x3) reaches x:
 * Newton steps kept inside a shrinking bracket (bisection when a step leaves it or the slope vanishes).
 */
function solveBezierTime(x1: number, x2: number, x3: number, x: number): number {
  if (x <= 0) return 0;
  if (x >= x3) return 1;
  let lo = 0;
  let hi = 1;
  let s = x / x3;
  // Converge in s, not only in time: where a handle is vertical the value changes fast with s.
  for (let iter = 0; iter < 100; iter++) {
    const f = bez(x1, x2, x3, s) - x;
    if (f === 0 || hi - lo < 1e-13) return s;
    if (f > 0) hi = s;
    else lo = s;
    const d = bezDerivative(x1, x2, x3, s);
    let next = d > 0 ? s - f / d : NaN;
    if (!(next > lo && next < hi)) next = (lo + hi) / 2;
    s = next;
  }
  return s;
}

/** The handle's frame offset clamped into [0, span] (sign +1, out) or [−span, 0] (sign −1, in); value scaled alike. */
function clampHandle(frames: number, value: number, span: number, sign: 1 | -1, outPair: Float64Array): void {
  const f = sign * frames;
  if (f > span) {
    outPair[0] = sign * span;
    outPair[1] = (value * span) / f;
  } else if (f < 0) {
    outPair[0] = 0;
    outPair[1] = value;
  } else {
    outPair[0] = frames;
    outPair[1] = value;
  }
}

const H_OUT = new Float64Array(2);
const H_IN = new Float64Array(2);

/** The Bezier handles of segment i (component c), clamped, into H_OUT and H_IN (defaults: thirds along the Catmull-Rom slopes). */
function segmentHandles(keys: readonly Keyframe[], i: number, c: number, span: number): void {
  const a = keys[i];
  const b = keys[i + 1];
  const ta = handleTypeOf(a);
  const tb = handleTypeOf(b);
  if (a.handleOut && !isDerivedHandle(ta)) clampHandle(a.handleOut.frames, comp(a.handleOut.value, c), span, 1, H_OUT);
  else derivedHandleInto(H_OUT, ta, 'out', U[0], U[1], U[2], i > 0 ? a.frame - keys[i - 1].frame : span, span);
  if (b.handleIn && !isDerivedHandle(tb)) clampHandle(b.handleIn.frames, comp(b.handleIn.value, c), span, -1, H_IN);
  else derivedHandleInto(H_IN, tb, 'in', U[1], U[2], U[3], span, i + 2 < keys.length ? keys[i + 2].frame - b.frame : span);
}

/** Component c of segment i at frame f (t_i ≤ f ≤ t_{i+1}), angles not yet wrapped. */
function segmentValue(keys: readonly Keyframe[], i: number, c: number, f: number, period: number | undefined): number {
  loadValues(keys, i, c, period);
  const k = keys[i];
  const t0 = k.frame;
  const span = keys[i + 1].frame - t0;
  const p0 = U[1];
  const p1 = U[2];
  const mode = k.interpolation;
  if (mode === 'step') return f >= keys[i + 1].frame ? p1 : p0;
  const u = (f - t0) / span;
  if (mode === 'linear') return (1 - u) * p0 + u * p1;
  if (mode === 'bezier') {
    segmentHandles(keys, i, c, span);
    const s = solveBezierTime(H_OUT[0], span + H_IN[0], span, f - t0);
    const r = 1 - s;
    return r * r * r * p0 + 3 * r * r * s * (p0 + H_OUT[1]) + 3 * r * s * s * (p1 + H_IN[1]) + s * s * s * p1;
  }
  // Cubic Hermite with slopes scaled to the segment: p(u) = h₀p₀ + h₁p₁ + h₂·m₀Δt + h₃·m₁Δt.
  const m0 = slopeOut(keys, i, c) * span;
  const m1 = slopeIn(keys, i, c) * span;
  const u2 = u * u;
  const u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * p0 + (-2 * u3 + 3 * u2) * p1 + (u3 - 2 * u2 + u) * m0 + (u3 - u2) * m1;
}

/** The index of the last key at or before frame f (−1 before the first key). Binary search. */
function segmentIndex(keys: readonly Keyframe[], f: number): number {
  let lo = 0;
  let hi = keys.length - 1;
  if (f < keys[0].frame) return -1;
  if (f >= keys[hi].frame) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (keys[mid].frame <= f) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** Component c at frame f, without validation (the callers validate once). */
function componentAt(track: Track, c: number, f: number): number {
  const keys = track.keys;
  const i = segmentIndex(keys, f);
  if (i < 0) return comp(keys[0].value, c);
  const k = keys[i];
  // On a key (and after the last): the key's own value, exactly.
  if (f === k.frame || i === keys.length - 1) return comp(k.value, c);
  const v = segmentValue(keys, i, c, f, track.period);
  return track.period === undefined ? v : wrapAngle(v, track.period);
}

/**
 * The track's value at a frame (any real number: playback between frames, a scrubbed position). Numbers
 * for number tracks; vectors written into `out` (allocated only when omitted) for vector tracks.
 */
export function sampleTrack(track: Track<number>, frame: number): number;
export function sampleTrack(track: Track<ReadonlyVec>, frame: number, out?: Vec): Vec;
export function sampleTrack(track: Track, frame: number, out?: Vec): number | Vec {
  const dim = checkTrack(track);
  assertFinite('frame', frame);
  if (dim === 0) return componentAt(track, 0, frame);
  const o = out ?? new Array<number>(dim).fill(0);
  if (o.length !== dim) throw new RangeError(`out must have ${dim} components, got ${o.length}`);
  // Components first into locals: out may alias a key's value array.
  for (let c = 0; c < dim; c++) SCRATCH[c] = componentAt(track, c, frame);
  for (let c = 0; c < dim; c++) o[c] = SCRATCH[c];
  return o;
}

const SCRATCH = new Float64Array(16);

type Buffer = Float32Array | Float64Array | number[];

/**
 * Every frame at once, without allocating: `frames` is a count (frames 0 … frames−1) or a list of frame
 * numbers. Writes max(1, dimension) numbers per frame, interleaved; returns out.
 */
export function sampleTrackInto<T extends Buffer>(out: T, track: Track, frames: number | ArrayLike<number>): T {
  const dim = checkTrack(track);
  const width = Math.max(dim, 1);
  const count = typeof frames === 'number' ? frames : frames.length;
  if (typeof frames === 'number') assertInteger('frames', frames, 0);
  else for (let j = 0; j < count; j++) assertFinite(`frames[${j}]`, frames[j]);
  if (out == null || typeof out.length !== 'number' || out.length < count * width) {
    throw new RangeError(`out must have room for ${count * width} numbers (${count} frames × ${width}), got ${out == null ? 'nothing' : `length ${out.length}`}`);
  }
  for (let j = 0; j < count; j++) {
    const f = typeof frames === 'number' ? j : frames[j];
    for (let c = 0; c < width; c++) out[j * width + c] = componentAt(track, c, f);
  }
  return out;
}

/**
 * The curve of component c of a track between two frames, as a polyline for a graph editor: interleaved
 * (frame, value) pairs into out, with every key included and step jumps exact (two points on the jump's
 * frame). At most maxPoints points (maxPoints ≥ 4·(keys + 2)); returns the number written.
 */
export function trackPolylineInto(out: Float32Array | Float64Array, track: Track, component: number, from: number, to: number, maxPoints: number): number {
  const dim = checkTrack(track);
  assertInteger('component', component, 0, Math.max(dim - 1, 0));
  assertFinite('from', from);
  assertFinite('to', to);
  if (!(to > from)) throw new RangeError(`to must be greater than from, got ${from} … ${to}`);
  const keys = track.keys;
  assertInteger('maxPoints', maxPoints, 4 * (keys.length + 2));
  if (out.length < 2 * maxPoints) throw new RangeError(`out must have room for ${2 * maxPoints} numbers, got length ${out.length}`);
  const budget = maxPoints - 2 * (keys.length + 2);
  const h = (to - from) / budget;
  let n = 0;
  const push = (f: number, v: number) => {
    out[2 * n] = f;
    out[2 * n + 1] = v;
    n++;
  };
  const c = component;
  const first = keys[0].frame;
  const last = keys[keys.length - 1].frame;
  if (from < first) {
    push(from, comp(keys[0].value, c));
  }
  for (let i = 0; i + 1 < keys.length; i++) {
    const a = Math.max(keys[i].frame, from);
    const b = Math.min(keys[i + 1].frame, to);
    if (b <= a) continue;
    if (keys[i].interpolation === 'step') {
      push(a, comp(keys[i].value, c));
      push(b, comp(keys[i].value, c));
      continue;
    }
    const m = Math.max(1, Math.ceil((b - a) / h));
    for (let j = 0; j <= m; j++) {
      const f = j === m ? b : a + ((b - a) * j) / m;
      push(f, f === keys[i].frame ? comp(keys[i].value, c) : f === keys[i + 1].frame ? comp(keys[i + 1].value, c) : wrapMaybe(segmentValue(keys, i, c, f, track.period), track.period));
    }
  }
  if (to > last) {
    push(Math.max(last, from), comp(keys[keys.length - 1].value, c));
    push(to, comp(keys[keys.length - 1].value, c));
  } else if (n === 0) {
    push(from, componentAt(track, c, from));
    push(to, componentAt(track, c, to));
  }
  return n;
}

function wrapMaybe(v: number, period: number | undefined): number {
  return period === undefined ? v : wrapAngle(v, period);
}

/** The index of a frame among sorted key frames, or −1 when it is an inbetween frame. */
export function keyIndexAt(keyFramesSorted: readonly number[], frame: number): number {
  for (let i = 0; i < keyFramesSorted.length; i++) if (Math.abs(keyFramesSorted[i] - frame) < EPSILON) return i;
  return -1;
}

/**
 * The slopes (value per frame) a cubic segment uses at its two keys, component c: out[0] leaving key i,
 * out[1] arriving at key i + 1 — the Hermite tangents, the Catmull-Rom rule or Kochanek–Bartels, as the
 * segment's mode says (0 for step and linear, which have none). For a graph editor's tangent handles.
 */
export function segmentSlopesInto(out: Float64Array | number[], track: Track, segment: number, component = 0): Float64Array | number[] {
  const dim = checkTrack(track);
  assertInteger('segment', segment, 0, track.keys.length - 2);
  assertInteger('component', component, 0, Math.max(dim - 1, 0));
  const keys = track.keys;
  loadValues(keys, segment, component, track.period);
  const mode = keys[segment].interpolation;
  if (mode === 'step' || mode === 'linear') {
    out[0] = 0;
    out[1] = 0;
  } else if (mode === 'bezier') {
    const span = keys[segment + 1].frame - keys[segment].frame;
    segmentHandles(keys, segment, component, span);
    out[0] = H_OUT[0] > 0 ? H_OUT[1] / H_OUT[0] : H_OUT[1] === 0 ? 0 : Math.sign(H_OUT[1]) * Infinity;
    out[1] = H_IN[0] < 0 ? H_IN[1] / H_IN[0] : H_IN[1] === 0 ? 0 : -Math.sign(H_IN[1]) * Infinity;
  } else {
    out[0] = slopeOut(keys, segment, component);
    out[1] = slopeIn(keys, segment, component);
  }
  return out;
}

/**
 * A Bezier segment's handles as used (defaults filled in, frame offsets clamped into the segment), as
 * offsets from their keys: out = [outFrames, outValue, inFrames, inValue].
 */
export function bezierHandlesInto(out: Float64Array | number[], track: Track, segment: number, component = 0): Float64Array | number[] {
  const dim = checkTrack(track);
  assertInteger('segment', segment, 0, track.keys.length - 2);
  assertInteger('component', component, 0, Math.max(dim - 1, 0));
  const keys = track.keys;
  loadValues(keys, segment, component, track.period);
  segmentHandles(keys, segment, component, keys[segment + 1].frame - keys[segment].frame);
  out[0] = H_OUT[0];
  out[1] = H_OUT[1];
  out[2] = H_IN[0];
  out[3] = H_IN[1];
  return out;
}
