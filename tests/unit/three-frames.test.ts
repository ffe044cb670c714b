import { CatmullRomCurve3, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { bSpline, frenetFramesInto, parallelTransportFramesInto, type Spline } from '../../src/core';
import { SplineCurve3, threeFrenetNormalsInto } from '../../src/render/three-frames';

// What three.js's computeFrenetFrames really is, on our curve through the adapter: the references are our
// spline's own samples, the real Frenet normals (frenetFramesInto, from the derivatives), the slide's
// parallel transport, and three's own function on one of its own curve classes.

const dot = (a: ArrayLike<number>, b: ArrayLike<number>) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: ArrayLike<number>, b: ArrayLike<number>) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const at = (buf: ArrayLike<number>, i: number) => [buf[3 * i], buf[3 * i + 1], buf[3 * i + 2]];
const unit = (a: number[]) => a.map((x) => x / Math.hypot(a[0], a[1], a[2]));
const angleAbout = (t: number[], a: number[], b: number[]) => Math.atan2(dot(cross(a, b), unit(t)), dot(a, b));

/** A helix-like open B-spline (2 turns) and the trefoil-like closed one of the ribbon widget. */
const helix = bSpline(Array.from({ length: 13 }, (_, i) => [2 * Math.cos((i * Math.PI) / 3), 0.3 * i, -2 * Math.sin((i * Math.PI) / 3)]));
const knot = bSpline(
  Array.from({ length: 15 }, (_, i) => {
    const th = (2 * Math.PI * i) / 15;
    return [Math.sin(th) + 2 * Math.sin(2 * th), 1.5 - Math.sin(3 * th), Math.cos(th) - 2 * Math.cos(2 * th)];
  }),
  { closed: true },
);
const planar = bSpline([[0, 0, 0], [2, 0, 1], [4, 0, 1.5], [6, 0, 1], [8, 0, 0]]); // in the plane y = 0, no inflection

function samples(spline: Spline, n: number) {
  const pos = spline.sampleInto(new Float64Array(3 * n), n);
  const d1 = spline.sampleInto(new Float64Array(3 * n), n, 1);
  const d2 = spline.sampleInto(new Float64Array(3 * n), n, 2);
  const frenet = new Float64Array(3 * n);
  frenetFramesInto(frenet, d1, d2);
  return { pos, d1, frenet };
}

describe('three.js computeFrenetFrames on our curve (src/render/three-frames.ts)', () => {
  const n = 400;

  it('the adapter hands three our sample points and unit tangents, at our samples', () => {
    for (const spline of [helix, knot]) {
      const { pos, d1 } = samples(spline, n);
      const curve = new SplineCurve3(spline);
      const p = new Vector3(), t = new Vector3();
      for (let i = 0; i < n; i += 13) {
        expect(curve.getPoint(i / (n - 1), p).toArray()).toBeVec(at(pos, i), 1e-12);
        expect(curve.getTangentAt(i / (n - 1), t).toArray()).toBeVec(unit(at(d1, i)), 1e-12);
      }
      const frames = curve.computeFrenetFrames(n - 1, spline.closed);
      expect(frames.tangents.length).toBe(n);
      for (let i = 0; i < n; i += 37) expect(frames.tangents[i].toArray()).toBeVec(unit(at(d1, i)), 1e-12);
    }
  });

  it('is a parallel transport of an axis-chosen first normal: equal to the slide\'s algorithm started there', () => {
    const { d1 } = samples(helix, n);
    const three = threeFrenetNormalsInto(new Float64Array(3 * n), helix, n, false);
    // The first normal: T̂₀ × (T̂₀ × axis) for the axis along which T̂₀ is smallest — nothing to do with N̂.
    const T0 = unit(at(d1, 0));
    const axis = [0, 1, 2].reduce((best, j) => (Math.abs(T0[j]) <= Math.abs(T0[best]) ? j : best), 0);
    const e = [0, 0, 0];
    e[axis] = 1;
    expect(at(three, 0)).toBeVec(cross(T0, unit(cross(T0, e))), 1e-12);
    const ours = parallelTransportFramesInto(new Float64Array(3 * n), d1, at(three, 0));
    for (let i = 0; i < n; i++) expect(at(three, i)).toBeVec(at(ours, i), 1e-9);
  });

  it('is not a Frenet frame: it turns away from N̂ where the curve has torsion, and is ⊥ N̂ on a planar curve', () => {
    const h = samples(helix, n);
    const three = threeFrenetNormalsInto(new Float64Array(3 * n), helix, n, false);
    const angles = Array.from({ length: n }, (_, i) => angleAbout(at(h.d1, i), at(three, i), at(h.frenet, i)));
    const unwrapped = angles.slice();
    for (let i = 1; i < n; i++) unwrapped[i] += 2 * Math.PI * Math.round((unwrapped[i - 1] - unwrapped[i]) / (2 * Math.PI));
    expect(Math.max(...unwrapped) - Math.min(...unwrapped)).toBeGreaterThan(1); // the helix twists N̂ by ∫τ ds
    const p = samples(planar, n);
    const threeP = threeFrenetNormalsInto(new Float64Array(3 * n), planar, n, false);
    for (let i = 0; i < n; i += 11) {
      expect(Math.abs(at(threeP, i)[1])).toBeVec(1, 1e-9); // the plane's normal ±ŷ …
      expect(dot(at(threeP, i), at(p.frenet, i))).toBeVec(0, 1e-9); // … the Frenet binormal's direction, not N̂
    }
  });

  it('closed: spreads the closing twist evenly over the samples (θ·i/segments), so the seam closes', () => {
    const { d1 } = samples(knot, n);
    const open = threeFrenetNormalsInto(new Float64Array(3 * n), knot, n, false);
    const closed = threeFrenetNormalsInto(new Float64Array(3 * n), knot, n, true);
    const gap = angleAbout(at(d1, 0), at(open, n - 1), at(open, 0));
    expect(Math.abs(gap)).toBeGreaterThan(0.1); // a real mismatch to close
    expect(at(closed, n - 1)).toBeVec(at(closed, 0), 1e-9);
    for (let i = 0; i < n; i += 23) expect(angleAbout(at(d1, i), at(open, i), at(closed, i))).toBeVec((gap * i) / (n - 1), 1e-9);
  });

  it('matches three on one of its own curve classes through the same points (the adapter adds nothing)', () => {
    // three's function on three's own CatmullRomCurve3, and on our adapter reading that same curve through
    // the Spline interface (point, unit tangent), with the arc-length respacing off in both: the same normals.
    const cr = new CatmullRomCurve3([new Vector3(0, 0, 0), new Vector3(1, 2, 0.5), new Vector3(3, 1, 2), new Vector3(4, 3, 1)]);
    const asSpline: Spline = {
      dimension: 3,
      segmentCount: 1,
      closed: false,
      point: (u, out = [0, 0, 0]) => cr.getPoint(u, new Vector3()).toArray(out) as number[],
      derivative: (u, _order, out = [0, 0, 0]) => cr.getTangent(u, new Vector3()).toArray(out) as number[],
      sampleInto: () => {
        throw new Error('not used');
      },
      segmentCoefficients: () => {
        throw new Error('not used');
      },
    };
    const m = 64;
    const mine = threeFrenetNormalsInto(new Float64Array(3 * m), asSpline, m, false);
    // Three's own call, with its arc-length respacing switched off the same way (frames at the same u).
    const theirs = Object.assign(Object.create(cr), { getUtoTmapping: (u: number) => u }).computeFrenetFrames(m - 1, false) as ReturnType<CatmullRomCurve3['computeFrenetFrames']>;
    for (let i = 0; i < m; i++) expect(at(mine, i)).toBeVec(theirs.normals[i].toArray(), 1e-12);
  });
});
