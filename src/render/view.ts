import {
  Color,
  OrthographicCamera,
  PerspectiveCamera,
  Plane,
  Raycaster,
  Scene,
  Vector2,
  Vector3,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { fitDistance, type Sphere } from '../core/camera-fit';
import { isDoubleTap, pinchInto, tapSlop, type PanZoom, type PointerPair } from '../core/gestures';
import { clampToRectInto } from '../core/rect';
import { Scope } from './scope';
import type { Stage } from './stage';

/** An axis-aligned rectangle of the world plane z = 0 (2D views). */
export interface Bounds2 {
  readonly xmin: number;
  readonly xmax: number;
  readonly ymin: number;
  readonly ymax: number;
}

export interface View2DOptions {
  readonly kind: '2d';
  /** The region that must stay visible; the view widens one axis to keep unit aspect ratio. */
  readonly bounds: Bounds2;
  /**
   * Drag on empty space pans, wheel (Ctrl/⌘ + wheel on the lecture page) zooms, double-click resets
   * (unless a double-click handler is set with `onEmptyDoubleClick`, e.g. to add a point). By touch: one
   * finger pans, two fingers pinch (zoom about their midpoint) and pan together, a double tap resets.
   */
  readonly panZoom?: boolean;
}

export interface View3DOptions {
  readonly kind: '3d';
  readonly target?: readonly [number, number, number];
  /** Where the camera stands; with a framed figure (`View.frameFigure`) only its direction from `target` counts. */
  readonly position?: readonly [number, number, number];
  readonly fov?: number;
}

/** The border (CSS px) a framed 3D figure keeps clear of its view's edges: a handle's disc and its label. */
export const FRAME_MARGIN_PX = 20;

export type ViewOptions = (View2DOptions | View3DOptions) & {
  readonly label: string;
  readonly background?: string;
  /** Wheel zooms without Ctrl/⌘ (embed mode, where the page does not scroll). */
  readonly wheelZoom?: boolean;
};

/**
 * One region of the shared canvas, following a DOM element. Owns a scene and a camera; 2D views use an
 * orthographic camera looking down −z at the plane z = 0 with unit aspect ratio, 3D views a perspective
 * camera with orbit controls. Coordinates called "local" are CSS px from the element's top-left corner,
 * y down; "world" coordinates are the scene's, y up.
 */
export class View {
  readonly element: HTMLElement;
  /**
   * Owns everything drawn in this view (lines, discs, labels, handles register here when created);
   * disposed with the view, before the view itself.
   */
  readonly scope = new Scope();
  private held = false;
  private heldChange = false;
  /** DOM layer above the canvas for handle proxies and labels (positioned in local px). */
  readonly overlay: HTMLElement;
  readonly scene = new Scene();
  readonly camera: OrthographicCamera | PerspectiveCamera;
  readonly kind: '2d' | '3d';
  background = new Color('#ffffff');
  backgroundAlpha = 1;
  /** Size in CSS px at the last layout. */
  readonly size = new Vector2(0, 0);
  private readonly homeBounds: Bounds2 | null;
  private center = new Vector2();
  /** World units per CSS px (2D); the zoom state. */
  private unitsPerPixel = 0;
  /** Whether the user has panned or zoomed (2D), orbited, panned or zoomed (3D) since the last reset (then resizes keep their view). */
  private userMoved = false;
  /** 3D: the figure to frame (frameFigure), the direction the camera looks at it from, the size it was fitted to. */
  private figure: ((out: Sphere) => Sphere | null) | null = null;
  private readonly homeDirection = new Vector3(0, 0, 1);
  private readonly fittedSize = new Vector2(-1, -1);
  /** Set while the view moves its own camera (a fit, a reset): the controls' change is not the user's. */
  private fitting = false;
  private readonly layoutListeners = new Set<(view: View) => void>();
  private readonly renderListeners = new Set<(view: View) => void>();
  /** Run after every `onBeforeRender` listener: parts drawing points that others place in theirs. */
  private readonly lateRenderListeners = new Set<(view: View) => void>();
  private readonly cleanups: Array<() => void> = [];
  private readonly controls: OrbitControls | null = null;
  private readonly detach: () => void;
  private emptyDoubleClick: ((x: number, y: number) => void) | null = null;
  private readonly tapListeners = new Set<(x: number, y: number, e: PointerEvent) => boolean>();
  /** The type of the pointer last pressed on this view's empty space ('mouse', 'touch', 'pen'). */
  private lastDownType = 'mouse';

  /** The view registers itself with `owner` (the widget's scope), so it is disposed with the widget. */
  constructor(
    owner: Scope,
    readonly stage: Stage,
    element: HTMLElement,
    options: ViewOptions,
  ) {
    this.element = element;
    this.kind = options.kind;
    element.classList.add('ib-view');
    element.setAttribute('role', 'group');
    element.setAttribute('aria-label', options.label);
    if (options.background) this.background.set(options.background);
    this.overlay = document.createElement('div');
    this.overlay.className = 'ib-view-overlay';
    element.appendChild(this.overlay);

    if (options.kind === '2d') {
      this.homeBounds = options.bounds;
      this.camera = new OrthographicCamera(-1, 1, 1, -1, -100, 100);
      this.camera.position.set(0, 0, 10);
      this.fitHome();
      this.updateCamera();
      if (options.panZoom) this.enablePanZoom(options.wheelZoom ?? false);
    } else {
      this.homeBounds = null;
      const cam = new PerspectiveCamera(options.fov ?? 40, 1, 0.05, 500);
      const pos = options.position ?? [6, 5, 8];
      cam.position.set(pos[0], pos[1], pos[2]);
      const target = options.target ?? [0, 0, 0];
      this.homeDirection.set(pos[0] - target[0], pos[1] - target[1], pos[2] - target[2]).normalize();
      this.camera = cam;
      if (stage.canvas) {
        const controls = new OrbitControls(cam, element);
        controls.target.set(target[0], target[1], target[2]);
        controls.update();
        controls.saveState(); // the home the view resets to (double-click, double tap, '0')
        controls.addEventListener('change', () => {
          if (!this.fitting) this.userMoved = true; // an orbit, a pan or a zoom: resizes keep it
          this.invalidate();
        });
        this.controls = controls;
        this.guardOrbit(controls, options.wheelZoom ?? false);
      }
    }

    if (!stage.available) {
      const msg = document.createElement('p');
      msg.className = 'ib-no-webgl';
      msg.setAttribute('role', 'alert');
      // The page's language (its nearest lang attribute; see langOf in src/ui/i18n.ts, which render may not import).
      const pl = (element.closest('[lang]') ?? element.ownerDocument.documentElement).getAttribute('lang') === 'pl';
      msg.textContent = stage.unavailableReason?.[pl ? 'pl' : 'en'] ?? (pl ? 'Tego widoku nie da się narysować.' : 'This view cannot be drawn.');
      element.appendChild(msg);
      element.classList.add('ib-view-unavailable');
    }
    // Double-click on empty space: the widget's handler (add a point) or reset (a pannable 2D view, an orbit).
    const resettable = options.kind === '3d' || options.panZoom === true;
    const dbl = (e: MouseEvent) => {
      if (e.target !== element && e.target !== this.overlay) return;
      if (this.lastDownType !== 'mouse') return; // a finger's or a pen's double tap is watchTaps' business
      if (this.emptyDoubleClick) {
        const r = element.getBoundingClientRect();
        this.emptyDoubleClick(e.clientX - r.left, e.clientY - r.top);
      } else if (resettable) this.resetView();
    };
    element.addEventListener('dblclick', dbl);
    this.cleanups.push(() => element.removeEventListener('dblclick', dbl));
    this.watchTaps(resettable);
    this.detach = stage.addView(this);
    owner.add(this);
  }

  /** The orbit controls of a 3D view (null in 2D or without WebGL). */
  get orbit(): OrbitControls | null {
    return this.controls;
  }

  /**
   * Double-click on empty space calls `fn` with local px instead of resetting the view (a point list
   * adds a point there); the '0' shortcut still resets.
   */
  onEmptyDoubleClick(fn: ((x: number, y: number) => void) | null): void {
    this.emptyDoubleClick = fn;
  }

  /**
   * A tap (a pointer down and up on empty space, moved less than `tapSlop`, no second pointer meanwhile)
   * calls `fn` with local px; `fn` returns true when it used the tap (a selected handle placed there), which
   * then does not count as half of a double tap. Returns the removal.
   */
  onEmptyTap(fn: (x: number, y: number, e: PointerEvent) => boolean): () => void {
    this.tapListeners.add(fn);
    return () => this.tapListeners.delete(fn);
  }

  /**
   * Taps on empty space: each goes to the `onEmptyTap` listeners; for a finger or a pen, two in a row
   * (isDoubleTap) reset the view, whatever a mouse double-click does here (adding a point has its button;
   * a finger has no '0' key).
   */
  private watchTaps(resettable: boolean): void {
    const el = this.element;
    let id = -1;
    let x0 = 0;
    let y0 = 0;
    let slop = 0;
    let lastTime = -Infinity;
    let lastX = 0;
    let lastY = 0;
    const onDown = (e: PointerEvent) => {
      if (e.target !== el && e.target !== this.overlay) return;
      this.lastDownType = e.pointerType;
      // The first finger is the primary pointer (a mouse or a pen always is); a second one makes a pinch.
      if (e.isPrimary && e.button === 0) {
        id = e.pointerId;
        x0 = e.clientX;
        y0 = e.clientY;
        slop = tapSlop(e.pointerType);
      } else {
        id = -1; // a second finger: a pinch, not a tap
        lastTime = -Infinity;
      }
    };
    const onMove = (e: PointerEvent) => {
      if (e.pointerId !== id) return;
      const dx = e.clientX - x0;
      const dy = e.clientY - y0;
      if (dx * dx + dy * dy > slop * slop) id = -1;
    };
    const onUp = (e: PointerEvent) => {
      if (e.pointerId !== id) return;
      id = -1;
      if (e.type !== 'pointerup') return;
      const r = el.getBoundingClientRect();
      const x = e.clientX - r.left;
      const y = e.clientY - r.top;
      for (const fn of this.tapListeners) {
        if (fn(x, y, e)) {
          lastTime = -Infinity;
          return;
        }
      }
      if (e.pointerType === 'mouse') return;
      if (isDoubleTap(lastX, lastY, lastTime, e.clientX, e.clientY, e.timeStamp)) {
        lastTime = -Infinity;
        if (resettable) this.resetView();
      } else {
        lastTime = e.timeStamp;
        lastX = e.clientX;
        lastY = e.clientY;
      }
    };
    el.addEventListener('pointerdown', onDown);
    el.addEventListener('pointermove', onMove, { passive: true });
    el.addEventListener('pointerup', onUp);
    el.addEventListener('pointercancel', onUp);
    this.cleanups.push(() => {
      el.removeEventListener('pointerdown', onDown);
      el.removeEventListener('pointermove', onMove);
      el.removeEventListener('pointerup', onUp);
      el.removeEventListener('pointercancel', onUp);
    });
  }

  /**
   * Orbit controls with touch in mind: a pinch zooms everywhere (the wheel only in embed mode or with
   * Ctrl/⌘, as in 2D, so the lecture page scrolls), and pointers the controls are not tracking (a second
   * finger dragging a handle) do not turn the camera — three's controls read every pointer's moves.
   */
  private guardOrbit(controls: OrbitControls, wheelAlways: boolean): void {
    const el = this.element;
    controls.enableZoom = true;
    const gate = (e: WheelEvent) => {
      if (!wheelAlways && !e.ctrlKey && !e.metaKey) e.stopImmediatePropagation();
    };
    // A capturing listener on the element runs before the controls' own (a bubbling one on the same element).
    el.addEventListener('wheel', gate, { capture: true });
    this.cleanups.push(() => el.removeEventListener('wheel', gate, { capture: true }));
    const inner = controls as unknown as { _pointers: number[]; _onPointerMove: (e: PointerEvent) => void; _onPointerUp: (e: PointerEvent) => void };
    const move = inner._onPointerMove;
    const up = inner._onPointerUp;
    if (typeof move !== 'function' || typeof up !== 'function' || !Array.isArray(inner._pointers)) return;
    // The controls add these two to the document at their first pointer down, so replacing them here works.
    inner._onPointerMove = (e) => {
      if (inner._pointers.includes(e.pointerId)) move(e);
    };
    inner._onPointerUp = (e) => {
      if (inner._pointers.includes(e.pointerId)) up(e);
    };
    el.removeEventListener('pointercancel', up);
    el.addEventListener('pointercancel', inner._onPointerUp);
    this.cleanups.push(() => el.removeEventListener('pointercancel', inner._onPointerUp));
  }

  /** Pan and zoom for tests: 2D centre and world units per px; 3D camera distance to the orbit target. */
  viewState(): { kind: '2d' | '3d'; center: [number, number]; unitsPerPixel: number; distance: number; target: [number, number, number] } {
    const t = this.controls?.target;
    return {
      kind: this.kind,
      center: [this.center.x, this.center.y],
      unitsPerPixel: this.unitsPerPixel,
      distance: t ? this.camera.position.distanceTo(t) : 0,
      target: t ? [t.x, t.y, t.z] : [0, 0, 0],
    };
  }

  /** Ask the stage for a frame that redraws this view (later, while held). */
  invalidate(): void {
    if (this.held) {
      this.heldChange = true;
      return;
    }
    this.stage.requestRender(this);
  }

  /**
   * Hold this view's redraws: invalidations wait for `release()` (a secondary view that may lag a drag in
   * another view by a frame or two, as the secondary DOM does). A full frame (layout, resize) still draws it.
   */
  hold(): void {
    this.held = true;
  }

  /** Stop holding; draw what changed meanwhile. */
  release(): void {
    this.held = false;
    if (this.heldChange) {
      this.heldChange = false;
      this.invalidate();
    }
  }

  onLayout(fn: (view: View) => void): () => void {
    this.layoutListeners.add(fn);
    return () => this.layoutListeners.delete(fn);
  }

  onBeforeRender(fn: (view: View) => void): () => void {
    this.renderListeners.add(fn);
    return () => this.renderListeners.delete(fn);
  }

  /**
   * Like `onBeforeRender`, after all of its listeners: `Dots` lays its instances out here, so points that
   * handles place in their own before-render step are drawn where they are in this frame, not the last.
   */
  onLateBeforeRender(fn: (view: View) => void): () => void {
    this.lateRenderListeners.add(fn);
    return () => this.lateRenderListeners.delete(fn);
  }

  /** Called by the stage with the element's client rect before drawing. */
  layout(rect: { width: number; height: number }): void {
    const w = Math.round(rect.width);
    const h = Math.round(rect.height);
    if (w === this.size.x && h === this.size.y) return;
    this.size.set(w, h);
    // Until the user pans or zooms, the home bounds (2D) or the figure (3D) stay fitted to whatever size the view gets.
    if (!this.userMoved) {
      this.fitHome();
      this.fitFigure();
    }
    this.cameraChanged(false);
  }

  /**
   * 3D: frame a figure. The opening camera looks at the figure's bounding sphere (`sphere` writes it into its
   * argument and returns it; null: nothing to frame now) along the direction it was given (position − target),
   * from the distance at which the whole sphere fits the view's size and aspect with FRAME_MARGIN_PX to spare
   * (core's fitDistance). Fitted again at every size change (a rotation, a panel opened) until the user
   * orbits, pans or zooms; resetView goes back to the last fit (and fits again if the size changed since).
   */
  frameFigure(sphere: (out: Sphere) => Sphere | null): void {
    this.figure = sphere;
    this.fittedSize.set(-1, -1);
    this.refitFigure();
  }

  /**
   * Frame the figure again now (its extent changed: a second patch shown), unless the user has moved the
   * camera; whether it did (false: the user's view stays, or there is no figure or size yet).
   */
  refitFigure(): boolean {
    if (!this.figure || this.userMoved || this.size.x < 1 || this.size.y < 1) return false;
    this.fitFigure();
    this.cameraChanged(true);
    return true;
  }

  private fitFigure(): void {
    const cam = this.camera;
    if (!this.figure || !(cam instanceof PerspectiveCamera) || this.size.x < 1 || this.size.y < 1) return;
    const s = this.figure(FIGURE);
    if (!s || !(s.radius > 0) || !s.center.every(Number.isFinite)) return;
    const d = fitDistance(s.radius, cam.fov, this.size.x, this.size.y, FRAME_MARGIN_PX);
    const [x, y, z] = s.center;
    cam.position.set(x, y, z).addScaledVector(this.homeDirection, d);
    this.fittedSize.copy(this.size);
    const controls = this.controls;
    if (!controls) {
      cam.lookAt(x, y, z);
      return;
    }
    this.fitting = true;
    controls.target.set(x, y, z);
    controls.update();
    controls.saveState();
    this.fitting = false;
  }

  beforeRender(): void {
    // Orbit controls move the camera without updating its matrices; overlays project with them.
    this.camera.updateMatrixWorld();
    for (const fn of this.renderListeners) fn(this);
    for (const fn of this.lateRenderListeners) fn(this);
  }

  /** Fit the home bounds into the view (2D), keeping unit aspect ratio, or put the orbit back home (3D); redraw. */
  resetView(): void {
    if (this.controls) {
      if (!this.controls.enabled) return;
      this.fitting = true;
      this.controls.reset();
      this.fitting = false;
      this.userMoved = false;
      if (this.figure && !this.fittedSize.equals(this.size)) this.refitFigure();
      return;
    }
    if (!this.homeBounds) return;
    this.userMoved = false;
    this.fitHome();
    this.cameraChanged(true);
  }

  private fitHome(): void {
    const b = this.homeBounds;
    if (!b) return;
    this.center.set((b.xmin + b.xmax) / 2, (b.ymin + b.ymax) / 2);
    const w = Math.max(this.size.x, 1);
    const h = Math.max(this.size.y, 1);
    this.unitsPerPixel = Math.max((b.xmax - b.xmin) / w, (b.ymax - b.ymin) / h);
  }

  /** After a size, pan or zoom change: new projection, tell the layout listeners, maybe ask for a frame. */
  private cameraChanged(redraw: boolean): void {
    this.updateCamera();
    for (const fn of this.layoutListeners) fn(this);
    if (redraw) this.invalidate();
  }

  private updateCamera(): void {
    const w = Math.max(this.size.x, 1);
    const h = Math.max(this.size.y, 1);
    const cam = this.camera;
    if (cam instanceof OrthographicCamera) {
      const hw = (w * this.unitsPerPixel) / 2;
      const hh = (h * this.unitsPerPixel) / 2;
      cam.left = this.center.x - hw;
      cam.right = this.center.x + hw;
      cam.top = this.center.y + hh;
      cam.bottom = this.center.y - hh;
      cam.updateProjectionMatrix();
    } else {
      cam.aspect = w / h;
      cam.updateProjectionMatrix();
    }
    cam.updateMatrixWorld();
  }

  /** The world rectangle visible in a 2D view. */
  visibleBounds(): Bounds2 {
    const cam = this.camera as OrthographicCamera;
    return { xmin: cam.left, xmax: cam.right, ymin: cam.bottom, ymax: cam.top };
  }

  /**
   * Clamp a 2D world point in place into the visible rectangle shrunk by `marginPx` CSS px (a dragged
   * point cannot leave the view); returns it. No allocation (this runs per pointer move).
   */
  clampToVisible(p: number[], marginPx: number): number[] {
    const cam = this.camera;
    if (!(cam instanceof OrthographicCamera)) return p;
    const m = marginPx * this.unitsPerPixel;
    return clampToRectInto(p, p, cam.left + m, cam.right - m, cam.bottom + m, cam.top - m);
  }

  /** World units covered by one CSS px at a world point (constant in 2D, depth-dependent in 3D). */
  worldPerPixelAt(p: Readonly<Vector3>): number {
    const cam = this.camera;
    if (cam instanceof OrthographicCamera) return this.unitsPerPixel;
    const d = TMP_A.copy(p).sub(cam.position).length();
    return (2 * d * Math.tan((cam.fov * Math.PI) / 360)) / Math.max(this.size.y, 1);
  }

  /** World → local px. Writes into out and returns it. */
  worldToLocal(out: Vector2, p: Readonly<Vector3>): Vector2 {
    TMP_A.copy(p).project(this.camera);
    out.set(((TMP_A.x + 1) / 2) * this.size.x, ((1 - TMP_A.y) / 2) * this.size.y);
    return out;
  }

  /**
   * Local px → the world point under it on a plane: z = 0 in 2D; in 3D the plane through `through`
   * facing the camera (so a dragged point moves parallel to the screen). Returns null if the ray misses.
   */
  localToWorld(out: Vector3, x: number, y: number, through?: Readonly<Vector3>): Vector3 | null {
    NDC.set((x / Math.max(this.size.x, 1)) * 2 - 1, 1 - (y / Math.max(this.size.y, 1)) * 2);
    if (this.camera instanceof OrthographicCamera) {
      out.set(NDC.x, NDC.y, 0).unproject(this.camera);
      out.z = 0;
      return out;
    }
    RAY.setFromCamera(NDC, this.camera);
    const normal = this.camera.getWorldDirection(TMP_B).negate();
    PLANE.setFromNormalAndCoplanarPoint(normal, through ?? ORIGIN);
    return RAY.ray.intersectPlane(PLANE, out);
  }

  /** Pan by a local-px delta and zoom about a local point (2D). */
  private panBy(dx: number, dy: number): void {
    this.center.x -= dx * this.unitsPerPixel;
    this.center.y += dy * this.unitsPerPixel;
    this.userMoved = true;
    this.cameraChanged(true);
  }

  /** A two-finger move (local px): zoom by the fingers' spread about their midpoint, pan by its move (pinchInto). */
  private pinch(before: Readonly<PointerPair>, after: Readonly<PointerPair>): void {
    PZ.cx = this.center.x;
    PZ.cy = this.center.y;
    PZ.upp = this.unitsPerPixel;
    pinchInto(PZ, PZ, Math.max(this.size.x, 1), Math.max(this.size.y, 1), before, after);
    this.center.set(PZ.cx, PZ.cy);
    this.unitsPerPixel = PZ.upp;
    this.userMoved = true;
    this.cameraChanged(true);
  }

  private zoomAt(factor: number, x: number, y: number): void {
    const before = this.localToWorld(TMP_A, x, y)!.clone();
    this.unitsPerPixel = Math.min(Math.max(this.unitsPerPixel * factor, 1e-4), 1e3);
    this.updateCamera();
    const after = this.localToWorld(TMP_B, x, y)!;
    this.center.x += before.x - after.x;
    this.center.y += before.y - after.y;
    this.userMoved = true;
    this.cameraChanged(true);
  }

  /**
   * Pan by dragging empty space; with two pointers down (fingers) a pinch: pinchInto over their last two
   * positions on every move. A third pointer is ignored. No allocation per move.
   */
  private enablePanZoom(wheelAlways: boolean): void {
    const el = this.element;
    const ids = [-1, -1];
    const xs = [0, 0];
    const ys = [0, 0];
    let count = 0;
    let originX = 0;
    let originY = 0;
    const down = (e: PointerEvent) => {
      if (e.target !== el && e.target !== this.overlay) return; // handles and controls keep their events
      if (e.button !== 0 || count === 2) return;
      const slot = ids[0] === -1 ? 0 : 1;
      el.setPointerCapture(e.pointerId);
      const r = el.getBoundingClientRect();
      originX = r.left;
      originY = r.top;
      ids[slot] = e.pointerId;
      xs[slot] = e.clientX;
      ys[slot] = e.clientY;
      count++;
      el.classList.add('ib-panning');
    };
    const move = (e: PointerEvent) => {
      const slot = ids[0] === e.pointerId ? 0 : ids[1] === e.pointerId ? 1 : -1;
      if (slot < 0) return;
      if (count === 1) {
        this.panBy(e.clientX - xs[slot], e.clientY - ys[slot]);
      } else {
        const other = 1 - slot;
        PAIR_BEFORE.ax = xs[slot] - originX;
        PAIR_BEFORE.ay = ys[slot] - originY;
        PAIR_BEFORE.bx = xs[other] - originX;
        PAIR_BEFORE.by = ys[other] - originY;
        PAIR_AFTER.ax = e.clientX - originX;
        PAIR_AFTER.ay = e.clientY - originY;
        PAIR_AFTER.bx = PAIR_BEFORE.bx;
        PAIR_AFTER.by = PAIR_BEFORE.by;
        this.pinch(PAIR_BEFORE, PAIR_AFTER);
      }
      xs[slot] = e.clientX;
      ys[slot] = e.clientY;
    };
    const up = (e: PointerEvent) => {
      const slot = ids[0] === e.pointerId ? 0 : ids[1] === e.pointerId ? 1 : -1;
      if (slot < 0) return;
      ids[slot] = -1;
      count--;
      if (count === 0) el.classList.remove('ib-panning');
    };
    const wheel = (e: WheelEvent) => {
      if (!wheelAlways && !e.ctrlKey && !e.metaKey) return; // let the lecture page scroll
      e.preventDefault();
      const r = el.getBoundingClientRect();
      this.zoomAt(Math.exp(e.deltaY * 0.0015), e.clientX - r.left, e.clientY - r.top);
    };
    el.addEventListener('pointerdown', down);
    el.addEventListener('pointermove', move);
    el.addEventListener('pointerup', up);
    el.addEventListener('pointercancel', up);
    el.addEventListener('lostpointercapture', up);
    el.addEventListener('wheel', wheel, { passive: false });
    this.cleanups.push(() => {
      el.removeEventListener('pointerdown', down);
      el.removeEventListener('pointermove', move);
      el.removeEventListener('pointerup', up);
      el.removeEventListener('pointercancel', up);
      el.removeEventListener('lostpointercapture', up);
      el.removeEventListener('wheel', wheel);
    });
  }

  /** Remove the view from the stage and free what it owns (scene contents are disposed by their owners). */
  dispose(): void {
    this.scope.dispose();
    this.detach();
    this.controls?.dispose();
    for (const off of this.cleanups.splice(0)) off();
    this.layoutListeners.clear();
    this.renderListeners.clear();
    this.lateRenderListeners.clear();
    this.overlay.remove();
    this.element.querySelector('.ib-no-webgl')?.remove();
    this.scene.clear();
  }
}

const TMP_A = new Vector3();
const TMP_B = new Vector3();
const NDC = new Vector2();
const RAY = new Raycaster();
const PLANE = new Plane();
const ORIGIN = new Vector3();
const FIGURE: Sphere = { center: [0, 0, 0], radius: 0 };
const PAIR_BEFORE: PointerPair = { ax: 0, ay: 0, bx: 0, by: 0 };
const PAIR_AFTER: PointerPair = { ax: 0, ay: 0, bx: 0, by: 0 };
const PZ: PanZoom = { cx: 0, cy: 0, upp: 1 };
