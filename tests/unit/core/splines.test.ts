import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bSpline, bezierPoint, bezierSegments, bezierSpline, catmullRom, continuity, hermite, hermiteSpline, naturalSpline } from '../../../src/core';
import { norm, point, points, prop, randomPoints, sub, uniform, unit } from './helpers';

describe('naturalSpline', () => {
  it('reproduces the published natural spline of eˣ at 0, 1, 2, 3 (Burden & Faires, Numerical Analysis, §3.5)', () => {
    // S_j(x) = a_j + b_j (x − x_j) + c_j (x − x_j)² + d_j (x − x_j)³, printed to 5 decimals.
    const published = [
      { a: 1, b: 1.466, c: 0, d: 0.25228 },
      { a: 2.71828, b: 2.22285, c: 0.75685, d: 1.69107 },
      { a: 7.38906, b: 8.80977, c: 5.83007, d: -1.94336 },
    ];
    const s = naturalSpline([[1], [Math.E], [Math.E ** 2], [Math.E ** 3]]);
    published.forEach(({ a, b, c, d }, j) => {
      const [ca, cb, cc, cd] = s.segmentCoefficients(j);
      expect([cd[0], cc[0], cb[0], ca[0]]).toBeVec([a, b, c, d], 1e-5);
    });
  });

  prop([points(2, 2, 9)])('passes through the points, is C² at every joint and has Q″ = 0 at both ends', (P) => {
    const s = naturalSpline(P);
    P.forEach((p, i) => expect(s.point(i)).toBeVec(p, 1e-12));
    for (let j = 1; j < s.segmentCount; j++) expect(continuity(s, j, 1e-9).c2).toBe(true);
    expect(s.derivative(0, 2)).toBeVec([0, 0], 1e-12);
    expect(s.derivative(s.segmentCount, 2)).toBeVec([0, 0], 1e-12);
  });

  const knots = (n: number) =>
    fc.array(fc.double({ min: 0.1, max: 3, noNaN: true }), { minLength: n - 1, maxLength: n - 1 }).map((gaps) => gaps.reduce((k, g) => [...k, k[k.length - 1] + g], [0]));

  prop([points(3, 6).chain((P) => fc.tuple(fc.constant(P), knots(6)))])(
    'with uneven knots it is C² in the knot parameter τ (d/dτ = d/du ÷ hᵢ)',
    ([P, tau]) => {
      const s = naturalSpline(P, tau);
      expect(s.knots).toEqual(tau);
      P.forEach((p, i) => expect(s.point(s.uAtKnot(tau[i]))).toBeVec(p, 1e-12));
      for (let j = 1; j < 5; j++) {
        const hl = tau[j] - tau[j - 1], hr = tau[j + 1] - tau[j];
        for (const k of [1, 2] as const) {
          const left = s.derivative(j - 1e-12, k).map((x) => x / hl ** k);
          const right = s.derivative(j, k).map((x) => x / hr ** k);
          expect(left).toBeVec(right, 1e-7);
        }
      }
      expect(s.derivative(0, 2)).toBeVec([0, 0, 0], 1e-12);
      expect(s.derivative(5, 2)).toBeVec([0, 0, 0], 1e-12);
    },
  );

  it('uAtKnot maps knot values to u and clamps outside', () => {
    const s = naturalSpline([[0], [1], [5], [2]], [0, 2, 3, 7]);
    expect(s.uAtKnot(1)).toBeVec(0.5);
    expect(s.uAtKnot(3)).toBeVec(2);
    expect(s.uAtKnot(5)).toBeVec(2.5);
    expect(s.uAtKnot(-1)).toBe(0);
    expect(s.uAtKnot(9)).toBe(3);
  });

  it('collinear evenly spaced points give the straight line, two points a segment', () => {
    const s = naturalSpline([[0, 0], [1, 2], [2, 4], [3, 6]]);
    expect(s.point(1.5)).toBeVec([1.5, 3]);
    expect(s.derivative(2.2, 1)).toBeVec([1, 2]);
    expect(naturalSpline([[0, 0], [2, 2]]).point(0.25)).toBeVec([0.5, 0.5]);
  });
});

describe('bSpline', () => {
  prop([points(2, 4, 9), unit])('open: n − 3 segments, segment i is the B-spline basis blend of Pᵢ…Pᵢ₊₃', (P, t) => {
    const s = bSpline(P);
    expect(s.segmentCount).toBe(P.length - 3);
    const w = [(1 - t) ** 3 / 6, (3 * t ** 3 - 6 * t ** 2 + 4) / 6, (-3 * t ** 3 + 3 * t ** 2 + 3 * t + 1) / 6, t ** 3 / 6];
    for (let i = 0; i < s.segmentCount; i++) {
      const expected = [0, 1].map((j) => w.reduce((sum, wk, k) => sum + wk * P[i + k][j], 0));
      expect(s.point(i + t)).toBeVec(expected, 1e-12);
    }
  });

  prop([points(3, 5, 9)])('is C² at every joint, open and closed (including the seam)', (P) => {
    const open = bSpline(P);
    for (let j = 1; j < open.segmentCount; j++) expect(continuity(open, j, 1e-9).c2).toBe(true);
    const closed = bSpline(P, { closed: true });
    expect(closed.segmentCount).toBe(P.length);
    for (let j = 0; j < closed.segmentCount; j++) expect(continuity(closed, j, 1e-9).c2).toBe(true);
  });

  prop([points(2, 4), unit, uniform(0, 2 * Math.PI)])(
    'a segment lies in the convex hull of its 4 points (support function test in any direction)',
    (P, t, angle) => {
      const d = [Math.cos(angle), Math.sin(angle)];
      const q = bSpline(P).point(t);
      const support = Math.max(...P.map((p) => p[0] * d[0] + p[1] * d[1]));
      expect(q[0] * d[0] + q[1] * d[1]).toBeLessThanOrEqual(support + 1e-12);
    },
  );

  it('closed: u = i sits at (Pᵢ₋₁ + 4Pᵢ + Pᵢ₊₁)/6', () => {
    const P = [[0, 0], [6, 0], [6, 6], [0, 6]];
    const s = bSpline(P, { closed: true });
    expect(s.point(0)).toBeVec([1, 1]);
    expect(s.point(1)).toBeVec([5, 1]);
    expect(s.point(4)).toBeVec([1, 1]);
  });
});

describe('bezierSpline', () => {
  prop([points(3, 7), unit])('segment i is the cubic Bezier of points 3i … 3i + 3', (P, t) => {
    const s = bezierSpline(P);
    expect(s.segmentCount).toBe(2);
    expect(s.point(t)).toBeVec(bezierPoint(P.slice(0, 4), t), 1e-12);
    expect(s.point(1 + t)).toBeVec(bezierPoint(P.slice(3, 7), t), 1e-12);
    expect(s.derivative(0, 1)).toBeVec(sub(P[1], P[0]).map((x) => 3 * x), 1e-12);
    expect(s.derivative(2, 1)).toBeVec(sub(P[6], P[5]).map((x) => 3 * x), 1e-12);
  });

  it('rejects a point count that is not 3k + 1', () => {
    expect(() => bezierSpline(randomPoints(1, 6, 2))).toThrow(/^points must have 3k \+ 1/);
  });
});

describe('bezierSegments', () => {
  prop([points(2, 8), unit])('segment i is the cubic Bezier of points 4i … 4i + 3; the joint need not close', (P, t) => {
    const s = bezierSegments(P);
    expect(s.segmentCount).toBe(2);
    // u = 1 is the joint, which belongs to the right-hand segment (the Spline convention): t < 1 here.
    const left = Math.min(t, 1 - 2 ** -20);
    expect(s.point(left)).toBeVec(bezierPoint(P.slice(0, 4), left), 1e-12);
    expect(s.point(1 + t)).toBeVec(bezierPoint(P.slice(4, 8), t), 1e-12);
    expect(s.point(2)).toBeVec(P[7], 1e-12);
    // The broken joint: P3 on the left, P4 on the right.
    expect(continuity(s, 1).jumps.position).toBeVec(norm(sub(P[3], P[4])), 1e-12);
  });

  it('with shared joints it is bezierSpline', () => {
    const P = randomPoints(5, 7, 3);
    const a = bezierSpline(P);
    const b = bezierSegments([...P.slice(0, 4), ...P.slice(3, 7)]);
    for (const u of [0, 0.3, 1, 1.6, 2]) expect(b.point(u)).toBeVec(a.point(u), 1e-12);
  });

  it('rejects a point count that is not 4k', () => {
    expect(() => bezierSegments(randomPoints(1, 7, 2))).toThrow(/^points must have 4k points/);
  });
});

describe('hermiteSpline', () => {
  prop([point(2), point(2), point(2), point(2), unit])('a single segment is hermite(p0, p1, v0, v1, t)', (p0, p1, v0, v1, t) => {
    const s = hermiteSpline([p0, p1], [v0, v1]);
    expect(s.segmentCount).toBe(1);
    expect(s.dimension).toBe(2);
    expect(s.point(t)).toBeVec(hermite(p0, p1, v0, v1, t), 1e-12);
    expect(s.derivative(0, 1)).toBeVec(v0, 1e-12);
    expect(s.derivative(1, 1)).toBeVec(v1, 1e-12);
  });

  prop([points(3, 3, 6).chain((P) => fc.tuple(fc.constant(P), points(3, P.length)))])('is C¹ at every joint', ([P, V]) => {
    const s = hermiteSpline(P, V);
    for (let j = 1; j < s.segmentCount; j++) expect(continuity(s, j).c1).toBe(true);
  });

  it('needs as many tangents as points', () => {
    expect(() => hermiteSpline([[0], [1]], [[0]])).toThrow(/^tangents/);
  });
});

describe('Spline parameter handling and sampling', () => {
  const P = [[0, 0], [1, 2], [3, 3], [4, 0], [6, 1]];

  it('open splines clamp u to [0, segmentCount]; at a joint they use the right-hand segment', () => {
    const s = naturalSpline(P);
    expect(s.point(-5)).toBeVec(P[0]);
    expect(s.point(99)).toBeVec(P[4]);
    expect(s.derivative(-5, 1)).toBeVec(s.derivative(0, 1));
    expect(s.derivative(2, 3)).toBeVec(s.segmentCoefficients(2)[0].map((a) => 6 * a));
  });

  it('closed splines wrap u modulo segmentCount', () => {
    const s = bSpline(P, { closed: true });
    expect(s.point(5 + 1.25)).toBeVec(s.point(1.25));
    expect(s.point(-3.75)).toBeVec(s.point(1.25));
    expect(s.point(5)).toBeVec(s.point(0));
  });

  it('closed splines wrap a tiny negative u to the start of segment 0 (the right-hand side of the seam)', () => {
    // −1e-17 % 5 + 5 rounds to 5 itself; wrapped into [0, 5) it must become 0, not the end of the
    // last segment. A centripetal loop is only G¹ at the seam, so the two sides' derivatives differ.
    const loop = catmullRom(P, { alpha: 0.5, closed: true });
    const right = loop.derivative(0, 1), left = loop.derivative(5 - 1e-12, 1);
    expect(norm(sub(right, left))).toBeGreaterThan(0.1);
    expect(loop.derivative(-1e-17, 1)).toBeVec(right);
    expect(loop.derivative(-1e-17, 2)).toBeVec(loop.derivative(0, 2));
    expect(loop.point(-1e-17)).toBeVec(P[0]);
  });

  it('point and derivative write into out (and return it)', () => {
    const s = naturalSpline(P);
    const out = [7, 7];
    expect(s.point(1.5, out)).toBe(out);
    expect(out).toBeVec(s.point(1.5));
    expect(s.derivative(1.5, 1, out)).toBe(out);
    expect(out).toBeVec(s.derivative(1.5, 1));
  });

  it('sampleInto writes n points evenly spaced in u, interleaved, into Float64Array and Float32Array', () => {
    const s = naturalSpline(randomPoints(5, 6, 3));
    const n = 41;
    const f64 = new Float64Array(3 * n), f32 = new Float32Array(3 * n + 5);
    expect(s.sampleInto(f64, n)).toBe(f64);
    s.sampleInto(f32, n);
    for (let k = 0; k < n; k++) {
      const q = s.point((k * s.segmentCount) / (n - 1));
      expect(f64.subarray(3 * k, 3 * k + 3)).toBeVec(q, 1e-12);
      expect(f32.subarray(3 * k, 3 * k + 3)).toBeVec(q, 1e-6);
    }
    expect(f32.subarray(3 * n)).toEqual(new Float32Array(5)); // nothing written past n points
    expect(f64.subarray(0, 3)).toBeVec(s.point(0));
    expect(f64.subarray(3 * n - 3)).toBeVec(s.point(s.segmentCount));
  });

  prop([fc.integer({ min: 1, max: 4 }), fc.integer({ min: 4, max: 12 }), fc.integer({ min: 2, max: 70 }), fc.boolean()])(
    'sampleInto equals point(k·segmentCount/(n − 1)) for any dimension, segment count and n, open or closed',
    (dim, count, n, closed) => {
      const s = catmullRom(randomPoints(count * dim + n, count, dim), { closed });
      const out = new Float64Array(n * dim);
      s.sampleInto(out, n);
      for (let k = 0; k < n; k++) {
        expect(out.subarray(k * dim, (k + 1) * dim)).toBeVec(s.point((k * s.segmentCount) / (n - 1)), 1e-12);
      }
      if (closed) expect(out.subarray((n - 1) * dim)).toBeVec(out.subarray(0, dim), 1e-12);
    },
  );

  prop([fc.integer({ min: 1, max: 4 }), fc.integer({ min: 4, max: 12 }), fc.integer({ min: 2, max: 70 }), fc.boolean(), fc.constantFrom(1, 2, 3)])(
    'sampleInto(out, n, order) equals derivative(k·segmentCount/(n − 1), order), open or closed, any dimension',
    (dim, count, n, closed, order) => {
      const P = randomPoints(count * dim + n + 7 * order, count, dim);
      for (const s of [bSpline(P, { closed }), catmullRom(P, { closed, alpha: 0.5 })]) {
        const out = new Float64Array(n * dim);
        expect(s.sampleInto(out, n, order)).toBe(out);
        for (let k = 0; k < n; k++) {
          const d = s.derivative((k * s.segmentCount) / (n - 1), order);
          expect(out.subarray(k * dim, (k + 1) * dim)).toBeVec(d, 1e-12 * Math.max(1, ...d.map(Math.abs)));
        }
      }
    },
  );

  it('sampleInto derivatives of the twisted cubic (t, t², t³) are (1, 2t, 3t²), (0, 2, 6t), (0, 0, 6)', () => {
    // Written as one Hermite segment: p0 = 0, p1 = (1, 1, 1), v0 = (1, 0, 0), v1 = (1, 2, 3).
    const s = hermiteSpline([[0, 0, 0], [1, 1, 1]], [[1, 0, 0], [1, 2, 3]]);
    const n = 5;
    const d1 = s.sampleInto(new Float64Array(3 * n), n, 1);
    const d2 = s.sampleInto(new Float64Array(3 * n), n, 2);
    const d3 = s.sampleInto(new Float32Array(3 * n), n, 3);
    for (let k = 0; k < n; k++) {
      const t = k / (n - 1);
      expect(d1.subarray(3 * k, 3 * k + 3)).toBeVec([1, 2 * t, 3 * t * t], 1e-14);
      expect(d2.subarray(3 * k, 3 * k + 3)).toBeVec([0, 2, 6 * t], 1e-14);
      expect(d3.subarray(3 * k, 3 * k + 3)).toBeVec([0, 0, 6], 1e-7);
    }
    // order 0 is the default and the points themselves.
    expect(s.sampleInto(new Float64Array(3 * n), n, 0)).toEqual(s.sampleInto(new Float64Array(3 * n), n));
    expect(() => s.sampleInto(new Float64Array(3 * n), n, 4 as 1)).toThrow(/^order/);
  });

  it('sampleInto rejects a too-short buffer or n < 2', () => {
    const s = naturalSpline(P);
    expect(() => s.sampleInto(new Float32Array(9), 5)).toThrow(/^out/);
    expect(() => s.sampleInto(new Float32Array(10), 1)).toThrow(/^n/);
  });

  it('segmentCoefficients returns [a, b, c, d] of one segment', () => {
    const s = hermiteSpline([[0, 0], [1, 1]], [[0, 0], [2, 3]]);
    // Q = (t², t³): a = (0, 1), b = (1, 0), c = d = 0.
    expect(s.segmentCoefficients(0).flat()).toBeVec([0, 1, 1, 0, 0, 0, 0, 0]);
    expect(() => s.segmentCoefficients(1)).toThrow(/^segment/);
  });
});
