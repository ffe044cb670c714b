import type { Spline } from './spline';
import type { SampleBuffer } from './types';
import { EPSILON } from './epsilon';
import { assertBuffer, assertFinite, assertInteger } from './validate';

/** Coefficient rows a, b, c, d and κN, reused by every call (per dimension): the comb is rebuilt on every drag. */
const SCRATCH = new Map<number, number[][]>();

function scratch(dim: number): number[][] {
  let rows = SCRATCH.get(dim);
  if (!rows) SCRATCH.set(dim, (rows = [0, 1, 2, 3, 4].map(() => new Array<number>(dim).fill(0))));
  return rows;
}

/**
 * The teeth of a curvature comb: for every segment s of the spline and k = 0 … perSegment − 1, at the
 * segment's own local t = k/(perSegment − 1) (both ends included, so a joint gets one tooth from each
 * side, each from its own segment — a curvature jump shows as two teeth of different length), the base
 * Q and the tip Q − scale·κ·N: a normal of length scale·κ (at most maxLength) on the outer side of the
 * bend, away from the centre of curvature, as curve-design programs draw it. Straight pieces and
 * stationary points (|Q'| ≤ EPSILON) get a tooth of length 0.
 *
 * Layout: tooth i = s·perSegment + k at out[2i·dim …]: base (dim numbers), then tip (dim numbers), so
 * out needs 2·dim·segmentCount·perSegment numbers. Allocates nothing. Returns out.
 */
export function curvatureCombInto<T extends SampleBuffer>(out: T, spline: Spline, perSegment: number, scale: number, maxLength = Infinity): T {
  assertInteger('perSegment', perSegment, 2);
  assertFinite('scale', scale);
  if (!(maxLength >= 0)) throw new RangeError(`maxLength must be ≥ 0, got ${maxLength}`);
  const dim = spline.dimension;
  const segs = spline.segmentCount;
  assertBuffer('out', out, 2 * dim * segs * perSegment);
  const coef = scratch(dim);
  for (let s = 0; s < segs; s++) {
    spline.segmentCoefficients(s, coef); // writes rows 0–3 only
    const [a, b, c, d, kn] = coef;
    for (let k = 0; k < perSegment; k++) {
      const t = k / (perSegment - 1);
      const o = 2 * dim * (s * perSegment + k);
      // Q, Q' and Q'' of a t³ + b t² + c t + d at t; s11 = |Q'|², s12 = Q'·Q''.
      let s11 = 0, s12 = 0;
      for (let j = 0; j < dim; j++) {
        const d1 = (3 * a[j] * t + 2 * b[j]) * t + c[j];
        const d2 = 6 * a[j] * t + 2 * b[j];
        out[o + j] = ((a[j] * t + b[j]) * t + c[j]) * t + d[j];
        s11 += d1 * d1;
        s12 += d1 * d2;
      }
      if (Math.sqrt(s11) <= EPSILON) {
        for (let j = 0; j < dim; j++) out[o + dim + j] = out[o + j];
        continue;
      }
      // κN = Q''⊥ / |Q'|² (see curvatureVector); its length is κ.
      const k1 = s12 / s11;
      let len2 = 0;
      for (let j = 0; j < dim; j++) {
        const d1 = (3 * a[j] * t + 2 * b[j]) * t + c[j];
        const n = (6 * a[j] * t + 2 * b[j] - k1 * d1) / s11;
        kn[j] = n;
        len2 += n * n;
      }
      const length = Math.abs(scale) * Math.sqrt(len2);
      const f = length > maxLength ? (maxLength / length) * scale : scale;
      for (let j = 0; j < dim; j++) out[o + dim + j] = out[o + j] - f * kn[j];
    }
  }
  return out;
}
