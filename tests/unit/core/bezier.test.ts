import fc from 'fast-check';
import { CubicBezierCurve3, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { BEZIER, bernstein, bezierPoint, cubicPoint, deCasteljau, splitBezier } from '../../../src/core';
import { pascal, points, prop, randomPoints, uniform, unit } from './helpers';

// Bernstein-form evaluation written out in the test: Σ C(n, i) tⁱ (1 − t)ⁿ⁻ⁱ Pᵢ.
function bernsteinForm(P: number[][], t: number): number[] {
  const n = P.length - 1;
  const C = pascal(n);
  return P[0].map((_, j) => P.reduce((s, p, i) => s + C[i] * t ** i * (1 - t) ** (n - i) * p[j], 0));
}

// Bernstein polynomials in log space, an independent route to the same numbers:
// log Bᵢ,ₙ(t) = Σₖ₌₁ⁱ log((n − i + k)/k) + i log t + (n − i) log(1 − t), for 0 < t < 1.
function bernsteinLog(n: number, i: number, t: number): number {
  let logC = 0;
  for (let k = 1; k <= i; k++) logC += Math.log(n - i + k) - Math.log(k);
  return Math.exp(logC + i * Math.log(t) + (n - i) * Math.log1p(-t));
}

// C(n, i) exactly, in BigInt arithmetic (each partial product C(n − i + k, k) is an integer).
function binomialExact(n: number, i: number): number {
  let c = 1n;
  for (let k = 1; k <= i; k++) c = (c * BigInt(n - i + k)) / BigInt(k);
  return Number(c);
}

describe('bernstein', () => {
  it('has the closed forms of the cubic form slide', () => {
    const t = 0.3;
    expect([0, 1, 2, 3].map((i) => bernstein(3, i, t))).toBeVec([(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t * t * (1 - t), t ** 3]);
  });

  prop([fc.integer({ min: 0, max: 20 }), unit])('sums to 1 over i = 0…n and is non-negative', (n, t) => {
    let sum = 0;
    for (let i = 0; i <= n; i++) {
      const b = bernstein(n, i, t);
      expect(b).toBeGreaterThanOrEqual(0);
      sum += b;
    }
    expect(sum).toBeVec(1, 1e-12);
  });

  it('matches Pascal\'s triangle at degree 10 and is 0 outside 0…n', () => {
    const C = pascal(10);
    for (let i = 0; i <= 10; i++) expect(bernstein(10, i, 0.5)).toBeVec(C[i] / 1024);
    expect(bernstein(3, -1, 0.5)).toBe(0);
    expect(bernstein(3, 4, 0.5)).toBe(0);
    expect(bernstein(0, 0, 0.7)).toBe(1);
  });

  it('at t = ½ equals C(n, i)/2ⁿ with C(n, i) exact (BigInt), to 2e-13, up to n = 1000', () => {
    // Powers of ½ are exact, so only the binomial's rounding shows: ≤ 2·min(i, n − i) roundings.
    for (const n of [20, 200, 1000]) {
      for (let i = 0; i <= n; i++) expect((bernstein(n, i, 0.5) * 2 ** n) / binomialExact(n, i)).toBeVec(1, 2e-13);
    }
  });

  it('matches the log-space computation to 1e-11 (relative) at degrees 200 and 1000, down to 1e-300', () => {
    // Including values where tⁱ or (1 − t)ⁿ⁻ⁱ alone underflows although Bᵢ,ₙ(t) does not (C(n, i) ≤ 1e299).
    for (const n of [200, 1000]) {
      for (const t of [0.02, 0.37, 0.5, 0.81, 0.999]) {
        for (let i = 0; i <= n; i++) {
          const reference = bernsteinLog(n, i, t);
          if (reference >= 1e-300) expect(bernstein(n, i, t) / reference).toBeVec(1, 1e-11);
        }
      }
    }
  });
});

describe('De Casteljau, Bernstein and matrix form agree', () => {
  prop([points(3, 4), unit])('cubic: De Casteljau = Bernstein = [t³ t² t 1]·BEZIER·G to 1e-12', (P, t) => {
    const reference = bernsteinForm(P, t);
    expect(bezierPoint(P, t)).toBeVec(reference, 1e-12);
    expect(deCasteljau(P, t)[3][0]).toBeVec(reference, 1e-12);
    expect(cubicPoint(BEZIER, P, t)).toBeVec(reference, 1e-12);
  });

  prop([points(2, 11), unit])('degree 10: De Casteljau agrees with Bernstein', (P, t) => {
    expect(bezierPoint(P, t)).toBeVec(bernsteinForm(P, t), 1e-12);
  });

  prop([fc.integer({ min: 1, max: 12 }).chain((n) => points(2, n)), unit])('any degree: interpolates the end points and equals Bernstein', (P, t) => {
    expect(bezierPoint(P, 0)).toBeVec(P[0]);
    expect(bezierPoint(P, 1)).toBeVec(P[P.length - 1]);
    expect(bezierPoint(P, t)).toBeVec(bernsteinForm(P, t), 1e-12);
  });

  it('matches three.js CubicBezierCurve3', () => {
    const P = randomPoints(7, 4, 3);
    const curve = new CubicBezierCurve3(...(P.map((p) => new Vector3(...p)) as [Vector3, Vector3, Vector3, Vector3]));
    for (let k = 0; k <= 20; k++) {
      const v = curve.getPoint(k / 20);
      expect(bezierPoint(P, k / 20)).toBeVec([v.x, v.y, v.z], 1e-12);
    }
  });
});

describe('deCasteljau levels', () => {
  it('level 0 copies the points, level r has n + 1 − r points, each a lerp of the level above', () => {
    const P = [[0, 0], [1, 2], [3, 2], [4, 0]];
    const levels = deCasteljau(P, 0.25);
    expect(levels.map((l) => l.length)).toEqual([4, 3, 2, 1]);
    expect(levels[0]).toEqual(P);
    expect(levels[0][0]).not.toBe(P[0]);
    expect(levels[1].flat()).toBeVec([0.25, 0.5, 1.5, 2, 3.25, 1.5]);
    expect(levels[2].flat()).toBeVec([0.5625, 0.875, 1.9375, 1.875]);
    expect(levels[3][0]).toBeVec([0.90625, 1.125]);
  });
});

describe('splitBezier', () => {
  prop([points(3, 4), uniform(0.05, 0.95), unit])('the halves reproduce the curve on [0, t] and [t, 1]', (P, t, s) => {
    const [left, right] = splitBezier(P, t);
    expect(left.length).toBe(4);
    expect(right.length).toBe(4);
    expect(bezierPoint(left, s)).toBeVec(bernsteinForm(P, s * t), 1e-11);
    expect(bezierPoint(right, s)).toBeVec(bernsteinForm(P, t + s * (1 - t)), 1e-11);
  });

  prop([fc.constantFrom(1, 2, 3, 7, 10).chain((n) => points(2, n + 1)), unit, unit])(
    'any degree (1, 2, 3, 7, 10): same degree, the halves trace Q on [0, t] and [t, 1] and share the split point',
    (P, t, s) => {
      const [left, right] = splitBezier(P, t);
      expect(left.length).toBe(P.length);
      expect(right.length).toBe(P.length);
      expect(left[0]).toBeVec(P[0]);
      expect(right[right.length - 1]).toBeVec(P[P.length - 1]);
      expect(left[left.length - 1]).toBeVec(right[0]);
      expect(bezierPoint(left, s)).toBeVec(bernsteinForm(P, s * t), 1e-11);
      expect(bezierPoint(right, s)).toBeVec(bernsteinForm(P, t + s * (1 - t)), 1e-11);
    },
  );
});

describe('bezierPoint out and degenerate input', () => {
  it('writes into out, which may alias a control point', () => {
    const P = [[0, 0], [1, 2], [3, 2], [4, 0]];
    expect(bezierPoint(P, 0.25, P[0])).toBe(P[0]);
    expect(P[0]).toBeVec([0.90625, 1.125]);
  });

  it('coincident control points, one point, t outside [0, 1]', () => {
    expect(bezierPoint([[1, 1], [1, 1], [1, 1], [1, 1]], 0.4)).toBeVec([1, 1]);
    expect(bezierPoint([[2, 3]], 0.4)).toBeVec([2, 3]);
    expect(bezierPoint([[0, 0], [0, 0], [4, 0], [4, 0]], 0.5)).toBeVec([2, 0]);
    expect(bezierPoint([[0, 0], [1, 2], [3, 2], [4, 0]], -1)).toBeVec([0, 0]);
    expect(bezierPoint([[0, 0], [1, 2], [3, 2], [4, 0]], 2)).toBeVec([4, 0]);
  });

  it('a degree-200 curve equals the Bernstein sum Σ Bᵢ,₂₀₀(t) Pᵢ (log-space Bᵢ) to 1e-11', () => {
    // De Casteljau's rounding error is ≲ n·ε·Σ Bᵢ|Pᵢ| ≈ 200 · 1.1e-16 · 10 ≈ 2e-13; the reference's ≈ 1e-13.
    const P = randomPoints(3, 201, 2);
    expect(bezierPoint(P, 0)).toEqual(P[0]);
    expect(bezierPoint(P, 1)).toEqual(P[200]);
    for (const t of [0.01, 0.2, 0.37, 0.5, 0.77, 0.93, 0.999]) {
      const sum = [0, 1].map((j) => P.reduce((s, p, i) => s + bernsteinLog(200, i, t) * p[j], 0));
      expect(bezierPoint(P, t)).toBeVec(sum, 1e-11);
    }
  });
});
