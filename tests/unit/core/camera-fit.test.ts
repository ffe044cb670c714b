import fc from 'fast-check';
import { Frustum, Matrix4, PerspectiveCamera, Sphere as ThreeSphere, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { boundingSphereInto, fitDistance, type Sphere } from '../../../src/core/camera-fit';
import { prop } from '../property';

const sphere = (): Sphere => ({ center: [9, 9, 9], radius: -1 });

describe('fitDistance (a sphere in a perspective view)', () => {
  it('matches the closed form d = r / sin(α) of a square and an oblong view', () => {
    // 90° vertical field, a square view: α = 45°, d = r·√2.
    expect(fitDistance(1, 90, 200, 200)).toBeVec(Math.SQRT2);
    expect(fitDistance(3, 90, 640, 640)).toBeVec(3 * Math.SQRT2);
    // A portrait view half as wide as high: tan α = tan 45° · 100 / 200 = ½, sin α = 1/√5, d = r·√5.
    expect(fitDistance(1, 90, 100, 200)).toBeVec(Math.sqrt(5));
    // A landscape view: the vertical half-angle binds (20° of a 40° field), d = r / sin 20°.
    expect(fitDistance(2, 40, 800, 300)).toBeVec(2 / Math.sin(Math.PI / 9));
  });
  it('keeps a margin: 50 px of a 200 px square leave tan α = ½ of the 90° field', () => {
    expect(fitDistance(1, 90, 200, 200, 50)).toBeVec(Math.sqrt(5));
    // A margin larger than the view leaves 8 px: tan α = 8 / 200.
    expect(fitDistance(1, 90, 200, 200, 500)).toBeVec(1 / Math.sin(Math.atan(8 / 200)));
    // A point (radius 0) is framed from anywhere; a negative radius counts as 0.
    expect(fitDistance(0, 40, 300, 200)).toBe(0);
    expect(fitDistance(-1, 40, 300, 200)).toBe(0);
  });

  // Independent reference: three.js's camera at that distance, its frustum planes (of the view less the margin).
  const size = fc.integer({ min: 60, max: 1600 });
  prop([fc.double({ min: 0.1, max: 20, noNaN: true }), fc.double({ min: 20, max: 100, noNaN: true }), size, size, fc.integer({ min: 0, max: 24 }), fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), fc.double({ min: -1.4, max: 1.4, noNaN: true })])(
    'the sphere lies inside three.js’s frustum of the view less its margin and touches its nearer sides',
    (r, fov, w, h, m, azimuth, elevation) => {
      const d = fitDistance(r, fov, w, h, m);
      const c = new Vector3(1, -2, 0.5);
      const dir = new Vector3(Math.cos(elevation) * Math.sin(azimuth), Math.sin(elevation), Math.cos(elevation) * Math.cos(azimuth));
      // The inner view (the margin cut off) is an off-axis-free frustum of its own: its field and aspect.
      const inner = (2 * Math.atan((Math.tan((fov * Math.PI) / 360) * (h - 2 * m)) / h) * 180) / Math.PI;
      const cam = new PerspectiveCamera(inner, (w - 2 * m) / (h - 2 * m), 0.01, d + 2 * r + 1);
      cam.position.copy(c).addScaledVector(dir, d);
      cam.up.set(0, 1, 0);
      cam.lookAt(c);
      cam.updateMatrixWorld();
      cam.updateProjectionMatrix();
      const frustum = new Frustum().setFromProjectionMatrix(new Matrix4().multiplyMatrices(cam.projectionMatrix, cam.matrixWorldInverse));
      expect(frustum.intersectsSphere(new ThreeSphere(c, r))).toBe(true);
      // planes 0–3 are the sides (left, right, bottom, top): every one at least r from the centre, the nearest r.
      const sides = frustum.planes.slice(0, 4).map((p) => p.distanceToPoint(c));
      for (const s of sides) expect(s).toBeGreaterThanOrEqual(r * (1 - 1e-9));
      expect(Math.min(...sides)).toBeVec(r, 1e-7);
    },
  );
});

describe('boundingSphereInto', () => {
  it('centres on the bounding box and passes through the farthest point', () => {
    // The corners of a 2 × 4 × 6 box about (1, 2, 3): the centre, and half the diagonal √(1 + 4 + 9).
    const corners = [0, 2].flatMap((x) => [0, 4].flatMap((y) => [0, 6].map((z) => [x, y, z])));
    const out = boundingSphereInto(sphere(), corners);
    expect(out.center).toBeVec([1, 2, 3]);
    expect(out.radius).toBeVec(Math.sqrt(14));
    // Off the box's corners: (0, 0, 0), (4, 0, 0) and (2, 1, 0) give the box [0, 4] × [0, 1] × 0, centre (2, ½, 0);
    // the farthest point from it is an end, √(4 + ¼) away.
    const tri = boundingSphereInto(sphere(), [[0, 0, 0], [4, 0, 0], [2, 1, 0]]);
    expect(tri.center).toBeVec([2, 0.5, 0]);
    expect(tri.radius).toBeVec(Math.sqrt(4.25));
  });
  it('skips points that are not finite; no points give radius 0 at the origin; typed arrays are points too', () => {
    const out = boundingSphereInto(sphere(), [[1, 1, 1], [NaN, 0, 0], [3, 1, 1]]);
    expect(out.center).toBeVec([2, 1, 1]);
    expect(out.radius).toBeVec(1);
    const none = boundingSphereInto(sphere(), []);
    expect([...none.center, none.radius]).toEqual([0, 0, 0, 0]);
    expect(boundingSphereInto(sphere(), [new Float32Array([0, 0, 0]), new Float32Array([0, 0, 2])]).radius).toBeVec(1);
  });
  prop([fc.array(fc.tuple(fc.double({ min: -50, max: 50, noNaN: true }), fc.double({ min: -50, max: 50, noNaN: true }), fc.double({ min: -50, max: 50, noNaN: true })), { minLength: 1, maxLength: 30 })])(
    'holds every point, and is three.js’s Sphere.setFromPoints (the box’s centre, the farthest point)',
    (points) => {
      const s = boundingSphereInto(sphere(), points);
      for (const p of points) expect(Math.hypot(p[0] - s.center[0], p[1] - s.center[1], p[2] - s.center[2])).toBeLessThanOrEqual(s.radius * (1 + 1e-12) + 1e-12);
      const ref = new ThreeSphere().setFromPoints(points.map((p) => new Vector3(...p)));
      expect(s.radius).toBeVec(ref.radius, 1e-9);
      expect(s.center).toBeVec([ref.center.x, ref.center.y, ref.center.z], 1e-9);
    },
  );
});
