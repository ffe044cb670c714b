/** The widget's state: its own module, so that its tasks (tasks.ts) load without the widget's code. */
import { bool, num, points2 } from '../schema';

/**
 * The slide's question at a glance: the segments meet (C⁰) but at a corner — the tangents from the two
 * sides point different ways and have different lengths, so the object's direction and speed both jump.
 */
export const DEFAULT_POINTS = [
  [-6, -1],
  [-5, 2],
  [-2.2, 2.4],
  [-0.5, 0],
  [-0.5, 0],
  [1.5, -1.3],
  [3.5, 2.6],
  [6, 0.6],
];

export const schema = {
  /**
   * 12 decimals: an imposed joint must still be one after a reload (continuity() measures to 1e-9
   * relative); points on the drag grid still print short ("1.5").
   */
  points: points2(DEFAULT_POINTS, { minCount: 8, maxCount: 8, min: -50, max: 50, digits: 12 }),
  /** The object's parameter: segment 1 on [0, 1], segment 2 on [1, 2]. */
  u: num(0.75, { min: 0, max: 2 }),
  comb: bool(true),
};
