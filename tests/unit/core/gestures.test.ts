import fc from 'fast-check';
import { OrthographicCamera, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { DOUBLE_TAP_MS, DOUBLE_TAP_PX, isDoubleTap, nearestTarget, pinchInto, tapSlop, type HitTarget, type PanZoom, type PointerPair } from '../../../src/core/gestures';
import { prop } from '../property';

const target = (hitX: number, hitY: number, hitLayer = 1, hitEnabled = true): HitTarget => ({ hitX, hitY, hitLayer, hitEnabled });

describe('nearestTarget', () => {
  // A at the origin, B 30 px to its right: their 32 px circles overlap over x ∈ [−2, 32].
  const a = target(0, 0);
  const b = target(30, 0);
  it('gives an overlap to the nearer centre, not to the later (top) target', () => {
    expect(nearestTarget([a, b], 10, 0, 32)).toBe(0); // 10 px from A, 20 from B
    expect(nearestTarget([a, b], 20, 0, 32)).toBe(1); // 20 from A, 10 from B
    expect(nearestTarget([a, b], 14, 8, 32)).toBe(0); // √(196+64) = 16.1 vs √(256+64) = 17.9
    expect(nearestTarget([b, a], 10, 0, 32)).toBe(1); // the order does not matter
  });
  it('leaves a point outside every circle to the view', () => {
    expect(nearestTarget([a, b], -33, 0, 32)).toBe(-1);
    expect(nearestTarget([a, b], 0, 32.5, 32)).toBe(-1);
    expect(nearestTarget([a, b], 0, 31.9, 32)).toBe(0);
    // A mouse's 24 px reaches less far than a finger's 32.
    expect(nearestTarget([a], 0, 28, 24)).toBe(-1);
    expect(nearestTarget([a], 0, 28, 32)).toBe(0);
  });
  it('breaks a tie in distance by the layer, then by the later target', () => {
    expect(nearestTarget([a, b], 15, 0, 32)).toBe(1);
    expect(nearestTarget([target(0, 0, 3), b], 15, 0, 32)).toBe(0);
    expect(nearestTarget([target(0, 0, 3), target(0, 0, 1)], 5, 5, 32)).toBe(0); // coincident: the higher layer
    // Nearer by more than the tie distance beats a higher layer.
    expect(nearestTarget([target(0, 0, 3), b], 14, 0, 32)).toBe(0);
    expect(nearestTarget([target(0, 0, 3), b], 16, 0, 32)).toBe(1);
  });
  it('skips disabled targets and targets without a position', () => {
    expect(nearestTarget([target(0, 0, 1, false), b], 10, 0, 32)).toBe(1);
    expect(nearestTarget([target(NaN, NaN), b], 10, 0, 32)).toBe(1);
    expect(nearestTarget([], 0, 0, 32)).toBe(-1);
  });
});

const pair = (ax: number, ay: number, bx: number, by: number): PointerPair => ({ ax, ay, bx, by });

describe('pinchInto (2D pan and zoom from two fingers)', () => {
  it('spreading the fingers about the centre zooms in by the ratio of their distances', () => {
    // 200 × 100 px view, 0.1 units per px; fingers 40 px apart at the centre, then 80 px apart.
    const out = pinchInto({ cx: 0, cy: 0, upp: 0 }, { cx: 0, cy: 0, upp: 0.1 }, 200, 100, pair(80, 50, 120, 50), pair(60, 50, 140, 50));
    expect([out.cx, out.cy, out.upp]).toBeVec([0, 0, 0.05]);
  });
  it('moving both fingers by (10, 10) px pans the world with them', () => {
    // The world point under the midpoint, (0, 0), must follow it 10 px right and 10 px down: the centre
    // goes 1 unit left and 1 unit up (0.1 units per px).
    const out = pinchInto({ cx: 0, cy: 0, upp: 0 }, { cx: 0, cy: 0, upp: 0.1 }, 200, 100, pair(80, 50, 120, 50), pair(90, 60, 130, 60));
    expect([out.cx, out.cy, out.upp]).toBeVec([-1, 1, 0.1]);
  });
  it('pinching off-centre keeps the world point under the fingers', () => {
    // Centre (2, 3): the midpoint (20, 0) px is world (2 − 80·0.1, 3 + 50·0.1) = (−6, 8). Fingers 40 → 20 px
    // apart: 0.2 units per px, and (−6, 8) under (20, 0) puts the centre at (−6 + 80·0.2, 8 − 50·0.2) = (10, −2).
    const out = pinchInto({ cx: 0, cy: 0, upp: 0 }, { cx: 2, cy: 3, upp: 0.1 }, 200, 100, pair(0, 0, 40, 0), pair(10, 0, 30, 0));
    expect([out.cx, out.cy, out.upp]).toBeVec([10, -2, 0.2]);
  });
  it('clamps the zoom, fingers on one spot only pan, and out may be the input', () => {
    const clamped = pinchInto({ cx: 0, cy: 0, upp: 0 }, { cx: 0, cy: 0, upp: 100 }, 200, 100, pair(80, 50, 120, 50), pair(100, 50, 101, 50));
    expect(clamped.upp).toBe(1e3);
    const v: PanZoom = { cx: 5, cy: 0, upp: 0.1 };
    pinchInto(v, v, 200, 100, pair(50, 50, 50, 50), pair(60, 50, 60, 50));
    expect([v.cx, v.cy, v.upp]).toBeVec([4, 0, 0.1]);
  });
  // Independent reference: three.js's orthographic camera framed as View.updateCamera frames it.
  const camera = (v: PanZoom, w: number, h: number) => {
    const cam = new OrthographicCamera(v.cx - (w * v.upp) / 2, v.cx + (w * v.upp) / 2, v.cy + (h * v.upp) / 2, v.cy - (h * v.upp) / 2, -1, 1);
    cam.updateMatrixWorld();
    cam.updateProjectionMatrix();
    return cam;
  };
  const worldAt = (v: PanZoom, w: number, h: number, x: number, y: number) => new Vector3((x / w) * 2 - 1, 1 - (y / h) * 2, 0).unproject(camera(v, w, h));
  const px = fc.double({ min: 0, max: 300, noNaN: true });
  prop([px, px, px, px, px, px, px, px, fc.double({ min: 0.01, max: 1, noNaN: true })])(
    'the world point under the midpoint before is under the midpoint after (three.js unproject)',
    (ax, ay, bx, by, cx, cy, dx, dy, upp) => {
      fc.pre(Math.hypot(bx - ax, by - ay) > 1 && Math.hypot(dx - cx, dy - cy) > 1);
      const before = pair(ax, ay, bx, by);
      const after = pair(cx, cy, dx, dy);
      const v0 = { cx: 1, cy: -2, upp };
      const v1 = pinchInto({ cx: 0, cy: 0, upp: 0 }, v0, 300, 200, before, after, 0, Infinity);
      const w0 = worldAt(v0, 300, 200, (ax + bx) / 2, (ay + by) / 2);
      const w1 = worldAt(v1, 300, 200, (cx + dx) / 2, (cy + dy) / 2);
      expect([w1.x, w1.y]).toBeVec([w0.x, w0.y], 1e-9);
      expect(v1.upp).toBeVec((upp * Math.hypot(bx - ax, by - ay)) / Math.hypot(dx - cx, dy - cy), 1e-12);
    },
  );
});

describe('taps', () => {
  it('a tap may travel 4 px with a mouse, 10 px with a finger or a pen', () => {
    expect(tapSlop('mouse')).toBe(4);
    expect(tapSlop('touch')).toBe(10);
    expect(tapSlop('pen')).toBe(10);
  });
  it('two taps close in time and place are a double tap', () => {
    expect(isDoubleTap(0, 0, 1000, 10, 10, 1200)).toBe(true);
    expect(isDoubleTap(0, 0, 1000, 0, 0, 1000 + DOUBLE_TAP_MS + 1)).toBe(false);
    expect(isDoubleTap(0, 0, 1000, DOUBLE_TAP_PX + 1, 0, 1100)).toBe(false);
    expect(isDoubleTap(0, 0, -Infinity, 0, 0, 1100)).toBe(false); // no first tap
    expect(isDoubleTap(0, 0, 1000, 0, 0, 900)).toBe(false);
  });
});
