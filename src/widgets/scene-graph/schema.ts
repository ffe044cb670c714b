/**
 * The widget's state fields (its URL), apart from its mount code so that its tasks (tasks.ts) load without it.
 */
import { robotHammer, traversal, type TraversalEvent } from '../../core';
import { bool, int, num } from '../schema';

/** Start, then the 12 events of the robot hammer's traversal (4 pushes, 4 draws, 4 pops). */
export const EVENTS: readonly TraversalEvent[] = traversal(robotHammer());
export const STEP_COUNT = EVENTS.length + 1;

export const schema = {
  step: int(8, 0, STEP_COUNT - 1),
  slide: bool(false),
  baseX: num(1.5, { min: -4, max: 6, digits: 2 }),
};
