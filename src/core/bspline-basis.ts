import type { BSplineOptions } from './splines';
import { assertFinite, assertInteger, assertOptions, readBoolean } from './validate';

const WEIGHTS = new Float64Array(4);

/**
 * The basis function Nᵢ(u) of control point `index` in the uniform cubic B-spline of `count` points (as
 * `bSpline` builds it), at the global parameter u: the curve is Q(u) = Σᵢ Nᵢ(u) Pᵢ.
 * Open (count ≥ 4): u ∈ [0, count − 3] (clamped), segment s uses P_s … P_{s+3}, so Nᵢ is non-zero only
 * on [i − 3, i + 1] — four segments, cut off at the ends of the curve. Closed (count ≥ 3): u wraps modulo
 * count, segment s uses P_{s−1} … P_{s+2}, so Nᵢ lives on [i − 2, i + 2] (mod count). On each segment the
 * weights are the columns of [t³ t² t 1] · B_SPLINE (the factored forms (1 − t)³/6, …, t³/6); they are ≥ 0 and sum to 1 (the convex hull property).
 */
export function bSplineBasis(count: number, index: number, u: number, options: BSplineOptions = {}): number {
  assertOptions(options);
  const closed = readBoolean('options.closed', options.closed);
  assertInteger('count', count, closed ? 3 : 4);
  assertInteger('index', index, 0, count - 1);
  assertFinite('u', u);
  const segs = closed ? count : count - 3;
  let w: number;
  if (closed) {
    w = u % segs;
    if (w < 0) w += segs;
    if (w >= segs) w = 0;
  } else w = u < 0 ? 0 : u > segs ? segs : u;
  const s = w >= segs ? segs - 1 : Math.floor(w);
  const t = w - s;
  const m = 1 - t;
  // The columns of [t³ t² t 1] · B_SPLINE in factored form: exact zeros at the ends of the support and
  // never negative (the power form leaves rounding residue of ±1e-17 there).
  WEIGHTS[0] = (m * m * m) / 6;
  WEIGHTS[1] = (3 * t * t * t - 6 * t * t + 4) / 6;
  WEIGHTS[2] = (((-3 * t + 3) * t + 3) * t + 1) / 6;
  WEIGHTS[3] = (t * t * t) / 6;
  let sum = 0;
  // Control point k of segment s (k = 0…3) is index s + k (open) or s − 1 + k mod count (closed); with
  // three points on a loop one index occurs twice in a segment, so the weights add up.
  for (let k = 0; k < 4; k++) {
    const at = closed ? (((s - 1 + k) % count) + count) % count : s + k;
    if (at !== index) continue;
    sum += WEIGHTS[k];
  }
  return sum;
}
