import { EPSILON } from './epsilon';
import type { Matrix, ReadonlyMatrix, ReadonlyVec } from './types';
import { assertFinite, assertMatrix, assertOutMatrix, assertVector } from './validate';

/**
 * Homogeneous transformation matrices of the lecture's "Modeling with Transformations".
 *
 * Convention: matrices are ROW-MAJOR `number[][]` (`M[row][column]`, printed as in the lecture) and act on
 * COLUMN vectors: p′ = M·p with p = [x, y, 1]ᵀ (2D, 3×3) or [x, y, z, 1]ᵀ (3D, 4×4). So the matrix written
 * rightmost acts first: `multiply(T, R)` applied to p is T·(R·p) — rotate, then translate. Angles are in
 * radians, counter-clockwise for θ > 0 (2D; in 3D counter-clockwise looking down the axis towards the origin,
 * the right-hand rule).
 *
 * three.js stores matrices column-major (`Matrix4.elements`); the conversion happens at the render boundary
 * (src/render/matrix.ts), never here.
 *
 * The allocating functions return fresh matrices; each has an allocation-free `…Into(out, …)` twin for
 * the render loop (gl-matrix style: writes into `out` and returns it; `out` may alias an input).
 */

/** The n × n identity matrix (n = 3 for 2D, 4 for 3D). */
export function identity(n: number): Matrix {
  if (!Number.isInteger(n) || n < 1 || n > 16) throw new RangeError(`n must be an integer in [1, 16], got ${n}`);
  return identityInto(empty(n));
}

/** out ← I (of out's size). */
export function identityInto(out: Matrix): Matrix {
  const n = out.length;
  for (let r = 0; r < n; r++) {
    const row = out[r];
    for (let c = 0; c < n; c++) row[c] = r === c ? 1 : 0;
  }
  return out;
}

/** A copy of M. */
export function copyMatrix(M: ReadonlyMatrix): Matrix {
  return copyMatrixInto(empty(assertMatrix('M', M)), M);
}

/** out ← M (same size). */
export function copyMatrixInto(out: Matrix, M: ReadonlyMatrix): Matrix {
  const n = assertMatrix('M', M);
  assertOutMatrix(out, n);
  for (let r = 0; r < n; r++) for (let c = 0; c < n; c++) out[r][c] = M[r][c];
  return out;
}

// ---- 2D (3 × 3) ------------------------------------------------------------------------------------

/** T(x, y): translation by (x, y). */
export function translate2(x: number, y: number): Matrix {
  return translate2Into(empty(3), x, y);
}

export function translate2Into(out: Matrix, x: number, y: number): Matrix {
  assertOutMatrix(out, 3);
  assertFinite('x', x);
  assertFinite('y', y);
  return set3(out, 1, 0, x, 0, 1, y);
}

/** R(θ): rotation by θ radians about the origin, counter-clockwise for θ > 0. */
export function rotate2(theta: number): Matrix {
  return rotate2Into(empty(3), theta);
}

export function rotate2Into(out: Matrix, theta: number): Matrix {
  assertOutMatrix(out, 3);
  assertFinite('theta', theta);
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  return set3(out, c, -s, 0, s, c, 0);
}

/** S(sx, sy): scaling about the origin. */
export function scale2(sx: number, sy: number): Matrix {
  return scale2Into(empty(3), sx, sy);
}

export function scale2Into(out: Matrix, sx: number, sy: number): Matrix {
  assertOutMatrix(out, 3);
  assertFinite('sx', sx);
  assertFinite('sy', sy);
  return set3(out, sx, 0, 0, 0, sy, 0);
}

// ---- 3D (4 × 4) ------------------------------------------------------------------------------------

/** T(x, y, z): translation by (x, y, z). */
export function translate3(x: number, y: number, z: number): Matrix {
  return translate3Into(empty(4), x, y, z);
}

export function translate3Into(out: Matrix, x: number, y: number, z: number): Matrix {
  assertOutMatrix(out, 4);
  assertFinite('x', x);
  assertFinite('y', y);
  assertFinite('z', z);
  return set4(out, 1, 0, 0, x, 0, 1, 0, y, 0, 0, 1, z);
}

/** Rotation by θ about the x axis (y turns towards z for θ > 0). */
export function rotateX(theta: number): Matrix {
  return rotateXInto(empty(4), theta);
}

export function rotateXInto(out: Matrix, theta: number): Matrix {
  assertOutMatrix(out, 4);
  assertFinite('theta', theta);
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  return set4(out, 1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0);
}

/** Rotation by θ about the y axis (z turns towards x for θ > 0). */
export function rotateY(theta: number): Matrix {
  return rotateYInto(empty(4), theta);
}

export function rotateYInto(out: Matrix, theta: number): Matrix {
  assertOutMatrix(out, 4);
  assertFinite('theta', theta);
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  return set4(out, c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0);
}

/** Rotation by θ about the z axis (x turns towards y for θ > 0; the 2D rotation of the xy plane). */
export function rotateZ(theta: number): Matrix {
  return rotateZInto(empty(4), theta);
}

export function rotateZInto(out: Matrix, theta: number): Matrix {
  assertOutMatrix(out, 4);
  assertFinite('theta', theta);
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  return set4(out, c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0);
}

/**
 * Rotation by θ about an axis through the origin (any length but zero; it is normalised), right-handed:
 * Rodrigues' formula R = cos θ·I + sin θ·[u]ₓ + (1 − cos θ)·u uᵀ.
 */
export function rotateAxis(axis: ReadonlyVec, theta: number): Matrix {
  return rotateAxisInto(empty(4), axis, theta);
}

export function rotateAxisInto(out: Matrix, axis: ReadonlyVec, theta: number): Matrix {
  assertOutMatrix(out, 4);
  assertVector('axis', axis, 3);
  assertFinite('theta', theta);
  const len = Math.hypot(axis[0], axis[1], axis[2]);
  if (len < EPSILON) throw new RangeError('axis must not be the zero vector (a rotation needs a direction)');
  const x = axis[0] / len;
  const y = axis[1] / len;
  const z = axis[2] / len;
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  const k = 1 - c;
  return set4(
    out,
    c + x * x * k, x * y * k - z * s, x * z * k + y * s, 0,
    y * x * k + z * s, c + y * y * k, y * z * k - x * s, 0,
    z * x * k - y * s, z * y * k + x * s, c + z * z * k, 0,
  );
}

/** S(sx, sy, sz): scaling about the origin. */
export function scale3(sx: number, sy: number, sz: number): Matrix {
  return scale3Into(empty(4), sx, sy, sz);
}

export function scale3Into(out: Matrix, sx: number, sy: number, sz: number): Matrix {
  assertOutMatrix(out, 4);
  assertFinite('sx', sx);
  assertFinite('sy', sy);
  assertFinite('sz', sz);
  return set4(out, sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, sz, 0);
}

// ---- Products, points, inverses ----------------------------------------------------------------------

/**
 * The product m₀·m₁·…·mₖ, left to right: `multiply(A, B)` applied to p is A·(B·p), so the rightmost
 * matrix acts first (the lecture's T(S)·R(−β)·T(−b)… reads right to left). All of one size.
 */
export function multiply(...ms: ReadonlyMatrix[]): Matrix {
  if (ms.length < 1) throw new RangeError('ms must hold at least 1 matrix, got 0');
  const n = assertMatrix('ms[0]', ms[0]);
  for (let i = 1; i < ms.length; i++) {
    const m = assertMatrix(`ms[${i}]`, ms[i]);
    if (m !== n) throw new RangeError(`ms[${i}] must be ${n}×${n} like ms[0], got ${m}×${m}`);
  }
  const out = copyMatrix(ms[0]);
  for (let i = 1; i < ms.length; i++) multiplyInto(out, out, ms[i]);
  return out;
}

/** out ← A·B. `out` may be A or B (every entry is read before any is written). */
export function multiplyInto(out: Matrix, A: ReadonlyMatrix, B: ReadonlyMatrix): Matrix {
  const n = assertMatrix('A', A);
  const m = assertMatrix('B', B);
  if (m !== n) throw new RangeError(`B must be ${n}×${n} like A, got ${m}×${m}`);
  assertOutMatrix(out, n);
  if (n === 3) return multiply3(out, A, B);
  if (n === 4) return multiply4(out, A, B);
  const t = scratch(n * n);
  for (let r = 0; r < n; r++) {
    const row = A[r];
    for (let c = 0; c < n; c++) {
      let s = 0;
      for (let k = 0; k < n; k++) s += row[k] * B[k][c];
      t[r * n + c] = s;
    }
  }
  for (let r = 0; r < n; r++) for (let c = 0; c < n; c++) out[r][c] = t[r * n + c];
  return out;
}

/** The 3×3 product written out (the 2D render loop's case). */
function multiply3(out: Matrix, A: ReadonlyMatrix, B: ReadonlyMatrix): Matrix {
  const a0 = A[0], a1 = A[1], a2 = A[2], b0 = B[0], b1 = B[1], b2 = B[2];
  const a00 = a0[0], a01 = a0[1], a02 = a0[2], a10 = a1[0], a11 = a1[1], a12 = a1[2], a20 = a2[0], a21 = a2[1], a22 = a2[2];
  const b00 = b0[0], b01 = b0[1], b02 = b0[2], b10 = b1[0], b11 = b1[1], b12 = b1[2], b20 = b2[0], b21 = b2[1], b22 = b2[2];
  const o0 = out[0], o1 = out[1], o2 = out[2];
  o0[0] = a00 * b00 + a01 * b10 + a02 * b20; o0[1] = a00 * b01 + a01 * b11 + a02 * b21; o0[2] = a00 * b02 + a01 * b12 + a02 * b22;
  o1[0] = a10 * b00 + a11 * b10 + a12 * b20; o1[1] = a10 * b01 + a11 * b11 + a12 * b21; o1[2] = a10 * b02 + a11 * b12 + a12 * b22;
  o2[0] = a20 * b00 + a21 * b10 + a22 * b20; o2[1] = a20 * b01 + a21 * b11 + a22 * b21; o2[2] = a20 * b02 + a21 * b12 + a22 * b22;
  return out;
}

/** The 4×4 product written out (the 3D render loop's case). */
function multiply4(out: Matrix, A: ReadonlyMatrix, B: ReadonlyMatrix): Matrix {
  const t = scratch(16);
  for (let r = 0; r < 4; r++) {
    const a = A[r];
    const x = a[0], y = a[1], z = a[2], w = a[3];
    for (let c = 0; c < 4; c++) t[r * 4 + c] = x * B[0][c] + y * B[1][c] + z * B[2][c] + w * B[3][c];
  }
  for (let r = 0; r < 4; r++) {
    const o = out[r];
    o[0] = t[r * 4]; o[1] = t[r * 4 + 1]; o[2] = t[r * 4 + 2]; o[3] = t[r * 4 + 3];
  }
  return out;
}

/**
 * M·p for a point p: a 3×3 with a 2D point or a 4×4 with a 3D point, in homogeneous coordinates
 * (p extended by w = 1, the result divided by its w, which is 1 for every affine matrix).
 */
export function applyToPoint(M: ReadonlyMatrix, p: ReadonlyVec): number[] {
  return applyToPointInto(new Array<number>(p.length).fill(0), M, p);
}

/** out ← M·p (see `applyToPoint`); `out` may be p. */
export function applyToPointInto(out: number[], M: ReadonlyMatrix, p: ReadonlyVec): number[] {
  const n = assertMatrix('M', M);
  assertVector('p', p, n - 1);
  if (out.length < n - 1) throw new RangeError(`out must have ${n - 1} components, got ${out.length}`);
  const last = M[n - 1];
  let w = last[n - 1];
  for (let k = 0; k < n - 1; k++) w += last[k] * p[k];
  if (Math.abs(w) < EPSILON) throw new RangeError('M maps p to a point at infinity (w = 0)');
  // Every component goes to scratch before any is written (out may alias p).
  const t = scratch(n);
  const x = p[0];
  const y = p[1];
  const z = n === 4 ? p[2] : 0;
  for (let r = 0; r < n - 1; r++) {
    const row = M[r];
    const v = n === 3 ? row[0] * x + row[1] * y + row[2] : n === 4 ? row[0] * x + row[1] * y + row[2] * z + row[3] : generalRow(row, p);
    t[r] = v / w;
  }
  for (let r = 0; r < n - 1; r++) out[r] = t[r];
  return out;
}

/** M⁻¹. Throws a RangeError when M is singular (a zero scale, for instance). */
export function invert(M: ReadonlyMatrix): Matrix {
  const n = assertMatrix('M', M);
  return invertInto(empty(n), M);
}

/**
 * out ← M⁻¹ by Gauss–Jordan elimination with partial pivoting (works for any size; exact enough for the
 * well-conditioned transforms of the lecture). `out` may be M. A pivot below EPSILON times the largest
 * entry of M means M is singular: RangeError, and `out` is left untouched.
 */
export function invertInto(out: Matrix, M: ReadonlyMatrix): Matrix {
  const n = assertMatrix('M', M);
  assertOutMatrix(out, n);
  const w = 2 * n;
  const t = scratch(n * w);
  let largest = 0;
  for (let r = 0; r < n; r++) {
    for (let c = 0; c < n; c++) {
      t[r * w + c] = M[r][c];
      t[r * w + n + c] = r === c ? 1 : 0;
      largest = Math.max(largest, Math.abs(M[r][c]));
    }
  }
  for (let col = 0; col < n; col++) {
    let pivot = col;
    for (let r = col + 1; r < n; r++) if (Math.abs(t[r * w + col]) > Math.abs(t[pivot * w + col])) pivot = r;
    const pv = t[pivot * w + col];
    if (!(Math.abs(pv) > EPSILON * largest)) throw new RangeError('M is singular (not invertible): is a scale zero?');
    if (pivot !== col) {
      for (let c = 0; c < w; c++) {
        const x = t[col * w + c];
        t[col * w + c] = t[pivot * w + c];
        t[pivot * w + c] = x;
      }
    }
    for (let c = 0; c < w; c++) t[col * w + c] /= pv;
    for (let r = 0; r < n; r++) {
      if (r === col) continue;
      const f = t[r * w + col];
      if (f === 0) continue;
      for (let c = 0; c < w; c++) t[r * w + c] -= f * t[col * w + c];
    }
  }
  for (let r = 0; r < n; r++) for (let c = 0; c < n; c++) out[r][c] = t[r * w + n + c];
  return out;
}

// ---- Internals ---------------------------------------------------------------------------------------

/**
 * A fresh n×n zero matrix whose rows are packed arrays of doubles (V8's PACKED_DOUBLE_ELEMENTS): every
 * matrix the core makes has the same element kind, so the products' property accesses stay monomorphic
 * (mixing holey, small-integer and double rows made a chain of products ~10× slower).
 */
function empty(n: number): Matrix {
  const rows: number[][] = [];
  for (let r = 0; r < n; r++) {
    const row: number[] = [];
    for (let c = 0; c < n; c++) row.push(0.5);
    for (let c = 0; c < n; c++) row[c] = 0;
    rows.push(row);
  }
  return rows;
}

function set3(out: Matrix, m00: number, m01: number, m02: number, m10: number, m11: number, m12: number): Matrix {
  const r0 = out[0], r1 = out[1], r2 = out[2];
  r0[0] = m00; r0[1] = m01; r0[2] = m02;
  r1[0] = m10; r1[1] = m11; r1[2] = m12;
  r2[0] = 0; r2[1] = 0; r2[2] = 1;
  return out;
}

function set4(
  out: Matrix,
  m00: number, m01: number, m02: number, m03: number,
  m10: number, m11: number, m12: number, m13: number,
  m20: number, m21: number, m22: number, m23: number,
): Matrix {
  const r0 = out[0], r1 = out[1], r2 = out[2], r3 = out[3];
  r0[0] = m00; r0[1] = m01; r0[2] = m02; r0[3] = m03;
  r1[0] = m10; r1[1] = m11; r1[2] = m12; r1[3] = m13;
  r2[0] = m20; r2[1] = m21; r2[2] = m22; r2[3] = m23;
  r3[0] = 0; r3[1] = 0; r3[2] = 0; r3[3] = 1;
  return out;
}

function generalRow(row: readonly number[], p: ReadonlyVec): number {
  const n = row.length;
  let s = row[n - 1];
  for (let k = 0; k < n - 1; k++) s += row[k] * p[k];
  return s;
}

/** One growing scratch buffer for products and eliminations (the core is single-threaded). */
let SCRATCH = new Float64Array(32);
function scratch(size: number): Float64Array {
  if (SCRATCH.length < size) SCRATCH = new Float64Array(size);
  return SCRATCH;
}
