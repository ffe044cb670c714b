import { solveLinearSystem, type LinearSolution } from './linear-system';
import type { ReadonlyVec } from './types';
import { assertFinite, assertPoints, assertVector, zeros } from './validate';

/**
 * "Four constraints determine a cubic": Q(t) = a t³ + b t² + c t + d has four vector unknowns, and each
 * constraint is one linear equation in them — a point Q(tₖ) = value, or a tangent Q'(tₖ) = value. The
 * unknowns are ordered [a, b, c, d], the columns of the lecture's matrix [t³ t² t 1].
 */
export type CubicConstraintKind = 'point' | 'tangent';

export interface CubicConstraint {
  readonly kind: CubicConstraintKind;
  /** The parameter value the constraint holds at (any finite t; the curve is drawn on [0, 1]). */
  readonly t: number;
  /** Q(t) for a point, Q'(t) for a tangent (2 or 3 components; all constraints of a call alike). */
  readonly value: ReadonlyVec;
}

/**
 * The equation's row over [a, b, c, d]: [t³ t² t 1] for a point, its derivative [3t² 2t 1 0] for a
 * tangent. Writes into out (length 4) and returns it.
 */
export function cubicConstraintRow(kind: CubicConstraintKind, t: number, out?: number[]): number[] {
  assertFinite('t', t);
  if (kind !== 'point' && kind !== 'tangent') throw new RangeError(`kind must be 'point' or 'tangent', got ${String(kind)}`);
  const o = out ?? zeros(4);
  if (kind === 'point') {
    o[0] = t * t * t;
    o[1] = t * t;
    o[2] = t;
    o[3] = 1;
  } else {
    o[0] = 3 * t * t;
    o[1] = 2 * t;
    o[2] = 1;
    o[3] = 0;
  }
  return o;
}

/**
 * Solve for the cubic's coefficients from 1…4 constraints (more are accepted: a fifth is always
 * dependent). The result's `x` is [a, b, c, d] (each a vector) of the basic solution; with fewer than
 * four independent constraints `factor.free` names the unknowns left free and `factor.nullspace` the
 * directions of the family.
 */
export function solveCubicConstraints(constraints: readonly CubicConstraint[]): LinearSolution {
  if (!Array.isArray(constraints) || constraints.length < 1) throw new RangeError('constraints must be a non-empty array');
  const dim = assertPoints(
    'constraints[].value',
    constraints.map((c) => c.value),
    1,
  );
  const A = constraints.map((c, i) => {
    assertVector(`constraints[${i}].value`, c.value, dim);
    return cubicConstraintRow(c.kind, c.t);
  });
  return solveLinearSystem(
    A,
    constraints.map((c) => Array.from(c.value)),
  );
}
