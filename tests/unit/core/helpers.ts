import fc from 'fast-check';

import { seededRandom } from '../../../src/core';

export { prop } from '../property';

/** Shared test helpers (not a test file). Independent reference formulas live in the tests themselves. */

/** A coordinate in the lecture's view range. */
export const coord = fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true });

/** A point of the given dimension. */
export const point = (dim: number) => fc.array(coord, { minLength: dim, maxLength: dim });

/** A list of `min`…`max` points of one dimension. */
export const points = (dim: number, min: number, max = min) => fc.array(point(dim), { minLength: min, maxLength: max });

/** A parameter in [0, 1]. */
export const unit = fc.double({ min: 0, max: 1, noNaN: true });

/** Smallest distance between consecutive points (to keep non-uniform parametrisations well conditioned). */
export function minGap(ps: number[][]): number {
  let m = Infinity;
  for (let i = 1; i < ps.length; i++) m = Math.min(m, Math.hypot(...ps[i].map((x, j) => x - ps[i - 1][j])));
  return m;
}

/** Smallest distance between any two of the points. */
export function minPairDistance(ps: number[][]): number {
  let m = Infinity;
  for (let i = 0; i < ps.length; i++) {
    for (let k = i + 1; k < ps.length; k++) m = Math.min(m, Math.hypot(...ps[i].map((x, j) => x - ps[k][j])));
  }
  return m;
}

/** a·(1 − s) + b·s, component-wise (test-only reference). */
export function mix(a: readonly number[], b: readonly number[], s: number): number[] {
  return a.map((x, j) => x * (1 - s) + b[j] * s);
}

export function add(...vs: (readonly number[])[]): number[] {
  return vs[0].map((_, j) => vs.reduce((s, v) => s + v[j], 0));
}

export function scale(v: readonly number[], k: number): number[] {
  return v.map((x) => x * k);
}

export function sub(a: readonly number[], b: readonly number[]): number[] {
  return a.map((x, j) => x - b[j]);
}

export function norm(v: readonly number[]): number {
  return Math.hypot(...v);
}

/** n random points in [−10, 10]^dim from a seed. */
export function randomPoints(seed: number, n: number, dim: number): number[][] {
  const r = seededRandom(seed);
  return Array.from({ length: n }, () => Array.from({ length: dim }, () => 20 * r() - 10));
}
