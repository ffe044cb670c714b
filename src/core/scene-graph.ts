import { copyMatrixInto, identity, multiplyInto } from './matrix';
import type { Matrix, ReadonlyMatrix, ReadonlyVec } from './types';
import { assertOutMatrix, assertVector } from './validate';

/**
 * A scene graph (the lecture's "Hierarchical Transforms" and "Scene Graph"): every node has a name, local
 * translate / rotate / scale parameters with their matrix (relative to its parent), optional shapes to
 * draw in its frame, and children. 4×4 matrices, row-major, acting on column vectors (src/core/matrix.ts),
 * so a node's world matrix is parent · local.
 *
 * local = T(translate) · Rx(rx) · Ry(ry) · Rz(rz) · S(scale) — rotate is Euler angles in radians with
 * the same order as three.js's default 'XYZ' Euler (Object3D composes its matrix the same way), so z acts
 * first. Nodes are plain objects: change the parameters with `setNodePose`, which keeps `local` in step.
 */

export type Vec3 = [number, number, number];

/** An elementary object drawn in a node's frame (the lecture's boxes, cylinders, spheres). */
export interface PartShape {
  readonly kind: 'box' | 'cylinder' | 'sphere';
  /** Full extents along the node's x, y, z: a cylinder's axis is y (size [diameter, height, diameter]). */
  readonly size: readonly [number, number, number];
  /** Centre in the node's frame. */
  readonly center: readonly [number, number, number];
}

export interface SceneNode {
  /** Unique within its graph (the graph's events and world matrices are keyed by it). */
  readonly name: string;
  readonly translate: Vec3;
  /** Euler angles (x, y, z) in radians; R = Rx·Ry·Rz. */
  readonly rotate: Vec3;
  readonly scale: Vec3;
  /** T·R·S of the parameters above (kept in step by `setNodePose`). */
  readonly local: Matrix;
  readonly shapes: readonly PartShape[];
  readonly children: readonly SceneNode[];
}

/** A node's local parameters; missing ones keep their value (or default to 0, 0, 1 for a new node). */
export interface NodePose {
  readonly translate?: ReadonlyVec;
  readonly rotate?: ReadonlyVec;
  readonly scale?: ReadonlyVec;
}

export interface SceneNodeSpec extends NodePose {
  readonly name: string;
  readonly shapes?: readonly PartShape[];
  readonly children?: readonly SceneNode[];
}

/** A new node; its children's subtrees must not repeat a name (RangeError). */
export function sceneNode(spec: SceneNodeSpec): SceneNode {
  if (spec == null || typeof spec.name !== 'string' || spec.name === '') throw new RangeError('spec.name must be a non-empty string');
  const node: SceneNode = {
    name: spec.name,
    translate: [0, 0, 0],
    rotate: [0, 0, 0],
    scale: [1, 1, 1],
    local: identity(4),
    shapes: (spec.shapes ?? []).slice(),
    children: (spec.children ?? []).slice(),
  };
  setNodePose(node, spec);
  const seen = new Set<string>();
  for (const n of nodesOf(node)) {
    if (seen.has(n.name)) throw new RangeError(`spec.children must not repeat the name "${n.name}" (names identify nodes)`);
    seen.add(n.name);
  }
  return node;
}

/** Copy the given parameters into the node and recompute its local matrix (no allocation). */
export function setNodePose(node: SceneNode, pose: NodePose): SceneNode {
  if (pose.translate !== undefined) assertVector('pose.translate', pose.translate, 3);
  if (pose.rotate !== undefined) assertVector('pose.rotate', pose.rotate, 3);
  if (pose.scale !== undefined) assertVector('pose.scale', pose.scale, 3);
  for (let j = 0; j < 3; j++) {
    if (pose.translate) node.translate[j] = pose.translate[j];
    if (pose.rotate) node.rotate[j] = pose.rotate[j];
    if (pose.scale) node.scale[j] = pose.scale[j];
  }
  localMatrixInto(node.local, node.translate, node.rotate, node.scale);
  return node;
}

/**
 * out ← T(t)·Rx(r₀)·Ry(r₁)·Rz(r₂)·S(s), written out in closed form (no products, no allocation).
 * The transforms widget shows it factor by factor; three's Object3D.compose gives the same matrix.
 */
export function localMatrixInto(out: Matrix, t: ReadonlyVec, r: ReadonlyVec, s: ReadonlyVec): Matrix {
  assertOutMatrix(out, 4);
  assertVector('t', t, 3);
  assertVector('r', r, 3);
  assertVector('s', s, 3);
  const cx = Math.cos(r[0]), sx = Math.sin(r[0]);
  const cy = Math.cos(r[1]), sy = Math.sin(r[1]);
  const cz = Math.cos(r[2]), sz = Math.sin(r[2]);
  // Rx·Ry·Rz, row by row.
  const m00 = cy * cz, m01 = -cy * sz, m02 = sy;
  const m10 = sx * sy * cz + cx * sz, m11 = -sx * sy * sz + cx * cz, m12 = -sx * cy;
  const m20 = -cx * sy * cz + sx * sz, m21 = cx * sy * sz + sx * cz, m22 = cx * cy;
  const r0 = out[0], r1 = out[1], r2 = out[2], r3 = out[3];
  r0[0] = m00 * s[0]; r0[1] = m01 * s[1]; r0[2] = m02 * s[2]; r0[3] = t[0];
  r1[0] = m10 * s[0]; r1[1] = m11 * s[1]; r1[2] = m12 * s[2]; r1[3] = t[1];
  r2[0] = m20 * s[0]; r2[1] = m21 * s[1]; r2[2] = m22 * s[2]; r2[3] = t[2];
  r3[0] = 0; r3[1] = 0; r3[2] = 0; r3[3] = 1;
  return out;
}

/** Every node of the graph, depth first, parents before children (the traversal's draw order). */
export function nodesOf(root: SceneNode): SceneNode[] {
  const out: SceneNode[] = [];
  const visit = (n: SceneNode) => {
    out.push(n);
    for (const c of n.children) visit(c);
  };
  visit(root);
  return out;
}

/** The node with this name, or undefined. */
export function findNode(root: SceneNode, name: string): SceneNode | undefined {
  if (root.name === name) return root;
  for (const c of root.children) {
    const hit = findNode(c, name);
    if (hit) return hit;
  }
  return undefined;
}

/**
 * How a child's matrix is composed with its parent's. With column vectors it is 'parent-local'
 * (world = parent · local: the local transform acts first, in the parent's frame). The slide's code
 * writes `subMeshTransform * transform`, i.e. 'local-parent' — right for row vectors (p·M), wrong here;
 * the scene-graph widget offers it to show what goes wrong.
 */
export type ComposeOrder = 'parent-local' | 'local-parent';

export interface TraversalOptions {
  /** Default 'parent-local'. */
  readonly order?: ComposeOrder;
  /** The matrix the traversal starts from (the root's parent; default I). */
  readonly base?: ReadonlyMatrix;
}

/** Every node's world matrix (4×4), keyed by name. */
export function worldTransforms(root: SceneNode, options: TraversalOptions = {}): Map<string, Matrix> {
  return worldTransformsInto(new Map(), root, options);
}

/**
 * `worldTransforms` into a map that is reused: matrices already in it are overwritten in place, so a
 * render loop that calls this per frame allocates nothing after the first call.
 */
export function worldTransformsInto(out: Map<string, Matrix>, root: SceneNode, options: TraversalOptions = {}): Map<string, Matrix> {
  visitWorld(out, root, options.base ?? IDENTITY, checkOrder(options.order));
  return out;
}

function visitWorld(out: Map<string, Matrix>, node: SceneNode, parent: ReadonlyMatrix, order: ComposeOrder): void {
  let m = out.get(node.name);
  if (!m) {
    m = identity(4);
    out.set(node.name, m);
  }
  compose(m, parent, node.local, order);
  const children = node.children;
  for (let i = 0; i < children.length; i++) visitWorld(out, children[i], m, order);
}

/** One event of the stack-based traversal (the slide's recursive `renderMesh`; the call stack is the stack). */
export interface TraversalEvent {
  /**
   * push: entering the node (the call `renderMesh(transform, mesh)`), its matrix now on top;
   * draw: `mesh->draw(transform)` with the node's world matrix; pop: leaving the node (the call returns).
   */
  readonly kind: 'push' | 'draw' | 'pop';
  readonly node: string;
  /** push: the matrix now on top; draw: the node's world matrix (the top); pop: the top after the pop (I when empty). */
  readonly matrix: Matrix;
  /** Matrices on the stack after the event (the starting matrix below them is not counted). */
  readonly depth: number;
  /** The stack after the event, bottom first: which node pushed each matrix, and the matrix. */
  readonly stack: readonly StackFrame[];
}

export interface StackFrame {
  readonly node: string;
  readonly matrix: Matrix;
}

/**
 * The ordered events of drawing the graph with a matrix stack: for every node, depth first, push
 * (top ← top·local, or local·top in the slide's order), draw, the children's events, pop. A stepper
 * replays them. Matrices are fresh per event (the events are a record, not a view into live state).
 */
export function traversal(root: SceneNode, options: TraversalOptions = {}): TraversalEvent[] {
  const order = checkOrder(options.order);
  const base = options.base ?? IDENTITY;
  const events: TraversalEvent[] = [];
  const stack: StackFrame[] = [];
  const top = () => (stack.length ? stack[stack.length - 1].matrix : base);
  const visit = (node: SceneNode) => {
    const m = compose(identity(4), top(), node.local, order);
    stack.push({ node: node.name, matrix: m });
    events.push({ kind: 'push', node: node.name, matrix: m, depth: stack.length, stack: stack.slice() });
    events.push({ kind: 'draw', node: node.name, matrix: m, depth: stack.length, stack: stack.slice() });
    for (const c of node.children) visit(c);
    stack.pop();
    events.push({ kind: 'pop', node: node.name, matrix: copy4(top()), depth: stack.length, stack: stack.slice() });
  };
  visit(root);
  return events;
}

function compose(out: Matrix, parent: ReadonlyMatrix, local: ReadonlyMatrix, order: ComposeOrder): Matrix {
  return order === 'parent-local' ? multiplyInto(out, parent, local) : multiplyInto(out, local, parent);
}

function checkOrder(order: unknown): ComposeOrder {
  if (order === undefined) return 'parent-local';
  if (order !== 'parent-local' && order !== 'local-parent') throw new RangeError(`options.order must be 'parent-local' or 'local-parent', got ${String(order)}`);
  return order;
}

function copy4(M: ReadonlyMatrix): Matrix {
  return copyMatrixInto(identity(4), M);
}

/** The default base (never written; not frozen, since frozen rows would make the products polymorphic). */
const IDENTITY: ReadonlyMatrix = identity(4);

// ---- The robot hammer --------------------------------------------------------------------------------

/** The robot hammer's parts, root first (each the parent of the next). */
export const ROBOT_HAMMER_PARTS = ['base', 'lowerArm', 'upperArm', 'hammer'] as const;
export type RobotHammerPart = (typeof ROBOT_HAMMER_PARTS)[number];

/**
 * The robot hammer's parameters of the default pose (y up): the base at the origin; the lower arm stands
 * on it, upright, so "rotate lower arm and its descendants by −90° about local y" spins it about its own
 * length and swings the bent upper arm and hammer round; the upper arm bends at the lower arm's top
 * (about z), the hammer at the upper arm's top. Lengths: base 0.5 high, lower arm 2.6, upper arm 2.2.
 */
export const ROBOT_HAMMER_POSE: Readonly<Record<RobotHammerPart, Required<NodePose>>> = {
  base: { translate: [0, 0, 0], rotate: [0, 0, 0], scale: [1, 1, 1] },
  lowerArm: { translate: [0, 0.5, 0], rotate: [0, 0, 0], scale: [1, 1, 1] },
  upperArm: { translate: [0, 2.6, 0], rotate: [0, 0, -1], scale: [1, 1, 1] },
  hammer: { translate: [0, 2.2, 0], rotate: [0, 0, -0.9], scale: [1, 1, 1] },
};

/** Each part's elementary objects in its own frame (joint at the frame's origin, the part along +y). */
export const ROBOT_HAMMER_SHAPES: Readonly<Record<RobotHammerPart, readonly PartShape[]>> = {
  base: [{ kind: 'cylinder', size: [2.4, 0.5, 2.4], center: [0, 0.25, 0] }],
  lowerArm: [
    { kind: 'sphere', size: [0.62, 0.62, 0.62], center: [0, 0, 0] },
    { kind: 'box', size: [0.45, 2.6, 0.45], center: [0, 1.3, 0] },
  ],
  upperArm: [
    { kind: 'sphere', size: [0.54, 0.54, 0.54], center: [0, 0, 0] },
    { kind: 'box', size: [0.38, 2.2, 0.38], center: [0, 1.1, 0] },
  ],
  hammer: [
    { kind: 'cylinder', size: [0.16, 1.1, 0.16], center: [0, 0.55, 0] },
    { kind: 'box', size: [1.1, 0.42, 0.42], center: [0, 1.2, 0] },
  ],
};

/**
 * A fresh robot hammer graph: base → lower arm → upper arm → hammer (a chain), in the default pose, with
 * any part's parameters overridden by `pose`. Node names are the ROBOT_HAMMER_PARTS.
 */
export function robotHammer(pose: Partial<Record<RobotHammerPart, NodePose>> = {}): SceneNode {
  let child: SceneNode | undefined;
  for (let i = ROBOT_HAMMER_PARTS.length - 1; i >= 0; i--) {
    const name = ROBOT_HAMMER_PARTS[i];
    const node = sceneNode({ name, ...ROBOT_HAMMER_POSE[name], shapes: ROBOT_HAMMER_SHAPES[name], children: child ? [child] : [] });
    if (pose[name]) setNodePose(node, pose[name]!);
    child = node;
  }
  return child!;
}
