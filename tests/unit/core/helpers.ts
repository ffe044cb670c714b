import fc from 'fast-check';

import { seededRandom } from '../../../src/core';

export { prop } from '../property';

/** Shared test helpers (not a test file). Independent reference formulas live in the tests themselves. */

const GRID = 2 ** 30;

/**
 * A number uniform in value on [min, max], both ends included (fast-check's integer bias hits them
 * now and then). Not fc.double: that draws uniformly among bit patterns, so in a range containing 0
 * nearly every draw is tiny or subnormal — only 0.65% of fc.double's draws in [0, 1] fall inside
 * (0.01, 0.99) — and a property about t would be checked at t ≈ 0 or 1 only.
 */
export const uniform = (min: number, max: number) => fc.integer({ min: 0, max: GRID }).map((k) => min + ((max - min) * k) / GRID);

/** A coordinate in the lecture's view range, uniform in value. */
export const coord = uniform(-10, 10);

/**
 * A coordinate in [−10, 10] drawn by fc.double, i.e. clustered at 0 (tiny, subnormal, ±0): for
 * robustness properties ("never NaN, whatever the points"), where near-coincident points are the point.
 */
export const wildCoord = fc.double({ min: -10, max: 10, noNaN: true, noDefaultInfinity: true });

/** A point of the given dimension (coordinates from `coord`, or the given arbitrary). */
export const point = (dim: number, c: fc.Arbitrary<number> = coord) => fc.array(c, { minLength: dim, maxLength: dim });

/** A list of `min`…`max` points of one dimension. */
export const points = (dim: number, min: number, max = min, c: fc.Arbitrary<number> = coord) =>
  fc.array(point(dim, c), { minLength: min, maxLength: max });

/** A parameter in [0, 1], uniform in value. */
export const unit = uniform(0, 1);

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

/** Row n of Pascal's triangle, C(n, 0 … n), by additions (independent of the library's multiplicative binomial). */
export function pascal(n: number): number[] {
  let row = [1];
  for (let k = 0; k < n; k++) row = [1, ...row.slice(1).map((x, i) => x + row[i]), 1];
  return row;
}
