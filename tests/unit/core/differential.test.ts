import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { curvature, hermiteSpline, naturalSpline, torsion } from '../../../src/core';
import { prop, uniform } from './helpers';

describe('curvature and torsion', () => {
  const r = fc.double({ min: 0.1, max: 10, noNaN: true });
  const angle = uniform(0, 2 * Math.PI);

  prop([r, uniform(-5, 5), angle])('helix (r cos t, r sin t, c t): κ = r/(r² + c²), τ = c/(r² + c²)', (radius, c, t) => {
    const d1 = [-radius * Math.sin(t), radius * Math.cos(t), c];
    const d2 = [-radius * Math.cos(t), -radius * Math.sin(t), 0];
    const d3 = [radius * Math.sin(t), -radius * Math.cos(t), 0];
    expect(curvature(d1, d2)).toBeVec(radius / (radius * radius + c * c), 1e-12);
    expect(torsion(d1, d2, d3)).toBeVec(c / (radius * radius + c * c), 1e-12);
  });

  prop([r, angle, fc.double({ min: 0.1, max: 10, noNaN: true })])('circle in 2D: κ = 1/r whatever the speed; torsion 0', (radius, t, speed) => {
    const d1 = [-radius * speed * Math.sin(t), radius * speed * Math.cos(t)];
    const d2 = [-radius * speed * speed * Math.cos(t), -radius * speed * speed * Math.sin(t)];
    expect(curvature(d1, d2)).toBeVec(1 / radius, 1e-12);
    expect(torsion(d1, d2, [0, 0])).toBe(0);
  });

  it('semicubical parabola (t², t³) from spline derivatives: κ = 6t² / (4t² + 9t⁴)^{3/2}', () => {
    const s = hermiteSpline([[0, 0], [1, 1]], [[0, 0], [2, 3]]);
    for (const t of [0.1, 0.4, 0.8, 1]) {
      expect(curvature(s.derivative(t, 1), s.derivative(t, 2))).toBeVec((6 * t * t) / (4 * t * t + 9 * t ** 4) ** 1.5, 1e-12);
    }
    expect(curvature(s.derivative(0, 1), s.derivative(0, 2))).toBe(0); // the cusp: no tangent, defined as 0
  });

  it('a twisted cubic (t, t², t³) has τ = 3 / (9t⁴ + 9t² + 1) and κ = 2√(9t⁴ + 9t² + 1)/(1 + 4t² + 9t⁴)^{3/2}', () => {
    for (const t of [0, 0.5, 1, 2]) {
      const d1 = [1, 2 * t, 3 * t * t], d2 = [0, 2, 6 * t], d3 = [0, 0, 6];
      const w = 9 * t ** 4 + 9 * t * t + 1;
      expect(torsion(d1, d2, d3)).toBeVec(3 / w, 1e-12);
      expect(curvature(d1, d2)).toBeVec((2 * Math.sqrt(w)) / (1 + 4 * t * t + 9 * t ** 4) ** 1.5, 1e-12);
    }
  });

  // |Q' × Q''| small but well defined: the "undefined" threshold EPSILON · max(1, |Q'||Q''|) must not
  // swallow these (a threshold of 1e-3 would return 0 for every case below).
  prop([fc.double({ min: 1e-6, max: 1e-4, noNaN: true }), fc.double({ min: 0.5, max: 2, noNaN: true }), angle])(
    'a helix of tiny radius a (a cos t, a sin t, b t): τ = b/(a² + b²), κ = a/(a² + b²)',
    (a, b, t) => {
      const d1 = [-a * Math.sin(t), a * Math.cos(t), b];
      const d2 = [-a * Math.cos(t), -a * Math.sin(t), 0];
      const d3 = [a * Math.sin(t), -a * Math.cos(t), 0];
      expect(torsion(d1, d2, d3)).toBeVec(b / (a * a + b * b), 1e-12);
      expect(curvature(d1, d2) / (a / (a * a + b * b))).toBeVec(1, 1e-12);
    },
  );

  prop([fc.double({ min: 1e-7, max: 1e-4, noNaN: true }), uniform(-1, 1)])(
    'a nearly straight but twisted cubic (t, εt², εt³): κ = O(ε) yet τ = 3/(9ε²t⁴ + 9t² + 1)',
    (e, t) => {
      const d1 = [1, 2 * e * t, 3 * e * t * t], d2 = [0, 2 * e, 6 * e * t], d3 = [0, 0, 6 * e];
      expect(torsion(d1, d2, d3)).toBeVec(3 / (9 * e * e * t ** 4 + 9 * t * t + 1), 1e-12);
      // κ = |Q' × Q''| / |Q'|³ with Q' × Q'' = (6ε²t², −6εt, 2ε).
      const kappa = (2 * e * Math.sqrt(9 * e * e * t ** 4 + 9 * t * t + 1)) / (1 + 4 * e * e * t * t + 9 * e * e * t ** 4) ** 1.5;
      expect(curvature(d1, d2) / kappa).toBeVec(1, 1e-12);
    },
  );

  prop([r, angle, fc.double({ min: 1e-6, max: 1e-4, noNaN: true })])('a circle traversed very slowly still has κ = 1/r', (radius, t, speed) => {
    const d1 = [-radius * speed * Math.sin(t), radius * speed * Math.cos(t)];
    const d2 = [-radius * speed * speed * Math.cos(t), -radius * speed * speed * Math.sin(t)];
    expect(curvature(d1, d2)).toBeVec(1 / radius, 1e-12);
  });

  it('truly degenerate derivatives from real splines give 0, not rounding noise', () => {
    // A natural spline through collinear, unevenly spaced points is a straight line traversed at
    // varying speed: Q' ∥ Q'' in exact arithmetic, only rounding makes |Q' × Q''| ≈ 1e-15 ≠ 0.
    const v = [0.3, -1.7, 2.9], p0 = [1.1, 0.4, -2.3];
    const line = naturalSpline([0, 0.7, 1.9, 2.3, 4.1].map((x) => p0.map((c, j) => c + x * v[j])));
    for (const u of [0.3, 1.5, 2.2, 3.7]) {
      const d1 = line.derivative(u, 1), d2 = line.derivative(u, 2), d3 = line.derivative(u, 3);
      expect(torsion(d1, d2, d3)).toBe(0);
      expect(curvature(d1, d2)).toBeVec(0);
    }
    // A cusp of a 3D cubic, Q = A s³ + B s² + q with s = t − c: Q'(c) = 0 up to rounding (≈ 2e-16 here).
    // (Every cubic with a cusp lies in the plane of A and B, so τ is 0 wherever it is defined.)
    const c = 0.37, A = [0.9, -1.3, 2.1], B = [1.7, 0.6, -0.8], q = [0.2, 0.5, -0.1];
    const Q = (t: number) => A.map((a, j) => a * (t - c) ** 3 + B[j] * (t - c) ** 2 + q[j]);
    const dQ = (t: number) => A.map((a, j) => 3 * a * (t - c) ** 2 + 2 * B[j] * (t - c));
    const cusp = hermiteSpline([Q(0), Q(1)], [dQ(0), dQ(1)]);
    expect(torsion(cusp.derivative(c, 1), cusp.derivative(c, 2), cusp.derivative(c, 3))).toBe(0);
    expect(curvature(cusp.derivative(c, 1), cusp.derivative(c, 2))).toBe(0);
    // Q'' = 0 with Q' ≠ 0 (an inflection of a straight run) and a stationary point with Q'' ≠ 0.
    expect(torsion([1, 2, 3], [0, 0, 0], [1, -1, 2])).toBe(0);
    expect(torsion([0, 0, 0], [1, 2, 0], [0, 0, 5])).toBe(0);
  });

  it('straight lines and stationary points are defined: 0, never NaN', () => {
    expect(curvature([1, 2, 3], [2, 4, 6])).toBeVec(0);
    expect(curvature([0, 0, 0], [1, 0, 0])).toBe(0);
    expect(torsion([1, 2, 3], [2, 4, 6], [1, 0, 0])).toBe(0);
    expect(torsion([0, 0, 0], [0, 0, 0], [0, 0, 0])).toBe(0);
    expect(curvature([3], [5])).toBe(0);
  });

  it('torsion needs 2D or 3D vectors', () => {
    expect(() => torsion([1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0])).toThrow(/^d1/);
  });
});
