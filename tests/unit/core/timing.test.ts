import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { EASINGS, arcLength, bezierPath, bezierPoint, bezierSpline, catmullRom, lerp, pathTiming } from '../../../src/core';
import type { Spline } from '../../../src/core';
import { minGap, norm, points, prop, randomPoints, sub, unit } from './helpers';

/** Length of the polyline through `steps` + 1 evenly spaced points of u ∈ [u0, u1]: an independent arc length. */
function chordLength(spline: Spline, u0: number, u1: number, steps = 4000): number {
  let sum = 0;
  let prev = spline.point(u0);
  for (let k = 1; k <= steps; k++) {
    const p = spline.point(u0 + ((u1 - u0) * k) / steps);
    sum += norm(sub(p, prev));
    prev = p;
  }
  return sum;
}

// A path whose control points bunch up at one end: raw t slows down there.
const PATH = [[-5, -1], [-2, 2.5], [2.5, 2], [3.2, -0.6], [3.5, -1], [3.7, -1.2]];

describe('pathTiming', () => {
  const spline = catmullRom(PATH);
  const n = spline.segmentCount;

  it("'parameter' uses t as time: u = nτ, speed n·|Q′(u)| (finite differences of the positions)", () => {
    const timing = pathTiming(spline, 'parameter');
    const h = 1e-6;
    for (const tau of [0.05, 0.3, 0.5, 0.77, 0.95]) {
      expect(timing.parameterAt(tau)).toBeVec(n * tau, 1e-15);
      const fd = norm(sub(spline.point(n * (tau + h)), spline.point(n * (tau - h)))) / (2 * h);
      expect(timing.speedAt(tau)).toBeVec(fd, 1e-6);
      expect(timing.distanceAt(tau)).toBeVec(chordLength(spline, 0, n * tau), 1e-6);
    }
    // Slow where the points bunch up, fast on the long legs.
    expect(timing.speedAt(0.95) / timing.speedAt(0.3)).toBeLessThan(0.25);
  });

  it("'arc-length' covers equal distances in equal times (measured by chord sums, not by arcLength)", () => {
    const timing = pathTiming(spline, 'arc-length');
    const L = chordLength(spline, 0, n, 20000);
    expect(timing.length).toBeVec(L, 1e-7);
    const steps = 24;
    for (let k = 0; k < steps; k++) {
      const d = chordLength(spline, timing.parameterAt(k / steps), timing.parameterAt((k + 1) / steps), 2000);
      expect(d).toBeVec(L / steps, 1e-6);
      expect(timing.speedAt(k / steps)).toBe(timing.length);
    }
  });

  it("'eased' travels L·e(τ) by τ with speed L·e′(τ), for every profile", () => {
    const L = chordLength(spline, 0, n, 20000);
    for (const e of [EASINGS.smoothstep, EASINGS.cubic, EASINGS.sine]) {
      const timing = pathTiming(spline, 'eased', { easing: e });
      for (const tau of [0.1, 0.25, 0.5, 0.9]) {
        expect(chordLength(spline, 0, timing.parameterAt(tau), 8000)).toBeVec(L * e.value(tau), 1e-6);
        expect(timing.distanceAt(tau)).toBeVec(L * e.value(tau), 1e-7);
        // ds/dτ by a finite difference of the distance actually reached.
        const h = 1e-5;
        const fd = (chordLength(spline, 0, timing.parameterAt(tau + h), 8000) - chordLength(spline, 0, timing.parameterAt(tau - h), 8000)) / (2 * h);
        expect(timing.speedAt(tau)).toBeVec(fd, 1e-3);
      }
      expect(timing.speedAt(0)).toBeVec(0, 1e-12);
      expect(timing.speedAt(1)).toBeVec(0, 1e-12);
    }
  });

  it('every timing starts at the first point and ends exactly at u = n (the last frame sits on the last point)', () => {
    for (const kind of ['parameter', 'arc-length', 'eased'] as const) {
      const timing = pathTiming(spline, kind);
      expect(timing.parameterAt(0)).toBe(0);
      expect(timing.parameterAt(1)).toBe(n);
      expect(timing.parameterAt(-1)).toBe(0);
      expect(timing.parameterAt(2)).toBe(n);
      expect(timing.distanceAt(1)).toBeVec(timing.length, 1e-12);
    }
  });

  prop([points(2, 3, 7), fc.constantFrom('parameter' as const, 'arc-length' as const, 'eased' as const), unit, unit])(
    'the timed parameter and distance are monotone in time and hit both ends, for any path',
    (ps, kind, a, b) => {
      fc.pre(minGap(ps) > 0.05);
      const s = catmullRom(ps);
      const timing = pathTiming(s, kind, { arcLength: arcLength(s), easing: EASINGS.sine });
      const [lo, hi] = a <= b ? [a, b] : [b, a];
      expect(timing.parameterAt(lo)).toBeLessThanOrEqual(timing.parameterAt(hi) + 1e-12);
      expect(timing.distanceAt(lo)).toBeLessThanOrEqual(timing.distanceAt(hi) + 1e-9 * timing.length);
      expect(timing.speedAt(lo)).toBeGreaterThanOrEqual(0);
      expect(timing.parameterAt(0)).toBe(0);
      expect(timing.parameterAt(1)).toBe(s.segmentCount);
      expect(timing.distanceAt(0)).toBe(0);
      expect(timing.distanceAt(1)).toBeVec(timing.length, 1e-9);
    },
  );

  it('refuses an unknown kind, a bad easing and NaN time, naming the argument', () => {
    expect(() => pathTiming(spline, 'fast' as 'eased')).toThrow(/^kind/);
    expect(() => pathTiming(spline, 'eased', { easing: {} as typeof EASINGS.sine })).toThrow(/^options.easing/);
    expect(() => pathTiming(spline, 'eased').parameterAt(NaN)).toThrow(/^tau/);
    expect(() => pathTiming(spline, 'parameter').speedAt(Infinity)).toThrow(/^tau/);
  });
});

describe('bezierPath', () => {
  it('with 3k + 1 points is the cubic Bezier spline', () => {
    const P = randomPoints(21, 7, 2);
    const a = bezierPath(P), b = bezierSpline(P);
    expect(a.segmentCount).toBe(2);
    for (const u of [0, 0.3, 1, 1.6, 2]) expect(a.point(u)).toBeVec(b.point(u), 1e-12);
  });

  it('ends in a line (3k + 2 points) traversed at constant speed P(n) − P(n−1)', () => {
    const P = randomPoints(22, 5, 2);
    const s = bezierPath(P);
    expect(s.segmentCount).toBe(2);
    for (const t of [0, 0.25, 0.5, 1]) {
      expect(s.point(1 + t)).toBeVec(lerp(P[3], P[4], t), 1e-12);
      expect(s.derivative(1 + t, 1)).toBeVec(sub(P[4], P[3]), 1e-12);
    }
  });

  it('ends in a quadratic (3k + 3 points): De Casteljau on the last three points', () => {
    const P = randomPoints(23, 6, 3);
    const s = bezierPath(P);
    expect(s.segmentCount).toBe(2);
    for (const t of [0, 0.2, 0.5, 0.9, 1]) expect(s.point(1 + t)).toBeVec(bezierPoint(P.slice(3), t), 1e-12);
    expect(s.point(0.4)).toBeVec(bezierPoint(P.slice(0, 4), 0.4), 1e-12);
  });

  prop([points(2, 2, 11)])('passes through P0, every third point and the last point, at u = 0, 1, …, n', (P) => {
    const s = bezierPath(P);
    expect(s.segmentCount).toBe(Math.ceil((P.length - 1) / 3));
    for (let i = 0; i < s.segmentCount; i++) expect(s.point(i)).toBeVec(P[3 * i], 1e-9);
    expect(s.point(s.segmentCount)).toBeVec(P[P.length - 1], 1e-9);
  });

  it('refuses a single point', () => {
    expect(() => bezierPath([[0, 0]])).toThrow(/^points/);
  });
});
