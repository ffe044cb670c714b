import type { Spline } from './spline';
import type { ReadonlyVec } from './types';

const SCRATCH: number[] = [];

function squaredDistanceAt(spline: Spline, u: number, p: ReadonlyVec): number {
  const q = spline.point(u, SCRATCH);
  let s = 0;
  for (let j = 0; j < spline.dimension; j++) {
    const d = q[j] - p[j];
    s += d * d;
  }
  return s;
}

/**
 * The parameter u ∈ [0, segmentCount] of the curve point nearest to p: a coarse scan of `samples`
 * points per segment, then golden-section refinement around the best sample (the squared distance is
 * unimodal there for any sensible sampling). Used to scrub t by dragging the point Q(t) along a curve.
 */
export function nearestParameter(spline: Spline, p: ReadonlyVec, samples = 64): number {
  const n = Math.max(2, Math.ceil(samples * spline.segmentCount));
  const span = spline.segmentCount;
  let best = 0;
  let bestD = Infinity;
  for (let k = 0; k <= n; k++) {
    const u = (span * k) / n;
    const d = squaredDistanceAt(spline, u, p);
    if (d < bestD) {
      bestD = d;
      best = u;
    }
  }
  let lo = Math.max(0, best - span / n);
  let hi = Math.min(span, best + span / n);
  const g = (Math.sqrt(5) - 1) / 2;
  let a = hi - g * (hi - lo);
  let b = lo + g * (hi - lo);
  let fa = squaredDistanceAt(spline, a, p);
  let fb = squaredDistanceAt(spline, b, p);
  for (let i = 0; i < 40; i++) {
    if (fa < fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - g * (hi - lo);
      fa = squaredDistanceAt(spline, a, p);
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + g * (hi - lo);
      fb = squaredDistanceAt(spline, b, p);
    }
  }
  const mid = (lo + hi) / 2;
  // The ends are candidates too: the nearest point may be an endpoint of an open curve.
  const candidates = [mid, 0, span];
  let u = mid;
  let du = squaredDistanceAt(spline, mid, p);
  for (const c of candidates) {
    const d = squaredDistanceAt(spline, c, p);
    if (d < du) {
      du = d;
      u = c;
    }
  }
  return u;
}
