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
import { freeObject, Part } from './part';
import { ThickLine } from './thick-line';
import type { View } from './view';

/** Which interaction state a handle disc shows. */
export interface DiscState {
  readonly hover: boolean;
  readonly focus: boolean;
  readonly active: boolean;
}

/**
 * A disc's or halo's material: over the scene (no depth test), see-through, double-sided in one pass like the
 * pieces, fills and glyphs of the same views (they face the camera either way), so that they all draw with one
 * shader program (a program costs a link at the first draw that uses it).
 */
function flatMarkMaterial(color: string, opacity = 1): MeshBasicMaterial {
  return new MeshBasicMaterial({ color, depthTest: false, transparent: true, opacity, side: DoubleSide, forceSinglePass: true });
}

/**
 * The ring around a point for hover, focus and drag (more opaque when focused, most when dragged), of
 * constant screen size, facing the camera in 3D. Shown only while one of the three holds.
 */
export class Halo {
  readonly group = new Group();
  private readonly ring: Mesh<RingGeometry, MeshBasicMaterial>;
  private readonly offRender: () => void;
  private state: DiscState = { hover: false, focus: false, active: false };
  private shown = true;
  private disposed = false;

  constructor(
    private readonly view: View,
    color: string,
    /** The radius of the point it surrounds, in CSS px (the ring is 1.25–1.75 times that). */
    private radiusPx: number,
  ) {
    this.ring = new Mesh(new RingGeometry(1.25, 1.75, 48), flatMarkMaterial(color, 0.35));
    this.ring.renderOrder = 19;
    this.group.renderOrder = 20;
    this.group.visible = false;
    this.group.add(this.ring);
    this.offRender = view.onBeforeRender((v) => {
      if (!this.group.visible) return;
      this.group.scale.setScalar(this.radiusPx * v.worldPerPixelAt(this.group.position));
      if (v.kind === '3d') this.group.quaternion.copy(v.camera.quaternion);
    });
    view.scene.add(this.group);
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
    this.ring.material.opacity = state.active ? 0.55 : state.focus ? 0.45 : 0.3;
    this.refresh();
  }

  /** False hides the halo whatever the state (its point is hidden). */
  set shownWithPoint(v: boolean) {
    if (v === this.shown) return;
    this.shown = v;
    this.refresh();
  }

  private refresh(): void {
    const v = this.shown && (this.state.hover || this.state.focus || this.state.active);
    if (v === this.group.visible) return;
    this.group.visible = v;
    this.view.invalidate();
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.offRender();
    this.group.removeFromParent();
    freeObject(this.ring);
  }
}

/**
 * A filled disc of constant screen size (radius in CSS px) at a world point, with a halo ring for hover,
 * focus and drag. Pure display. Many handles in one view share instanced discs instead
 * (src/render/handle-discs.ts): a Disc is three objects to draw.
 */
export class Disc extends Part {
  readonly group = new Group();
  private readonly fill: Mesh<CircleGeometry, MeshBasicMaterial>;
  private readonly outline: Mesh<RingGeometry, MeshBasicMaterial>;
  private readonly halo: Halo;
  private readonly offRender: () => void;

  constructor(
    view: View,
    color: string,
    private radiusPx: number,
    options: { hollow?: boolean; focusColor?: string } = {},
  ) {
    super(view);
    const hollow = options.hollow ?? false;
    this.fill = new Mesh(new CircleGeometry(1, 40), flatMarkMaterial(hollow ? '#ffffff' : color));
    this.outline = new Mesh(new RingGeometry(hollow ? HOLLOW_RING_INNER : RING_INNER, 1, 40), flatMarkMaterial(hollow ? color : '#ffffff'));
    this.halo = new Halo(view, options.focusColor ?? color, radiusPx);
    this.fill.renderOrder = 20;
    this.outline.renderOrder = 21;
    this.group.add(this.fill, this.outline);
    this.group.renderOrder = 20;
    this.shows.push(this.group);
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
    this.halo.setPosition(p);
  }

  setRadius(px: number): void {
    this.radiusPx = px;
    this.halo.setRadius(px);
  }

  setState(state: DiscState): void {
    this.halo.setState(state);
  }

  protected override show(v: boolean): void {
    this.halo.shownWithPoint = v;
    super.show(v);
  }

  protected override free(): void {
    this.offRender();
    this.halo.dispose();
    this.group.removeFromParent();
    freeObject(this.fill);
    freeObject(this.outline);
  }
}

/** Inner radius of a disc's white ring, and of a hollow disc's coloured ring (fractions of its radius). */
export const RING_INNER = 0.82;
export const HOLLOW_RING_INNER = 0.72;

/** Arrows: drawn by a layout before each frame, which `visible` and every change ask to run again. */
abstract class LaidOutPart extends Part {
  protected shown = true;
  /** Head size (world units) the buffers were last written for; NaN forces a rewrite. */
  protected laidOutSize = NaN;

  protected override isShown(): boolean {
    return this.shown;
  }

  protected override show(v: boolean): void {
    this.shown = v;
    this.laidOutSize = NaN;
  }
}

/**
 * An arrow from a tail to a tip point: a thick shaft and a filled head of constant size in CSS px. In a 2D
 * view the head lies in the plane; in a 3D view it is a flat triangle facing the camera, pointing along the
 * arrow as seen on screen (re-laid out every frame, since orbiting changes that). Zero-length arrows are
 * hidden (no direction to draw).
 */
export class Arrow extends LaidOutPart {
  private readonly shaft: ThickLine;
  private readonly head: Mesh<BufferGeometry, MeshBasicMaterial>;
  private readonly headPositions = new Float32Array(9);
  private readonly tail = new Vector3();
  private readonly tip = new Vector3();
  private readonly offRender: () => void;

  constructor(
    view: View,
    color: string,
    width: number,
    private readonly headPx = 13,
    /** onTop: the shaft is not hidden by nearer surfaces either (the head never is), e.g. a derivative that points into a surface. */
    options: { readonly onTop?: boolean } = {},
  ) {
    super(view);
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

  private layoutHead(v: View): void {
    const size = this.headPx * v.worldPerPixelAt(this.tip);
    // Rewrite the buffers only when the arrow moved or the zoom changed (2D), not on every frame.
    if (v.kind === '2d' && size === this.laidOutSize) return;
    this.laidOutSize = size;
    const visible = this.shown && layOutArrow(facingOf(v), this.tail, this.tip, size, this.headPositions, 0, SHAFT, 0);
    this.head.visible = visible;
    this.shaft.visible = visible;
    if (!visible) return;
    (this.head.geometry.getAttribute('position') as BufferAttribute).needsUpdate = true;
    this.shaft.setSegments(SHAFT, 1, 3);
  }

  protected override free(): void {
    this.offRender();
    this.shaft.dispose();
    freeObject(this.head);
  }
}

const FACING = new Vector3();
const AXIS = new Vector3();
const SIDE = new Vector3();
const BASE = new Vector3();
const SHAFT = new Float32Array(6);
const TAIL = new Vector3();
const TIP = new Vector3();

/** The direction towards the viewer: the plane an arrow head lies in faces it (+z in a 2D view). */
function facingOf(v: View): Vector3 {
  return v.kind === '2d' ? FACING.set(0, 0, 1) : v.camera.getWorldDirection(FACING).negate();
}

/**
 * One arrow's drawn geometry for a head `size` world units long: the head triangle (9 numbers at
 * head[ho]: tip, then the two base corners) and the shaft's ends (6 at shaft[so]), the shaft stopping
 * inside the head so its square end does not poke out of the point. The direction is the arrow's as seen
 * (projected onto the plane facing the viewer); false, writing nothing, when it has none there.
 */
export function layOutArrow(
  facing: Vector3,
  tail: Vector3,
  tip: Vector3,
  size: number,
  head: Float32Array,
  ho: number,
  shaft: Float32Array,
  so: number,
): boolean {
  const axis = AXIS.subVectors(tip, tail);
  axis.addScaledVector(facing, -axis.dot(facing));
  const len = axis.length();
  if (!(len > 1e-9 * Math.max(1, size))) return false;
  axis.multiplyScalar(1 / len);
  const side = SIDE.crossVectors(facing, axis);
  // Head length is at most 60% of the arrow, so short vectors still read as arrows.
  const h = Math.min(size, len * 0.6);
  const w = h * 0.45;
  const base = BASE.copy(tip).addScaledVector(axis, -h);
  head[ho] = tip.x;
  head[ho + 1] = tip.y;
  head[ho + 2] = tip.z;
  head[ho + 3] = base.x + side.x * w;
  head[ho + 4] = base.y + side.y * w;
  head[ho + 5] = base.z + side.z * w;
  head[ho + 6] = base.x - side.x * w;
  head[ho + 7] = base.y - side.y * w;
  head[ho + 8] = base.z - side.z * w;
  shaft[so] = tail.x;
  shaft[so + 1] = tail.y;
  shaft[so + 2] = tail.z;
  shaft[so + 3] = tip.x - axis.x * h * 0.8;
  shaft[so + 4] = tip.y - axis.y * h * 0.8;
  shaft[so + 5] = tip.z - axis.z * h * 0.8;
  return true;
}

/**
 * Many arrows of one width drawn as `Arrow`s are (the frames along a curve; the T̂, N̂, B̂ of one frame):
 * one thick line holds every shaft and one mesh every head, so n arrows cost two draw calls instead of 2n.
 * One colour for all, or one per arrow (`color` a list as long as the capacity). The first `count` arrows
 * are drawn; `set` writes one in place. Laid out before a frame when something moved or (2D) the zoom
 * changed, and every frame in 3D (the heads face the camera).
 */
export class ArrowSet extends LaidOutPart {
  private readonly shafts: ThickLine;
  private readonly heads: Mesh<BufferGeometry, MeshBasicMaterial>;
  private readonly headPositions: Float32Array;
  private readonly shaftEnds: Float32Array;
  /** Per-arrow colours (null: one colour, the material's), and the heads' vertex colours. */
  private readonly colors: readonly Color[] | null;
  private readonly headColors: Float32Array | null;
  /** Tail and tip of each arrow, xyz, one after the other. */
  private readonly ends: Float64Array;
  private readonly offRender: () => void;
  private count = 0;

  constructor(
    view: View,
    readonly capacity: number,
    color: string | readonly string[],
    width: number,
    private readonly headPx = 13,
  ) {
    super(view);
    const perArrow = typeof color !== 'string';
    if (perArrow && color.length !== capacity) throw new RangeError(`ArrowSet of ${capacity} arrows given ${color.length} colours`);
    this.colors = perArrow ? color.map((c) => new Color(c)) : null;
    this.headColors = perArrow ? new Float32Array(9 * capacity) : null;
    this.ends = new Float64Array(6 * capacity);
    this.shaftEnds = new Float32Array(6 * capacity);
    this.headPositions = new Float32Array(9 * capacity);
    this.shafts = new ThickLine(view, 2 * capacity, { color: perArrow ? '#ffffff' : color, width, renderOrder: 5, segmentColors: perArrow });
    this.shafts.setSegments(this.shaftEnds, 0, 3);
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(this.headPositions, 3));
    if (this.headColors) geometry.setAttribute('color', new BufferAttribute(this.headColors, 3));
    geometry.setDrawRange(0, 0);
    const headMaterial = perArrow
      ? new MeshBasicMaterial({ vertexColors: true, depthTest: false, side: DoubleSide })
      : new MeshBasicMaterial({ color: new Color(color), depthTest: false, side: DoubleSide });
    this.heads = new Mesh(geometry, headMaterial);
    this.heads.renderOrder = 6;
    this.heads.frustumCulled = false;
    view.scene.add(this.heads);
    this.offRender = view.onBeforeRender((v) => this.layout(v));
    view.scope.add(this);
  }

  /** Arrow i from tail to tip (2D or 3D points); no allocation. */
  set(i: number, tail: ArrayLike<number>, tip: ArrayLike<number>): void {
    if (!(i >= 0 && i < this.capacity)) throw new RangeError(`arrow ${i} is outside the set's ${this.capacity}`);
    const e = this.ends;
    const o = 6 * i;
    e[o] = tail[0];
    e[o + 1] = tail[1];
    e[o + 2] = tail.length > 2 ? tail[2] : 0;
    e[o + 3] = tip[0];
    e[o + 4] = tip[1];
    e[o + 5] = tip.length > 2 ? tip[2] : 0;
    this.laidOutSize = NaN;
    this.view.invalidate();
  }

  /** How many arrows are drawn (the first n set). */
  setCount(n: number): void {
    const c = Math.max(0, Math.min(Math.floor(n), this.capacity));
    if (c === this.count) return;
    this.count = c;
    this.laidOutSize = NaN;
    this.view.invalidate();
  }

  get drawn(): number {
    return this.count;
  }

  private layout(v: View): void {
    const size = this.headPx * v.worldPerPixelAt(TIP.set(0, 0, 0));
    if (v.kind === '2d' && size === this.laidOutSize) return;
    this.laidOutSize = size;
    const facing = facingOf(v);
    const e = this.ends;
    // Arrows without a direction on screen are left out: the ones drawn are packed at the front.
    let drawn = 0;
    if (this.shown) {
      for (let i = 0; i < this.count; i++) {
        const o = 6 * i;
        TAIL.set(e[o], e[o + 1], e[o + 2]);
        TIP.set(e[o + 3], e[o + 4], e[o + 5]);
        const s = v.kind === '2d' ? size : this.headPx * v.worldPerPixelAt(TIP);
        if (!layOutArrow(facing, TAIL, TIP, s, this.headPositions, 9 * drawn, this.shaftEnds, 6 * drawn)) continue;
        if (this.colors) this.colorSlot(drawn, this.colors[i]);
        drawn++;
      }
    }
    this.shafts.setSegments(this.shaftEnds, drawn, 3);
    this.heads.geometry.setDrawRange(0, 3 * drawn);
    const position = this.heads.geometry.getAttribute('position') as BufferAttribute;
    position.clearUpdateRanges();
    position.addUpdateRange(0, 9 * drawn);
    position.needsUpdate = true;
    if (this.headColors) {
      const colors = this.heads.geometry.getAttribute('color') as BufferAttribute;
      colors.clearUpdateRanges();
      colors.addUpdateRange(0, 9 * drawn);
      colors.needsUpdate = true;
    }
    this.heads.visible = drawn > 0;
  }

  /** The drawn slot k (arrows without a direction are skipped, so slots and arrows differ) in arrow i's colour. */
  private colorSlot(k: number, c: Color): void {
    this.shafts.setSegmentColor(k, c);
    const h = this.headColors!;
    for (let o = 9 * k; o < 9 * k + 9; o += 3) {
      h[o] = c.r;
      h[o + 1] = c.g;
      h[o + 2] = c.b;
    }
  }

  protected override free(): void {
    this.offRender();
    this.shafts.dispose();
    freeObject(this.heads);
  }
}
