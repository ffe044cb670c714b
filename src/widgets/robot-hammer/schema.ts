/**
 * The widget's state fields (its URL), apart from its mount code so that its tasks (tasks.ts) load without it.
 */
import { ROBOT_HAMMER_PARTS } from '../../core';
import { choice as choiceField, vec2, vec3 } from '../schema';

export const T_RANGE = { min: -10, max: 10, digits: 2 };
export const A_RANGE = { min: -180, max: 180, digits: 1 };

/** The lecture's opening move: "translate base by (5, 0, 0)", relative to the origin — only the base moves. */
export const schema = {
  rel: choiceField(['origin', 'parent'], 'origin'),
  part: choiceField(ROBOT_HAMMER_PARTS, 'lowerArm'),
  baseT: vec3(5, 0, 0, T_RANGE),
  lowerArmT: vec3(0, 0, 0, T_RANGE),
  upperArmT: vec3(0, 0, 0, T_RANGE),
  hammerT: vec3(0, 0, 0, T_RANGE),
  /** Joint angles in degrees: [about local y, about local z]. */
  baseA: vec2(0, 0, A_RANGE),
  lowerArmA: vec2(0, 0, A_RANGE),
  upperArmA: vec2(0, 0, A_RANGE),
  hammerA: vec2(0, 0, A_RANGE),
};
