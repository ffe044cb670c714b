/**
 * Shared shapes of the curve core.
 *
 * Points and vectors are plain arrays of 2 or 3 numbers (every function is dimension-generic: any
 * length ≥ 1 works as long as all vectors of one call agree). Inputs are read-only `ArrayLike`s, so
 * typed-array views are accepted too; outputs are plain `number[]` written in place (gl-matrix style).
 *
 * Matrices are row-major `number[][]` exactly as printed in the lecture: `M[row][column]`, used as
 * Q(t) = [t³ t² t 1] · M · G, where G stacks the 4 geometry vectors as rows.
 */

/** A writable point or vector (length = the dimension, usually 2 or 3). */
export type Vec = number[];

/** A read-only point or vector. */
export type ReadonlyVec = ArrayLike<number>;

/** A read-only 4×4 matrix, row-major as printed in the lecture. */
export type Matrix4 = readonly (readonly number[])[];

/**
 * A square matrix, row-major (`M[row][column]`), acting on column vectors: p′ = M·p. The homogeneous
 * transforms are 3×3 (2D) and 4×4 (3D); see src/core/matrix.ts.
 */
export type Matrix = number[][];

/** A read-only square matrix, row-major. */
export type ReadonlyMatrix = readonly (readonly number[])[];

/** The derivative orders a cubic has that are not identically zero. */
export type DerivativeOrder = 1 | 2 | 3;

/** What `Spline.sampleInto` samples: 0 the point itself, 1–3 a derivative. */
export type SampleOrder = 0 | DerivativeOrder;

/** A typed array `Spline.sampleInto` can fill. */
export type SampleBuffer = Float32Array | Float64Array;
