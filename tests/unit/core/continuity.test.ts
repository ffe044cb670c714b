import { describe, expect, it } from 'vitest';
import { bSpline, bezierSpline, catmullRom, continuity, hermiteSpline } from '../../../src/core';
import { randomPoints } from './helpers';

describe('continuity', () => {
  it('reports C¹ (not C²) for a uniform Catmull-Rom joint', () => {
    const c = catmullRom([[0, 0], [1, 2], [3, 3], [4, 0], [6, 1]]);
    const r = continuity(c, 2);
    expect(r).toMatchObject({ c0: true, c1: true, c2: false, g1: true });
    expect(r.jumps.position).toBeVec(0);
    expect(r.jumps.velocity).toBeVec(0);
    expect(r.jumps.tangentAngle).toBeVec(0);
    // Q″ = [6t 2 0 0] · CATMULL_ROM · G: worked by hand from the printed matrix, the weights are
    // ½(6·row0 + 2·row1) = [−1 4 −5 2] at t = 1 (left, G = P0…P3) and row1 = [2 −5 4 −1] at t = 0 (right, G = P1…P4).
    const P = [[0, 0], [1, 2], [3, 3], [4, 0], [6, 1]];
    const left = [0, 1].map((j) => -P[0][j] + 4 * P[1][j] - 5 * P[2][j] + 2 * P[3][j]);
    const right = [0, 1].map((j) => 2 * P[1][j] - 5 * P[2][j] + 4 * P[3][j] - P[4][j]);
    expect(r.jumps.acceleration).toBeVec(Math.hypot(left[0] - right[0], left[1] - right[1]));
  });

  it('reports C² for a B-spline joint', () => {
    const s = bSpline(randomPoints(4, 7, 3));
    for (let j = 1; j < s.segmentCount; j++) expect(continuity(s, j)).toMatchObject({ c0: true, c1: true, c2: true, g1: true });
  });

  it('reports only C⁰ for two Bezier segments joined at a point with unequal, non-parallel tangents', () => {
    const s = bezierSpline([[0, 0], [1, 1], [2, 1], [3, 0], [4, 2], [5, 2], [6, 0]]);
    const r = continuity(s, 1);
    expect(r).toMatchObject({ c0: true, c1: false, c2: false, g1: false });
    // Tangents 3(P3 − P2) = (3, −3) and 3(P4 − P3) = (3, 6): angle between them from the dot product.
    const expectedAngle = Math.acos((3 * 3 + -3 * 6) / (Math.hypot(3, -3) * Math.hypot(3, 6)));
    expect(r.jumps.tangentAngle).toBeVec(expectedAngle);
    expect(r.jumps.velocity).toBeVec(9);
  });

  it('reports G¹ but not C¹ when the tangents are parallel with different lengths', () => {
    // Handle before the joint: P3 − P2 = (1, 1); after: P4 − P3 = (2, 2).
    const s = bezierSpline([[0, 0], [1, 0], [2, 1], [3, 2], [5, 4], [6, 3], [7, 3]]);
    const r = continuity(s, 1);
    expect(r).toMatchObject({ c0: true, c1: false, g1: true });
    expect(r.jumps.velocity).toBeVec(3 * Math.SQRT2);
    expect(r.jumps.tangentAngle).toBeVec(0);
  });

  it('antiparallel tangents (a cusp) are not G¹', () => {
    const cusp = bezierSpline([[0, 0], [1, 0], [2, 0], [3, 0], [2, 0], [2, 1], [3, 3]]);
    expect(continuity(cusp, 1)).toMatchObject({ c0: true, g1: false });
    expect(continuity(cusp, 1).jumps.tangentAngle).toBeVec(Math.PI);
  });

  it('a vanishing velocity has no direction: c1 may hold but g1 does not, and nothing is NaN', () => {
    const s = hermiteSpline([[0, 0], [1, 1], [2, 0]], [[1, 0], [0, 0], [1, 0]]);
    const r = continuity(s, 1);
    expect(r.c1).toBe(true);
    expect(r.g1).toBe(false);
    expect(r.jumps.tangentAngle).toBeNull();
    const flat = catmullRom([[1, 1], [1, 1], [1, 1]]);
    expect(continuity(flat, 1)).toMatchObject({ c0: true, c1: true, c2: true, g1: false });
  });

  it('closed splines have a joint 0 at the seam; joint indices are validated', () => {
    const loop = bSpline(randomPoints(2, 5, 2), { closed: true });
    expect(continuity(loop, 0).c2).toBe(true);
    const open = bSpline(randomPoints(2, 5, 2));
    expect(() => continuity(open, 0)).toThrow(/^joint/);
    expect(() => continuity(open, 2)).toThrow(/^joint/);
    expect(() => continuity(bSpline(randomPoints(2, 4, 2)), 1)).toThrow(/^joint/);
    expect(() => continuity(open, 1, -1)).toThrow(/^tolerance/);
  });
});
