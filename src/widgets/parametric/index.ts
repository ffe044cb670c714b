import { EXPRESSION_LIMITS, expressionToTex, parseExpression, type ExpressionError } from '../../core';
import { Dots } from '../../render/dots';
import { Grid2D } from '../../render/grid';
import { Disc } from '../../render/marks';
import type { Scope } from '../../render/scope';
import { ThickLine } from '../../render/thick-line';
import { View } from '../../render/view';
import { button, setRichText } from '../../ui/controls';
import { Formula } from '../../ui/formula';
import { GestureThrottle } from '../../ui/gesture-throttle';
import { HandleLayer } from '../../ui/handles';
import { fill, pick } from '../../ui/i18n';
import { Label } from '../../ui/labels';
import { caption, viewHost, viewTitle, widgetLayout } from '../../ui/layout';
import { ParameterControl } from '../../ui/parameter';
import { renderTex, texCell } from '../../ui/tex';
import { textField, type TextField } from '../../ui/text-field';
import { Store } from '../../ui/store';
import { num, text, vec2, type StateOf } from '../schema';
import { defineWidget } from '../types';
import { STRINGS } from './strings';
import './style.css';

const TAU = 2 * Math.PI;
const FORMULA_LENGTH = 120;
const BOUND_LENGTH = 40;
/** The typed interval: at most this long, its ends within ±RANGE (a sample every SPAN/800 at worst). */
const MAX_SPAN = 100;
const MAX_END = 1000;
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

/**
 * t on the circle (radians, 0 … 2π); the implicit form's probe point; the typed curve as text (x(t), y(t),
 * the interval's ends, all in the small language of src/core/expression.ts) and the parameter `u` along it.
 */
const schema = {
  t: num(1, { min: 0, max: TAU, digits: 3 }),
  probe: vec2(0.55, 0.4, { min: -3, max: 3 }),
  x: text('cos(t)', FORMULA_LENGTH),
  y: text('sin(t)', FORMULA_LENGTH),
  from: text('0', BOUND_LENGTH),
  to: text('2pi', BOUND_LENGTH),
  u: num(2.2, { min: -MAX_END, max: MAX_END, digits: 3 }),
};

type ParametricState = StateOf<typeof schema>;
type TextKey = 'x' | 'y' | 'from' | 'to';

const PRESETS = [
  { name: 'circle', x: 'cos(t)', y: 'sin(t)', from: '0', to: '2pi' },
  { name: 'ellipse', x: '2cos(t)', y: 'sin(t)', from: '0', to: '2pi' },
  { name: 'lissajous', x: '1.8sin(3t)', y: '1.5sin(2t)', from: '0', to: '2pi' },
  { name: 'spiral', x: 't cos(t)/(3pi)', y: 't sin(t)/(3pi)', from: '0', to: '6pi' },
] as const;

/** A checked typed curve: the evaluators and the interval. */
interface Curve {
  readonly fx: (t: number) => number;
  readonly fy: (t: number) => number;
  readonly from: number;
  readonly to: number;
  readonly texX: string;
  readonly texY: string;
}

export default defineWidget({
  id: 'parametric',
  schema,
  mount(host, ctx) {
    const { theme, scope } = ctx;
    const s = pick(ctx.lang, STRINGS);
    const areas = widgetLayout(scope, host, 'parametric', ['controls', 'main', 'side', 'caption']);

    // ---- Reading the typed curve --------------------------------------------------------------------
    const errorText = (e: ExpressionError) => {
      const key = `err-${e.code}` as keyof typeof s;
      const max = e.code === 'too-long' ? EXPRESSION_LIMITS.maxLength : EXPRESSION_LIMITS.maxDepth;
      return fill(s.at, { pos: e.position + 1 }) + fill(s[key], { found: e.found, max });
    };
    /** A number typed for an end of the interval, or the message why it is not one. */
    function readEnd(textValue: string): number | string {
      const r = parseExpression(textValue, { variable: null });
      if (!r.ok) return errorText(r.error);
      const v = r.evaluate(0);
      if (!Number.isFinite(v) || Math.abs(v) > MAX_END) return fill(s['err-range'], { max: MAX_END });
      return v;
    }
    type Check = { curve: Curve; errors?: undefined } | { curve?: undefined; errors: Partial<Record<TextKey, string>> };
    /** All four texts checked together (the interval's order depends on both ends). */
    function check(st: Pick<ParametricState, TextKey>): Check {
      const errors: Partial<Record<TextKey, string>> = {};
      const px = parseExpression(st.x);
      const py = parseExpression(st.y);
      if (!px.ok) errors.x = errorText(px.error);
      if (!py.ok) errors.y = errorText(py.error);
      const from = readEnd(st.from);
      const to = readEnd(st.to);
      if (typeof from === 'string') errors.from = from;
      if (typeof to === 'string') errors.to = to;
      if (typeof from === 'number' && typeof to === 'number') {
        if (!(to > from)) errors.to = s['err-order'];
        else if (to - from > MAX_SPAN) errors.to = fill(s['err-span'], { max: MAX_SPAN });
      }
      if (!px.ok || !py.ok || typeof from !== 'number' || typeof to !== 'number' || errors.to) return { errors };
      return { curve: { fx: px.evaluate, fy: py.evaluate, from, to, texX: expressionToTex(px.ast), texY: expressionToTex(py.ast) } };
    }
    const samples = new Float64Array(CUSTOM_SAMPLES * 2);
    /** Sample a curve into `samples`; the number of samples that are not drawable. */
    function sample(c: Curve, out: Float64Array): number {
      let gaps = 0;
      for (let k = 0; k < CUSTOM_SAMPLES; k++) {
        const t = c.from + ((c.to - c.from) * k) / (CUSTOM_SAMPLES - 1);
        let x = c.fx(t);
        let y = c.fy(t);
        if (!(Math.abs(x) <= DRAWABLE && Math.abs(y) <= DRAWABLE)) {
          x = NaN;
          y = NaN;
          gaps++;
        }
        out[2 * k] = x;
        out[2 * k + 1] = y;
      }
      return gaps;
    }

    // A link whose typed curve does not read falls back to the default curve, with a notice.
    const defaults: Pick<ParametricState, TextKey> = { x: schema.x.default, y: schema.y.default, from: schema.from.default, to: schema.to.default };
    const linkProblems: string[] = [];
    let initial: ParametricState = { ...ctx.initial };
    const firstCheck = check(initial);
    if (firstCheck.errors) {
      for (const [field, reason] of Object.entries(firstCheck.errors) as [TextKey, string][]) {
        linkProblems.push(fill(s.badLink, { field, text: initial[field], reason, fallback: defaults[field] }));
      }
      initial = { ...initial, ...defaults };
    }
    const probeTmp = new Float64Array(CUSTOM_SAMPLES * 2);
    let curve: Curve = check(initial).curve!;
    if (sample(curve, probeTmp) === CUSTOM_SAMPLES) {
      linkProblems.push(s.nothing);
      initial = { ...initial, ...defaults };
      curve = check(initial).curve!;
    }
    initial = { ...initial, u: Math.min(Math.max(initial.u, curve.from), curve.to) };
    const resetState: ParametricState = { ...ctx.initial, ...defaults, t: schema.t.default, probe: [...schema.probe.default], u: schema.u.default };
    const store = new Store<ParametricState>(initial);
    if (linkProblems.length > 0) ctx.notify(linkProblems);

    // ---- Controls -------------------------------------------------------------------------------------
    const param = new ParameterControl(scope, areas.controls, {
      tex: 't',
      label: s.tLabel,
      playLabel: s.play,
      min: 0,
      max: TAU,
      step: 0.001,
      digits: 2,
      nudgeSteps: { normal: 0.05, coarse: 0.5, fine: 0.005 },
      deckStep: Math.PI / 4,
      duration: 6,
      get: () => store.state.t,
      set: (t) => store.set({ t }),
      testMode: ctx.testMode,
      lang: ctx.lang,
    });
    button(scope, areas.controls, s.reset, () => store.set(resetState), s.resetLabel);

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
      for (let k = 0; k < EXPLICIT_SAMPLES; k++) {
        const x = -FIELD_X + (2 * FIELD_X * k) / (EXPLICIT_SAMPLES - 1);
        branch[2 * k] = x;
        branch[2 * k + 1] = sign * Math.sqrt(1 - x * x);
      }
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
    const explicitNote = scope.element(explicitCard, 'p', 'ib-parametric-note');
    explicitNote.setAttribute('role', 'status');

    // Implicit: the sign of f(x, y) = x² + y² − 1 evaluated at every point of a grid over the view.
    const implicitCard = card();
    const implicitView = smallView(implicitCard, s.implicitTitle, s.implicitLabel);
    const f = (x: number, y: number) => x * x + y * y - 1;
    const nx = Math.round((2 * SHADE_X) / FIELD_STEP) + 1;
    const ny = Math.round((2 * SHADE_Y) / FIELD_STEP) + 1;
    // 2173 dots of 2 px: no white ring and 10-gons (a 24-gon and its ring were 156k triangles a frame, and
    // SwiftShader's drag of the probe paced 178 ms a move; now 96, and the ring no longer nicks the circle).
    const field = new Dots(implicitView, nx * ny, { radius: 2, color: theme.diverging[2], renderOrder: 0, outline: false, segments: 10 });
    let negative = 0;
    for (let j = 0; j < ny; j++) {
      for (let i = 0; i < nx; i++) {
        // Grid points as k / 10 (exact for 0 and ±1); points on the circle within rounding count as f = 0.
        const x = (i - (nx - 1) / 2) / (1 / FIELD_STEP);
        const y = (j - (ny - 1) / 2) / (1 / FIELD_STEP);
        const k = j * nx + i;
        field.setXYZ(k, x, y);
        const v = f(x, y);
        const sign = Math.abs(v) < 1e-9 ? 0 : Math.sign(v);
        if (sign < 0) negative++;
        field.setColor(k, theme.diverging[sign + 1]);
      }
    }
    field.setCount(nx * ny);
    const circle = new Float64Array(CIRCLE_SAMPLES * 2);
    for (let k = 0; k < CIRCLE_SAMPLES; k++) {
      circle[2 * k] = Math.cos((TAU * k) / (CIRCLE_SAMPLES - 1));
      circle[2 * k + 1] = Math.sin((TAU * k) / (CIRCLE_SAMPLES - 1));
    }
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
    const implicitNote = scope.element(implicitCard, 'p', 'ib-parametric-note');
    implicitNote.setAttribute('role', 'status');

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
      const c = check(typed);
      for (const k of ['x', 'y', 'from', 'to'] as const) if (k !== key) fields[k].setError(c.errors?.[k] ?? null);
      if (c.errors) return c.errors[key] ?? null;
      if (sample(c.curve, probeTmp) === CUSTOM_SAMPLES) return s.nothing;
      const u = Math.min(Math.max(store.state.u, c.curve.from), c.curve.to);
      store.set({ ...typed, u });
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

    const customView = new View(scope, ctx.stage, viewHost(side, s.customLabel), {
      kind: '2d',
      label: s.customLabel,
      bounds: { xmin: -2.3, xmax: 2.3, ymin: -1.9, ymax: 1.9 },
      panZoom: true,
      wheelZoom: ctx.embed,
      background: theme.background,
    });
    new Grid2D(customView, theme);
    const customLine = new ThickLine(customView, CUSTOM_SAMPLES, { color: theme.curve, width: theme.curveWidth });
    const customPoint = new Disc(customView, theme.symbol.q, theme.handleRadius * 0.85);
    const customLabel = new Label(customView, 'Q(t)', { color: theme.symbol.q, offset: [12, -14] });
    const customStatus = scope.element(side, 'p', 'ib-parametric-status');
    customStatus.setAttribute('role', 'status');
    const customFormula = new Formula(scope, side, `Q(${texCell('t', 0, 2)}) = \\begin{bmatrix} ${texCell('qx')} & ${texCell('qy')} \\end{bmatrix}`, ['t', 'qx', 'qy'], { label: s.customT });

    // The typed curve's t control spans its interval: rebuilt in its own slot when the interval changes.
    const customParamHost = scope.element(areas.controls, 'div', 'ib-parametric-param');
    let customParamScope: Scope = scope.child();
    let customParam!: ParameterControl;
    let customFor = '';
    function buildCustomParam(c: Curve): void {
      const key = `${c.from},${c.to}`;
      if (key === customFor) return;
      customFor = key;
      customParamScope.dispose();
      customParamScope = scope.child();
      customParam = new ParameterControl(customParamScope, customParamHost, {
        tex: 't_{Q}',
        label: s.customT,
        playLabel: s.customPlay,
        min: c.from,
        max: c.to,
        step: 0.001,
        digits: 2,
        duration: 6,
        get: () => store.state.u,
        set: (u) => store.set({ u }),
        testMode: ctx.testMode,
        lang: ctx.lang,
      });
    }

    caption(areas.caption, s.caption);

    // ---- Linking -------------------------------------------------------------------------------------
    let drawnSegments = 0;
    let gaps = 0;
    const customQ = [0, 0];
    function update(st: ParametricState, prev?: ParametricState): void {
      // Only the parts whose inputs changed are redrawn (a drag of the probe touches the implicit view alone).
      const circleChanged = !prev || prev.t !== st.t;
      const probeChanged = !prev || prev.probe !== st.probe;
      const textChanged = !prev || prev.x !== st.x || prev.y !== st.y || prev.from !== st.from || prev.to !== st.to;
      if (circleChanged) updateCircle(st);
      if (probeChanged) updateProbe(st);
      if (textChanged || prev.u !== st.u) updateCustom(st, textChanged);
      param.sync(st.t);
    }
    /** The circle in three forms at t. */
    function updateCircle(st: ParametricState): void {
      q[0] = Math.cos(st.t);
      q[1] = Math.sin(st.t);
      parametricFormula.set('t', st.t);
      parametricFormula.set('pt', st.t);
      parametricFormula.set('x', q[0]);
      parametricFormula.set('y', q[1]);
      const steps = Math.max(2, Math.ceil((st.t / TAU) * (CIRCLE_SAMPLES - 1)) + 1);
      for (let k = 0; k < steps; k++) {
        const a = (st.t * k) / (steps - 1);
        arc[2 * k] = Math.cos(a);
        arc[2 * k + 1] = Math.sin(a);
      }
      walked.setPoints(arc, steps, 2);
      radius.setSegment([0, 0], q);
      qLabel.setPosition(q);
      explicitPoint.setPosition(q);
      const yRoot = Math.sqrt(Math.max(0, 1 - q[0] * q[0]));
      explicitFormula.set('xc', q[0]);
      explicitFormula.set('yp', yRoot);
      const atVertical = Math.abs(q[1]) < VERTICAL;
      if (atVertical) explicitFormula.setText('slope', '∞');
      else explicitFormula.set('slope', -q[0] / q[1]);
      setRichText(explicitNote, atVertical ? verticalNowText : s.vertical);
      explicitView.invalidate();
      parametricView.invalidate();
    }
    function updateProbe(st: ParametricState): void {
      probeAt = st.probe;
      probeText.request();
      implicitView.invalidate();
    }
    // f(x, y) at the dragged probe: text (layout and a repaint), so every third move of a drag and its end.
    let probeAt: readonly number[] = initial.probe;
    const probeText = new GestureThrottle(() => {
      const [px, py] = probeAt;
      const fv = f(px, py);
      implicitFormula.set('px2', px);
      implicitFormula.set('py2', py);
      implicitFormula.set('f', fv);
      setRichText(implicitNote, Math.abs(fv) < 5e-3 ? s.onCurve : fv < 0 ? s.inside : s.outside);
    });
    function updateCustom(st: ParametricState, textChanged: boolean): void {
      // The typed curve, resampled only when its text changes.
      if (textChanged) {
        const c = check(st);
        if (c.curve) curve = c.curve;
        gaps = sample(curve, samples);
        drawnSegments = customLine.setPointsWithGaps(samples, CUSTOM_SAMPLES, 2);
        setRichText(customStatus, gaps > 0 ? fill(s.gaps, { n: gaps, total: CUSTOM_SAMPLES }) : '');
        renderTex(readTex, `x(t) = ${curve.texX}, \\quad y(t) = ${curve.texY}, \\quad t \\in [${formatEnd(curve.from)}, ${formatEnd(curve.to)}]`);
        for (const k of ['x', 'y', 'from', 'to'] as const) {
          typed[k] = st[k];
          fields[k].set(st[k]);
        }
        buildCustomParam(curve);
      }
      customQ[0] = curve.fx(st.u);
      customQ[1] = curve.fy(st.u);
      const drawable = Math.abs(customQ[0]) <= DRAWABLE && Math.abs(customQ[1]) <= DRAWABLE;
      customPoint.visible = drawable;
      customLabel.visible = drawable;
      if (drawable) {
        customPoint.setPosition(customQ);
        customLabel.setPosition(customQ);
        customFormula.set('qx', customQ[0]);
        customFormula.set('qy', customQ[1]);
      } else {
        customFormula.setText('qx', '—');
        customFormula.setText('qy', '—');
      }
      customFormula.set('t', st.u);
      customParam.sync(st.u);
      customView.invalidate();
    }
    const verticalNowText = `${s.verticalNow} ${s.vertical}`;
    update(store.state);
    scope.onDispose(
      store.subscribe((st, prev) => {
        update(st, prev);
        ctx.changed();
      }),
    );

    return {
      getState: () => store.state,
      setState: (patch) => {
        // Typed text from outside (the deck, a test) is checked like typing: a bad patch keeps the curve.
        const next = { ...store.state, ...patch };
        const c = check(next);
        if (c.errors) {
          ctx.notify(Object.entries(c.errors).map(([field, reason]) => fill(s.badLink, { field, text: next[field as TextKey], reason, fallback: store.state[field as TextKey] })));
          const { x: _x, y: _y, from: _f, to: _t, ...rest } = patch;
          store.set(rest);
          return;
        }
        store.set({ ...patch, u: Math.min(Math.max(next.u, c.curve.from), c.curve.to) });
      },
      actions: { ...param.actions, resetView: () => customView.resetView(), resetState: () => store.set(resetState) },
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

/** An end of the interval for the "read as" line: π multiples as such (2π, not 6.28). */
function formatEnd(v: number): string {
  const k = v / Math.PI;
  if (v !== 0 && Math.abs(k - Math.round(k)) < 1e-12) {
    const n = Math.round(k);
    return n === 1 ? '\\pi' : n === -1 ? '-\\pi' : `${n}\\pi`;
  }
  return String(Number(v.toFixed(4)));
}
