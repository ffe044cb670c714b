/**
 * Constraints for draggable points: pure functions from a proposed position to an allowed one.
 * They compose with `compose(a, b)` (a first, then b). No DOM, no three.
 */
import { clampToRectInto } from '../core/rect';

export type Constraint = (p: readonly number[]) => number[];

export const free: Constraint = (p) => [...p];

/** Keep x and y inside a rectangle shrunk by `margin` on every side (z untouched). */
export function clampToRect(rect: { xmin: number; xmax: number; ymin: number; ymax: number }, margin = 0): Constraint {
  return (p) => clampToRectInto(new Array<number>(p.length), p, rect.xmin + margin, rect.xmax - margin, rect.ymin + margin, rect.ymax - margin);
}

/** Snap every coordinate to a multiple of `step`. */
export function snapToGrid(step: number): Constraint {
  return (p) => p.map((x) => Math.round(x / step) * step);
}

export function compose(...constraints: Constraint[]): Constraint {
  return (p) => constraints.reduce<number[]>((q, c) => c(q), [...p]);
}
