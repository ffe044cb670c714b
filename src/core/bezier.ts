import type { ReadonlyVec } from './types';
import { assertBuffer, assertFinite, assertInteger, assertPoints, clamp01, zeros } from './validate';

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

/**
 * Where level `level` of De Casteljau's construction of `count` control points starts in the packed
 * layout of `deCasteljauInto`, counted in points (multiply by the dimension for the array index):
 * level r holds count − r points and follows levels 0 … r − 1, so it starts at r·count − r(r − 1)/2.
 * `deCasteljauLevelStart(count, count)` is the number of points of the whole construction.
 */
export function deCasteljauLevelStart(count: number, level: number): number {
  assertInteger('count', count, 1);
  assertInteger('level', level, 0, count);
  return level * count - (level * (level - 1)) / 2;
}

/**
 * Every level of De Casteljau's construction at t ∈ [0, 1] (clamped), packed into `out` without
 * allocating (the per-frame variant of `deCasteljau`): level 0 (a copy of the n + 1 control points),
 * then level 1 (n points), …, then level n (the single point Q(t)); point i of level r sits at
 * out[(deCasteljauLevelStart(n + 1, r) + i)·dim + j]. out needs (n + 1)(n + 2)/2 · dim numbers.
 *
 * Aliasing: the control points may be views into `out` (anywhere, even where later levels go): they are
 * read completely, into a scratch buffer, before anything is written. Returns out.
 */
export function deCasteljauInto(out: Float64Array, points: readonly ReadonlyVec[], t: number): Float64Array {
  const dim = assertPoints('points', points, 1);
  assertFinite('t', t);
  const n = points.length;
  const total = deCasteljauLevelStart(n, n) * dim;
  assertBuffer('out', out, total);
  const s = clamp01(t);
  if (scratch.length < n * dim) scratch = new Float64Array(2 * n * dim);
  const w = scratch;
  for (let i = 0; i < n; i++) for (let j = 0; j < dim; j++) w[i * dim + j] = points[i][j];
  for (let k = 0; k < n * dim; k++) out[k] = w[k];
  // Level r starts where level r − 1 ends; each point lerps two neighbours of the level above.
  let above = 0;
  let at = n * dim;
  for (let r = 1; r < n; r++) {
    const count = (n - r) * dim;
    for (let k = 0; k < count; k++) out[at + k] = (1 - s) * out[above + k] + s * out[above + k + dim];
    above = at;
    at += count;
  }
  return out;
}

/**
 * The velocity Q′(t) of the Bezier curve of degree n = points.length − 1 at t ∈ [0, 1] (clamped):
 * Q′(t) = n Σᵢ Bᵢ,ₙ₋₁(t) (Pᵢ₊₁ − Pᵢ), the derivative of the Bernstein form (B′ᵢ,ₙ = n(Bᵢ₋₁,ₙ₋₁ − Bᵢ,ₙ₋₁)).
 * So Q′(0) = n(P1 − P0) and Q′(1) = n(Pn − Pn−1): the lecture's α is the degree, 3 for the cubic.
 * Zero for a single point. out may alias a point; allocates nothing once warm (given out).
 */
export function bezierDerivative(points: readonly ReadonlyVec[], t: number, out?: number[]): number[] {
  const dim = assertPoints('points', points, 1);
  assertFinite('t', t);
  const s = clamp01(t);
  const n = points.length - 1;
  if (scratch.length < (n + 1) * dim) scratch = new Float64Array(2 * (n + 1) * dim);
  const w = scratch;
  // The hodograph's control points n(Pᵢ₊₁ − Pᵢ), then De Casteljau on them in place.
  for (let i = 0; i < n; i++) for (let j = 0; j < dim; j++) w[i * dim + j] = n * (points[i + 1][j] - points[i][j]);
  for (let r = n - 1; r > 0; r--) {
    for (let k = 0; k < r * dim; k++) w[k] = (1 - s) * w[k] + s * w[k + dim];
  }
  const o = out ?? zeros(dim);
  for (let j = 0; j < dim; j++) o[j] = n > 0 ? w[j] : 0;
  return o;
}
