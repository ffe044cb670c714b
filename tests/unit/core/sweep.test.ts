import { describe, expect, it } from 'vitest';
import { bSpline, frenetFramesInto, ribbonIndices, ribbonInto, rotationMinimizingFramesInto, tubeIndices, tubeInto } from '../../../src/core';
import { norm, randomPoints } from './helpers';

const at = (buf: ArrayLike<number>, i: number) => [buf[3 * i], buf[3 * i + 1], buf[3 * i + 2]];
const sub = (a: number[], b: number[]) => a.map((x, j) => x - b[j]);
const cross = (a: number[], b: number[]) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const dot = (a: number[], b: number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** A circle of radius 3 in the plane z = 1, with the frame V = ẑ (closed forms). */
function circle(n: number) {
  const points = new Float64Array(3 * n), tangents = new Float64Array(3 * n), up = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    const th = (2 * i) / (n - 1);
    points.set([3 * Math.cos(th), 3 * Math.sin(th), 1], 3 * i);
    tangents.set([-2 * Math.sin(th), 2 * Math.cos(th), 0], 3 * i); // length 2: any non-zero length works
    up.set([0, 0, 1], 3 * i);
  }
  return { points, tangents, up };
}

describe('ribbonInto and ribbonIndices', () => {
  it('puts xᵢ ∓ w V⃗ᵢ side by side with the unit normal T̂ × V̂ (a circle with V = ẑ: normal = radial outward)', () => {
    const n = 9, w = 0.25;
    const { points, tangents, up } = circle(n);
    const pos = new Float32Array(6 * n), nor = new Float32Array(6 * n);
    ribbonInto(pos, nor, points, tangents, up, w);
    for (let i = 0; i < n; i++) {
      const th = (2 * i) / (n - 1);
      const p = [3 * Math.cos(th), 3 * Math.sin(th), 1];
      expect(Array.from(pos.subarray(6 * i, 6 * i + 6))).toBeVec([p[0], p[1], 1 - w, p[0], p[1], 1 + w], 1e-6);
      // T̂ × ẑ = (−sin, cos, 0) × (0, 0, 1) = (cos, sin, 0).
      expect(Array.from(nor.subarray(6 * i, 6 * i + 6))).toBeVec([Math.cos(th), Math.sin(th), 0, Math.cos(th), Math.sin(th), 0], 1e-6);
    }
  });

  it('its triangles face the way the vertex normals point, and cover every quad once', () => {
    const n = 40;
    const s = bSpline(randomPoints(3, 7, 3));
    const points = s.sampleInto(new Float64Array(3 * n), n), tangents = s.sampleInto(new Float64Array(3 * n), n, 1);
    const V = rotationMinimizingFramesInto(new Float64Array(3 * n), points, tangents, cross(at(tangents, 0), [0, 1, 0]));
    const pos = new Float64Array(6 * n), nor = new Float64Array(6 * n);
    ribbonInto(pos, nor, points, tangents, V, 0.02); // narrower than any radius of curvature: no fold
    const idx = ribbonIndices(n);
    expect(idx).toBeInstanceOf(Uint16Array);
    expect(idx.length).toBe(6 * (n - 1));
    for (let k = 0; k < idx.length; k += 3) {
      const a = at(pos, idx[k]), b = at(pos, idx[k + 1]), c = at(pos, idx[k + 2]);
      const face = cross(sub(b, a), sub(c, a));
      expect(dot(face, at(nor, idx[k]))).toBeGreaterThan(0);
    }
    expect(Math.max(...idx)).toBe(2 * n - 1);
  });

  it('an undefined frame (zero normal, e.g. Frenet on a straight piece) pinches the ribbon, never NaN', () => {
    const s = bSpline([[-2, 1, 0], [0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [4, 1, 2]]);
    const n = 31;
    const points = s.sampleInto(new Float64Array(3 * n), n);
    const d1 = s.sampleInto(new Float64Array(3 * n), n, 1), d2 = s.sampleInto(new Float64Array(3 * n), n, 2);
    const N = new Float64Array(3 * n);
    frenetFramesInto(N, d1, d2);
    const pos = new Float32Array(6 * n), nor = new Float32Array(6 * n);
    ribbonInto(pos, nor, points, d1, N, 0.5);
    expect(pos.every(Number.isFinite) && nor.every(Number.isFinite)).toBe(true);
    for (let i = 10; i <= 20; i++) {
      expect(Array.from(pos.subarray(6 * i, 6 * i + 3))).toBeVec(at(points, i), 1e-6);
      expect(Array.from(pos.subarray(6 * i + 3, 6 * i + 6))).toBeVec(at(points, i), 1e-6);
      expect(Array.from(nor.subarray(6 * i, 6 * i + 6))).toEqual([0, 0, 0, 0, 0, 0]);
    }
    expect(norm(Array.from(nor.subarray(0, 3)))).toBeVec(1, 1e-6);
  });
});

describe('tubeInto and tubeIndices', () => {
  it('vertex j of ring i is xᵢ + r (cos φⱼ V̂ + sin φⱼ T̂ × V̂), φⱼ = 2πj/k, and its normal is that unit direction', () => {
    const n = 7, k = 8, r = 0.2;
    const { points, tangents, up } = circle(n);
    const pos = new Float32Array(3 * k * n), nor = new Float32Array(3 * k * n);
    tubeInto(pos, nor, points, tangents, up, r, k);
    for (let i = 0; i < n; i++) {
      const th = (2 * i) / (n - 1);
      const u = [Math.cos(th), Math.sin(th), 0]; // T̂ × ẑ
      for (let j = 0; j < k; j++) {
        const phi = (2 * Math.PI * j) / k;
        const dir = [Math.sin(phi) * u[0], Math.sin(phi) * u[1], Math.cos(phi)];
        expect(at(nor, i * k + j)).toBeVec(dir, 1e-6);
        expect(at(pos, i * k + j)).toBeVec(at(points, i).map((x, m) => x + r * dir[m]), 1e-6);
      }
    }
  });

  it('its triangles face outwards and close around each ring; Uint32 indices past 65536 vertices', () => {
    const n = 30, k = 6;
    const s = bSpline(randomPoints(8, 6, 3));
    const points = s.sampleInto(new Float64Array(3 * n), n), tangents = s.sampleInto(new Float64Array(3 * n), n, 1);
    const V = rotationMinimizingFramesInto(new Float64Array(3 * n), points, tangents, cross(at(tangents, 0), [1, 0, 0]));
    const pos = new Float64Array(3 * k * n), nor = new Float64Array(3 * k * n);
    tubeInto(pos, nor, points, tangents, V, 0.05, k);
    const idx = tubeIndices(n, k);
    expect(idx.length).toBe(6 * k * (n - 1));
    for (let m = 0; m < idx.length; m += 3) {
      const a = at(pos, idx[m]), b = at(pos, idx[m + 1]), c = at(pos, idx[m + 2]);
      const face = cross(sub(b, a), sub(c, a));
      const centre = at(points, Math.floor(idx[m] / k));
      expect(dot(face, sub(a, centre))).toBeGreaterThan(0);
    }
    expect(tubeIndices(4096, 17)).toBeInstanceOf(Uint32Array);
    expect(tubeIndices(4096, 8)).toBeInstanceOf(Uint16Array);
  });

  it('a zero frame normal pinches the tube to the curve; bad sizes are refused by name', () => {
    const n = 3, k = 4;
    const points = new Float64Array([0, 0, 0, 1, 0, 0, 2, 0, 0]), tangents = new Float64Array([1, 0, 0, 1, 0, 0, 1, 0, 0]);
    const V = new Float64Array([0, 1, 0, 0, 0, 0, 0, 1, 0]);
    const pos = new Float32Array(3 * k * n), nor = new Float32Array(3 * k * n);
    tubeInto(pos, nor, points, tangents, V, 1, k);
    for (let j = 0; j < k; j++) {
      expect(at(pos, k + j)).toBeVec([1, 0, 0], 0);
      expect(at(nor, k + j)).toBeVec([0, 0, 0], 0);
    }
    expect(() => tubeInto(pos, nor, points, tangents, V, 1, 2)).toThrow(/^sides/);
    expect(() => tubeInto(new Float32Array(5), nor, points, tangents, V, 1, k)).toThrow(/^positions/);
    expect(() => ribbonInto(new Float32Array(17), new Float32Array(18), points, tangents, V, 1)).toThrow(/^positions/);
    expect(() => ribbonIndices(1)).toThrow(/^count/);
  });
});
