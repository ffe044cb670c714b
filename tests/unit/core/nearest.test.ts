import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { prop } from '../property';
import { hermiteSpline, nearestParameter } from '../../../src/core';

describe('nearestParameter', () => {
  it('finds the parameter of a point on a straight segment (closed form: projection)', () => {
    // p0 = (0,0), p1 = (3,0), v0 = v1 = (3,0): Q(t) = (3t, 0) exactly.
    const line = hermiteSpline([[0, 0], [3, 0]], [[3, 0], [3, 0]]);
    expect(nearestParameter(line, [1.2, 5])).toBeCloseTo(0.4, 8);
    expect(nearestParameter(line, [-4, 1])).toBe(0);
    expect(nearestParameter(line, [9, -1])).toBe(1);
  });

  prop([fc.double({ min: 0, max: 1, noNaN: true })])('recovers t from Q(t) on a curved Hermite segment', (t) => {
    const s = hermiteSpline([[-4, -1.5], [3, 1]], [[4.5, 10.5], [7.5, -6]]);
    const q = s.point(t);
    const u = nearestParameter(s, q);
    expect(s.point(u)).toBeVec(q, 1e-6);
  });
});
