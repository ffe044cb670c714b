import { assertPoints } from './validate';

/**
 * The convex hull of 2D points (x, y of each; further components are ignored), counter-clockwise, without
 * repeated or collinear points, by Andrew's monotone chain (O(n log n)). Fewer than three distinct points
 * give what there is (0, 1 or 2 points). Bezier curves stay inside the hull of their control points; the
 * widgets shade it and test it.
 */
export function convexHull(points: readonly ArrayLike<number>[]): number[][] {
  assertPoints('points', points, 0);
  const ps = points.map((p) => [p[0], p[1]]).sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  const unique = ps.filter((p, i) => i === 0 || p[0] !== ps[i - 1][0] || p[1] !== ps[i - 1][1]);
  if (unique.length < 3) return unique;
  const cross = (o: number[], a: number[], b: number[]) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const lower: number[][] = [];
  for (const p of unique) {
    while (lower.length >= 2 && cross(lower[lower.length - 2], lower[lower.length - 1], p) <= 0) lower.pop();
    lower.push(p);
  }
  const upper: number[][] = [];
  for (let i = unique.length - 1; i >= 0; i--) {
    const p = unique[i];
    while (upper.length >= 2 && cross(upper[upper.length - 2], upper[upper.length - 1], p) <= 0) upper.pop();
    upper.push(p);
  }
  lower.pop();
  upper.pop();
  return lower.concat(upper);
}

/**
 * Whether a 2D point lies inside or on a convex polygon given counter-clockwise (as `convexHull` returns
 * it), with a tolerance `tol` in world units (a point within tol outside an edge still counts as inside).
 * A degenerate hull (a point or a segment) contains the points within tol of it.
 */
export function insideConvex(hull: readonly (readonly number[])[], p: ArrayLike<number>, tol = 0): boolean {
  const n = hull.length;
  if (n === 0) return false;
  if (n === 1) return Math.hypot(p[0] - hull[0][0], p[1] - hull[0][1]) <= tol;
  if (n === 2) {
    const [a, b] = hull;
    const dx = b[0] - a[0], dy = b[1] - a[1];
    const len2 = dx * dx + dy * dy;
    const s = len2 > 0 ? Math.min(Math.max(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2, 0), 1) : 0;
    return Math.hypot(p[0] - (a[0] + s * dx), p[1] - (a[1] + s * dy)) <= tol;
  }
  for (let i = 0; i < n; i++) {
    const a = hull[i];
    const b = hull[(i + 1) % n];
    const ex = b[0] - a[0], ey = b[1] - a[1];
    // Signed distance of p to the left of edge a→b; negative beyond tol means outside.
    const d = (ex * (p[1] - a[1]) - ey * (p[0] - a[0])) / Math.hypot(ex, ey);
    if (d < -tol) return false;
  }
  return true;
}
