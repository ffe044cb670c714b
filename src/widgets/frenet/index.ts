import { frenetFrame, frenetFramesInto, type FrenetFrame } from '../../core';
import { GroundGrid } from '../../render/ground';
import { Arrow, Disc } from '../../render/marks';
import { ThickLine } from '../../render/thick-line';
import { View } from '../../render/view';
import { button, checkbox, setRichText } from '../../ui/controls';
import { CURVE_PRESETS, CurveEditor3D } from '../../ui/curve-editor-3d';
import { Formula } from '../../ui/formula';
import { HandleLayer } from '../../ui/handles';
import { GestureThrottle } from '../../ui/gesture-throttle';
import { pick } from '../../ui/i18n';
import { Label } from '../../ui/labels';
import { caption, viewHost, viewTitle, widgetLayout } from '../../ui/layout';
import { ParameterControl } from '../../ui/parameter';
import { Plot } from '../../ui/plot';
import { Store } from '../../ui/store';
import { texCell } from '../../ui/tex';
import { bool, num, points3, type StateOf } from '../schema';
import { defineWidget } from '../types';
import { STRINGS } from './strings';

const DEFAULT = CURVE_PRESETS.helix;

/** The frenet widget's state: the B-spline's control points (open or closed), t ∈ [0, 1], the circle toggle. */
const schema = {
  points: points3(DEFAULT.points, { minCount: 4, maxCount: 16, min: -20, max: 20, digits: 2 }),
  closed: bool(DEFAULT.closed),
  t: num(0.3, { min: 0, max: 1 }),
  circle: bool(true),
};

type FrenetState = StateOf<typeof schema>;

const CURVE_SAMPLES = 257;
const PLOT_N = 129;
const CIRCLE_N = 65;
const VECTOR_CELLS = { T: ['tx', 'ty', 'tz'], N: ['nx', 'ny', 'nz'], B: ['bx', 'by', 'bz'] } as const;
const ARROW = 1.3;
/** Above this radius the osculating circle is not drawn (it would be a line across the view). */
const MAX_RADIUS = 40;
const CELLS = ['kappa', 'tau', 'rho', 'tx', 'ty', 'tz', 'nx', 'ny', 'nz', 'bx', 'by', 'bz'] as const;

export default defineWidget({
  id: 'frenet',
  schema,
  mount(host, ctx) {
    const { theme, scope } = ctx;
    const s = pick(ctx.lang, STRINGS);
    const store = new Store<FrenetState>(ctx.initial);
    const areas = widgetLayout(scope, host, 'frenet', ['controls', 'main', 'side', 'formula', 'caption']);

    const view = new View(scope, ctx.stage, viewHost(areas.main, s.viewTitle), {
      kind: '3d',
      label: s.viewLabel,
      position: [5.5, 6, 8.5],
      target: [0, 1.6, 0],
      wheelZoom: ctx.embed,
      background: theme.background,
    });
    new GroundGrid(view, theme, 12, 1);

    const param = new ParameterControl(scope, areas.controls, {
      tex: 't',
      label: s.tLabel,
      playLabel: s.play,
      min: 0,
      max: 1,
      step: 0.001,
      digits: 3,
      duration: 8,
      get: () => store.state.t,
      set: (t) => store.set({ t }),
      lang: ctx.lang,
      testMode: ctx.testMode,
    });
    const circleBox = checkbox(scope, areas.controls, s.circle, store.state.circle, (circle) => store.set({ circle }));
    const handles = new HandleLayer(view, theme);
    const editor = new CurveEditor3D(scope, view, handles, theme, {
      get: () => store.state,
      set: (next) => store.set(next),
      notify: ctx.notify,
      controls: areas.controls,
      fallback: 'helix',
      minCount: 4,
      maxCount: 16,
      lang: ctx.lang,
    });
    const initial = store.state;
    button(scope, areas.controls, s.reset, () => store.set(initial), s.resetLabel);

    const curve = new ThickLine(view, CURVE_SAMPLES, { color: theme.curve, width: theme.curveWidth, renderOrder: 2 });
    const circle = new ThickLine(view, CIRCLE_N, { color: theme.symbol.N, width: theme.auxWidth, opacity: 0.55, renderOrder: 3 });
    const radius = new ThickLine(view, 2, { color: theme.symbol.N, width: 1.5, opacity: 0.5, renderOrder: 3 });
    const centre = new Disc(view, theme.symbol.N, 4);
    const point = new Disc(view, theme.symbol.q, theme.handleRadius * 0.75);
    const arrows = { T: new Arrow(view, theme.symbol.T, theme.auxWidth + 1), N: new Arrow(view, theme.symbol.N, theme.auxWidth + 1), B: new Arrow(view, theme.symbol.B, theme.auxWidth + 1) };
    const labels = {
      T: new Label(view, '\\hat{\\mathbf{T}}', { color: theme.symbol.T, offset: [8, -10] }),
      N: new Label(view, '\\hat{\\mathbf{N}}', { color: theme.symbol.N, offset: [8, -10] }),
      B: new Label(view, '\\hat{\\mathbf{B}}', { color: theme.symbol.B, offset: [8, -10] }),
      Q: new Label(view, '\\mathbf{Q}(t)', { color: theme.symbol.q, offset: [-12, 16], className: 'ib-label-end' }),
      undefined: new Label(view, s.undefinedTex, { color: theme.cursor, offset: [12, 34] }),
    };

    viewTitle(areas.side, s.plotTitle);
    const plot = new Plot(scope, areas.side, {
      label: s.plotLabel,
      xTex: 't',
      xDomain: [0, 1],
      yDomain: [-1, 1],
      series: [
        { tex: '\\kappa', label: s.kappaSeries, color: theme.symbol.N },
        { tex: '\\tau', label: s.tauSeries, color: theme.symbol.B },
      ],
      onScrub: (t) => store.set({ t: param.round(t) }),
      samples: PLOT_N,
      lineWidth: theme.auxWidth,
    });
    const formula = new Formula(
      scope,
      areas.formula,
      [
        '\\begin{aligned}',
        `\\kappa &= \\frac{|\\mathbf{Q}' \\times \\mathbf{Q}''|}{|\\mathbf{Q}'|^3} = ${texCell('kappa')}, \\quad \\tfrac{1}{\\kappa} = ${texCell('rho')} &`,
        `\\hat{\\mathbf{T}} &= \\frac{\\mathbf{Q}'}{|\\mathbf{Q}'|} = (${texCell('tx')}, ${texCell('ty')}, ${texCell('tz')}) \\\\`,
        `\\tau &= \\frac{(\\mathbf{Q}' \\times \\mathbf{Q}'') \\cdot \\mathbf{Q}'''}{|\\mathbf{Q}' \\times \\mathbf{Q}''|^2} = ${texCell('tau')} &`,
        `\\hat{\\mathbf{B}} &= \\frac{\\mathbf{Q}' \\times \\mathbf{Q}''}{|\\mathbf{Q}' \\times \\mathbf{Q}''|} = (${texCell('bx')}, ${texCell('by')}, ${texCell('bz')}) \\\\`,
        `& & \\hat{\\mathbf{N}} &= \\hat{\\mathbf{B}} \\times \\hat{\\mathbf{T}} = (${texCell('nx')}, ${texCell('ny')}, ${texCell('nz')})`,
        '\\end{aligned}',
      ].join(' '),
      CELLS,
      { label: s.formulaLabel, widest: '−0.000' },
    );
    const { warning } = caption(areas.caption, s.caption);

    const samples = new Float32Array(3 * CURVE_SAMPLES);
    const d1s = new Float64Array(3 * PLOT_N), d2s = new Float64Array(3 * PLOT_N), d3s = new Float64Array(3 * PLOT_N);
    const plotN = new Float64Array(3 * PLOT_N), kappa = new Float64Array(PLOT_N), tau = new Float64Array(PLOT_N);
    const ring = new Float32Array(3 * CIRCLE_N);
    const q = [0, 0, 0], d1 = [0, 0, 0], d2 = [0, 0, 0], d3 = [0, 0, 0], tip = [0, 0, 0], c = [0, 0, 0];
    const frameOut: FrenetFrame = { T: [0, 0, 0], N: [0, 0, 0], B: [0, 0, 0], curvature: 0, torsion: 0 };
    let frame: FrenetFrame | null = null;
    let hasFlip = false;
    const cursor = [0, 0];

    function updateCurve(): void {
      const spline = editor.spline;
      spline.sampleInto(samples, CURVE_SAMPLES);
      curve.setPoints(samples, CURVE_SAMPLES, 3);
      spline.sampleInto(d1s, PLOT_N, 1);
      spline.sampleInto(d2s, PLOT_N, 2);
      spline.sampleInto(d3s, PLOT_N, 3);
      frenetFramesInto(plotN, d1s, d2s, d3s, kappa, tau);
      let lo = 0, hi = 0;
      hasFlip = false;
      let prev = -1;
      for (let k = 0; k < PLOT_N; k++) {
        const defined = plotN[3 * k] !== 0 || plotN[3 * k + 1] !== 0 || plotN[3 * k + 2] !== 0;
        if (!defined) tau[k] = NaN; // a gap in the plot: no frame, no torsion
        else {
          if (prev >= 0 && plotN[3 * prev] * plotN[3 * k] + plotN[3 * prev + 1] * plotN[3 * k + 1] + plotN[3 * prev + 2] * plotN[3 * k + 2] < 0) hasFlip = true;
          prev = k;
        }
        const kv = kappa[k], tv = tau[k];
        if (kv < lo) lo = kv;
        if (kv > hi) hi = kv;
        if (tv < lo) lo = tv; // NaN (no frame) compares false
        if (tv > hi) hi = tv;
      }
      yLo = lo;
      yHi = hi;
      plotSeries.request(); // every third move of a drag (SVG is dear), every change otherwise
    }
    let yLo = 0, yHi = 0;
    const plotSeries = new GestureThrottle(() => {
      const pad = 0.1 * Math.max(yHi - yLo, 0.1);
      plot.setDomain(null, [Math.floor((yLo - pad) * 10) / 10, Math.ceil((yHi + pad) * 10) / 10]);
      plot.setSeriesData(0, null, kappa, PLOT_N);
      plot.setSeriesData(1, null, tau, PLOT_N);
    });

    /** The live numbers of the frame at t (κ, 1/κ, τ, T̂, N̂, B̂), or T̂ alone where there is no frame. */
    const numbers = new GestureThrottle(() => {
      const f = frame;
      if (f) {
        formula.set('kappa', f.curvature, 3);
        formula.set('tau', f.torsion, 3);
        const rho = f.curvature > 0 ? 1 / f.curvature : Infinity;
        if (rho <= 1e4) formula.set('rho', rho, 3);
        else formula.setText('rho', '∞');
        for (let j = 0; j < 3; j++) {
          formula.set(VECTOR_CELLS.T[j], f.T[j], 3);
          formula.set(VECTOR_CELLS.N[j], f.N[j], 3);
          formula.set(VECTOR_CELLS.B[j], f.B[j], 3);
        }
      } else {
        const speed = Math.sqrt(d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2]);
        for (let j = 0; j < 3; j++) {
          formula.set(VECTOR_CELLS.T[j], d1[j] / speed, 3);
          formula.setText(VECTOR_CELLS.N[j], '—');
          formula.setText(VECTOR_CELLS.B[j], '—');
        }
        formula.setText('kappa', '0');
        formula.setText('rho', '∞');
        formula.setText('tau', '—');
      }
    });

    function updateFrame(st: FrenetState): void {
      const spline = editor.spline;
      const u = st.t * spline.segmentCount;
      spline.point(u, q);
      spline.derivative(u, 1, d1);
      spline.derivative(u, 2, d2);
      spline.derivative(u, 3, d3);
      frame = frenetFrame(d1, d2, d3, frameOut);
      point.setPosition(q);
      labels.Q.setPosition(q);
      const speed = Math.sqrt(d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2]);
      // T̂ exists wherever the curve moves (the editor refuses curves that stop), even without a frame.
      for (let j = 0; j < 3; j++) tip[j] = q[j] + (ARROW * d1[j]) / speed;
      arrows.T.set(q, tip);
      labels.T.setPosition(tip);
      const f = frame;
      arrows.N.visible = arrows.B.visible = !!f;
      labels.N.visible = labels.B.visible = !!f;
      labels.undefined.visible = !f;
      labels.undefined.setPosition(q);
      if (f) {
        for (let j = 0; j < 3; j++) tip[j] = q[j] + ARROW * f.N[j];
        arrows.N.set(q, tip);
        labels.N.setPosition(tip);
        for (let j = 0; j < 3; j++) tip[j] = q[j] + ARROW * f.B[j];
        arrows.B.set(q, tip);
        labels.B.setPosition(tip);
      }
      const rho = f && f.curvature > 0 ? 1 / f.curvature : Infinity;
      const showCircle = !!f && st.circle && rho <= MAX_RADIUS;
      circle.visible = radius.visible = centre.visible = showCircle;
      if (f && showCircle) {
        for (let j = 0; j < 3; j++) c[j] = q[j] + rho * f.N[j];
        for (let k = 0; k < CIRCLE_N; k++) {
          const phi = (2 * Math.PI * k) / (CIRCLE_N - 1);
          const a = -Math.cos(phi) * rho, b = Math.sin(phi) * rho;
          for (let j = 0; j < 3; j++) ring[3 * k + j] = c[j] + a * f.N[j] + b * f.T[j];
        }
        circle.setPoints(ring, CIRCLE_N, 3);
        radius.setSegment(q, c);
        centre.setPosition(c);
      }
      numbers.request(); // the formula's cells: every third move of a drag, every change otherwise
      cursor[0] = f ? f.curvature : 0;
      cursor[1] = f ? f.torsion : NaN;
      plot.setCursor(st.t, cursor);
      setRichText(warning, !f ? s.undefinedNote : hasFlip ? s.flipNote : '');
    }

    function update(st: FrenetState, prev?: FrenetState): void {
      if (!prev || prev.points !== st.points || prev.closed !== st.closed) {
        editor.sync();
        updateCurve();
      }
      updateFrame(st);
      param.sync(st.t);
      circleBox.set(st.circle);
      view.invalidate();
    }
    update(store.state);
    scope.onDispose(
      store.subscribe((st, prev) => {
        update(st, prev);
        ctx.changed();
      }),
    );

    return {
      getState: () => store.state,
      setState: (patch) => store.set(editor.acceptPatch(patch)),
      actions: {
        ...param.actions,
        resetView: () => view.resetView(),
        resetState: () => store.set(initial),
      },
      probe: () => ({
        t: store.state.t,
        preset: editor.preset,
        q: [...q],
        defined: !!frame,
        T: frame ? [...frame.T] : null,
        N: frame ? [...frame.N] : null,
        B: frame ? [...frame.B] : null,
        curvature: frame ? frame.curvature : null,
        torsion: frame ? frame.torsion : null,
        circle: frame && store.state.circle && frame.curvature > 1 / MAX_RADIUS ? { centre: [...c], radius: 1 / frame.curvature } : null,
        arrowsShown: { N: !!frame, B: !!frame },
      }),
    };
  },
});
