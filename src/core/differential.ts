import { EPSILON } from './epsilon';
import type { Spline } from './spline';
import type { ReadonlyVec } from './types';
import { assertVector } from './validate';

/**
 * Curvature κ = |Q' × Q''| / |Q'|³ from the first two derivatives (any parametrisation), computed as
 * |Q''⊥| / |Q'|² with Q''⊥ the part of Q'' perpendicular to Q' (the same value in any dimension, and
 * better conditioned than the Lagrange identity |Q'|²|Q''|² − (Q'·Q'')²). Unsigned. A stationary point (|Q'| ≤ EPSILON) has no defined curvature: returns 0.
 */
export function curvature(d1: ReadonlyVec, d2: ReadonlyVec): number {
  const dim = assertVector('d1', d1);
  assertVector('d2', d2, dim);
  let s11 = 0, s12 = 0;
  for (let j = 0; j < dim; j++) {
    s11 += d1[j] * d1[j];
    s12 += d1[j] * d2[j];
  }
  if (Math.sqrt(s11) <= EPSILON) return 0;
  const k = s12 / s11;
  let perp = 0;
  for (let j = 0; j < dim; j++) perp += (d2[j] - k * d1[j]) ** 2;
  return Math.sqrt(perp) / s11;
}

/**
 * Torsion τ = ((Q' × Q'') · Q''') / |Q' × Q''|² from the first three derivatives, for 3D curves
 * (2D curves are planar: 0). Where Q' and Q'' are parallel (|Q' × Q''| ≤ EPSILON · max(1, |Q'||Q''|),
 * a straight piece or a stationary point) torsion is undefined: returns 0.
 */
export function torsion(d1: ReadonlyVec, d2: ReadonlyVec, d3: ReadonlyVec): number {
  const dim = assertVector('d1', d1);
  assertVector('d2', d2, dim);
  assertVector('d3', d3, dim);
  if (dim === 2) return 0;
  if (dim !== 3) throw new RangeError(`d1 must have 2 or 3 components for torsion, got ${dim}`);
  const bx = d1[1] * d2[2] - d1[2] * d2[1];
  const by = d1[2] * d2[0] - d1[0] * d2[2];
  const bz = d1[0] * d2[1] - d1[1] * d2[0];
  const b2 = bx * bx + by * by + bz * bz;
  const l1 = Math.sqrt(d1[0] ** 2 + d1[1] ** 2 + d1[2] ** 2), l2 = Math.sqrt(d2[0] ** 2 + d2[1] ** 2 + d2[2] ** 2);
  if (Math.sqrt(b2) <= EPSILON * Math.max(1, l1 * l2)) return 0;
  return (bx * d3[0] + by * d3[1] + bz * d3[2]) / b2;
}

/** The slowest point of a curve: where the speed |Q'(u)| is least, and that speed. */
export interface SlowestPoint {
  readonly u: number;
  readonly speed: number;
}

/**
 * The minimum of the speed |Q'(u)| over the whole spline (a stationary point — a cusp, three coincident
 * B-spline control points — has speed 0, and no tangent direction, so no frame). Per segment, |Q'(t)|²
 * is a quartic in t: sampled at 32 intervals, then every sampled local minimum refined by golden-section
 * search, which finds the minimum to ~1e-8 in t (a zero to ~1e-8 of the curve's speed scale).
 */
export function minimumSpeed(spline: Spline): SlowestPoint {
  const segs = spline.segmentCount;
  const dim = spline.dimension;
  let bestU = 0;
  let best = Infinity;
  const GRID = 32;
  const f = new Float64Array(GRID + 1);
  // One coefficient buffer for every segment: a curve editor calls this on every drag move.
  const coefficients = [0, 1, 2, 3].map(() => new Array<number>(dim).fill(0));
  const [a, b, c] = coefficients;
  const speed2 = (t: number) => {
    let sum = 0;
    for (let j = 0; j < dim; j++) {
      const v = (3 * a[j] * t + 2 * b[j]) * t + c[j];
      sum += v * v;
    }
    return sum;
  };
  const r = (Math.sqrt(5) - 1) / 2;
  for (let s = 0; s < segs; s++) {
    spline.segmentCoefficients(s, coefficients);
    for (let g = 0; g <= GRID; g++) f[g] = speed2(g / GRID);
    for (let g = 0; g <= GRID; g++) {
      if ((g > 0 && f[g - 1] < f[g]) || (g < GRID && f[g + 1] < f[g])) continue; // not a sampled local minimum
      if (f[g] < best) {
        best = f[g];
        bestU = s + g / GRID;
      }
      // Golden-section search on the neighbouring intervals.
      let lo = Math.max(0, (g - 1) / GRID), hi = Math.min(1, (g + 1) / GRID);
      let x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
      let f1 = speed2(x1), f2 = speed2(x2);
      for (let iter = 0; iter < 60 && hi - lo > 1e-12; iter++) {
        if (f1 <= f2) {
          hi = x2; x2 = x1; f2 = f1; x1 = hi - r * (hi - lo); f1 = speed2(x1);
        } else {
          lo = x1; x1 = x2; f1 = f2; x2 = lo + r * (hi - lo); f2 = speed2(x2);
        }
      }
      if (f1 < best) {
        best = f1;
        bestU = s + x1;
      }
      if (f2 < best) {
        best = f2;
        bestU = s + x2;
      }
    }
  }
  return { u: bestU, speed: Math.sqrt(best) };
}

/**
 * The curvature vector κ·N = Q''⊥ / |Q'|² from the first two derivatives (any parametrisation, any
 * dimension): it points from the curve towards the centre of curvature and its length is the curvature
 * (|κN| = curvature(d1, d2)); Q''⊥ is the part of Q'' perpendicular to Q'. A stationary point
 * (|Q'| ≤ EPSILON) has none: the zero vector. out may alias d1 or d2.
 */
export function curvatureVector(d1: ReadonlyVec, d2: ReadonlyVec, out?: number[]): number[] {
  const dim = assertVector('d1', d1);
  assertVector('d2', d2, dim);
  const o = out ?? new Array<number>(dim).fill(0);
  let s11 = 0, s12 = 0;
  for (let j = 0; j < dim; j++) {
    s11 += d1[j] * d1[j];
    s12 += d1[j] * d2[j];
  }
  if (Math.sqrt(s11) <= EPSILON) {
    for (let j = 0; j < dim; j++) o[j] = 0;
    return o;
  }
  const k = s12 / s11;
  // Component by component, each reading only its own d1[j], d2[j]: safe when out is d1 or d2.
  for (let j = 0; j < dim; j++) o[j] = (d2[j] - k * d1[j]) / s11;
  return o;
}
