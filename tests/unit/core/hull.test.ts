import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bSpline, bezierPoint, catmullRom, convexHull, insideConvex, naturalSpline, segmentsMovedBy } from '../../../src/core';
import { points, prop, unit } from './helpers';

describe('convexHull', () => {
  it('finds the corners of a square with interior, edge and repeated points, counter-clockwise', () => {
    const hull = convexHull([[0, 0], [2, 0], [2, 2], [0, 2], [1, 1], [1, 0], [2, 2], [0.5, 1.5]]);
    expect(hull).toEqual([[0, 0], [2, 0], [2, 2], [0, 2]]);
  });
  it('returns the distinct points when there are fewer than three, and a segment for collinear points', () => {
    expect(convexHull([])).toEqual([]);
    expect(convexHull([[1, 1], [1, 1]])).toEqual([[1, 1]]);
    expect(convexHull([[0, 0], [1, 1], [2, 2], [3, 3]])).toEqual([[0, 0], [3, 3]]);
  });
  prop([points(2, 3, 12)])('contains every input point, and every hull vertex is an input point', (ps) => {
    const hull = convexHull(ps);
    for (const p of ps) expect(insideConvex(hull, p, 1e-9)).toBe(true);
    for (const h of hull) expect(ps.some((p) => p[0] === h[0] && p[1] === h[1])).toBe(true);
  });
  prop([points(2, 2, 11), unit])('a Bezier curve stays inside the hull of its control points', (ps, t) => {
    expect(insideConvex(convexHull(ps), bezierPoint(ps, t), 1e-9)).toBe(true);
  });
  it('insideConvex rejects a point outside, beyond the tolerance', () => {
    const sq = convexHull([[0, 0], [1, 0], [1, 1], [0, 1]]);
    expect(insideConvex(sq, [1.01, 0.5])).toBe(false);
    expect(insideConvex(sq, [1.01, 0.5], 0.02)).toBe(true);
    expect(insideConvex([[0, 0], [2, 0]], [1, 0.001], 0.01)).toBe(true);
    expect(insideConvex([[0, 0], [2, 0]], [1, 0.1], 0.01)).toBe(false);
  });
});

describe('segmentsMovedBy (local control)', () => {
  const pts = Array.from({ length: 11 }, (_, i) => [i, Math.sin(i)]);
  it('a uniform cubic B-spline segment depends on 4 points: moving Pᵢ changes segments i−3 … i', () => {
    // Open B-spline: segment s uses P_s … P_{s+3} (the lecture's local control).
    expect(segmentsMovedBy((p) => bSpline(p), pts, 0)).toEqual([0]);
    expect(segmentsMovedBy((p) => bSpline(p), pts, 5)).toEqual([2, 3, 4, 5]);
    expect(segmentsMovedBy((p) => bSpline(p), pts, 10)).toEqual([7]);
    expect(segmentsMovedBy((p) => bSpline(p, { closed: true }), pts, 0)).toEqual([0, 1, 9, 10]);
  });
  it('uniform Catmull-Rom: a point moves the two segments beside it and one more on each side', () => {
    expect(segmentsMovedBy((p) => catmullRom(p, { ends: 'none' }), pts, 5)).toEqual([2, 3, 4, 5]);
    expect(segmentsMovedBy((p) => catmullRom(p, { ends: 'duplicate' }), pts, 0)).toEqual([0, 1]);
  });
  it('the natural spline has global control: every segment moves', () => {
    expect(segmentsMovedBy((p) => naturalSpline(p), pts, 5)).toEqual([...Array(10).keys()]);
  });
  it('rejects a bad index', () => {
    expect(() => segmentsMovedBy((p) => bSpline(p), pts, 11)).toThrow(/^index/);
    fc.assert(fc.property(fc.integer({ min: 0, max: 10 }), (i) => segmentsMovedBy((p) => bSpline(p), pts, i).length <= 4));
  });
});
