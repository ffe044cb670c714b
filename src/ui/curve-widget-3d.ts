import { boundingSphereInto, vec, type ReadonlyVec } from '../core';
import { GroundGrid } from '../render/ground';
import { ArrowSet } from '../render/marks';
import type { Scope } from '../render/scope';
import type { Stage } from '../render/stage';
import type { Theme } from '../render/theme';
import { View } from '../render/view';
import { CurveEditor3D, curveProblem, type CurvePresetId, type CurveState } from './curve-editor-3d';
import { HandleLayer } from './handles';
import { unrecorded } from './history';
import type { Lang } from './i18n';
import { Label } from './labels';
import { viewHost } from './layout';
import { Plot, type PlotOptions } from './plot';
import type { Store } from './store';

/**
 * The common opening of the curve-framing widgets (frenet, parallel-transport, ribbon): the 3D stage with
 * its floor grid, the editable B-spline on the widget's store (points, closed), the frame's arrows with
 * their labels and the scrubbed parameter in [0, 1].
 */

/** What the kit needs of a widget's context (src/widgets/types.ts WidgetContext has all of it). */
export interface CurveWidgetContext<S extends CurveState> {
  readonly scope: Scope;
  readonly stage: Stage;
  readonly theme: Theme;
  readonly lang: Lang;
  readonly embed: boolean;
  readonly testMode: boolean;
  readonly store: Store<S>;
  readonly notify: (problems: readonly string[]) => void;
}

export interface CurveStageOptions {
  readonly title: string;
  readonly label: string;
  readonly position: readonly [number, number, number];
  readonly target: readonly [number, number, number];
  /** The preset a refused curve from the URL falls back to. */
  readonly fallback: CurvePresetId;
}

/** Point lists the editor accepted (checked already: the normalize hook need not build their curve again). */
const accepted = new WeakSet<object>();

/**
 * A widget's normalize hook for its curve: a patch whose curve would stop somewhere (no tangent, so no
 * frame) keeps the previous curve (the editor refuses such edits itself, with a notice).
 */
export function keepMovingCurve<S extends CurveState>(state: S, prev: S): S {
  if ((state.points === prev.points && state.closed === prev.closed) || accepted.has(state.points)) return state;
  return curveProblem(state.points, state.closed) && !curveProblem(prev.points, prev.closed) ? { ...state, points: prev.points, closed: prev.closed } : state;
}

/** The 3D view (with its floor grid) in `main`, its handle layer and the curve editor (its controls in `controls`). */
export function curveStage<S extends CurveState>(ctx: CurveWidgetContext<S>, main: HTMLElement, controls: HTMLElement, o: CurveStageOptions) {
  const { scope, theme, store } = ctx;
  const view = new View(scope, ctx.stage, viewHost(main, o.title), {
    kind: '3d',
    label: o.label,
    position: [...o.position],
    target: [...o.target],
    wheelZoom: ctx.embed,
    background: theme.background,
  });
  new GroundGrid(view, theme, 12, 1);
  // The opening camera frames the control points (the curve lies in their hull) at every size.
  view.frameFigure((out) => boundingSphereInto(out, store.state.points));
  const handles = new HandleLayer(view, theme);
  // A refused curve from the URL falls back to the preset while mounting: no undo step.
  const editor = unrecorded(
    () =>
      new CurveEditor3D(scope, view, handles, theme, {
        get: () => store.state,
        set: (next) => {
          accepted.add(next.points);
          store.set(next as unknown as Partial<S>);
        },
        notify: ctx.notify,
        controls,
        fallback: o.fallback,
        minCount: 4,
        maxCount: 16,
        lang: ctx.lang,
      }),
  );
  store.watch(['points', 'closed'], () => editor.sync());
  return { view, handles, editor };
}

/** A frame's arrows at a point (one ArrowSet: two draw calls) and the labels at the tips of the first ones. */
export class FrameArrows {
  readonly arrows: ArrowSet;
  readonly labels: Label[];
  private readonly tip = [0, 0, 0];

  /** `extra`: the colours of further arrows without labels (ribbon's seam). */
  constructor(view: View, marks: readonly { readonly tex: string; readonly color: string }[], width: number, extra: readonly string[] = []) {
    this.arrows = new ArrowSet(view, marks.length + extra.length, [...marks.map((m) => m.color), ...extra], width);
    this.arrows.setCount(marks.length);
    this.labels = marks.map((m) => new Label(view, m.tex, { color: m.color, offset: [8, -10] }));
  }

  /** Arrow k from base to base + len·dir, its label (if any) at the tip; no allocation. */
  set(k: number, base: ReadonlyVec, dir: ReadonlyVec, len: number): void {
    vec.scaleAndAdd(this.tip, base, dir, len);
    this.arrows.set(k, base, this.tip);
    this.labels[k]?.setPosition(this.tip);
  }
}

/** The plots of the curve-framing widgets: 129 points per series over a parameter (or arc length), self-ranging. */
export function framingPlot(
  ctx: { readonly scope: Scope; readonly theme: Theme },
  host: HTMLElement,
  o: { readonly label: string; readonly xTex: string; readonly series: PlotOptions['series']; readonly onScrub: (x: number) => void },
): Plot {
  return new Plot(ctx.scope, host, { ...o, xDomain: [0, 1], yDomain: [-1, 1], samples: 129, lineWidth: ctx.theme.auxWidth });
}

/** The κ and τ series (the Frenet normal's and binormal's colours). */
export function curvatureSeries(theme: Theme, kappaLabel: string, tauLabel: string): PlotOptions['series'] {
  return [
    { tex: '\\kappa', label: kappaLabel, color: theme.symbol.N },
    { tex: '\\tau', label: tauLabel, color: theme.symbol.B },
  ];
}
