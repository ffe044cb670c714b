/**
 * Constraints for draggable points: pure functions from a proposed position to an allowed one.
 * They compose with `compose(a, b)` (a first, then b). No DOM, no three.
 */
export type Constraint = (p: readonly number[]) => number[];

export const free: Constraint = (p) => [...p];

/** Keep x and y inside a rectangle shrunk by `margin` on every side (z untouched). */
export function clampToRect(rect: { xmin: number; xmax: number; ymin: number; ymax: number }, margin = 0): Constraint {
  const x0 = rect.xmin + margin;
  const x1 = rect.xmax - margin;
  const y0 = rect.ymin + margin;
  const y1 = rect.ymax - margin;
  return (p) => {
    const out = [...p];
    out[0] = x0 <= x1 ? Math.min(Math.max(p[0], x0), x1) : (rect.xmin + rect.xmax) / 2;
    out[1] = y0 <= y1 ? Math.min(Math.max(p[1], y0), y1) : (rect.ymin + rect.ymax) / 2;
    return out;
  };
}

/** Snap every coordinate to a multiple of `step`. */
export function snapToGrid(step: number): Constraint {
  return (p) => p.map((x) => Math.round(x / step) * step);
}

export function compose(...constraints: Constraint[]): Constraint {
  return (p) => constraints.reduce<number[]>((q, c) => c(q), [...p]);
}
