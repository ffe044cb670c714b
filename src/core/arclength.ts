import type { Spline } from './spline';
import { assertFinite } from './validate';

/** Arc length of a spline, for moving along it at constant speed. */
export interface ArcLength {
  /** Total length of the curve, u from 0 to segmentCount. */
  readonly length: number;
  /**
   * Distance along the curve from u = 0 to u. Open splines clamp u to [0, segmentCount]; closed
   * ones take u ∈ [0, segmentCount] as is and wrap any other u into [0, segmentCount).
   */
  distanceAt(u: number): number;
  /**
   * The u at which distanceAt(u) = distance (the inverse). Open splines clamp distance to
   * [0, length]; closed ones take [0, length] as is and wrap any other distance into [0, length),
   * so uAt(speed · time) loops forever at constant speed. Where the curve stands still over an
   * interval of u (zero speed), any u of it may come back: they all give the same point.
   */
  uAt(distance: number): number;
}

// Gauss–Legendre nodes and weights on [−1, 1], computed once by Newton's method on P_n (Golub–Welsch
// would do too). Order 10 integrates polynomials up to degree 19 exactly.
const GL_ORDER = 10;
const GL_X = new Float64Array(GL_ORDER);
const GL_W = new Float64Array(GL_ORDER);
(function legendreNodes() {
  const n = GL_ORDER;
  for (let i = 0; i < n; i++) {
    let x = Math.cos((Math.PI * (i + 0.75)) / (n + 0.5));
    let dp = 1;
    for (let iter = 0; iter < 100; iter++) {
      let p0 = 1, p1 = x; // P_0, P_1, then the three-term recurrence up to P_n
      for (let k = 2; k <= n; k++) {
        const p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = (n * (x * p1 - p0)) / (x * x - 1);
      const dx = p1 / dp;
      x -= dx;
      if (Math.abs(dx) < 1e-16) break;
    }
    GL_X[i] = x;
    GL_W[i] = 2 / ((1 - x * x) * dp * dp);
  }
})();

/** Relative accuracy asked of each accepted interval (the whole length ends up well below 1e-9). */
const REL_TOL = 1e-13;
/** Deepest bisection of one segment; 2⁻⁴⁸ is near the resolution of t itself. */
const MAX_DEPTH = 48;

/**
 * Internal test hook (src/core/index.ts does not re-export it): the number of solver steps the latest
 * uAt call took (0 when it needed none). A wrong Newton step falls back to bisection and still returns
 * the right u, only several times slower, and timing a unit test is too noisy to notice; counting steps
 * lets a test assert Newton's fast convergence instead. One integer store per step, no API change.
 */
export const uAtSolverSteps = { last: 0 };

/**
 * Arc length by adaptive Gauss–Legendre quadrature of the speed |Q'(t)| on every segment: each
 * interval is bisected until the 10-point rule on the whole and on the two halves agree to
 * ~1e-13 of the curve's length per unit t, and the halves are kept as leaves with their cumulative
 * length. distanceAt integrates inside one leaf; uAt finds the leaf by binary search and solves
 * distanceAt(u) = s by safeguarded Newton (the derivative of distance is the speed). Accurate to
 * better than 1e-9 relative; building allocates, the queries allocate nothing.
 */
export function arcLength(spline: Spline): ArcLength {
  const segs = spline.segmentCount;
  const dim = spline.dimension;
  const closed = spline.closed;

  // Q'(t) = A t² + B t + C per segment with A = 3a, B = 2b, C = c, stored [A | B | C] per segment.
  const D = new Float64Array(3 * dim * segs);
  for (let s = 0; s < segs; s++) {
    const [a, b, c] = spline.segmentCoefficients(s);
    for (let j = 0; j < dim; j++) {
      D[3 * dim * s + j] = 3 * a[j];
      D[3 * dim * s + dim + j] = 2 * b[j];
      D[3 * dim * s + 2 * dim + j] = c[j];
    }
  }
  const speed = (s: number, t: number): number => {
    const base = 3 * dim * s;
    let sum = 0;
    for (let j = 0; j < dim; j++) {
      const v = (D[base + j] * t + D[base + dim + j]) * t + D[base + 2 * dim + j];
      sum += v * v;
    }
    return Math.sqrt(sum);
  };
  const gauss = (s: number, lo: number, hi: number): number => {
    const half = 0.5 * (hi - lo), mid = 0.5 * (hi + lo);
    let sum = 0;
    for (let i = 0; i < GL_ORDER; i++) sum += GL_W[i] * speed(s, mid + half * GL_X[i]);
    return sum * half;
  };

  // A first estimate of the length sets the absolute tolerance.
  const whole = new Float64Array(segs);
  let estimate = 0;
  for (let s = 0; s < segs; s++) {
    whole[s] = gauss(s, 0, 1);
    estimate += whole[s];
  }
  const tolPerUnitT = REL_TOL * estimate;

  const leafSeg: number[] = [], leafLo: number[] = [], leafHi: number[] = [], leafLen: number[] = [];
  const refine = (s: number, lo: number, hi: number, value: number, depth: number): void => {
    const mid = 0.5 * (lo + hi);
    const left = gauss(s, lo, mid), right = gauss(s, mid, hi);
    if (depth >= MAX_DEPTH || Math.abs(left + right - value) <= tolPerUnitT * (hi - lo)) {
      leafSeg.push(s, s); leafLo.push(lo, mid); leafHi.push(mid, hi); leafLen.push(left, right);
      return;
    }
    refine(s, lo, mid, left, depth + 1);
    refine(s, mid, hi, right, depth + 1);
  };
  for (let s = 0; s < segs; s++) refine(s, 0, 1, whole[s], 0);

  const leaves = leafSeg.length;
  const seg = Int32Array.from(leafSeg);
  const lo = Float64Array.from(leafLo);
  const hi = Float64Array.from(leafHi);
  const len = Float64Array.from(leafLen);
  const startU = new Float64Array(leaves);
  const cum = new Float64Array(leaves + 1); // cum[k] = distance at the start of leaf k
  for (let k = 0; k < leaves; k++) {
    startU[k] = seg[k] + lo[k];
    cum[k + 1] = cum[k] + len[k];
  }
  const length = cum[leaves];

  /** Largest k with table[k] ≤ x (table ascending, table[0] ≤ x). */
  const lastAtMost = (table: Float64Array, count: number, x: number): number => {
    let a = 0, b = count; // table[a] ≤ x, answer < b
    while (b - a > 1) {
      const m = (a + b) >> 1;
      if (table[m] <= x) a = m;
      else b = m;
    }
    return a;
  };

  const distanceAt = (u: number): number => {
    assertFinite('u', u);
    let w = u;
    if (closed && (w < 0 || w > segs)) {
      w %= segs;
      if (w < 0) w += segs;
    }
    if (w <= 0) return 0;
    if (w >= segs) return length;
    const k = lastAtMost(startU, leaves, w);
    const t = w - seg[k];
    return t <= lo[k] ? cum[k] : cum[k] + gauss(seg[k], lo[k], Math.min(t, hi[k]));
  };

  const uAt = (distance: number): number => {
    assertFinite('distance', distance);
    uAtSolverSteps.last = 0;
    let d = distance;
    if (closed && length > 0 && (d < 0 || d > length)) {
      d %= length;
      if (d < 0) d += length;
    }
    if (d <= 0 || length <= 0) return 0;
    if (d >= length) return segs;
    const k = lastAtMost(cum, leaves, d);
    const s = seg[k];
    const target = d - cum[k];
    const a0 = lo[k], b0 = hi[k];
    if (len[k] <= 0) return s + a0;
    // Safeguarded Newton on F(t) = ∫_lo^t |Q'| − target, bracketed in [a, b].
    let a = a0, b = b0;
    let t = a0 + ((b0 - a0) * target) / len[k];
    for (let iter = 0; iter < 60; iter++) {
      uAtSolverSteps.last = iter + 1;
      const f = gauss(s, a0, t) - target;
      if (f === 0) break;
      if (f < 0) a = t;
      else b = t;
      const v = speed(s, t);
      const step = v > 0 ? f / v : NaN;
      // Converged: checked before the bracket test, because t − step then rounds to t itself, the end
      // of [a, b] just moved to t, and taking that for a step out of the bracket restarted bisection.
      if (Math.abs(step) <= 1e-15) {
        t -= step;
        break;
      }
      let next = t - step;
      if (!(next > a && next < b)) next = 0.5 * (a + b);
      if (Math.abs(next - t) <= 1e-15 || b - a <= 1e-15) {
        t = next;
        break;
      }
      t = next;
    }
    return s + t;
  };

  return { length, distanceAt, uAt };
}
