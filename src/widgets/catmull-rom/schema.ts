/**
 * The widget's state fields (its URL), apart from its mount code so that its tasks (tasks.ts) load without it.
 */
import { bool, choice as choiceField, int, num, points2 } from '../schema';

export const MIN_POINTS = 4; // a segment blends Pᵢ₋₁ … Pᵢ₊₂, and the slide's end rule needs 4 points for one segment
export const MAX_POINTS = 12;
export const PARAMS = ['uniform', 'centripetal', 'chordal'] as const;
export type Param = (typeof PARAMS)[number];
export const ALPHA: Record<Param, number> = { uniform: 0, centripetal: 0.5, chordal: 1 };
export const ENDS = ['none', 'duplicate', 'reflect'] as const;

/**
 * The slide's picture: an open spline through six points whose first and last are not reached (the
 * slide's end rule), u on the second segment, the tangent construction at P2.
 */
export const DEFAULT_POINTS = [
  [-7, -2],
  [-4.5, 1.5],
  [-1.5, -1.2],
  [1.5, 2],
  [4.5, -1.5],
  [7, 1],
];

/**
 * "Why centripetal?": a hairpin. The curve comes from the far right to P1, takes one short step on to P2 and
 * goes back to the far right. The uniform tangents at P1 and P2, halves of the long chords P0P2 and P1P3,
 * are over three times the short chord P1P2, so the uniform segment P1→P2 overshoots and crosses itself;
 * the centripetal one cannot (Yuksel, Schaefer and Keyser 2011).
 */
export const PRESET_POINTS = [
  [6, -2.6],
  [-4.6, -1.9],
  [-5.9, -1.9],
  [6, 2.4],
  [1.5, -2.5],
];

export const schema = {
  points: points2(DEFAULT_POINTS, { minCount: MIN_POINTS, maxCount: MAX_POINTS, min: -50, max: 50 }),
  param: choiceField(PARAMS, 'uniform'),
  ends: choiceField(ENDS, 'none'),
  closed: bool(false),
  /** The other two parametrisations drawn thin, for comparison. */
  compare: bool(false),
  /** The spline parameter: segment ⌊u⌋, local t = u − ⌊u⌋ (clamped to the segment count). */
  u: num(1.35, { min: 0, max: MAX_POINTS }),
  /** The point whose tangent construction is drawn (the focused or last dragged one). */
  focus: int(2, 0, MAX_POINTS - 1),
};
