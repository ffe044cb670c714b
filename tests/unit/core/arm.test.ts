import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  ARM_DEFAULTS,
  ARM_STEP_IDS,
  applyToPoint,
  armConstruction,
  armPointInto,
  armPoseInto,
  identity,
  multiply,
  rotate2,
  translate2,
  type ArmParams,
} from '../../../src/core';
import { point, prop, unit } from './helpers';

const flat = (M: readonly (readonly number[])[]) => M.flat();
const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
const params = fc.record({ a: point(2), b: point(2), c: point(2), S: point(2), alpha: angle, beta: angle });
const T = (v: ArrayLike<number>, k = 1) => translate2(k * v[0], k * v[1]);
const dist = (p: number[], q: number[]) => Math.hypot(p[0] - q[0], p[1] - q[1]);

describe('armConstruction: the seven steps of the slides', () => {
  it('has the steps in order, each with the transforms of the list on the slide', () => {
    const p: ArmParams = { a: [1, 2], b: [-1, 0.5], c: [3, -1], S: [4, 4], alpha: 0.4, beta: -1.1 };
    const steps = armConstruction(p);
    expect(steps.map((s) => s.id)).toEqual([...ARM_STEP_IDS]);
    expect(steps.map((s) => s.label)).toEqual(['I', 'T(-a)', 'R(\\alpha)', 'T(c)', 'T(-b)', 'R(-\\beta)', 'T(S)']);
    const I = identity(3);
    const A2 = T(p.a, -1);
    const A3 = multiply(rotate2(p.alpha), A2);
    const A4 = multiply(T(p.c), A3);
    const expectedA = [I, A2, A3, A4, multiply(T(p.b, -1), A4), multiply(rotate2(-p.beta), T(p.b, -1), A4), multiply(T(p.S), rotate2(-p.beta), T(p.b, -1), A4)];
    const expectedB = [I, I, I, I, T(p.b, -1), multiply(rotate2(-p.beta), T(p.b, -1)), multiply(T(p.S), rotate2(-p.beta), T(p.b, -1))];
    steps.forEach((s, i) => {
      expect(flat(s.A)).toBeVec(flat(expectedA[i]), 1e-12);
      expect(flat(s.B)).toBeVec(flat(expectedB[i]), 1e-12);
    });
    expect(steps.map((s) => s.moves)).toEqual(['none', 'A', 'A', 'A', 'both', 'both', 'both']);
  });
  it('hand-computed: a = c = b = 0, S = (2, 1), α = 90°, β = 90° turns the forearm tip (1, 0) to (3, 1)', () => {
    // A: R(90°) sends (1, 0) to (0, 1); R(−90°) sends it back to (1, 0); T(S) moves it to (3, 1).
    const last = armConstruction({ a: [0, 0], b: [0, 0], c: [0, 0], S: [2, 1], alpha: Math.PI / 2, beta: Math.PI / 2 })[6];
    expect(applyToPoint(last.A, [1, 0])).toBeVec([3, 1]);
    expect(applyToPoint(last.B, [0, 1])).toBeVec([3, 1]);
  });
  prop([params])('from step 4 on the elbow holds: A·a = B·c', (p) => {
    const steps = armConstruction(p);
    for (let i = 3; i < 7; i++) expect(applyToPoint(steps[i].A, p.a)).toBeVec(applyToPoint(steps[i].B, p.c), 1e-9);
  });
  prop([params])('at step 7 the shoulder is at S: B·b = S', (p) => {
    expect(applyToPoint(armConstruction(p)[6].B, p.b)).toBeVec(p.S, 1e-9);
  });
  prop([params])('the final A is T(S)·R(−β)·T(−b)·T(c)·R(α)·T(−a)', (p) => {
    const closed = multiply(T(p.S), rotate2(-p.beta), T(p.b, -1), T(p.c), rotate2(p.alpha), T(p.a, -1));
    expect(flat(armConstruction(p)[6].A)).toBeVec(flat(closed), 1e-12);
  });
  prop([params])('the elbow angle is α: A turned by α against B; the shoulder angle is −β', (p) => {
    const { A, B } = armConstruction(p)[6];
    expect(Math.atan2(B[1][0], B[0][0])).toBeVec(-p.beta, 1e-12);
    const turn = Math.atan2(A[1][0], A[0][0]) - Math.atan2(B[1][0], B[0][0]);
    expect(Math.cos(turn)).toBeVec(Math.cos(p.alpha), 1e-12);
    expect(Math.sin(turn)).toBeVec(Math.sin(p.alpha), 1e-12);
  });
});

describe('armPoseInto: smooth transitions between steps', () => {
  const A = identity(3);
  const B = identity(3);
  prop([params])('at whole positions it is the step itself', (p) => {
    const steps = armConstruction(p);
    for (let i = 0; i < 7; i++) {
      armPoseInto(A, B, p, i);
      expect(flat(A)).toBeVec(flat(steps[i].A), 1e-12);
      expect(flat(B)).toBeVec(flat(steps[i].B), 1e-12);
    }
  });
  prop([params, unit])('translations slide linearly: during step 2 a goes from a to the origin', (p, f) => {
    armPoseInto(A, B, p, 0 + f);
    expect(applyToPoint(A, p.a)).toBeVec([(1 - f) * p.a[0], (1 - f) * p.a[1]], 1e-9);
    expect(flat(B)).toEqual(flat(identity(3)));
  });
  prop([params, unit])('rotations turn about their pivot: a stays at the origin in step 3, b in step 6', (p, f) => {
    armPoseInto(A, B, p, 2 - 1 + f);
    expect(applyToPoint(A, p.a)).toBeVec([0, 0], 1e-9);
    armPoseInto(A, B, p, 5 - 1 + f);
    expect(applyToPoint(B, p.b)).toBeVec([0, 0], 1e-9);
    expect(applyToPoint(A, p.a)).toBeVec(applyToPoint(B, p.c), 1e-9); // and the elbow holds while turning
  });
  prop([params, fc.double({ min: 0, max: 6, noNaN: true }), point(2), point(2)])('the pieces stay rigid at every position (no matrix-entry blending)', (p, pos, u, v) => {
    armPoseInto(A, B, p, pos);
    expect(dist(applyToPoint(A, u), applyToPoint(A, v))).toBeVec(dist(u, v), 1e-9);
    expect(dist(applyToPoint(B, u), applyToPoint(B, v))).toBeVec(dist(u, v), 1e-9);
  });
  it('clamps the position to the steps', () => {
    const p = { ...ARM_DEFAULTS };
    const steps = armConstruction(p);
    armPoseInto(A, B, p, 9);
    expect(flat(A)).toBeVec(flat(steps[6].A));
    armPoseInto(A, B, p, -1);
    expect(flat(A)).toEqual(flat(identity(3)));
  });
});

describe('armConstruction input', () => {
  it('the default arm puts b at S and keeps every step inside its view', () => {
    for (const s of armConstruction(ARM_DEFAULTS)) {
      for (const [piece, M] of [[ARM_DEFAULTS.forearm, s.A], [ARM_DEFAULTS.upperArm, s.B]] as const) {
        for (const corner of [[piece.xmin, piece.ymin], [piece.xmax, piece.ymin], [piece.xmin, piece.ymax], [piece.xmax, piece.ymax]]) {
          const q = applyToPoint(M, corner);
          expect(q[0]).toBeGreaterThan(-5);
          expect(q[0]).toBeLessThan(6.5);
          expect(Math.abs(q[1])).toBeLessThan(4);
        }
      }
    }
  });
  it.each([
    ['a 3D point', { ...ARM_DEFAULTS, a: [1, 2, 3] }, 'params.a'],
    ['a NaN in S', { ...ARM_DEFAULTS, S: [0, NaN] }, 'params.S[1]'],
    ['alpha missing', { ...ARM_DEFAULTS, alpha: undefined }, 'params.alpha'],
  ])('refuses %s', (_, p, name) => {
    expect(() => armConstruction(p as unknown as ArmParams)).toThrow(RangeError);
    expect(() => armConstruction(p as unknown as ArmParams)).toThrow(new RegExp(`^${name.replace(/[[\]]/g, '\\$&')} `));
    expect(() => armPoseInto(A0, B0, p as unknown as ArmParams, 1)).toThrow(RangeError);
  });
});
const A0 = identity(3);
const B0 = identity(3);

describe('armPointInto: a forearm point in the finished pose, in closed form', () => {
  prop([params, point(2)])('is the matrix product T(S)·R(−β)·T(−b)·T(c)·R(α)·T(−a) applied to h', (p, h) => {
    const A = multiply(T(p.S), rotate2(-p.beta), T(p.b, -1), T(p.c), rotate2(p.alpha), T(p.a, -1));
    expect(armPointInto([0, 0], p, h)).toBeVec(applyToPoint(A, h), 1e-9);
  });
  prop([params, point(2)])('writes into out and may alias h', (p, h) => {
    const expected = armPointInto([0, 0], p, h);
    const out = [h[0], h[1]];
    expect(armPointInto(out, p, out)).toBe(out);
    expect(out).toBeVec(expected, 1e-12);
  });
  it('hand-computed: a = b = c = 0, S = (2, 1), α = β = 90° takes (1, 0) to (3, 1); the elbow a goes to S + R(−β)(c − b)', () => {
    expect(armPointInto([0, 0], { a: [0, 0], b: [0, 0], c: [0, 0], S: [2, 1], alpha: Math.PI / 2, beta: Math.PI / 2 }, [1, 0])).toBeVec([3, 1]);
    // β = 90°: R(−90°) takes c − b = (1, 0) to (0, −1).
    expect(armPointInto([0, 0], { a: [5, 5], b: [-1, 0], c: [0, 0], S: [2, 1], alpha: 0.7, beta: Math.PI / 2 }, [5, 5])).toBeVec([2, 0]);
  });
  it('refuses bad input with a message', () => {
    const p = { a: [0, 0], b: [0, 0], c: [0, 0], S: [0, 0], alpha: 0, beta: 0 };
    expect(() => armPointInto([0, 0], { ...p, alpha: NaN }, [1, 0])).toThrow(/alpha/);
    expect(() => armPointInto([0, 0], p, [1])).toThrow(/h/);
  });
});
