import type { ReadonlyVec } from './types';

/**
 * Framing a 3D figure (issue 29): the opening camera of a view looks at the figure's bounding sphere from the
 * distance at which the whole sphere fits the view, for the view's size (its aspect) and a margin in px.
 */

/** A sphere: its centre (3D) and radius. */
export interface Sphere {
  readonly center: number[];
  radius: number;
}

/**
 * The bounding sphere of `points` (each a 3D point) into `out`: centred at the centre of their axis-aligned
 * bounding box, through the farthest of them (not the smallest enclosing sphere, at most √3 times its radius;
 * stable as points move). No points: radius 0 at the origin. Returns out.
 */
export function boundingSphereInto(out: Sphere, points: Iterable<ReadonlyVec>): Sphere {
  let x0 = Infinity, y0 = Infinity, z0 = Infinity, x1 = -Infinity, y1 = -Infinity, z1 = -Infinity;
  for (const p of points) {
    if (!Number.isFinite(p[0]) || !Number.isFinite(p[1]) || !Number.isFinite(p[2])) continue;
    x0 = Math.min(x0, p[0]);
    x1 = Math.max(x1, p[0]);
    y0 = Math.min(y0, p[1]);
    y1 = Math.max(y1, p[1]);
    z0 = Math.min(z0, p[2]);
    z1 = Math.max(z1, p[2]);
  }
  const c = out.center;
  if (x0 > x1) {
    c[0] = c[1] = c[2] = 0;
    out.radius = 0;
    return out;
  }
  c[0] = (x0 + x1) / 2;
  c[1] = (y0 + y1) / 2;
  c[2] = (z0 + z1) / 2;
  let r2 = 0;
  for (const p of points) {
    if (!Number.isFinite(p[0]) || !Number.isFinite(p[1]) || !Number.isFinite(p[2])) continue;
    r2 = Math.max(r2, (p[0] - c[0]) ** 2 + (p[1] - c[1]) ** 2 + (p[2] - c[2]) ** 2);
  }
  out.radius = Math.sqrt(r2);
  return out;
}

/**
 * How far from a sphere's centre a perspective camera aimed at it must stand for the whole sphere to lie in
 * its view: `fovY` the vertical field of view (degrees), `width` × `height` the view (px), `marginPx` the
 * border the sphere keeps clear on every side. The sphere touches the nearer pair of the frustum's sides:
 * d = r / sin(α), α the smaller half-angle of the view less its margin, tan α_y = tan(fovY/2)·(h − 2m)/h and
 * tan α_x = tan(fovY/2)·(w − 2m)/h. A margin that would leave under 8 px is capped (a view too small to frame).
 */
export function fitDistance(radius: number, fovY: number, width: number, height: number, marginPx = 0): number {
  const h = Math.max(height, 1);
  const w = Math.max(width, 1);
  const m = Math.max(0, Math.min(marginPx, (Math.min(w, h) - 8) / 2));
  const t = Math.tan((fovY * Math.PI) / 360);
  const half = Math.atan((t * (Math.min(w, h) - 2 * m)) / h);
  return Math.max(radius, 0) / Math.sin(half);
}
