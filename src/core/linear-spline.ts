import { PiecewiseCubic } from './spline';
import type { Spline } from './spline';
import type { ReadonlyVec } from './types';
import { assertPoints } from './validate';

/**
 * Linear interpolation between keys: segment i is Q(t) = (1 − t)·points[i] + t·points[i + 1] (the
 * lecture's Q(t) = (1 − t)p0 + t p1), as a Spline (n ≥ 2 points, n − 1 segments, u ∈ [0, n − 1]):
 * a cubic with a = b = 0, c = pᵢ₊₁ − pᵢ, d = pᵢ. C⁰ only — the velocity pᵢ₊₁ − pᵢ is constant on each
 * segment and jumps at every key (at u = i the spline reports the right-hand segment's velocity).
 */
export function linearSpline(points: readonly ReadonlyVec[]): Spline {
  const dim = assertPoints('points', points, 2);
  const segs = points.length - 1;
  const coefficients = new Float64Array(4 * segs * dim);
  for (let s = 0; s < segs; s++) {
    const p = points[s];
    const q = points[s + 1];
    const base = 4 * s * dim;
    for (let j = 0; j < dim; j++) {
      coefficients[base + 2 * dim + j] = q[j] - p[j];
      coefficients[base + 3 * dim + j] = p[j];
    }
  }
  return new PiecewiseCubic(dim, segs, false, coefficients);
}
