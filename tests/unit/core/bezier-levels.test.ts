import fc from 'fast-check';
import { CubicBezierCurve, Vector2 } from 'three';
import { describe, expect, it } from 'vitest';
import { BEZIER, bezierDerivative, cubicDerivative, deCasteljau, deCasteljauInto, deCasteljauLevelStart, splitBezier } from '../../../src/core';
import { pascal, points, prop, randomPoints, unit } from './helpers';

// d/dt of Σ C(n, i) tⁱ (1 − t)ⁿ⁻ⁱ Pᵢ, differentiated term by term (the product rule, written out here).
function bernsteinDerivative(P: number[][], t: number): number[] {
  const n = P.length - 1;
  const C = pascal(n);
  const d = (i: number) => C[i] * ((i > 0 ? i * t ** (i - 1) * (1 - t) ** (n - i) : 0) - (i < n ? (n - i) * t ** i * (1 - t) ** (n - i - 1) : 0));
  return P[0].map((_, j) => P.reduce((s, p, i) => s + d(i) * p[j], 0));
}

/** The packed levels unpacked with the documented layout. */
function unpack(out: Float64Array, n: number, dim: number): number[][][] {
  const levels: number[][][] = [];
  for (let r = 0; r < n; r++) {
    const start = deCasteljauLevelStart(n, r);
    levels.push(Array.from({ length: n - r }, (_, i) => Array.from(out.subarray((start + i) * dim, (start + i + 1) * dim))));
  }
  return levels;
}

describe('deCasteljauLevelStart', () => {
  it('counts the points of the levels before, and the whole construction at level = count', () => {
    for (let n = 1; n <= 11; n++) {
      const levels = deCasteljau(randomPoints(n, n, 2), 0.3);
      let before = 0;
      for (let r = 0; r < n; r++) {
        expect(deCasteljauLevelStart(n, r)).toBe(before);
        before += levels[r].length;
      }
      expect(deCasteljauLevelStart(n, n)).toBe(before);
      expect(before).toBe((n * (n + 1)) / 2);
    }
  });
  it('rejects a level past the construction', () => {
    expect(() => deCasteljauLevelStart(4, 5)).toThrow(/^level/);
    expect(() => deCasteljauLevelStart(0, 0)).toThrow(/^count/);
  });
});

describe('deCasteljauInto', () => {
  prop([fc.integer({ min: 1, max: 11 }).chain((n) => points(2, n)), unit])('packs exactly the levels of deCasteljau (any degree)', (P, t) => {
    const n = P.length;
    const out = new Float64Array(deCasteljauLevelStart(n, n) * 2);
    expect(deCasteljauInto(out, P, t)).toBe(out);
    const expected = deCasteljau(P, t);
    const got = unpack(out, n, 2);
    for (let r = 0; r < n; r++) expect(got[r].flat()).toBeVec(expected[r].flat(), 1e-12);
  });

  prop([points(3, 5), unit])('works in 3D and leaves the rest of a larger buffer alone', (P, t) => {
    const out = new Float64Array(15 * 3 + 4).fill(7);
    deCasteljauInto(out, P, t);
    expect(unpack(out, 5, 3)[4][0]).toBeVec(deCasteljau(P, t)[4][0], 1e-12);
    expect(Array.from(out.subarray(45))).toEqual([7, 7, 7, 7]);
  });

  it('the first and last point of every level are the control polygons of splitBezier', () => {
    const P = randomPoints(11, 7, 2);
    const out = deCasteljauInto(new Float64Array(28 * 2), P, 0.37);
    const levels = unpack(out, 7, 2);
    const [left, right] = splitBezier(P, 0.37);
    expect(levels.map((l) => l[0]).flat()).toBeVec(left.flat(), 1e-12);
    expect(levels.map((l) => l[l.length - 1]).reverse().flat()).toBeVec(right.flat(), 1e-12);
  });

  prop([fc.integer({ min: 2, max: 8 }).chain((n) => points(2, n)), unit, fc.constantFrom('level 0', 'level 0 reversed', 'the end, reversed')])(
    'aliasing: control points that are views into out (where level 0 goes, permuted, or where later levels go) give the same levels',
    (P, t, where) => {
      const n = P.length;
      const total = deCasteljauLevelStart(n, n);
      const expected = deCasteljau(P, t);
      const out = new Float64Array(total * 2);
      const slot = (i: number) => (where === 'level 0' ? i : where === 'level 0 reversed' ? n - 1 - i : total - 1 - i);
      const views = P.map((_, i) => out.subarray(2 * slot(i), 2 * slot(i) + 2));
      P.forEach((p, i) => views[i].set(p));
      deCasteljauInto(out, views, t);
      const got = unpack(out, n, 2);
      for (let r = 0; r < n; r++) expect(got[r].flat()).toBeVec(expected[r].flat(), 1e-12);
    },
  );

  it('repeated calls give the same result (nothing carried over in the scratch buffer)', () => {
    const P = randomPoints(3, 11, 2);
    const out = new Float64Array(66 * 2);
    deCasteljauInto(out, P, 0.5);
    const q = out.slice(130);
    deCasteljauInto(out, P, 0.5);
    expect(Array.from(out.subarray(130))).toEqual(Array.from(q));
  });

  it('rejects a short buffer, a plain array and t = NaN', () => {
    const P = [[0, 0], [1, 2], [3, 2], [4, 0]];
    expect(() => deCasteljauInto(new Float64Array(19), P, 0.5)).toThrow(/^out/);
    expect(() => deCasteljauInto([] as unknown as Float64Array, P, 0.5)).toThrow(/^out/);
    expect(() => deCasteljauInto(new Float64Array(20), P, NaN)).toThrow(/^t/);
    expect(() => deCasteljauInto(new Float64Array(20), [[0, 0], [1]], 0.5)).toThrow(/^points\[1\]/);
  });
});

describe('bezierDerivative', () => {
  prop([points(2, 4), unit])('cubic: equals [3t² 2t 1 0]·BEZIER·G', (P, t) => {
    expect(bezierDerivative(P, t)).toBeVec(cubicDerivative(BEZIER, P, t, 1), 1e-11);
  });

  prop([fc.integer({ min: 1, max: 11 }).chain((n) => points(2, n)), unit])('any degree: equals the term-by-term derivative of the Bernstein form', (P, t) => {
    expect(bezierDerivative(P, t)).toBeVec(bernsteinDerivative(P, t), 1e-9);
  });

  prop([fc.integer({ min: 2, max: 11 }).chain((n) => points(2, n))])("the end velocities are n(P1 − P0) and n(Pn − Pn−1): the slide's α is the degree", (P) => {
    const n = P.length - 1;
    expect(bezierDerivative(P, 0)).toBeVec([n * (P[1][0] - P[0][0]), n * (P[1][1] - P[0][1])], 1e-12);
    expect(bezierDerivative(P, 1)).toBeVec([n * (P[n][0] - P[n - 1][0]), n * (P[n][1] - P[n - 1][1])], 1e-12);
  });

  it('matches three.js CubicBezierCurve (its tangent, a finite difference, has our velocity\'s direction)', () => {
    const P = randomPoints(5, 4, 2);
    const curve = new CubicBezierCurve(...(P.map((p) => new Vector2(p[0], p[1])) as [Vector2, Vector2, Vector2, Vector2]));
    for (let k = 0; k <= 10; k++) {
      const v = bezierDerivative(P, k / 10);
      const tan = curve.getTangent(k / 10);
      const len = Math.hypot(v[0], v[1]);
      expect([v[0] / len, v[1] / len]).toBeVec([tan.x, tan.y], 1e-5);
    }
  });

  it('writes into out, which may alias a control point; a single point has zero velocity', () => {
    const P = [[0, 0], [1, 2], [3, 2], [4, 0]];
    expect(bezierDerivative(P, 0, P[1])).toBe(P[1]);
    expect(P[1]).toBeVec([3, 6]);
    expect(bezierDerivative([[2, 3]], 0.5)).toBeVec([0, 0]);
    expect(bezierDerivative([[0, 0], [0, 0], [0, 0]], 0.5)).toBeVec([0, 0]);
    expect(() => bezierDerivative([], 0.5)).toThrow(/^points/);
  });
});
