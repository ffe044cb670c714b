import type { ReadonlyVec } from './types';
import { assertFinite, assertInteger, assertPoints, clamp01, zeros } from './validate';

/**
 * Bezier curves of any degree n = points.length − 1, t ∈ [0, 1] (clamped):
 * Q(t) = Σᵢ Bᵢ,ₙ(t) Pᵢ, computed by De Casteljau's repeated linear interpolation.
 * (The cubic matrix form is `cubicPoint(BEZIER, points, t)`.)
 */

/** Binomial coefficient C(n, i) by the multiplicative formula (exact for the degrees used here). */
function binomial(n: number, i: number): number {
  const k = Math.min(i, n - i);
  let c = 1;
  for (let j = 1; j <= k; j++) c = (c * (n - k + j)) / j;
  return Math.round(c);
}

/**
 * Bernstein polynomial Bᵢ,ₙ(t) = C(n, i) tⁱ (1 − t)ⁿ⁻ⁱ, t ∈ [0, 1] (clamped);
 * 0 for i outside 0…n, as usual.
 */
export function bernstein(n: number, i: number, t: number): number {
  assertInteger('n', n, 0, 1000); // C(n, i) stays finite up to n ≈ 1000
  assertInteger('i', i, Number.MIN_SAFE_INTEGER);
  assertFinite('t', t);
  if (i < 0 || i > n) return 0;
  const s = clamp01(t);
  const c = binomial(n, i), a = Math.pow(s, i), b = Math.pow(1 - s, n - i);
  // tⁱ or (1 − t)ⁿ⁻ⁱ alone can underflow (or go subnormal) while C(n, i) ≤ 1e299 brings the product
  // back into range, e.g. B₁₉₁,₁₀₀₀(0.02) ≈ 5e-122: then the logarithms give it to ~1e-12.
  if ((a < 1e-290 || b < 1e-290) && s > 0 && s < 1) return Math.exp(Math.log(c) + i * Math.log(s) + (n - i) * Math.log1p(-s));
  return c * a * b;
}

/**
 * Every level of De Casteljau's construction at t ∈ [0, 1] (clamped): level 0 is a copy of the
 * control points, level r has n + 1 − r points Pᵢ,ᵣ = (1 − t) Pᵢ,ᵣ₋₁ + t Pᵢ₊₁,ᵣ₋₁, and the last level
 * holds the single point on the curve. Allocates (it is for drawing the construction).
 */
export function deCasteljau(points: readonly ReadonlyVec[], t: number): number[][][] {
  const dim = assertPoints('points', points, 1);
  assertFinite('t', t);
  const s = clamp01(t);
  const levels: number[][][] = [Array.from(points, (p) => Array.from(p))];
  for (let r = 1; r < points.length; r++) {
    const prev = levels[r - 1];
    const level: number[][] = [];
    for (let i = 0; i + 1 < prev.length; i++) {
      const q = zeros(dim);
      for (let j = 0; j < dim; j++) q[j] = (1 - s) * prev[i][j] + s * prev[i + 1][j];
      level.push(q);
    }
    levels.push(level);
  }
  return levels;
}

// Grown on demand; De Casteljau runs in place in it, so bezierPoint allocates nothing once warm.
let scratch = new Float64Array(64);

/** The point at t ∈ [0, 1] (clamped) of the Bezier curve of any degree. out may alias a point. */
export function bezierPoint(points: readonly ReadonlyVec[], t: number, out?: number[]): number[] {
  const dim = assertPoints('points', points, 1);
  assertFinite('t', t);
  const s = clamp01(t);
  const n = points.length;
  if (scratch.length < n * dim) scratch = new Float64Array(2 * n * dim);
  const w = scratch;
  for (let i = 0; i < n; i++) for (let j = 0; j < dim; j++) w[i * dim + j] = points[i][j];
  for (let r = n - 1; r > 0; r--) {
    for (let k = 0; k < r * dim; k++) w[k] = (1 - s) * w[k] + s * w[k + dim];
  }
  const o = out ?? zeros(dim);
  for (let j = 0; j < dim; j++) o[j] = w[j];
  return o;
}

/**
 * Splits the Bezier curve at t ∈ [0, 1] (clamped) into two of the same degree: the left polygon
 * (first point of every De Casteljau level) traces Q on [0, t], the right one (last point of every
 * level, in reverse) traces Q on [t, 1].
 */
export function splitBezier(points: readonly ReadonlyVec[], t: number): [number[][], number[][]] {
  const levels = deCasteljau(points, t);
  const n = levels.length;
  const left = levels.map((level) => level[0].slice());
  const right: number[][] = [];
  for (let r = n - 1; r >= 0; r--) right.push(levels[r][levels[r].length - 1].slice());
  return [left, right];
}
