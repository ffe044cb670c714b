import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bSpline, bSplineBasis } from '../../../src/core';
import { points, prop, randomPoints } from './helpers';

/**
 * Cox–de Boor recursion on the integer knots 0, 1, 2, …: N_{j,0}(x) = [j ≤ x < j + 1],
 * N_{j,k}(x) = (x − j)/k · N_{j,k−1}(x) + (j + k + 1 − x)/k · N_{j+1,k−1}(x). The cubic N_{j,3} lives on
 * [j, j + 4]. Independent of the matrix form the library uses.
 */
function coxDeBoor(j: number, k: number, x: number): number {
  if (k === 0) return j <= x && x < j + 1 ? 1 : 0;
  return ((x - j) / k) * coxDeBoor(j, k - 1, x) + ((j + k + 1 - x) / k) * coxDeBoor(j + 1, k - 1, x);
}

/** Open uniform B-spline of `count` points: segment s uses P_s … P_{s+3}, so Nᵢ(u) = N_{i,3}(u + 3). */
function openReference(count: number, i: number, u: number): number {
  const segs = count - 3;
  // The right end u = segs belongs to the last segment (half-open intervals would give 0 there).
  const x = Math.min(u, segs - 1e-12) + 3;
  return coxDeBoor(i, 3, x);
}

/** Closed: segment s uses P_{s−1} … P_{s+2}; Nᵢ(u) = Σ_m N_{0,3}(u − i + 2 + m·count), periodic. */
function closedReference(count: number, i: number, u: number): number {
  let sum = 0;
  for (let m = -3; m <= 3; m++) sum += coxDeBoor(0, 3, u - i + 2 + m * count);
  return sum;
}

const u8 = fc.double({ min: 0, max: 8, noNaN: true });

describe('bSplineBasis (uniform cubic B-spline basis functions)', () => {
  prop([fc.integer({ min: 0, max: 10 }), u8])('open, 11 points: equals the Cox–de Boor recursion', (i, u) => {
    expect(bSplineBasis(11, i, u)).toBeVec(openReference(11, i, u), 1e-12);
  });

  prop([fc.integer({ min: 0, max: 10 }), fc.double({ min: 0, max: 11, noNaN: true })])('closed, 11 points: equals the periodic Cox–de Boor sum', (i, u) => {
    expect(bSplineBasis(11, i, u, { closed: true })).toBeVec(closedReference(11, i, u), 1e-12);
  });

  it('has the cardinal values 1/6, 2/3, 1/6 at the knots and 1/48, 23/48 at the half knots', () => {
    // N₅ of 11 points (segments 2 … 5 use P5) lives on [2, 6] and peaks at its middle knot u = 4.
    expect([2, 3, 4, 5, 6].map((u) => bSplineBasis(11, 5, u))).toBeVec([0, 1 / 6, 2 / 3, 1 / 6, 0], 1e-15);
    expect([2.5, 3.5, 4.5, 5.5].map((u) => bSplineBasis(11, 5, u))).toBeVec([1 / 48, 23 / 48, 23 / 48, 1 / 48], 1e-15);
    // P0 of an open curve only reaches into the first segment.
    expect([0, 0.5, 1, 2].map((u) => bSplineBasis(11, 0, u))).toBeVec([1 / 6, 1 / 48, 0, 0], 1e-15);
  });

  prop([fc.integer({ min: 4, max: 14 }), fc.boolean(), fc.double({ min: -3, max: 20, noNaN: true })])('is non-negative and sums to 1 (partition of unity)', (count, closed, u) => {
    let sum = 0;
    for (let i = 0; i < count; i++) {
      const w = bSplineBasis(count, i, u, { closed });
      expect(w).toBeGreaterThanOrEqual(-1e-15);
      sum += w;
    }
    expect(sum).toBeVec(1, 1e-12);
  });

  prop([points(2, 11), fc.boolean(), fc.double({ min: 0, max: 11, noNaN: true })])('Σ Nᵢ(u) Pᵢ is the curve bSpline draws', (P, closed, u) => {
    const q = [0, 0];
    for (let i = 0; i < 11; i++) {
      const w = bSplineBasis(11, i, u, { closed });
      q[0] += w * P[i][0];
      q[1] += w * P[i][1];
    }
    expect(q).toBeVec(bSpline(P, { closed }).point(u), 1e-9);
  });

  it('local support: open Nᵢ vanishes outside [i − 3, i + 1], closed outside [i − 2, i + 2] mod count', () => {
    for (let i = 0; i < 11; i++) {
      for (let k = 0; k <= 80; k++) {
        const u = k / 10;
        if (u <= i - 3 || u >= i + 1) expect(bSplineBasis(11, i, u)).toBe(0);
        else expect(bSplineBasis(11, i, u)).toBeGreaterThan(0);
      }
    }
    // Closed, P0: the support wraps around u = 0 ≡ 11: [9, 11] ∪ [0, 2].
    const loop = { closed: true };
    expect(bSplineBasis(11, 0, 9)).toBe(0);
    for (const u of [9.5, 10, 10.9, 0, 1, 1.5]) expect(bSplineBasis(11, 0, u, loop)).toBeGreaterThan(0);
    for (const u of [2, 3, 5, 8, 9]) expect(bSplineBasis(11, 0, u, loop)).toBe(0);
    expect(bSplineBasis(11, 0, 11, loop)).toBe(bSplineBasis(11, 0, 0, loop));
    expect(bSplineBasis(11, 0, -1, loop)).toBe(bSplineBasis(11, 0, 10, loop));
  });

  it('a three-point loop: every segment uses one point twice, and the weights still sum to 1', () => {
    const P = randomPoints(2, 3, 2);
    for (const u of [0, 0.3, 1.7, 2.9]) {
      const w = [0, 1, 2].map((i) => bSplineBasis(3, i, u, { closed: true }));
      expect(w[0] + w[1] + w[2]).toBeVec(1, 1e-12);
      expect([0, 1].map((j) => w.reduce((s, x, i) => s + x * P[i][j], 0))).toBeVec(bSpline(P, { closed: true }).point(u), 1e-12);
    }
  });

  it('rejects bad input with the argument\'s name', () => {
    expect(() => bSplineBasis(3, 0, 0.5)).toThrow(/^count/);
    expect(() => bSplineBasis(11, 11, 0.5)).toThrow(/^index/);
    expect(() => bSplineBasis(11, 0, NaN)).toThrow(/^u/);
    expect(() => bSplineBasis(11, 0, 0.5, { closed: 1 as unknown as boolean })).toThrow(/^options\.closed/);
    expect(() => bSplineBasis(11, 0, 0.5, null as unknown as object)).toThrow(/^options/);
  });
});
