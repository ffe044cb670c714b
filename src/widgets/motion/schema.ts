/**
 * The widget's state fields (its URL), apart from its mount code so that its tasks (tasks.ts) load without it.
 */
import type { EasingName } from '../../core';
import { bool, choice as choiceField, num, points2 } from '../schema';

/** The animation: 4 s at 30 frames per second. */
export const SECONDS = 4;
export const FPS = 30;
export const MAX_POINTS = 12;
export const TIMINGS = ['t', 'arc', 'ease'] as const;
export type TimingId = (typeof TIMINGS)[number];
export const PROFILES = ['smoothstep', 'cubic', 'sine'] as const satisfies readonly EasingName[];
/**
 * An object moving along a path Q(t) through (Catmull-Rom) or controlled by (Bezier) the points; the
 * timing that maps the animation's time to the curve parameter, the ease profile, the time in seconds.
 */
export const schema = {
  points: points2(
    [
      [-5.4, -2.4],
      [-3.9, 1.5],
      [-2.9, 2.2],
      [-2, 1.6],
      [1.2, -1.9],
      [5.2, 0.6],
    ],
    { minCount: 2, maxCount: MAX_POINTS, min: -50, max: 50 },
  ),
  curve: choiceField(['catmull-rom', 'bezier'], 'catmull-rom'),
  timing: choiceField(TIMINGS, 't'),
  ease: choiceField(PROFILES, 'smoothstep'),
  time: num(1.7, { min: 0, max: SECONDS }),
  loop: bool(true),
};
