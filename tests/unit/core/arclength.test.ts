import { CatmullRomCurve3, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { arcLength, bezierSpline, catmullRom, hermiteSpline, naturalSpline } from '../../../src/core';
import { uAtSolverSteps } from '../../../src/core/arclength';
import { prop, randomPoints, unit } from './helpers';

// Closed-form arc lengths of polynomial curves:
//   parabola (t, t²):        s(t) = t√(1 + 4t²)/2 + asinh(2t)/4
//   semicubical (t², t³):    s(t) = ((4 + 9t²)^{3/2} − 8)/27   (speed t√(4 + 9t²), vanishing at t = 0)
const parabolaLength = (t: number) => (t * Math.sqrt(1 + 4 * t * t)) / 2 + Math.asinh(2 * t) / 4;
const neileLength = (t: number) => ((4 + 9 * t * t) ** 1.5 - 8) / 27;
const neileSigned = (t: number) => Math.sign(t) * neileLength(Math.abs(t));

// (t, t²) as a cubic Bezier: the quadratic (0,0), (½,0), (1,1) degree-elevated.
const parabola = () => bezierSpline([[0, 0], [1 / 3, 0], [2 / 3, 1 / 3], [1, 1]]);
// (t², t³) as a Hermite segment: Q(0) = 0, Q(1) = (1, 1), Q'(0) = 0, Q'(1) = (2, 3).
const neile = () => hermiteSpline([[0, 0], [1, 1]], [[0, 0], [2, 3]]);

describe('arcLength against closed forms', () => {
  it('parabola: total length and distanceAt to 1e-12', () => {
    const a = arcLength(parabola());
    expect(a.length).toBeVec(parabolaLength(1), 1e-12);
    for (const t of [0, 0.1, 0.33, 0.5, 0.77, 1]) expect(a.distanceAt(t)).toBeVec(parabolaLength(t), 1e-12);
  });

  it('semicubical parabola (speed 0 at the start): length, distanceAt and uAt', () => {
    const a = arcLength(neile());
    expect(a.length).toBeVec(neileLength(1), 1e-12);
    for (const t of [0.05, 0.3, 0.6, 0.95]) expect(a.distanceAt(t)).toBeVec(neileLength(t), 1e-12);
    // Inverse in closed form: t = √(((27s + 8)^{2/3} − 4)/9).
    for (const s of [0.01, 0.2, 0.7, 1.3]) expect(a.uAt(s)).toBeVec(Math.sqrt(((27 * s + 8) ** (2 / 3) - 4) / 9), 1e-11);
  });

  it('a cusp inside the segment (speed |t − 0.3|·√(4 + 9(t − 0.3)²)) is still integrated to 1e-12', () => {
    // Q(t) = ((t − 0.3)², (t − 0.3)³) as a Hermite segment.
    const c = 0.3;
    const s = hermiteSpline([[c * c, -(c ** 3)], [(1 - c) ** 2, (1 - c) ** 3]], [[-2 * c, 3 * c * c], [2 * (1 - c), 3 * (1 - c) ** 2]]);
    const a = arcLength(s);
    expect(a.length).toBeVec(neileLength(c) + neileLength(1 - c), 1e-12);
    for (const t of [0.1, 0.3, 0.31, 0.9]) expect(a.distanceAt(t)).toBeVec(neileSigned(t - c) + neileLength(c), 1e-12);
  });

  it('several segments: a natural spline through collinear evenly spaced points is its chord', () => {
    const a = arcLength(naturalSpline([[0, 0, 0], [1, 2, 2], [2, 4, 4], [3, 6, 6]]));
    expect(a.length).toBeVec(9);
    expect(a.distanceAt(1.5)).toBeVec(4.5);
    expect(a.uAt(6)).toBeVec(2);
  });
});

describe('arcLength against three.js', () => {
  // Independent reference: three's own points, chord sums at N, 2N, 4N samples, Richardson-extrapolated
  // (the chord-sum error is c₂/N² + c₄/N⁴ + … with the joints on sample points).
  function richardson(curve: CatmullRomCurve3, segments: number): number {
    const chords = (n: number) => {
      const a = new Vector3(), b = new Vector3();
      let sum = 0;
      curve.getPoint(0, a);
      for (let k = 1; k <= n; k++) {
        curve.getPoint(k / n, b);
        sum += a.distanceTo(b);
        a.copy(b);
      }
      return sum;
    };
    const [l1, l2, l3] = [128, 256, 512].map((per) => chords(segments * per));
    const r1 = (4 * l2 - l1) / 3, r2 = (4 * l3 - l2) / 3;
    return (16 * r2 - r1) / 15;
  }

  for (const [type, alpha] of [['catmullrom', 0], ['centripetal', 0.5], ['chordal', 1]] as const) {
    it(`16-point ${type} Catmull-Rom: length agrees to 1e-10`, () => {
      const P = randomPoints(16, 16, 3);
      const ours = arcLength(catmullRom(P, { alpha }));
      const theirs = richardson(new CatmullRomCurve3(P.map((p) => new Vector3(...p)), false, type), 15);
      expect(ours.length).toBeVec(theirs, 1e-10);
    });
  }
});

describe('distanceAt and uAt', () => {
  const spline = catmullRom(randomPoints(3, 9, 3), { alpha: 0.5 });
  const a = arcLength(spline);

  prop([unit])('uAt inverts distanceAt', (f) => {
    const s = f * a.length;
    expect(a.distanceAt(a.uAt(s))).toBeVec(s, 1e-12);
    const u = f * spline.segmentCount;
    expect(a.uAt(a.distanceAt(u))).toBeVec(u, 1e-9);
  });

  it('distanceAt is increasing and reaches the length; uAt(0) = 0 and uAt(length) = segmentCount', () => {
    let last = -1;
    for (let k = 0; k <= 200; k++) {
      const d = a.distanceAt((k / 200) * spline.segmentCount);
      expect(d).toBeGreaterThan(last);
      last = d;
    }
    expect(a.distanceAt(spline.segmentCount)).toBe(a.length);
    expect(a.uAt(0)).toBe(0);
    expect(a.uAt(a.length)).toBe(spline.segmentCount);
  });

  it('uAt gives constant speed: equal distance steps are equal arc-length steps', () => {
    const n = 50;
    const us = Array.from({ length: n + 1 }, (_, k) => a.uAt((k / n) * a.length));
    for (let k = 1; k <= n; k++) expect(a.distanceAt(us[k]) - a.distanceAt(us[k - 1])).toBeVec(a.length / n, 1e-10);
  });

  it('open curves clamp, closed curves wrap', () => {
    expect(a.distanceAt(-1)).toBe(0);
    expect(a.distanceAt(100)).toBe(a.length);
    expect(a.uAt(-3)).toBe(0);
    expect(a.uAt(a.length + 3)).toBe(spline.segmentCount);
    const loop = catmullRom(randomPoints(8, 6, 2), { closed: true, alpha: 0.5 });
    const b = arcLength(loop);
    expect(b.distanceAt(loop.segmentCount)).toBe(b.length);
    expect(b.distanceAt(loop.segmentCount + 1.5)).toBeVec(b.distanceAt(1.5), 1e-12);
    expect(b.distanceAt(-0.5)).toBeVec(b.distanceAt(loop.segmentCount - 0.5), 1e-12);
    expect(b.uAt(b.length * 2.25)).toBeVec(b.uAt(b.length * 0.25), 1e-12);
    expect(b.uAt(-0.1 * b.length)).toBeVec(b.uAt(0.9 * b.length), 1e-12);
  });

  it('a curve that does not move has length 0 and never gives NaN', () => {
    const still = arcLength(catmullRom([[2, 2], [2, 2], [2, 2]], { alpha: 0.5 }));
    expect(still.length).toBe(0);
    expect(still.distanceAt(1.3)).toBe(0);
    expect(still.uAt(5)).toBe(0);
    const pause = arcLength(hermiteSpline([[0, 0], [0, 0], [1, 0]], [[0, 0], [0, 0], [0, 0]]));
    expect(pause.length).toBeVec(1);
    expect(pause.uAt(0.5)).toBeVec(1.5); // smoothstep 3t² − 2t³ = ½ at t = ½, in segment 1
  });
});

describe('uAt converges like Newton (solver steps counted through the internal uAtSolverSteps hook)', () => {
  // Newton doubles the correct digits per step, so from the first guess (proportional to the distance
  // inside one leaf of the table) it reaches its 1e-15 stopping step in a handful of steps. A wrong step
  // (a flipped sign, say) is caught by the bracket and falls back to bisection, which still returns the
  // right u but needs log₂(leaf width / 1e-15) ≈ 40 steps: only the step count can tell, and wall time
  // is far too noisy for a unit test.
  function maxSteps(a: ReturnType<typeof arcLength>, queries = 200): number {
    let most = 0;
    for (let k = 1; k < queries; k++) {
      a.uAt((k / queries) * a.length);
      most = Math.max(most, uAtSolverSteps.last);
    }
    return most;
  }

  it('at most 6 steps per call on smooth curves', () => {
    expect(maxSteps(arcLength(catmullRom(randomPoints(3, 9, 3), { alpha: 0.5 })))).toBeLessThanOrEqual(6);
    expect(maxSteps(arcLength(catmullRom(randomPoints(4, 7, 2))))).toBeLessThanOrEqual(6);
    expect(maxSteps(arcLength(parabola()))).toBeLessThanOrEqual(6);
  });

  it('at most 12 where the curve stops: x = (2t − 1)³, with u = (∛(s − 1) + 1)/2 in closed form', () => {
    // Speed 6(2t − 1)² vanishes to second order at t = ½, where Newton's step is far too long.
    const a = arcLength(hermiteSpline([[-1, 0], [1, 0]], [[6, 0], [6, 0]]));
    expect(a.length).toBeVec(2, 1e-12);
    for (const s of [0.1, 0.5, 1.5, 1.9]) expect(a.uAt(s)).toBeVec((Math.cbrt(s - 1) + 1) / 2, 1e-12);
    expect(maxSteps(a)).toBeLessThanOrEqual(12);
  });

  it('uAt at the ends and on a still curve takes no solver step', () => {
    const a = arcLength(parabola());
    a.uAt(0);
    expect(uAtSolverSteps.last).toBe(0);
    a.uAt(a.length);
    expect(uAtSolverSteps.last).toBe(0);
  });
});
