import type { ReadonlyVec } from './types';

/** Small internal vector helpers (dimension-generic, no allocation). */

/** Euclidean length |v|. */
export function lengthOf(v: ReadonlyVec): number {
  let s = 0;
  for (let j = 0; j < v.length; j++) s += v[j] * v[j];
  return Math.sqrt(s);
}

/** Euclidean distance |a − b|. */
export function distance(a: ReadonlyVec, b: ReadonlyVec): number {
  let s = 0;
  for (let j = 0; j < a.length; j++) {
    const d = a[j] - b[j];
    s += d * d;
  }
  return Math.sqrt(s);
}

/** Dot product a · b. */
export function dot(a: ReadonlyVec, b: ReadonlyVec): number {
  let s = 0;
  for (let j = 0; j < a.length; j++) s += a[j] * b[j];
  return s;
}
