import { Vector2, Vector3 } from 'three';
import { Disc } from '../render/marks';
import { HIT_RADIUS_PX, type Theme } from '../render/theme';
import type { View } from '../render/view';
import { clampToRect, free, type Constraint } from './constraints';
import { formatNumber } from './tex';

/** What a widget says about one draggable point. */
export interface HandleSpec {
  /** Stable name, also `data-handle` (tests find handles by it). */
  readonly name: string;
  /** Accessible name in lecture notation: "p0", "v1 tip". */
  readonly label: string;
  readonly color: string;
  /** Current world position (2 or 3 numbers). */
  get(): readonly number[];
  /** Apply a new (already constrained) world position, normally by updating the widget's store. */
  set(p: number[]): void;
  readonly constrain?: Constraint;
  /** Drawn as a ring instead of a filled disc (secondary points such as tangent tips). */
  readonly hollow?: boolean;
  /**
   * Stacking among overlapping handles (higher is grabbed first; default 1). Tab order is creation
   * order, so widgets create handles in reading order and use this for who wins when they overlap.
   */
  readonly layer?: number;
  /**
   * Arrow keys, when moving in x/y is not what the point means (a point that slides along a curve steps
   * its parameter instead). dx, dy ∈ {−1, 0, 1}; `step` is the key step for the modifier held.
   */
  readonly nudge?: (dx: number, dy: number, step: 'normal' | 'coarse' | 'fine') => void;
}

/** Arrow-key steps in world units: plain, with Shift (coarse) and with Alt (fine). */
export interface KeySteps {
  readonly normal: number;
  readonly coarse: number;
  readonly fine: number;
}

export const DEFAULT_KEY_STEPS: KeySteps = { normal: 0.1, coarse: 1, fine: 0.01 };

const ARROWS: Record<string, readonly [number, number]> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, 1],
  ArrowDown: [0, -1],
};

/**
 * A draggable point: a WebGL disc (display) plus a DOM proxy over it (interaction). The proxy is
 * focusable, labelled, moved by arrow keys and by Pointer Events with pointer capture (mouse, pen, touch);
 * its hit area is a circle of HIT_RADIUS_PX. In a 2D view the point cannot leave the visible area.
 */
export class Handle {
  readonly proxy: HTMLElement;
  private readonly description: HTMLElement;
  private readonly disc: Disc;
  private readonly screen = new Vector2();
  private readonly world = new Vector3();
  private readonly grab = new Vector3();
  private readonly pointer = new Vector3();
  private hover = false;
  private focus = false;
  private dragId: number | null = null;
  private readonly offRender: () => void;
  private readonly described = new Vector3(NaN, NaN, NaN);

  constructor(
    private readonly view: View,
    readonly spec: HandleSpec,
    theme: Theme,
    private readonly steps: KeySteps,
  ) {
    this.disc = new Disc(view, spec.color, spec.hollow ? theme.handleRadius * 0.85 : theme.handleRadius, {
      hollow: spec.hollow,
      focusColor: theme.focus,
    });
    const proxy = document.createElement('div');
    proxy.className = 'ib-handle';
    proxy.tabIndex = 0;
    proxy.dataset.handle = spec.name;
    proxy.setAttribute('role', 'button');
    proxy.setAttribute('aria-roledescription', 'draggable point');
    proxy.setAttribute('aria-label', spec.label);
    proxy.style.setProperty('--ib-hit', `${HIT_RADIUS_PX}px`);
    proxy.style.zIndex = String(spec.layer ?? 1);
    this.description = document.createElement('span');
    this.description.className = 'ib-visually-hidden';
    this.description.id = `ib-h-${HANDLE_IDS++}`;
    proxy.setAttribute('aria-describedby', this.description.id);
    proxy.appendChild(this.description);
    view.overlay.appendChild(proxy);
    this.proxy = proxy;

    proxy.addEventListener('pointerdown', this.onDown);
    proxy.addEventListener('pointermove', this.onMove);
    proxy.addEventListener('pointerup', this.onUp);
    proxy.addEventListener('pointercancel', this.onUp);
    proxy.addEventListener('lostpointercapture', this.onUp);
    proxy.addEventListener('pointerenter', this.onEnter);
    proxy.addEventListener('pointerleave', this.onLeave);
    proxy.addEventListener('focus', this.onFocus);
    proxy.addEventListener('blur', this.onBlur);
    proxy.addEventListener('keydown', this.onKey);
    this.offRender = view.onBeforeRender(() => this.place());
    if (!view.stage.available) proxy.hidden = true;
  }

  /** Move disc and proxy to the spec's current position (called before every frame). */
  private place(): void {
    const p = this.spec.get();
    this.world.set(p[0], p[1], p.length > 2 ? p[2] : 0);
    this.disc.setPosition(p);
    this.view.worldToLocal(this.screen, this.world);
    this.proxy.style.transform = `translate(${this.screen.x.toFixed(1)}px, ${this.screen.y.toFixed(1)}px)`;
    // The description is for assistive technology; rebuild its text only when the point moved.
    if (p[0] !== this.described.x || p[1] !== this.described.y || (p.length > 2 ? p[2] : 0) !== this.described.z) {
      this.described.copy(this.world);
      this.description.textContent = `${this.spec.label} at (${p.map((x) => formatNumber(x, 2, '')).join(', ')}). Arrow keys move it; Shift moves further, Alt finer.`;
    }
  }

  /** The widget's constraint, then "stay inside the visible view" for 2D views. */
  private constrain(p: number[]): number[] {
    const own = (this.spec.constrain ?? free)(p);
    if (this.view.kind !== '2d' || this.view.size.x === 0) return own;
    const b = this.view.visibleBounds();
    const margin = this.view.worldPerPixelAt(this.world) * 6;
    return clampToRect(b, margin)(own);
  }

  private refreshDisc(): void {
    this.disc.setState({ hover: this.hover, focus: this.focus, active: this.dragId !== null });
  }

  private localPointer(e: PointerEvent): Vector3 | null {
    const r = this.view.element.getBoundingClientRect();
    return this.view.localToWorld(this.pointer, e.clientX - r.left, e.clientY - r.top, this.world);
  }

  private readonly onDown = (e: PointerEvent) => {
    if (e.button !== 0 || this.dragId !== null) return;
    e.preventDefault(); // no text selection, no focus steal by the page
    e.stopPropagation(); // the view must not start panning
    const at = this.localPointer(e);
    if (!at) return;
    this.proxy.setPointerCapture(e.pointerId);
    this.dragId = e.pointerId;
    const p = this.spec.get();
    // Keep the offset between pointer and point, so grabbing off-centre does not make the point jump.
    this.grab.set(p[0] - at.x, p[1] - at.y, (p.length > 2 ? p[2] : 0) - at.z);
    this.proxy.focus({ preventScroll: true });
    this.proxy.classList.add('ib-dragging');
    this.refreshDisc();
  };

  private readonly onMove = (e: PointerEvent) => {
    if (e.pointerId !== this.dragId) return;
    const at = this.localPointer(e);
    if (!at) return;
    const dim = this.spec.get().length;
    const next = dim > 2 ? [at.x + this.grab.x, at.y + this.grab.y, at.z + this.grab.z] : [at.x + this.grab.x, at.y + this.grab.y];
    this.spec.set(this.constrain(next));
    this.view.invalidate();
  };

  private readonly onUp = (e: PointerEvent) => {
    if (e.pointerId !== this.dragId) return;
    this.dragId = null;
    if (this.proxy.hasPointerCapture(e.pointerId)) this.proxy.releasePointerCapture(e.pointerId);
    this.proxy.classList.remove('ib-dragging');
    this.refreshDisc();
  };

  private readonly onEnter = () => this.setFlags(true, this.focus);
  private readonly onLeave = () => this.setFlags(false, this.focus);
  private readonly onFocus = () => this.setFlags(this.hover, true);
  private readonly onBlur = () => this.setFlags(this.hover, false);

  private setFlags(hover: boolean, focus: boolean): void {
    this.hover = hover;
    this.focus = focus;
    this.refreshDisc();
  }

  private readonly onKey = (e: KeyboardEvent) => {
    const dir = ARROWS[e.key];
    if (!dir) return;
    e.preventDefault(); // the arrows belong to the handle while it has focus, not to the slide deck
    e.stopPropagation();
    const size = e.shiftKey ? 'coarse' : e.altKey ? 'fine' : 'normal';
    if (this.spec.nudge) {
      this.spec.nudge(dir[0], dir[1], size);
      this.view.invalidate();
      return;
    }
    const step = this.steps[size];
    const p = [...this.spec.get()];
    p[0] += dir[0] * step;
    p[1] += dir[1] * step;
    this.spec.set(this.constrain(p));
    this.view.invalidate();
  };

  dispose(): void {
    this.offRender();
    this.disc.dispose();
    this.proxy.remove();
  }
}

let HANDLE_IDS = 0;

/** Creates and owns the handles of one view. */
export class HandleLayer {
  private readonly handles: Handle[] = [];

  constructor(
    private readonly view: View,
    private readonly theme: Theme,
    private readonly steps: KeySteps = DEFAULT_KEY_STEPS,
  ) {}

  add(spec: HandleSpec): Handle {
    const h = new Handle(this.view, spec, this.theme, this.steps);
    this.handles.push(h);
    return h;
  }

  get(name: string): Handle | undefined {
    return this.handles.find((h) => h.spec.name === name);
  }

  dispose(): void {
    for (const h of this.handles.splice(0)) h.dispose();
  }
}
