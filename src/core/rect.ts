/**
 * Clamp the x and y of a point into the rectangle [xmin, xmax] × [ymin, ymax], writing into `out` (which
 * may be `p`); other components are copied. An empty rectangle (xmin > xmax) puts the point at its middle.
 * Used by the drag constraint and by views keeping a dragged point visible.
 */
export function clampToRectInto(out: number[], p: ArrayLike<number>, xmin: number, xmax: number, ymin: number, ymax: number): number[] {
  for (let j = 2; j < p.length; j++) out[j] = p[j];
  out[0] = xmin <= xmax ? Math.min(Math.max(p[0], xmin), xmax) : (xmin + xmax) / 2;
  out[1] = ymin <= ymax ? Math.min(Math.max(p[1], ymin), ymax) : (ymin + ymax) / 2;
  return out;
}
