/**
 * The widget's state fields (its URL), apart from its mount code so that its tasks (tasks.ts) load without it.
 */
import { num, text, vec2 } from '../schema';

export const COEFF_LIMIT = 1000;
export const LIMITS = { maxPins: 4, valueLimit: 1000, coefficientLimit: COEFF_LIMIT };
/**
 * Q(t) = a t³ + b t² + c t + d with a, b, c, d vectors (x, y) — Qx is the slide's first example and Qy
 * rises from 0 to 1 — and the pinned constraints as text `kind,t,x,y;…` (core/cubic-pins.ts). The
 * coefficients are always the current curve: with pins, the pinned unknowns are solved (normalize) and
 * the free ones keep their values.
 */
export const schema = {
  a: vec2(-1, 2, { min: -COEFF_LIMIT, max: COEFF_LIMIT, digits: 4 }),
  b: vec2(1, -3, { min: -COEFF_LIMIT, max: COEFF_LIMIT, digits: 4 }),
  c: vec2(-1, 2, { min: -COEFF_LIMIT, max: COEFF_LIMIT, digits: 4 }),
  d: vec2(1, 0, { min: -COEFF_LIMIT, max: COEFF_LIMIT, digits: 4 }),
  pins: text('p,0,1,0;p,1,0,1', 200),
  t: num(0.4, { min: 0, max: 1, digits: 3 }),
};
