import { describe, expect, it } from 'vitest';
import { catmullRom, continuity, lerp, linearSpline } from '../../../src/core';
import { points, prop, uniform } from './helpers';

describe('linearSpline (keyframes joined by Q(t) = (1 − t)p0 + t p1)', () => {
  prop([points(2, 2, 8), uniform(0, 1)])('segment i is lerp(points[i], points[i + 1], t) with velocity points[i + 1] − points[i]', (ps, f) => {
    const spline = linearSpline(ps);
    expect(spline.segmentCount).toBe(ps.length - 1);
    const u = f * (ps.length - 1);
    const i = Math.min(Math.floor(u), ps.length - 2);
    const t = u - i;
    expect(spline.point(u)).toBeVec(lerp(ps[i], ps[i + 1], t), 1e-12);
    expect(spline.derivative(u, 1)).toBeVec([ps[i + 1][0] - ps[i][0], ps[i + 1][1] - ps[i][1]], 1e-12);
    expect(spline.derivative(u, 2)).toBeVec([0, 0]);
  });

  it('passes through every key and samples the keys exactly at whole u', () => {
    const ps = [
      [0, 0, 1],
      [2, 1, 0],
      [3, -1, 2],
    ];
    const spline = linearSpline(ps);
    ps.forEach((p, i) => expect(spline.point(i)).toBeVec(p));
    const out = new Float64Array(5 * 3);
    spline.sampleInto(out, 5);
    expect(Array.from(out.subarray(6, 9))).toBeVec(ps[1]);
    expect(Array.from(out.subarray(3, 6))).toBeVec(lerp(ps[0], ps[1], 0.5));
  });

  prop([points(2, 3, 6).filter((ps) => ps.every((p, i) => i === 0 || Math.hypot(p[0] - ps[i - 1][0], p[1] - ps[i - 1][1]) > 0.1))])(
    'is C⁰ but its velocity jumps at a key unless the neighbouring steps are equal; Catmull-Rom through the same keys is C¹',
    (ps) => {
      const lin = linearSpline(ps);
      const cr = catmullRom(ps);
      for (let j = 1; j < ps.length - 1; j++) {
        const report = continuity(lin, j);
        expect(report.c0).toBe(true);
        const jump = Math.hypot(ps[j + 1][0] - 2 * ps[j][0] + ps[j - 1][0], ps[j + 1][1] - 2 * ps[j][1] + ps[j - 1][1]);
        expect(report.jumps.velocity).toBeVec(jump, 1e-9);
        expect(continuity(cr, j).c1).toBe(true);
      }
    },
  );

  it('refuses fewer than two keys', () => {
    expect(() => linearSpline([[0, 0]])).toThrow(/^points/);
    expect(() => linearSpline([[0, NaN], [1, 1]])).toThrow(/^points\[0\]\[1\]/);
  });
});
