import { Color, DoubleSide, MeshLambertMaterial, ShaderLib } from 'three';
import { describe, expect, it } from 'vitest';
import { frenetFrame, minimumSpeed } from '../../src/core';
import { DivergingScale, niceCeiling } from '../../src/render/colormap';
import { twoSidedMaterial } from '../../src/render/swept-mesh';
import { CURVE_PRESETS, PRESET_IDS, curveProblem, framingCurve, presetOf } from '../../src/ui/curve-editor-3d';
import { AT_GESTURE_END, GestureThrottle } from '../../src/ui/gesture-throttle';
import { gestureEnded, gestureStarted } from '../../src/ui/interaction';

/** The shared parts of the curve-framing widgets that need no DOM: presets, the curve check, the colour scale. */

const frameAt = (id: keyof typeof CURVE_PRESETS, u: number) => {
  const p = CURVE_PRESETS[id];
  const s = framingCurve(p.points, p.closed);
  return frenetFrame(s.derivative(u, 1), s.derivative(u, 2), s.derivative(u, 3));
};

describe('curve presets (helix, S-curve, straight piece, trefoil)', () => {
  it('all move everywhere (so every sample has a tangent) and are recognised as themselves', () => {
    for (const id of PRESET_IDS) {
      const p = CURVE_PRESETS[id];
      expect(curveProblem(p.points, p.closed)).toBeNull();
      expect(minimumSpeed(framingCurve(p.points, p.closed)).speed).toBeGreaterThan(0.5);
      expect(presetOf(p.points, p.closed)).toBe(id);
    }
    expect(CURVE_PRESETS.trefoil.closed).toBe(true);
    expect(presetOf(CURVE_PRESETS.helix.points, true)).toBeNull();
  });

  it('the helix turns right-handed: τ > 0 and κ nearly constant along it', () => {
    const s = framingCurve(CURVE_PRESETS.helix.points, false);
    const ks: number[] = [];
    for (let u = 0.5; u < s.segmentCount - 0.5; u += 0.25) {
      const f = frameAt('helix', u)!;
      expect(f.torsion).toBeGreaterThan(0);
      ks.push(f.curvature);
    }
    expect(Math.max(...ks) / Math.min(...ks)).toBeLessThan(1.5);
  });

  it('the S-curve is planar with one inflection, in the middle, where N̂ flips and the frame is undefined', () => {
    const p = CURVE_PRESETS['s-curve'];
    expect(p.points.every((q) => q[1] === 1)).toBe(true);
    const s = framingCurve(p.points, false);
    const mid = s.segmentCount / 2;
    expect(frameAt('s-curve', mid)).toBeNull();
    const before = frameAt('s-curve', mid - 0.01)!, after = frameAt('s-curve', mid + 0.01)!;
    expect(before.B).toBeVec([0, 1, 0], 1e-12); // turns left first: the binormal starts up
    expect(after.B).toBeVec([0, -1, 0], 1e-12);
    expect(before.N[0] * after.N[0] + before.N[2] * after.N[2]).toBeLessThan(-0.99);
    for (let u = 0.05; u < s.segmentCount; u += 0.1) {
      const f = frameAt('s-curve', u);
      if (Math.abs(u - mid) > 0.02) expect(Math.abs(f!.torsion)).toBeLessThan(1e-12);
    }
  });

  it('the straight piece has no Frenet frame on u ∈ [2, 3] and one elsewhere', () => {
    for (const u of [2, 2.3, 2.7, 3]) expect(frameAt('straight', u)).toBeNull();
    for (const u of [0.5, 1.5, 3.5, 4.5]) expect(frameAt('straight', u)).not.toBeNull();
  });

  it('curveProblem refuses a curve that stops (three coincident control points) and nothing else', () => {
    const P = CURVE_PRESETS.helix.points.map((q) => [...q]);
    expect(curveProblem(P, false)).toBeNull();
    P[5] = [...P[4]];
    expect(curveProblem(P, false)).toBeNull(); // two coincident points still move
    P[6] = [...P[4]];
    expect(curveProblem(P, false)).toBe('stationary');
  });
});

describe('DivergingScale and niceCeiling', () => {
  const colors: [string, string, string] = ['#2563eb', '#9ca3af', '#dc2626'];
  const linear = (css: string) => new Color(css).toArray();
  it('maps −max, 0, +max to the three colours and blends linearly between, clamped beyond', () => {
    const scale = new DivergingScale(colors);
    const out = [0, 0, 0];
    const at = (v: number) => (scale.writeInto(out, 0, v, 2), [...out]);
    expect(at(-2)).toBeVec(linear(colors[0]), 1e-12);
    expect(at(0)).toBeVec(linear(colors[1]), 1e-12);
    expect(at(2)).toBeVec(linear(colors[2]), 1e-12);
    expect(at(5)).toBeVec(linear(colors[2]), 1e-12);
    expect(at(NaN)).toBeVec(linear(colors[1]), 1e-12);
    const mid = linear(colors[1]).map((x, j) => (x + linear(colors[2])[j]) / 2);
    expect(at(1)).toBeVec(mid, 1e-12);
  });
  it('fills every vertex of a sample with its colour', () => {
    const scale = new DivergingScale(colors);
    const buf = new Float32Array(2 * 3 * 3);
    scale.fillSamples(buf, [-1, 0, 1], 3, 2, 1);
    expect(Array.from(buf.subarray(0, 3))).toBeVec(Array.from(buf.subarray(3, 6)), 0);
    expect(Array.from(buf.subarray(12, 15))).toBeVec(linear(colors[2]), 1e-6);
  });
  it('rounds a scale up to 1, 2, 2.5 or 5 × 10ᵏ', () => {
    expect([0.23, 0.25, 0.26, 1, 1.01, 3, 7, 0.0004].map((x) => niceCeiling(x))).toEqual([0.25, 0.25, 0.5, 1, 2, 5, 10, 0.001]);
    expect(niceCeiling(-0.3)).toBe(0.5);
  });
});

describe('GestureThrottle', () => {
  it('runs on every request outside a gesture, every third inside one, and once more when it ends', () => {
    let runs = 0;
    const t = new GestureThrottle(() => runs++, 3);
    t.request();
    t.request();
    expect(runs).toBe(2);
    gestureStarted();
    for (let i = 0; i < 7; i++) t.request(); // requests 1, 4 and 7 run
    expect(runs).toBe(5);
    gestureEnded(); // the last one ran already: nothing pending
    expect(runs).toBe(5);
    gestureStarted();
    t.request();
    t.request(); // skipped, so it runs at the end
    expect(runs).toBe(6);
    gestureEnded();
    expect(runs).toBe(7);
  });

  it('with AT_GESTURE_END: the first request of a gesture, then nothing until the gesture ends', () => {
    let runs = 0;
    const t = new GestureThrottle(() => runs++, AT_GESTURE_END);
    gestureStarted();
    for (let i = 0; i < 50; i++) t.request();
    expect(runs).toBe(1);
    gestureEnded();
    expect(runs).toBe(2);
    gestureStarted();
    t.request(); // a gesture with one request: it ran, nothing is pending at the end
    gestureEnded();
    expect(runs).toBe(3);
    t.request(); // outside a gesture: at once
    expect(runs).toBe(4);
  });
});

describe('SweptMesh twoSidedMaterial', () => {
  it("splices the back shade into three's own Lambert fragment shader, after its vertex colours", () => {
    const material = twoSidedMaterial(0.45);
    expect(material.side).toBe(DoubleSide);
    expect(material.vertexColors).toBe(true);
    const shader = { uniforms: {} as Record<string, { value: unknown }>, vertexShader: ShaderLib.lambert.vertexShader, fragmentShader: ShaderLib.lambert.fragmentShader };
    material.onBeforeCompile(shader as Parameters<typeof material.onBeforeCompile>[0], undefined as never);
    expect(shader.uniforms.backShade.value).toBe(0.45);
    const source = shader.fragmentShader;
    // Both anchors were found: the uniform is declared before main, and applied once the vertex colours are in.
    expect(source.indexOf('uniform float backShade;')).toBeGreaterThanOrEqual(0);
    expect(source.indexOf('uniform float backShade;')).toBeLessThan(source.indexOf('void main() {'));
    const shade = source.indexOf('if ( ! gl_FrontFacing ) diffuseColor.rgb *= backShade;');
    expect(shade).toBeGreaterThan(source.indexOf('#include <color_fragment>'));
    expect(shade).toBeLessThan(source.indexOf('#include <lights_lambert_fragment>'));
    // One program for every such material, apart from three's plain Lambert.
    expect(material.customProgramCacheKey()).toBe(twoSidedMaterial(0.7).customProgramCacheKey());
    expect(material.customProgramCacheKey()).not.toBe(new MeshLambertMaterial().customProgramCacheKey());
  });
});
