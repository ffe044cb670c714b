import { Curve, Vector3 } from 'three';
import type { SampleBuffer, Spline } from '../core';

/**
 * three.js's own `Curve.computeFrenetFrames(segments, closed)` on our curve, so the ribbon widget can show
 * what that function really does next to the real Frenet frame and ours. Despite its name it is not a
 * Frenet frame: it picks the first normal from the coordinate axis along which the first tangent is
 * smallest (T̂₀ × (T̂₀ × axis) turned round), parallel-transports it (rotating by the angle between
 * consecutive tangents about their cross product, the slide's algorithm), and on a closed curve spreads
 * the closing twist evenly over the samples (θ·i/segments).
 *
 * The adapter is a `Curve` on our spline: getPoint and getTangent are our spline's point and unit tangent,
 * and getUtoTmapping is the identity, so frame i is at u = i·segmentCount/(count − 1) — exactly our sample
 * i (three would otherwise respace the frames evenly in arc length, away from our samples). Everything else
 * is three's code. Not allocation-free: three's function allocates 3·count Vector3s per call (a widget runs
 * it only when that option is shown).
 */
export class SplineCurve3 extends Curve<Vector3> {
  private readonly scratch = [0, 0, 0];

  constructor(readonly spline: Spline) {
    super();
    if (spline.dimension !== 3) throw new RangeError(`spline must be 3D, got dimension ${spline.dimension}`);
  }

  override getPoint(t: number, target = new Vector3()): Vector3 {
    const p = this.spline.point(t * this.spline.segmentCount, this.scratch);
    return target.set(p[0], p[1], p[2]);
  }

  override getTangent(t: number, target = new Vector3()): Vector3 {
    const d = this.spline.derivative(t * this.spline.segmentCount, 1, this.scratch);
    return target.set(d[0], d[1], d[2]).normalize();
  }

  /** No arc-length respacing: three's u is our parameter (see the class comment). */
  override getUtoTmapping(u: number): number {
    return u;
  }
}

/**
 * The normals three's computeFrenetFrames(count − 1, closed) gives on the spline, at our `count` samples
 * (evenly spaced in the spline's parameter, as Spline.sampleInto), written 3 per sample into out.
 */
export function threeFrenetNormalsInto<T extends SampleBuffer>(out: T, spline: Spline, count: number, closed: boolean): T {
  if (!Number.isInteger(count) || count < 2) throw new RangeError(`count must be an integer ≥ 2, got ${count}`);
  if (out.length < 3 * count) throw new RangeError(`out must have room for ${3 * count} numbers, got length ${out.length}`);
  const { normals } = new SplineCurve3(spline).computeFrenetFrames(count - 1, closed);
  for (let i = 0; i < count; i++) {
    const v = normals[i];
    out[3 * i] = v.x;
    out[3 * i + 1] = v.y;
    out[3 * i + 2] = v.z;
  }
  return out;
}
