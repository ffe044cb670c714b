import fc from 'fast-check';
import { Euler, Matrix4 as ThreeMatrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import {
  ROBOT_HAMMER_PARTS,
  applyToPoint,
  identity,
  invert,
  movedWorldsInto,
  multiply,
  robotHammer,
  rotateX,
  rotateY,
  rotateZ,
  scale3,
  transformMatrixInto,
  translate3,
  worldTransforms,
  type Matrix,
  type PartMove,
} from '../../../src/core';
import { point, prop, uniform } from './helpers';

const flat = (M: readonly (readonly number[])[]) => M.flat();
const angle = uniform(-Math.PI, Math.PI);
const scaleArb = fc.array(uniform(-3, 3), { minLength: 3, maxLength: 3 });
const origin = (M: Matrix) => applyToPoint(M, [0, 0, 0]);
const fromThree = (m: ThreeMatrix4) => [0, 1, 2, 3].flatMap((r) => [0, 1, 2, 3].map((c) => m.elements[c * 4 + r]));

describe('transformMatrixInto (T·R·S against R·T·S)', () => {
  prop([point(3), angle, angle, angle, scaleArb])('T·R·S and R·T·S equal the products of the elementary matrices', (t, rx, ry, rz, s) => {
    const T = translate3(t[0], t[1], t[2]);
    const R = multiply(rotateX(rx), rotateY(ry), rotateZ(rz));
    const S = scale3(s[0], s[1], s[2]);
    expect(flat(transformMatrixInto(identity(4), 'TRS', t, [rx, ry, rz], s))).toBeVec(flat(multiply(T, R, S)), 1e-12);
    expect(flat(transformMatrixInto(identity(4), 'RTS', t, [rx, ry, rz], s))).toBeVec(flat(multiply(R, T, S)), 1e-12);
  });

  it('R·T·S rotates the translation: a quarter turn about z takes t = (2, 0, 0) to (0, 2, 0); T·R·S keeps it', () => {
    const rts = transformMatrixInto(identity(4), 'RTS', [2, 0, 0], [0, 0, Math.PI / 2], [1, 1, 1]);
    const trs = transformMatrixInto(identity(4), 'TRS', [2, 0, 0], [0, 0, Math.PI / 2], [1, 1, 1]);
    expect(origin(rts)).toBeVec([0, 2, 0], 1e-15);
    expect(origin(trs)).toBeVec([2, 0, 0]);
    // The point (1, 0, 0) of the object: scaled (no-op), turned to (0, 1, 0), then moved.
    expect(applyToPoint(trs, [1, 0, 0])).toBeVec([2, 1, 0], 1e-15);
    expect(applyToPoint(rts, [1, 0, 0])).toBeVec([0, 3, 0], 1e-15);
  });

  it('T·R·S agrees with three.js Matrix4.compose (Euler XYZ)', () => {
    const t = [1, -2, 0.5], r = [0.3, -1.1, 2], s = [2, 0.5, 1.5];
    const m = new ThreeMatrix4().compose(new Vector3(...t), new Quaternion().setFromEuler(new Euler(r[0], r[1], r[2], 'XYZ')), new Vector3(...s));
    expect(flat(transformMatrixInto(identity(4), 'TRS', t, r, s))).toBeVec(fromThree(m), 1e-12);
  });

  it('a zero scale is allowed (R·t does not divide by it) and an unknown order is refused', () => {
    const M = transformMatrixInto(identity(4), 'RTS', [1, 0, 0], [0, 0, Math.PI / 2], [0, 0, 0]);
    expect(origin(M)).toBeVec([0, 1, 0], 1e-15);
    expect(() => transformMatrixInto(identity(4), 'SRT' as 'TRS', [0, 0, 0], [0, 0, 0], [1, 1, 1])).toThrow(/^order/);
  });
});

describe('movedWorldsInto (Model → World)', () => {
  const rest = worldTransforms(robotHammer());
  const moved = (moves: Record<string, PartMove>, relativeTo: 'origin' | 'parent') => movedWorldsInto(new Map(), robotHammer(), moves, relativeTo);

  it('with no moves both ways give the rest pose', () => {
    for (const rel of ['origin', 'parent'] as const) {
      const W = moved({}, rel);
      for (const n of ROBOT_HAMMER_PARTS) expect(flat(W.get(n)!)).toBeVec(flat(rest.get(n)!), 1e-15);
    }
  });

  it('relative to the origin, translating the base by (5, 0, 0) moves only the base', () => {
    const W = moved({ base: { translate: [5, 0, 0] } }, 'origin');
    expect(origin(W.get('base')!)).toBeVec([5, 0, 0]);
    // The hammer's joint by hand: 0.5 + 2.6 up, then 2.2 along the upper arm turned by −1 rad about z.
    expect(origin(W.get('hammer')!)).toBeVec([2.2 * Math.sin(1), 3.1 + 2.2 * Math.cos(1), 0], 1e-12);
  });

  it('relative to the parent, translating the base by (5, 0, 0) moves every part', () => {
    const W = moved({ base: { translate: [5, 0, 0] } }, 'parent');
    expect(origin(W.get('lowerArm')!)).toBeVec([5, 0.5, 0], 1e-15);
    expect(origin(W.get('hammer')!)).toBeVec([5 + 2.2 * Math.sin(1), 3.1 + 2.2 * Math.cos(1), 0], 1e-12);
  });

  prop([point(3)])('translating every part relative to the origin equals translating the base relative to its parent', (t) => {
    const all = Object.fromEntries(ROBOT_HAMMER_PARTS.map((n) => [n, { translate: t }]));
    const a = moved(all, 'origin');
    const b = moved({ base: { translate: t } }, 'parent');
    const T = translate3(t[0], t[1], t[2]);
    for (const n of ROBOT_HAMMER_PARTS) {
      expect(flat(a.get(n)!)).toBeVec(flat(multiply(T, rest.get(n)!)), 1e-9);
      expect(flat(b.get(n)!)).toBeVec(flat(a.get(n)!), 1e-9);
    }
  });

  it('rotating the lower arm by −90° about its local y: relative to the origin the descendants stay behind', () => {
    const W = moved({ lowerArm: { rotate: [0, -Math.PI / 2, 0] } }, 'origin');
    expect(flat(W.get('upperArm')!)).toBeVec(flat(rest.get('upperArm')!), 1e-15);
    expect(flat(W.get('hammer')!)).toBeVec(flat(rest.get('hammer')!), 1e-15);
    expect(flat(W.get('lowerArm')!)).toBeVec(flat(multiply(rest.get('lowerArm')!, rotateY(-Math.PI / 2))), 1e-15);
  });

  prop([point(3), angle, angle, angle])('relative to the origin a part turns about its own joint and its descendants stay put', (t, rx, ry, rz) => {
    const W = moved({ lowerArm: { translate: t, rotate: [rx, ry, rz] } }, 'origin');
    expect(origin(W.get('lowerArm')!)).toBeVec([t[0], 0.5 + t[1], t[2]], 1e-12);
    expect(flat(W.get('lowerArm')!)).toBeVec(flat(multiply(translate3(t[0], t[1], t[2]), rest.get('lowerArm')!, rotateX(rx), rotateY(ry), rotateZ(rz))), 1e-12);
    for (const n of ['base', 'upperArm', 'hammer']) expect(flat(W.get(n)!)).toBeVec(flat(rest.get(n)!), 1e-15);
  });

  it('rotating the lower arm by −90° about its local y: relative to the parent the hammer swings round with it', () => {
    const W = moved({ lowerArm: { rotate: [0, -Math.PI / 2, 0] } }, 'parent');
    // The upper arm leans towards +x at rest; a −90° turn about the (upright) lower arm takes +x to +z.
    const joint = [0, 3.1 + 2.2 * Math.cos(1), 2.2 * Math.sin(1)];
    expect(origin(W.get('hammer')!)).toBeVec(joint, 1e-12);
    expect(origin(W.get('upperArm')!)).toBeVec([0, 3.1, 0], 1e-12);
  });

  prop([angle, angle, point(3)])('relative to the parent, a lower-arm move carries its descendants rigidly: W = W⁰_lower·X·(W⁰_lower)⁻¹·W⁰', (ry, rz, t) => {
    const W = moved({ lowerArm: { translate: t, rotate: [0, ry, rz] } }, 'parent');
    const L0 = rest.get('lowerArm')!;
    // The move in the lower arm's frame: translate (in the base's axes) composes as base·T·L·R.
    const carried = multiply(rest.get('base')!, translate3(t[0], t[1], t[2]), invert(rest.get('base')!), L0, rotateY(ry), rotateZ(rz), invert(L0));
    for (const n of ['lowerArm', 'upperArm', 'hammer']) expect(flat(W.get(n)!)).toBeVec(flat(multiply(carried, rest.get(n)!)), 1e-9);
  });

  it('reuses the matrices in out and refuses bad input with the argument named', () => {
    const out = new Map<string, Matrix>();
    movedWorldsInto(out, robotHammer(), {}, 'parent');
    const hammer = out.get('hammer');
    movedWorldsInto(out, robotHammer(), { base: { translate: [1, 2, 3] } }, 'origin');
    expect(out.get('hammer')).toBe(hammer);
    expect(() => movedWorldsInto(out, robotHammer(), {}, 'world' as 'origin')).toThrow(/^relativeTo/);
    expect(() => movedWorldsInto(out, robotHammer(), { base: { translate: [1, 2] } }, 'origin')).toThrow(/^moves\.base\.translate/);
  });
});
