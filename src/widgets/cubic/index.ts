import { cubicConstraintRow, formatPins, niceRange, parsePins, powerCubicInto, solvePins, type CubicConstraintKind, type LinearFactor, type Pin, type PinSolution, vec } from '../../core';
import { Arrow, Disc } from '../../render/marks';
import type { Scope } from '../../render/scope';
import { ThickLine } from '../../render/thick-line';
import { button, choice, numberField, setRichText, type NumberField } from '../../ui/controls';
import { Formula } from '../../ui/formula';
import { GestureThrottle } from '../../ui/gesture-throttle';
import { HandleLayer, type Handle } from '../../ui/handles';
import { fill, pick, type Lang } from '../../ui/i18n';
import { Label } from '../../ui/labels';
import { planeView } from '../../ui/figure-view';
import { caption, statusLine, viewTitle, widgetFrame } from '../../ui/layout';
import { boundParameter, parameterPlot } from '../../ui/bound-controls';
import { texCell } from '../../ui/tex';
import { texLinearSystem } from '../../ui/tex-system';
import type { StateOf } from '../schema';
import { defineWidget } from '../types';
import { say, spokenNumber, spokenPoint } from '../../ui/spoken';
import { COEFF_LIMIT, LIMITS, schema } from './schema';
import { STRINGS } from './strings';
import './style.css';

/** Tangent arrows are drawn at a third of Q'(t) (as Bezier's P1 = P0 + v0/3), so they stay near the curve. */
const TANGENT_SCALE = 1 / 3;
const CURVE_SAMPLES = 201;
const UNKNOWNS = ['a', 'b', 'c', 'd'] as const;
const POWERS = ['t³', 't²', 't', '1'];

type CubicState = StateOf<typeof schema>;
const coefficientsOf = (st: Pick<CubicState, 'a' | 'b' | 'c' | 'd'>) => [st.a, st.b, st.c, st.d];
/** The pins of a state (or, where they do not read, none) solved with its coefficients. */
const solveState = (st: CubicState): [Pin[] | null, PinSolution] => {
  const pins = parsePins(st.pins, LIMITS);
  return [pins, solvePins(pins ?? [], coefficientsOf(st), LIMITS)];
};
/** Why a solve was refused, as the notice says it. */
const refusal = (lang: Lang, r: PinSolution) =>
  r.ok ? [] : [r.contradiction >= 0 ? fill(pick(lang, STRINGS).contradiction, { k: r.contradiction + 1 }) : fill(pick(lang, STRINGS).tooLarge, { max: COEFF_LIMIT })];

export default defineWidget({
  schema,
  describe(st, lang) {
    const q = powerCubicInto([0, 0], coefficientsOf(st), st.t);
    return say(STRINGS, lang, 'state', { a: spokenPoint(st.a), b: spokenPoint(st.b), c: spokenPoint(st.c), d: spokenPoint(st.d), t: spokenNumber(st.t), q: spokenPoint(q) });
  },
  // The pinned unknowns follow the pins; pins that do not read, contradict or overflow are dropped (the coefficients stay).
  normalize(st) {
    const [pins, r] = solveState(st);
    if (!pins || !r.ok) return { ...st, pins: '' };
    const [a, b, c, d] = r.coefficients;
    return { ...st, a, b, c, d, pins: formatPins(pins) };
  },
  linkProblems(st, lang) {
    const [pins, r] = solveState(st);
    return pins ? refusal(lang, r) : [fill(pick(lang, STRINGS).badPins, { text: st.pins })];
  },
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'cubic', STRINGS, ['controls', 'main', 'side', 'formula', 'caption']);
    /** The store's pins, read and solved when they change (normalize keeps them valid). */
    let pins: Pin[] = [];
    let factor: LinearFactor | null = null;
    let redundant: number[] = [];

    /** New pins (and coefficients): refused with a notice where they contradict or overflow. */
    function commit(next: Pin[], patch: Partial<CubicState> = {}): boolean {
      const r = solvePins(next, coefficientsOf({ ...store.state, ...patch }), LIMITS);
      if (!r.ok) ctx.notify(refusal(ctx.lang, r));
      else store.set({ ...patch, pins: formatPins(next) });
      return r.ok;
    }
    const eval2 = (t: number, derivative = false, out = [0, 0]) => powerCubicInto(out, coefficientsOf(store.state), t, derivative);
    const rounded = (v: readonly number[]): [number, number] => [Number(v[0].toFixed(4)), Number(v[1].toFixed(4))];

    // ---- Curve view ------------------------------------------------------------------------------------
    const view = planeView(ctx, areas.main, s.viewTitle, s.viewLabel, { xmin: -0.5, xmax: 1.7, ymin: -0.35, ymax: 1.35 });
    const curveLine = new ThickLine(view, CURVE_SAMPLES, { color: theme.curve, width: theme.curveWidth });
    const curveSamples = new Float64Array(CURVE_SAMPLES * 2);
    const qDisc = new Disc(view, theme.symbol.q, theme.handleRadius * 0.8);
    const qLabel = new Label(view, 'Q(t)', { color: theme.symbol.q, offset: [12, -14] });
    const pinColor = (i: number) => theme.controlPoints[(i + 1) % theme.controlPoints.length];
    const arrows = Array.from({ length: LIMITS.maxPins }, (_, i) => new Arrow(view, pinColor(i), theme.auxWidth + 0.5));
    const bases = Array.from({ length: LIMITS.maxPins }, (_, i) => new Disc(view, pinColor(i), theme.handleRadius * 0.45, { hollow: true }));
    const pinLabels = Array.from({ length: LIMITS.maxPins }, (_, i) => new Label(view, `t_{${i + 1}}`, { color: pinColor(i), offset: [12, 16] }));
    const handles = new HandleLayer(view, theme, { normal: 0.02, coarse: 0.2, fine: 0.002 });
    let pinHandles: Handle[] = [];
    const tmpQ = [0, 0];
    const tip = [0, 0];
    const baseAt = Array.from({ length: LIMITS.maxPins }, () => [0, 0]);
    const movePin = (i: number, value: number[]) => {
      if (!(Math.abs(value[0]) <= LIMITS.valueLimit && Math.abs(value[1]) <= LIMITS.valueLimit)) return;
      commit(pins.map((p, j) => (j === i ? { ...p, value: [value[0], value[1]] } : p)));
    };
    // A point pin's handle is the point; a tangent's is its tip, drawn at a third from the curve's point.
    function rebuildHandles(): void {
      for (const h of pinHandles) handles.remove(h);
      pinHandles = pins.map((p, i) => {
        const spec = { name: `pin${i + 1}`, color: pinColor(i), hollow: p.kind === 'tangent' };
        const label = fill(p.kind === 'point' ? s.handlePoint : s.handleTangent, { k: i + 1, t: Number(p.t.toFixed(3)) });
        if (p.kind === 'point') return handles.add({ ...spec, label, get: () => pins[i].value, set: (pos) => movePin(i, pos) });
        const base = () => eval2(pins[i].t, false, baseAt[i]);
        return handles.addVector({ ...spec, label, scale: TANGENT_SCALE, base, vector: () => pins[i].value, setVector: (v) => movePin(i, v) });
      });
    }

    // ---- Controls --------------------------------------------------------------------------------------
    const param = boundParameter(ctx, areas.controls, 't', { label: s.tLabel, playLabel: s.play, digits: 2 });
    const pinPointButton = button(scope, areas.controls, s.pinPoint, () => addPin('point'), s.pinPointLabel);
    const pinTangentButton = button(scope, areas.controls, s.pinTangent, () => addPin('tangent'), s.pinTangentLabel);
    button(scope, areas.controls, s.reset, ctx.reset, s.resetLabel);
    // Pinned where the curve is now, so pinning alone does not move it.
    function addPin(kind: CubicConstraintKind): void {
      if (pins.length >= LIMITS.maxPins) return ctx.notify([s.full]);
      const t = Number(store.state.t.toFixed(3));
      commit([...pins, { kind, t, value: rounded(eval2(t, kind === 'tangent')) }]);
    }

    // Side: the coordinate plots, the coefficients, the constraints.
    viewTitle(areas.side, s.plotTitle);
    const plot = parameterPlot(ctx, areas.side, param, {
      label: s.plotLabel,
      yDomain: [-0.5, 1.5],
      series: [
        { tex: 'Q_x', label: s.qx, color: theme.symbol.p0 },
        { tex: 'Q_y', label: s.qy, color: theme.symbol.p1, dashed: true },
      ],
      digits: 2,
    });
    const plotXs = Float64Array.from({ length: CURVE_SAMPLES }, (_, k) => k / (CURVE_SAMPLES - 1));
    const plotQ = [new Float64Array(CURVE_SAMPLES), new Float64Array(CURVE_SAMPLES)];
    const cursorValues = new Float64Array(2);

    viewTitle(areas.side, s.coefficients);
    const coeffGrid = scope.element(areas.side, 'div', 'ib-cubic-coefficients');
    const fieldLabel = (key: string, r: number, axis: number) => fill(key, { name: UNKNOWNS[r], axis: 'xy'[axis], power: POWERS[r] });
    const coeffFields: NumberField[][] = UNKNOWNS.map((u, r) =>
      [0, 1].map((axis) =>
        numberField(scope, coeffGrid, {
          tex: `${u}_${'xy'[axis]}`,
          label: fieldLabel(s.coefficientLabel, r, axis),
          min: -COEFF_LIMIT,
          max: COEFF_LIMIT,
          step: 0.1,
          digits: 3,
          value: store.state[u][axis],
          onChange: (v) => commit(pins, { [u]: axis === 0 ? [v, store.state[u][1]] : [store.state[u][0], v] }),
        }),
      ),
    );
    const presetRow = scope.element(areas.side, 'div', 'ib-cubic-presets');
    setRichText(scope.element(presetRow, 'span', 'ib-cubic-presets-title'), s.presets);
    for (const [tex, x] of [
      [s.preset1, [-1, 1, -1, 1]],
      [s.preset2, [-1, 3, -1, 1]],
    ] as const) {
      const release = () => store.set({ ...Object.fromEntries(UNKNOWNS.map((u, r) => [u, [x[r], store.state[u][1]]])), pins: '' });
      setRichText(button(scope, presetRow, '', release, fill(s.presetLabel, { text: tex.replace(/\$/g, '') })), tex);
    }

    viewTitle(areas.side, s.constraints);
    const status = statusLine(scope, areas.side, 'ib-cubic-status');
    const pinList = scope.element(areas.side, 'div', 'ib-cubic-pins');
    const clearButton = button(scope, areas.side, s.clear, () => commit([]), s.clearLabel);
    clearButton.classList.add('ib-cubic-clear');
    const systemHost = scope.element(areas.formula, 'div', 'ib-cubic-system');
    let pinScope: Scope = scope.child();
    let kinds = '';
    let pinControls: { kind: { set(k: CubicConstraintKind): void }; t: NumberField }[] = [];
    let system: { formula: Formula; a: (r: number, c: number) => string | null; b: (r: number, c: number) => string } | null = null;
    /** The pins' handles, rows and the system of their equations: rebuilt when the kinds of the pins change. */
    function rebuildPins(): void {
      kinds = pins.map((p) => p.kind).join();
      rebuildHandles();
      pinScope.dispose();
      pinScope = scope.child();
      pinControls = pins.map((p, i) => {
        const row = pinScope.element(pinList, 'div', 'ib-cubic-pin');
        row.style.setProperty('--ib-pin-color', pinColor(i));
        const options = [
          { value: 'point' as const, label: s.kindPoint },
          { value: 'tangent' as const, label: s.kindTangent },
        ];
        // A new kind takes the curve's current value there (so the switch alone does not move it).
        const kind = choice(pinScope, row, `${i + 1}.`, options, p.kind, (k) => commit(pins.map((q, j) => (j === i ? { kind: k, t: q.t, value: rounded(eval2(q.t, k === 'tangent')) } : q))));
        kind.element.setAttribute('aria-label', fill(s.kindLabel, { k: i + 1 }));
        const t = numberField(pinScope, row, {
          tex: `t_{${i + 1}} =`,
          label: fill(s.atTLabel, { k: i + 1 }),
          min: 0,
          max: 1,
          step: 0.05,
          digits: 3,
          value: p.t,
          onChange: (v) => {
            if (commit(pins.map((q, j) => (j === i ? { ...q, t: v } : q)))) return;
            // Refused: the field shows the kept t again, even while it has focus.
            t.set(pins[i].t);
            t.input.value = String(pins[i].t);
          },
        });
        button(pinScope, row, s.remove, () => commit(pins.filter((_, j) => j !== i)), fill(s.removeLabel, { k: i + 1 }));
        return { kind, t };
      });
      system = null;
      if (pins.length === 0) return;
      const sys = texLinearSystem({
        rows: pins.length,
        unknowns: UNKNOWNS.map((u) => `\\mathbf{${u}}`),
        rhsColumns: 2,
        rhsNames: pins.map((p, i) => (p.kind === 'point' ? `\\mathbf{Q}(t_{${i + 1}})` : `\\mathbf{Q}'(t_{${i + 1}})`)),
        // A tangent row ends in 1 0; a point row in 1: constants, not live cells.
        fixed: (r, c) => (c === 3 ? (pins[r].kind === 'point' ? '1' : '0') : c === 2 && pins[r].kind === 'tangent' ? '1' : null),
        digits: 3,
      });
      system = { formula: new Formula(pinScope, systemHost, sys.tex, sys.cells, { label: s.systemLabel }), a: sys.aCell, b: sys.bCell };
    }

    // ---- Formula: the coefficient form (before the system) -------------------------------------------------
    const form = new Formula(
      scope,
      areas.formula,
      `\\begin{aligned} Q_x(t) &= ${texCell('ax')}\\,t^3 + ${texCell('bx')}\\,t^2 + ${texCell('cx')}\\,t + ${texCell('dx')} \\\\ Q_y(t) &= ${texCell('ay')}\\,t^3 + ${texCell('by')}\\,t^2 + ${texCell('cy')}\\,t + ${texCell('dy')} \\end{aligned}`,
      UNKNOWNS.flatMap((u) => [`${u}x`, `${u}y`]),
      { label: s.formLabel },
    );
    areas.formula.append(systemHost);
    caption(areas.caption, s.caption);

    // ---- Linking -------------------------------------------------------------------------------------
    let pinsShape = '';
    store.watch(['pins'], (st) => {
      pins = parsePins(st.pins, LIMITS) ?? [];
      const r = solvePins(pins, coefficientsOf(st), LIMITS);
      factor = r.ok ? r.factor : null;
      redundant = r.ok ? r.redundant : [];
      if (pins.map((p) => p.kind).join() !== kinds) rebuildPins();
      // A drag of a pinned point or tangent changes only a pin's value: the status, the plot's markers and the
      // buttons change only with the pins' kinds, parameters or redundancy (not every move of a drag).
      const shape = `${pins.map((p) => `${p.kind}@${p.t}`).join()}|${factor?.free.join() ?? '-'}|${redundant.join()}`;
      if (shape === pinsShape) return;
      pinsShape = shape;
      const free = factor ? factor.free : [0, 1, 2, 3];
      const names = free.map((r) => `$\\mathbf{${UNKNOWNS[r]}}$`).join(', ');
      const parts = [pins.length === 0 ? s.none : free.length === 0 ? s.unique : fill(free.length === 1 ? s.familyOne : s.family, { k: pins.length, free: free.length, names })];
      for (const i of redundant) parts.push(fill(s.redundant, { k: i + 1 }));
      setRichText(status, parts.join(' '));
      plot.setMarkers(pins.map((p) => p.t));
      pinPointButton.disabled = pinTangentButton.disabled = pins.length >= LIMITS.maxPins;
      clearButton.disabled = pins.length === 0;
    });
    let plotStale = true;
    const plotRange = [0, 0];
    store.watch(['a', 'b', 'c', 'd'], (st) => {
      const coefficients = coefficientsOf(st);
      plotRange[0] = Infinity;
      plotRange[1] = -Infinity;
      for (let k = 0; k < CURVE_SAMPLES; k++) {
        powerCubicInto(tmpQ, coefficients, plotXs[k]);
        plotRange[0] = Math.min(plotRange[0], tmpQ[0], tmpQ[1]);
        plotRange[1] = Math.max(plotRange[1], tmpQ[0], tmpQ[1]);
        curveSamples[2 * k] = plotQ[0][k] = tmpQ[0];
        curveSamples[2 * k + 1] = plotQ[1][k] = tmpQ[1];
      }
      curveLine.setPointsWithGaps(curveSamples, CURVE_SAMPLES, 2);
      plotStale = true;
    });
    // The pins: bases on the curve, tangent arrows, labels; Q(t).
    store.watch(['a', 'b', 'c', 'd', 'pins', 't'], (st) => {
      const coefficients = coefficientsOf(st);
      for (let i = 0; i < LIMITS.maxPins; i++) {
        const p = pins[i];
        bases[i].visible = pinLabels[i].visible = p !== undefined;
        arrows[i].visible = p?.kind === 'tangent';
        if (!p) continue;
        powerCubicInto(tmpQ, coefficients, p.t);
        bases[i].setPosition(tmpQ);
        pinLabels[i].setPosition(tmpQ);
        if (p.kind === 'tangent') arrows[i].set(tmpQ, vec.scaleAndAdd(tip, tmpQ, p.value, TANGENT_SCALE));
      }
      powerCubicInto(tmpQ, coefficients, st.t);
      qDisc.setPosition(tmpQ);
      qLabel.setPosition(tmpQ);
      view.invalidate();
      panels.request();
    });

    // The side panels and the formulas (SVG and text: style, layout and paint) follow a drag every third
    // move and once at its end; the curve view follows every move.
    const row4 = [0, 0, 0, 0];
    const panels = new GestureThrottle(() => {
      const st = store.state;
      if (plotStale) {
        plotStale = false;
        plot.setSeriesData(0, plotXs, plotQ[0], CURVE_SAMPLES);
        plot.setSeriesData(1, plotXs, plotQ[1], CURVE_SAMPLES);
        // The plot's y range follows the curve in nice steps (not on every move of a drag).
        plot.setDomain(null, niceRange(plotRange[0], plotRange[1], { minSpan: 0.5 }));
      }
      // Coefficient fields: the pinned unknowns are read-only (the system determines them).
      UNKNOWNS.forEach((u, r) => {
        form.set(`${u}x`, st[u][0], 3);
        form.set(`${u}y`, st[u][1], 3);
        const disabled = factor !== null && factor.pivots.includes(r);
        coeffFields[r].forEach((field, axis) => {
          field.set(st[u][axis]);
          if (field.input.disabled === disabled) return;
          field.input.disabled = disabled;
          field.input.setAttribute('aria-label', fieldLabel(disabled ? s.coefficientPinned : s.coefficientLabel, r, axis));
        });
      });
      // The pins' rows and the system's numbers.
      pins.forEach((p, i) => {
        pinControls[i].kind.set(p.kind);
        pinControls[i].t.set(p.t);
        if (!system) return;
        cubicConstraintRow(p.kind, p.t, row4);
        for (let c = 0; c < 4; c++) {
          const cell = system.a(i, c);
          if (cell) system.formula.set(cell, row4[c], 3);
        }
        system.formula.set(system.b(i, 0), p.value[0], 3);
        system.formula.set(system.b(i, 1), p.value[1], 3);
      });
      powerCubicInto(tmpQ, coefficientsOf(st), st.t);
      cursorValues.set(tmpQ);
      plot.setCursor(st.t, cursorValues);
    });

    return {
      actions: { ...param.actions, resetView: () => view.resetView() },
      probe: () => ({
        coefficients: coefficientsOf(store.state).map((v) => [...v]),
        pins: pins.map((p) => ({ kind: p.kind, t: p.t, value: [...p.value] })),
        rank: factor ? factor.rank : 0,
        free: (factor ? factor.free : [0, 1, 2, 3]).map((r) => UNKNOWNS[r]),
        pinned: factor ? factor.pivots.map((r) => UNKNOWNS[r]) : [],
        redundant: [...redundant],
        condition: factor ? factor.condition : 1,
        curve: [0, 0.25, 0.5, 0.75, 1].map((t) => ({ t, q: eval2(t) })),
        point: eval2(store.state.t),
        handles: pinHandles.map((h) => [...h.spec.get()]),
        disabledFields: UNKNOWNS.filter((_, r) => coeffFields[r][0].input.disabled),
        systemShown: system !== null,
      }),
    };
  },
});
