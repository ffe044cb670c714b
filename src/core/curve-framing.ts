import { niceStep } from './format';
import type { ReadonlyVec, SampleBuffer, Vec } from './types';

/**
 * The geometry of the curve-framing widgets (frenet, parallel-transport, ribbon) beyond the frames
 * themselves (frames.ts): the sample at an arc length, a transported frame's first normal, the osculating
 * circle, normal flips, a camera riding a frame and the angle of a vector about an axis. No allocation.
 */

/** The index of the sample whose arc length (ascending `arc`, e.g. chordLengthsInto's) is nearest to d. */
export function nearestSample(arc: ArrayLike<number>, d: number, count: number = arc.length): number {
  let lo = 0, hi = count - 1;
  while (hi - lo > 1) {
    const m = (lo + hi) >> 1;
    if (arc[m] <= d) lo = m;
    else hi = m;
  }
  return d - arc[lo] <= arc[hi] - d ? lo : hi;
}

/**
 * A unit vector perpendicular to the tangent t (any length): t × ŷ, or t × x̂ where t is within
 * arccos 0.9 of vertical (so the cross product is never small). Returns out.
 */
export function perpendicularInto(out: Vec, t: ReadonlyVec): Vec {
  const tx = t[0], ty = t[1], tz = t[2];
  const vertical = Math.abs(ty) > 0.9 * Math.sqrt(tx * tx + ty * ty + tz * tz);
  const x = vertical ? 0 : -tz, y = vertical ? tz : 0, z = vertical ? -ty : tx;
  const l = Math.sqrt(x * x + y * y + z * z);
  out[0] = x / l;
  out[1] = y / l;
  out[2] = z / l;
  return out;
}

/**
 * The first normal of a transported frame: the Frenet normal where it exists (a non-zero `normal`, its first
 * three entries), else perpendicularInto(t). Returns out.
 */
export function firstNormalInto(out: Vec, normal: ReadonlyVec | null, t: ReadonlyVec): Vec {
  if (normal && (normal[0] !== 0 || normal[1] !== 0 || normal[2] !== 0)) {
    out[0] = normal[0];
    out[1] = normal[1];
    out[2] = normal[2];
    return out;
  }
  return perpendicularInto(out, t);
}

/**
 * `count` points of the osculating circle (radius rho, in the plane of the unit T and N at q, its centre
 * q + rho·N written into centre) into out (xyz interleaved), starting and ending at q. Returns out.
 */
export function osculatingCircleInto<T extends SampleBuffer>(out: T, count: number, q: ReadonlyVec, T: ReadonlyVec, N: ReadonlyVec, rho: number, centre: Vec): T {
  for (let j = 0; j < 3; j++) centre[j] = q[j] + rho * N[j];
  for (let k = 0; k < count; k++) {
    const phi = (2 * Math.PI * k) / (count - 1);
    const a = -Math.cos(phi) * rho, b = Math.sin(phi) * rho;
    for (let j = 0; j < 3; j++) out[3 * k + j] = centre[j] + a * N[j] + b * T[j];
  }
  return out;
}

/** How often a normal turns by more than 90° from the previous defined one (xyz interleaved; zero = undefined, skipped). */
export function countFlips(normals: ArrayLike<number>, count: number = normals.length / 3): number {
  let flips = 0;
  let prev = -1;
  for (let k = 0; k < count; k++) {
    const o = 3 * k;
    if (normals[o] === 0 && normals[o + 1] === 0 && normals[o + 2] === 0) continue;
    if (prev >= 0 && normals[prev] * normals[o] + normals[prev + 1] * normals[o + 1] + normals[prev + 2] * normals[o + 2] < 0) flips++;
    prev = o;
  }
  return flips;
}

/** The sample nearest to i (i, then i − 1, i + 1, i − 2, …) whose normal (xyz interleaved) is defined, i.e. not zero; −1 if none is. */
export function nearestFramed(normals: ArrayLike<number>, i: number, count: number = normals.length / 3): number {
  const framed = (j: number) => j >= 0 && j < count && (normals[3 * j] !== 0 || normals[3 * j + 1] !== 0 || normals[3 * j + 2] !== 0);
  for (let k = 0; k < count; k++) {
    if (framed(i - k)) return i - k;
    if (framed(i + k)) return i + k;
  }
  return -1;
}

/**
 * Evenly spread samples of a buffer (`stride` numbers each): out's k-th of m samples is buf's sample
 * round(k (n − 1) / (m − 1)) of n, so the first and the last are kept (a plot's points of a dense sampling).
 */
export function spreadSamplesInto<T extends SampleBuffer>(out: T, buf: ArrayLike<number>, stride = 1): T {
  const m = out.length / stride, n = buf.length / stride;
  for (let k = 0; k < m; k++) {
    const i = m > 1 ? Math.round((k * (n - 1)) / (m - 1)) : 0;
    for (let j = 0; j < stride; j++) out[stride * k + j] = buf[stride * i + j];
  }
  return out;
}

/** The smallest and largest finite values of some series (their first `count` entries), [∞, −∞] if none. */
export function finiteExtent(series: readonly ArrayLike<number>[], count: number, out: [number, number] = [0, 0]): [number, number] {
  let lo = Infinity, hi = -Infinity;
  for (const a of series) {
    for (let i = 0; i < count; i++) {
      const v = a[i];
      if (v < lo) lo = v; // NaN compares false
      if (v > hi) hi = v;
    }
  }
  out[0] = lo;
  out[1] = hi;
  return out;
}

/** A camera riding a frame: where it is, where it looks, its up, and the frame's unit tangent. */
export interface RidingCamera {
  readonly position: Vec;
  readonly target: Vec;
  /** T̂ × V⃗: the ribbon's face normal, the camera's up. */
  readonly up: Vec;
  readonly tangent: Vec;
}

/**
 * The camera riding sample i of a framed curve (xyz interleaved points, tangents of any length, unit normals
 * V⃗): `height` above the curve along T̂ × V⃗, `behind` back along T̂, looking at the point `ahead` along T̂.
 * Returns out.
 */
export function ridingCameraInto(out: RidingCamera, points: ArrayLike<number>, tangents: ArrayLike<number>, normals: ArrayLike<number>, i: number, height: number, behind: number, ahead: number): RidingCamera {
  const o = 3 * i;
  const { position, target, up, tangent: t } = out;
  const l = Math.sqrt(tangents[o] * tangents[o] + tangents[o + 1] * tangents[o + 1] + tangents[o + 2] * tangents[o + 2]);
  for (let j = 0; j < 3; j++) t[j] = tangents[o + j] / l;
  const vx = normals[o], vy = normals[o + 1], vz = normals[o + 2];
  up[0] = t[1] * vz - t[2] * vy;
  up[1] = t[2] * vx - t[0] * vz;
  up[2] = t[0] * vy - t[1] * vx;
  for (let j = 0; j < 3; j++) {
    position[j] = points[o + j] + height * up[j] - behind * t[j];
    target[j] = points[o + j] + ahead * t[j];
  }
  return out;
}

/**
 * The signed angle (radians, right-handed about the unit axis) from the unit `ref` (perpendicular to the
 * axis) to v's part perpendicular to the axis; null where v is along the axis.
 */
export function angleAboutAxis(ref: ReadonlyVec, v: ReadonlyVec, axis: ReadonlyVec): number | null {
  const along = v[0] * axis[0] + v[1] * axis[1] + v[2] * axis[2];
  const dx = v[0] - along * axis[0], dy = v[1] - along * axis[1], dz = v[2] - along * axis[2];
  if (Math.hypot(dx, dy, dz) < 1e-9) return null;
  const cx = ref[1] * dz - ref[2] * dy, cy = ref[2] * dx - ref[0] * dz, cz = ref[0] * dy - ref[1] * dx;
  return Math.atan2(cx * axis[0] + cy * axis[1] + cz * axis[2], ref[0] * dx + ref[1] * dy + ref[2] * dz);
}

/** x rounded up to a multiple of a 1, 2 or 5 × 10ᵏ step of about a tenth of it (a plot's stable end). */
export function niceEnd(x: number): number {
  const step = niceStep(Math.max(x, 1e-3) / 10);
  return Math.ceil(x / step - 1e-9) * step;
}

/**
 * Where the Frenet frame flips: the parameters u at which Q′ × Q″ (the binormal's direction) passes through
 * zero and reverses — an inflection of a plane curve, where κ = 0 and N̂, B̂ turn over. Found from sign
 * changes of C(uₖ)·C(uₖ₋₁) over `samples` + 1 evenly spaced u of [0, segmentCount], each refined by bisection to
 * ~1e-10 in u. Samples where C vanishes (a straight piece) are skipped, so a straight run between two
 * opposite bends counts as one flip, placed where the run ends. Allocates a few small arrays.
 */
export function binormalFlips(spline: { readonly segmentCount: number; derivative(u: number, order: 1 | 2 | 3, out?: number[]): number[] }, samples = 512): number[] {
  if (!Number.isInteger(samples) || samples < 2) throw new RangeError(`samples must be an integer ≥ 2, got ${samples}`);
  const d1 = [0, 0, 0], d2 = [0, 0, 0];
  let a = d1, b = d2;
  const c = (u: number, out: number[]) => {
    a = spline.derivative(u, 1, d1);
    b = spline.derivative(u, 2, d2);
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
    return out;
  };
  const small = (v: number[]) => Math.hypot(v[0], v[1], v[2]) <= 1e-12 * Math.max(1, Math.hypot(a[0], a[1], a[2]) * Math.hypot(b[0], b[1], b[2]));
  const dot = (a: number[], b: number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const n = spline.segmentCount;
  const out: number[] = [];
  const ref = [0, 0, 0], cur = [0, 0, 0], mid = [0, 0, 0];
  let refU = NaN;
  for (let k = 0; k <= samples; k++) {
    const u = (n * k) / samples;
    c(u, cur);
    if (small(cur)) continue;
    if (!Number.isNaN(refU) && dot(cur, ref) < 0) {
      let lo = refU, hi = u;
      for (let i = 0; i < 60 && hi - lo > 1e-10; i++) {
        const m = (lo + hi) / 2;
        c(m, mid);
        if (small(mid) || dot(mid, ref) >= 0) lo = m;
        else hi = m;
      }
      out.push((lo + hi) / 2);
    }
    ref[0] = cur[0];
    ref[1] = cur[1];
    ref[2] = cur[2];
    refU = u;
  }
  return out;
}
