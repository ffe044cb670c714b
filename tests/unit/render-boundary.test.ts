import fc from 'fast-check';
import { Matrix3, Matrix4, Vector2, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { applyToPoint, multiply, rotate2, rotateAxis, scale2, scale3, translate2, translate3 } from '../../src/core';
import { affine2ToThreeMatrix4, toThreeMatrix3, toThreeMatrix4 } from '../../src/render/matrix';
import { roundedRectPoints } from '../../src/render/piece2d';
import { prop, point } from './core/helpers';

const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });

describe('core matrices at the render boundary (row-major → three.js column-major)', () => {
  it('puts the translation of a row-major matrix into elements 12–14 (three stores columns)', () => {
    const m = toThreeMatrix4(new Matrix4(), translate3(1, 2, 3));
    expect([m.elements[12], m.elements[13], m.elements[14]]).toEqual([1, 2, 3]);
    expect(m.elements[3]).toBe(0);
  });
  prop([point(3), point(3), angle])('three.js moves a point exactly as the core does (4×4)', (t, p, a) => {
    const M = multiply(translate3(t[0], t[1], t[2]), rotateAxis([1, -2, 0.5], a), scale3(1.5, 1, 0.5));
    const m = toThreeMatrix4(new Matrix4(), M);
    expect(new Vector3(p[0], p[1], p[2]).applyMatrix4(m).toArray()).toBeVec(applyToPoint(M, p), 1e-12);
  });
  prop([point(2), point(2), angle])('2D: Matrix3 and the plane-preserving Matrix4 agree with the core (3×3)', (t, p, a) => {
    const M = multiply(translate2(t[0], t[1]), rotate2(a), scale2(2, 0.5));
    const m3 = toThreeMatrix3(new Matrix3(), M);
    expect(new Vector2(p[0], p[1]).applyMatrix3(m3).toArray()).toBeVec(applyToPoint(M, p), 1e-12);
    const m4 = affine2ToThreeMatrix4(new Matrix4(), M);
    const q = new Vector3(p[0], p[1], 0.25).applyMatrix4(m4).toArray();
    expect(q).toBeVec([...applyToPoint(M, p), 0.25], 1e-12);
  });
});

describe('roundedRectPoints', () => {
  it('closes the outline and keeps every point on the rounded boundary', () => {
    const rect = { xmin: 0, xmax: 4, ymin: 0, ymax: 1, radius: 0.5 };
    const pts = roundedRectPoints(rect, 0.5);
    const n = pts.length / 2;
    expect([pts[0], pts[1]]).toEqual([pts[2 * n - 2], pts[2 * n - 1]]);
    for (let i = 0; i < n; i++) {
      const x = pts[2 * i], y = pts[2 * i + 1];
      // Distance to the inner segment from (0.5, 0.5) to (3.5, 0.5) is the radius (a stadium).
      const cx = Math.min(Math.max(x, 0.5), 3.5);
      expect(Math.hypot(x - cx, y - 0.5)).toBeVec(0.5, 1e-6);
    }
  });
});
