import {
  BufferAttribute,
  BufferGeometry,
  CircleGeometry,
  Color,
  DoubleSide,
  Group,
  Mesh,
  MeshBasicMaterial,
  RingGeometry,
  Vector3,
} from 'three';
import { ThickLine } from './thick-line';
import type { View } from './view';

/** Which interaction state a handle disc shows. */
export interface DiscState {
  readonly hover: boolean;
  readonly focus: boolean;
  readonly active: boolean;
}

/**
 * A filled disc of constant screen size (radius in CSS px) at a world point, with a halo ring for hover,
 * focus and drag. Pure display: the interaction lives in the DOM proxy (src/ui/handles.ts).
 */
export class Disc {
  readonly group = new Group();
  private readonly fill: Mesh<CircleGeometry, MeshBasicMaterial>;
  private readonly outline: Mesh<RingGeometry, MeshBasicMaterial>;
  private readonly halo: Mesh<RingGeometry, MeshBasicMaterial>;
  private readonly offRender: () => void;
  private state: DiscState = { hover: false, focus: false, active: false };
  private disposed = false;

  constructor(
    private readonly view: View,
    color: string,
    private radiusPx: number,
    options: { hollow?: boolean; focusColor?: string } = {},
  ) {
    const hollow = options.hollow ?? false;
    this.fill = new Mesh(
      new CircleGeometry(1, 40),
      new MeshBasicMaterial({ color: hollow ? '#ffffff' : color, depthTest: false, transparent: true }),
    );
    this.outline = new Mesh(
      new RingGeometry(hollow ? 0.72 : 0.82, 1, 40),
      new MeshBasicMaterial({ color: hollow ? color : '#ffffff', depthTest: false, transparent: true }),
    );
    this.halo = new Mesh(
      new RingGeometry(1.25, 1.75, 48),
      new MeshBasicMaterial({ color: options.focusColor ?? color, depthTest: false, transparent: true, opacity: 0.35 }),
    );
    this.fill.renderOrder = 20;
    this.outline.renderOrder = 21;
    this.halo.renderOrder = 19;
    this.halo.visible = false;
    this.group.add(this.halo, this.fill, this.outline);
    this.group.renderOrder = 20;
    this.offRender = view.onBeforeRender((v) => {
      // Constant pixel size (and, in 3D, facing the camera).
      const s = this.radiusPx * v.worldPerPixelAt(this.group.position);
      this.group.scale.setScalar(s);
      if (v.kind === '3d') this.group.quaternion.copy(v.camera.quaternion);
    });
    view.scene.add(this.group);
    view.scope.add(this);
  }

  setPosition(p: ArrayLike<number>): void {
    this.group.position.set(p[0], p[1], p.length > 2 ? p[2] : 0);
  }

  setRadius(px: number): void {
    this.radiusPx = px;
  }

  setState(state: DiscState): void {
    if (state.hover === this.state.hover && state.focus === this.state.focus && state.active === this.state.active) return;
    this.state = state;
    this.halo.visible = state.hover || state.focus || state.active;
    this.halo.material.opacity = state.active ? 0.55 : state.focus ? 0.45 : 0.3;
    this.view.invalidate();
  }

  set visible(v: boolean) {
    if (v === this.group.visible) return;
    this.group.visible = v;
    this.view.invalidate();
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.offRender();
    this.group.removeFromParent();
    for (const m of [this.fill, this.outline, this.halo]) {
      m.geometry.dispose();
      m.material.dispose();
    }
  }
}

/**
 * An arrow from a tail to a tip point: a thick shaft and a filled head of constant size in CSS px. In a 2D
 * view the head lies in the plane; in a 3D view it is a flat triangle facing the camera, pointing along the
 * arrow as seen on screen (re-laid out every frame, since orbiting changes that). Zero-length arrows are
 * hidden (no direction to draw).
 */
export class Arrow {
  private readonly shaft: ThickLine;
  private readonly head: Mesh<BufferGeometry, MeshBasicMaterial>;
  private readonly headPositions = new Float32Array(9);
  private readonly tail = new Vector3();
  private readonly tip = new Vector3();
  private readonly offRender: () => void;
  private shown = true;
  private disposed = false;
  /** Head size (world units) the buffers were last written for; NaN forces a rewrite. */
  private laidOutSize = NaN;

  constructor(
    private readonly view: View,
    color: string,
    width: number,
    private readonly headPx = 13,
    /** onTop: the shaft is not hidden by nearer surfaces either (the head never is), e.g. a derivative that points into a surface. */
    options: { readonly onTop?: boolean } = {},
  ) {
    this.shaft = new ThickLine(view, 2, { color, width, renderOrder: options.onTop ? 7 : 5, depthTest: !options.onTop });
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(this.headPositions, 3));
    this.head = new Mesh(geometry, new MeshBasicMaterial({ color: new Color(color), depthTest: false, side: DoubleSide }));
    this.head.renderOrder = 6;
    this.head.frustumCulled = false;
    view.scene.add(this.head);
    this.offRender = view.onBeforeRender((v) => this.layoutHead(v));
    view.scope.add(this);
  }

  set(tail: ArrayLike<number>, tip: ArrayLike<number>): void {
    this.tail.set(tail[0], tail[1], tail.length > 2 ? tail[2] : 0);
    this.tip.set(tip[0], tip[1], tip.length > 2 ? tip[2] : 0);
    this.laidOutSize = NaN;
    this.view.invalidate();
  }

  set visible(v: boolean) {
    if (v === this.shown) return;
    this.shown = v;
    this.laidOutSize = NaN;
    this.view.invalidate();
  }

  private layoutHead(v: View): void {
    const size = this.headPx * v.worldPerPixelAt(this.tip);
    // Rewrite the buffers only when the arrow moved or the zoom changed (2D), not on every frame.
    if (v.kind === '2d' && size === this.laidOutSize) return;
    this.laidOutSize = size;
    // The arrow's direction projected onto the plane facing the camera (in 2D that is the xy plane).
    const facing = v.kind === '2d' ? FACING.set(0, 0, 1) : v.camera.getWorldDirection(FACING).negate();
    const axis = AXIS.subVectors(this.tip, this.tail);
    axis.addScaledVector(facing, -axis.dot(facing));
    const len = axis.length();
    const visible = this.shown && len > 1e-9 * Math.max(1, size);
    this.head.visible = visible;
    this.shaft.visible = visible;
    if (!visible) return;
    axis.multiplyScalar(1 / len);
    const side = SIDE.crossVectors(facing, axis);
    // Head length is at most 60% of the arrow, so short vectors still read as arrows.
    const h = Math.min(size, len * 0.6);
    const w = h * 0.45;
    const base = BASE.copy(this.tip).addScaledVector(axis, -h);
    const p = this.headPositions;
    p[0] = this.tip.x;
    p[1] = this.tip.y;
    p[2] = this.tip.z;
    p[3] = base.x + side.x * w;
    p[4] = base.y + side.y * w;
    p[5] = base.z + side.z * w;
    p[6] = base.x - side.x * w;
    p[7] = base.y - side.y * w;
    p[8] = base.z - side.z * w;
    (this.head.geometry.getAttribute('position') as BufferAttribute).needsUpdate = true;
    // The shaft stops inside the head so its square end does not poke out of the point.
    SHAFT_END.copy(this.tip).addScaledVector(axis, -h * 0.8);
    SHAFT_TAIL[0] = this.tail.x;
    SHAFT_TAIL[1] = this.tail.y;
    SHAFT_TAIL[2] = this.tail.z;
    SHAFT_TIP[0] = SHAFT_END.x;
    SHAFT_TIP[1] = SHAFT_END.y;
    SHAFT_TIP[2] = SHAFT_END.z;
    this.shaft.setSegment(SHAFT_TAIL, SHAFT_TIP);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.offRender();
    this.shaft.dispose();
    this.head.removeFromParent();
    this.head.geometry.dispose();
    this.head.material.dispose();
  }
}

const FACING = new Vector3();
const AXIS = new Vector3();
const SIDE = new Vector3();
const BASE = new Vector3();
const SHAFT_END = new Vector3();
const SHAFT_TAIL = [0, 0, 0];
const SHAFT_TIP = [0, 0, 0];
