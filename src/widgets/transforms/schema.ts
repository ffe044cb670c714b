/**
 * The widget's state fields (its URL), apart from its mount code so that its tasks (tasks.ts) load without it.
 */
import { choice as choiceField, choices, int, points3 } from '../schema';

export type Kind = 'box' | 'cylinder' | 'sphere';
export const KINDS: readonly Kind[] = ['box', 'cylinder', 'sphere'];
export const MAX_OBJECTS = 8;
export const MIN_SCALE = 0.05;
export const LIST = { minCount: 1, maxCount: MAX_OBJECTS };

/** A box, a cylinder and a sphere, already translated, rotated and scaled: the slide's first step. */
export const START = {
  kinds: ['box', 'cylinder', 'sphere'] as Kind[],
  t: [
    [-2.6, 0.9, 0],
    [0, 1, 0],
    [2.6, 0.8, 0],
  ],
  r: [
    [0, 0, 30],
    [0, 0, -20],
    [0, 0, 0],
  ],
  s: [
    [1.8, 0.6, 1],
    [0.7, 2, 0.7],
    [1.4, 1.4, 1.4],
  ],
};

export const schema = {
  kinds: choices(KINDS, START.kinds, LIST),
  t: points3(START.t, { ...LIST, min: -20, max: 20, digits: 3 }),
  r: points3(START.r, { ...LIST, min: -360, max: 360, digits: 2 }),
  s: points3(START.s, { ...LIST, min: -20, max: 20, digits: 3 }),
  order: choiceField(['TRS', 'RTS'], 'TRS'),
  sel: int(0, 0, MAX_OBJECTS - 1),
};
