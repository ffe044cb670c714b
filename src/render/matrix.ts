import type { Matrix3, Matrix4 } from 'three';
import type { ReadonlyMatrix } from '../core/types';

/**
 * The render boundary for the core's matrices: the core is row-major `number[][]` acting on column
 * vectors (src/core/matrix.ts); three.js stores column-major `elements` but its `set(…)` takes the entries
 * row by row, so the conversion is `set` with the rows in order. Allocation-free (called per frame).
 */

/** out ← a 4×4 row-major core matrix. */
export function toThreeMatrix4(out: Matrix4, M: ReadonlyMatrix): Matrix4 {
  const r0 = M[0], r1 = M[1], r2 = M[2], r3 = M[3];
  return out.set(r0[0], r0[1], r0[2], r0[3], r1[0], r1[1], r1[2], r1[3], r2[0], r2[1], r2[2], r2[3], r3[0], r3[1], r3[2], r3[3]);
}

/** out ← a 3×3 row-major core matrix. */
export function toThreeMatrix3(out: Matrix3, M: ReadonlyMatrix): Matrix3 {
  const r0 = M[0], r1 = M[1], r2 = M[2];
  return out.set(r0[0], r0[1], r0[2], r1[0], r1[1], r1[2], r2[0], r2[1], r2[2]);
}

/**
 * out ← a 2D homogeneous 3×3 (affine, acting on [x, y, 1]ᵀ) as the 4×4 that moves the plane z = 0 the same
 * way and leaves z alone: how a 2D view places an object by a core transform.
 */
export function affine2ToThreeMatrix4(out: Matrix4, M: ReadonlyMatrix): Matrix4 {
  const r0 = M[0], r1 = M[1];
  return out.set(r0[0], r0[1], 0, r0[2], r1[0], r1[1], 0, r1[2], 0, 0, 1, 0, 0, 0, 0, 1);
}
