/**
 * The widget's state fields (its URL), apart from its mount code so that its tasks (tasks.ts) load without it.
 */
import { CURVE_PRESETS } from '../../ui/curve-presets';
import { bool, int, num, points3 } from '../schema';

export const DEFAULT = CURVE_PRESETS.helix;
export const MAX_N = 40;

/**
 * The parallel-transport widget's state: the curve (B-spline control points, open or closed), N (steps;
 * N + 1 samples evenly spaced in the curve parameter), φ₀ (V⃗₀'s angle about T̂₀ from the Frenet normal,
 * degrees) and the step of the replay (0 = input, then three per i, then the output).
 */
export const schema = {
  points: points3(DEFAULT.points, { minCount: 4, maxCount: 16, min: -20, max: 20, digits: 2 }),
  closed: bool(DEFAULT.closed),
  n: int(12, 2, MAX_N),
  phi: num(0, { min: -180, max: 180, digits: 1 }),
  step: int(0, 0, 3 * MAX_N + 1),
};
