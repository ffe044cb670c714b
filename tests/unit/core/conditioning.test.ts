import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { conditionNumber, naturalCubic } from '../../../src/core';
import { coord, prop, uniform } from './helpers';

/** The matrix T of the slide "Constraints on the Cubics": row k is [t_k³ t_k² t_k 1]. */
const powers = (ts: number[]) => ts.map((t) => [t ** 3, t ** 2, t, 1]);
const transpose = (A: number[][]) => A[0].map((_, c) => A.map((row) => row[c]));

describe('conditionNumber', () => {
  it('is 1 for the identity and for a permutation', () => {
    expect(conditionNumber([[1, 0, 0], [0, 1, 0], [0, 0, 1]])).toBe(1);
    expect(conditionNumber([[0, 1], [1, 0]], 1)).toBe(1);
  });

  it('a diagonal matrix: the ratio of its largest to its smallest entry', () => {
    expect(conditionNumber([[1, 0, 0], [0, 1e-3, 0], [0, 0, 1e3]])).toBeVec(1e6);
  });

  it('[[1, 2], [3, 4]] by hand: ‖A‖∞ = 7, A⁻¹ = [[−2, 1], [3/2, −1/2]], ‖A⁻¹‖∞ = 3, κ∞ = 21; ‖A‖₁ = 6, ‖A⁻¹‖₁ = 7/2, κ₁ = 21', () => {
    expect(conditionNumber([[1, 2], [3, 4]])).toBeVec(21);
    expect(conditionNumber([[1, 2], [3, 4]], 1)).toBeVec(21);
  });

  // T for t = 0, 1/3, 2/3, 1. Its inverse holds the power coefficients of the Lagrange polynomials
  // (columns) — L₀ = −9/2 t³ + 9t² − 11/2 t + 1, L₁ = 27/2 t³ − 45/2 t² + 9t, L₂ = −27/2 t³ + 18t² − 9/2 t,
  // L₃ = 9/2 t³ − 9/2 t² + t — so by hand: ‖T‖∞ = 4 (the row of t = 1), ‖T⁻¹‖∞ = 9 + 45/2 + 18 + 9/2 = 54
  // (the t² row), κ∞ = 216; ‖T‖₁ = 4 (the column of ones), ‖T⁻¹‖₁ = 45 (L₁'s column), κ₁ = 180.
  it('the slide’s matrix T for t = 0, 1/3, 2/3, 1: κ∞ = 216 and κ₁ = 180, worked by hand', () => {
    const T = powers([0, 1 / 3, 2 / 3, 1]);
    expect(conditionNumber(T)).toBeVec(216, 1e-12);
    expect(conditionNumber(T, 1)).toBeVec(180, 1e-12);
    expect(conditionNumber(T, 'inf')).toBeVec(216, 1e-12);
  });

  it('the 3 × 3 and 4 × 4 Hilbert matrices: κ∞ = 748 and 28375 (published values, e.g. Higham, Accuracy and Stability of Numerical Algorithms)', () => {
    const hilbert = (n: number) => Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, k) => 1 / (i + k + 1)));
    expect(conditionNumber(hilbert(3))).toBeVec(748, 1e-9);
    expect(conditionNumber(hilbert(4))).toBeVec(28375, 1e-9);
  });

  it('grows like 1/δ as two parameter values t₂, t₃ = t₂ + δ come together, and is infinite when they meet', () => {
    const k = [1e-2, 1e-3, 1e-4].map((d) => conditionNumber(powers([0, 0.5 - d, 0.5, 1])));
    expect(k[1] / k[0]).toBeGreaterThan(9);
    expect(k[1] / k[0]).toBeLessThan(11);
    expect(k[2] / k[1]).toBeGreaterThan(9);
    expect(k[2] / k[1]).toBeLessThan(11);
    expect(conditionNumber(powers([0, 0.5, 0.5, 1]))).toBe(Infinity);
    expect(conditionNumber([[1, 2], [2, 4]])).toBe(Infinity);
    expect(conditionNumber([[0, 0], [0, 0]])).toBe(Infinity);
    // Singular in exact arithmetic, but elimination in floating point leaves a pivot of rounding noise
    // (~1e-16), not an exact 0: still Infinity, not a meaningless 1e16.
    expect(conditionNumber([[1, 2, 3], [4, 5, 6], [7, 8, 9]])).toBe(Infinity);
    expect(conditionNumber([[0.1, 0.2], [0.3, 0.6]])).toBe(Infinity);
  });

  const matrix = fc.array(fc.array(coord, { minLength: 3, maxLength: 3 }), { minLength: 3, maxLength: 3 });
  prop([matrix, uniform(0.1, 100)])('κ ≥ 1, κ(cA) = κ(A), and κ₁(A) = κ∞(Aᵀ)', (A, c) => {
    const k = conditionNumber(A);
    fc.pre(Number.isFinite(k) && k < 1e10);
    expect(k).toBeGreaterThanOrEqual(1 - 1e-12);
    expect(conditionNumber(A.map((row) => row.map((x) => c * x)))).toBeVec(k, 1e-6);
    expect(conditionNumber(A, 1)).toBeVec(conditionNumber(transpose(A)), 1e-6);
  });

  prop([fc.array(uniform(0.1, 0.4), { minLength: 3, maxLength: 3 })])('κ(T) = κ(T⁻¹), with T⁻¹ from naturalCubic', (gaps) => {
    const ts = [0, gaps[0], gaps[0] + gaps[1], gaps[0] + gaps[1] + gaps[2]];
    const curve = naturalCubic([[0], [1], [2], [3]], ts);
    const inverse = curve.inverse.map((row) => [...row]);
    expect(conditionNumber(inverse)).toBeVec(conditionNumber(powers(ts)), 1e-8);
  });

  it('rejects a non-square matrix and an unknown norm', () => {
    expect(() => conditionNumber([[1, 2, 3], [4, 5, 6]])).toThrow(/^A\[0\] must have 2 components/);
    expect(() => conditionNumber([])).toThrow(/^A must be a square matrix/);
    expect(() => conditionNumber([[1, NaN], [0, 1]])).toThrow(/^A\[0\]\[1\]/);
    expect(() => conditionNumber([[1]], 2 as 1)).toThrow(/^norm must be 1 or 'inf'/);
  });
});
