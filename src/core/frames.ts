import { EPSILON } from './epsilon';
import type { ReadonlyVec, SampleBuffer } from './types';
import { assertBuffer, assertFinite, assertInteger, assertPoints, assertVector } from './validate';

/**
 * Curve framing (the lecture's last part): an orientation for every point of a 3D curve.
 *
 * - Frenet: T, N, B from the first three derivatives; undefined where Q' × Q'' vanishes (a straight
 *   piece, an inflection, a stationary point), and it flips at an inflection.
 * - Parallel transport, the slide's algorithm (Hanson and Ma, "Parallel Transport Approach to Curve
 *   Framing", 1995 — the slide's "Hansen et al." is this paper): rotate V⃗ᵢ by the angle between
 *   consecutive unit tangents about their common normal.
 * - Rotation-minimizing frames by the double reflection method (Wang, Jüttler, Zheng and Liu,
 *   "Computation of Rotation Minimizing Frames", ACM TOG 27(1), 2008): two reflections per step,
 *   fourth-order accurate, no trigonometry.
 * - Closed loops: the holonomy angle and that twist spread evenly over arc length, so the seam closes.
 *
 * Hot paths work on interleaved xyz typed arrays (sample i at [3i, 3i + 3)) and allocate nothing; the
 * number[][] forms are for small inputs (the step-by-step widget, tests). All 3D.
 */

/** A Frenet frame with the curvature κ and torsion τ at the same point. */
export interface FrenetFrame {
  /** Unit tangent Q'/|Q'|. */
  T: number[];
  /** Unit principal normal B × T (points towards the centre of the osculating circle). */
  N: number[];
  /** Unit binormal (Q' × Q'')/|Q' × Q''|. */
  B: number[];
  /** κ = |Q' × Q''|/|Q'|³. */
  curvature: number;
  /** τ = ((Q' × Q'') · Q''')/|Q' × Q''|². */
  torsion: number;
}

/** Whether |d1 × d2| (squared: c2) is too small for a frame — the same relative test as `torsion`. */
function degenerate(c2: number, d1sq: number, d2sq: number): boolean {
  return Math.sqrt(c2) <= EPSILON * Math.max(1, Math.sqrt(d1sq * d2sq));
}

/**
 * The Frenet frame from the first three derivatives Q', Q'', Q''' (any parametrisation), or null where
 * it is undefined: |Q' × Q''| ≤ EPSILON · max(1, |Q'||Q''|) — a straight piece, an inflection or a
 * stationary point (the test `torsion` uses). Writes into `out` when given.
 */
export function frenetFrame(d1: ReadonlyVec, d2: ReadonlyVec, d3: ReadonlyVec, out?: FrenetFrame): FrenetFrame | null {
  assertVector('d1', d1, 3);
  assertVector('d2', d2, 3);
  assertVector('d3', d3, 3);
  const bx = d1[1] * d2[2] - d1[2] * d2[1];
  const by = d1[2] * d2[0] - d1[0] * d2[2];
  const bz = d1[0] * d2[1] - d1[1] * d2[0];
  const c2 = bx * bx + by * by + bz * bz;
  const d1sq = d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2];
  const d2sq = d2[0] * d2[0] + d2[1] * d2[1] + d2[2] * d2[2];
  if (degenerate(c2, d1sq, d2sq)) return null;
  const f = out ?? { T: [0, 0, 0], N: [0, 0, 0], B: [0, 0, 0], curvature: 0, torsion: 0 };
  const speed = Math.sqrt(d1sq);
  const c = Math.sqrt(c2);
  const tx = d1[0] / speed, ty = d1[1] / speed, tz = d1[2] / speed;
  const ux = bx / c, uy = by / c, uz = bz / c;
  f.T[0] = tx; f.T[1] = ty; f.T[2] = tz;
  f.B[0] = ux; f.B[1] = uy; f.B[2] = uz;
  f.N[0] = uy * tz - uz * ty;
  f.N[1] = uz * tx - ux * tz;
  f.N[2] = ux * ty - uy * tx;
  f.curvature = c / (speed * speed * speed);
  f.torsion = (bx * d3[0] + by * d3[1] + bz * d3[2]) / c2;
  return f;
}

function sampleCount(name: string, buffer: ArrayLike<number>, count: number | undefined, min: number): number {
  const n = count ?? Math.floor(buffer.length / 3);
  assertInteger('count', n, min);
  assertBuffer(name, buffer, 3 * n);
  return n;
}

/**
 * Frenet principal normals N for `count` samples of Q', Q'', Q''' (interleaved xyz, e.g. from
 * `sampleInto(buf, n, 1…3)`), into `normals`; where the frame is undefined (see frenetFrame) N is
 * written as (0, 0, 0), never NaN. Optionally κ and τ per sample (0 where undefined, like `torsion`).
 * Returns how many samples have no frame. Allocates nothing; count defaults to d1.length / 3.
 */
export function frenetFramesInto(
  normals: SampleBuffer,
  d1: SampleBuffer,
  d2: SampleBuffer,
  d3: SampleBuffer | null = null,
  curvatureOut: SampleBuffer | null = null,
  torsionOut: SampleBuffer | null = null,
  count?: number,
): number {
  const n = sampleCount('d1', d1, count, 1);
  assertBuffer('normals', normals, 3 * n);
  assertBuffer('d2', d2, 3 * n);
  if (d3) assertBuffer('d3', d3, 3 * n);
  if (curvatureOut) assertBuffer('curvatureOut', curvatureOut, n);
  if (torsionOut) {
    if (!d3) throw new RangeError('d3 must be given when torsionOut is');
    assertBuffer('torsionOut', torsionOut, n);
  }
  let undefinedCount = 0;
  for (let i = 0; i < n; i++) {
    const o = 3 * i;
    const ax = d1[o], ay = d1[o + 1], az = d1[o + 2];
    const qx = d2[o], qy = d2[o + 1], qz = d2[o + 2];
    const bx = ay * qz - az * qy, by = az * qx - ax * qz, bz = ax * qy - ay * qx;
    const c2 = bx * bx + by * by + bz * bz;
    const d1sq = ax * ax + ay * ay + az * az;
    // The test of `degenerate`, written out: a call with double arguments would box them (allocate) per sample.
    if (Math.sqrt(c2) <= EPSILON * Math.max(1, Math.sqrt(d1sq * (qx * qx + qy * qy + qz * qz)))) {
      normals[o] = normals[o + 1] = normals[o + 2] = 0;
      if (curvatureOut) curvatureOut[i] = 0;
      if (torsionOut) torsionOut[i] = 0;
      undefinedCount++;
      continue;
    }
    // Everything is read before anything is written, so normals may alias an input.
    if (torsionOut && d3) torsionOut[i] = (bx * d3[o] + by * d3[o + 1] + bz * d3[o + 2]) / c2;
    if (curvatureOut) curvatureOut[i] = Math.sqrt(c2) / (d1sq * Math.sqrt(d1sq));
    // N = B̂ × T̂ = ((Q' × Q'') × Q') / (|Q' × Q''| |Q'|).
    const scale = 1 / Math.sqrt(c2 * d1sq);
    normals[o] = (by * az - bz * ay) * scale;
    normals[o + 1] = (bz * ax - bx * az) * scale;
    normals[o + 2] = (bx * ay - by * ax) * scale;
  }
  return undefinedCount;
}

/**
 * Scratch of the per-sample helpers below (module-level: they allocate nothing, and they take no double
 * arguments, which V8 would box when a call is not inlined): T̂ᵢ 0–2, T̂ᵢ₊₁ 3–5, the vector V⃗ being
 * rotated 6–8, B⃗ 9–11, |B⃗| 12, (13 unused), the unit rotation axis 14–16, cos 17 and sin 18 of the
 * rotation angle (after a transport step: cos θ = T̂ᵢ · T̂ᵢ₊₁ clamped, 1 where |B⃗| = 0), and a signed angle 19.
 */
const STEP = new Float64Array(20);

/** Rodrigues on STEP: V⃗ (6–8) ← R(k̂, angle) V⃗ = V⃗ cos + (k̂ × V⃗) sin + k̂ (k̂ · V⃗)(1 − cos). */
function rotateStep(): void {
  const kx = STEP[14], ky = STEP[15], kz = STEP[16], cos = STEP[17], sin = STEP[18];
  const vx = STEP[6], vy = STEP[7], vz = STEP[8];
  const kv = (kx * vx + ky * vy + kz * vz) * (1 - cos);
  STEP[6] = vx * cos + (ky * vz - kz * vy) * sin + kx * kv;
  STEP[7] = vy * cos + (kz * vx - kx * vz) * sin + ky * kv;
  STEP[8] = vz * cos + (kx * vy - ky * vx) * sin + kz * kv;
}

/** The rotation angle of rotateStep. */
function setAngle(angle: number): void {
  STEP[17] = Math.cos(angle);
  STEP[18] = Math.sin(angle);
}

/**
 * One step of the slide's algorithm on STEP, from T̂ᵢ (0–2), T̂ᵢ₊₁ (3–5) and V⃗ᵢ (6–8):
 *   B⃗ ← T̂ᵢ × T̂ᵢ₊₁; if |B⃗| = 0 then V⃗ᵢ₊₁ ← V⃗ᵢ else B̂ ← B⃗/|B⃗|, θ ← arccos(T̂ᵢ · T̂ᵢ₊₁),
 *   V⃗ᵢ₊₁ ← R(B̂, θ) V⃗ᵢ (into 6–8).
 * "|B⃗| = 0" is |B⃗| ≤ EPSILON (unit tangents: an angle below 1e-9 rad, or exactly opposite tangents);
 * the dot product is clamped to [−1, 1] so rounding cannot make arccos NaN.
 */
function transportStep(): void {
  const ax = STEP[0], ay = STEP[1], az = STEP[2], bx = STEP[3], by = STEP[4], bz = STEP[5];
  const cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
  const len = Math.sqrt(cx * cx + cy * cy + cz * cz);
  STEP[9] = cx; STEP[10] = cy; STEP[11] = cz; STEP[12] = len;
  if (len <= EPSILON) {
    STEP[17] = 1; // θ = 0
    return; // V⃗ᵢ₊₁ ← V⃗ᵢ: 6–8 stay
  }
  STEP[14] = cx / len; STEP[15] = cy / len; STEP[16] = cz / len;
  let d = ax * bx + ay * by + az * bz;
  d = d > 1 ? 1 : d < -1 ? -1 : d;
  // R(B̂, θ) needs cos θ and sin θ of θ = arccos d: they are d and √((1 − d)(1 + d)) (θ ∈ [0, π]), so no
  // acos, cos or sin per sample (they were most of a 4096-sample transport). θ itself: thetaOfStep().
  STEP[17] = d;
  STEP[18] = Math.sqrt((1 - d) * (1 + d));
  rotateStep();
}

/** The slide's θ = arccos(T̂ᵢ · T̂ᵢ₊₁) of the last transportStep (0 where |B⃗| = 0). */
function thetaOfStep(): number {
  return Math.acos(STEP[17]);
}

/**
 * The signed angle about tangent ti from normal ai to normal bi (indices of xyz triples) into STEP[19]:
 * atan2((a × b) · t̂, a · b) ∈ (−π, π], NaN when either normal is zero (an undefined frame).
 */
function angleToStep(t: SampleBuffer, ti: number, a: SampleBuffer, ai: number, b: SampleBuffer, bi: number): void {
  const ax = a[3 * ai], ay = a[3 * ai + 1], az = a[3 * ai + 2], bx = b[3 * bi], by = b[3 * bi + 1], bz = b[3 * bi + 2];
  if ((ax === 0 && ay === 0 && az === 0) || (bx === 0 && by === 0 && bz === 0)) {
    STEP[19] = NaN;
    return;
  }
  const tx = t[3 * ti], ty = t[3 * ti + 1], tz = t[3 * ti + 2];
  const cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
  // atan2 needs only a positive multiple of t̂: scale the cosine side by |t| instead of dividing.
  STEP[19] = Math.atan2(cx * tx + cy * ty + cz * tz, (ax * bx + ay * by + az * bz) * Math.sqrt(tx * tx + ty * ty + tz * tz));
}

/** Writes tangent i of a flat array, normalised, to STEP[at…at + 2]; a zero tangent throws. */
function unitTangentToStep(tangents: SampleBuffer, i: number, at: number): void {
  const o = 3 * i;
  const x = tangents[o], y = tangents[o + 1], z = tangents[o + 2];
  const len = Math.sqrt(x * x + y * y + z * z);
  if (!(len > EPSILON)) zeroTangent('tangents', i, len);
  STEP[at] = x / len;
  STEP[at + 1] = y / len;
  STEP[at + 2] = z / len;
}

function zeroTangent(name: string, i: number, len: number): never {
  throw new RangeError(`${name}[${i}] must be a non-zero vector, got length ${len}`);
}

/** 1/|t| for a tangent, with the error a zero tangent deserves (not for per-sample loops: it takes doubles). */
function inverseLength(name: string, i: number, x: number, y: number, z: number): number {
  const len = Math.sqrt(x * x + y * y + z * z);
  if (!(len > EPSILON)) zeroTangent(name, i, len);
  return 1 / len;
}

/**
 * V⃗₀ without its component along T̂₀ (the unit tangent in STEP[0..2]) — the slide asks for V⃗₀ ⊥ T̂₀, and a
 * caller's rounding must not make that throw — written to out[0..2], made unit if asked; throws if
 * nothing is left (V⃗₀ parallel to T̂₀, or zero).
 */
function perpendicularStart(name: string, v0: ReadonlyVec, unit: boolean, out: SampleBuffer): void {
  const tx = STEP[0], ty = STEP[1], tz = STEP[2];
  const along = v0[0] * tx + v0[1] * ty + v0[2] * tz;
  const x = v0[0] - along * tx, y = v0[1] - along * ty, z = v0[2] - along * tz;
  const len = Math.sqrt(x * x + y * y + z * z);
  const size = Math.sqrt(v0[0] * v0[0] + v0[1] * v0[1] + v0[2] * v0[2]);
  if (!(len > EPSILON * Math.max(1, size))) {
    throw new RangeError(`${name} must be a non-zero vector perpendicular to the first tangent, got (${v0[0]}, ${v0[1]}, ${v0[2]})`);
  }
  const k = unit ? 1 / len : 1;
  out[0] = x * k;
  out[1] = y * k;
  out[2] = z * k;
}

/**
 * The slide's parallel transport (Hanson and Ma 1995) on interleaved xyz arrays: `count` tangents (any
 * non-zero length; normalised to T̂ᵢ here), V⃗₀ (its component along T̂₀ dropped; its length kept, as
 * rotations keep it), normals V⃗₀ … V⃗_{count−1} written 3 per sample into out. Allocates nothing.
 * Accuracy: second order in the sample spacing (each step rotates by the chord angle of the tangents).
 */
export function parallelTransportFramesInto<T extends SampleBuffer>(out: T, tangents: SampleBuffer, v0: ReadonlyVec, count?: number): T {
  const n = sampleCount('tangents', tangents, count, 1);
  assertBuffer('out', out, 3 * n);
  assertVector('v0', v0, 3);
  unitTangentToStep(tangents, 0, 0);
  perpendicularStart('v0', v0, false, out);
  STEP[6] = out[0]; STEP[7] = out[1]; STEP[8] = out[2];
  for (let i = 1; i < n; i++) {
    unitTangentToStep(tangents, i, 3);
    transportStep();
    const o = 3 * i;
    out[o] = STEP[6];
    out[o + 1] = STEP[7];
    out[o + 2] = STEP[8];
    STEP[0] = STEP[3]; STEP[1] = STEP[4]; STEP[2] = STEP[5];
  }
  return out;
}

function flatten(name: string, list: readonly ReadonlyVec[], minCount: number): Float64Array {
  assertPoints(name, list, minCount, Number.MAX_SAFE_INTEGER, 3);
  const flat = new Float64Array(3 * list.length);
  list.forEach((p, i) => flat.set([p[0], p[1], p[2]], 3 * i));
  return flat;
}

function unflatten(flat: Float64Array): number[][] {
  const out: number[][] = [];
  for (let i = 0; i < flat.length; i += 3) out.push([flat[i], flat[i + 1], flat[i + 2]]);
  return out;
}

/**
 * The slide's algorithm: INPUT unit tangents T̂₀ … T̂_N (any non-zero length is normalised) and V⃗₀ ⊥ T̂₀;
 * OUTPUT the parallel-transported normals V⃗₀ … V⃗_N (N + 1 vectors, V⃗₀ first), V⃗ᵢ ⊥ T̂ᵢ.
 */
export function parallelTransportFrames(tangents: readonly ReadonlyVec[], v0: ReadonlyVec): number[][] {
  const t = flatten('tangents', tangents, 1);
  return unflatten(parallelTransportFramesInto(new Float64Array(t.length), t, v0));
}

/** One step i → i + 1 of the slide's algorithm, for replaying it. */
export interface TransportStep {
  /** B⃗ = T̂ᵢ × T̂ᵢ₊₁ (not normalised). */
  readonly B: number[];
  /** |B⃗| = sin θ; the slide's "|B⃗| = 0" branch is taken when it is ≤ EPSILON. */
  readonly length: number;
  /** B̂, or null in the |B⃗| = 0 branch. */
  readonly axis: number[] | null;
  /** θ = arccos(T̂ᵢ · T̂ᵢ₊₁) ∈ [0, π] (0 in the |B⃗| = 0 branch). */
  readonly theta: number;
  /** V⃗ᵢ (before) and V⃗ᵢ₊₁ = R(B̂, θ) V⃗ᵢ (after). */
  readonly before: number[];
  readonly after: number[];
}

/**
 * The slide's algorithm step by step (for the widget that replays it): the N steps from N + 1 tangents,
 * each with B⃗, |B⃗|, B̂, θ and V⃗ᵢ → V⃗ᵢ₊₁ — the same computation as parallelTransportFrames.
 */
export function parallelTransportSteps(tangents: readonly ReadonlyVec[], v0: ReadonlyVec): TransportStep[] {
  const t = flatten('tangents', tangents, 1);
  assertVector('v0', v0, 3);
  unitTangentToStep(t, 0, 0);
  const start = new Float64Array(3);
  perpendicularStart('v0', v0, false, start);
  STEP.set(start, 6);
  let v = [start[0], start[1], start[2]];
  const steps: TransportStep[] = [];
  for (let i = 1; i < tangents.length; i++) {
    unitTangentToStep(t, i, 3);
    transportStep();
    const len = STEP[12];
    const after = [STEP[6], STEP[7], STEP[8]];
    steps.push({
      B: [STEP[9], STEP[10], STEP[11]],
      length: len,
      axis: len <= EPSILON ? null : [STEP[9] / len, STEP[10] / len, STEP[11] / len],
      theta: thetaOfStep(),
      before: v,
      after,
    });
    v = after;
    STEP[0] = STEP[3]; STEP[1] = STEP[4]; STEP[2] = STEP[5];
  }
  return steps;
}

/**
 * Rotation-minimizing normals by double reflection (Wang, Jüttler, Zheng, Liu 2008) on interleaved xyz
 * arrays: `count` points xᵢ and tangents (any non-zero length), the first normal r0 (made perpendicular
 * to the first tangent and unit), normals r₀ … r_{count−1} written 3 per sample into out (unit, ⊥ tᵢ).
 * Per step: reflect rᵢ and tᵢ in the plane bisecting xᵢ xᵢ₊₁, then in the plane that takes the
 * reflected tangent to tᵢ₊₁. Global error O(h⁴). The running normal stays in float64 locals, so a
 * Float32Array out loses nothing but its own rounding. Allocates nothing; count defaults to points.length / 3.
 */
export function rotationMinimizingFramesInto<T extends SampleBuffer>(out: T, points: SampleBuffer, tangents: SampleBuffer, r0: ReadonlyVec, count?: number): T {
  const n = sampleCount('points', points, count, 1);
  assertBuffer('tangents', tangents, 3 * n);
  assertBuffer('out', out, 3 * n);
  assertVector('r0', r0, 3);
  unitTangentToStep(tangents, 0, 0);
  let tx = STEP[0], ty = STEP[1], tz = STEP[2];
  // xᵢ and tᵢ are carried in locals and sample i + 1 is read before out[i + 1] is written: out may alias an input.
  let xx = points[0], xy = points[1], xz = points[2];
  perpendicularStart('r0', r0, true, out);
  let rx = out[0], ry = out[1], rz = out[2];
  for (let i = 0; i + 1 < n; i++) {
    const p = 3 * i + 3;
    // First reflection: in the plane with normal v1 = xᵢ₊₁ − xᵢ (skipped for coincident points).
    const nx = points[p], ny = points[p + 1], nz = points[p + 2];
    const v1x = nx - xx, v1y = ny - xy, v1z = nz - xz;
    xx = nx; xy = ny; xz = nz;
    const c1 = v1x * v1x + v1y * v1y + v1z * v1z;
    let lx = rx, ly = ry, lz = rz, ux = tx, uy = ty, uz = tz;
    if (c1 !== 0) {
      const kr = (2 / c1) * (v1x * rx + v1y * ry + v1z * rz);
      const kt = (2 / c1) * (v1x * tx + v1y * ty + v1z * tz);
      lx = rx - kr * v1x; ly = ry - kr * v1y; lz = rz - kr * v1z;
      ux = tx - kt * v1x; uy = ty - kt * v1y; uz = tz - kt * v1z;
    }
    tx = tangents[p]; ty = tangents[p + 1]; tz = tangents[p + 2];
    const tl = Math.sqrt(tx * tx + ty * ty + tz * tz);
    if (!(tl > EPSILON)) zeroTangent('tangents', i + 1, tl);
    tx /= tl; ty /= tl; tz /= tl;
    // Second reflection: in the plane with normal v2 = tᵢ₊₁ − tᴸᵢ (skipped when they already agree).
    const v2x = tx - ux, v2y = ty - uy, v2z = tz - uz;
    const c2 = v2x * v2x + v2y * v2y + v2z * v2z;
    if (c2 !== 0) {
      const k = (2 / c2) * (v2x * lx + v2y * ly + v2z * lz);
      lx -= k * v2x; ly -= k * v2y; lz -= k * v2z;
    }
    rx = out[p] = lx;
    ry = out[p + 1] = ly;
    rz = out[p + 2] = lz;
  }
  return out;
}

/** Rotation-minimizing normals (double reflection) for points and tangents given as vectors; see the Into form. */
export function rotationMinimizingFrames(points: readonly ReadonlyVec[], tangents: readonly ReadonlyVec[], r0: ReadonlyVec): number[][] {
  const x = flatten('points', points, 1);
  const t = flatten('tangents', tangents, points.length);
  if (tangents.length !== points.length) throw new RangeError(`tangents must have exactly ${points.length} vectors, got ${tangents.length}`);
  return unflatten(rotationMinimizingFramesInto(new Float64Array(x.length), x, t, r0));
}

/**
 * Holonomy of a closed loop: how far the transported normal comes back rotated after one loop — the
 * signed angle about the first tangent from normals[0] to normals[count − 1] (the last sample of a
 * closed curve is its first point again). Radians in (−π, π].
 */
export function holonomyAngle(tangents: SampleBuffer, normals: SampleBuffer, count?: number): number {
  const n = sampleCount('tangents', tangents, count, 2);
  assertBuffer('normals', normals, 3 * n);
  inverseLength('tangents', 0, tangents[0], tangents[1], tangents[2]);
  angleToStep(tangents, 0, normals, 0, normals, n - 1);
  return STEP[19];
}

/**
 * Cumulative chord length sᵢ = Σ |xₖ₊₁ − xₖ| (k < i) of `count` interleaved points, into out (s₀ = 0):
 * the arc length at the samples, to O(h²). Returns the total. Allocates nothing.
 */
export function chordLengthsInto(out: SampleBuffer, points: SampleBuffer, count?: number): number {
  const n = sampleCount('points', points, count, 1);
  assertBuffer('out', out, n);
  let s = 0;
  // out[i] (i ≥ 1) is written after reading points up to 3i + 2, and out[0] last: out may alias points.
  for (let i = 1; i < n; i++) {
    const o = 3 * i;
    const dx = points[o] - points[o - 3], dy = points[o + 1] - points[o - 2], dz = points[o + 2] - points[o - 1];
    s += Math.sqrt(dx * dx + dy * dy + dz * dz);
    out[i] = s;
  }
  out[0] = 0;
  return s;
}

/**
 * Spreads a twist evenly over arc length: normal i is rotated about its tangent by −angle · sᵢ/L (sᵢ the
 * chord length up to sample i, L the total). With angle = holonomyAngle(…) of a closed loop, the last
 * normal comes back onto the first and the seam closes; the frames stay orthonormal and each step adds
 * the same twist per unit length. out may alias normals. Allocates nothing.
 */
export function distributeTwistInto<T extends SampleBuffer>(out: T, points: SampleBuffer, tangents: SampleBuffer, normals: SampleBuffer, angle: number, count?: number): T {
  const n = sampleCount('points', points, count, 1);
  assertBuffer('tangents', tangents, 3 * n);
  assertBuffer('normals', normals, 3 * n);
  assertBuffer('out', out, 3 * n);
  assertFinite('angle', angle);
  let total = 0;
  for (let i = 1; i < n; i++) {
    const o = 3 * i;
    const dx = points[o] - points[o - 3], dy = points[o + 1] - points[o - 2], dz = points[o + 2] - points[o - 1];
    total += Math.sqrt(dx * dx + dy * dy + dz * dz);
  }
  let s = 0;
  let px = points[0], py = points[1], pz = points[2];
  for (let i = 0; i < n; i++) {
    const o = 3 * i;
    // The previous point is carried in locals, so out may alias points (or normals, or tangents).
    const qx = points[o], qy = points[o + 1], qz = points[o + 2];
    const dx = qx - px, dy = qy - py, dz = qz - pz;
    s += Math.sqrt(dx * dx + dy * dy + dz * dz);
    px = qx; py = qy; pz = qz;
    const phi = total > 0 ? (-angle * s) / total : 0;
    unitTangentToStep(tangents, i, 14);
    STEP[6] = normals[o]; STEP[7] = normals[o + 1]; STEP[8] = normals[o + 2];
    setAngle(phi);
    rotateStep();
    out[o] = STEP[6]; out[o + 1] = STEP[7]; out[o + 2] = STEP[8];
  }
  return out;
}

/**
 * R(k̂, θ) v: v rotated by `angle` (radians, right-handed) about the axis (normalised here; must be
 * non-zero), Rodrigues' formula. Writes into out (may alias v) and returns it.
 */
export function rotateAboutAxis(v: ReadonlyVec, axis: ReadonlyVec, angle: number, out?: number[]): number[] {
  assertVector('v', v, 3);
  assertVector('axis', axis, 3);
  assertFinite('angle', angle);
  const inv = inverseLength('axis', 0, axis[0], axis[1], axis[2]);
  STEP[14] = axis[0] * inv; STEP[15] = axis[1] * inv; STEP[16] = axis[2] * inv;
  STEP[6] = v[0]; STEP[7] = v[1]; STEP[8] = v[2];
  setAngle(angle);
  rotateStep();
  const o = out ?? [0, 0, 0];
  o[0] = STEP[6]; o[1] = STEP[7]; o[2] = STEP[8];
  return o;
}

/**
 * The signed angle about each tangent from normal `from`ᵢ to normal `to`ᵢ (e.g. from the transported
 * normal V⃗ to the Frenet normal N), unwrapped along the samples so it is continuous where both frames
 * are (a jump of π stays a jump: a Frenet flip at an inflection). NaN where either normal is zero (an
 * undefined frame); unwrapping resumes after such a gap. Allocates nothing.
 */
export function normalAnglesInto(out: SampleBuffer, tangents: SampleBuffer, from: SampleBuffer, to: SampleBuffer, count?: number): SampleBuffer {
  const n = sampleCount('tangents', tangents, count, 1);
  assertBuffer('from', from, 3 * n);
  assertBuffer('to', to, 3 * n);
  assertBuffer('out', out, n);
  let prev = NaN;
  for (let i = 0; i < n; i++) {
    unitTangentToStep(tangents, i, 0); // only to refuse a zero tangent
    angleToStep(tangents, i, from, i, to, i);
    let a = STEP[19];
    if (a === a && prev === prev) a += TWO_PI * Math.round((prev - a) / TWO_PI);
    if (a === a) prev = a;
    out[i] = a;
  }
  return out;
}

const TWO_PI = 2 * Math.PI;

/**
 * Running trapezoid integral ∫₀^{xᵢ} f: out[i] from values fᵢ at positions xᵢ (e.g. ∫τ ds over the
 * chord lengths). out[0] = 0; out may alias values. Allocates nothing.
 */
export function cumulativeIntegralInto(out: SampleBuffer, values: SampleBuffer, x: SampleBuffer, count?: number): SampleBuffer {
  const n = count ?? values.length;
  assertInteger('count', n, 1);
  assertBuffer('values', values, n);
  assertBuffer('x', x, n);
  assertBuffer('out', out, n);
  let sum = 0;
  // The previous value and position are carried in locals: out may alias values or x.
  let prev = values[0], prevX = x[0];
  out[0] = 0;
  for (let i = 1; i < n; i++) {
    const v = values[i], xi = x[i];
    sum += 0.5 * (prev + v) * (xi - prevX);
    prev = v;
    prevX = xi;
    out[i] = sum;
  }
  return out;
}
