import { EPSILON } from './epsilon';
import { nearestParameter } from './nearest';
import type { Spline } from './spline';
import type { ReadonlyVec } from './types';
import { assertFinite, assertInteger, assertPoints } from './validate';

/**
 * Shape questions about a spline that the widgets answer live (and the tests check against closed forms):
 * where a segment crosses itself, and which of a list of points the curve passes through.
 */

/** A point where one segment of a planar spline crosses itself: Q(u1) = Q(u2) with u1 < u2 in one segment. */
export interface SelfIntersection {
  readonly segment: number;
  readonly u1: number;
  readonly u2: number;
  /** The crossing point (x, y). */
  readonly point: readonly number[];
}

// Scratch for one segment's samples and coefficients, grown on demand (no allocation per call once warm).
let XS = new Float64Array(0);
let YS = new Float64Array(0);
const COEFFS: number[][] = [[0, 0], [0, 0], [0, 0], [0, 0]];

/**
 * Every place where a segment of a planar spline (x, y; further components ignored) crosses itself — the
 * loops uniform Catmull-Rom makes when a short chord sits between long ones, which the centripetal
 * parametrisation rules out (Yuksel, Schaefer and Keyser, "Parameterization and applications of
 * Catmull-Rom curves", CAD 2011). Each segment is sampled at `samplesPerSegment` + 1 points, non-adjacent
 * chords of that polyline are tested for a proper crossing, and each hit is refined by Newton's method on
 * Q(s) − Q(t) = 0, so u1 and u2 are accurate to rounding. A loop smaller than one sample spacing can be
 * missed; a cusp (Q′ = 0, the limit of a vanishing loop) is not a crossing. O(samples²) per segment.
 */
export function selfIntersections(spline: Spline, samplesPerSegment = 64): SelfIntersection[] {
  assertInteger('samplesPerSegment', samplesPerSegment, 3, 4096);
  if (spline.dimension < 2) throw new RangeError(`spline must be planar (at least 2 components), got ${spline.dimension}`);
  const m = samplesPerSegment;
  if (XS.length < m + 1) {
    XS = new Float64Array(m + 1);
    YS = new Float64Array(m + 1);
  }
  const out: SelfIntersection[] = [];
  for (let s = 0; s < spline.segmentCount; s++) {
    const [a, b, c, d] = segmentXY(spline, s);
    for (let k = 0; k <= m; k++) {
      const t = k / m;
      XS[k] = ((a[0] * t + b[0]) * t + c[0]) * t + d[0];
      YS[k] = ((a[1] * t + b[1]) * t + c[1]) * t + d[1];
    }
    for (let i = 0; i < m; i++) {
      const ax = XS[i], ay = YS[i], bx = XS[i + 1], by = YS[i + 1];
      const minX = Math.min(ax, bx), maxX = Math.max(ax, bx), minY = Math.min(ay, by), maxY = Math.max(ay, by);
      for (let j = i + 2; j < m; j++) {
        const cx = XS[j], cy = YS[j], dx = XS[j + 1], dy = YS[j + 1];
        if (Math.max(cx, dx) < minX || Math.min(cx, dx) > maxX || Math.max(cy, dy) < minY || Math.min(cy, dy) > maxY) continue;
        const hit = properCrossing(ax, ay, bx, by, cx, cy, dx, dy);
        if (hit === null) continue;
        const refined = refineCrossing(a, b, c, (i + hit[0]) / m, (j + hit[1]) / m);
        out.push({ segment: s, u1: s + refined[0], u2: s + refined[1], point: evalXY(a, b, c, d, refined[0]) });
      }
    }
  }
  return out;
}

function segmentXY(spline: Spline, s: number): number[][] {
  if (spline.dimension === 2) return spline.segmentCoefficients(s, COEFFS);
  const full = spline.segmentCoefficients(s);
  for (let k = 0; k < 4; k++) {
    COEFFS[k][0] = full[k][0];
    COEFFS[k][1] = full[k][1];
  }
  return COEFFS;
}

function evalXY(a: number[], b: number[], c: number[], d: number[], t: number): number[] {
  return [((a[0] * t + b[0]) * t + c[0]) * t + d[0], ((a[1] * t + b[1]) * t + c[1]) * t + d[1]];
}

/** Parameters (σ, τ) ∈ (0, 1)² where chord a→b crosses chord c→d strictly, or null (touching is no crossing). */
function properCrossing(ax: number, ay: number, bx: number, by: number, cx: number, cy: number, dx: number, dy: number): [number, number] | null {
  const rx = bx - ax, ry = by - ay, sx = dx - cx, sy = dy - cy;
  const den = rx * sy - ry * sx;
  if (Math.abs(den) <= EPSILON * EPSILON) return null; // parallel chords
  const qx = cx - ax, qy = cy - ay;
  const sigma = (qx * sy - qy * sx) / den;
  const tau = (qx * ry - qy * rx) / den;
  return sigma > 0 && sigma < 1 && tau > 0 && tau < 1 ? [sigma, tau] : null;
}

/** Newton's method on F(s, t) = Q(s) − Q(t) (d cancels) from the chord crossing; keeps the start if it does not converge. */
function refineCrossing(a: number[], b: number[], c: number[], s0: number, t0: number): [number, number] {
  let s = s0, t = t0;
  for (let it = 0; it < 8; it++) {
    const fx = ((a[0] * s + b[0]) * s + c[0]) * s - (((a[0] * t + b[0]) * t + c[0]) * t);
    const fy = ((a[1] * s + b[1]) * s + c[1]) * s - (((a[1] * t + b[1]) * t + c[1]) * t);
    const sxp = (3 * a[0] * s + 2 * b[0]) * s + c[0], syp = (3 * a[1] * s + 2 * b[1]) * s + c[1];
    const txp = (3 * a[0] * t + 2 * b[0]) * t + c[0], typ = (3 * a[1] * t + 2 * b[1]) * t + c[1];
    // Jacobian [Q′(s), −Q′(t)]; solve J·δ = −F by Cramer's rule.
    const det = sxp * -typ - -txp * syp;
    if (Math.abs(det) <= EPSILON * EPSILON) break;
    const ds = (-fx * -typ - -txp * -fy) / det;
    const dt = (sxp * -fy - syp * -fx) / det;
    s += ds;
    t += dt;
    if (!(s >= 0 && s <= 1 && t >= 0 && t <= 1 && s < t)) return [s0, t0];
    if (Math.abs(ds) + Math.abs(dt) < 1e-15) break;
  }
  return [s, t];
}

/**
 * The indices of the points the curve passes through: those within `tolerance` (world units; default
 * 10⁻⁶·max(1, |p|), far below a pixel and far above rounding) of their nearest curve point
 * (nearestParameter). Interpolating curves (natural,
 * Hermite, Catmull-Rom) list their points; approximating ones (B-spline) usually none; a piecewise Bezier
 * its segment ends. Answered by measuring, not by curve kind.
 */
export function pointsOnCurve(spline: Spline, points: readonly ReadonlyVec[], tolerance?: number): number[] {
  assertPoints('points', points, 0, Number.MAX_SAFE_INTEGER, points.length ? spline.dimension : undefined);
  if (tolerance !== undefined) {
    assertFinite('tolerance', tolerance);
    if (tolerance < 0) throw new RangeError(`tolerance must be ≥ 0, got ${tolerance}`);
  }
  const out: number[] = [];
  const q: number[] = new Array<number>(spline.dimension).fill(0);
  points.forEach((p, i) => {
    spline.point(nearestParameter(spline, p), q);
    let d2 = 0, p2 = 0;
    for (let j = 0; j < spline.dimension; j++) {
      d2 += (q[j] - p[j]) ** 2;
      p2 += p[j] * p[j];
    }
    const tol = tolerance ?? 1e3 * EPSILON * Math.max(1, Math.sqrt(p2));
    if (Math.sqrt(d2) <= tol) out.push(i);
  });
  return out;
}
