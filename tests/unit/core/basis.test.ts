import { describe, expect, it } from 'vitest';
import { BEZIER, B_SPLINE, CATMULL_ROM, HERMITE, basisWeights, basisWeightsDerivative } from '../../../src/core';
import { prop, unit } from './helpers';

// Matrices multiplied out by hand in the tests, independently of the library.
function matmul(A: readonly (readonly number[])[], B: readonly (readonly number[])[]): number[][] {
  return A.map((row) => B[0].map((_, c) => row.reduce((s, x, k) => s + x * B[k][c], 0)));
}

describe('basis matrices reproduce the lecture', () => {
  it('HERMITE is the matrix printed on "Hermite Interpolation"', () => {
    expect(HERMITE.flat()).toBeVec([2, -2, 1, 1, -3, 3, -2, -1, 0, 0, 1, 0, 1, 0, 0, 0]);
  });

  it('HERMITE inverts the constraint matrix [p0; p1; v0; v1] = C · [a; b; c; d] of the slide', () => {
    const C = [
      [0, 0, 0, 1],
      [1, 1, 1, 1],
      [0, 0, 1, 0],
      [3, 2, 1, 0],
    ];
    expect(matmul(HERMITE, C).flat()).toBeVec([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    expect(matmul(C, HERMITE).flat()).toBeVec([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  });

  it('BEZIER is the matrix printed on "Bezier – Matrix Form"', () => {
    expect(BEZIER.flat()).toBeVec([-1, 3, -3, 1, 3, -6, 3, 0, -3, 3, 0, 0, 1, 0, 0, 0]);
  });

  it('CATMULL_ROM is ½·[−1 3 −3 1; 2 −5 4 −1; −1 0 1 0; 0 2 0 0] as printed', () => {
    const printed = [-1, 3, -3, 1, 2, -5, 4, -1, -1, 0, 1, 0, 0, 2, 0, 0];
    expect(CATMULL_ROM.flat()).toBeVec(printed.map((x) => x / 2));
  });

  it('CATMULL_ROM = HERMITE · (the slide\'s tangent matrix), as derived in the lecture', () => {
    const tangents = [
      [0, 1, 0, 0],
      [0, 0, 1, 0],
      [-1 / 2, 0, 1 / 2, 0],
      [0, -1 / 2, 0, 1 / 2],
    ];
    expect(matmul(HERMITE, tangents).flat()).toBeVec(CATMULL_ROM.flat());
  });

  it('B_SPLINE is ⅙·[−1 3 −3 1; 3 −6 3 0; −3 0 3 0; 1 4 1 0] (Foley et al., uniform cubic B-spline)', () => {
    const standard = [-1, 3, -3, 1, 3, -6, 3, 0, -3, 0, 3, 0, 1, 4, 1, 0];
    expect(B_SPLINE.flat()).toBeVec(standard.map((x) => x / 6));
  });

  it('the constants are frozen', () => {
    expect(Object.isFrozen(HERMITE)).toBe(true);
    expect(Object.isFrozen(HERMITE[0])).toBe(true);
    expect(() => {
      (BEZIER[0] as number[])[0] = 5;
    }).toThrow(TypeError);
  });
});

describe('basisWeights', () => {
  prop([unit])('Hermite blending functions are the textbook H0…H3', (t) => {
    expect(basisWeights(HERMITE, t)).toBeVec([2 * t ** 3 - 3 * t ** 2 + 1, -2 * t ** 3 + 3 * t ** 2, t ** 3 - 2 * t ** 2 + t, t ** 3 - t ** 2]);
  });

  prop([unit])('Bezier blending functions are the cubic Bernstein polynomials', (t) => {
    expect(basisWeights(BEZIER, t)).toBeVec([(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t ** 2 * (1 - t), t ** 3]);
  });

  prop([unit])('B-spline blending functions are the uniform cubic B-spline basis, non-negative', (t) => {
    const w = basisWeights(B_SPLINE, t);
    expect(w).toBeVec([(1 - t) ** 3 / 6, (3 * t ** 3 - 6 * t ** 2 + 4) / 6, (-3 * t ** 3 + 3 * t ** 2 + 3 * t + 1) / 6, t ** 3 / 6]);
    // Non-negative up to rounding: the matrix form cancels near t = 1 (e.g. −3e-17 for (1 − t)³/6 ≈ 0).
    for (const x of w) expect(x).toBeGreaterThanOrEqual(-1e-15);
  });

  prop([unit])('Bezier, B-spline and Catmull-Rom weights sum to 1 (partition of unity)', (t) => {
    for (const M of [BEZIER, B_SPLINE, CATMULL_ROM]) expect(basisWeights(M, t).reduce((a, b) => a + b, 0)).toBeVec(1);
  });

  prop([unit])('Hermite: the point weights sum to 1 (translation invariance)', (t) => {
    const w = basisWeights(HERMITE, t);
    expect(w[0] + w[1]).toBeVec(1);
  });

  prop([unit])('derivatives match the differentiated closed forms of H0…H3', (t) => {
    expect(basisWeightsDerivative(HERMITE, t, 1)).toBeVec([6 * t * t - 6 * t, -6 * t * t + 6 * t, 3 * t * t - 4 * t + 1, 3 * t * t - 2 * t]);
    expect(basisWeightsDerivative(HERMITE, t, 2)).toBeVec([12 * t - 6, -12 * t + 6, 6 * t - 4, 6 * t - 2]);
    expect(basisWeightsDerivative(HERMITE, t, 3)).toBeVec([12, -12, 6, 6]);
  });

  prop([unit])('derivative weights of any partition of unity sum to 0', (t) => {
    for (const order of [1, 2, 3] as const) {
      expect(basisWeightsDerivative(B_SPLINE, t, order).reduce((a, b) => a + b, 0)).toBeVec(0);
    }
  });

  it('writes into out and returns it; clamps t to [0, 1]', () => {
    const out = [9, 9, 9, 9];
    expect(basisWeights(BEZIER, 2, out)).toBe(out);
    expect(out).toBeVec([0, 0, 0, 1]);
    expect(basisWeights(BEZIER, -1)).toBeVec([1, 0, 0, 0]);
  });

  it('Hermite weights at the ends select p0 / p1, their derivatives v0 / v1', () => {
    expect(basisWeights(HERMITE, 0)).toBeVec([1, 0, 0, 0]);
    expect(basisWeights(HERMITE, 1)).toBeVec([0, 1, 0, 0]);
    expect(basisWeightsDerivative(HERMITE, 0, 1)).toBeVec([0, 0, 1, 0]);
    expect(basisWeightsDerivative(HERMITE, 1, 1)).toBeVec([0, 0, 0, 1]);
  });
});
