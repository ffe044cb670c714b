import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bSpline, bezierSegments, bezierSpline, catmullRom, continuity, hermiteSpline, imposeContinuity } from '../../../src/core';
import { PiecewiseCubic } from '../../../src/core/spline';
import { points, prop, randomPoints } from './helpers';

/** Two 2D segments given by their power coefficients [a, b, c, d] (they need not meet). */
function twoSegments(first: number[][], second: number[][]): PiecewiseCubic {
  return new PiecewiseCubic(2, 2, false, Float64Array.from([...first.flat(), ...second.flat()]));
}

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

  // The documented rule: a jump is zero when ≤ tolerance · max(1, |left|, |right|) — relative, so the
  // same joint gives the same answer whether the curve sits at the origin or 10 units away. Each case
  // below sits between the absolute and the relative threshold, and has a twin just beyond the relative one.
  it('position and velocity jumps are judged relative to the size of the values', () => {
    const tol = 1e-6;
    // Q₋(1) = (8, 6) (|Q| = 10); Q₊(0) = (8 + δ, 6): zero jump for δ ≤ 10·tol.
    const near = twoSegments([[0, 0], [0, 0], [1, 0], [7, 6]], [[0, 0], [0, 0], [1, 0], [8 + 5e-6, 6]]);
    expect(continuity(near, 1, tol)).toMatchObject({ c0: true, c1: true, g1: true });
    expect(continuity(near, 1, tol).jumps.position).toBeVec(5e-6, 1e-12);
    const far = twoSegments([[0, 0], [0, 0], [1, 0], [7, 6]], [[0, 0], [0, 0], [1, 0], [8 + 2e-5, 6]]);
    expect(continuity(far, 1, tol).c0).toBe(false);
    // Bezier handles 3 long on the left, 3 + δ on the right: velocities 9 and 9 + 3δ, zero jump for 3δ ≤ 9·tol.
    const handles = (d: number) => bezierSpline([[-9, 0], [-6, 0], [-3, 0], [0, 0], [3 + d, 0], [6, 0], [9, 0]]);
    expect(continuity(handles(1e-6), 1, tol)).toMatchObject({ c0: true, c1: true, g1: true });
    expect(continuity(handles(1e-6), 1, tol).jumps.velocity).toBeVec(3e-6, 1e-12);
    expect(continuity(handles(1e-5), 1, tol)).toMatchObject({ c0: true, c1: false, g1: true });
  });

  it('G¹ judges the sideways part sin θ · min(|Q′₋|, |Q′₊|) of the shorter tangent, relative to the velocities', () => {
    const tol = 1e-6;
    // Left tangent 3·(3, 0) = (9, 0); right tangent 3·0.1·(cos θ, sin θ), of length 0.3.
    const kink = (theta: number) =>
      bezierSpline([[-9, 0], [-6, 0], [-3, 0], [0, 0], [0.1 * Math.cos(theta), 0.1 * Math.sin(theta)], [2, 3], [4, 1]]);
    // θ = 1e-5: sideways 0.3·1e-5 = 3e-6 ≤ tol · max(1, 9, 0.3) = 9e-6 → G¹ (though 9·sin θ = 9e-5 is not).
    const slight = continuity(kink(1e-5), 1, tol);
    expect(slight).toMatchObject({ c0: true, c1: false, g1: true });
    expect(slight.jumps.tangentAngle).toBeVec(1e-5, 1e-12);
    // θ = 1e-4: sideways 3e-5 > 9e-6 → not G¹.
    expect(continuity(kink(1e-4), 1, tol)).toMatchObject({ c0: true, g1: false });
  });

  it('a velocity within tolerance · max(1, |Q|) of zero has no direction', () => {
    // At Q = (8, 6) (|Q| = 10) a velocity of 5e-9 is below 1e-9 · 10: no tangent angle, not G¹, but C¹.
    const slow = hermiteSpline([[0, 0], [8, 6], [9, 9]], [[1, 0], [5e-9, 0], [1, 0]]);
    const r = continuity(slow, 1);
    expect(r.c1).toBe(true);
    expect(r.jumps.tangentAngle).toBeNull();
    expect(r.g1).toBe(false);
    // Near the origin the floor is 1e-9 itself: a velocity of 1e-12 (rounding noise in the left one) has no direction either.
    const noise = continuity(hermiteSpline([[0, 0], [1, 1], [2, 0]], [[1, 0], [1e-12, 0], [1, 0]]), 1);
    expect(noise.jumps.tangentAngle).toBeNull();
    expect(noise.g1).toBe(false);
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

describe('imposeContinuity', () => {
  // A C⁰-only joint of two Bezier segments (the continuity widget's kind of shape).
  const first = [[-5, -1], [-4, 2], [-1.5, 2.2], [0, 0]];
  const second = [[0.4, -0.3], [2, -1], [3.5, 2.5], [5.5, 0.5]];
  const joint = (a: number[][], b: number[][]) => continuity(bezierSegments([...a, ...b]), 1);

  it('C0 moves only P4, onto P3', () => {
    const r = imposeContinuity(first, second, 'C0');
    expect(r).toEqual([first[3], second[1], second[2], second[3]]);
    expect(joint(first, r)).toMatchObject({ c0: true, g1: false, c1: false });
  });

  it('C1 also puts P5 at 2P3 − P2 (the mirrored handle) and nothing else', () => {
    const r = imposeContinuity(first, second, 'C1');
    expect(r[1]).toBeVec([2 * 0 + 1.5, 2 * 0 - 2.2]);
    expect(r.slice(2)).toEqual(second.slice(2));
    expect(joint(first, r)).toMatchObject({ c0: true, g1: true, c1: true, c2: false });
    expect(joint(first, r).jumps.velocity).toBeVec(0);
  });

  it('C2 also puts P6 at P1 + 4(P3 − P2), keeps P7, and the second derivatives meet', () => {
    const r = imposeContinuity(first, second, 'C2');
    expect(r[2]).toBeVec([-4 + 4 * 1.5, 2 + 4 * -2.2]);
    expect(r[3]).toEqual(second[3]);
    const report = joint(first, r);
    expect(report).toMatchObject({ c0: true, g1: true, c1: true, c2: true });
    expect(report.jumps.acceleration).toBeVec(0);
  });

  it('G1 turns P5 onto the ray from P3 along P3 − P2, to the ray point nearest the old P5: the tangent lengths differ', () => {
    const r = imposeContinuity(first, second, 'G1');
    const d = [1.5, -2.2];
    const dl = Math.hypot(...d);
    // Nearest point of the ray: the projection of P5 − P3 = (2, −1) onto d̂.
    const s = (2 * d[0] + -1 * d[1]) / dl;
    expect(r[1]).toBeVec([(s * d[0]) / dl, (s * d[1]) / dl]);
    expect(r.slice(2)).toEqual(second.slice(2));
    const report = joint(first, r);
    expect(report).toMatchObject({ c0: true, g1: true, c1: false });
    expect(report.jumps.tangentAngle).toBeVec(0);
    // Any other point of the ray lies farther from the old P5.
    for (const t of [0.5 * s, 0.9 * s, 1.1 * s, 2 * s]) {
      const other = [(t * d[0]) / dl, (t * d[1]) / dl];
      expect(Math.hypot(other[0] - 2, other[1] + 1)).toBeGreaterThan(Math.hypot(r[1][0] - 2, r[1][1] + 1));
    }
  });

  it('G1 with the old handle behind the joint turns it onto the ray keeping its length; a zero handle gets |P3 − P2|', () => {
    const behind = [[0, 0], [-1, 1], [3, 3], [4, 0]]; // P5 − P3 = (−1, 1): along d = (1.5, −2.2) it is negative
    const r = imposeContinuity(first, behind, 'G1');
    expect(Math.hypot(...r[1])).toBeVec(Math.SQRT2);
    expect(joint(first, r).g1).toBe(true);
    const zero = imposeContinuity(first, [[0, 0], [0, 0], [3, 3], [4, 0]], 'G1');
    expect(zero[1]).toBeVec([1.5, -2.2]);
  });

  prop([points(2, 4), points(2, 4)])('each level holds afterwards, imposing again changes nothing, and out may be second', (a, b) => {
    fc.pre(Math.hypot(a[3][0] - a[2][0], a[3][1] - a[2][1]) > 0.1);
    for (const level of ['C0', 'G1', 'C1', 'C2'] as const) {
      const r = imposeContinuity(a, b, level);
      const report = continuity(bezierSegments([...a, ...r]), 1, 1e-9);
      const want = { C0: report.c0, G1: report.g1, C1: report.c1 && report.g1, C2: report.c2 }[level];
      expect(want, level).toBe(true);
      const again = imposeContinuity(a, r, level);
      again.forEach((p, i) => expect(p).toBeVec(r[i], 1e-9));
      const alias = b.map((p) => [...p]);
      expect(imposeContinuity(a, alias, level, alias)).toBe(alias);
      alias.forEach((p, i) => expect(p).toEqual(r[i]));
    }
  });

  it('G1 refuses a first segment without a tangent direction at the joint (P3 = P2); C1 there gives zero velocities', () => {
    const flat = [[0, 0], [1, 1], [2, 2], [2, 2]];
    expect(() => imposeContinuity(flat, second, 'G1')).toThrow(/^first: P3 = P2/);
    const r = imposeContinuity(flat, second, 'C1');
    expect(r[1]).toEqual([2, 2]);
    expect(joint(flat, r)).toMatchObject({ c1: true, g1: false });
  });

  it('rejects an unknown level and segments of the wrong size', () => {
    expect(() => imposeContinuity(first, second, 'G2' as 'C0')).toThrow(/^level/);
    expect(() => imposeContinuity(first.slice(0, 3), second, 'C0')).toThrow(/^first/);
    expect(() => imposeContinuity(first, [[0, 0, 0], [1, 1, 1], [2, 2, 2], [3, 3, 3]], 'C0')).toThrow(/^second\[0\]/);
  });
});
