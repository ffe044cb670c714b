import type { Matrix4 } from './types';

/**
 * The one input validator of the core. Every public function checks its arguments through these
 * helpers, so bad input always throws a `RangeError` whose message starts with the argument's name
 * (e.g. "points[2] must have 3 components, got 2").
 */

function describe(x: unknown): string {
  if (typeof x === 'number') return String(x);
  if (x === null) return 'null';
  if (Array.isArray(x)) return `an array of length ${x.length}`;
  return typeof x;
}

/** Throws unless x is a finite number. */
export function assertFinite(name: string, x: unknown): asserts x is number {
  if (typeof x !== 'number' || !Number.isFinite(x)) {
    throw new RangeError(`${name} must be a finite number, got ${describe(x)}`);
  }
}

/** Throws unless n is an integer in [min, max]. */
export function assertInteger(name: string, n: unknown, min: number, max = Number.MAX_SAFE_INTEGER): asserts n is number {
  if (typeof n !== 'number' || !Number.isInteger(n) || n < min || n > max) {
    const range = max === Number.MAX_SAFE_INTEGER ? `≥ ${min}` : `in [${min}, ${max}]`;
    throw new RangeError(`${name} must be an integer ${range}, got ${describe(n)}`);
  }
}

/** Throws unless order is 1, 2 or 3 (the derivatives of a cubic that are not identically 0). */
export function assertOrder(name: string, order: unknown): asserts order is 1 | 2 | 3 {
  if (order !== 1 && order !== 2 && order !== 3) {
    throw new RangeError(`${name} must be 1, 2 or 3, got ${describe(order)}`);
  }
}

/**
 * Throws unless v is an array-like of finite numbers, of length `dimension` if given (else ≥ 1).
 * Returns the dimension.
 */
export function assertVector(name: string, v: unknown, dimension?: number): number {
  if (v == null || typeof v !== 'object' || typeof (v as ArrayLike<number>).length !== 'number') {
    throw new RangeError(`${name} must be an array of numbers, got ${describe(v)}`);
  }
  const vec = v as ArrayLike<unknown>;
  const n = vec.length;
  if (dimension === undefined ? n < 1 : n !== dimension) {
    const want = dimension === undefined ? 'at least 1' : String(dimension);
    throw new RangeError(`${name} must have ${want} components, got ${n}`);
  }
  for (let j = 0; j < n; j++) {
    const x = vec[j];
    if (typeof x !== 'number' || !Number.isFinite(x)) {
      throw new RangeError(`${name}[${j}] must be a finite number, got ${describe(x)}`);
    }
  }
  return n;
}

/**
 * Throws unless points is a list of `minCount`…`maxCount` vectors of one common dimension (or of
 * `dimension`, if given). Returns the dimension.
 */
export function assertPoints(
  name: string,
  points: unknown,
  minCount: number,
  maxCount = Number.MAX_SAFE_INTEGER,
  dimension?: number,
): number {
  if (points == null || typeof points !== 'object' || typeof (points as ArrayLike<unknown>).length !== 'number') {
    throw new RangeError(`${name} must be an array of points, got ${describe(points)}`);
  }
  const list = points as ArrayLike<unknown>;
  const n = list.length;
  if (n < minCount || n > maxCount) {
    const want = minCount === maxCount ? `exactly ${minCount}` : maxCount === Number.MAX_SAFE_INTEGER ? `at least ${minCount}` : `${minCount} to ${maxCount}`;
    throw new RangeError(`${name} must have ${want} points, got ${n}`);
  }
  let dim = dimension;
  for (let i = 0; i < n; i++) dim = assertVector(`${name}[${i}]`, list[i], dim);
  return dim ?? 0;
}

/** Throws unless M is a 4×4 array of finite numbers. */
export function assertMatrix4(name: string, M: unknown): asserts M is Matrix4 {
  if (!Array.isArray(M) || M.length !== 4) {
    throw new RangeError(`${name} must be a 4×4 matrix (4 rows), got ${describe(M)}`);
  }
  for (let r = 0; r < 4; r++) assertVector(`${name}[${r}]`, M[r], 4);
}

/**
 * Throws unless M is a square n×n array of finite numbers (of size `size` if given, else 1…16). Returns n.
 */
export function assertMatrix(name: string, M: unknown, size?: number): number {
  // Fast path without building any message (this runs per matrix product in render loops).
  if (Array.isArray(M) && M.length >= 1 && M.length <= 16 && (size === undefined || M.length === size)) {
    const n = M.length;
    let ok = true;
    for (let r = 0; r < n && ok; r++) {
      const row = M[r];
      if (!Array.isArray(row) || row.length !== n) ok = false;
      else for (let c = 0; c < n; c++) if (!Number.isFinite(row[c])) { ok = false; break; }
    }
    if (ok) return n;
  }
  if (!Array.isArray(M) || M.length < 1 || M.length > 16 || (size !== undefined && M.length !== size)) {
    const want = size === undefined ? 'a square matrix (1 to 16 rows)' : `a ${size}×${size} matrix (${size} rows)`;
    throw new RangeError(`${name} must be ${want}, got ${describe(M)}`);
  }
  const n = M.length;
  for (let r = 0; r < n; r++) assertVector(`${name}[${r}]`, M[r], n);
  return n;
}

/** Throws unless `out` is an n×n array of arrays (an output: its contents are overwritten, so not checked). */
export function assertOutMatrix(out: unknown, n: number): asserts out is number[][] {
  let ok = Array.isArray(out) && out.length === n;
  for (let r = 0; ok && r < n; r++) {
    const row = (out as unknown[])[r];
    ok = Array.isArray(row) && row.length === n;
  }
  if (!ok) throw new RangeError(`out must be a ${n}×${n} matrix (an array of ${n} rows of ${n} numbers)`);
}

/** Throws unless out is a typed array with room for `count` numbers. */
export function assertBuffer(name: string, out: unknown, count: number): void {
  if (!(out instanceof Float32Array || out instanceof Float64Array)) {
    throw new RangeError(`${name} must be a Float32Array or Float64Array, got ${describe(out)}`);
  }
  if (out.length < count) {
    throw new RangeError(`${name} must have room for ${count} numbers, got length ${out.length}`);
  }
}

/** t clamped to [0, 1]: single-segment curves are defined on 0 ≤ t ≤ 1 only (see the lecture). */
export function clamp01(t: number): number {
  return t < 0 ? 0 : t > 1 ? 1 : t;
}

/** A fresh zero vector (only used when the caller gave no `out`). */
export function zeros(dimension: number): number[] {
  return new Array<number>(dimension).fill(0);
}

/** Throws unless options is an object (the options bag of a constructor). */
export function assertOptions(options: unknown): void {
  if (options === null || typeof options !== 'object') {
    throw new RangeError(`options must be an object, got ${options === null ? 'null' : typeof options}`);
  }
}

/** An optional boolean option: false when absent; throws on anything but a boolean. */
export function readBoolean(name: string, value: unknown): boolean {
  if (value === undefined) return false;
  if (typeof value !== 'boolean') throw new RangeError(`${name} must be a boolean, got ${typeof value}`);
  return value;
}
