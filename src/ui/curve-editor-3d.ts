import { bSpline, minimumSpeed, type Spline } from '../core';
import type { Scope } from '../render/scope';
import type { Theme } from '../render/theme';
import { ThickLine } from '../render/thick-line';
import type { View } from '../render/view';
import { checkbox, type Checkbox } from './controls';
import type { HandleLayer } from './handles';
import { defineStrings, pick, type Lang } from './i18n';
import { PointList } from './point-list';
import './curve-editor-3d.css';

/**
 * The editable 3D curve of the curve-framing widgets (frenet, parallel-transport, ribbon): a uniform cubic
 * B-spline — C², so the Frenet frame and the curvature vary continuously, which a C¹ Catmull-Rom curve
 * would not give — through draggable 3D control points (a PointList: add, delete, keyboard), its control
 * polygon, the lecture's four presets and optionally a closed-curve toggle. A point set whose curve would
 * stand still somewhere (no tangent, so no frame at all) is refused with a notice; the last good curve
 * stays.
 */

export { CURVE_PRESETS, PRESET_IDS, type CurvePreset, type CurvePresetId } from './curve-presets';
import { CURVE_PRESETS, PRESET_IDS, type CurvePresetId } from './curve-presets';

/** The curve of a control polygon: a uniform cubic B-spline, open or closed. */
export function framingCurve(points: readonly (readonly number[])[], closed: boolean): Spline {
  return bSpline(points, { closed });
}

/**
 * Why a control polygon cannot carry frames, or null: the curve's speed |Q'| drops to ~0 somewhere (three
 * coincident points, a cusp), where it has no tangent. The threshold is relative to the polygon's size:
 * 1e-6 of it is far below what a drag can aim for, yet far above rounding.
 */
export function curveProblem(points: readonly (readonly number[])[], closed: boolean): 'stationary' | null {
  return splineProblem(framingCurve(points, closed), points);
}

/** curveProblem for the curve already built from these points. */
function splineProblem(spline: Spline, points: readonly (readonly number[])[]): 'stationary' | null {
  let size = 0;
  for (const p of points) for (const q of points) size = Math.max(size, Math.abs(p[0] - q[0]), Math.abs(p[1] - q[1]), Math.abs(p[2] - q[2]));
  return minimumSpeed(spline).speed <= 1e-6 * Math.max(1, size) ? 'stationary' : null;
}

/** Which preset these points are exactly, if any. */
export function presetOf(points: readonly (readonly number[])[], closed: boolean): CurvePresetId | null {
  for (const id of PRESET_IDS) {
    const p = CURVE_PRESETS[id];
    if (p.closed === closed && p.points.length === points.length && p.points.every((q, i) => q.every((x, j) => Math.abs(x - points[i][j]) < 1e-9))) return id;
  }
  return null;
}

export const STRINGS = defineStrings({
  en: {
    presets: 'Curve:',
    helix: 'Helix',
    's-curve': 'S-curve (inflection)',
    straight: 'Straight piece',
    trefoil: 'Trefoil knot',
    presetLabel: 'Load the {name} preset',
    closed: 'Closed curve',
    point: 'P{i}, control point of the curve',
    stationary: 'Refused: with these control points the curve would stop (Q′ = 0, e.g. three coincident points), and a frame needs a tangent. The last good curve is kept.',
  },
  pl: {
    presets: 'Krzywa:',
    helix: 'Helisa',
    's-curve': 'Krzywa S (punkt przegięcia)',
    straight: 'Odcinek prosty',
    trefoil: 'Węzeł koniczyny',
    presetLabel: 'Wczytaj przykład: {name}',
    closed: 'Krzywa zamknięta',
    point: 'P{i}, punkt kontrolny krzywej',
    stationary: 'Odrzucono: przy tych punktach kontrolnych krzywa by się zatrzymała (Q′ = 0, np. trzy pokrywające się punkty), a ramka wymaga stycznej. Zostaje ostatnia poprawna krzywa.',
  },
});

export interface CurveState {
  readonly points: readonly (readonly number[])[];
  readonly closed: boolean;
}

export interface CurveEditorOptions {
  get(): CurveState;
  /** Apply an accepted curve (normally a store update). */
  set(next: { points: number[][]; closed: boolean }): void;
  /** Show or clear (empty list) a notice, e.g. ctx.notify. */
  notify(problems: readonly string[]): void;
  /** Where the preset buttons, "Add point" and the closed toggle go. */
  readonly controls: HTMLElement;
  /** Offer the closed-curve toggle (default true). */
  readonly closedToggle?: boolean;
  /** The curve to fall back to when the initial one is refused (from the URL). */
  readonly fallback: CurvePresetId;
  readonly minCount: number;
  readonly maxCount: number;
  readonly lang: Lang;
}

export class CurveEditor3D {
  private current: Spline;
  private readonly list: PointList;
  private readonly polygon: ThickLine;
  private readonly polygonBuffer: Float32Array;
  private readonly presetButtons = new Map<CurvePresetId, HTMLButtonElement>();
  private readonly closedBox: Checkbox | null;
  private readonly s: (typeof STRINGS)['en'];
  private built: CurveState | null = null;
  private refused = false;
  /** The curve of the last accepted proposal, for sync() to reuse (built once per drag move, not twice). */
  private checked: { readonly points: readonly (readonly number[])[]; readonly closed: boolean; readonly spline: Spline } | null = null;

  constructor(
    scope: Scope,
    private readonly view: View,
    handles: HandleLayer,
    theme: Theme,
    private readonly options: CurveEditorOptions,
  ) {
    this.s = pick(options.lang, STRINGS);
    const s = this.s;
    const start = options.get();
    if (curveProblem(start.points, start.closed)) {
      const p = CURVE_PRESETS[options.fallback];
      options.set({ points: p.points.map((q) => [...q]), closed: p.closed });
      options.notify([s.stationary]);
    }
    const state = options.get();
    this.current = framingCurve(state.points, state.closed);

    const bar = scope.element(options.controls, 'div', 'ib-curve-presets');
    bar.setAttribute('role', 'group');
    bar.setAttribute('aria-label', s.presets);
    const lead = document.createElement('span');
    lead.className = 'ib-curve-presets-label';
    lead.textContent = s.presets;
    bar.appendChild(lead);
    for (const id of PRESET_IDS) {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'ib-button';
      b.dataset.preset = id;
      b.textContent = s[id];
      b.setAttribute('aria-label', s.presetLabel.replace('{name}', s[id]));
      b.addEventListener('click', () => this.loadPreset(id));
      bar.appendChild(b);
      this.presetButtons.set(id, b);
    }
    this.closedBox = options.closedToggle ?? true
      ? checkbox(scope, options.controls, s.closed, state.closed, (closed) => this.propose(this.options.get().points.map((p) => [...p]), closed))
      : null;

    this.polygonBuffer = new Float32Array(3 * (options.maxCount + 1));
    this.polygon = new ThickLine(view, options.maxCount + 1, { color: theme.symbol.ghost, width: 1.5, opacity: 0.85, renderOrder: 1 });
    this.list = new PointList(view, handles, {
      name: 'P',
      label: (i) => s.point.replace('{i}', String(i)),
      color: (i) => theme.controlPoints[i % theme.controlPoints.length],
      minCount: options.minCount,
      maxCount: options.maxCount,
      insert: 'nearest',
      closed: () => this.options.get().closed,
      get: () => this.options.get().points,
      set: (points) => this.propose(points, this.options.get().closed),
      buttonHost: options.controls,
      lang: options.lang,
    });
    this.sync();
  }

  /** The curve of the current (accepted) state. */
  get spline(): Spline {
    return this.current;
  }

  /** Try a new curve: applied if it has a tangent everywhere, else refused with a notice. */
  propose(points: number[][], closed: boolean): boolean {
    const spline = framingCurve(points, closed);
    if (splineProblem(spline, points)) {
      this.options.notify([this.s.stationary]);
      this.refused = true;
      this.closedBox?.set(this.options.get().closed);
      return false;
    }
    if (this.refused) {
      this.options.notify([]);
      this.refused = false;
    }
    this.checked = { points, closed, spline }; // sync() takes it rather than building it again
    this.options.set({ points, closed });
    return true;
  }

  loadPreset(id: CurvePresetId): void {
    const p = CURVE_PRESETS[id];
    // A new curve: the opening camera (if the user has not moved it) frames it (View.frameFigure).
    if (this.propose(p.points.map((q) => [...q]), p.closed)) this.view.refitFigure();
  }

  /** The preset the state is exactly, if any. */
  get preset(): CurvePresetId | null {
    const st = this.options.get();
    return presetOf(st.points, st.closed);
  }

  /** Follow the state (a watcher of points and closed, as curveStage sets up): rebuilds the curve when points or closed changed. */
  sync(): void {
    const st = this.options.get();
    if (this.built && this.built.points === st.points && this.built.closed === st.closed) return;
    this.built = { points: st.points, closed: st.closed };
    const checked = this.checked;
    this.checked = null;
    this.current = checked && checked.points === st.points && checked.closed === st.closed ? checked.spline : framingCurve(st.points, st.closed);
    this.list.sync();
    const n = st.points.length;
    st.points.forEach((p, i) => this.polygonBuffer.set(p, 3 * i));
    if (st.closed) this.polygonBuffer.set(st.points[0], 3 * n);
    this.polygon.setPoints(this.polygonBuffer, st.closed ? n + 1 : n, 3);
    this.closedBox?.set(st.closed);
    const preset = presetOf(st.points, st.closed);
    // Written only when it changes: an attribute set to its own value still invalidates style (per move).
    for (const [id, b] of this.presetButtons) {
      const pressed = String(id === preset);
      if (b.getAttribute('aria-pressed') !== pressed) b.setAttribute('aria-pressed', pressed);
    }
    this.view.invalidate();
  }
}
