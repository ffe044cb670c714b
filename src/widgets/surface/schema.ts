/**
 * The widget's state fields (its URL), apart from its mount code so that its tasks (tasks.ts) load without it.
 */
import { bool, choice as choiceField, num, points3 } from '../schema';

/** Heights y of the default nets; x runs along u (rows i), z against v (columns j), so ∂Q/∂u × ∂Q/∂v points up. */
export const HEIGHTS_A = [
  [0.0, 0.5, 0.6, 0.1],
  [0.5, 2.6, 1.6, 0.4],
  [0.4, 1.4, 2.4, 0.6],
  [0.3, 1.0, 1.2, 0.4],
];
/** Rows 4…6: the second patch's own rows (its row 0 is row 3 of the first). Row 4 rises: a crease at the seam. */
export const HEIGHTS_B = [
  [0.8, 2.0, 2.1, 0.9],
  [1.0, 2.2, 1.8, 0.8],
  [0.3, 0.9, 1.0, 0.2],
];
export const netRows = (heights: number[][], firstRow: number) =>
  heights.flatMap((row, r) => row.map((y, j) => [-3 + 2 * (firstRow + r), y, 3 - 2 * j]));

/**
 * A bicubic patch with its 4×4 control net P_ij (row-major: net[4i + j]); the second patch's rows 4…6 (its
 * row 0 is the first patch's row 3, the shared edge); the basis; the (u, v) cursor; toggles.
 */
export const schema = {
  net: points3(netRows(HEIGHTS_A, 0), { minCount: 16, maxCount: 16, min: -20, max: 20 }),
  net2: points3(netRows(HEIGHTS_B, 4), { minCount: 12, maxCount: 12, min: -20, max: 20 }),
  basis: choiceField(['bezier', 'bspline'], 'bezier'),
  u: num(0.4, { min: 0, max: 1 }),
  v: num(0.55, { min: 0, max: 1 }),
  controlNet: bool(true),
  second: bool(false),
  c1: bool(false),
};
