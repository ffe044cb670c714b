import type { DerivativeOrder, Matrix4, ReadonlyVec, SampleBuffer, SampleOrder } from './types';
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
   * out[k·dimension + j] = component j of point k. With order 1, 2 or 3 it writes the derivative
   * dᵏQ/duᵏ at the same n parameters instead, exactly what `derivative(u, order)` gives there (the
   * right-hand side at joints; a closed spline's last sample is its first). Allocates nothing. Returns out.
   */
  sampleInto<T extends SampleBuffer>(out: T, n: number, order?: SampleOrder): T;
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

  sampleInto<T extends SampleBuffer>(out: T, n: number, order: SampleOrder = 0): T {
    assertInteger('n', n, 2);
    assertInteger('order', order, 0, 3);
    const dim = this.dimension;
    assertBuffer('out', out, n * dim);
    const segs = this.segmentCount;
    const c = this.coefficients;
    const last = n - 1;
    // Sample k sits at u = k·segs/last, in segment s = ⌊k·segs/last⌋ (the last segment also takes
    // u = segs). Everything is decided in exact integer arithmetic: segment s takes k up to
    // ⌈(s + 1)·last/segs⌉ − 1 and t = (k·segs − s·last)/last, so the end samples are exact.
    // Per segment, the order-th derivative's coefficients go into locals — ((e3 t + e2) t + e1) t + e0,
    // e.g. order 1: e3 = 0, e2 = 3a, e1 = 2b, e0 = c — and the inner loop is Horner's rule on locals:
    // no closures, no arrays, no number boxing (the bench measures the heap) — nothing allocated.
    // The e's are linear in a, b, c, d with these factors (exact: 0·x + 1·y is y).
    const m3 = order === 0 ? 1 : 0; // e3 = m3·a
    const m2a = order === 1 ? 3 : 0, m2b = order === 0 ? 1 : 0; // e2 = m2a·a + m2b·b, and so on
    const m1a = order === 2 ? 6 : 0, m1b = order === 1 ? 2 : 0, m1c = order === 0 ? 1 : 0;
    const m0a = order === 3 ? 6 : 0, m0b = order === 2 ? 2 : 0, m0c = order === 1 ? 1 : 0, m0d = order === 0 ? 1 : 0;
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
        const e3x = m3 * ax, e3y = m3 * ay, e3z = m3 * az;
        const e2x = m2a * ax + m2b * bx, e2y = m2a * ay + m2b * by, e2z = m2a * az + m2b * bz;
        const e1x = m1a * ax + m1b * bx + m1c * cx, e1y = m1a * ay + m1b * by + m1c * cy, e1z = m1a * az + m1b * bz + m1c * cz;
        const e0x = m0a * ax + m0b * bx + m0c * cx + m0d * dx;
        const e0y = m0a * ay + m0b * by + m0c * cy + m0d * dy;
        const e0z = m0a * az + m0b * bz + m0c * cz + m0d * dz;
        for (; k < kEnd; k++) {
          const t = (k * segs - offset) / last;
          const o = 3 * k;
          out[o] = ((e3x * t + e2x) * t + e1x) * t + e0x;
          out[o + 1] = ((e3y * t + e2y) * t + e1y) * t + e0y;
          out[o + 2] = ((e3z * t + e2z) * t + e1z) * t + e0z;
        }
      } else if (dim === 2) {
        const ax = c[base], ay = c[base + 1], bx = c[base + 2], by = c[base + 3];
        const cx = c[base + 4], cy = c[base + 5], dx = c[base + 6], dy = c[base + 7];
        const e3x = m3 * ax, e3y = m3 * ay;
        const e2x = m2a * ax + m2b * bx, e2y = m2a * ay + m2b * by;
        const e1x = m1a * ax + m1b * bx + m1c * cx, e1y = m1a * ay + m1b * by + m1c * cy;
        const e0x = m0a * ax + m0b * bx + m0c * cx + m0d * dx, e0y = m0a * ay + m0b * by + m0c * cy + m0d * dy;
        for (; k < kEnd; k++) {
          const t = (k * segs - offset) / last;
          const o = 2 * k;
          out[o] = ((e3x * t + e2x) * t + e1x) * t + e0x;
          out[o + 1] = ((e3y * t + e2y) * t + e1y) * t + e0y;
        }
      } else {
        for (; k < kEnd; k++) {
          const t = (k * segs - offset) / last;
          const o = dim * k;
          for (let j = 0; j < dim; j++) {
            const i = base + j;
            const a = c[i], b = c[i + dim], cc = c[i + 2 * dim], d = c[i + 3 * dim];
            const e3 = m3 * a, e2 = m2a * a + m2b * b, e1 = m1a * a + m1b * b + m1c * cc;
            const e0 = m0a * a + m0b * b + m0c * cc + m0d * d;
            out[o + j] = ((e3 * t + e2) * t + e1) * t + e0;
          }
        }
      }
    }
    // derivative(segmentCount) of a closed spline wraps to u = 0, i.e. segment 0 at t = 0: the last
    // sample says the same (a point agrees either way; a third derivative would not).
    if (this.closed && order > 0) {
      const o = dim * last;
      for (let j = 0; j < dim; j++) out[o + j] = m0a * c[j] + m0b * c[j + dim] + m0c * c[j + 2 * dim];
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
