import type { DerivativeOrder, Matrix4 } from './types';
import { assertFinite, assertMatrix4, assertOrder, clamp01 } from './validate';

/**
 * The cubic basis matrices of the lecture, row-major as printed, for Q(t) = [t³ t² t 1] · M · G
 * with 0 ≤ t ≤ 1. Frozen: they are shared constants.
 */

function frozen(rows: number[][]): Matrix4 {
  return Object.freeze(rows.map((row) => Object.freeze(row.slice())));
}

/** Hermite: G = [p0, p1, v0, v1] (end points, then end velocities). */
export const HERMITE: Matrix4 = frozen([
  [2, -2, 1, 1],
  [-3, 3, -2, -1],
  [0, 0, 1, 0],
  [1, 0, 0, 0],
]);

/** Bezier: G = [p0, p1, p2, p3] (control points). */
export const BEZIER: Matrix4 = frozen([
  [-1, 3, -3, 1],
  [3, -6, 3, 0],
  [-3, 3, 0, 0],
  [1, 0, 0, 0],
]);

/**
 * Uniform Catmull-Rom: G = [p(i−1), p(i), p(i+1), p(i+2)]; the curve runs from p(i) to p(i+1).
 * The slide's leading ½ is folded into the entries.
 */
export const CATMULL_ROM: Matrix4 = frozen([
  [-1 / 2, 3 / 2, -3 / 2, 1 / 2],
  [2 / 2, -5 / 2, 4 / 2, -1 / 2],
  [-1 / 2, 0, 1 / 2, 0],
  [0, 2 / 2, 0, 0],
]);

/**
 * Uniform cubic B-spline: G = [p(i), p(i+1), p(i+2), p(i+3)]; approximates, does not interpolate.
 * The usual leading ⅙ is folded into the entries.
 */
export const B_SPLINE: Matrix4 = frozen([
  [-1 / 6, 3 / 6, -3 / 6, 1 / 6],
  [3 / 6, -6 / 6, 3 / 6, 0],
  [-3 / 6, 0, 3 / 6, 0],
  [1 / 6, 4 / 6, 1 / 6, 0],
]);

/**
 * The k-th derivative of the parameter row [t³ t² t 1] (k = 0…3), written into row[0..3].
 * Internal; shared by every matrix-form evaluator.
 */
export function parameterRow(t: number, order: number, row: Float64Array | number[]): void {
  switch (order) {
    case 0:
      row[0] = t * t * t; row[1] = t * t; row[2] = t; row[3] = 1;
      break;
    case 1:
      row[0] = 3 * t * t; row[1] = 2 * t; row[2] = 1; row[3] = 0;
      break;
    case 2:
      row[0] = 6 * t; row[1] = 2; row[2] = 0; row[3] = 0;
      break;
    default:
      row[0] = 6; row[1] = 0; row[2] = 0; row[3] = 0;
  }
}

const ROW = new Float64Array(4);

function weights(M: Matrix4, t: number, order: number, out: number[]): number[] {
  parameterRow(t, order, ROW);
  const r0 = ROW[0], r1 = ROW[1], r2 = ROW[2], r3 = ROW[3];
  for (let k = 0; k < 4; k++) out[k] = r0 * M[0][k] + r1 * M[1][k] + r2 * M[2][k] + r3 * M[3][k];
  return out;
}

/**
 * The 4 blending functions [t³ t² t 1] · M at t ∈ [0, 1] (clamped): weight k multiplies geometry
 * row k. For HERMITE these are H0…H3 for p0, p1, v0, v1.
 */
export function basisWeights(M: Matrix4, t: number, out: number[] = [0, 0, 0, 0]): number[] {
  assertMatrix4('M', M);
  assertFinite('t', t);
  return weights(M, clamp01(t), 0, out);
}

/** The order-th derivative (1, 2, 3) of the blending functions with respect to t ∈ [0, 1] (clamped). */
export function basisWeightsDerivative(M: Matrix4, t: number, order: DerivativeOrder, out: number[] = [0, 0, 0, 0]): number[] {
  assertMatrix4('M', M);
  assertFinite('t', t);
  assertOrder('order', order);
  return weights(M, clamp01(t), order, out);
}
