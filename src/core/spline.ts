import type { DerivativeOrder, Matrix4, ReadonlyVec, SampleBuffer } from './types';
import { assertBuffer, assertFinite, assertInteger, assertOrder } from './validate';

/**
 * A piecewise cubic curve. Global parameter u ∈ [0, segmentCount]; segment i covers [i, i + 1] with
 * local t = u − i ∈ [0, 1]. Outside the range, u is clamped for open splines and wrapped modulo
 * segmentCount for closed ones (so point(segmentCount) = point(0) on a closed loop). At a joint
 * u = i (0 < i < segmentCount) point and derivative use segment i, i.e. the right-hand side;
 * at u = segmentCount of an open spline, the end of the last segment.
 * Derivatives are with respect to u (= with respect to the local t).
 */
export interface Spline {
  /** Components per point (2 or 3 in the widgets; any ≥ 1 works). */
  readonly dimension: number;
  /** Number of cubic segments; u runs over [0, segmentCount]. */
  readonly segmentCount: number;
  /** Whether the curve is a loop (u wraps instead of clamping). */
  readonly closed: boolean;
  /** Q(u). */
  point(u: number, out?: number[]): number[];
  /** dᵏQ/duᵏ for k = order ∈ {1, 2, 3}. */
  derivative(u: number, order: DerivativeOrder, out?: number[]): number[];
  /**
   * Writes n ≥ 2 points evenly spaced in u from 0 to segmentCount (both included), interleaved:
   * out[k·dimension + j] = component j of point k. Allocates nothing. Returns out.
   */
  sampleInto<T extends SampleBuffer>(out: T, n: number): T;
  /** Segment i's power coefficients [a, b, c, d]: Q(i + t) = a t³ + b t² + c t + d, t ∈ [0, 1]. */
  segmentCoefficients(segment: number, out?: number[][]): number[][];
}

/**
 * The one Spline implementation: every curve kind is converted once, at construction, to power
 * coefficients per segment, stored flat — segment s, coefficient k (0 = a … 3 = d), component j at
 * coefficients[(4s + k)·dimension + j] — and evaluated by Horner's rule.
 */
export class PiecewiseCubic implements Spline {
  readonly dimension: number;
  readonly segmentCount: number;
  readonly closed: boolean;
  private readonly coefficients: Float64Array;

  constructor(dimension: number, segmentCount: number, closed: boolean, coefficients: Float64Array) {
    this.dimension = dimension;
    this.segmentCount = segmentCount;
    this.closed = closed;
    this.coefficients = coefficients;
  }

  /** u clamped to [0, segmentCount] (open) or wrapped into [0, segmentCount) (closed). */
  private wrap(u: number): number {
    const n = this.segmentCount;
    if (!this.closed) return u < 0 ? 0 : u > n ? n : u;
    let w = u % n;
    if (w < 0) w += n;
    return w >= n ? 0 : w; // −tiny % n + n can round up to n
  }

  point(u: number, out?: number[]): number[] {
    assertFinite('u', u);
    const dim = this.dimension;
    const w = this.wrap(u);
    const seg = w >= this.segmentCount ? this.segmentCount - 1 : Math.floor(w);
    const t = w - seg;
    const c = this.coefficients;
    const o = out ?? new Array<number>(dim).fill(0);
    const base = 4 * seg * dim;
    for (let j = 0; j < dim; j++) {
      const i = base + j;
      o[j] = ((c[i] * t + c[i + dim]) * t + c[i + 2 * dim]) * t + c[i + 3 * dim];
    }
    return o;
  }

  derivative(u: number, order: DerivativeOrder, out?: number[]): number[] {
    assertFinite('u', u);
    assertOrder('order', order);
    const dim = this.dimension;
    const w = this.wrap(u);
    const seg = w >= this.segmentCount ? this.segmentCount - 1 : Math.floor(w);
    const t = w - seg;
    const c = this.coefficients;
    const o = out ?? new Array<number>(dim).fill(0);
    const base = 4 * seg * dim;
    for (let j = 0; j < dim; j++) {
      const i = base + j;
      const a = c[i], b = c[i + dim];
      o[j] = order === 1 ? (3 * a * t + 2 * b) * t + c[i + 2 * dim] : order === 2 ? 6 * a * t + 2 * b : 6 * a;
    }
    return o;
  }

  sampleInto<T extends SampleBuffer>(out: T, n: number): T {
    assertInteger('n', n, 2);
    const dim = this.dimension;
    assertBuffer('out', out, n * dim);
    const segs = this.segmentCount;
    const c = this.coefficients;
    const last = n - 1;
    // Sample k sits at u = k·segs/last, in segment s = ⌊k·segs/last⌋ (the last segment also takes
    // u = segs). Everything is decided in exact integer arithmetic: segment s takes k up to
    // ⌈(s + 1)·last/segs⌉ − 1 and t = (k·segs − s·last)/last, so the end samples are exact.
    // Coefficients go into locals once per segment and the inner loop is Horner's rule on locals:
    // no closures, no arrays, no number boxing (the bench measures the heap) — nothing allocated.
    let k = 0;
    for (let s = 0; s < segs; s++) {
      const kEnd = s === segs - 1 ? n : Math.floor(((s + 1) * last + segs - 1) / segs);
      const offset = s * last;
      const base = 4 * s * dim;
      if (dim === 3) {
        const ax = c[base], ay = c[base + 1], az = c[base + 2];
        const bx = c[base + 3], by = c[base + 4], bz = c[base + 5];
        const cx = c[base + 6], cy = c[base + 7], cz = c[base + 8];
        const dx = c[base + 9], dy = c[base + 10], dz = c[base + 11];
        for (; k < kEnd; k++) {
          const t = (k * segs - offset) / last;
          const o = 3 * k;
          out[o] = ((ax * t + bx) * t + cx) * t + dx;
          out[o + 1] = ((ay * t + by) * t + cy) * t + dy;
          out[o + 2] = ((az * t + bz) * t + cz) * t + dz;
        }
      } else if (dim === 2) {
        const ax = c[base], ay = c[base + 1], bx = c[base + 2], by = c[base + 3];
        const cx = c[base + 4], cy = c[base + 5], dx = c[base + 6], dy = c[base + 7];
        for (; k < kEnd; k++) {
          const t = (k * segs - offset) / last;
          const o = 2 * k;
          out[o] = ((ax * t + bx) * t + cx) * t + dx;
          out[o + 1] = ((ay * t + by) * t + cy) * t + dy;
        }
      } else {
        for (; k < kEnd; k++) {
          const t = (k * segs - offset) / last;
          const o = dim * k;
          for (let j = 0; j < dim; j++) {
            const i = base + j;
            out[o + j] = ((c[i] * t + c[i + dim]) * t + c[i + 2 * dim]) * t + c[i + 3 * dim];
          }
        }
      }
    }
    return out;
  }

  segmentCoefficients(segment: number, out?: number[][]): number[][] {
    assertInteger('segment', segment, 0, this.segmentCount - 1);
    const dim = this.dimension;
    const o = out ?? [0, 1, 2, 3].map(() => new Array<number>(dim).fill(0));
    const base = 4 * segment * dim;
    for (let k = 0; k < 4; k++) for (let j = 0; j < dim; j++) o[k][j] = this.coefficients[base + k * dim + j];
    return o;
  }
}

/**
 * Writes segment s's power coefficients M · [g0; g1; g2; g3] (M row-major as in the lecture) into the
 * flat layout of PiecewiseCubic. Used by the spline constructors.
 */
export function writeMatrixSegment(
  coefficients: Float64Array,
  s: number,
  dim: number,
  M: Matrix4,
  g0: ReadonlyVec,
  g1: ReadonlyVec,
  g2: ReadonlyVec,
  g3: ReadonlyVec,
): void {
  const base = 4 * s * dim;
  for (let k = 0; k < 4; k++) {
    const m = M[k];
    for (let j = 0; j < dim; j++) {
      coefficients[base + k * dim + j] = m[0] * g0[j] + m[1] * g1[j] + m[2] * g2[j] + m[3] * g3[j];
    }
  }
}

/** Writes the Hermite segment (x1 → x2, end velocities m1, m2) for component j of segment s. */
export function writeHermiteComponent(
  coefficients: Float64Array,
  s: number,
  dim: number,
  j: number,
  x1: number,
  x2: number,
  m1: number,
  m2: number,
): void {
  const base = 4 * s * dim + j;
  // Rows of HERMITE · [x1; x2; m1; m2].
  coefficients[base] = 2 * x1 - 2 * x2 + m1 + m2;
  coefficients[base + dim] = -3 * x1 + 3 * x2 - 2 * m1 - m2;
  coefficients[base + 2 * dim] = m1;
  coefficients[base + 3 * dim] = x1;
}
