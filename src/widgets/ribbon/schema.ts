/**
 * The widget's state fields (its URL), apart from its mount code so that its tasks (tasks.ts) load without it.
 */
import { formatRollKeys, parseRollKeys, rollKeysProblem } from '../../core';
import { CURVE_PRESETS } from '../../ui/curve-presets';
import { bool, choice as choiceField, coded, int, num, points3 } from '../schema';

export const DEFAULT = CURVE_PRESETS.trefoil;

/** Roll keys [s/L, φ in degrees]: s/L in [0, 1) (on a loop s = L is s = 0 again), whole percent, φ in ±180°. */
export type RollKeys = number[][];
export const MAX_ROLL_KEYS = 8;
/** A bank that rises and falls twice round the loop: visible from the default view, the camera rolls. */
export const DEFAULT_ROLL: RollKeys = [[0.1, 0], [0.3, 60], [0.55, -45], [0.8, 30]];

/** The roll keys in the URL: `s,φ;s,φ;…` (s/L, degrees), checked as the core's banking does (sorted, no two at one s). */
export const rollField = coded<RollKeys>(DEFAULT_ROLL, {
  parse(raw) {
    const keys = parseRollKeys(raw);
    const problem = rollKeysProblem(keys, MAX_ROLL_KEYS);
    return problem ? { problem } : { value: keys };
  },
  format: formatRollKeys,
  fallback: 'the default roll keys',
});

/**
 * The ribbon widget's state: the B-spline's control points (and whether it is closed), the frame that
 * sweeps the ribbon, ribbon or tube, whether a closed loop's holonomy is spread out, the number of clones,
 * and where along the curve (fraction of arc length) the riding camera is.
 */
export const schema = {
  points: points3(DEFAULT.points, { minCount: 4, maxCount: 16, min: -20, max: 20, digits: 2 }),
  closed: bool(DEFAULT.closed),
  frame: choiceField(['frenet', 'transport', 'rmf', 'three'], 'transport'),
  shape: choiceField(['ribbon', 'tube'], 'ribbon'),
  seam: bool(true),
  clones: int(14, 0, 48),
  s: num(0.1, { min: 0, max: 1 }),
  bank: bool(false),
  roll: rollField,
};
