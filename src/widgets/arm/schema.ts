/** The widget's state: its own module, so that its tasks (tasks.ts) load without the widget's code. */
import { ARM_DEFAULTS, ARM_STEP_COUNT } from '../../core';
import { bool, int, num, vec2 } from '../schema';

const D = ARM_DEFAULTS;
const deg = (r: number) => Math.round(((r * 180) / Math.PI) * 1e6) / 1e6;
export const schema = {
  step: int(0, 0, ARM_STEP_COUNT - 1),
  S: vec2(D.S[0], D.S[1], { min: -20, max: 20 }),
  alpha: num(deg(D.alpha), { min: -180, max: 180, digits: 2 }),
  beta: num(deg(D.beta), { min: -180, max: 180, digits: 2 }),
  a: vec2(D.a[0], D.a[1], { min: -20, max: 20 }),
  b: vec2(D.b[0], D.b[1], { min: -20, max: 20 }),
  c: vec2(D.c[0], D.c[1], { min: -20, max: 20 }),
  edit: bool(false),
};
