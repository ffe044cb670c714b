import { BEZIER, B_SPLINE, CATMULL_ROM, HERMITE } from './basis';
import { EPSILON } from './epsilon';
import { PiecewiseCubic, writeHermiteComponent, writeMatrixSegment } from './spline';
import type { Spline } from './spline';
import type { ReadonlyVec } from './types';
import { distance } from './vec';
import { assertFinite, assertOptions, assertPoints, assertVector, readBoolean } from './validate';

/**
 * The spline constructors. Each converts its control data once into per-segment power coefficients
 * (see PiecewiseCubic), so construction is O(points) with one small Float64Array and evaluation is
 * Horner's rule — cheap enough to rebuild on every drag.
 */

/**
 * Hermite segments through points[i] with velocities tangents[i] (n ≥ 2 points, n − 1 segments);
 * segment i is hermite(points[i], points[i+1], tangents[i], tangents[i+1], t). A single segment is
 * hermiteSpline([p0, p1], [v0, v1]). C¹ by construction. Construction only precomputes the power
 * coefficients HERMITE · [p0; p1; v0; v1] per segment (one Float64Array of 4·dim numbers each),
 * so rebuilding it on every drag and calling sampleInto is cheap (~2 µs for 256 points).
 */
export function hermiteSpline(points: readonly ReadonlyVec[], tangents: readonly ReadonlyVec[]): Spline {
  const dim = assertPoints('points', points, 2);
  assertPoints('tangents', tangents, points.length, points.length, dim);
  const segs = points.length - 1;
  const coefficients = new Float64Array(4 * segs * dim);
  for (let s = 0; s < segs; s++) {
    writeMatrixSegment(coefficients, s, dim, HERMITE, points[s], points[s + 1], tangents[s], tangents[s + 1]);
  }
  return new PiecewiseCubic(dim, segs, false, coefficients);
}

/**
 * Cubic Bezier segments from 3k + 1 control points (k ≥ 1): segment i uses points[3i … 3i + 3] and
 * interpolates points[3i] and points[3i + 3]. C⁰ at joints; C¹ only if the handles are mirrored.
 */
export function bezierSpline(points: readonly ReadonlyVec[]): Spline {
  const dim = assertPoints('points', points, 4);
  if ((points.length - 1) % 3 !== 0) {
    throw new RangeError(`points must have 3k + 1 points (k cubic segments), got ${points.length}`);
  }
  const segs = (points.length - 1) / 3;
  const coefficients = new Float64Array(4 * segs * dim);
  for (let s = 0; s < segs; s++) {
    writeMatrixSegment(coefficients, s, dim, BEZIER, points[3 * s], points[3 * s + 1], points[3 * s + 2], points[3 * s + 3]);
  }
  return new PiecewiseCubic(dim, segs, false, coefficients);
}

/**
 * k independent cubic Bezier segments from 4k control points (k ≥ 1): segment i is the Bezier curve of
 * points[4i … 4i + 3]. Unlike bezierSpline, neighbouring segments do not share their end point, so a
 * joint may be broken (points[4i + 3] ≠ points[4i + 4]) — what `continuity` measures and a continuity
 * demonstration edits.
 */
export function bezierSegments(points: readonly ReadonlyVec[]): Spline {
  const dim = assertPoints('points', points, 4);
  if (points.length % 4 !== 0) {
    throw new RangeError(`points must have 4k points (k independent cubic segments), got ${points.length}`);
  }
  const segs = points.length / 4;
  const coefficients = new Float64Array(4 * segs * dim);
  for (let s = 0; s < segs; s++) {
    writeMatrixSegment(coefficients, s, dim, BEZIER, points[4 * s], points[4 * s + 1], points[4 * s + 2], points[4 * s + 3]);
  }
  return new PiecewiseCubic(dim, segs, false, coefficients);
}

export interface BSplineOptions {
  /** Loop through all points (n segments) instead of n − 3 open segments. Default false. */
  closed?: boolean;
}

/**
 * Uniform cubic B-spline (C² everywhere, approximating). Open: n ≥ 4 points, n − 3 segments, segment
 * i uses points[i … i + 3]. Closed: n ≥ 3 points, n segments, segment i uses points[i − 1 … i + 2]
 * (indices mod n), so u = i lies nearest points[i].
 */
export function bSpline(points: readonly ReadonlyVec[], options: BSplineOptions = {}): Spline {
  assertOptions(options);
  const closed = readBoolean('options.closed', options.closed);
  const n = points.length;
  const dim = assertPoints('points', points, closed ? 3 : 4);
  const segs = closed ? n : n - 3;
  const coefficients = new Float64Array(4 * segs * dim);
  for (let s = 0; s < segs; s++) {
    const at = (k: number) => points[closed ? (s + k - 1 + n) % n : s + k];
    writeMatrixSegment(coefficients, s, dim, B_SPLINE, at(0), at(1), at(2), at(3));
  }
  return new PiecewiseCubic(dim, segs, closed, coefficients);
}

/** How an open Catmull-Rom curve gets the missing neighbour of its first and last point. */
export type CatmullRomEnds = 'duplicate' | 'reflect' | 'none';

export interface CatmullRomOptions {
  /** Loop through all points: n segments, the neighbours wrap around. Default false. */
  closed?: boolean;
  /** Knot spacing |Pᵢ₊₁ − Pᵢ|^alpha: 0 uniform (the lecture's matrix), 0.5 centripetal, 1 chordal. Default 0. */
  alpha?: number;
  /**
   * Open curves only. 'reflect' (default): virtual P₋₁ = 2P₀ − P₁ and Pₙ = 2Pₙ₋₁ − Pₙ₋₂, as three.js's
   * CatmullRomCurve3 does; 'duplicate': P₋₁ = P₀, Pₙ = Pₙ₋₁; both give n − 1 segments through all points.
   * 'none': no virtual points, n − 3 segments drawn from P₁ to Pₙ₋₂ as on the slide.
   */
  ends?: CatmullRomEnds;
}

/**
 * Catmull-Rom spline. Open curves need n ≥ 2 points ('none': n ≥ 4), closed ones n ≥ 2.
 *
 * alpha = 0 is the lecture's uniform curve, Q = [t³ t² t 1] · CATMULL_ROM · [Pᵢ₋₁; Pᵢ; Pᵢ₊₁; Pᵢ₊₂], with
 * tangent (Pᵢ₊₁ − Pᵢ₋₁)/2 at Pᵢ: C¹ everywhere in u. For alpha > 0 each segment is the Barry–Goldman
 * curve on knots spaced |Pᵢ₊₁ − Pᵢ|^alpha, mapped linearly to t ∈ [0, 1]: it is C¹ in its own knot
 * parameter but only G¹ in u (the tangent direction is continuous, its length jumps at joints because
 * neighbouring segments are rescaled differently). Coincident neighbours (spacing < EPSILON) borrow
 * the middle spacing, as three.js does (with its own threshold 1e-4), so no NaN can arise.
 */
export function catmullRom(points: readonly ReadonlyVec[], options: CatmullRomOptions = {}): Spline {
  const { closed, ends } = readCatmullRomOptions(options);
  const alpha = options.alpha ?? 0;
  assertFinite('options.alpha', alpha);
  if (alpha < 0 || alpha > 1) throw new RangeError(`options.alpha must be in [0, 1], got ${alpha}`);
  assertPoints('points', points, !closed && ends === 'none' ? 4 : 2);
  const { sequence: ext } = neighbourSequence(points, closed, ends);
  const dim = points[0].length;
  const segs = ext.length - 3;
  const coefficients = new Float64Array(4 * segs * dim);
  for (let s = 0; s < segs; s++) {
    const p0 = ext[s], p1 = ext[s + 1], p2 = ext[s + 2], p3 = ext[s + 3];
    if (alpha === 0) {
      writeMatrixSegment(coefficients, s, dim, CATMULL_ROM, p0, p1, p2, p3);
      continue;
    }
    let dt0 = Math.pow(distance(p0, p1), alpha);
    let dt1 = Math.pow(distance(p1, p2), alpha);
    let dt2 = Math.pow(distance(p2, p3), alpha);
    if (dt1 < EPSILON) dt1 = 1;
    if (dt0 < EPSILON) dt0 = dt1;
    if (dt2 < EPSILON) dt2 = dt1;
    for (let j = 0; j < dim; j++) {
      const x0 = p0[j], x1 = p1[j], x2 = p2[j], x3 = p3[j];
      // Barry–Goldman tangents at the knots t1, t2, then rescaled by dt1 to the unit interval.
      const m1 = ((x1 - x0) / dt0 - (x2 - x0) / (dt0 + dt1) + (x2 - x1) / dt1) * dt1;
      const m2 = ((x2 - x1) / dt1 - (x3 - x1) / (dt1 + dt2) + (x3 - x2) / dt2) * dt1;
      writeHermiteComponent(coefficients, s, dim, j, x1, x2, m1, m2);
    }
  }
  return new PiecewiseCubic(dim, segs, closed, coefficients);
}

function readCatmullRomOptions(options: CatmullRomOptions): { closed: boolean; ends: CatmullRomEnds } {
  assertOptions(options);
  const closed = readBoolean('options.closed', options.closed);
  const ends = options.ends ?? 'reflect';
  if (ends !== 'reflect' && ends !== 'duplicate' && ends !== 'none') {
    throw new RangeError(`options.ends must be 'duplicate', 'reflect' or 'none', got ${String(ends)}`);
  }
  return { closed, ends };
}

/** The neighbour sequence of a Catmull-Rom curve; see catmullRomSequence. Inputs already checked. */
function neighbourSequence(points: readonly ReadonlyVec[], closed: boolean, ends: CatmullRomEnds): CatmullRomSequence {
  const n = points.length;
  const dim = points[0].length;
  if (closed) return { sequence: [points[n - 1], ...points, points[0], points[1 % n]], offset: 1 };
  if (ends === 'none') return { sequence: [...points], offset: 0 };
  const first = new Array<number>(dim);
  const last = new Array<number>(dim);
  for (let j = 0; j < dim; j++) {
    first[j] = ends === 'reflect' ? 2 * points[0][j] - points[1][j] : points[0][j];
    last[j] = ends === 'reflect' ? 2 * points[n - 1][j] - points[n - 2][j] : points[n - 1][j];
  }
  return { sequence: [first, ...points, last], offset: 1 };
}

/** The points a Catmull-Rom curve actually blends, with the virtual or wrapped neighbours at the ends. */
export interface CatmullRomSequence {
  /**
   * Segment s blends sequence[s … s + 3] (the slide's Pᵢ₋₁, Pᵢ, Pᵢ₊₁, Pᵢ₊₂) and runs from sequence[s + 1] to
   * sequence[s + 2]. Entries are the input arrays themselves, except the virtual end points (new arrays).
   */
  readonly sequence: readonly ReadonlyVec[];
  /** sequence[offset + i] is points[i]: 1 with virtual or wrapped ends, 0 for ends 'none'. */
  readonly offset: 0 | 1;
}

/**
 * The neighbour sequence catmullRom builds its segments from (same options, same checks): closed loops
 * wrap (Pₙ₋₁ before P₀, P₀ and P₁ after Pₙ₋₁); 'reflect' adds P₋₁ = 2P₀ − P₁ and Pₙ = 2Pₙ₋₁ − Pₙ₋₂;
 * 'duplicate' repeats P₀ and Pₙ₋₁; 'none' adds nothing. Widgets draw the virtual points from it and
 * label the four points of the segment under Q(t).
 */
export function catmullRomSequence(points: readonly ReadonlyVec[], options: Omit<CatmullRomOptions, 'alpha'> = {}): CatmullRomSequence {
  const { closed, ends } = readCatmullRomOptions(options);
  assertPoints('points', points, !closed && ends === 'none' ? 4 : 2);
  return neighbourSequence(points, closed, ends);
}

/**
 * The lecture's tangent rule p′ᵢ = (pᵢ₊₁ − pᵢ₋₁)/2 at every point, with the neighbours of
 * catmullRomSequence (so hermiteSpline(points, catmullRomTangents(points)) is the uniform catmullRom
 * with 'reflect' ends). With ends 'none' the first and last point have no neighbour on one side: null.
 */
export function catmullRomTangents(points: readonly ReadonlyVec[], options?: { closed?: boolean; ends?: 'reflect' | 'duplicate' }): number[][];
export function catmullRomTangents(points: readonly ReadonlyVec[], options?: Omit<CatmullRomOptions, 'alpha'>): (number[] | null)[];
export function catmullRomTangents(points: readonly ReadonlyVec[], options: Omit<CatmullRomOptions, 'alpha'> = {}): (number[] | null)[] {
  const { sequence, offset } = catmullRomSequence(points, options);
  const dim = points[0].length;
  return points.map((_, i) => {
    const k = i + offset;
    if (k < 1 || k + 1 >= sequence.length) return null;
    const prev = sequence[k - 1], next = sequence[k + 1];
    const v = new Array<number>(dim);
    for (let j = 0; j < dim; j++) v[j] = (next[j] - prev[j]) / 2;
    return v;
  });
}

/** A natural spline also knows its knots (e.g. keyframe times). */
export interface NaturalSpline extends Spline {
  /** τ₀ < τ₁ < … < τₙ₋₁: segment i is the cubic on [τᵢ, τᵢ₊₁], mapped to u ∈ [i, i + 1]. */
  readonly knots: readonly number[];
  /**
   * The u at knot parameter τ (clamped to [τ₀, τₙ₋₁]): u = i + (τ − τᵢ)/(τᵢ₊₁ − τᵢ). Derivatives in τ
   * are derivative(u, k) / (τᵢ₊₁ − τᵢ)ᵏ.
   */
  uAtKnot(knot: number): number;
}

/**
 * The interpolating C² cubic spline with natural ends (Q'' = 0 at τ₀ and τₙ₋₁), n ≥ 2 points at
 * strictly increasing knots (default 0, 1, …, n − 1). The second derivatives Mᵢ at the knots solve the
 * tridiagonal system hᵢ₋₁Mᵢ₋₁ + 2(hᵢ₋₁ + hᵢ)Mᵢ + hᵢMᵢ₊₁ = 6[(Pᵢ₊₁ − Pᵢ)/hᵢ − (Pᵢ − Pᵢ₋₁)/hᵢ₋₁],
 * hᵢ = τᵢ₊₁ − τᵢ, M₀ = Mₙ₋₁ = 0 (Thomas algorithm; the system is diagonally dominant).
 * C² in τ; in u it is C² too when the knots are evenly spaced (the default), otherwise derivatives
 * in u scale by hᵢᵏ per segment.
 */
export function naturalSpline(points: readonly ReadonlyVec[], knots?: ArrayLike<number>): NaturalSpline {
  const dim = assertPoints('points', points, 2);
  const n = points.length;
  let tau: number[];
  if (knots === undefined) {
    tau = Array.from({ length: n }, (_, i) => i);
  } else {
    assertVector('knots', knots, n);
    tau = Array.from(knots);
    for (let i = 1; i < n; i++) {
      if (!(tau[i] > tau[i - 1])) {
        throw new RangeError(`knots must be strictly increasing, got knots[${i}] = ${tau[i]} after ${tau[i - 1]}`);
      }
    }
  }
  const h = new Float64Array(n - 1);
  for (let i = 0; i + 1 < n; i++) h[i] = tau[i + 1] - tau[i];

  // Second derivatives (in τ) at the knots, M[i·dim + j]; the ends stay 0.
  const M = new Float64Array(n * dim);
  const m = n - 2;
  if (m > 0) {
    const cp = new Float64Array(m);
    const dp = new Float64Array(m * dim);
    for (let r = 0; r < m; r++) {
      const i = r + 1;
      const sub = h[i - 1], diag = 2 * (h[i - 1] + h[i]), sup = h[i];
      const denom = r > 0 ? diag - sub * cp[r - 1] : diag;
      cp[r] = sup / denom;
      for (let j = 0; j < dim; j++) {
        const rhs = 6 * ((points[i + 1][j] - points[i][j]) / h[i] - (points[i][j] - points[i - 1][j]) / h[i - 1]);
        dp[r * dim + j] = (rhs - (r > 0 ? sub * dp[(r - 1) * dim + j] : 0)) / denom;
      }
    }
    for (let r = m - 1; r >= 0; r--) {
      for (let j = 0; j < dim; j++) {
        M[(r + 1) * dim + j] = dp[r * dim + j] - (r < m - 1 ? cp[r] * M[(r + 2) * dim + j] : 0);
      }
    }
  }

  const segs = n - 1;
  const coefficients = new Float64Array(4 * segs * dim);
  for (let s = 0; s < segs; s++) {
    const hh = h[s] * h[s];
    const base = 4 * s * dim;
    for (let j = 0; j < dim; j++) {
      const m0 = M[s * dim + j], m1 = M[(s + 1) * dim + j];
      // The cubic in τ, rewritten in t = (τ − τₛ)/hₛ.
      coefficients[base + j] = (hh * (m1 - m0)) / 6;
      coefficients[base + dim + j] = (hh * m0) / 2;
      coefficients[base + 2 * dim + j] = points[s + 1][j] - points[s][j] - (hh * (2 * m0 + m1)) / 6;
      coefficients[base + 3 * dim + j] = points[s][j];
    }
  }
  return new NaturalCubicSpline(dim, segs, coefficients, tau, h);
}

class NaturalCubicSpline extends PiecewiseCubic implements NaturalSpline {
  readonly knots: readonly number[];
  private readonly spans: Float64Array;

  constructor(dim: number, segs: number, coefficients: Float64Array, knots: number[], spans: Float64Array) {
    super(dim, segs, false, coefficients);
    this.knots = knots;
    this.spans = spans;
  }

  uAtKnot(knot: number): number {
    assertFinite('knot', knot);
    const tau = this.knots;
    const n = tau.length;
    if (knot <= tau[0]) return 0;
    if (knot >= tau[n - 1]) return n - 1;
    let lo = 0, hi = n - 1; // tau[lo] ≤ knot < tau[hi]
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (tau[mid] <= knot) lo = mid;
      else hi = mid;
    }
    return lo + (knot - tau[lo]) / this.spans[lo];
  }
}
