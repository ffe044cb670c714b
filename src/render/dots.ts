import { CircleGeometry, Color, Group, InstancedMesh, Matrix4, MeshBasicMaterial, type Object3D, Quaternion, RingGeometry, Vector3 } from 'three';
import { freeObject, Part } from './part';
import type { View } from './view';

export interface DotsOptions {
  /** Drawn radius in CSS px (constant at any zoom). */
  readonly radius: number;
  /** Colour of every dot until `setColor` changes one. */
  readonly color: string;
  /** A white disc with a coloured ring (secondary points) instead of a coloured disc with a white ring. */
  readonly hollow?: boolean;
  readonly renderOrder?: number;
  /** Draw the white (or coloured) ring around each dot (default true); false: one draw call, for tiny dots. */
  readonly outline?: boolean;
  /** Segments of each dot's circle (default 24); a few px wide dot needs far fewer. */
  readonly segments?: number;
  /** Inner radius of the ring, as a fraction of the dot's (default 0.78; hollow 0.7). */
  readonly ringInner?: number;
  /**
   * Draw the dots in a group of this render order (three sorts a group's objects after every object of a
   * lower group order, whatever their own render order): handle discs sit above the whole scene this way.
   */
  readonly layer?: number;
}

/**
 * Many small dots of constant screen size — the intermediate points of a construction (De Casteljau's
 * levels, split polygons) — as two instanced meshes (a disc and its ring): two draw calls however many
 * dots, where a `Disc` per point would cost three each. Pure display, no interaction (handles are
 * `src/ui/handles.ts`). Positions are written in place; the instance matrices are rebuilt before a
 * frame only when a position or the zoom changed. Capacity grows (doubling) when needed.
 */
export class Dots extends Part {
  private fill: InstancedMesh<CircleGeometry, MeshBasicMaterial>;
  private ring: InstancedMesh<RingGeometry, MeshBasicMaterial>;
  private positions: Float64Array;
  /** 1 where a dot is drawn, 0 where it is hidden (a zero-size instance: the others keep their places). */
  private shown: Uint8Array;
  private room: number;
  private readonly parent: Object3D;
  private count = 0;
  private dirty = true;
  private laidOutScale = NaN;
  private readonly colored: 'fill' | 'ring';
  private readonly baseColor: Color;
  private readonly offRender: () => void;

  constructor(
    view: View,
    capacity: number,
    private readonly options: DotsOptions,
  ) {
    super(view);
    this.room = Math.max(1, Math.ceil(capacity));
    this.positions = new Float64Array(this.room * 3);
    this.shown = new Uint8Array(this.room).fill(1);
    if (options.layer === undefined) this.parent = view.scene;
    else {
      const group = new Group();
      group.renderOrder = options.layer;
      view.scene.add(group);
      this.parent = group;
    }
    this.colored = options.hollow ? 'ring' : 'fill';
    this.baseColor = new Color(options.color);
    [this.fill, this.ring] = this.allocate(this.room);
    this.offRender = view.onLateBeforeRender((v) => this.layout(v));
    view.scope.add(this);
  }

  private allocate(room: number): [InstancedMesh<CircleGeometry, MeshBasicMaterial>, InstancedMesh<RingGeometry, MeshBasicMaterial>] {
    const hollow = this.colored === 'ring';
    const order = this.options.renderOrder ?? 8;
    const segments = this.options.segments ?? 24;
    const fill = new InstancedMesh(new CircleGeometry(1, segments), new MeshBasicMaterial({ color: '#ffffff', depthTest: false, transparent: true }), room);
    const ring = new InstancedMesh(new RingGeometry(this.options.ringInner ?? (hollow ? 0.7 : 0.78), 1, segments), new MeshBasicMaterial({ color: '#ffffff', depthTest: false, transparent: true }), room);
    // Both meshes share one matrix buffer (written once per layout).
    ring.instanceMatrix = fill.instanceMatrix;
    const target = hollow ? ring : fill;
    for (let i = 0; i < room; i++) target.setColorAt(i, this.baseColor);
    // The other mesh gets instance colours too, all white (its material's colour is white): with both the
    // same kind of mesh, the pair is one shader program, not two. A program is linked at the first draw that
    // uses it, 20-50 ms under SwiftShader, and every widget draws Dots.
    (hollow ? fill : ring).setColorAt(0, WHITE);
    fill.renderOrder = order;
    ring.renderOrder = order + 1;
    for (const m of [fill, ring]) {
      m.count = this.count;
      m.frustumCulled = false;
      this.parent.add(m);
    }
    ring.visible = this.options.outline ?? true;
    return [fill, ring];
  }

  get capacity(): number {
    return this.room;
  }

  /** How many dots are drawn. */
  get drawn(): number {
    return this.count;
  }

  /** How many dots are drawn (the first `n`); grows the capacity when needed. */
  setCount(n: number): void {
    const c = Math.max(0, Math.floor(n));
    if (c > this.room) this.grow(c);
    if (c === this.count) return;
    this.count = c;
    this.fill.count = c;
    this.ring.count = c;
    this.dirty = true;
    this.view.invalidate();
  }

  /** Move dot i (2D or 3D point); no allocation. */
  setPosition(i: number, p: ArrayLike<number>): void {
    this.setXYZ(i, p[0], p[1], p.length > 2 ? p[2] : 0);
  }

  setXYZ(i: number, x: number, y: number, z = 0): void {
    if (i >= this.room) this.grow(i + 1);
    const o = 3 * i;
    const ps = this.positions;
    if (ps[o] === x && ps[o + 1] === y && ps[o + 2] === z) return;
    ps[o] = x;
    ps[o + 1] = y;
    ps[o + 2] = z;
    this.dirty = true;
  }

  /** Show or hide dot i alone (the others keep their indices). */
  setShownAt(i: number, v: boolean): void {
    if (i >= this.room) this.grow(i + 1);
    const flag = v ? 1 : 0;
    if (this.shown[i] === flag) return;
    this.shown[i] = flag;
    this.dirty = true;
    this.view.invalidate();
  }

  /** Colour of dot i (the disc, or the ring of hollow dots). Not for per-frame use (parses the string). */
  setColor(i: number, color: string): void {
    if (i >= this.room) this.grow(i + 1);
    const target = this.colored === 'ring' ? this.ring : this.fill;
    target.setColorAt(i, TMP_COLOR.set(color));
    target.instanceColor!.needsUpdate = true;
    this.view.invalidate();
  }

  protected override isShown(): boolean {
    return this.fill.visible;
  }

  protected override show(v: boolean): void {
    this.fill.visible = v;
    this.ring.visible = v && (this.options.outline ?? true);
  }

  private grow(n: number): void {
    let room = this.room;
    while (room < n) room *= 2;
    const positions = new Float64Array(room * 3);
    positions.set(this.positions);
    const shown = new Uint8Array(room).fill(1);
    shown.set(this.shown);
    const target = this.colored === 'ring' ? this.ring : this.fill;
    const colors: Color[] = [];
    for (let i = 0; i < this.room; i++) {
      const c = new Color();
      target.getColorAt(i, c);
      colors.push(c);
    }
    const visible = this.fill.visible;
    this.release();
    this.room = room;
    this.positions = positions;
    this.shown = shown;
    [this.fill, this.ring] = this.allocate(room);
    const next = this.colored === 'ring' ? this.ring : this.fill;
    colors.forEach((c, i) => next.setColorAt(i, c));
    this.fill.visible = visible;
    this.ring.visible = visible && (this.options.outline ?? true);
    this.dirty = true;
  }

  private layout(v: View): void {
    if (!this.fill.visible || this.count === 0) return;
    const is3d = v.kind === '3d';
    const scale = this.options.radius * v.worldPerPixelAt(TMP_POS.set(0, 0, 0));
    // In 2D the pixel size is the same everywhere: rebuild only when something moved or the zoom changed.
    if (!is3d && !this.dirty && scale === this.laidOutScale) return;
    this.laidOutScale = scale;
    this.dirty = false;
    const ps = this.positions;
    const shown = this.shown;
    for (let i = 0; i < this.count; i++) {
      TMP_POS.set(ps[3 * i], ps[3 * i + 1], ps[3 * i + 2]);
      const s = shown[i] === 0 ? 0 : is3d ? this.options.radius * v.worldPerPixelAt(TMP_POS) : scale;
      TMP_MATRIX.compose(TMP_POS, is3d ? v.camera.quaternion : IDENTITY, TMP_SCALE.set(s, s, s));
      this.fill.setMatrixAt(i, TMP_MATRIX);
    }
    this.fill.instanceMatrix.clearUpdateRanges();
    this.fill.instanceMatrix.addUpdateRange(0, this.count * 16);
    this.fill.instanceMatrix.needsUpdate = true;
  }

  private release(): void {
    for (const m of [this.fill, this.ring]) {
      freeObject(m);
      m.dispose();
    }
  }

  protected override free(): void {
    this.offRender();
    this.release();
    if (this.parent !== this.view.scene) this.parent.removeFromParent();
  }
}

const TMP_COLOR = new Color();
const WHITE = new Color(1, 1, 1);
const TMP_POS = new Vector3();
const TMP_SCALE = new Vector3();
const TMP_MATRIX = new Matrix4();
const IDENTITY = new Quaternion();
