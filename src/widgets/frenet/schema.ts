/**
 * The widget's state fields (its URL), apart from its mount code so that its tasks (tasks.ts) load without it.
 */
import { CURVE_PRESETS } from '../../ui/curve-presets';
import { bool, num, points3 } from '../schema';

export const DEFAULT = CURVE_PRESETS.helix;

/** The frenet widget's state: the B-spline's control points (open or closed), t ∈ [0, 1], the circle toggle. */
export const schema = {
  points: points3(DEFAULT.points, { minCount: 4, maxCount: 16, min: -20, max: 20, digits: 2 }),
  closed: bool(DEFAULT.closed),
  t: num(0.3, { min: 0, max: 1 }),
  circle: bool(true),
};
