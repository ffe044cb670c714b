import { EXPRESSION_LIMITS, readPlaneCurve, samplePlaneCurveInto, signGridInto, texPiMultiple, unitArcInto, type PlaneCurve, type PlaneCurveField, type PlaneCurveProblem, type PlaneCurveTexts } from '../../core';
import { Dots } from '../../render/dots';
import { Grid2D } from '../../render/grid';
import { Disc } from '../../render/marks';
import { ThickLine } from '../../render/thick-line';
import { View } from '../../render/view';
import { boundParameter } from '../../ui/bound-controls';
import { button, setRichText } from '../../ui/controls';
import { Formula } from '../../ui/formula';
import { GestureThrottle } from '../../ui/gesture-throttle';
import { HandleLayer } from '../../ui/handles';
import { fill } from '../../ui/i18n';
import { Label } from '../../ui/labels';
import { caption, statusLine, viewHost, viewTitle, widgetFrame } from '../../ui/layout';
import { planeView } from '../../ui/figure-view';
import type { ParameterOptions } from '../../ui/parameter';
import { renderTex, texCell } from '../../ui/tex';
import { textField, type TextField } from '../../ui/text-field';
import { unrecorded } from '../../ui/history';
import type { StateOf } from '../schema';
import { defineWidget } from '../types';
import { say, spokenNumber, spokenPoint } from '../../ui/spoken';
import { BOUND_LENGTH, FORMULA_LENGTH, MAX_END, MAX_SPAN, TAU, schema } from './schema';
import { STRINGS } from './strings';
import './style.css';

/** Typed values beyond this are treated as "too large" gaps (they would leave any view). */
const DRAWABLE = 1e6;
const CUSTOM_SAMPLES = 801;
const EXPLICIT_SAMPLES = 301;
const CIRCLE_SAMPLES = 181;
const FIELD_STEP = 0.1;
const FIELD_X = 1.6;
const FIELD_Y = 1.4;
/** The sign field covers more than the home bounds: the small views are taller than wide. */
const SHADE_X = 2;
const SHADE_Y = 2.6;
/** |y| below this at the point: the explicit form is at its vertical tangent (dy/dx shown as ∞). */
const VERTICAL = 1e-3;

type ParametricState = StateOf<typeof schema>;
type TextKey = PlaneCurveField;
const TEXT_KEYS = ['x', 'y', 'from', 'to'] as const;

const PRESETS = [
  { name: 'circle', x: 'cos(t)', y: 'sin(t)', from: '0', to: '2pi' },
  { name: 'ellipse', x: '2cos(t)', y: 'sin(t)', from: '0', to: '2pi' },
  { name: 'lissajous', x: '1.8sin(3t)', y: '1.5sin(2t)', from: '0', to: '2pi' },
  { name: 'spiral', x: 't cos(t)/(3pi)', y: 't sin(t)/(3pi)', from: '0', to: '6pi' },
] as const;

const DEFAULT_TEXTS: PlaneCurveTexts = { x: schema.x.default, y: schema.y.default, from: schema.from.default, to: schema.to.default };
const textsOf = (st: PlaneCurveTexts): PlaneCurveTexts => ({ x: st.x, y: st.y, from: st.from, to: st.to });
const sameTexts = (a: PlaneCurveTexts, b: PlaneCurveTexts) => TEXT_KEYS.every((k) => a[k] === b[k]);

/** The typed curve of four texts and whether any of its samples can be drawn (the last one read is kept: u moves read it often). */
let last: { texts: PlaneCurveTexts; curve: PlaneCurve | null; visible: boolean } | null = null;
function curveOf(texts: PlaneCurveTexts): { curve: PlaneCurve | null; visible: boolean } {
  if (last && sameTexts(last.texts, texts)) return last;
  const { curve } = readPlaneCurve(texts, { maxEnd: MAX_END, maxSpan: MAX_SPAN });
  const visible = !!curve && samplePlaneCurveInto(null, curve.fx, curve.fy, curve.from, curve.to, CUSTOM_SAMPLES, DRAWABLE) < CUSTOM_SAMPLES;
  last = { texts: textsOf(texts), curve: curve ?? null, visible };
  return last;
}

/** Formula cells set as vectors (constants: no array per move). */
const CELLS_X_Y = ['x', 'y'] as const;
const CELLS_QX_QY = ['qx', 'qy'] as const;

export default defineWidget({
  schema,
  describe(st, lang) {
    return say(STRINGS, lang, 'state', { t: spokenNumber(st.t, 3), q: spokenPoint([Math.cos(st.t), Math.sin(st.t)]), probe: spokenPoint(st.probe), x: st.x, y: st.y, from: st.from, to: st.to, u: spokenNumber(st.u, 3) });
  },
  /**
   * Typed text that does not give a drawable curve (setState, a Reset to such a link) is refused: the curve in
   * force stays (the link the widget opens with is left to mount, which says why it falls back). u stays on
   * the curve's interval.
   */
  normalize(st, prev) {
    let next = st;
    if (st !== prev && !sameTexts(st, prev) && !curveOf(st).visible) next = { ...st, ...textsOf(prev) };
    const { curve } = curveOf(next);
    if (!curve) return next;
    const u = Math.min(Math.max(next.u, curve.from), curve.to);
    return u === next.u ? next : { ...next, u };
  },
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'parametric', STRINGS, ['controls', 'main', 'side', 'caption']);

    // ---- Reading the typed curve --------------------------------------------------------------------
    const problemText = (p: PlaneCurveProblem) => {
      if (p.code !== 'expression') return p.code === 'order' ? s['err-order'] : fill(s[`err-${p.code}`], { max: p.code === 'range' ? MAX_END : MAX_SPAN });
      const e = p.error;
      const max = e.code === 'too-long' ? EXPRESSION_LIMITS.maxLength : EXPRESSION_LIMITS.maxDepth;
      return fill(s.at, { pos: e.position + 1 }) + fill(s[`err-${e.code}` as keyof typeof s], { found: e.found, max });
    };
    // A link whose typed curve does not read falls back to the default curve, with a notice.
    if (!curveOf(store.state).visible) {
      const { problems } = readPlaneCurve(store.state, { maxEnd: MAX_END, maxSpan: MAX_SPAN });
      const fields = Object.entries(problems ?? {}) as [TextKey, PlaneCurveProblem][];
      const fallback = (field: TextKey) => fill(s.badLink, { field, text: store.state[field], reason: problemText(problems![field]!), fallback: DEFAULT_TEXTS[field] });
      ctx.notify(problems ? fields.map(([field]) => fallback(field)) : [s.nothing]);
      unrecorded(() => store.set(DEFAULT_TEXTS));
    }
    const initial = store.state;
    const samples = new Float64Array(CUSTOM_SAMPLES * 2);
    let curve = curveOf(initial).curve!;

    // ---- Controls -------------------------------------------------------------------------------------
    /** A parameter of the state (t of the circle, u of the typed curve): 0.001 steps, 2 digits, a pass in 6 s. */
    const parameter = (where: HTMLElement, key: 't' | 'u', text: [tex: string, label: string, play: string], range: [number, number], more: Partial<ParameterOptions> = {}) =>
      boundParameter(ctx, where, key, { tex: text[0], label: text[1], playLabel: text[2], min: range[0], max: range[1], digits: 2, duration: 6, ...more });
    const param = parameter(areas.controls, 't', ['t', s.tLabel, s.play], [0, TAU], { nudgeSteps: { normal: 0.05, coarse: 0.5, fine: 0.005 }, deckStep: Math.PI / 4 });
    button(scope, areas.controls, s.reset, ctx.reset, s.resetLabel);

    // ---- The three forms of the circle --------------------------------------------------------------
    const forms = scope.element(areas.main, 'div', 'ib-parametric-forms');
    const card = () => scope.element(forms, 'div', 'ib-parametric-card');
    const circleBounds = { xmin: -FIELD_X, xmax: FIELD_X, ymin: -FIELD_Y, ymax: FIELD_Y };
    const smallView = (where: HTMLElement, title: string, label: string) =>
      new View(scope, ctx.stage, viewHost(where, title), { kind: '2d', label, bounds: circleBounds, panZoom: false, background: theme.background });

    // Explicit: y = ±√(1 − x²) sampled over x beyond ±1 — where the root is not real the branch simply stops.
    const explicitCard = card();
    const explicitView = smallView(explicitCard, s.explicitTitle, s.explicitLabel);
    new Grid2D(explicitView, theme);
    const upper = new ThickLine(explicitView, EXPLICIT_SAMPLES, { color: theme.symbol.p0, width: theme.curveWidth });
    const lower = new ThickLine(explicitView, EXPLICIT_SAMPLES, { color: theme.symbol.p1, width: theme.curveWidth });
    const branch = new Float64Array(EXPLICIT_SAMPLES * 2);
    for (const [line, sign] of [
      [upper, 1],
      [lower, -1],
    ] as const) {
      samplePlaneCurveInto(branch, (x) => x, (x) => sign * Math.sqrt(1 - x * x), -FIELD_X, FIELD_X, EXPLICIT_SAMPLES, DRAWABLE);
      line.setPointsWithGaps(branch, EXPLICIT_SAMPLES, 2);
    }
    for (const x of [-1, 1]) new ThickLine(explicitView, 2, { color: theme.muted, width: theme.gridWidth + 1 }).setSegment([x, -0.45], [x, 0.45]);
    new Label(explicitView, 'y_+', { color: theme.symbol.p0, offset: [6, -8] }).setPosition([0.55, Math.sqrt(1 - 0.55 * 0.55)]);
    new Label(explicitView, 'y_-', { color: theme.symbol.p1, offset: [6, 18] }).setPosition([0.55, -Math.sqrt(1 - 0.55 * 0.55)]);
    const explicitPoint = new Disc(explicitView, theme.symbol.q, theme.handleRadius * 0.8);
    const explicitFormula = new Formula(
      scope,
      explicitCard,
      `\\begin{aligned} x &= \\cos t = ${texCell('xc')} \\\\ y_\\pm &= \\pm\\sqrt{1 - x^2} = \\pm${texCell('yp')} \\\\ \\tfrac{dy}{dx} &= -\\tfrac{x}{y} = ${texCell('slope')} \\end{aligned}`,
      ['xc', 'yp', 'slope'],
      { label: s.explicitFormulaLabel },
    );
    const explicitNote = statusLine(scope, explicitCard, 'ib-parametric-note');

    // Implicit: the sign of f(x, y) = x² + y² − 1 evaluated at every point of a grid over the view.
    const implicitCard = card();
    const implicitView = smallView(implicitCard, s.implicitTitle, s.implicitLabel);
    const f = (x: number, y: number) => x * x + y * y - 1;
    const nx = Math.round((2 * SHADE_X) / FIELD_STEP) + 1;
    const ny = Math.round((2 * SHADE_Y) / FIELD_STEP) + 1;
    // 2173 dots of 2 px: no white ring and 10-gons (a 24-gon and its ring were 156k triangles a frame, and
    // SwiftShader's drag of the probe paced 178 ms a move; now 96, and the ring no longer nicks the circle).
    const field = new Dots(implicitView, nx * ny, { radius: 2, color: theme.diverging[2], renderOrder: 0, outline: false, segments: 10 });
    // Grid points as k / 10 (exact for 0 and ±1); points on the circle within rounding count as f = 0.
    const fieldXY = new Float64Array(2 * nx * ny);
    const signs = new Int8Array(nx * ny);
    const negative = signGridInto(fieldXY, signs, f, nx, ny, FIELD_STEP);
    for (let k = 0; k < nx * ny; k++) {
      field.setXYZ(k, fieldXY[2 * k], fieldXY[2 * k + 1]);
      field.setColor(k, theme.diverging[signs[k] + 1]);
    }
    field.setCount(nx * ny);
    const circle = new Float64Array(CIRCLE_SAMPLES * 2);
    unitArcInto(circle, TAU, CIRCLE_SAMPLES);
    new ThickLine(implicitView, CIRCLE_SAMPLES, { color: theme.curve, width: theme.curveWidth, renderOrder: 2 }).setPoints(circle, CIRCLE_SAMPLES, 2);
    const implicitHandles = new HandleLayer(implicitView, theme);
    implicitHandles.add({
      name: 'probe',
      label: s.probe,
      color: theme.symbol.control,
      get: () => store.state.probe,
      set: (p) => store.set({ probe: [p[0], p[1]] }),
      constrain: (p) => [Math.min(Math.max(p[0], -FIELD_X), FIELD_X), Math.min(Math.max(p[1], -FIELD_Y), FIELD_Y)],
    });
    const implicitFormula = new Formula(
      scope,
      implicitCard,
      `\\begin{aligned} f(x, y) &= x^2 + y^2 - 1 \\\\ &= (${texCell('px2')})^2 + (${texCell('py2')})^2 - 1 \\\\ &= ${texCell('f')} \\end{aligned}`,
      ['px2', 'py2', 'f'],
      { label: s.implicitFormulaLabel },
    );
    const implicitNote = statusLine(scope, implicitCard, 'ib-parametric-note');

    // Parametric: the point (cos t, sin t), the arc t has walked from t = 0, the radius to the point.
    const parametricCard = card();
    const parametricView = smallView(parametricCard, s.parametricTitle, s.parametricLabel);
    new Grid2D(parametricView, theme);
    new ThickLine(parametricView, CIRCLE_SAMPLES, { color: theme.muted, width: theme.auxWidth, opacity: 0.6 }).setPoints(circle, CIRCLE_SAMPLES, 2);
    const walked = new ThickLine(parametricView, CIRCLE_SAMPLES, { color: theme.curve, width: theme.curveWidth, renderOrder: 2 });
    const radius = new ThickLine(parametricView, 2, { color: theme.muted, width: theme.auxWidth });
    const arc = new Float64Array(CIRCLE_SAMPLES * 2);
    const parametricHandles = new HandleLayer(parametricView, theme);
    const q = [Math.cos(store.state.t), Math.sin(store.state.t)];
    parametricHandles.add({
      name: 'q',
      label: s.point,
      spoken: () => `Q(${spokenNumber(store.state.t, 3)}) = ${spokenPoint(q)}`,
      color: theme.symbol.q,
      get: () => q,
      // Dragging slides the point along the circle: its angle is t.
      constrain: (p) => {
        const r = Math.hypot(p[0], p[1]);
        return r < 1e-9 ? [...q] : [p[0] / r, p[1] / r];
      },
      set: (p) => {
        const angle = Math.atan2(p[1], p[0]);
        param.setValue(angle < 0 ? angle + TAU : angle);
      },
      nudge: (dx, dy, step) => param.stepBy((dx + dy) * (step === 'coarse' ? 0.5 : step === 'fine' ? 0.005 : 0.05)),
    });
    const qLabel = new Label(parametricView, 'Q(t)', { color: theme.symbol.q, offset: [12, -14] });
    const parametricFormula = new Formula(
      scope,
      parametricCard,
      `\\begin{aligned} x &= \\cos(${texCell('t')}) = ${texCell('x')} \\\\ y &= \\sin(${texCell('pt')}) = ${texCell('y')} \\end{aligned}`,
      ['t', 'pt', 'x', 'y'],
      { label: s.parametricFormulaLabel },
    );

    // ---- "What curve does this represent?" ----------------------------------------------------------
    const side = areas.side;
    viewTitle(side, s.customTitle);
    const fieldsHost = scope.element(side, 'div', 'ib-parametric-fields');
    const fields = {} as Record<TextKey, TextField>;
    /** Typed text not yet in force (bad, or waiting for the other end of the interval). */
    const typed: Pick<ParametricState, TextKey> = { x: initial.x, y: initial.y, from: initial.from, to: initial.to };
    const onTyped = (key: TextKey) => (value: string) => {
      typed[key] = value;
      const { problems } = readPlaneCurve(typed, { maxEnd: MAX_END, maxSpan: MAX_SPAN });
      const error = (k: TextKey) => (problems?.[k] ? problemText(problems[k]) : null);
      for (const k of TEXT_KEYS) if (k !== key) fields[k].setError(error(k));
      if (problems) return error(key);
      if (!curveOf(typed).visible) return s.nothing;
      store.set({ ...typed });
      return null;
    };
    const fieldRow = scope.element(fieldsHost, 'div', 'ib-parametric-row');
    fields.x = textField(scope, fieldRow, { name: '$x(t) =$', label: s.xField, value: initial.x, maxLength: FORMULA_LENGTH, size: 16, onInput: onTyped('x') });
    fields.y = textField(scope, fieldRow, { name: '$y(t) =$', label: s.yField, value: initial.y, maxLength: FORMULA_LENGTH, size: 16, onInput: onTyped('y') });
    const rangeRow = scope.element(fieldsHost, 'div', 'ib-parametric-row');
    fields.from = textField(scope, rangeRow, { name: s.domain, label: s.fromField, value: initial.from, maxLength: BOUND_LENGTH, size: 6, onInput: onTyped('from') });
    fields.to = textField(scope, rangeRow, { name: s.domainTo, label: s.toField, value: initial.to, maxLength: BOUND_LENGTH, size: 6, onInput: onTyped('to') });
    const presetRow = scope.element(fieldsHost, 'div', 'ib-parametric-row ib-parametric-presets');
    presetRow.append(s.presets);
    for (const p of PRESETS) {
      const name = s[p.name];
      button(scope, presetRow, name, () => store.set({ x: p.x, y: p.y, from: p.from, to: p.to, u: Math.min(Math.max(store.state.u, 0), 2) }), fill(s.presetLabel, { name }));
    }
    const language = scope.element(fieldsHost, 'p', 'ib-parametric-language');
    setRichText(language, s.language);
    const readAs = scope.element(fieldsHost, 'p', 'ib-parametric-read');
    const readLabel = document.createElement('span');
    readLabel.textContent = `${s.readAs}: `;
    const readTex = document.createElement('span');
    readAs.append(readLabel, readTex);

    const customView = planeView(ctx, side, s.customLabel, s.customLabel, { xmin: -2.3, xmax: 2.3, ymin: -1.9, ymax: 1.9 });
    const customLine = new ThickLine(customView, CUSTOM_SAMPLES, { color: theme.curve, width: theme.curveWidth });
    const customPoint = new Disc(customView, theme.symbol.q, theme.handleRadius * 0.85);
    const customLabel = new Label(customView, 'Q(t)', { color: theme.symbol.q, offset: [12, -14] });
    const customStatus = statusLine(scope, side, 'ib-parametric-status');
    const customFormula = new Formula(scope, side, `Q(${texCell('t', 0, 2)}) = \\begin{bmatrix} ${texCell('qx')} & ${texCell('qy')} \\end{bmatrix}`, ['t', 'qx', 'qy'], { label: s.customT });

    // The typed curve's t control spans its interval (setRange when the interval changes).
    const customParam = parameter(scope.element(areas.controls, 'div', 'ib-parametric-param'), 'u', ['t_{Q}', s.customT, s.customPlay], [curve.from, curve.to]);

    caption(areas.caption, s.caption);

    // ---- Linking: each part declares the fields it reads (a drag of the probe touches the implicit view alone) ----
    let drawnSegments = 0;
    let gaps = 0;
    const customQ = [0, 0];
    const verticalNowText = `${s.verticalNow} ${s.vertical}`;
    store.watch(['t'], (st) => {
      // The circle in three forms at t.
      q[0] = Math.cos(st.t);
      q[1] = Math.sin(st.t);
      parametricFormula.set('t', st.t);
      parametricFormula.set('pt', st.t);
      parametricFormula.setVector(CELLS_X_Y, q);
      walked.setPoints(arc, unitArcInto(arc, st.t, CIRCLE_SAMPLES), 2);
      radius.setSegment([0, 0], q);
      qLabel.setPosition(q);
      explicitPoint.setPosition(q);
      explicitFormula.set('xc', q[0]);
      explicitFormula.set('yp', Math.sqrt(Math.max(0, 1 - q[0] * q[0])));
      const atVertical = Math.abs(q[1]) < VERTICAL;
      if (atVertical) explicitFormula.setText('slope', '∞');
      else explicitFormula.set('slope', -q[0] / q[1]);
      setRichText(explicitNote, atVertical ? verticalNowText : s.vertical);
      explicitView.invalidate();
      parametricView.invalidate();
    });
    // f(x, y) at the dragged probe: text (layout and a repaint), so every third move of a drag and its end.
    const probeText = new GestureThrottle(() => {
      const [px, py] = store.state.probe;
      const fv = f(px, py);
      implicitFormula.set('px2', px);
      implicitFormula.set('py2', py);
      implicitFormula.set('f', fv);
      setRichText(implicitNote, Math.abs(fv) < 5e-3 ? s.onCurve : fv < 0 ? s.inside : s.outside);
    });
    store.watch(['probe'], () => {
      probeText.request();
      implicitView.invalidate();
    });
    store.watch(TEXT_KEYS, (st) => {
      // The typed curve, resampled only when its text changes.
      curve = curveOf(st).curve ?? curve;
      gaps = samplePlaneCurveInto(samples, curve.fx, curve.fy, curve.from, curve.to, CUSTOM_SAMPLES, DRAWABLE);
      drawnSegments = customLine.setPointsWithGaps(samples, CUSTOM_SAMPLES, 2);
      setRichText(customStatus, gaps > 0 ? fill(s.gaps, { n: gaps, total: CUSTOM_SAMPLES }) : '');
      renderTex(readTex, `x(t) = ${curve.texX}, \\quad y(t) = ${curve.texY}, \\quad t \\in [${texPiMultiple(curve.from)}, ${texPiMultiple(curve.to)}]`);
      for (const k of TEXT_KEYS) {
        typed[k] = st[k];
        fields[k].set(st[k]);
      }
      customParam.setRange(curve.from, curve.to);
    });
    store.watch([...TEXT_KEYS, 'u'], (st) => {
      customQ[0] = curve.fx(st.u);
      customQ[1] = curve.fy(st.u);
      const drawable = Math.abs(customQ[0]) <= DRAWABLE && Math.abs(customQ[1]) <= DRAWABLE;
      customPoint.visible = drawable;
      customLabel.visible = drawable;
      if (drawable) {
        customPoint.setPosition(customQ);
        customLabel.setPosition(customQ);
      }
      customFormula.setVector(CELLS_QX_QY, drawable ? customQ : null);
      customFormula.set('t', st.u);
      customView.invalidate();
    });

    return {
      actions: { ...param.actions, resetView: () => customView.resetView() },
      probe: () => {
        const st = store.state;
        const errors = Object.fromEntries((['x', 'y', 'from', 'to'] as const).map((k) => [k, fields[k].error.textContent ?? '']));
        const texts = Object.fromEntries((['x', 'y', 'from', 'to'] as const).map((k) => [k, fields[k].input.value]));
        return {
          t: st.t,
          point: [...q],
          explicit: { x: q[0], upper: Math.sqrt(1 - q[0] * q[0]), vertical: Math.abs(q[1]) < VERTICAL },
          implicit: { probe: [...st.probe], f: f(st.probe[0], st.probe[1]), negativeDots: negative, dots: nx * ny },
          custom: {
            from: curve.from,
            to: curve.to,
            samples: Array.from(samples.subarray(0, 2 * CUSTOM_SAMPLES)).map((v) => (Number.isFinite(v) ? v : null)),
            gaps,
            drawnSegments,
            point: [...customQ],
            errors,
            texts,
            paramRange: [Number(customParam.slider.input.min), Number(customParam.slider.input.max)],
          },
        };
      },
    };
  },
});
