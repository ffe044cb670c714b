import type { Spline } from './spline';
import type { ReadonlyVec } from './types';
import { assertInteger, assertPoints } from './validate';

/**
 * Local control, measured: which segments of the spline built from `points` change when point `index`
 * moves. The point is displaced by a small generic vector and the segments' power coefficients compared
 * (a segment whose coefficients do not depend on the point stays bit-for-bit identical), so the answer holds
 * for any construction — B-spline 4 segments, Catmull-Rom up to 4, natural spline all of them — without a
 * formula per curve kind. Returns the indices of the segments that moved, ascending.
 */
export function segmentsMovedBy(build: (points: readonly ReadonlyVec[]) => Spline, points: readonly ReadonlyVec[], index: number): number[] {
  const dim = assertPoints('points', points, 1);
  assertInteger('index', index, 0, points.length - 1);
  const before = build(points);
  const moved = points.map((p) => Array.from(p));
  // A displacement no coefficient can cancel by accident (irrational-ish, different per component).
  for (let j = 0; j < dim; j++) moved[index][j] += 0.3183098861837907 * (j + 1) + 0.1;
  const after = build(moved);
  if (after.segmentCount !== before.segmentCount) throw new RangeError('build must give the same number of segments for both point lists');
  const out: number[] = [];
  const a: number[][] = [[], [], [], []];
  const b: number[][] = [[], [], [], []];
  for (let s = 0; s < before.segmentCount; s++) {
    before.segmentCoefficients(s, a);
    after.segmentCoefficients(s, b);
    let same = true;
    for (let k = 0; k < 4 && same; k++) for (let j = 0; j < dim; j++) if (a[k][j] !== b[k][j]) same = false;
    if (!same) out.push(s);
  }
  return out;
}
