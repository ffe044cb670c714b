/**
 * The widget's state fields (its URL), apart from its mount code so that its tasks (tasks.ts) load without it.
 */
import { bool, int, points2 } from '../schema';

export const COUNT = 11;
export const DEGREE = COUNT - 1;

/** The 11 shared control points, the selected point (whose influence is shown) and the B-spline's loop. */
export const schema = {
  points: points2(
    [
      [-5, -1.5],
      [-4, 1.5],
      [-3, 2.5],
      [-2, 0],
      [-1, -2],
      [0, -0.5],
      [1, 2],
      [2, 2.5],
      [3, 0],
      [4, -2],
      [5, -0.5],
    ],
    { minCount: COUNT, maxCount: COUNT, min: -50, max: 50 },
  ),
  selected: int(5, 0, COUNT - 1),
  closed: bool(false),
};
