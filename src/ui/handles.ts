import { Vector2, Vector3 } from 'three';
import { formatNumber } from '../core/format';
import { nearestTarget, tapSlop, type HitTarget } from '../core/gestures';
import { scaleAndAdd } from '../core/vec';
import { HandleDisc } from '../render/handle-discs';
import { HIT_RADIUS_PX, type Theme } from '../render/theme';
import type { View } from '../render/view';
import type { Constraint } from './constraints';
import { gestureEnded, gestureStarted } from './interaction';
import { editAs, endEdit } from './history';
import { defineStrings, fill, langOf, pick, type Lang } from './i18n';
import { announceFrom } from './announce';
import './handles.css';

/** What a widget says about one draggable point. */
export interface HandleSpec {
  /** Stable name, also `data-handle` (tests find handles by it). */
  readonly name: string;
  /** Accessible name in lecture notation: "p0", "v1 tip". */
  readonly label: string;
  readonly color: string;
  /** Current world position (2 or 3 numbers; the length must not change over the handle's life). */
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
  readonly nudge?: (dx: number, dy: number, step: KeyStep) => void;
  /** Delete or Backspace on the focused handle (a point list removes the point). */
  readonly onDelete?: () => void;
  /** Drag start and end (a widget highlights what the dragged point influences). */
  readonly onDragChange?: (dragging: boolean) => void;
  /**
   * What the widget's live region says at the end of a move (a keyboard move, a drag, a tap-to-place), in the
   * lecture's notation and the page's language ("α = 35°"). Default: the label's name and the position,
   * "p1 at (3.00, 1.00)" (`movedText`).
   */
  readonly spoken?: () => string;
}

/** A handle at a vector's tip (HandleLayer.addVector): the vector is the state, the tip its picture. */
export interface VectorHandleSpec extends Omit<HandleSpec, 'get' | 'set'> {
  /** Where the vector starts (p0 for v0). */
  base(): readonly number[];
  vector(): readonly number[];
  /** A new vector from a dragged tip. */
  setVector(v: number[]): void;
  /** The tip is at base + scale·vector (default 1). */
  readonly scale?: number;
}

/** The vector whose tip, drawn from `base` at `scale`, is at `tip`: (tip − base) / scale, a new array. */
export function vectorFromTip(tip: readonly number[], base: readonly number[], scale: number): number[] {
  const v = new Array<number>(tip.length);
  for (let i = 0; i < tip.length; i++) v[i] = (tip[i] - base[i]) / scale;
  return v;
}

export type KeyStep = 'normal' | 'coarse' | 'fine';

/** Arrow-key steps in world units: plain, with Shift (coarse) and with Alt (fine). */
export interface KeySteps {
  readonly normal: number;
  readonly coarse: number;
  readonly fine: number;
}

export const DEFAULT_KEY_STEPS: KeySteps = { normal: 0.1, coarse: 1, fine: 0.01 };

/** Which key step the modifiers of a key event ask for (Shift coarse, Alt fine). */
export function keyStepOf(e: Pick<KeyboardEvent, 'shiftKey' | 'altKey'>): KeyStep {
  return e.shiftKey ? 'coarse' : e.altKey ? 'fine' : 'normal';
}

/**
 * Arrow keys as a move in world axes: ←/→ x, ↑/↓ y; with Ctrl (⌘ on macOS) ↑/↓ move along z in 3D
 * views. The shortcut table (src/ui/shortcuts.ts) documents the same keys.
 */
function arrowMove(e: KeyboardEvent, is3d: boolean, out: number[]): boolean {
  out[0] = out[1] = out[2] = 0;
  const depth = is3d && (e.ctrlKey || e.metaKey);
  switch (e.key) {
    case 'ArrowLeft':
      out[0] = -1;
      return !depth;
    case 'ArrowRight':
      out[0] = 1;
      return !depth;
    case 'ArrowUp':
      out[depth ? 2 : 1] = 1;
      return true;
    case 'ArrowDown':
      out[depth ? 2 : 1] = -1;
      return true;
    default:
      return false;
  }
}

const MOVE = [0, 0, 0];

/** A handle's words for assistive technology, in the page's language (langOf its view). */
const HANDLE_STRINGS = defineStrings({
  en: {
    role: 'draggable point',
    at: '{label} at ({coords}). Arrow keys move it; Shift moves further, Alt finer{depth}{remove}.',
    depth: '; Ctrl or ⌘ with ↑ ↓ moves it in depth',
    remove: '; Delete removes it',
    moved: '{name} at ({coords})',
    selected: '{name} selected: tap where it should go, or Escape to cancel',
  },
  pl: {
    role: 'przeciągany punkt',
    at: '{label} w punkcie ({coords}). Strzałki go przesuwają; z Shift dalej, z Alt dokładniej{depth}{remove}.',
    depth: '; Ctrl lub ⌘ ze strzałkami ↑ ↓ przesuwa go w głąb',
    remove: '; Delete go usuwa',
    moved: '{name} w punkcie ({coords})',
    selected: 'Zaznaczono {name}: stuknij, gdzie ma trafić, albo Escape, by anulować',
  },
});

/** What a handle's description says (read when it gets focus): where the point is and which keys move it. */
/** The role a screen reader names for a draggable point ("draggable point"), in `lang` (the graph editor's keys too). */
export function handleRole(lang: Lang): string {
  return HANDLE_STRINGS[lang].role;
}

export function handleDescription(lang: Lang, label: string, p: readonly number[], deletable: boolean): string {
  const s = pick(lang, HANDLE_STRINGS);
  return fill(s.at, { label, coords: p.map((v) => formatNumber(v, 2, '')).join(', '), depth: p.length > 2 ? s.depth : '', remove: deletable ? s.remove : '' });
}

/** A handle label's name, the part before its explanation: "Q(t), point on the curve: …" → "Q(t)". */
export function handleShortName(label: string): string {
  let depth = 0;
  for (let i = 0; i < label.length; i++) {
    const c = label[i];
    if (c === '(') {
      if (depth === 0 && i > 0 && label[i - 1] === ' ') return label.slice(0, i - 1);
      depth++;
    } else if (c === ')') depth = Math.max(0, depth - 1);
    else if (depth === 0 && (c === ',' || c === ':') && label[i + 1] === ' ') return label.slice(0, i);
  }
  return label;
}

/** What a move's end says by default: "p1 at (3.00, 1.00)" ("p1 w punkcie (3.00, 1.00)"). */
export function movedText(lang: Lang, label: string, p: readonly number[]): string {
  const coords = p.map((v) => formatNumber(v, 2, '')).join(', ');
  return fill(HANDLE_STRINGS[lang].moved, { name: handleShortName(label), coords });
}

/**
 * A draggable point: a WebGL disc (display: a slot in its view's shared handle discs) plus a DOM proxy over it
 * (interaction). The proxy is
 * focusable, labelled, moved by arrow keys and by Pointer Events with pointer capture (mouse, pen, touch);
 * its hit area is a circle of HIT_RADIUS_PX (times --ib-hit-scale in a slide scaled down). In a 2D view the
 * point cannot leave the visible area; in a 3D view it is dragged in the plane through it facing the camera.
 *
 * Per frame it writes the proxy's transform only when its screen position changed; per pointer move it
 * allocates only the new position array handed to `spec.set` (the widget's immutable state keeps it).
 */
export class Handle implements HitTarget {
  readonly proxy: HTMLElement;
  private readonly description: HTMLElement;
  private readonly disc: HandleDisc;
  private readonly dim: number;
  private readonly screen = new Vector2();
  private readonly world = new Vector3();
  private readonly grab = new Vector3();
  private readonly pointer = new Vector3();
  /** The view's client rect, read at pointer down (and on scroll) rather than per move. */
  private originX = 0;
  private originY = 0;
  private placedX = NaN;
  private placedY = NaN;
  private hover = false;
  private focus = false;
  private shown = true;
  private dragId: number | null = null;
  /** Where the pointer went down, and whether it has since travelled past the tap slop (then it is a drag). */
  private downX = 0;
  private downY = 0;
  private slop = 0;
  private moved = false;
  private selected = false;
  private readonly targets: ViewTargets;
  private label: string;
  private readonly offRender: () => void;
  private readonly described = new Vector3(NaN, NaN, NaN);
  private readonly lang: Lang;
  private disposed = false;

  constructor(
    readonly view: View,
    readonly spec: HandleSpec,
    theme: Theme,
    private readonly steps: KeySteps,
  ) {
    this.dim = spec.get().length;
    this.label = spec.label;
    this.lang = langOf(view.element);
    this.disc = new HandleDisc(view, spec.color, spec.hollow ? theme.handleRadius * 0.85 : theme.handleRadius, {
      hollow: spec.hollow,
      focusColor: theme.focus,
    });
    const proxy = document.createElement('div');
    proxy.className = 'ib-handle';
    proxy.tabIndex = 0;
    proxy.dataset.handle = spec.name;
    proxy.setAttribute('role', 'button');
    proxy.setAttribute('aria-roledescription', HANDLE_STRINGS[this.lang].role);
    proxy.setAttribute('aria-label', spec.label);
    // --ib-hit-scale (set on the root by a deck that scales the slide down, src/app/deck-bridge.ts) keeps the
    // hit radius HIT_RADIUS_PX on screen.
    proxy.style.setProperty('--ib-hit', HIT_CSS);
    proxy.style.setProperty('--ib-disc', `${theme.handleRadius}px`); // the tap-to-place selection ring goes round it
    proxy.style.zIndex = String(spec.layer ?? 1);
    this.description = document.createElement('span');
    this.description.className = 'ib-visually-hidden';
    this.description.id = `ib-h-${HANDLE_IDS++}`;
    proxy.setAttribute('aria-describedby', this.description.id);
    proxy.appendChild(this.description);
    view.overlay.appendChild(proxy);
    this.proxy = proxy;

    proxy.setAttribute('aria-pressed', 'false'); // true while selected for tap-to-place
    // pointerdown arrives through the view's ViewTargets (nearest handle wins), hover too.
    proxy.addEventListener('pointermove', this.onMove);
    proxy.addEventListener('pointerup', this.onUp);
    proxy.addEventListener('pointercancel', this.onUp);
    proxy.addEventListener('lostpointercapture', this.onUp);
    proxy.addEventListener('focus', this.onFocus);
    proxy.addEventListener('blur', this.onBlur);
    proxy.addEventListener('keydown', this.onKey);
    this.offRender = view.onBeforeRender(() => this.place());
    if (!view.stage.available) proxy.hidden = true;
    joinSpacing(view, this);
    this.targets = ViewTargets.of(view);
    this.targets.add(this);
  }

  /** Where the proxy was last placed, CSS px in its view; NaN before the first frame and while hidden. */
  get placedLeft(): number {
    return this.shown && !this.proxy.hidden ? this.placedX : NaN;
  }

  get placedTop(): number {
    return this.placedY;
  }

  private hitRadius = HIT_RADIUS_PX;
  /** Set by spaceHandles: under a handle closer than 24 px, this one leaves the pointer to it (keys still move it). */
  yielded = false;
  private yieldedShown = false;

  /** Stacking among overlapping handles (HandleSpec.layer). */
  get layer(): number {
    return this.spec.layer ?? 1;
  }

  /** Apply `yielded`: no pointer target while it is set (a style write only on a change). */
  applyYield(): void {
    if (this.yielded === this.yieldedShown) return;
    this.yieldedShown = this.yielded;
    this.proxy.style.pointerEvents = this.yielded ? 'none' : '';
  }

  /** The hit radius, CSS px (at most HIT_RADIUS_PX; spaceHandles makes it smaller near another handle). */
  setHitRadius(r: number): void {
    if (r === this.hitRadius) return;
    this.hitRadius = r;
    // Never below 12 px on screen (a 24 px box), also in a slide the deck scales down.
    this.proxy.style.setProperty('--ib-hit', r >= HIT_RADIUS_PX ? HIT_CSS : `max(calc(${MIN_HIT_RADIUS_PX}px * var(--ib-hit-scale, 1)), min(${HIT_CSS}, ${r}px))`);
  }

  /** Hit-testing (ViewTargets): the disc's centre in the view's local px, the spec's layer, whether it can be grabbed. */
  get hitX(): number {
    return this.placedX;
  }

  get hitY(): number {
    return this.placedY;
  }

  get hitLayer(): number {
    return this.spec.layer ?? 1;
  }

  get hitEnabled(): boolean {
    return this.shown && this.dragId === null && !this.proxy.hidden;
  }

  /** Selected for tap-to-place (a tap on it; the next tap on the view's empty space moves it there). */
  get isSelected(): boolean {
    return this.selected;
  }

  /** The accessible name (a point list renumbers its points). */
  setLabel(label: string): void {
    if (label === this.label) return;
    this.label = label;
    this.proxy.setAttribute('aria-label', label);
    this.described.set(NaN, NaN, NaN);
    this.view.invalidate();
  }

  /** Hidden handles are neither drawn nor focusable. */
  set visible(v: boolean) {
    if (v === this.shown) return;
    this.shown = v;
    this.disc.visible = v;
    this.proxy.hidden = !v || !this.view.stage.available;
    if (!v && this.selected) selectHandle(null);
    this.view.invalidate();
  }

  get visible(): boolean {
    return this.shown;
  }

  get dragging(): boolean {
    return this.dragId !== null;
  }

  /** Move disc and proxy to the spec's current position (called before every frame). */
  private place(): void {
    if (!this.shown) return;
    const p = this.spec.get();
    this.world.set(p[0], p[1], this.dim > 2 ? p[2] : 0);
    this.disc.setPosition(p);
    this.view.worldToLocal(this.screen, this.world);
    // Only a moved proxy gets a new transform (a string per frame per handle otherwise).
    const x = Math.round(this.screen.x * 10) / 10;
    const y = Math.round(this.screen.y * 10) / 10;
    if (x !== this.placedX || y !== this.placedY) {
      this.placedX = x;
      this.placedY = y;
      this.proxy.style.transform = `translate(${x}px, ${y}px)`;
    }
    // Keyboard moves of the focused point update its description as they happen.
    if (this.focus && this.dragId === null) this.describe();
  }

  /**
   * The description is for assistive technology, read when the handle gets focus: it is rebuilt then, after
   * a keyboard move and at the end of a drag — not per frame of a drag (a text change there costs a layout).
   */
  private describe(): void {
    const p = this.spec.get();
    const z = this.dim > 2 ? p[2] : 0;
    if (p[0] === this.described.x && p[1] === this.described.y && z === this.described.z) return;
    this.described.set(p[0], p[1], z);
    const coords = this.dim > 2 ? [p[0], p[1], p[2]] : [p[0], p[1]];
    this.description.textContent = handleDescription(this.lang, this.label, coords, this.spec.onDelete !== undefined);
  }

  /**
   * The end of a move — a run of arrow keys, a drag's release, a tap-to-place: the description follows and the
   * widget's live region says where the point is now (debounced there: a held key is said once, at the end).
   * Every way of moving a handle ends here.
   */
  endOfMove(): void {
    this.describe();
    announceFrom(this.proxy, this.spec.spoken ? this.spec.spoken() : movedText(this.lang, this.label, this.spec.get()), 'move');
  }

  /** The widget's constraint, then "stay inside the visible view" for 2D views. */
  private constrain(p: number[]): number[] {
    const own = this.spec.constrain ? this.spec.constrain(p) : p;
    if (this.view.kind === '2d' && this.view.size.x > 0) this.view.clampToVisible(own, 6);
    return own;
  }

  private refreshDisc(): void {
    this.disc.setState({ hover: this.hover, focus: this.focus, active: this.dragId !== null });
  }

  private readOrigin(): void {
    const r = this.view.element.getBoundingClientRect();
    this.originX = r.left;
    this.originY = r.top;
  }

  private localPointer(e: PointerEvent): Vector3 | null {
    return this.view.localToWorld(this.pointer, e.clientX - this.originX, e.clientY - this.originY, this.world);
  }

  private readonly onScroll = () => this.readOrigin();

  /** A pointer pressed on this handle (chosen by ViewTargets, which calls this): a drag or a tap begins. */
  readonly onDown = (e: PointerEvent) => {
    if (e.button !== 0 || this.dragId !== null) return;
    e.preventDefault(); // no text selection, no focus steal by the page
    e.stopPropagation(); // the view must not start panning or orbiting
    this.readOrigin();
    const at = this.localPointer(e);
    if (!at) return;
    this.proxy.setPointerCapture(e.pointerId);
    this.dragId = e.pointerId;
    // A tap (up within the slop) selects; the point moves only once the pointer has gone past the slop.
    this.downX = e.clientX;
    this.downY = e.clientY;
    this.slop = tapSlop(e.pointerType);
    this.moved = false;
    const p = this.spec.get();
    // Keep the offset between pointer and point, so grabbing off-centre does not make the point jump.
    this.grab.set(p[0] - at.x, p[1] - at.y, (this.dim > 2 ? p[2] : 0) - at.z);
    window.addEventListener('scroll', this.onScroll, { capture: true, passive: true });
    this.startGesture();
  };

  /**
   * The start of a drag: the gesture starts before the focus, so what a widget sets on focus (a selected
   * point) is part of the drag's one undo step, not a step of its own.
   */
  private startGesture(): void {
    gestureStarted();
    this.proxy.focus({ preventScroll: true });
    this.proxy.classList.add('ib-dragging');
    this.refreshDisc();
    this.spec.onDragChange?.(true);
  }

  /**
   * Tap-to-place, the single-pointer alternative to a drag (WCAG 2.5.7): the selected handle moves to where
   * `e` (a tap on its view's empty space) is, as a drag from its centre ending there would — through its
   * setter and constraint, one undo step, ended by onUp like any drag.
   */
  placeAt(e: PointerEvent): void {
    if (this.dragId !== null || !this.shown) return;
    this.readOrigin();
    this.dragId = e.pointerId;
    this.moved = true;
    this.grab.set(0, 0, 0);
    this.startGesture();
    this.onMove(e);
    this.onUp(e);
  }

  /** Shown and said (aria-pressed) by the proxy; set through selectHandle, one at a time. */
  setSelected(v: boolean): void {
    if (v === this.selected) return;
    this.selected = v;
    this.proxy.setAttribute('aria-pressed', v ? 'true' : 'false');
    this.proxy.classList.toggle('ib-selected', v);
    // Tap-to-place (WCAG 2.5.7): the selection is said as well as shown; the move at the end says where it went.
    if (v) announceFrom(this.proxy, fill(HANDLE_STRINGS[this.lang].selected, { name: handleShortName(this.label) }), 'move');
  }

  /** A hover from ViewTargets (mouse or pen: the nearest handle in reach). */
  setHover(v: boolean): void {
    if (v === this.hover) return;
    this.proxy.classList.toggle('ib-hover', v);
    this.setFlags(v, this.focus);
  }

  private readonly onMove = (e: PointerEvent) => {
    if (e.pointerId !== this.dragId) return;
    if (!this.moved) {
      const dx = e.clientX - this.downX;
      const dy = e.clientY - this.downY;
      if (dx * dx + dy * dy <= this.slop * this.slop) return;
      this.moved = true;
      if (this.selected) selectHandle(null); // dragged instead
    }
    const at = this.localPointer(e);
    if (!at) return;
    const next = this.dim > 2 ? [at.x + this.grab.x, at.y + this.grab.y, at.z + this.grab.z] : [at.x + this.grab.x, at.y + this.grab.y];
    this.spec.set(this.constrain(next));
    this.view.invalidate();
  };

  private readonly onUp = (e: PointerEvent) => {
    if (e.pointerId !== this.dragId) return;
    const tapped = !this.moved && e.type === 'pointerup';
    this.dragId = null;
    window.removeEventListener('scroll', this.onScroll, { capture: true });
    if (this.proxy.hasPointerCapture(e.pointerId)) this.proxy.releasePointerCapture(e.pointerId);
    this.proxy.classList.remove('ib-dragging');
    this.refreshDisc();
    this.endOfMove();
    gestureEnded();
    this.spec.onDragChange?.(false);
    if (tapped) selectHandle(this.selected ? null : this);
  };

  private readonly onFocus = () => {
    this.describe();
    this.setFlags(this.hover, true);
  };
  private readonly onBlur = () => {
    endEdit();
    this.setFlags(this.hover, false);
  };

  private setFlags(hover: boolean, focus: boolean): void {
    this.hover = hover;
    this.focus = focus;
    this.refreshDisc();
  }

  private readonly onKey = (e: KeyboardEvent) => {
    if ((e.key === 'Delete' || e.key === 'Backspace') && this.spec.onDelete) {
      e.preventDefault();
      e.stopPropagation();
      endEdit();
      this.spec.onDelete();
      endEdit();
      this.view.invalidate();
      return;
    }
    const is3d = this.dim > 2 && this.view.kind === '3d';
    if (!arrowMove(e, is3d, MOVE)) return;
    if ((e.ctrlKey || e.metaKey) && !is3d) return; // Ctrl+arrows stay the browser's in 2D
    e.preventDefault(); // the arrows belong to the handle while it has focus, not to the slide deck
    e.stopPropagation();
    const size = keyStepOf(e);
    // A run of arrow-key moves of this handle is one undo step (src/ui/history.ts).
    const key = `handle:${this.spec.name}`;
    if (this.spec.nudge) {
      const nudge = this.spec.nudge;
      editAs(key, () => nudge(MOVE[0], MOVE[1] + MOVE[2], size));
      this.view.invalidate();
      this.endOfMove();
      return;
    }
    const step = this.steps[size];
    const p = Array.from(this.spec.get());
    for (let j = 0; j < this.dim && j < 3; j++) p[j] += MOVE[j] * step;
    const moved = this.constrain(p);
    editAs(key, () => this.spec.set(moved));
    this.view.invalidate();
    this.endOfMove();
  };

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    if (this.dragId !== null) {
      this.dragId = null;
      gestureEnded();
    }
    if (this.selected) selectHandle(null);
    this.targets.remove(this);
    window.removeEventListener('scroll', this.onScroll, { capture: true });
    this.offRender();
    leaveSpacing(this.view, this);
    this.disc.dispose();
    this.proxy.remove();
  }
}

let HANDLE_IDS = 0;

/** A handle's hit radius in CSS: HIT_RADIUS_PX on screen, also in a slide the deck scales down. */
const HIT_CSS = `calc(var(--ib-hit-r, ${HIT_RADIUS_PX}px) * var(--ib-hit-scale, 1))`;
/** No hit area gets smaller than a 24 px square (WCAG 2.5.8; 25 px, a margin for a scaled slide's rounding), even where two handles sit closer. */
const MIN_HIT_RADIUS_PX = 12.5;

/**
 * Hit areas that do not overlap (WCAG 2.5.8, target size: a handle half covered by its neighbour is a
 * small target). After every placing of a view's handles (the view's late before-render step, so all of
 * them are where this frame draws them), each handle's hit radius is HIT_RADIUS_PX, or half the distance
 * (the larger of |dx| and |dy|, so the square boxes do not overlap either) to the nearest shown handle,
 * in half pixels, at least MIN_HIT_RADIUS_PX: the pointer grabs the nearer handle. O(n²) for a view's
 * dozen handles; a proxy's style changes only when its radius does.
 */
export function spaceHandles(handles: readonly Handle[]): void {
  // Two handles closer than two minimum radii (a 3D view seen along the line through them): the one
  // underneath (lower layer, else created first) is no pointer target until they part (orbit, drag).
  for (const a of handles) a.yielded = false;
  for (let i = 0; i < handles.length; i++) {
    const a = handles[i];
    const ax = a.placedLeft;
    if (!Number.isFinite(ax)) continue;
    for (let j = i + 1; j < handles.length; j++) {
      const b = handles[j];
      const bx = b.placedLeft;
      if (!Number.isFinite(bx) || Math.max(Math.abs(ax - bx), Math.abs(a.placedTop - b.placedTop)) >= 2 * MIN_HIT_RADIUS_PX) continue;
      // A dragged handle keeps its pointer (its capture), whatever it passes over.
      if (a.dragging || (!b.dragging && a.layer > b.layer)) b.yielded = true;
      else a.yielded = true;
    }
  }
  for (const a of handles) {
    a.applyYield();
    const ax = a.placedLeft;
    if (!Number.isFinite(ax)) continue;
    const ay = a.placedTop;
    let r = HIT_RADIUS_PX;
    for (const b of handles) {
      const bx = b.placedLeft;
      if (b === a || !Number.isFinite(bx)) continue;
      const half = Math.max(Math.abs(ax - bx), Math.abs(ay - b.placedTop)) / 2;
      if (half < r) r = half;
    }
    a.setHitRadius(Math.max(MIN_HIT_RADIUS_PX, Math.floor(r * 2) / 2));
  }
}

/**
 * Hit areas are spaced while no handle of the view is dragged: during a drag the pointer has its handle (capture)
 * and a press goes by nearness (ViewTargets), so re-spacing every frame would only restyle proxies per move
 * (measured: hermite's drag went from 2.00× to 1.54× of the reference page without it). The first frame after
 * the drag spaces them again.
 */
function spaceWhenStill(handles: readonly Handle[]): void {
  for (let i = 0; i < handles.length; i++) if (handles[i].dragging) return;
  spaceHandles(handles);
}

const SPACED = new WeakMap<View, { readonly handles: Handle[]; readonly off: () => void }>();

function joinSpacing(view: View, handle: Handle): void {
  let group = SPACED.get(view);
  if (!group) {
    const handles: Handle[] = [];
    group = { handles, off: view.onLateBeforeRender(() => spaceWhenStill(handles)) };
    SPACED.set(view, group);
  }
  group.handles.push(handle);
}

function leaveSpacing(view: View, handle: Handle): void {
  const group = SPACED.get(view);
  if (!group) return;
  const i = group.handles.indexOf(handle);
  if (i >= 0) group.handles.splice(i, 1);
  if (group.handles.length === 0) {
    group.off();
    SPACED.delete(view);
  }
}

/** Hit radius (CSS px) for a finger or a pen: a circle of 64 px holds a 44 × 44 px square (WCAG 2.5.5). */
export const COARSE_HIT_RADIUS_PX = 32;

/**
 * The hit radius for a pointer type, times the deck's --ib-hit-scale: HIT_RADIUS_PX for a mouse,
 * COARSE_HIT_RADIUS_PX for touch and pen (and for an unknown type on a coarse-pointer device).
 */
export function hitRadiusFor(pointerType: string): number {
  const scale = typeof document === 'undefined' ? 1 : Number(document.documentElement.style.getPropertyValue('--ib-hit-scale')) || 1;
  const coarse = pointerType === 'touch' || pointerType === 'pen' || (pointerType !== 'mouse' && typeof matchMedia === 'function' && matchMedia('(pointer: coarse)').matches);
  return (coarse ? COARSE_HIT_RADIUS_PX : HIT_RADIUS_PX) * scale;
}

/** The handle selected for tap-to-place (one on the page at a time). */
let selectedHandle: Handle | null = null;

/** Select `h` for tap-to-place (null clears): Escape or a press outside its view clears it too. */
export function selectHandle(h: Handle | null): void {
  if (h === selectedHandle) return;
  const had = selectedHandle !== null;
  selectedHandle?.setSelected(false);
  selectedHandle = h;
  h?.setSelected(true);
  if (h && !had) {
    document.addEventListener('pointerdown', clearOutside, true);
    document.addEventListener('keydown', clearOnEscape, true);
  } else if (!h && had) {
    document.removeEventListener('pointerdown', clearOutside, true);
    document.removeEventListener('keydown', clearOnEscape, true);
  }
}

/** The handle selected for tap-to-place, or null (tests, widgets). */
export function selectedForPlacing(): Handle | null {
  return selectedHandle;
}

function clearOutside(e: PointerEvent): void {
  const h = selectedHandle;
  if (h && !(e.target instanceof Node && h.view.element.contains(e.target))) selectHandle(null);
}

function clearOnEscape(e: KeyboardEvent): void {
  if (e.key === 'Escape') selectHandle(null);
}

const VIEW_TARGETS = new WeakMap<View, ViewTargets>();
const TARGETS_BY_ELEMENT = new WeakMap<Element, ViewTargets>();

/**
 * The pointer side of a view's handles, however many HandleLayers made them: a press on the view (capture
 * phase, before the view's pan or orbit) goes to the nearest handle within the pointer's hit radius
 * (nearestTarget: the nearer centre wins where targets overlap, not the proxy on top); a mouse or pen hover
 * highlights that same handle; a tap on empty space places the handle selected for tap-to-place.
 */
class ViewTargets {
  private readonly handles: Handle[] = [];
  private hovered: Handle | null = null;
  private originX = 0;
  private originY = 0;
  private readonly offTap: () => void;

  static of(view: View): ViewTargets {
    let t = VIEW_TARGETS.get(view);
    if (!t) {
      t = new ViewTargets(view);
      VIEW_TARGETS.set(view, t);
      TARGETS_BY_ELEMENT.set(view.element, t);
    }
    return t;
  }

  private constructor(private readonly view: View) {
    const el = view.element;
    el.addEventListener('pointerdown', this.onDown, true);
    el.addEventListener('pointerenter', this.onEnter);
    el.addEventListener('pointermove', this.onHover, { passive: true });
    el.addEventListener('pointerleave', this.onLeave);
    this.offTap = view.onEmptyTap(this.onTap);
    view.scope.onDispose(() => this.dispose());
  }

  add(h: Handle): void {
    this.handles.push(h);
  }

  remove(h: Handle): void {
    const i = this.handles.indexOf(h);
    if (i >= 0) this.handles.splice(i, 1);
    if (this.hovered === h) this.hovered = null;
  }

  /** The handle a pointer of `pointerType` at client (x, y) grabs, or null (also the tests' hook). */
  pick(clientX: number, clientY: number, pointerType: string): Handle | null {
    this.readOrigin();
    const i = nearestTarget(this.handles, clientX - this.originX, clientY - this.originY, hitRadiusFor(pointerType));
    return i >= 0 ? this.handles[i] : null;
  }

  private readonly onDown = (e: PointerEvent) => {
    const t = e.target;
    if (!(t instanceof Node) || (t !== this.view.element && !this.view.overlay.contains(t))) return; // a control inside the view keeps its press
    const h = this.pick(e.clientX, e.clientY, e.pointerType);
    if (h) h.onDown(e);
  };

  /**
   * The overlay's client rect (the proxies' frame, inside the view's border), read when a pointer enters
   * the view, at a press, or when the page scrolls meanwhile (not per move).
   */
  private readonly readOrigin = () => {
    const r = this.view.overlay.getBoundingClientRect();
    this.originX = r.left;
    this.originY = r.top;
  };

  private readonly onEnter = () => {
    this.readOrigin();
    window.addEventListener('scroll', this.readOrigin, { capture: true, passive: true });
  };

  /** Hover by mouse or pen (a pen reports it where it can): per move only arithmetic over the handles. */
  private readonly onHover = (e: PointerEvent) => {
    if (e.pointerType === 'touch' || e.buttons !== 0) return;
    const i = nearestTarget(this.handles, e.clientX - this.originX, e.clientY - this.originY, hitRadiusFor(e.pointerType));
    const h = i >= 0 ? this.handles[i] : null;
    if (h === this.hovered) return;
    this.hovered?.setHover(false);
    this.hovered = h;
    h?.setHover(true);
  };

  private readonly onLeave = (e: PointerEvent) => {
    if (e.target !== this.view.element) return;
    window.removeEventListener('scroll', this.readOrigin, { capture: true });
    this.hovered?.setHover(false);
    this.hovered = null;
  };

  private readonly onTap = (_x: number, _y: number, e: PointerEvent): boolean => {
    const h = selectedHandle;
    if (!h || h.view !== this.view) return false;
    selectHandle(null);
    h.placeAt(e);
    return true;
  };

  private dispose(): void {
    const el = this.view.element;
    el.removeEventListener('pointerdown', this.onDown, true);
    el.removeEventListener('pointerenter', this.onEnter);
    el.removeEventListener('pointermove', this.onHover);
    el.removeEventListener('pointerleave', this.onLeave);
    window.removeEventListener('scroll', this.readOrigin, { capture: true });
    this.offTap();
    VIEW_TARGETS.delete(this.view);
    TARGETS_BY_ELEMENT.delete(el);
  }
}

/**
 * Test hook: the data-handle name a pointer of `pointerType` pressed at client (x, y) would grab (null: none;
 * undefined: no view with handles there), decided as a real press is.
 */
export function handleAt(clientX: number, clientY: number, pointerType: string): string | null | undefined {
  const el = document.elementFromPoint(clientX, clientY)?.closest('.ib-view');
  const targets = el ? TARGETS_BY_ELEMENT.get(el) : undefined;
  if (!targets) return undefined;
  return targets.pick(clientX, clientY, pointerType)?.spec.name ?? null;
}

/** Creates and owns the handles of one view (disposed with the view). */
export class HandleLayer {
  private readonly handles: Handle[] = [];

  constructor(
    private readonly view: View,
    private readonly theme: Theme,
    private readonly steps: KeySteps = DEFAULT_KEY_STEPS,
  ) {
    view.scope.add(this);
  }

  add(spec: HandleSpec): Handle {
    const h = new Handle(this.view, spec, this.theme, this.steps);
    this.handles.push(h);
    return h;
  }

  /** Dispose one handle now (a point list shrinking). */
  remove(handle: Handle): void {
    const i = this.handles.indexOf(handle);
    if (i >= 0) this.handles.splice(i, 1);
    handle.dispose();
  }

  /**
   * A handle at the tip of a vector drawn from a base point at `scale` times its length (hermite's
   * tangents at a third of v, so the tip is a Bezier point): the tip follows base + scale·v, and dragging
   * it sets v = (tip − base) / scale. One place for both directions of that mapping.
   */
  addVector(spec: VectorHandleSpec): Handle {
    const tip = [0, 0, 0];
    const dim = spec.base().length;
    tip.length = dim;
    const scale = spec.scale ?? 1;
    return this.add({
      ...spec,
      get: () => scaleAndAdd(tip, spec.base(), spec.vector(), scale),
      set: (p) => spec.setVector(vectorFromTip(p, spec.base(), scale)),
    });
  }

  get(name: string): Handle | undefined {
    return this.handles.find((h) => h.spec.name === name);
  }

  /** Whether any handle of this layer is being dragged. */
  get dragging(): boolean {
    return this.handles.some((h) => h.dragging);
  }

  dispose(): void {
    for (const h of this.handles.splice(0)) h.dispose();
  }
}
