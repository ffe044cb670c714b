import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  bSpline,
  bezierSpline,
  catmullRom,
  catmullRomSequence,
  catmullRomTangents,
  continuity,
  continuityClass,
  hermiteSpline,
  naturalSpline,
  pointsOnCurve,
  selfIntersections,
} from '../../../src/core';
import type { ContinuityReport } from '../../../src/core';
import { minPairDistance, points, prop, randomPoints, scale, sub } from './helpers';

const P5 = [[0, 0], [1, 2], [3, 3], [4, 0], [6, 1]];
const spread = (dim: number, min: number, max: number) => points(dim, min, max).filter((P) => minPairDistance(P) > 0.5);

describe('catmullRomSequence (the neighbours a Catmull-Rom curve blends)', () => {
  it("'reflect' adds P₋₁ = 2P₀ − P₁ and Pₙ = 2Pₙ₋₁ − Pₙ₋₂; 'duplicate' repeats the ends; offset 1", () => {
    const r = catmullRomSequence(P5);
    expect(r.offset).toBe(1);
    expect(r.sequence).toEqual([[-1, -2], ...P5, [8, 2]]);
    expect(catmullRomSequence(P5, { ends: 'duplicate' }).sequence).toEqual([[0, 0], ...P5, [6, 1]]);
  });
  it("'none' is the points themselves (offset 0); a closed loop wraps Pₙ₋₁ before and P₀, P₁ after", () => {
    expect(catmullRomSequence(P5, { ends: 'none' })).toEqual({ sequence: P5, offset: 0 });
    expect(catmullRomSequence(P5, { closed: true })).toEqual({ sequence: [P5[4], ...P5, P5[0], P5[1]], offset: 1 });
  });
  it('has segmentCount + 3 entries, and segment s runs from sequence[s + 1] to sequence[s + 2]', () => {
    for (const options of [{}, { ends: 'duplicate' as const }, { ends: 'none' as const }, { closed: true }]) {
      const { sequence } = catmullRomSequence(P5, options);
      const c = catmullRom(P5, options);
      expect(sequence.length).toBe(c.segmentCount + 3);
      for (let s = 0; s < c.segmentCount; s++) {
        expect(c.point(s)).toBeVec(sequence[s + 1]);
        expect(c.point(s + 1 - 1e-13)).toBeVec(sequence[s + 2], 1e-9);
      }
    }
  });
  it('checks its input like catmullRom', () => {
    expect(() => catmullRomSequence([[0, 0], [1, 1], [2, 0]], { ends: 'none' })).toThrow(/^points must have at least 4/);
    expect(() => catmullRomSequence(P5, { ends: 'mirror' as never })).toThrow(/^options\.ends/);
  });
});

describe('catmullRomTangents (the slide\'s rule p′ᵢ = (pᵢ₊₁ − pᵢ₋₁)/2)', () => {
  const hermiteWeights = (t: number) => [2 * t ** 3 - 3 * t ** 2 + 1, -2 * t ** 3 + 3 * t ** 2, t ** 3 - 2 * t ** 2 + t, t ** 3 - t ** 2];

  prop([spread(2, 3, 8)])('Hermite segments with these tangents are the uniform Catmull-Rom curve (reflect ends)', (P) => {
    const T = catmullRomTangents(P);
    const h = hermiteSpline(P, T);
    const c = catmullRom(P);
    for (let k = 0; k <= 16; k++) {
      const u = (k / 16) * c.segmentCount;
      expect(h.point(u)).toBeVec(c.point(u), 1e-11);
    }
    // Interior tangents are the half chords Pᵢ₋₁ → Pᵢ₊₁; the reflected ends give P₁ − P₀ and Pₙ₋₁ − Pₙ₋₂.
    for (let i = 1; i + 1 < P.length; i++) expect(T[i]).toBeVec(scale(sub(P[i + 1], P[i - 1]), 0.5), 1e-12);
    expect(T[0]).toBeVec(sub(P[1], P[0]), 1e-12);
    expect(T[P.length - 1]).toBeVec(sub(P[P.length - 1], P[P.length - 2]), 1e-12);
  });

  it('a closed loop is Hermite segments P₀ → … → Pₙ₋₁ → P₀ with wrapped tangents', () => {
    const P = randomPoints(7, 6, 2);
    const T = catmullRomTangents(P, { closed: true });
    expect(T[0]).toBeVec(scale(sub(P[1], P[5]), 0.5));
    const c = catmullRom(P, { closed: true });
    for (let s = 0; s < 6; s++) {
      for (const t of [0.2, 0.5, 0.9]) {
        const w = hermiteWeights(t);
        const [p0, p1, v0, v1] = [P[s], P[(s + 1) % 6], T[s], T[(s + 1) % 6]];
        const expected = [0, 1].map((j) => w[0] * p0[j] + w[1] * p1[j] + w[2] * v0[j] + w[3] * v1[j]);
        expect(c.point(s + t)).toBeVec(expected, 1e-11);
      }
    }
  });

  it("'duplicate' halves the end chords; 'none' has no tangent at the first and last point", () => {
    const d = catmullRomTangents(P5, { ends: 'duplicate' });
    expect(d[0]).toBeVec([0.5, 1]);
    expect(d[4]).toBeVec([1, 0.5]);
    const n = catmullRomTangents(P5, { ends: 'none' });
    expect(n[0]).toBeNull();
    expect(n[4]).toBeNull();
    expect(n[2]).toBeVec([1.5, -1]);
  });
});

describe('selfIntersections (loops within a segment)', () => {
  // The symmetric Hermite segment (0,0) → (1,0) with v0 = (a, b), v1 = (a, −b): y(t) = b·t(1 − t) is symmetric
  // about t = ½, and x(t) = ½ has roots besides t = ½ exactly when t(1 − t) = 1 / (2(a − 1)) ∈ (0, ¼), i.e.
  // a > 3 (a = 3 is the cusp). Worked by hand from the Hermite basis.
  const symmetric = (a: number, b: number) => hermiteSpline([[0, 0], [1, 0]], [[a, b], [a, -b]]);

  it('finds the one crossing of a looping Hermite segment where the closed form puts it', () => {
    const hits = selfIntersections(symmetric(4, 2));
    expect(hits).toHaveLength(1);
    const t = (1 - Math.sqrt(1 / 3)) / 2; // t(1 − t) = 1/6
    expect([hits[0].u1, hits[0].u2]).toBeVec([t, 1 - t], 1e-12);
    expect(hits[0].point).toBeVec([0.5, 2 / 6], 1e-12);
    expect(hits[0].segment).toBe(0);
  });

  prop([fc.double({ min: 3.3, max: 12, noNaN: true }), fc.double({ min: 0.3, max: 6, noNaN: true })])('a > 3 loops once, at t(1 − t) = 1/(2(a − 1))', (a, b) => {
    const hits = selfIntersections(symmetric(a, b), 128);
    expect(hits).toHaveLength(1);
    expect(hits[0].u1 * (1 - hits[0].u1)).toBeVec(1 / (2 * (a - 1)), 1e-9);
    expect(hits[0].u1 + hits[0].u2).toBeVec(1, 1e-9);
  });

  prop([fc.double({ min: 0, max: 2.9, noNaN: true }), fc.double({ min: 0.3, max: 6, noNaN: true })])('a < 3 does not loop', (a, b) => {
    expect(selfIntersections(symmetric(a, b))).toEqual([]);
  });

  // Yuksel, Schaefer and Keyser (CAD 2011) prove it: centripetal Catmull-Rom never loops within a segment.
  prop([spread(2, 4, 7)])('centripetal Catmull-Rom segments never cross themselves', (P) => {
    expect(selfIntersections(catmullRom(P, { alpha: 0.5, ends: 'none' }))).toEqual([]);
  });

  it('uniform Catmull-Rom loops where a short chord sits between long ones; centripetal and chordal do not', () => {
    const P = [[-5.5, 2], [-4.9, -2.5], [-0.3, 0.5], [0.3, 0.5], [4.9, -2.5], [5.5, 2]];
    const uniform = selfIntersections(catmullRom(P, { ends: 'none' }));
    expect(uniform.map((h) => h.segment)).toEqual([1]);
    // The middle segment is symmetric about x = 0, so it crosses itself on that line.
    expect(uniform[0].point[0]).toBeVec(0, 1e-9);
    expect(selfIntersections(catmullRom(P, { alpha: 0.5, ends: 'none' }))).toEqual([]);
    expect(selfIntersections(catmullRom(P, { alpha: 1, ends: 'none' }))).toEqual([]);
  });

  it('reports every looping segment of a spline, in order, and reads x, y of a 3D spline', () => {
    // Two symmetric segments with a = 4 (the second with b = −2), z ignored.
    const two = hermiteSpline([[0, 0, 5], [1, 0, 5], [2, 0, 5]], [[4, 2, 0], [4, -2, 9], [4, 2, 0]]);
    expect(selfIntersections(two).map((h) => h.segment)).toEqual([0, 1]);
  });

  it('rejects too few samples and non-planar input', () => {
    expect(() => selfIntersections(symmetric(4, 1), 2)).toThrow(/^samplesPerSegment/);
    expect(() => selfIntersections(hermiteSpline([[0], [1]], [[1], [1]]))).toThrow(/^spline/);
  });
});

describe('pointsOnCurve (which control points a curve passes through, measured)', () => {
  const P = randomPoints(21, 7, 2);
  it('interpolating curves list all their points; Catmull-Rom with ends "none" all but the first and last', () => {
    expect(pointsOnCurve(naturalSpline(P), P)).toEqual([0, 1, 2, 3, 4, 5, 6]);
    expect(pointsOnCurve(hermiteSpline(P, catmullRomTangents(P)), P)).toEqual([0, 1, 2, 3, 4, 5, 6]);
    expect(pointsOnCurve(catmullRom(P, { ends: 'none' }), P)).toEqual([1, 2, 3, 4, 5]);
  });
  it('a piecewise cubic Bezier passes through its segment ends P₀, P₃, P₆ only', () => {
    expect(pointsOnCurve(bezierSpline(P), P)).toEqual([0, 3, 6]);
  });
  it('a B-spline passes through none of generic points, but through the inner ones of evenly spaced collinear points', () => {
    // Its joint points are (Pᵢ₋₁ + 4Pᵢ + Pᵢ₊₁)/6, which equals Pᵢ exactly when Pᵢ is the midpoint of its neighbours.
    expect(pointsOnCurve(bSpline(P), P)).toEqual([]);
    const line = [0, 1, 2, 3, 4, 5].map((i) => [i - 2, 0.5 * i]);
    expect(pointsOnCurve(bSpline(line), line)).toEqual([1, 2, 3, 4]);
  });
  it('honours a given tolerance and checks its input', () => {
    const s = bSpline(P);
    const near = s.point(1.5).map((x) => x + 0.01);
    expect(pointsOnCurve(s, [near])).toEqual([]);
    expect(pointsOnCurve(s, [near], 0.02)).toEqual([0]);
    expect(() => pointsOnCurve(s, [[1, 2, 3]])).toThrow(/^points\[0\]/);
    expect(() => pointsOnCurve(s, P, -1)).toThrow(/^tolerance/);
  });
});

describe('continuityClass', () => {
  it('names the strongest class: C² B-spline, C¹ Catmull-Rom, G¹ and C⁰ Bezier joints', () => {
    const P = randomPoints(5, 7, 2);
    expect(continuityClass(continuity(bSpline(P), 2))).toBe('C2');
    expect(continuityClass(continuity(naturalSpline(P), 3))).toBe('C2');
    expect(continuityClass(continuity(catmullRom(P), 2))).toBe('C1');
    expect(continuityClass(continuity(bezierSpline([[0, 0], [1, 0], [2, 1], [3, 2], [5, 4], [6, 3], [7, 3]]), 1))).toBe('G1');
    expect(continuityClass(continuity(bezierSpline([[0, 0], [1, 1], [2, 1], [3, 0], [4, 2], [5, 2], [6, 0]]), 1))).toBe('C0');
  });
  it("is 'none' when the pieces do not meet", () => {
    const gap: ContinuityReport = { c0: false, c1: false, c2: false, g1: false, jumps: { position: 1, velocity: 0, acceleration: 0, tangentAngle: 0 } };
    expect(continuityClass(gap)).toBe('none');
  });
});
