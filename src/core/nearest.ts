import type { Spline } from './spline';
import type { ReadonlyVec } from './types';

const SCRATCH: number[] = [];
const D1: number[] = [];
const D2: number[] = [];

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
  const bracketLo = Math.max(0, best - span / n);
  const bracketHi = Math.min(span, best + span / n);
  let lo = bracketLo;
  let hi = bracketHi;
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
  // Golden section on the squared distance only resolves u to ~√ε (the minimum is flat); two Newton
  // steps on f(u) = (Q(u) − p)·Q'(u) = 0 finish it to machine precision.
  let mid = (lo + hi) / 2;
  for (let i = 0; i < 2; i++) {
    const q = spline.point(mid, SCRATCH);
    let f = 0;
    let df = 0;
    const d1 = spline.derivative(mid, 1, D1);
    const d2 = spline.derivative(mid, 2, D2);
    for (let j = 0; j < spline.dimension; j++) {
      const e = q[j] - p[j];
      f += e * d1[j];
      df += d1[j] * d1[j] + e * d2[j];
    }
    if (!(df > 0)) break;
    const next = mid - f / df;
    if (next < bracketLo || next > bracketHi) break;
    mid = next;
  }
  // The ends are candidates too: the nearest point may be an endpoint of an open curve.
  let u = mid;
  let du = squaredDistanceAt(spline, mid, p);
  const d0 = squaredDistanceAt(spline, 0, p);
  if (d0 < du) {
    du = d0;
    u = 0;
  }
  if (squaredDistanceAt(spline, span, p) < du) u = span;
  return u;
}
