import { EPSILON } from './epsilon';
import type { SampleBuffer } from './types';
import { assertBuffer, assertFinite, assertInteger } from './validate';

/**
 * Banking: a roll angle φ(s) over arc length, given by a few keys, added on top of a curve frame (the
 * rotation-minimizing one, usually) as for a road, a rail track or a camera flight: every normal V⃗ᵢ is
 * turned about its own unit tangent T̂ᵢ by φ(sᵢ), right-handed (positive φ turns V⃗ towards T̂ × V⃗).
 *
 * The interpolation: a cubic Hermite through the keys whose slope at a key is that of the parabola through
 * the key and its two neighbours (Bessel's three-point slope — for evenly spaced keys exactly the
 * Catmull-Rom tangent (φₖ₊₁ − φₖ₋₁)/(sₖ₊₁ − sₖ₋₁), for uneven ones the weighting that still reproduces a
 * quadratic). Why this one: it passes through every key exactly; it is C¹, so the rate of roll (what a
 * rider feels) never jumps; it is local (moving a key changes only the four spans around it, a drag on the
 * plot does not ripple along the whole road); and it is in the lecture (Catmull-Rom). It may overshoot a
 * little between keys of unequal steps — a bank that is not monotone between two keys is harmless, while a
 * monotone (Fritsch–Carlson) fit flattens every extremum key into a corner of the rate.
 * Open curves: zero slope at the first and the last key and the end angles held beyond them, so the road
 * eases into its first bank and out of its last one. Closed curves (period = the loop's length): the keys
 * repeat with the period, every key has two neighbours, and φ(0) = φ(L) with equal slopes, so a seam
 * that closes without banking still closes with it.
 *
 * Keys are { s, angle } with s in the same unit as the samples' arc lengths and the angle in any unit
 * (the interpolation is linear in the angles; `bankFramesInto` takes radians). They must be sorted by s
 * with no two at one s (RangeError); `sortRollKeys` sorts a copy. Hot paths (`rollAnglesInto`,
 * `bankFramesInto`) allocate nothing and take interleaved xyz typed arrays like the frame functions.
 */

/** A roll key: the angle φ at arc length s. */
export interface RollKey {
  readonly s: number;
  readonly angle: number;
}

/**
 * Throws a RangeError unless the first `count` keys have finite s and angle, are sorted by s with no two
 * at one s, and — on a closed curve (period > 0) — lie in [0, period) (s = period is s = 0 again).
 */
export function checkRollKeys(keys: readonly RollKey[], period = 0, count: number = keys?.length ?? 0): void {
  if (!Array.isArray(keys)) throw new RangeError(`keys must be an array of { s, angle }, got ${keys === null ? 'null' : typeof keys}`);
  assertFinite('period', period);
  if (period < 0) throw new RangeError(`period must be ≥ 0 (0: an open curve), got ${period}`);
  assertInteger('count', count, 0, keys.length);
  for (let i = 0; i < count; i++) {
    const k = keys[i];
    if (k === null || typeof k !== 'object') throw new RangeError(`keys[${i}] must be an object { s, angle }, got ${k === null ? 'null' : typeof k}`);
    assertFinite(`keys[${i}].s`, k.s);
    assertFinite(`keys[${i}].angle`, k.angle);
    if (period > 0 && !(k.s >= 0 && k.s < period)) {
      throw new RangeError(`keys[${i}].s must be in [0, ${period}) on a closed curve (s = ${period} is s = 0 again), got ${k.s}`);
    }
    if (i > 0) {
      const prev = keys[i - 1].s;
      if (k.s === prev) throw new RangeError(`keys[${i}] is at s = ${k.s} like keys[${i - 1}]: two roll keys at one s`);
      if (k.s < prev) throw new RangeError(`keys must be sorted by s: keys[${i}].s = ${k.s} < keys[${i - 1}].s = ${prev}`);
    }
  }
}

/** The keys sorted by s (a copy), refusing two keys at one s. */
export function sortRollKeys(keys: readonly RollKey[], period = 0): RollKey[] {
  if (!Array.isArray(keys)) throw new RangeError(`keys must be an array of { s, angle }, got ${keys === null ? 'null' : typeof keys}`);
  for (let i = 0; i < keys.length; i++) {
    const k = keys[i];
    if (k === null || typeof k !== 'object') throw new RangeError(`keys[${i}] must be an object { s, angle }, got ${k === null ? 'null' : typeof k}`);
    assertFinite(`keys[${i}].s`, k.s);
    assertFinite(`keys[${i}].angle`, k.angle);
  }
  const sorted = keys.map((k) => ({ s: k.s, angle: k.angle })).sort((a, b) => a.s - b.s);
  checkRollKeys(sorted, period);
  return sorted;
}

/**
 * Scratch (module-level: the helpers take and return no doubles, which V8 boxes when a call is not
 * inlined): the period 0; the span's keys a, b, c, d (s at 1, 3, 5, 7; angle at 2, 4, 6, 8), where the
 * span runs from b to c and a, d are its neighbours; the slopes at b (9) and c (10); the loaded span's
 * index 11; the arc length asked for 12 (reduced into the span's range by rollAt); the result 13.
 */
const W = new Float64Array(14);

/**
 * Key k of the sequence into slot j (s at 1 + 2j, angle at 2 + 2j). On a closed curve k may run past the
 * ends (k < 0 or k ≥ count: the key repeated one period earlier or later); on an open one that is a
 * missing neighbour (returns false).
 */
function loadKey(keys: readonly RollKey[], count: number, k: number, j: number): boolean {
  const period = W[0];
  if (period > 0) {
    const wrapped = ((k % count) + count) % count;
    const shift = Math.floor(k / count);
    W[1 + 2 * j] = keys[wrapped].s + shift * period;
    W[2 + 2 * j] = keys[wrapped].angle;
    return true;
  }
  if (k < 0 || k >= count) return false;
  W[1 + 2 * j] = keys[k].s;
  W[2 + 2 * j] = keys[k].angle;
  return true;
}

/** Bessel's slope at the middle of three keys in slots i, i + 1, i + 2 (the slope of their parabola), into W[at]. */
function besselSlope(i: number, at: number): void {
  const s0 = W[1 + 2 * i], a0 = W[2 + 2 * i], s1 = W[3 + 2 * i], a1 = W[4 + 2 * i], s2 = W[5 + 2 * i], a2 = W[6 + 2 * i];
  const h0 = s1 - s0, h1 = s2 - s1;
  W[at] = (h1 * ((a1 - a0) / h0) + h0 * ((a2 - a1) / h1)) / (h0 + h1);
}

/** Loads the span from key k to key k + 1 with both end slopes (0 at an open curve's first and last key). */
function loadSpan(keys: readonly RollKey[], count: number, k: number): void {
  const hasA = loadKey(keys, count, k - 1, 0);
  loadKey(keys, count, k, 1);
  loadKey(keys, count, k + 1, 2);
  const hasD = loadKey(keys, count, k + 2, 3);
  if (hasA) besselSlope(0, 9);
  else W[9] = 0;
  if (hasD) besselSlope(1, 10);
  else W[10] = 0;
  W[11] = k;
}

/** The loaded span's cubic Hermite at arc length u = W[12] (s of slot 1 ≤ u ≤ s of slot 2), into W[13]. */
function evalSpan(): void {
  const u = W[12];
  const sb = W[3], ab = W[4], sc = W[5], ac = W[6];
  const h = sc - sb;
  const t = (u - sb) / h;
  const t1 = 1 - t;
  // Hermite basis: h00 = (1 + 2t)(1 − t)², h10 = t(1 − t)², h01 = t²(3 − 2t), h11 = t²(t − 1). At t = 0 it
  // is exactly the key's angle (h00 = 1, the others 0).
  W[13] = (1 + 2 * t) * t1 * t1 * ab + t * t1 * t1 * h * W[9] + t * t * (3 - 2 * t) * ac + t * t * (t - 1) * h * W[10];
}

/** Index of the span containing u = W[12] (keys[k].s ≤ u < keys[k + 1].s), walking from span `from`. */
function findSpan(keys: readonly RollKey[], count: number, from: number): number {
  const period = W[0], u = W[12];
  const last = period > 0 ? count - 1 : count - 2;
  let k = from < 0 ? 0 : from > last ? last : from;
  // On a closed curve span count − 1 runs from the last key to the first key + period.
  while (k < last && u >= keys[k + 1].s) k++;
  while (k > 0 && u < keys[k].s) k--;
  return k;
}

/**
 * φ at arc length `s` from the first `keyCount` keys (sorted, see checkRollKeys); period > 0: a closed curve
 * of that length (s taken modulo the period).
 */
export function rollAngle(keys: readonly RollKey[], s: number, period = 0, keyCount: number = keys?.length ?? 0): number {
  checkRollKeys(keys, period, keyCount);
  assertFinite('s', s);
  W[0] = period;
  W[11] = -2;
  W[12] = s;
  rollAt(keys, keyCount, 0);
  return W[13];
}

/** φ at s = W[12] into W[13], for checked keys with W[0] = period; `hint` is where the span search starts. */
function rollAt(keys: readonly RollKey[], count: number, hint: number): void {
  if (count === 0) {
    W[13] = 0;
    return;
  }
  if (count === 1) {
    W[13] = keys[0].angle;
    return;
  }
  const period = W[0];
  let u = W[12];
  if (period > 0) {
    u -= period * Math.floor(u / period);
    if (u >= period) u = 0; // rounding of a value just below a multiple of the period
    if (u < keys[0].s) u += period; // in the span from the last key to the first one of the next turn
  } else if (u <= keys[0].s) {
    W[13] = keys[0].angle;
    return;
  } else if (u >= keys[count - 1].s) {
    W[13] = keys[count - 1].angle;
    return;
  }
  W[12] = u;
  const k = u >= keys[count - 1].s ? (period > 0 ? count - 1 : count - 2) : findSpan(keys, count, hint);
  if (W[11] !== k) loadSpan(keys, count, k);
  evalSpan();
}

/**
 * φ at each of `count` arc lengths (e.g. the samples' chord lengths from chordLengthsInto) into out, from
 * the first `keyCount` keys; period > 0 for a closed curve of that length. out may alias arc. Allocates
 * nothing; walks the spans, so increasing arc lengths cost O(count + keys).
 */
export function rollAnglesInto<T extends SampleBuffer>(out: T, keys: readonly RollKey[], arc: SampleBuffer, period = 0, count?: number, keyCount: number = keys?.length ?? 0): T {
  checkRollKeys(keys, period, keyCount);
  const n = count ?? arc.length;
  assertInteger('count', n, 0);
  assertBuffer('arc', arc, n);
  assertBuffer('out', out, n);
  W[0] = period;
  W[11] = -2;
  for (let i = 0; i < n; i++) {
    W[12] = arc[i];
    if (!(W[12] - W[12] === 0)) throw new RangeError(`arc[${i}] must be a finite number, got ${arc[i]}`);
    const hint = W[11];
    rollAt(keys, keyCount, hint < 0 ? 0 : hint);
    out[i] = W[13];
  }
  return out;
}

/**
 * Banks a frame: each normal V⃗ᵢ (interleaved xyz) turned about its unit tangent T̂ᵢ by angles[i] (radians,
 * right-handed: towards T̂ × V⃗), Rodrigues' formula V⃗ cos φ + (T̂ × V⃗) sin φ + T̂ (T̂ · V⃗)(1 − cos φ), into
 * out. A rotation about T̂ keeps |V⃗| and V⃗ ⊥ T̂, so an orthonormal frame stays orthonormal; φ = 0 gives V⃗
 * exactly; a zero normal (an undefined Frenet frame) stays zero. out may alias normals. Tangents of any
 * non-zero length. Allocates nothing.
 */
export function bankFramesInto<T extends SampleBuffer>(out: T, tangents: SampleBuffer, normals: SampleBuffer, angles: SampleBuffer, count?: number): T {
  const n = count ?? Math.floor(tangents.length / 3);
  assertInteger('count', n, 0);
  assertBuffer('tangents', tangents, 3 * n);
  assertBuffer('normals', normals, 3 * n);
  assertBuffer('angles', angles, n);
  assertBuffer('out', out, 3 * n);
  for (let i = 0; i < n; i++) {
    const o = 3 * i;
    const tx0 = tangents[o], ty0 = tangents[o + 1], tz0 = tangents[o + 2];
    const len = Math.sqrt(tx0 * tx0 + ty0 * ty0 + tz0 * tz0);
    if (!(len > EPSILON)) throw new RangeError(`tangents[${i}] must be a non-zero vector, got length ${len}`);
    const phi = angles[i];
    if (!(phi - phi === 0)) throw new RangeError(`angles[${i}] must be a finite number, got ${phi}`);
    const vx = normals[o], vy = normals[o + 1], vz = normals[o + 2];
    if (phi === 0) {
      out[o] = vx; out[o + 1] = vy; out[o + 2] = vz;
      continue;
    }
    const tx = tx0 / len, ty = ty0 / len, tz = tz0 / len;
    const cos = Math.cos(phi), sin = Math.sin(phi);
    const tv = (tx * vx + ty * vy + tz * vz) * (1 - cos);
    out[o] = vx * cos + (ty * vz - tz * vy) * sin + tx * tv;
    out[o + 1] = vy * cos + (tz * vx - tx * vz) * sin + ty * tv;
    out[o + 2] = vz * cos + (tx * vy - ty * vx) * sin + tz * tv;
  }
  return out;
}
