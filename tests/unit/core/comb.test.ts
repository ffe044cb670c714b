import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bezierSegments, bezierSpline, curvature, curvatureCombInto, curvatureVector, hermiteSpline, naturalSpline } from '../../../src/core';
import { point, prop, randomPoints, uniform } from './helpers';

describe('curvatureVector', () => {
  const angle = uniform(0, 2 * Math.PI);
  const positive = fc.double({ min: 0.1, max: 10, noNaN: true });
  prop([positive, angle, positive])('circle of radius r at any speed: κN = −(cos t, sin t)/r, towards the centre', (r, t, speed) => {
    const d1 = [-r * speed * Math.sin(t), r * speed * Math.cos(t)];
    const d2 = [-r * speed * speed * Math.cos(t), -r * speed * speed * Math.sin(t)];
    expect(curvatureVector(d1, d2)).toBeVec([-Math.cos(t) / r, -Math.sin(t) / r], 1e-12);
  });

  prop([point(3), point(3)])('its length is curvature(), it is perpendicular to Q′, and out may alias d1 or d2', (d1, d2) => {
    fc.pre(Math.hypot(...d1) > 1e-3);
    const v = curvatureVector(d1, d2);
    expect(Math.hypot(...v)).toBeVec(curvature(d1, d2), 1e-9);
    expect(v.reduce((s, x, j) => s + x * d1[j], 0)).toBeVec(0, 1e-9);
    const a = [...d1];
    expect(curvatureVector(a, d2, a)).toEqual(v);
    const b = [...d2];
    expect(curvatureVector(d1, b, b)).toEqual(v);
  });

  it('is the zero vector at a stationary point and on a straight line', () => {
    expect(curvatureVector([0, 0], [1, 2])).toEqual([0, 0]);
    expect(curvatureVector([2, 1, 0], [4, 2, 0])).toBeVec([0, 0, 0]);
  });
});

describe('curvatureCombInto', () => {
  // The Bezier curve P0 = (0, 0), P1 = (1/3, 0), P2 = (2/3, 1/3), P3 = (1, 1) is the parabola (t, t²):
  // κ = 2/(1 + 4t²)^{3/2}, centre of curvature on the side of the normal (−2t, 1)/√(1 + 4t²).
  const parabola = bezierSpline([[0, 0], [1 / 3, 0], [2 / 3, 1 / 3], [1, 1]]);

  it('the parabola (t, t²): bases on the curve, teeth of length scale·κ on the outer side, by the closed form', () => {
    const n = 5, scale = 0.5;
    const out = curvatureCombInto(new Float64Array(2 * 2 * n), parabola, n, scale);
    for (let k = 0; k < n; k++) {
      const t = k / (n - 1);
      const kappa = 2 / (1 + 4 * t * t) ** 1.5;
      const normal = [-2 * t / Math.sqrt(1 + 4 * t * t), 1 / Math.sqrt(1 + 4 * t * t)];
      expect(out.subarray(4 * k, 4 * k + 2)).toBeVec([t, t * t], 1e-12);
      expect(out.subarray(4 * k + 2, 4 * k + 4)).toBeVec([t - scale * kappa * normal[0], t * t - scale * kappa * normal[1]], 1e-12);
    }
  });

  it('maxLength caps a tooth without turning it', () => {
    const out = curvatureCombInto(new Float64Array(8), parabola, 2, 10, 3);
    // At t = 0: κ = 2, tooth −20·(0, 1) capped to length 3.
    expect(out.subarray(2, 4)).toBeVec([0, -3]);
    // At t = 1: κ = 2/5^{3/2}, 10κ ≈ 1.79 < 3: not capped.
    const kappa = 2 / 5 ** 1.5;
    expect(out.subarray(6, 8)).toBeVec([1 + (10 * kappa * 2) / Math.sqrt(5), 1 - (10 * kappa) / Math.sqrt(5)], 1e-12);
  });

  it('a joint gets a tooth from each side: equal for a C² natural spline, different for a C¹ Hermite joint', () => {
    const n = 9;
    const natural = naturalSpline(randomPoints(3, 4, 2));
    const a = curvatureCombInto(new Float64Array(2 * 2 * n * 3), natural, n, 1);
    for (const joint of [1, 2]) {
      const left = a.subarray(4 * (joint * n - 1), 4 * (joint * n - 1) + 4);
      const right = a.subarray(4 * joint * n, 4 * joint * n + 4);
      expect(left).toBeVec(right, 1e-9);
    }
    // Hermite through (0,0), (1,0), (3,1) with tangent (1, 1) in the middle: C¹, but Q″ jumps, so κ does.
    const h = hermiteSpline([[0, 0], [1, 0], [3, 1]], [[1, 0], [1, 1], [2, 0]]);
    const b = curvatureCombInto(new Float64Array(2 * 2 * n * 2), h, n, 1);
    // Left limit of Q′, Q″ at u = 1 from segment 0's own coefficients.
    const [a0, b0, c0] = h.segmentCoefficients(0);
    const leftD1 = [0, 1].map((j) => 3 * a0[j] + 2 * b0[j] + c0[j]);
    const leftD2 = [0, 1].map((j) => 6 * a0[j] + 2 * b0[j]);
    const leftTooth = Math.hypot(b[4 * (n - 1) + 2] - b[4 * (n - 1)], b[4 * (n - 1) + 3] - b[4 * (n - 1) + 1]);
    const rightTooth = Math.hypot(b[4 * n + 2] - b[4 * n], b[4 * n + 3] - b[4 * n + 1]);
    expect(leftTooth).toBeVec(curvature(leftD1, leftD2), 1e-12);
    expect(rightTooth).toBeVec(curvature(h.derivative(1, 1), h.derivative(1, 2)), 1e-12);
    expect(Math.abs(leftTooth - rightTooth)).toBeGreaterThan(0.1);
  });

  it('a straight segment and a stationary point get zero-length teeth (no NaN); Float32 output works', () => {
    const line = bezierSegments([[0, 0], [1, 0], [2, 0], [3, 0], [3, 0], [3, 0], [3, 0], [3, 0]]);
    const out = curvatureCombInto(new Float32Array(2 * 2 * 4 * 2), line, 4, 2);
    for (let i = 0; i < 8; i++) {
      expect(out[4 * i + 2]).toBe(out[4 * i]);
      expect(out[4 * i + 3]).toBe(out[4 * i + 1]);
    }
    expect(Array.from(out).every(Number.isFinite)).toBe(true);
  });

  it('rejects a short buffer, fewer than 2 teeth per segment and a negative maxLength', () => {
    expect(() => curvatureCombInto(new Float64Array(7), parabola, 2, 1)).toThrow(/^out must have room for 8/);
    expect(() => curvatureCombInto(new Float64Array(8), parabola, 1, 1)).toThrow(/^perSegment/);
    expect(() => curvatureCombInto(new Float64Array(8), parabola, 2, NaN)).toThrow(/^scale/);
    expect(() => curvatureCombInto(new Float64Array(8), parabola, 2, 1, -1)).toThrow(/^maxLength/);
  });
});
