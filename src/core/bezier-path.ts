import { BEZIER } from './basis';
import { PiecewiseCubic, writeMatrixSegment } from './spline';
import type { Spline } from './spline';
import type { ReadonlyVec } from './types';
import { assertPoints } from './validate';

/**
 * A path of cubic Bezier segments through any number n ≥ 2 of points (an editable point list grows one
 * point at a time, so it cannot insist on 3k + 1): segment i uses points[3i … 3i + 3] and interpolates
 * points[3i] and points[3i + 3], as `bezierSpline` does; when the count is not 3k + 1 the last segment has
 * the 2 or 3 points that are left and is a line or a quadratic Bezier, written as a cubic by degree elevation
 * (the same curve with the same parameter: line P0, P1 → P0, (2P0 + P1)/3, (P0 + 2P1)/3, P1; quadratic
 * P0, P1, P2 → P0, (P0 + 2P1)/3, (2P1 + P2)/3, P2). ⌈(n − 1)/3⌉ segments, C⁰ at the joints.
 */
export function bezierPath(points: readonly ReadonlyVec[]): Spline {
  const dim = assertPoints('points', points, 2);
  const n = points.length;
  const segs = Math.ceil((n - 1) / 3);
  const coefficients = new Float64Array(4 * segs * dim);
  for (let s = 0; s < segs; s++) {
    const first = 3 * s;
    const left = n - 1 - first; // points after the segment's first one: 3, or 1 or 2 in a short last segment
    if (left >= 3) {
      writeMatrixSegment(coefficients, s, dim, BEZIER, points[first], points[first + 1], points[first + 2], points[first + 3]);
      continue;
    }
    const p0 = points[first];
    const pEnd = points[n - 1];
    const c1 = new Array<number>(dim);
    const c2 = new Array<number>(dim);
    for (let j = 0; j < dim; j++) {
      if (left === 1) {
        c1[j] = (2 * p0[j] + pEnd[j]) / 3;
        c2[j] = (p0[j] + 2 * pEnd[j]) / 3;
      } else {
        const mid = points[first + 1][j];
        c1[j] = (p0[j] + 2 * mid) / 3;
        c2[j] = (2 * mid + pEnd[j]) / 3;
      }
    }
    writeMatrixSegment(coefficients, s, dim, BEZIER, p0, c1, c2, pEnd);
  }
  return new PiecewiseCubic(dim, segs, false, coefficients);
}
