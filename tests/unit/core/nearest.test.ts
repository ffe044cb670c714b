import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { prop } from '../property';
import { catmullRom, hermiteSpline, nearestParameter, seededRandom } from '../../../src/core';
import { norm, randomPoints, scale, sub, uniform, unit } from './helpers';

const dot = (a: number[], b: number[]) => a.reduce((s, x, j) => s + x * b[j], 0);

describe('nearestParameter', () => {
  it('finds the parameter of a point on a straight segment (closed form: projection)', () => {
    // p0 = (0,0), p1 = (3,0), v0 = v1 = (3,0): Q(t) = (3t, 0) exactly.
    const line = hermiteSpline([[0, 0], [3, 0]], [[3, 0], [3, 0]]);
    expect(nearestParameter(line, [1.2, 5])).toBeCloseTo(0.4, 8);
    expect(nearestParameter(line, [-4, 1])).toBe(0);
    expect(nearestParameter(line, [9, -1])).toBe(1);
  });

  prop([unit])('recovers t from Q(t) on a curved Hermite segment', (t) => {
    const s = hermiteSpline([[-4, -1.5], [3, 1]], [[4.5, 10.5], [7.5, -6]]);
    const q = s.point(t);
    const u = nearestParameter(s, q);
    expect(s.point(u)).toBeVec(q, 1e-6);
  });

  // Golden section on the squared distance resolves u only to ~√ε (the minimum is flat); the Newton
  // polish must bring it to machine precision. Points off the curve, nearest point interior.
  prop([uniform(0.05, 0.95), fc.double({ min: 0.01, max: 2, noNaN: true })])(
    'off the parabola (t, t²), on the outward normal at t₀: the nearest parameter is t₀ to 1e-12',
    (t0, d) => {
      // Q(t) = (t, t²) exactly (HERMITE · [p0; p1; v0; v1] has integer entries). The region y ≥ x² is
      // convex, so a point p = Q(t₀) + d·n̂ on the outward normal n̂ ∝ (2t₀, −1) has Q(t₀) as its unique
      // nearest point on the whole parabola, hence on the arc t ∈ [0, 1].
      const parabola = hermiteSpline([[0, 0], [1, 1]], [[1, 0], [1, 2]]);
      const n = Math.hypot(2 * t0, 1);
      const p = [t0 + (d * 2 * t0) / n, t0 * t0 - d / n];
      expect(nearestParameter(parabola, p)).toBeVec(t0, 1e-12);
    },
  );

  // Also with a coarse scan (8 samples per segment): the minimum then lies up to a whole sample spacing
  // away from the best sample, and the refinement must still reach it.
  it.each([64, 8])('off a 3D curve (%i samples per segment): (Q(u) − p)·Q′(u) = 0 to 1e-12 of |Q(u) − p||Q′(u)|', (samples) => {
    const random = seededRandom(5);
    for (const seed of [1, 2, 3]) {
      const spline = catmullRom(randomPoints(seed, 6, 3));
      for (let k = 0; k < 20; k++) {
        // p at distance d from Q(u₀), perpendicular to Q′(u₀): Q(u₀) is a candidate, maybe not the nearest.
        const u0 = 0.1 + random() * (spline.segmentCount - 0.2);
        const q0 = spline.point(u0), v0 = spline.derivative(u0, 1);
        const w = [random() - 0.5, random() - 0.5, random() - 0.5];
        const side = sub(w, scale(v0, dot(w, v0) / dot(v0, v0)));
        const d = 0.2 + 1.8 * random();
        const p = q0.map((x, j) => x + (d * side[j]) / norm(side));
        const u = nearestParameter(spline, p, samples);
        const e = sub(spline.point(u), p), v = spline.derivative(u, 1);
        expect(norm(e)).toBeLessThanOrEqual(d * (1 + 1e-12));
        if (u > 0 && u < spline.segmentCount) expect(dot(e, v) / (norm(e) * norm(v))).toBeVec(0, 1e-12);
      }
    }
  });
});
