/**
 * The widget's state fields (its URL), apart from its mount code so that its tasks (tasks.ts) load without it.
 */
import { num, text, vec2 } from '../schema';

export const TAU = 2 * Math.PI;
export const FORMULA_LENGTH = 120;
export const BOUND_LENGTH = 40;
/** The typed interval: at most this long, its ends within ±RANGE (a sample every SPAN/800 at worst). */
export const MAX_SPAN = 100;
export const MAX_END = 1000;
/**
 * t on the circle (radians, 0 … 2π); the implicit form's probe point; the typed curve as text (x(t), y(t),
 * the interval's ends, all in the small language of src/core/expression.ts) and the parameter `u` along it.
 */
export const schema = {
  t: num(1, { min: 0, max: TAU, digits: 3 }),
  probe: vec2(0.55, 0.4, { min: -3, max: 3 }),
  x: text('cos(t)', FORMULA_LENGTH),
  y: text('sin(t)', FORMULA_LENGTH),
  from: text('0', BOUND_LENGTH),
  to: text('2pi', BOUND_LENGTH),
  u: num(2.2, { min: -MAX_END, max: MAX_END, digits: 3 }),
};
