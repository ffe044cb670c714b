import { parameterRow } from './basis';
import type { DerivativeOrder, Matrix4, ReadonlyVec } from './types';
import { EPSILON } from './epsilon';
import { assertFinite, assertMatrix4, assertOrder, assertPoints, assertVector, clamp01, zeros } from './validate';

/**
 * Single cubic pieces. Convention everywhere: Q(t) = [t³ t² t 1] · M · G with M row-major as printed
 * in the lecture and G = 4 geometry vectors as rows; t ∈ [0, 1], values outside are clamped.
 */

/** Linear interpolation Q(t) = (1 − t)·p0 + t·p1, t ∈ [0, 1] (clamped). out may alias p0 or p1. */
export function lerp(p0: ReadonlyVec, p1: ReadonlyVec, t: number, out?: number[]): number[] {
  const dim = assertVector('p0', p0);
  assertVector('p1', p1, dim);
  assertFinite('t', t);
  const s = clamp01(t);
  const o = out ?? zeros(dim);
  // (1 − s)·a + s·b (not a + s·(b − a)) so both end points come out exact.
  for (let j = 0; j < dim; j++) o[j] = (1 - s) * p0[j] + s * p1[j];
  return o;
}

const ROW = new Float64Array(4);

function evaluate(M: Matrix4, G: readonly ReadonlyVec[], t: number, order: number, out: number[] | undefined): number[] {
  assertMatrix4('M', M);
  const dim = assertPoints('G', G, 4, 4);
  assertFinite('t', t);
  parameterRow(clamp01(t), order, ROW);
  const r0 = ROW[0], r1 = ROW[1], r2 = ROW[2], r3 = ROW[3];
  // Blending weights w = row · M, then Q = Σ w_k G_k (component-wise, so out may alias a G row).
  const w0 = r0 * M[0][0] + r1 * M[1][0] + r2 * M[2][0] + r3 * M[3][0];
  const w1 = r0 * M[0][1] + r1 * M[1][1] + r2 * M[2][1] + r3 * M[3][1];
  const w2 = r0 * M[0][2] + r1 * M[1][2] + r2 * M[2][2] + r3 * M[3][2];
  const w3 = r0 * M[0][3] + r1 * M[1][3] + r2 * M[2][3] + r3 * M[3][3];
  const g0 = G[0], g1 = G[1], g2 = G[2], g3 = G[3];
  const o = out ?? zeros(dim);
  for (let j = 0; j < dim; j++) o[j] = w0 * g0[j] + w1 * g1[j] + w2 * g2[j] + w3 * g3[j];
  return o;
}

/** Q(t) = [t³ t² t 1] · M · G for t ∈ [0, 1] (clamped). out may alias a row of G. */
export function cubicPoint(M: Matrix4, G: readonly ReadonlyVec[], t: number, out?: number[]): number[] {
  return evaluate(M, G, t, 0, out);
}

/** dᵏQ/dtᵏ for k = order ∈ {1, 2, 3}, e.g. Q'(t) = [3t² 2t 1 0] · M · G; t ∈ [0, 1] (clamped). */
export function cubicDerivative(M: Matrix4, G: readonly ReadonlyVec[], t: number, order: DerivativeOrder, out?: number[]): number[] {
  assertOrder('order', order);
  return evaluate(M, G, t, order, out);
}

/**
 * The power-form coefficients [a, b, c, d] = M · G, so that Q(t) = a t³ + b t² + c t + d.
 * out (4 vectors) may be G itself.
 */
export function powerCoefficients(M: Matrix4, G: readonly ReadonlyVec[], out?: number[][]): number[][] {
  assertMatrix4('M', M);
  const dim = assertPoints('G', G, 4, 4);
  const o = out ?? [zeros(dim), zeros(dim), zeros(dim), zeros(dim)];
  const g0 = G[0], g1 = G[1], g2 = G[2], g3 = G[3];
  for (let j = 0; j < dim; j++) {
    const x0 = g0[j], x1 = g1[j], x2 = g2[j], x3 = g3[j];
    for (let r = 0; r < 4; r++) o[r][j] = M[r][0] * x0 + M[r][1] * x1 + M[r][2] * x2 + M[r][3] * x3;
  }
  return o;
}

/**
 * Hermite curve Q(t) = [t³ t² t 1] · HERMITE · [p0, p1, v0, v1], t ∈ [0, 1] (clamped):
 * Q(0) = p0, Q(1) = p1, Q'(0) = v0, Q'(1) = v1. out may alias any input.
 */
export function hermite(p0: ReadonlyVec, p1: ReadonlyVec, v0: ReadonlyVec, v1: ReadonlyVec, t: number, out?: number[]): number[] {
  const dim = assertVector('p0', p0);
  assertVector('p1', p1, dim);
  assertVector('v0', v0, dim);
  assertVector('v1', v1, dim);
  assertFinite('t', t);
  const s = clamp01(t);
  const s2 = s * s, s3 = s2 * s;
  // The columns of HERMITE, expanded: the blending functions of p0, p1, v0, v1.
  const h0 = 2 * s3 - 3 * s2 + 1;
  const h1 = -2 * s3 + 3 * s2;
  const h2 = s3 - 2 * s2 + s;
  const h3 = s3 - s2;
  const o = out ?? zeros(dim);
  for (let j = 0; j < dim; j++) o[j] = h0 * p0[j] + h1 * p1[j] + h2 * v0[j] + h3 * v1[j];
  return o;
}

/** The natural cubic through 4 points, as on the slide "Natural Cubic Curves". */
export interface NaturalCubic {
  /** The parameter values t1…t4 the curve passes through the points at. */
  readonly ts: readonly number[];
  /** T: row k is [t_k³ t_k² t_k 1], so [Q(t1); …; Q(t4)] = T · [a; b; c; d]. */
  readonly matrix: readonly (readonly number[])[];
  /** T⁻¹, so [a; b; c; d] = T⁻¹ · [Q(t1); …; Q(t4)] and Q(t) = [t³ t² t 1] · T⁻¹ · G. */
  readonly inverse: readonly (readonly number[])[];
  /** [a, b, c, d] with Q(t) = a t³ + b t² + c t + d. */
  readonly coefficients: readonly (readonly number[])[];
  /** Q(t) for t ∈ [min ts, max ts] (clamped). */
  point(t: number, out?: number[]): number[];
  /** dᵏQ/dtᵏ, order ∈ {1, 2, 3}, t ∈ [min ts, max ts] (clamped). */
  derivative(t: number, order: DerivativeOrder, out?: number[]): number[];
}

/** Inverse of a 4×4 matrix by Gauss–Jordan elimination with partial pivoting; null if singular. */
function invert4(A: readonly (readonly number[])[]): number[][] | null {
  const m = A.map((row, r) => [...row, ...[0, 1, 2, 3].map((c) => (c === r ? 1 : 0))]);
  let scale = 0;
  for (const row of A) for (const x of row) scale = Math.max(scale, Math.abs(x));
  for (let col = 0; col < 4; col++) {
    let pivot = col;
    for (let r = col + 1; r < 4; r++) if (Math.abs(m[r][col]) > Math.abs(m[pivot][col])) pivot = r;
    if (Math.abs(m[pivot][col]) <= EPSILON * Math.max(1, scale)) return null;
    [m[col], m[pivot]] = [m[pivot], m[col]];
    const p = m[col][col];
    for (let c = 0; c < 8; c++) m[col][c] /= p;
    for (let r = 0; r < 4; r++) {
      if (r === col) continue;
      const f = m[r][col];
      if (f !== 0) for (let c = 0; c < 8; c++) m[r][c] -= f * m[col][c];
    }
  }
  return m.map((row) => row.slice(4));
}

/**
 * The cubic Q(t) = a t³ + b t² + c t + d with Q(t_k) = points[k] for k = 1…4, solved by the matrix
 * inverse on the slide: [a; b; c; d] = T⁻¹ · [Q(t1); …; Q(t4)]. The ts must be distinct.
 */
export function naturalCubic(points: readonly ReadonlyVec[], ts: ArrayLike<number>): NaturalCubic {
  const dim = assertPoints('points', points, 4, 4);
  assertVector('ts', ts, 4);
  const tv = Array.from(ts);
  const matrix = tv.map((t) => [t * t * t, t * t, t, 1]);
  for (let i = 0; i < 4; i++) {
    for (let k = i + 1; k < 4; k++) {
      if (Math.abs(tv[i] - tv[k]) <= EPSILON * Math.max(1, Math.abs(tv[i]))) {
        throw new RangeError(`ts must be 4 distinct values, got t${i + 1} = t${k + 1} = ${tv[i]}`);
      }
    }
  }
  const inverse = invert4(matrix);
  if (inverse === null) throw new RangeError('ts must be distinct enough for T to be invertible');
  const coefficients = [0, 1, 2, 3].map((r) => {
    const row = zeros(dim);
    for (let j = 0; j < dim; j++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += inverse[r][k] * points[k][j];
      row[j] = s;
    }
    return row;
  });
  const lo = Math.min(...tv), hi = Math.max(...tv);
  const [a, b, c, d] = coefficients;
  const clamp = (t: number) => (t < lo ? lo : t > hi ? hi : t);
  return {
    ts: tv,
    matrix,
    inverse,
    coefficients,
    point(t: number, out?: number[]): number[] {
      assertFinite('t', t);
      const s = clamp(t);
      const o = out ?? zeros(dim);
      for (let j = 0; j < dim; j++) o[j] = ((a[j] * s + b[j]) * s + c[j]) * s + d[j];
      return o;
    },
    derivative(t: number, order: DerivativeOrder, out?: number[]): number[] {
      assertFinite('t', t);
      assertOrder('order', order);
      const s = clamp(t);
      const o = out ?? zeros(dim);
      for (let j = 0; j < dim; j++) {
        o[j] = order === 1 ? (3 * a[j] * s + 2 * b[j]) * s + c[j] : order === 2 ? 6 * a[j] * s + 2 * b[j] : 6 * a[j];
      }
      return o;
    },
  };
}
