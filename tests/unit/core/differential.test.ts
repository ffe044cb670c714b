import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { curvature, hermiteSpline, torsion } from '../../../src/core';
import { prop } from './helpers';

describe('curvature and torsion', () => {
  const r = fc.double({ min: 0.1, max: 10, noNaN: true });
  const angle = fc.double({ min: 0, max: 2 * Math.PI, noNaN: true });

  prop([r, fc.double({ min: -5, max: 5, noNaN: true }), angle])('helix (r cos t, r sin t, c t): κ = r/(r² + c²), τ = c/(r² + c²)', (radius, c, t) => {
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
