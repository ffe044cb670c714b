import { identity, multiplyInto, translate3Into } from './matrix';
import { localMatrixInto, type SceneNode } from './scene-graph';
import type { Matrix, ReadonlyMatrix, ReadonlyVec } from './types';
import { assertOutMatrix, assertVector } from './validate';

/**
 * The lecture's "Modeling with Transformations" and "Model → World": the order in which an object's
 * translate, rotate and scale are combined, and the two ways of moving a model's parts into the world
 * (each part relative to the origin, or each part relative to its parent). 4×4 matrices, row-major,
 * acting on column vectors (p′ = M·p, src/core/matrix.ts): in a product the rightmost factor acts first.
 */

/** 'TRS': M = T·R·S (scale, then rotate, then translate); 'RTS': M = R·T·S (the translation is rotated too). */
export type TransformOrder = 'TRS' | 'RTS';

/**
 * out ← T(t)·R·S(s) or R·T(t)·S(s), R = Rx(r₀)·Ry(r₁)·Rz(r₂) (radians), in closed form: both orders share the
 * block R·S; T·R·S keeps t as the translation column, R·T·S has R·t there. No allocation.
 */
export function transformMatrixInto(out: Matrix, order: TransformOrder, t: ReadonlyVec, r: ReadonlyVec, s: ReadonlyVec): Matrix {
  if (order !== 'TRS' && order !== 'RTS') throw new RangeError(`order must be 'TRS' or 'RTS', got ${String(order)}`);
  localMatrixInto(out, t, r, s);
  if (order === 'RTS') {
    // R·S's columns are R's scaled by s, so R·t = Σ_j column_j · t_j / s_j would divide by a zero scale:
    // take R from the angles again instead.
    const cx = Math.cos(r[0]), sx = Math.sin(r[0]);
    const cy = Math.cos(r[1]), sy = Math.sin(r[1]);
    const cz = Math.cos(r[2]), sz = Math.sin(r[2]);
    const x = t[0], y = t[1], z = t[2];
    out[0][3] = cy * cz * x - cy * sz * y + sy * z;
    out[1][3] = (sx * sy * cz + cx * sz) * x + (-sx * sy * sz + cx * cz) * y - sx * cy * z;
    out[2][3] = (-cx * sy * cz + sx * sz) * x + (cx * sy * sz + sx * cz) * y + cx * cy * z;
  }
  return out;
}

/** How a part is moved from the model into the world. */
export type RelativeTo = 'origin' | 'parent';

/** One part's move: a translation and a rotation (Euler x, y, z in radians) about its own joint, in its own axes. */
export interface PartMove {
  readonly translate?: ReadonlyVec;
  readonly rotate?: ReadonlyVec;
}

/**
 * Every node's world matrix after moving the parts (keyed by name; matrices already in `out` are
 * overwritten in place, so a drag allocates nothing after the first call). With L a node's local matrix,
 * W⁰ its rest world matrix (W⁰ = W⁰_parent·L), T(t) and R its move:
 *
 * - 'origin' — each part is transformed independently relative to the origin: W = T(t)·W⁰·R. Moving the
 *   base moves only the base ("translate base by (5, 0, 0)" has to be repeated for every part), and
 *   rotating the lower arm leaves its descendants where they were.
 * - 'parent' — every part relative to its parent: W = W_parent·T(t)·L·R, t in the parent's axes. Moving
 *   the base moves its descendants; rotating the lower arm swings them round with it.
 *
 * With no moves both give the rest pose W⁰.
 */
export function movedWorldsInto(
  out: Map<string, Matrix>,
  root: SceneNode,
  moves: Readonly<Record<string, PartMove | undefined>>,
  relativeTo: RelativeTo,
): Map<string, Matrix> {
  if (relativeTo !== 'origin' && relativeTo !== 'parent') throw new RangeError(`relativeTo must be 'origin' or 'parent', got ${String(relativeTo)}`);
  if (moves == null || typeof moves !== 'object') throw new RangeError('moves must be an object of part moves keyed by node name');
  visitMoved(out, root, moves, relativeTo, IDENTITY, IDENTITY, 0);
  return out;
}

function visitMoved(
  out: Map<string, Matrix>,
  node: SceneNode,
  moves: Readonly<Record<string, PartMove | undefined>>,
  relativeTo: RelativeTo,
  restParent: ReadonlyMatrix,
  movedParent: ReadonlyMatrix,
  depth: number,
): void {
  let W = out.get(node.name);
  if (!W) {
    W = identity(4);
    out.set(node.name, W);
  } else assertOutMatrix(W, 4);
  while (REST.length <= depth) REST.push(identity(4));
  const rest = multiplyInto(REST[depth], restParent, node.local);
  const move = moves[node.name];
  const t = move?.translate ?? ZERO;
  const r = move?.rotate ?? ZERO;
  assertVector(`moves.${node.name}.translate`, t, 3);
  assertVector(`moves.${node.name}.rotate`, r, 3);
  localMatrixInto(ROT, ZERO, r, ONE);
  translate3Into(MOVE, t[0], t[1], t[2]);
  if (relativeTo === 'origin') {
    multiplyInto(TMP, rest, ROT);
    multiplyInto(W, MOVE, TMP);
  } else {
    multiplyInto(TMP, node.local, ROT);
    multiplyInto(TMP2, MOVE, TMP);
    multiplyInto(W, movedParent, TMP2);
  }
  const children = node.children;
  for (let i = 0; i < children.length; i++) visitMoved(out, children[i], moves, relativeTo, rest, W, depth + 1);
}

const ZERO: ReadonlyVec = [0, 0, 0];
const ONE: ReadonlyVec = [1, 1, 1];
const IDENTITY: ReadonlyMatrix = identity(4);
/** Rest world matrices per depth of the walk (a parent's stays valid while its children are visited). */
const REST: Matrix[] = [];
const ROT = identity(4);
const MOVE = identity(4);
const TMP = identity(4);
const TMP2 = identity(4);
