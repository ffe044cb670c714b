import { countFlips, curvature, finiteExtent, frenetFrame, frenetFramesInto, niceRange, osculatingCircleInto, torsion, vec, type FrenetFrame } from '../../core';
import { Disc } from '../../render/marks';
import { ThickLine } from '../../render/thick-line';
import { boundCheckbox, boundParameter } from '../../ui/bound-controls';
import { button, setRichText } from '../../ui/controls';
import { } from '../../ui/curve-editor-3d';
import { FrameArrows, curvatureSeries, curveStage, framingPlot, keepMovingCurve } from '../../ui/curve-widget-3d';
import { alignedFormula } from '../../ui/formula';
import { GestureThrottle } from '../../ui/gesture-throttle';
import { Label } from '../../ui/labels';
import { caption, viewTitle, widgetFrame } from '../../ui/layout';
import { texCell } from '../../ui/tex';
import { defineWidget } from '../types';
import { framingCurve } from '../../ui/curve-editor-3d';
import { say, spokenNumber, spokenPoint } from '../../ui/spoken';
import { schema } from './schema';
import { STRINGS } from './strings';

const CURVE_SAMPLES = 257;
const PLOT_N = 129;
const CIRCLE_N = 65;
const ARROW = 1.3;
/** Above this radius the osculating circle is not drawn (it would be a line across the view). */
const MAX_RADIUS = 40;
const CELLS = ['kappa', 'tau', 'rho', 'tx', 'ty', 'tz', 'nx', 'ny', 'nz', 'bx', 'by', 'bz'] as const;

/** Formula cells set as vectors (constants: no array per move). */
const CELLS_TX_TY_TZ = ['tx', 'ty', 'tz'] as const;
const CELLS_NX_NY_NZ = ['nx', 'ny', 'nz'] as const;
const CELLS_BX_BY_BZ = ['bx', 'by', 'bz'] as const;

export default defineWidget({
  schema,
  describe(st, lang) {
    const spline = framingCurve(st.points, st.closed);
    const u = st.t * spline.segmentCount;
    const d1 = spline.derivative(u, 1, [0, 0, 0]);
    const d2 = spline.derivative(u, 2, [0, 0, 0]);
    const d3 = spline.derivative(u, 3, [0, 0, 0]);
    const kappa = curvature(d1, d2);
    return say(STRINGS, lang, st.closed ? 'stateClosed' : 'state', { n: st.points.length, t: spokenNumber(st.t), q: spokenPoint(spline.point(u, [0, 0, 0])), kappa: spokenNumber(kappa, 3), tau: kappa > 1e-9 ? spokenNumber(torsion(d1, d2, d3), 3) : '—' });
  },
  normalize: keepMovingCurve,
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'frenet', STRINGS, ['controls', 'main', 'side', 'formula', 'caption']);

    const param = boundParameter(ctx, areas.controls, 't', { label: s.tLabel, playLabel: s.play, duration: 8 });
    boundCheckbox(ctx, areas.controls, 'circle', s.circle);
    const stage = { title: s.viewTitle, label: s.viewLabel, position: [4, 9.7, 6.3], target: [0, 1.6, 0], fallback: 'helix' } as const;
    const { view, editor } = curveStage(ctx, areas.main, areas.controls, stage);
    button(scope, areas.controls, s.reset, ctx.reset, s.resetLabel);

    const curve = new ThickLine(view, CURVE_SAMPLES, { color: theme.curve, width: theme.curveWidth, renderOrder: 2 });
    const circle = new ThickLine(view, CIRCLE_N, { color: theme.symbol.N, width: theme.auxWidth, opacity: 0.55, renderOrder: 3 });
    const radius = new ThickLine(view, 2, { color: theme.symbol.N, width: 1.5, opacity: 0.5, renderOrder: 3 });
    const centre = new Disc(view, theme.symbol.N, 4);
    const point = new Disc(view, theme.symbol.q, theme.handleRadius * 0.75);
    const arrows = new FrameArrows(
      view,
      [
        { tex: '\\hat{\\mathbf{T}}', color: theme.symbol.T },
        { tex: '\\hat{\\mathbf{N}}', color: theme.symbol.N },
        { tex: '\\hat{\\mathbf{B}}', color: theme.symbol.B },
      ],
      theme.auxWidth + 1,
    );
    const labelQ = new Label(view, '\\mathbf{Q}(t)', { color: theme.symbol.q, offset: [-12, 16], className: 'ib-label-end' });
    const labelUndefined = new Label(view, s.undefinedTex, { color: theme.cursor, offset: [12, 34] });

    viewTitle(areas.side, s.plotTitle);
    const series = curvatureSeries(theme, s.kappaSeries, s.tauSeries);
    const plot = framingPlot(ctx, areas.side, { label: s.plotLabel, xTex: 't', series, onScrub: (t) => store.set({ t: param.round(t) }) });
    const formula = alignedFormula(scope, areas.formula, CELLS, { label: s.formulaLabel, widest: '−0.000' }, [
      `\\kappa &= \\frac{|\\mathbf{Q}' \\times \\mathbf{Q}''|}{|\\mathbf{Q}'|^3} = ${texCell('kappa')}, \\quad \\tfrac{1}{\\kappa} = ${texCell('rho')} &`,
      `\\hat{\\mathbf{T}} &= \\frac{\\mathbf{Q}'}{|\\mathbf{Q}'|} = (${texCell('tx')}, ${texCell('ty')}, ${texCell('tz')}) \\\\`,
      `\\tau &= \\frac{(\\mathbf{Q}' \\times \\mathbf{Q}'') \\cdot \\mathbf{Q}'''}{|\\mathbf{Q}' \\times \\mathbf{Q}''|^2} = ${texCell('tau')} &`,
      `\\hat{\\mathbf{B}} &= \\frac{\\mathbf{Q}' \\times \\mathbf{Q}''}{|\\mathbf{Q}' \\times \\mathbf{Q}''|} = (${texCell('bx')}, ${texCell('by')}, ${texCell('bz')}) \\\\`,
      `& & \\hat{\\mathbf{N}} &= \\hat{\\mathbf{B}} \\times \\hat{\\mathbf{T}} = (${texCell('nx')}, ${texCell('ny')}, ${texCell('nz')})`,
    ]);
    const { warning } = caption(areas.caption, s.caption);

    const samples = new Float32Array(3 * CURVE_SAMPLES);
    const d1s = new Float64Array(3 * PLOT_N), d2s = new Float64Array(3 * PLOT_N), d3s = new Float64Array(3 * PLOT_N);
    const plotN = new Float64Array(3 * PLOT_N), kappa = new Float64Array(PLOT_N), tau = new Float64Array(PLOT_N);
    const ring = new Float32Array(3 * CIRCLE_N);
    const q = [0, 0, 0], d1 = [0, 0, 0], d2 = [0, 0, 0], d3 = [0, 0, 0], T = [0, 0, 0], c = [0, 0, 0];
    const frameOut: FrenetFrame = { T: [0, 0, 0], N: [0, 0, 0], B: [0, 0, 0], curvature: 0, torsion: 0 };
    let frame: FrenetFrame | null = null;
    let hasFlip = false;
    const cursor = [0, 0];
    const extent: [number, number] = [0, 0];

    // κ and τ over t (a gap in τ where there is no frame): every third move of a drag (SVG is dear), every change otherwise.
    const plotSeries = new GestureThrottle(() => {
      finiteExtent([kappa, tau], PLOT_N, extent);
      plot.setDomain(null, niceRange(Math.min(extent[0], 0), Math.max(extent[1], 0)));
      plot.setSeriesData(0, null, kappa, PLOT_N);
      plot.setSeriesData(1, null, tau, PLOT_N);
    });
    store.watch(['points', 'closed'], () => {
      const spline = editor.spline;
      spline.sampleInto(samples, CURVE_SAMPLES);
      curve.setPoints(samples, CURVE_SAMPLES, 3);
      spline.sampleInto(d1s, PLOT_N, 1);
      spline.sampleInto(d2s, PLOT_N, 2);
      spline.sampleInto(d3s, PLOT_N, 3);
      frenetFramesInto(plotN, d1s, d2s, d3s, kappa, tau);
      for (let k = 0; k < PLOT_N; k++) if (plotN[3 * k] === 0 && plotN[3 * k + 1] === 0 && plotN[3 * k + 2] === 0) tau[k] = NaN;
      hasFlip = countFlips(plotN, PLOT_N) > 0;
      plotSeries.request();
    });

    /** The live numbers of the frame at t (κ, 1/κ, τ, T̂, N̂, B̂), or T̂ alone where there is no frame. */
    const numbers = new GestureThrottle(() => {
      const f = frame;
      if (f) formula.set('kappa', f.curvature, 3);
      else formula.setText('kappa', '0');
      const rho = f && f.curvature > 0 ? 1 / f.curvature : Infinity;
      if (rho <= 1e4) formula.set('rho', rho, 3);
      else formula.setText('rho', '∞');
      if (f) formula.set('tau', f.torsion, 3);
      else formula.setText('tau', '—');
      formula.setVector(CELLS_TX_TY_TZ, T, 3);
      formula.setVector(CELLS_NX_NY_NZ, f && f.N, 3);
      formula.setVector(CELLS_BX_BY_BZ, f && f.B, 3);
    });

    store.watch(['points', 'closed', 't', 'circle'], (st) => {
      const spline = editor.spline;
      const u = st.t * spline.segmentCount;
      spline.point(u, q);
      spline.derivative(u, 1, d1);
      spline.derivative(u, 2, d2);
      spline.derivative(u, 3, d3);
      const f = (frame = frenetFrame(d1, d2, d3, frameOut));
      point.setPosition(q);
      labelQ.setPosition(q);
      // T̂ exists wherever the curve moves (the editor refuses curves that stop), even without a frame.
      vec.normalize(T, d1);
      arrows.set(0, q, T, ARROW);
      arrows.arrows.setCount(f ? 3 : 1);
      arrows.labels[1].visible = arrows.labels[2].visible = !!f;
      labelUndefined.visible = !f;
      labelUndefined.setPosition(q);
      if (f) {
        arrows.set(1, q, f.N, ARROW);
        arrows.set(2, q, f.B, ARROW);
      }
      const rho = f && f.curvature > 0 ? 1 / f.curvature : Infinity;
      const showCircle = !!f && st.circle && rho <= MAX_RADIUS;
      circle.visible = radius.visible = centre.visible = showCircle;
      if (f && showCircle) {
        circle.setPoints(osculatingCircleInto(ring, CIRCLE_N, q, f.T, f.N, rho, c), CIRCLE_N, 3);
        radius.setSegment(q, c);
        centre.setPosition(c);
      }
      numbers.request(); // the formula's cells: every third move of a drag, every change otherwise
      cursor[0] = f ? f.curvature : 0;
      cursor[1] = f ? f.torsion : NaN;
      plot.setCursor(st.t, cursor);
      setRichText(warning, !f ? s.undefinedNote : hasFlip ? s.flipNote : '');
      view.invalidate();
    });

    return {
      actions: { ...param.actions, resetView: () => view.resetView() },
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
