import { HERMITE, basisWeights, cubicConstraintRow, hermiteSpline, type Spline, vec } from '../../core';
import { Arrow, Disc } from '../../render/marks';
import { ThickLine } from '../../render/thick-line';
import { boundCheckbox, boundParameter, boundVisible, parameterPlot } from '../../ui/bound-controls';
import { button, setRichText } from '../../ui/controls';
import { curveParameterHandle } from '../../ui/curve-points';
import { alignedFormula } from '../../ui/formula';
import { HandleLayer } from '../../ui/handles';
import { Label } from '../../ui/labels';
import { planeView } from '../../ui/figure-view';
import { caption, viewTitle, widgetFrame } from '../../ui/layout';
import { texCell, texCellMatrix, texMatrix } from '../../ui/tex';
import { defineWidget } from '../types';
import { say, spokenNumber, spokenPoint } from '../../ui/spoken';
import { schema } from './schema';
import { STRINGS } from './strings';

const SAMPLES = 257;
/** Tangent arrows are drawn at a third of v: then v0's tip is exactly the Bezier point P1 = p0 + v0/3. */
const ARROW_SCALE = 1 / 3;
const CELLS = ['t3', 't2', 't1', 'd3', 'd2', 'd1', 'qx', 'qy', 'dqx', 'dqy', 'g00', 'g01', 'g10', 'g11', 'g20', 'g21', 'g30', 'g31'] as const;

/** Formula cells set as vectors (constants: no array per move). */
const CELLS_T3_T2_T1 = ['t3', 't2', 't1'] as const;
const CELLS_D3_D2_D1 = ['d3', 'd2', 'd1'] as const;
const CELLS_QX_QY = ['qx', 'qy'] as const;
const CELLS_DQX_DQY = ['dqx', 'dqy'] as const;

export default defineWidget({
  schema,
  describe(st, lang) {
    const q = hermiteSpline([st.p0, st.p1], [st.v0, st.v1]).point(st.t, [0, 0]);
    return say(STRINGS, lang, 'state', { p0: spokenPoint(st.p0), p1: spokenPoint(st.p1), v0: spokenPoint(st.v0), v1: spokenPoint(st.v1), t: spokenNumber(st.t), q: spokenPoint(q) });
  },
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'hermite', STRINGS, ['main', 'side', 'formula', 'controls', 'caption']);

    // ---- 1. Curve view -------------------------------------------------------------------------
    const view = planeView(ctx, areas.main, s.viewTitle, s.viewLabel, { xmin: -6.5, xmax: 6.5, ymin: -4, ymax: 4 });
    const curve = new ThickLine(view, SAMPLES, { color: theme.curve, width: theme.curveWidth, renderOrder: 2 });
    const samples = new Float32Array(SAMPLES * 2);
    const arrowV0 = new Arrow(view, theme.symbol.v0, theme.auxWidth);
    const arrowV1 = new Arrow(view, theme.symbol.v1, theme.auxWidth);
    const arrowQ = new Arrow(view, theme.symbol.q, theme.auxWidth);
    const bezierLeg = new ThickLine(view, 2, { color: theme.symbol.ghost, width: 1.5, opacity: 0.8 });
    const bezierP2 = new Disc(view, theme.symbol.ghost, theme.handleRadius * 0.6, { hollow: true });
    const labels = {
      p0: new Label(view, '\\mathbf{p}_0', { color: theme.symbol.p0, offset: [-14, 18], className: 'ib-label-end' }),
      p1: new Label(view, '\\mathbf{p}_1', { color: theme.symbol.p1, offset: [12, 18] }),
      v0: new Label(view, '\\tfrac{1}{3}\\mathbf{v}_0', { color: theme.symbol.v0, offset: [12, -14] }),
      v1: new Label(view, '\\tfrac{1}{3}\\mathbf{v}_1', { color: theme.symbol.v1, offset: [12, -14] }),
      q: new Label(view, '\\mathbf{Q}(t)', { color: theme.symbol.q, offset: [12, 16] }),
      p2: new Label(view, 'P_2', { color: theme.muted, offset: [10, -12] }),
    };

    let spline: Spline = hermiteSpline([store.state.p0, store.state.p1], [store.state.v0, store.state.v1]);
    const q = [0, 0];
    const dq = [0, 0];
    const tip0 = [0, 0];
    const tip1 = [0, 0];
    const qTip = [0, 0];
    const p2 = [0, 0];

    // ---- Controls: t (slider, play, shortcuts, the Q(t) nudge) ------------------------------------
    const param = boundParameter(ctx, areas.controls, 't', { label: s.tLabel, playLabel: s.play, duration: 3 });
    boundCheckbox(ctx, areas.controls, 'bezier', s.bezier);
    button(scope, areas.controls, s.reset, ctx.reset, s.resetLabel);
    const { warning } = caption(areas.caption, s.caption);

    // Tab order p0, v0 tip, p1, v1 tip, Q(t). Where they overlap, a tangent tip wins over its point (so a
    // zero tangent can be pulled out again) and both win over Q(t) (which sits on p0 at t = 0).
    const handles = new HandleLayer(view, theme);
    const tangent = (key: 'v0' | 'v1', base: 'p0' | 'p1', label: string) =>
      handles.addVector({
        name: key,
        label,
        color: theme.symbol[key],
        hollow: true,
        layer: 3,
        scale: ARROW_SCALE,
        base: () => store.state[base],
        vector: () => store.state[key],
        setVector: (v) => store.set({ [key]: v }),
      });
    handles.add({ name: 'p0', label: s.p0, color: theme.symbol.p0, layer: 2, get: () => store.state.p0, set: (p) => store.set({ p0: p }) });
    tangent('v0', 'p0', s.v0Tip);
    handles.add({ name: 'p1', label: s.p1, color: theme.symbol.p1, layer: 2, get: () => store.state.p1, set: (p) => store.set({ p1: p }) });
    tangent('v1', 'p1', s.v1Tip);
    // → and ↑ advance t by 0.01 (Shift 0.1, Alt 0.001), ← and ↓ go back.
    handles.add(
      curveParameterHandle({ label: s.q, color: theme.symbol.q, layer: 1, point: q, curve: () => spline, set: (t) => store.set({ t }), nudge: param.nudge, spoken: () => `Q(${spokenNumber(store.state.t)}) = ${spokenPoint(q)}` }),
    );

    // ---- 2. Basis view -------------------------------------------------------------------------
    const basisNames = ['p_0', 'p_1', 'v_0', 'v_1'] as const;
    const basisColors = [theme.symbol.p0, theme.symbol.p1, theme.symbol.v0, theme.symbol.v1];
    viewTitle(areas.side, s.basisTitle);
    const plot = parameterPlot(ctx, areas.side, param, {
      label: s.basisLabel,
      yDomain: [-0.25, 1.05],
      series: basisNames.map((n, i) => ({ tex: `H_{${n}}(t)`, label: `H ${n.replace('_', '')}`, color: basisColors[i] })),
      lineWidth: theme.auxWidth + 0.5,
    });
    const w = [0, 0, 0, 0];
    for (let i = 0; i < 4; i++) plot.setSeriesFunction(i, (t) => basisWeights(HERMITE, t, w)[i]);

    // ---- 3. Formula view -----------------------------------------------------------------------
    const formula = alignedFormula(scope, areas.formula, CELLS, { label: s.formulaLabel }, [
      `\\mathbf{Q}(t) &= \\begin{bmatrix} t^3 & t^2 & t & 1 \\end{bmatrix} \\cdot M_H \\cdot \\begin{bmatrix} \\mathbf{p}_0 & \\mathbf{p}_1 & \\mathbf{v}_0 & \\mathbf{v}_1 \\end{bmatrix}^T \\\\[2pt]`,
      `&= \\begin{bmatrix} ${texCell('t3')} & ${texCell('t2')} & ${texCell('t1')} & 1 \\end{bmatrix} \\cdot ${texMatrix(HERMITE)} \\cdot ${texCellMatrix('g', 4, 2)} = \\begin{bmatrix} ${texCell('qx')} & ${texCell('qy')} \\end{bmatrix} \\\\[2pt]`,
      `\\mathbf{Q}'(t) &= \\begin{bmatrix} ${texCell('d3')} & ${texCell('d2')} & ${texCell('d1')} & 0 \\end{bmatrix} \\cdot M_H \\cdot G = \\begin{bmatrix} ${texCell('dqx')} & ${texCell('dqy')} \\end{bmatrix}`,
    ]);

    // ---- Linking: each part declares the fields it reads ------------------------------------------
    const row = [0, 0, 0, 0];
    const tRow = [0, 0, 0, 0];
    const gCells = [['g00', 'g01'], ['g10', 'g11'], ['g20', 'g21'], ['g30', 'g31']] as const;
    store.watch(['p0', 'p1', 'v0', 'v1'], (st) => {
      spline = hermiteSpline([st.p0, st.p1], [st.v0, st.v1]);
      spline.sampleInto(samples, SAMPLES);
      curve.setPoints(samples, SAMPLES, 2);
      vec.scaleAndAdd(tip0, st.p0, st.v0, ARROW_SCALE);
      vec.scaleAndAdd(tip1, st.p1, st.v1, ARROW_SCALE);
      vec.scaleAndAdd(p2, st.p1, st.v1, -ARROW_SCALE);
      arrowV0.set(st.p0, tip0);
      arrowV1.set(st.p1, tip1);
      bezierLeg.setSegment(st.p1, p2);
      bezierP2.setPosition(p2);
      labels.p0.setPosition(st.p0);
      labels.p1.setPosition(st.p1);
      labels.v0.setPosition(tip0);
      labels.v1.setPosition(tip1);
      labels.p2.setPosition(p2);
      const rows = [st.p0, st.p1, st.v0, st.v1];
      for (let r = 0; r < 4; r++) for (let c = 0; c < 2; c++) formula.set(gCells[r][c], rows[r][c]);
      // setRichText re-typesets only when the message changes (not on every move while a tangent is zero).
      setRichText(warning, (Math.hypot(st.v0[0], st.v0[1]) < 1e-9 ? s.v0Zero : '') + (Math.hypot(st.v1[0], st.v1[1]) < 1e-9 ? s.v1Zero : ''));
      view.invalidate();
    });
    store.watch(['p0', 'p1', 'v0', 'v1', 't'], (st) => {
      spline.point(st.t, q);
      spline.derivative(st.t, 1, dq);
      vec.scaleAndAdd(qTip, q, dq, ARROW_SCALE);
      arrowQ.set(q, qTip);
      labels.q.setPosition(q);
      plot.setCursor(st.t, basisWeights(HERMITE, st.t, row));
      formula.setVector(CELLS_T3_T2_T1, cubicConstraintRow('point', st.t, tRow), 3);
      formula.setVector(CELLS_D3_D2_D1, cubicConstraintRow('tangent', st.t, tRow), 3);
      formula.setVector(CELLS_QX_QY, q);
      formula.setVector(CELLS_DQX_DQY, dq);
      view.invalidate();
    });
    boundVisible(ctx, view, 'bezier', [bezierLeg, bezierP2, labels.p2]);

    return { actions: { ...param.actions, resetView: () => view.resetView() } };
  },
});
