import fc from 'fast-check';
import { CatmullRomCurve3, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { catmullRom, continuity } from '../../../src/core';
import type { Spline } from '../../../src/core';
import { add, minPairDistance, mix, norm, points, prop, randomPoints, scale, sub, unit, wildCoord } from './helpers';

// Barry & Goldman's pyramid (SIGGRAPH 1988) written out independently: knots t₀ = 0,
// tᵢ₊₁ = tᵢ + |Pᵢ₊₁ − Pᵢ|^alpha, evaluated at t = t₁ + s(t₂ − t₁).
function barryGoldman(P0: number[], P1: number[], P2: number[], P3: number[], alpha: number, s: number): number[] {
  const t0 = 0;
  const t1 = t0 + norm(sub(P1, P0)) ** alpha;
  const t2 = t1 + norm(sub(P2, P1)) ** alpha;
  const t3 = t2 + norm(sub(P3, P2)) ** alpha;
  const t = t1 + s * (t2 - t1);
  const A1 = mix(P0, P1, (t - t0) / (t1 - t0));
  const A2 = mix(P1, P2, (t - t1) / (t2 - t1));
  const A3 = mix(P2, P3, (t - t2) / (t3 - t2));
  const B1 = mix(A1, A2, (t - t0) / (t2 - t0));
  const B2 = mix(A2, A3, (t - t1) / (t3 - t1));
  return mix(B1, B2, (t - t1) / (t2 - t1));
}

function threeCurve(P: number[][], closed: boolean, type: 'centripetal' | 'chordal' | 'catmullrom'): CatmullRomCurve3 {
  return new CatmullRomCurve3(P.map((p) => new Vector3(...p)), closed, type, 0.5);
}

function expectMatchesThree(ours: Spline, theirs: CatmullRomCurve3, samples = 97): void {
  const v = new Vector3();
  const mine: number[] = [], reference: number[] = [];
  for (let k = 0; k <= samples; k++) {
    const u = (k / samples) * ours.segmentCount;
    theirs.getPoint(u / ours.segmentCount, v);
    mine.push(...ours.point(u));
    reference.push(v.x, v.y, v.z);
  }
  expect(mine).toBeVec(reference, 1e-9); // one matcher call per curve keeps the property tests fast
}

// Points at least 0.5 apart so the non-uniform knots stay well conditioned (and Pᵢ₋₁ ≠ Pᵢ₊₁).
const spread = (min: number, max: number) => points(3, min, max).filter((P) => minPairDistance(P) > 0.5);

describe('uniform Catmull-Rom (alpha 0, the lecture\'s matrix)', () => {
  prop([spread(2, 8)])('passes through every point (open, reflect ends)', (P) => {
    const c = catmullRom(P);
    expect(c.segmentCount).toBe(P.length - 1);
    P.forEach((p, i) => expect(c.point(i)).toBeVec(p, 1e-12));
  });

  prop([spread(3, 8)])('tangent at Pᵢ is (Pᵢ₊₁ − Pᵢ₋₁)/2, on both sides of the joint', (P) => {
    const c = catmullRom(P);
    for (let i = 1; i < P.length - 1; i++) {
      const expected = scale(sub(P[i + 1], P[i - 1]), 0.5);
      expect(c.derivative(i, 1)).toBeVec(expected, 1e-12); // right side (segment i)
      expect(c.derivative(i - 1e-12, 1)).toBeVec(expected, 1e-9); // left side (segment i − 1)
    }
    // 'reflect' ends: P₋₁ = 2P₀ − P₁, so the end tangent is P₁ − P₀.
    expect(c.derivative(0, 1)).toBeVec(sub(P[1], P[0]), 1e-12);
  });

  prop([spread(4, 8), unit])('segment i is the Hermite curve with tangents (Pᵢ₊₁ − Pᵢ₋₁)/2 and (Pᵢ₊₂ − Pᵢ)/2', (P, t) => {
    const c = catmullRom(P, { ends: 'none' });
    expect(c.segmentCount).toBe(P.length - 3);
    const h = [2 * t ** 3 - 3 * t ** 2 + 1, -2 * t ** 3 + 3 * t ** 2, t ** 3 - 2 * t ** 2 + t, t ** 3 - t ** 2];
    for (let s = 0; s < c.segmentCount; s++) {
      const [p0, p1, p2, p3] = P.slice(s, s + 4);
      const v1 = scale(sub(p2, p0), 0.5), v2 = scale(sub(p3, p1), 0.5);
      expect(c.point(s + t)).toBeVec(add(scale(p1, h[0]), scale(p2, h[1]), scale(v1, h[2]), scale(v2, h[3])), 1e-11);
    }
  });

  prop([spread(3, 8)])('is C¹ at every joint (continuity reports c1 and g1)', (P) => {
    const c = catmullRom(P);
    for (let j = 1; j < c.segmentCount; j++) {
      const r = continuity(c, j);
      expect(r.c0 && r.c1 && r.g1).toBe(true);
    }
  });

  it('matches three.js CatmullRomCurve3 "catmullrom" (tension 0.5), open and closed', () => {
    for (const seed of [1, 2, 3]) {
      const P = randomPoints(seed, 6 + seed, 3);
      expectMatchesThree(catmullRom(P, { ends: 'reflect' }), threeCurve(P, false, 'catmullrom'));
      expectMatchesThree(catmullRom(P, { closed: true }), threeCurve(P, true, 'catmullrom'));
    }
  });
});

describe('centripetal and chordal Catmull-Rom', () => {
  for (const [name, alpha] of [['centripetal', 0.5], ['chordal', 1]] as const) {
    it(`${name} matches three.js CatmullRomCurve3('${name}'), open (reflect ends) and closed`, () => {
      for (const seed of [11, 12, 13, 14]) {
        const P = randomPoints(seed, 5 + seed - 10, 3);
        expectMatchesThree(catmullRom(P, { alpha, ends: 'reflect' }), threeCurve(P, false, name));
        expectMatchesThree(catmullRom(P, { alpha, closed: true }), threeCurve(P, true, name));
      }
    });

    prop([spread(4, 7), unit])(`${name} segments equal the Barry–Goldman pyramid`, (P, s) => {
      const c = catmullRom(P, { alpha, ends: 'none' });
      for (let i = 0; i < c.segmentCount; i++) {
        expect(c.point(i + s)).toBeVec(barryGoldman(P[i], P[i + 1], P[i + 2], P[i + 3], alpha, s), 1e-9);
      }
    });

    prop([spread(2, 8)])(`${name} passes through every point`, (P) => {
      const c = catmullRom(P, { alpha });
      P.forEach((p, i) => expect(c.point(i)).toBeVec(p, 1e-12));
    });

    prop([spread(3, 8)])(`${name} is G¹ in u and C¹ in its knot parameter`, (P) => {
      const c = catmullRom(P, { alpha });
      for (let j = 1; j < c.segmentCount; j++) {
        // G¹ needs a direction: a non-uniform tangent can vanish (collinear points going back).
        if (norm(c.derivative(j, 1)) > 1e-6) expect(continuity(c, j, 1e-9).g1).toBe(true);
        // dQ/dτ = (dQ/du) / Δτ, with Δτ = |Pᵢ₊₁ − Pᵢ|^alpha the knot interval of each segment.
        const left = scale(c.derivative(j - 1e-13, 1), 1 / norm(sub(P[j], P[j - 1])) ** alpha);
        const right = scale(c.derivative(j, 1), 1 / norm(sub(P[j + 1], P[j])) ** alpha);
        expect(left).toBeVec(right, 1e-9);
      }
    });
  }

  it('is not C¹ in u where neighbouring chords differ in length', () => {
    const c = catmullRom([[0, 0, 0], [1, 0, 0], [5, 1, 0], [6, 3, 0]], { alpha: 0.5 });
    const r = continuity(c, 1);
    expect(r.g1).toBe(true);
    expect(r.c1).toBe(false);
    expect(r.jumps.velocity).toBeGreaterThan(0.1);
  });
});

describe('ends and closed loops', () => {
  const P = [[0, 0], [1, 2], [3, 3], [4, 0], [6, 1]];

  it("'duplicate' repeats the end points: end tangent (P₁ − P₀)/2", () => {
    const c = catmullRom(P, { ends: 'duplicate' });
    expect(c.segmentCount).toBe(4);
    expect(c.derivative(0, 1)).toBeVec(scale(sub(P[1], P[0]), 0.5));
    expect(c.derivative(4, 1)).toBeVec(scale(sub(P[4], P[3]), 0.5));
    P.forEach((p, i) => expect(c.point(i)).toBeVec(p));
  });

  it("'none' draws only P₁ … Pₙ₋₂ as on the slide", () => {
    const c = catmullRom(P, { ends: 'none' });
    expect(c.segmentCount).toBe(2);
    expect(c.point(0)).toBeVec(P[1]);
    expect(c.point(2)).toBeVec(P[3]);
  });

  it('closed loops pass through all points, are C¹ at every joint including the seam, and wrap u', () => {
    const c = catmullRom(P, { closed: true });
    expect(c.closed).toBe(true);
    expect(c.segmentCount).toBe(5);
    P.forEach((p, i) => expect(c.point(i)).toBeVec(p));
    expect(c.point(5)).toBeVec(P[0]);
    expect(c.derivative(0, 1)).toBeVec(scale(sub(P[1], P[4]), 0.5));
    for (let j = 0; j < 5; j++) expect(continuity(c, j).c1).toBe(true);
    expect(c.point(7.25)).toBeVec(c.point(2.25));
    expect(c.point(-0.75)).toBeVec(c.point(4.25));
  });
});

describe('degenerate Catmull-Rom input is defined', () => {
  for (const alpha of [0, 0.5, 1]) {
    it(`alpha ${alpha}: two points give the straight segment (reflect) or an eased one (duplicate)`, () => {
      const a = [1, 2, 3], b = [4, 6, 3];
      const c = catmullRom([a, b], { alpha });
      expect(c.segmentCount).toBe(1);
      for (const t of [0, 0.25, 0.5, 1]) expect(c.point(t)).toBeVec(mix(a, b, t));
      const d = catmullRom([a, b], { alpha, ends: 'duplicate' });
      // Tangents (b − a)/2 at both ends: Q = a + (b − a)(−t³ + 1.5t² + 0.5t).
      for (const t of [0, 0.25, 0.5, 1]) expect(d.point(t)).toBeVec(mix(a, b, -(t ** 3) + 1.5 * t * t + 0.5 * t));
    });

    it(`alpha ${alpha}: all points equal, and coincident neighbours, give finite curves through the points`, () => {
      const same = catmullRom([[2, 2], [2, 2], [2, 2], [2, 2]], { alpha });
      for (const u of [0, 0.5, 1.7, 3]) {
        expect(same.point(u)).toBeVec([2, 2]);
        expect(same.derivative(u, 1)).toBeVec([0, 0]);
      }
      const P = [[0, 0], [1, 1], [1, 1], [3, 0], [4, 2]];
      const c = catmullRom(P, { alpha, closed: true });
      for (let k = 0; k <= 50; k++) for (const x of c.point((k / 50) * 5)) expect(Number.isFinite(x)).toBe(true);
      P.forEach((p, i) => expect(c.point(i)).toBeVec(p));
    });
  }

  // three's CatmullRomCurve3.getPoint has the same fallback for repeated points (dt1 < 1e-4 → 1, then
  // dt0, dt2 < 1e-4 → dt1; our threshold is EPSILON): for exactly coincident points both must agree.
  const A = [0, 0, 0], B = [2, 1, -1], C = [3, 4, 0], D = [6, 3, 2], E = [7, 0, 1];
  const repeated: [string, number[][]][] = [
    ['first point doubled (the reflected P₋₁ coincides too)', [A, A, B, C, D]],
    ['an interior point doubled', [A, B, B, C, D]],
    ['an interior point tripled', [A, B, B, B, C, D]],
    ['last point doubled', [A, B, C, D, D]],
    ['two separate doublings', [A, B, B, C, D, D, E]],
    ['two points, doubled', [A, A, B, B]],
  ];
  for (const [name, alpha] of [['centripetal', 0.5], ['chordal', 1]] as const) {
    it(`${name}: coincident consecutive points give three.js's curve, open (reflect ends) and closed, with no NaN`, () => {
      for (const [, P] of repeated) {
        const open = catmullRom(P, { alpha });
        expectMatchesThree(open, threeCurve(P, false, name), 60);
        const closed = catmullRom(P, { alpha, closed: true });
        expectMatchesThree(closed, threeCurve(P, true, name), 60);
        for (const c of [open, closed]) {
          const out = new Float64Array(3 * 61);
          c.sampleInto(out, 61);
          for (const x of out) expect(Number.isFinite(x)).toBe(true);
        }
      }
      // A closed loop whose last point repeats the first: the seam segment has zero length.
      const seam = [A, B, C, D, A];
      expectMatchesThree(catmullRom(seam, { alpha, closed: true }), threeCurve(seam, true, name), 60);
    });

    prop([spread(4, 7), fc.array(fc.nat(6), { minLength: 1, maxLength: 3 }), fc.boolean()])(
      `${name}: random points with random repeats match three.js`,
      (base, repeats, closed) => {
        const P = base.slice();
        for (const r of repeats) P.splice(r % P.length, 0, P[r % P.length]);
        expectMatchesThree(catmullRom(P, { alpha, closed }), threeCurve(P, closed, name), 24);
      },
    );
  }

  prop([fc.constantFrom(0, 0.5, 1), fc.oneof(points(2, 2, 6), points(2, 2, 6, wildCoord))])('never produces NaN, whatever the points', (alpha, P) => {
    const c = catmullRom(P, { alpha });
    const out = new Float64Array(2 * 33);
    c.sampleInto(out, 33);
    for (const x of out) expect(Number.isFinite(x)).toBe(true);
  });
});
