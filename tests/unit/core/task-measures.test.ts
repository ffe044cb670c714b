import { describe, expect, it } from 'vitest';
import { bSpline, bandScore, binormalFlips, ellipseTrace } from '../../../src/core';
import { prop } from './helpers';
import fc from 'fast-check';

describe('ellipseTrace (a typed curve against an ellipse, by sampling)', () => {
  it('measures 2cos t, sin t on the ellipse with a = 2, b = 1 as one turn anticlockwise, residual 0', () => {
    const r = ellipseTrace((t) => 2 * Math.cos(t), (t) => Math.sin(t), 0, 2 * Math.PI, 2, 1);
    expect(r.residual).toBeLessThan(1e-12);
    expect(r.turns).toBeCloseTo(1, 12);
  });
  it('counts turns with their sign: twice clockwise is −2, there and back is 0', () => {
    expect(ellipseTrace(Math.cos, (t) => -Math.sin(t), 0, 4 * Math.PI, 1, 1).turns).toBeCloseTo(-2, 12);
    expect(ellipseTrace((t) => Math.cos(Math.sin(t)), (t) => Math.sin(Math.sin(t)), 0, 2 * Math.PI, 1, 1).turns).toBeCloseTo(0, 12);
  });
  it('gives the residual of a circle of radius 1 against the ellipse a = 1, b = 1.5: max |cos² + sin²/2.25 − 1| = 1 − 1/2.25', () => {
    const r = ellipseTrace(Math.cos, Math.sin, 0, 2 * Math.PI, 1, 1.5);
    expect(r.residual).toBeCloseTo(1 - 1 / 2.25, 10);
  });
  it('gives an infinite residual where the curve is not finite, and refuses bad axes or sample counts', () => {
    expect(ellipseTrace((t) => 1 / t, Math.sin, 0, 1, 1, 1).residual).toBe(Infinity);
    expect(() => ellipseTrace(Math.cos, Math.sin, 0, 1, 0, 1)).toThrow(RangeError);
    expect(() => ellipseTrace(Math.cos, Math.sin, 0, 1, 1, 1, 1)).toThrow(RangeError);
  });
  prop([fc.double({ min: -10, max: 10, noNaN: true }), fc.integer({ min: 1, max: 3 })])('a phase shift of k whole turns traced is still k turns, whatever the phase', (c, k) => {
    const r = ellipseTrace((t) => 3 * Math.cos(t + c), (t) => 1.5 * Math.sin(t + c), 0, 2 * Math.PI * k, 3, 1.5, 361 * k);
    expect(r.residual).toBeLessThan(1e-9);
    expect(r.turns).toBeCloseTo(k, 9);
  });
});

describe('binormalFlips (where the Frenet frame flips)', () => {
  // A planar cubic B-spline point-symmetric about its middle: its one inflection is at u = segments / 2.
  const S = [[-4.5, 1, -0.5], [-3.2, 1, 1.8], [-1.2, 1, 2], [1.2, 1, -2], [3.2, 1, -1.8], [4.5, 1, 0.5]];
  it('finds the one inflection of a point-symmetric S-curve at its middle', () => {
    const spline = bSpline(S);
    const flips = binormalFlips(spline);
    expect(flips).toHaveLength(1);
    expect(flips[0]).toBeCloseTo(spline.segmentCount / 2, 8);
  });
  it('finds the inflection of y = x³ − x (as x = u, y = u³ − u on u ∈ [−1, 1]) at x = 0, by the closed form of Q′ × Q″', () => {
    // Q(u) = (2u − 1, (2u − 1)³ − (2u − 1), 0), one cubic "segment" on [0, 1]: Q′ × Q″ ∝ 6x, zero at x = 0, u = 1/2.
    const x = (u: number) => 2 * u - 1;
    const fake = {
      segmentCount: 1,
      derivative(u: number, order: 1 | 2 | 3) {
        const X = x(u);
        return order === 1 ? [2, 2 * (3 * X * X - 1), 0] : order === 2 ? [0, 24 * X, 0] : [0, 48, 0];
      },
    };
    const flips = binormalFlips(fake);
    expect(flips).toHaveLength(1);
    expect(flips[0]).toBeCloseTo(0.5, 9);
  });
  it('finds none on a helix (it bends one way all along)', () => {
    const helix = Array.from({ length: 13 }, (_, i) => [2.3 * Math.cos((i * Math.PI) / 3), 0.4 + 0.25 * i, -2.3 * Math.sin((i * Math.PI) / 3)]);
    expect(binormalFlips(bSpline(helix))).toEqual([]);
  });
  it('counts a straight run between two opposite bends once, at the end of the run', () => {
    // The polygon turns right at P1 and left at P6 and runs straight from P1 to P6: segments 1 … 3 are straight.
    const Z = [[-5, 0, -2], [-4, 0, 0], [-1.5, 0, 0], [-0.5, 0, 0], [0.5, 0, 0], [1.5, 0, 0], [4, 0, 0], [5, 0, 2]];
    const flips = binormalFlips(bSpline(Z));
    expect(flips).toHaveLength(1);
    expect(flips[0]).toBeGreaterThanOrEqual(1);
    expect(flips[0]).toBeLessThanOrEqual(4 + 1e-6);
  });
});

describe('bandScore (partial credit)', () => {
  it('is 1 within the tolerance, 0 from `zero` on, linear and below 1 in between', () => {
    expect(bandScore(0.05, 0.1, 1)).toBe(1);
    expect(bandScore(1, 0.1, 1)).toBe(0);
    expect(bandScore(5, 0.1, 1)).toBe(0);
    expect(bandScore(0.55, 0.1, 1)).toBeCloseTo(0.5, 12);
    expect(bandScore(0.1000001, 0.1, 1)).toBeLessThan(1);
    expect(bandScore(NaN, 0.1, 1)).toBe(0);
    expect(() => bandScore(0, 1, 1)).toThrow(RangeError);
  });
});
