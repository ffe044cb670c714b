import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  bankFramesInto,
  chordLengthsInto,
  checkRollKeys,
  rollAngle,
  rollAnglesInto,
  rotationMinimizingFramesInto,
  sortRollKeys,
  type RollKey,
} from '../../../src/core';
import { point, prop, uniform } from './helpers';

// Independent references: the Catmull-Rom matrix form (evenly spaced keys), a quadratic the interpolation
// must reproduce (uneven keys), the angle between two vectors by atan2 of their cross and dot products, and
// a rotation matrix about the tangent built from its own formula (outer products), not Rodrigues on vectors.

const cross = (a: ArrayLike<number>, b: ArrayLike<number>) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const dot = (a: ArrayLike<number>, b: ArrayLike<number>) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const len = (a: ArrayLike<number>) => Math.sqrt(dot(a, a));
const unit = (a: ArrayLike<number>) => [a[0] / len(a), a[1] / len(a), a[2] / len(a)];
const at = (buf: ArrayLike<number>, i: number) => [buf[3 * i], buf[3 * i + 1], buf[3 * i + 2]];
const angleAbout = (t: number[], a: number[], b: number[]) => Math.atan2(dot(cross(a, b), unit(t)), dot(a, b));
const keys = (...pairs: [number, number][]): RollKey[] => pairs.map(([s, angle]) => ({ s, angle }));

/** The helix (cos θ, sin θ, 0.4θ) sampled at n points over two turns: points and tangents. */
function helixSamples(n: number) {
  const pos = new Float64Array(3 * n), tan = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    const th = (4 * Math.PI * i) / (n - 1);
    pos.set([Math.cos(th), Math.sin(th), 0.4 * th], 3 * i);
    tan.set([-Math.sin(th), Math.cos(th), 0.4], 3 * i);
  }
  return { pos, tan };
}

/** Rotation matrix about unit k by φ: cos φ I + sin φ [k]× + (1 − cos φ) k kᵀ (row-major, acting on columns). */
function rotationMatrix(k: number[], phi: number): number[][] {
  const c = Math.cos(phi), s = Math.sin(phi), C = 1 - c;
  const [x, y, z] = k;
  return [
    [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
    [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
    [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
  ];
}
const apply = (M: number[][], v: number[]) => M.map((row) => dot(row, v));

describe('roll keys: the interpolation over arc length', () => {
  it('passes exactly through every key (open and closed)', () => {
    const k = keys([0.1, 10], [0.3, -20], [0.55, 45], [0.9, 5]);
    for (const key of k) {
      expect(rollAngle(k, key.s)).toBe(key.angle);
      expect(rollAngle(k, key.s, 1)).toBe(key.angle);
    }
  });

  it('is the Catmull-Rom cubic between evenly spaced keys', () => {
    const k = keys([0, 3], [1, -7], [2, 12], [3, 4], [4, -1]);
    const cr = (p0: number, p1: number, p2: number, p3: number, t: number) =>
      0.5 * (2 * p1 + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t * t + (-p0 + 3 * p1 - 3 * p2 + p3) * t * t * t);
    for (const t of [0.1, 0.25, 0.5, 0.8, 0.97]) {
      expect(rollAngle(k, 1 + t)).toBeVec(cr(3, -7, 12, 4, t), 1e-12);
      expect(rollAngle(k, 2 + t)).toBeVec(cr(-7, 12, 4, -1, t), 1e-12);
    }
  });

  it('reproduces a quadratic between its inner keys, whatever their spacing (Bessel slopes)', () => {
    const q = (s: number) => 2 - 3 * s + 5 * s * s;
    const xs = [0, 0.13, 0.5, 0.62, 1.4, 1.5];
    const k = keys(...xs.map((s) => [s, q(s)] as [number, number]));
    for (let s = 0.13; s <= 1.4; s += 0.01) expect(rollAngle(k, s)).toBeVec(q(s), 1e-12);
  });

  it('open curve: eases in and out (zero slope at the end keys) and holds the end angles beyond them', () => {
    const k = keys([0.2, 30], [0.5, -10], [0.8, 20]);
    expect(rollAngle(k, 0)).toBe(30);
    expect(rollAngle(k, 0.1)).toBe(30);
    expect(rollAngle(k, 1)).toBe(20);
    const h = 1e-8; // the one-sided difference is off by φ''·h/2 (φ'' ≈ 3000 here)
    expect((rollAngle(k, 0.2 + h) - 30) / h).toBeVec(0, 1e-4);
    expect((20 - rollAngle(k, 0.8 - h)) / h).toBeVec(0, 1e-4);
    // One key: a constant roll; none: no roll.
    expect(rollAngle(keys([0.4, 17]), 0.9)).toBe(17);
    expect(rollAngle([], 0.9)).toBe(0);
  });

  it('closed curve: periodic, C¹ across the seam, and equal to the open fit inside when the keys repeat', () => {
    const k = keys([0.1, 20], [0.4, -30], [0.7, 10]);
    const P = 1;
    for (const s of [0, 0.05, 0.33, 0.85, 0.999]) expect(rollAngle(k, s + P, P)).toBeVec(rollAngle(k, s, P), 1e-12);
    expect(rollAngle(k, P - 1e-12, P)).toBeVec(rollAngle(k, 0, P), 1e-9);
    const h = 1e-6;
    const left = (rollAngle(k, 0, P) - rollAngle(k, -h, P)) / h;
    const right = (rollAngle(k, h, P) - rollAngle(k, 0, P)) / h;
    expect(left).toBeVec(right, 1e-3);
    // The closed fit is the open fit of the keys repeated one period before and after.
    const repeated = keys(...[-1, 0, 1].flatMap((shift) => k.map((key) => [key.s + shift, key.angle] as [number, number])));
    for (let s = 0; s < 1; s += 0.037) expect(rollAngle(k, s, P)).toBeVec(rollAngle(repeated, s), 1e-12);
  });

  it('rollAnglesInto gives the same values as the Catmull-Rom reference at every sample, out aliased to arc', () => {
    const k = keys([0, 0], [0.25, 40], [0.5, -20], [0.75, 10], [1, 0]);
    const n = 101;
    const arc = new Float64Array(n);
    for (let i = 0; i < n; i++) arc[i] = i / (n - 1);
    const cr = (p0: number, p1: number, p2: number, p3: number, t: number) =>
      0.5 * (2 * p1 + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t * t + (-p0 + 3 * p1 - 3 * p2 + p3) * t * t * t);
    const expected = Array.from(arc, (s) => (s >= 0.25 && s < 0.5 ? cr(0, 40, -20, 10, (s - 0.25) / 0.25) : s >= 0.5 && s < 0.75 ? cr(40, -20, 10, 0, (s - 0.5) / 0.25) : NaN));
    const out = rollAnglesInto(arc, k, arc); // out aliased to arc
    for (let i = 0; i < n; i++) if (!Number.isNaN(expected[i])) expect(out[i]).toBeVec(expected[i], 1e-12);
    // Decreasing arc lengths walk the spans back: same values.
    const back = new Float64Array(n);
    for (let i = 0; i < n; i++) back[i] = 1 - i / (n - 1);
    const outBack = rollAnglesInto(new Float64Array(n), k, back);
    for (let i = 0; i < n; i++) expect(outBack[i]).toBeVec(out[n - 1 - i], 1e-12);
  });

  it('refuses two keys at one s, unsorted keys, keys outside a closed period and non-finite values (RangeError naming them)', () => {
    expect(() => rollAngle(keys([0.2, 1], [0.2, 5]), 0.3)).toThrow(RangeError);
    expect(() => rollAngle(keys([0.2, 1], [0.2, 5]), 0.3)).toThrow(/^keys\[1\] is at s = 0\.2 like keys\[0\]: two roll keys at one s/);
    expect(() => checkRollKeys(keys([0.5, 1], [0.2, 5]))).toThrow(/^keys must be sorted by s/);
    expect(() => checkRollKeys(keys([0, 1], [1, 5]), 1)).toThrow(/^keys\[1\]\.s must be in \[0, 1\) on a closed curve/);
    expect(() => checkRollKeys(keys([0, NaN]))).toThrow(/^keys\[0\]\.angle must be a finite number/);
    expect(() => checkRollKeys(keys([0, 1]), -1)).toThrow(/^period must be ≥ 0/);
    expect(() => rollAnglesInto(new Float64Array(2), keys([0, 1]), new Float64Array([0, Infinity]))).toThrow(/^arc\[1\] must be a finite number/);
    expect(sortRollKeys(keys([0.7, 1], [0.1, 2], [0.4, 3]))).toEqual(keys([0.1, 2], [0.4, 3], [0.7, 1]));
    expect(() => sortRollKeys(keys([0.7, 1], [0.1, 2], [0.7, 3]))).toThrow(/two roll keys at one s/);
  });
});

describe('bankFramesInto: each normal turned about its tangent', () => {
  prop([point(3), point(3), uniform(-4 * Math.PI, 4 * Math.PI)])('a roll of θ about T̂ keeps the frame orthonormal (and is the rotation matrix about T̂)', (t, w, theta) => {
    fc.pre(len(t) > 1e-3);
    const T = unit(t);
    const along = dot(w, T);
    const v0 = [w[0] - along * T[0], w[1] - along * T[1], w[2] - along * T[2]];
    fc.pre(len(v0) > 1e-3);
    const V = unit(v0);
    const out = bankFramesInto(new Float64Array(3), new Float64Array(t), new Float64Array(V), new Float64Array([theta]));
    const Vb = at(out, 0);
    expect(len(Vb)).toBeVec(1, 1e-12);
    expect(dot(Vb, T)).toBeVec(0, 1e-12);
    const B = cross(T, Vb);
    expect(len(B)).toBeVec(1, 1e-12);
    expect(Vb).toBeVec(apply(rotationMatrix(T, theta), V), 1e-12);
  });

  it('zero roll reproduces the rotation-minimizing frame exactly', () => {
    const n = 500;
    const { pos, tan } = helixSamples(n);
    const rmf = rotationMinimizingFramesInto(new Float64Array(3 * n), pos, tan, [1, 0, 0]);
    const banked = bankFramesInto(new Float64Array(3 * n), tan, rmf, new Float64Array(n));
    expect(Array.from(banked)).toEqual(Array.from(rmf));
    // Zero-roll keys through the interpolation too.
    const arc = new Float64Array(n);
    const L = chordLengthsInto(arc, pos);
    const rolls = rollAnglesInto(new Float64Array(n), keys([0, 0], [L / 2, 0]), arc);
    expect(Array.from(bankFramesInto(new Float64Array(3 * n), tan, rmf, rolls))).toEqual(Array.from(rmf));
  });

  it('a constant roll turns every normal by exactly θ about its tangent (out aliased to the normals)', () => {
    const n = 400;
    const { pos, tan } = helixSamples(n);
    const rmf = rotationMinimizingFramesInto(new Float64Array(3 * n), pos, tan, [1, 0, 0]);
    const before = Float64Array.from(rmf);
    const theta = 0.7;
    const arc = new Float64Array(n);
    chordLengthsInto(arc, pos);
    const rolls = rollAnglesInto(new Float64Array(n), keys([0.5, theta]), arc);
    bankFramesInto(rmf, tan, rmf, rolls); // in place
    for (let i = 0; i < n; i += 7) {
      expect(angleAbout(at(tan, i), at(before, i), at(rmf, i))).toBeVec(theta, 1e-12);
      expect(dot(at(before, i), at(rmf, i))).toBeVec(Math.cos(theta), 1e-12);
    }
  });

  it('keeps a zero normal (an undefined Frenet frame) zero, and refuses a zero tangent', () => {
    const out = bankFramesInto(new Float64Array(3), new Float64Array([0, 0, 2]), new Float64Array(3), new Float64Array([1.2]));
    expect(Array.from(out)).toEqual([0, 0, 0]);
    expect(() => bankFramesInto(new Float64Array(3), new Float64Array(3), new Float64Array([1, 0, 0]), new Float64Array([1]))).toThrow(/^tangents\[0\] must be a non-zero vector/);
    expect(() => bankFramesInto(new Float64Array(3), new Float64Array([0, 0, 1]), new Float64Array([1, 0, 0]), new Float64Array([NaN]))).toThrow(/^angles\[0\] must be a finite number/);
  });
});
