/** The widget's state: its own module, so that its tasks (tasks.ts) load without the widget's code. */
import { bool, num, vec2 } from '../schema';

/** Hermite curve state: endpoints p0, p1, velocities v0, v1 (world units), the scrubbed t. */
export const schema = {
  p0: vec2(-4, -1.5, { min: -50, max: 50 }),
  p1: vec2(3, 1, { min: -50, max: 50 }),
  v0: vec2(4.5, 10.5, { min: -300, max: 300 }),
  v1: vec2(7.5, -6, { min: -300, max: 300 }),
  t: num(0.35, { min: 0, max: 1 }),
  bezier: bool(true),
};
