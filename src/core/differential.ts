import { EPSILON } from './epsilon';
import type { ReadonlyVec } from './types';
import { assertVector } from './validate';

/**
 * Curvature κ = |Q' × Q''| / |Q'|³ from the first two derivatives (any parametrisation), computed as
 * |Q''⊥| / |Q'|² with Q''⊥ the part of Q'' perpendicular to Q' (the same value in any dimension, and
 * better conditioned than the Lagrange identity |Q'|²|Q''|² − (Q'·Q'')²). Unsigned. A stationary point (|Q'| ≤ EPSILON) has no defined curvature: returns 0.
 */
export function curvature(d1: ReadonlyVec, d2: ReadonlyVec): number {
  const dim = assertVector('d1', d1);
  assertVector('d2', d2, dim);
  let s11 = 0, s12 = 0;
  for (let j = 0; j < dim; j++) {
    s11 += d1[j] * d1[j];
    s12 += d1[j] * d2[j];
  }
  if (Math.sqrt(s11) <= EPSILON) return 0;
  const k = s12 / s11;
  let perp = 0;
  for (let j = 0; j < dim; j++) perp += (d2[j] - k * d1[j]) ** 2;
  return Math.sqrt(perp) / s11;
}

/**
 * Torsion τ = ((Q' × Q'') · Q''') / |Q' × Q''|² from the first three derivatives, for 3D curves
 * (2D curves are planar: 0). Where Q' and Q'' are parallel (|Q' × Q''| ≤ EPSILON · max(1, |Q'||Q''|),
 * a straight piece or a stationary point) torsion is undefined: returns 0.
 */
export function torsion(d1: ReadonlyVec, d2: ReadonlyVec, d3: ReadonlyVec): number {
  const dim = assertVector('d1', d1);
  assertVector('d2', d2, dim);
  assertVector('d3', d3, dim);
  if (dim === 2) return 0;
  if (dim !== 3) throw new RangeError(`d1 must have 2 or 3 components for torsion, got ${dim}`);
  const bx = d1[1] * d2[2] - d1[2] * d2[1];
  const by = d1[2] * d2[0] - d1[0] * d2[2];
  const bz = d1[0] * d2[1] - d1[1] * d2[0];
  const b2 = bx * bx + by * by + bz * bz;
  const l1 = Math.sqrt(d1[0] ** 2 + d1[1] ** 2 + d1[2] ** 2), l2 = Math.sqrt(d2[0] ** 2 + d2[1] ** 2 + d2[2] ** 2);
  if (Math.sqrt(b2) <= EPSILON * Math.max(1, l1 * l2)) return 0;
  return (bx * d3[0] + by * d3[1] + bz * d3[2]) / b2;
}

/**
 * The curvature vector κ·N = Q''⊥ / |Q'|² from the first two derivatives (any parametrisation, any
 * dimension): it points from the curve towards the centre of curvature and its length is the curvature
 * (|κN| = curvature(d1, d2)); Q''⊥ is the part of Q'' perpendicular to Q'. A stationary point
 * (|Q'| ≤ EPSILON) has none: the zero vector. out may alias d1 or d2.
 */
export function curvatureVector(d1: ReadonlyVec, d2: ReadonlyVec, out?: number[]): number[] {
  const dim = assertVector('d1', d1);
  assertVector('d2', d2, dim);
  const o = out ?? new Array<number>(dim).fill(0);
  let s11 = 0, s12 = 0;
  for (let j = 0; j < dim; j++) {
    s11 += d1[j] * d1[j];
    s12 += d1[j] * d2[j];
  }
  if (Math.sqrt(s11) <= EPSILON) {
    for (let j = 0; j < dim; j++) o[j] = 0;
    return o;
  }
  const k = s12 / s11;
  // Component by component, each reading only its own d1[j], d2[j]: safe when out is d1 or d2.
  for (let j = 0; j < dim; j++) o[j] = (d2[j] - k * d1[j]) / s11;
  return o;
}
