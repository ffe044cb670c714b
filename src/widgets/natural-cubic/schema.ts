/**
 * The widget's state fields (its URL), apart from its mount code so that its tasks (tasks.ts) load without it.
 */
import { num, points2 } from '../schema';

/** The four points the cubic passes through, Q(t1) … Q(t4): an S the cubic can just make. */
export const DEFAULT_POINTS = [
  [-5, -1.5],
  [-1.8, 2],
  [1.8, -2],
  [5, 1.5],
];
export const DEFAULT_TS = [0, 1 / 3, 2 / 3, 1];
/** The spline's points: a wave whose interior bends are all different, so every joint has its own Q''. */
export const SPLINE_POINTS = [
  [-4.5, -1.5],
  [-2.5, 1.8],
  [0, -0.6],
  [2, 2.2],
  [4.5, -1],
];
export const MIN_SPLINE = 3; // one joint: the smallest spline with something to show at a joint
export const MAX_SPLINE = 10;
export const schema = {
  points: points2(DEFAULT_POINTS, { minCount: 4, maxCount: 4, min: -50, max: 50 }),
  t1: num(DEFAULT_TS[0], { min: 0, max: 1, digits: 4 }),
  t2: num(DEFAULT_TS[1], { min: 0, max: 1, digits: 4 }),
  t3: num(DEFAULT_TS[2], { min: 0, max: 1, digits: 4 }),
  t4: num(DEFAULT_TS[3], { min: 0, max: 1, digits: 4 }),
  spline: points2(SPLINE_POINTS, { minCount: MIN_SPLINE, maxCount: MAX_SPLINE, min: -50, max: 50 }),
};
