import { describe, expect, it } from 'vitest';
import {
  BEZIER,
  HERMITE,
  arcLength,
  bSpline,
  basisWeights,
  basisWeightsDerivative,
  bernstein,
  bezierPoint,
  bezierSegments,
  bezierSpline,
  catmullRom,
  conditionNumber,
  continuity,
  cubicDerivative,
  cubicPoint,
  curvature,
  curvatureCombInto,
  curvatureVector,
  deCasteljau,
  hermite,
  hermiteSpline,
  imposeContinuity,
  lerp,
  naturalCubic,
  naturalSpline,
  powerCoefficients,
  splitBezier,
  torsion,
} from '../../../src/core';
import type { DerivativeOrder } from '../../../src/core';

// Bad input throws a RangeError whose message starts with the offending argument's name.
const G = [[0, 0], [1, 1], [2, 1], [3, 0]];
const spline = catmullRom([[0, 0], [1, 1], [2, 0]]);
const cases: [string, () => unknown, string][] = [
  ['lerp with a NaN coordinate', () => lerp([0, NaN], [1, 1], 0.5), 'p0[1]'],
  ['lerp with mismatched dimensions', () => lerp([0, 0], [1, 1, 1], 0.5), 'p1'],
  ['lerp with t = Infinity', () => lerp([0], [1], Infinity), 't'],
  ['hermite with a 2D tangent among 3D points', () => hermite([0, 0, 0], [1, 1, 1], [1, 0], [0, 0, 0], 0.5), 'v0'],
  ['hermite with t = NaN', () => hermite([0], [1], [0], [0], NaN), 't'],
  ['cubicPoint with a 3-row matrix', () => cubicPoint([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], G, 0.5), 'M'],
  ['cubicPoint with a short matrix row', () => cubicPoint([[1, 0, 0, 0], [0, 1, 0], [0, 0, 1, 0], [0, 0, 0, 1]], G, 0.5), 'M[1]'],
  ['cubicPoint with 3 geometry rows', () => cubicPoint(BEZIER, G.slice(0, 3), 0.5), 'G'],
  ['cubicPoint with an infinite geometry entry', () => cubicPoint(BEZIER, [[0, 0], [1, Infinity], [2, 1], [3, 0]], 0.5), 'G[1][1]'],
  ['cubicDerivative of order 4', () => cubicDerivative(BEZIER, G, 0.5, 4 as DerivativeOrder), 'order'],
  ['powerCoefficients with ragged G', () => powerCoefficients(HERMITE, [[0, 0], [1], [2, 1], [3, 0]]), 'G[1]'],
  ['basisWeights with t = NaN', () => basisWeights(HERMITE, NaN), 't'],
  ['basisWeightsDerivative of order 0', () => basisWeightsDerivative(HERMITE, 0.5, 0 as DerivativeOrder), 'order'],
  ['bernstein with fractional n', () => bernstein(2.5, 1, 0.5), 'n'],
  ['bernstein with fractional i', () => bernstein(3, 0.5, 0.5), 'i'],
  ['bezierPoint with no points', () => bezierPoint([], 0.5), 'points'],
  ['deCasteljau with t = NaN', () => deCasteljau(G, NaN), 't'],
  ['splitBezier with a string point', () => splitBezier([[0, 0], 'x' as unknown as number[]], 0.5), 'points[1]'],
  ['naturalCubic with 3 points', () => naturalCubic(G.slice(0, 3), [0, 1, 2, 3]), 'points'],
  ['naturalCubic with 3 parameters', () => naturalCubic(G, [0, 1, 2]), 'ts'],
  ['naturalSpline with 1 point', () => naturalSpline([[0, 0]]), 'points'],
  ['naturalSpline with decreasing knots', () => naturalSpline(G, [0, 2, 1, 3]), 'knots'],
  ['naturalSpline with too few knots', () => naturalSpline(G, [0, 1, 2]), 'knots'],
  ['catmullRom with 1 point', () => catmullRom([[0, 0]]), 'points'],
  ["catmullRom 'none' with 3 points", () => catmullRom(G.slice(0, 3), { ends: 'none' }), 'points'],
  ['catmullRom with alpha 2', () => catmullRom(G, { alpha: 2 }), 'options.alpha'],
  ['catmullRom with alpha NaN', () => catmullRom(G, { alpha: NaN }), 'options.alpha'],
  ['catmullRom with unknown ends', () => catmullRom(G, { ends: 'mirror' as 'none' }), 'options.ends'],
  ['catmullRom with mixed dimensions', () => catmullRom([[0, 0], [1, 1, 1]]), 'points[1]'],
  ['catmullRom with options = null', () => catmullRom(G, null as unknown as object), 'options'],
  ['bSpline with 3 points (open)', () => bSpline(G.slice(0, 3)), 'points'],
  ['bSpline with closed = "yes"', () => bSpline(G, { closed: 'yes' as unknown as boolean }), 'options.closed'],
  ['bezierSpline with 5 points', () => bezierSpline([...G, [4, 4]]), 'points'],
  ['hermiteSpline with mismatched tangent dimension', () => hermiteSpline([[0, 0], [1, 1]], [[0, 0], [1, 1, 1]]), 'tangents[1]'],
  ['spline.point at NaN', () => spline.point(NaN), 'u'],
  ['spline.derivative of order 5', () => spline.derivative(0.5, 5 as DerivativeOrder), 'order'],
  ['spline.sampleInto a plain array', () => spline.sampleInto([] as unknown as Float32Array, 4), 'out'],
  ['continuity at a fractional joint', () => continuity(spline, 0.5), 'joint'],
  ['arcLength().uAt(NaN)', () => arcLength(spline).uAt(NaN), 'distance'],
  ['arcLength().distanceAt(Infinity)', () => arcLength(spline).distanceAt(Infinity), 'u'],
  ['curvature with mismatched dimensions', () => curvature([1, 0], [0, 1, 0]), 'd2'],
  ['torsion with NaN', () => torsion([1, 0, 0], [0, 1, 0], [0, 0, NaN]), 'd3[2]'],
  ['curvatureVector with mismatched dimensions', () => curvatureVector([1, 0, 0], [0, 1]), 'd2'],
  ['curvatureCombInto with 1 tooth per segment', () => curvatureCombInto(new Float64Array(64), spline, 1, 1), 'perSegment'],
  ['curvatureCombInto into a short buffer', () => curvatureCombInto(new Float64Array(3), spline, 2, 1), 'out'],
  ['conditionNumber of a 2 × 3 matrix', () => conditionNumber([[1, 2, 3], [4, 5, 6]]), 'A[0]'],
  ['conditionNumber in the 2-norm', () => conditionNumber([[1]], 2 as 1), 'norm'],
  ['bezierSegments with 7 points', () => bezierSegments([...G, ...G.slice(0, 3)]), 'points'],
  ['imposeContinuity with 3 points in the first segment', () => imposeContinuity(G.slice(0, 3), G, 'C1'), 'first'],
  ['imposeContinuity with level G2', () => imposeContinuity(G, G, 'G2' as 'C1'), 'level'],
];

describe('bad input throws a RangeError naming the argument', () => {
  it.each(cases)('%s', (_, call, name) => {
    let error: unknown;
    try {
      call();
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(RangeError);
    expect((error as Error).message.startsWith(`${name} `)).toBe(true);
  });
});

describe('degenerate input is defined, never NaN', () => {
  const finite = (xs: ArrayLike<number>) => Array.from(xs).every(Number.isFinite);

  it('every constructor with all points equal gives the constant curve with zero derivatives', () => {
    const p = [1.5, -2, 3];
    const same = (n: number) => Array.from({ length: n }, () => p.slice());
    const splines = [
      naturalSpline(same(5)),
      naturalSpline(same(3), [0, 0.1, 7]),
      catmullRom(same(4), { alpha: 0.5 }),
      catmullRom(same(4), { alpha: 1, closed: true }),
      catmullRom(same(2), { ends: 'duplicate' }),
      bSpline(same(4)),
      bSpline(same(3), { closed: true }),
      bezierSpline(same(7)),
      hermiteSpline(same(2), [[0, 0, 0], [0, 0, 0]]),
    ];
    for (const s of splines) {
      for (const u of [-1, 0, 0.3, 1, 1.5, s.segmentCount, 42]) {
        expect(s.point(u)).toBeVec(p);
        for (const k of [1, 2, 3] as const) expect(s.derivative(u, k)).toBeVec([0, 0, 0]);
      }
      const a = arcLength(s);
      expect(a.length).toBeVec(0); // rounding of the ⅙ entries can leave ~1e-17
      expect(finite([a.uAt(1), a.distanceAt(0.5)])).toBe(true);
      expect(curvature(s.derivative(0.5, 1), s.derivative(0.5, 2))).toBe(0);
      expect(torsion(s.derivative(0.5, 1), s.derivative(0.5, 2), s.derivative(0.5, 3))).toBe(0);
    }
  });

  it('zero-length tangents and coincident control points', () => {
    expect(hermite([0, 0], [1, 1], [0, 0], [0, 0], 0.5)).toBeVec([0.5, 0.5]);
    const s = bezierSpline([[0, 0], [0, 0], [1, 1], [1, 1]]);
    expect(s.derivative(0, 1)).toBeVec([0, 0]);
    expect(finite(s.point(0.5))).toBe(true);
    expect(arcLength(s).length).toBeVec(Math.SQRT2, 1e-12);
    expect(bezierPoint([[0, 0], [0, 0]], 0.5)).toBeVec([0, 0]);
  });

  it('t outside [0, 1] is clamped for single curves', () => {
    expect(hermite([0], [1], [5], [5], -2)).toBeVec([0]);
    expect(hermite([0], [1], [5], [5], 3)).toBeVec([1]);
    expect(bernstein(3, 0, -1)).toBe(1);
    expect(bernstein(3, 3, 2)).toBe(1);
    expect(deCasteljau(G, 9)[3][0]).toBeVec(G[3]);
    expect(splitBezier(G, -1)[0].every((q) => q[0] === 0 && q[1] === 0)).toBe(true);
  });
});
