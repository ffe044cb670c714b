/** The widget's state: its own module, so that its tasks (tasks.ts) load without the widget's code. */
import { bool, int, num, points2 } from '../schema';

export const MAX_POINTS = 11;
/** Control points P0…Pn (degree n = count − 1, 1…10), the scrubbed t, the De Casteljau level shown, toggles. */
export const schema = {
  points: points2(
    [
      [-4.5, -2],
      [-2.5, 2.6],
      [2.8, 3],
      [4.5, -1.6],
    ],
    { minCount: 2, maxCount: MAX_POINTS, min: -50, max: 50 },
  ),
  t: num(0.4, { min: 0, max: 1 }),
  /** Levels of the construction revealed (0 = the control polygon … n = down to Q(t)). */
  step: int(3, 0, MAX_POINTS - 1),
  hermite: bool(false),
  split: bool(false),
  hull: bool(false),
};
