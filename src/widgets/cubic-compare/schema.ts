/**
 * The widget's state fields (its URL), apart from its mount code so that its tasks (tasks.ts) load without it.
 */
import { bool, int, points2 } from '../schema';

export const MIN_POINTS = 4; // one cubic Bezier, one B-spline and one slide-style Catmull-Rom segment need 4
export const MAX_POINTS = 13; // four complete Bezier segments

/**
 * Seven points, so the Bezier reading P0…P3, P3…P6 is complete (two segments, joint at P3); a wave whose
 * turns make the differences visible: the natural spline swings out of the hull, Bezier has a corner at P3,
 * the B-spline stays inside and cuts the corners.
 */
export const DEFAULT_POINTS = [
  [-6.5, -2.1],
  [-5, 2.8],
  [-2.5, 3.1],
  [-1, -2.5],
  [1.5, -3.1],
  [3.5, 2.8],
  [6, 0.7],
];
export const schema = {
  points: points2(DEFAULT_POINTS, { minCount: MIN_POINTS, maxCount: MAX_POINTS, min: -50, max: 50 }),
  natural: bool(true),
  hermite: bool(true),
  bezier: bool(true),
  catmull: bool(true),
  bspline: bool(true),
  hull: bool(true),
  /** The point the last column is about (focused or dragged last). */
  focus: int(3, 0, MAX_POINTS - 1),
};
