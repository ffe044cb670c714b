import { bSpline, bSplineBasis, bernstein, sampleBezierInto, segmentRuns, segmentsMovedBy, wrappedRunInto, type ReadonlyVec, type Spline } from '../../core';
import { ControlPolygon } from '../../render/polygon';
import { ThickLine } from '../../render/thick-line';
import { boundCheckbox } from '../../ui/bound-controls';
import { button, setRichText } from '../../ui/controls';
import { planeView } from '../../ui/figure-view';
import { HandleLayer } from '../../ui/handles';
import { fill } from '../../ui/i18n';
import { Label } from '../../ui/labels';
import { caption, viewTitle, widgetFrame } from '../../ui/layout';
import { Plot } from '../../ui/plot';
import { defineWidget } from '../types';
import { say, spokenPoints } from '../../ui/spoken';
import { COUNT, DEGREE, schema } from './schema';
import { STRINGS } from './strings';
import './style.css';

const BEZIER_SAMPLES = 321;
/** Samples per B-spline segment: every knot u = s is a sample, so segments can be told apart exactly. */
const PER_SEGMENT = 32;
const MAX_BSPLINE_SAMPLES = COUNT * PER_SEGMENT + 1;
const build = (closed: boolean) => (p: readonly ReadonlyVec[]) => bSpline(p, { closed });

export default defineWidget({
  schema,
  describe(st, lang) {
    return say(STRINGS, lang, st.closed ? 'stateClosed' : 'state', { n: st.points.length, points: spokenPoints(st.points, (i) => `P${i}`), sel: st.selected });
  },
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'bspline', STRINGS, ['controls', 'main', 'side', 'caption']);
    const bezierColor = theme.symbol.q;
    const bsplineColor = theme.symbol.B;

    // ---- Curve view ------------------------------------------------------------------------------
    const view = planeView(ctx, areas.main, s.viewTitle, s.viewLabel, { xmin: -6, xmax: 6, ymin: -3, ymax: 3.4 });
    const polygon = new ControlPolygon(view, COUNT, { color: theme.symbol.ghost, width: theme.auxWidth - 0.5, renderOrder: 1 });
    // What the selected point moves: a wide translucent band under each curve.
    const haloWidth = theme.curveWidth * 3.2;
    const bezierHalo = new ThickLine(view, BEZIER_SAMPLES, { color: bezierColor, width: haloWidth, opacity: 0.2, renderOrder: 2 });
    const bsplineHalo = new ThickLine(view, 4 * PER_SEGMENT + 1, { color: bsplineColor, width: haloWidth, opacity: 0.22, renderOrder: 2 });
    // While dragging: both curves as they were when the drag began.
    const bezierGhost = new ThickLine(view, BEZIER_SAMPLES, { color: bezierColor, width: theme.auxWidth, opacity: 0.4, renderOrder: 3 });
    const bsplineGhost = new ThickLine(view, MAX_BSPLINE_SAMPLES, { color: bsplineColor, width: theme.auxWidth, opacity: 0.4, renderOrder: 3 });
    const bezierCurve = new ThickLine(view, BEZIER_SAMPLES, { color: bezierColor, width: theme.curveWidth, renderOrder: 4 });
    const bsplineCurve = new ThickLine(view, MAX_BSPLINE_SAMPLES, { color: bsplineColor, width: theme.curveWidth, renderOrder: 5 });
    const labels = Array.from({ length: COUNT }, (_, i) => new Label(view, `P_{${i}}`, { color: theme.controlPoints[i], offset: [10, -14] }));

    const bezierSamples = new Float64Array(BEZIER_SAMPLES * 2);
    const bsplineSamples = new Float64Array(MAX_BSPLINE_SAMPLES * 2);
    const haloFlat = new Float64Array((4 * PER_SEGMENT + 1) * 2);
    let spline: Spline = bSpline(store.state.points, { closed: store.state.closed });
    let bsplineCount = 0;
    /** B-spline segments the selected point moves (structure only: recomputed with selection or loop). */
    let moved: number[] = [];
    /** Those segments as one run [a, b) of u (b may pass the end of a loop and wrap around). */
    let haloFrom = 0;
    let haloTo = 0;
    let dragging: number | null = null;

    // ---- Controls --------------------------------------------------------------------------------
    const key = (label: string, color: string) => {
      const k = scope.element(areas.controls, 'span', 'ib-bspline-key');
      const swatch = document.createElement('span');
      swatch.className = 'ib-bspline-swatch';
      swatch.style.background = color;
      k.append(swatch, label);
    };
    key(s.bezierKey, bezierColor);
    key(s.bsplineKey, bsplineColor);
    boundCheckbox(ctx, areas.controls, 'closed', s.closed);
    button(scope, areas.controls, s.reset, ctx.reset, s.resetLabel);

    const handles = new HandleLayer(view, theme);
    const select = (i: number) => store.set({ selected: i });
    for (let i = 0; i < COUNT; i++) {
      const handle = handles.add({
        name: `P${i}`,
        label: fill(s.point, { i }),
        color: theme.controlPoints[i],
        get: () => store.state.points[i],
        set: (p) => store.set({ points: store.state.points.map((q, k) => (k === i ? p : q)) }),
        onDragChange: (on) => {
          dragging = on ? i : null;
          if (on) {
            // The ghosts keep the shape the drag started from; local control is then visible at a glance.
            bezierGhost.setPoints(bezierSamples, BEZIER_SAMPLES, 2);
            bsplineGhost.setPoints(bsplineSamples, bsplineCount, 2);
            select(i);
          }
          bezierGhost.visible = on;
          bsplineGhost.visible = on;
          view.invalidate();
        },
      });
      // Tab to a point selects it, so the keyboard shows its influence too.
      scope.listen(handle.proxy, 'focus', () => select(i));
    }
    bezierGhost.visible = false;
    bsplineGhost.visible = false;

    // ---- Basis plots -----------------------------------------------------------------------------
    /** A plot of the 11 basis functions under a heading: no legend, no cursor (the selected one is emphasised). */
    const basisFunctions = (title: string, label: string, x: [string, number], yDomain: [number, number], tex: (i: number) => string, plain: (i: number) => string, samples?: number) => {
      viewTitle(areas.side, title);
      const series = Array.from({ length: COUNT }, (_, i) => ({ tex: tex(i), label: plain(i), color: theme.controlPoints[i] }));
      return new Plot(scope, areas.side, { label, xTex: x[0], xDomain: [0, x[1]], yDomain, series, legend: false, cursor: false, samples, lineWidth: theme.auxWidth });
    };
    const bernsteinPlot = basisFunctions(s.bernsteinTitle, s.bernsteinLabel, ['t', 1], [-0.03, 1.03], (i) => `B_{${i},10}(t)`, (i) => `B${i},10`);
    for (let i = 0; i < COUNT; i++) bernsteinPlot.setSeriesFunction(i, (t) => bernstein(DEGREE, i, t));
    const basisPlot = basisFunctions(s.basisTitle, s.basisLabel, ['u', COUNT - 3], [-0.02, 0.7], (i) => `N_{${i}}(u)`, (i) => `N${i}`, 353);
    const setBasis = (closed: boolean) => {
      basisPlot.setDomain([0, closed ? COUNT : COUNT - 3], null);
      for (let i = 0; i < COUNT; i++) basisPlot.setSeriesFunction(i, (u) => bSplineBasis(COUNT, i, u, { closed }));
    };

    caption(areas.caption, s.caption);
    const live = scope.element(areas.caption, 'p', 'ib-bspline-live');
    live.setAttribute('aria-live', 'polite');

    // ---- Linking: each part declares the fields it reads --------------------------------------------
    store.watch(['points'], (st) => {
      sampleBezierInto(bezierSamples, st.points, BEZIER_SAMPLES);
      bezierCurve.setPoints(bezierSamples, BEZIER_SAMPLES, 2);
      // Every interior point of a degree-10 Bezier curve moves with any control point: the whole curve.
      bezierHalo.setPoints(bezierSamples, BEZIER_SAMPLES, 2);
      for (let i = 0; i < COUNT; i++) labels[i].setPosition(st.points[i]);
    });
    store.watch(['points', 'closed'], (st) => {
      spline = bSpline(st.points, { closed: st.closed });
      bsplineCount = spline.segmentCount * PER_SEGMENT + 1;
      spline.sampleInto(bsplineSamples, bsplineCount);
      bsplineCurve.setPoints(bsplineSamples, bsplineCount, 2);
      polygon.set(st.points, st.closed);
    });
    store.watch(['closed'], (st) => setBasis(st.closed));
    store.watch(['closed', 'selected'], (st) => {
      const i = st.selected;
      const segs = spline.segmentCount;
      moved = segmentsMovedBy(build(st.closed), st.points, i);
      // A B-spline point's segments are consecutive (around the loop when closed): one run.
      const runs = segmentRuns(moved, segs, st.closed);
      [haloFrom, haloTo] = runs[0];
      bernsteinPlot.emphasize(i);
      basisPlot.emphasize(i);
      basisPlot.setMarkers([haloFrom, haloTo > segs ? haloTo - segs : haloTo]);
      const range = runs.map(([a, b]) => (b > segs ? `[${a}, ${segs}] \\cup [0, ${b - segs}]` : `[${a}, ${b}]`)).join(' \\cup ');
      const values = { i, k: moved.length, segs, range, tRange: i === 0 ? '0 \\le t < 1' : '0 < t \\le 1' };
      setRichText(live, fill(i === 0 || i === DEGREE ? s.liveEnd : s.live, values));
    });
    store.watch(['points', 'closed', 'selected'], () => {
      // The B-spline's moved segments, copied in order (on around the loop when closed) into one band.
      const n = wrappedRunInto(haloFlat, bsplineSamples, haloFrom * PER_SEGMENT, haloTo * PER_SEGMENT, spline.segmentCount * PER_SEGMENT);
      bsplineHalo.setPoints(haloFlat, n, 2);
      view.invalidate();
    });

    return {
      actions: { resetView: () => view.resetView() },
      probe: () => ({
        selected: store.state.selected,
        closed: store.state.closed,
        moved: [...moved],
        dragging,
        bezier: Array.from(bezierSamples),
        bezierSamples: BEZIER_SAMPLES,
        bspline: Array.from(bsplineSamples.subarray(0, 2 * bsplineCount)),
        bsplineSamples: bsplineCount,
        bsplineSegments: spline.segmentCount,
        emphasized: [bernsteinPlot.element.querySelectorAll('.ib-plot-emphasis').length, basisPlot.element.querySelectorAll('.ib-plot-emphasis').length],
      }),
    };
  },
});
