/**
 * The widget's state fields (its URL), apart from its mount code so that its tasks (tasks.ts) load without it.
 */
import { bool, int, num, points2 } from '../schema';

export const MAX_KEYS = 12;
export const MAX_FPS = 30;
/**
 * Keys one second apart, time = the key index; fps frames per second, so each key interval gets fps − 1
 * inbetweens; the object plays the motion at `time`; `smooth` overlays Catmull-Rom.
 *
 * The default keys are a thrown ball: fast up, slowing at the top, faster down — a non-linear motion whose
 * step distances (4.0, 2.2, 1.0, 2.6, 4.5 per second) make the speed jump at every key.
 */
export const schema = {
  keys: points2(
    [
      [-4.6, -2.4],
      [-3, 1.3],
      [-1.2, 2.6],
      [-0.2, 2.7],
      [2, 1.3],
      [4.6, -2.4],
    ],
    { minCount: 2, maxCount: MAX_KEYS, min: -50, max: 50 },
  ),
  fps: int(6, 1, MAX_FPS),
  time: num(1.6, { min: 0, max: MAX_KEYS - 1 }),
  smooth: bool(false),
};
