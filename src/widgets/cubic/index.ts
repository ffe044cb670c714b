import {
  cubicConstraintRow,
  factorLinearSystem,
  niceStep,
  residualInto,
  residualTolerance,
  solveInto,
  type CubicConstraintKind,
  type LinearFactor,
} from '../../core';
import { Grid2D } from '../../render/grid';
import { Arrow, Disc } from '../../render/marks';
import type { Scope } from '../../render/scope';
import { ThickLine } from '../../render/thick-line';
import { View } from '../../render/view';
import { button, choice, numberField, setRichText, type ChoiceControl, type NumberField } from '../../ui/controls';
import { Formula } from '../../ui/formula';
import { GestureThrottle } from '../../ui/gesture-throttle';
import { HandleLayer, type Handle } from '../../ui/handles';
import { fill, pick } from '../../ui/i18n';
import { Label } from '../../ui/labels';
import { caption, viewHost, viewTitle, widgetLayout } from '../../ui/layout';
import { ParameterControl } from '../../ui/parameter';
import { Plot } from '../../ui/plot';
import { Store } from '../../ui/store';
import { texCell } from '../../ui/tex';
import { texLinearSystem } from '../../ui/tex-system';
import { num, text, vec2, type StateOf } from '../schema';
import { defineWidget } from '../types';
import { STRINGS } from './strings';
import './style.css';

const MAX_PINS = 4;
const COEFF_LIMIT = 1000;
const VALUE_LIMIT = 1000;
/** Tangent arrows are drawn at a third of Q'(t) (as Bezier's P1 = P0 + v0/3), so they stay near the curve. */
const TANGENT_SCALE = 1 / 3;
const CURVE_SAMPLES = 201;
const UNKNOWNS = ['a', 'b', 'c', 'd'] as const;
const POWERS = ['t³', 't²', 't', '1'];

/**
 * Q(t) = a t³ + b t² + c t + d with a, b, c, d vectors (x, y) — Qx is the slide's first example and Qy
 * rises from 0 to 1 — and the pinned constraints as text `kind,t,x,y;…` (kind p: a point Q(t) = (x, y);
 * v: a tangent Q'(t) = (x, y)). The coefficients are always the current curve: with pins, the pinned
 * unknowns are solved and the free ones keep their values.
 */
const schema = {
  a: vec2(-1, 2, { min: -COEFF_LIMIT, max: COEFF_LIMIT, digits: 4 }),
  b: vec2(1, -3, { min: -COEFF_LIMIT, max: COEFF_LIMIT, digits: 4 }),
  c: vec2(-1, 2, { min: -COEFF_LIMIT, max: COEFF_LIMIT, digits: 4 }),
  d: vec2(1, 0, { min: -COEFF_LIMIT, max: COEFF_LIMIT, digits: 4 }),
  pins: text('p,0,1,0;p,1,0,1', 200),
  t: num(0.4, { min: 0, max: 1, digits: 3 }),
};

type CubicState = StateOf<typeof schema>;
type Unknown = (typeof UNKNOWNS)[number];

interface Pin {
  kind: CubicConstraintKind;
  t: number;
  value: [number, number];
}

const round = (v: number, digits: number) => Number(v.toFixed(digits));

/** The pins as URL text (t to 3 digits, values to 4). */
export function formatPins(pins: readonly Pin[]): string {
  return pins.map((p) => `${p.kind === 'point' ? 'p' : 'v'},${round(p.t, 3)},${round(p.value[0], 4)},${round(p.value[1], 4)}`).join(';');
}

/** Read `kind,t,x,y;…`: null when anything is malformed (unknown kind, t outside [0, 1], too many). */
export function parsePins(textValue: string): Pin[] | null {
  if (textValue.trim() === '') return [];
  const parts = textValue.split(';');
  if (parts.length > MAX_PINS) return null;
  const out: Pin[] = [];
  for (const part of parts) {
    const f = part.split(',');
    if (f.length !== 4 || (f[0] !== 'p' && f[0] !== 'v')) return null;
    const [t, x, y] = f.slice(1).map((s) => (s.trim() === '' ? NaN : Number(s)));
    if (!(t >= 0 && t <= 1) || !(Math.abs(x) <= VALUE_LIMIT) || !(Math.abs(y) <= VALUE_LIMIT)) return null;
    out.push({ kind: f[0] === 'p' ? 'point' : 'tangent', t, value: [x, y] });
  }
  return out;
}

export default defineWidget({
  id: 'cubic',
  schema,
  mount(host, ctx) {
    const { theme, scope } = ctx;
    const s = pick(ctx.lang, STRINGS);
    const areas = widgetLayout(scope, host, 'cubic', ['controls', 'main', 'side', 'formula', 'caption']);

    // ---- Solving -------------------------------------------------------------------------------------
    // Preallocated 4×2 blocks: the coefficients (rows a, b, c, d; columns x, y), the pinned values, residuals.
    const X = [0, 1, 2, 3].map(() => [0, 0]);
    const freeValues = [0, 1, 2, 3].map(() => [0, 0]);
    const Bs: number[][][] = [0, 1, 2, 3, 4].map((m) => Array.from({ length: m }, () => [0, 0]));
    const Rs: number[][][] = [0, 1, 2, 3, 4].map((m) => Array.from({ length: m }, () => [0, 0]));
    let factor: LinearFactor | null = null;
    let factorKey = '';
    const structureOf = (pins: readonly Pin[]) => pins.map((p) => `${p.kind}@${p.t}`).join(';');
    function factorFor(pins: readonly Pin[]): LinearFactor | null {
      if (pins.length === 0) return null;
      const key = structureOf(pins);
      if (key !== factorKey) {
        factorKey = key;
        factor = factorLinearSystem(pins.map((p) => cubicConstraintRow(p.kind, p.t)));
      }
      return factor;
    }
    type Solved = { ok: true; coefficients: Pick<CubicState, Unknown>; redundant: number[] } | { ok: false; contradiction: number };
    /** Solve the pins with the free unknowns at `coeffs` (allocates only the four result pairs). */
    function solve(pins: readonly Pin[], coeffs: Pick<CubicState, Unknown>): Solved {
      UNKNOWNS.forEach((u, r) => {
        freeValues[r][0] = coeffs[u][0];
        freeValues[r][1] = coeffs[u][1];
      });
      const f = factorFor(pins);
      if (!f) return { ok: true, coefficients: { a: [...coeffs.a], b: [...coeffs.b], c: [...coeffs.c], d: [...coeffs.d] }, redundant: [] };
      const B = Bs[pins.length];
      pins.forEach((p, i) => {
        B[i][0] = p.value[0];
        B[i][1] = p.value[1];
      });
      solveInto(X, f, B, freeValues);
      const R = residualInto(Rs[pins.length], f, X, B);
      const tol = residualTolerance(f, B);
      const redundant: number[] = [];
      for (let i = 0; i < pins.length; i++) {
        if (!f.dependent[i]) continue;
        if (!(Math.abs(R[i][0]) <= tol && Math.abs(R[i][1]) <= tol)) return { ok: false, contradiction: i };
        redundant.push(i);
      }
      for (const row of X) if (!row.every((v) => Math.abs(v) <= COEFF_LIMIT)) return { ok: false, contradiction: -1 };
      return { ok: true, coefficients: { a: [X[0][0], X[0][1]], b: [X[1][0], X[1][1]], c: [X[2][0], X[2][1]], d: [X[3][0], X[3][1]] }, redundant };
    }

    // A link's pins that do not read (or contradict) are dropped with a notice; the coefficients stay.
    let pins: Pin[] = parsePins(ctx.initial.pins) ?? [];
    const problems: string[] = [];
    if (parsePins(ctx.initial.pins) === null) problems.push(fill(s.badPins, { text: ctx.initial.pins }));
    let first = solve(pins, ctx.initial);
    if (!first.ok) {
      problems.push(first.contradiction >= 0 ? fill(s.contradiction, { k: first.contradiction + 1 }) : fill(s.tooLarge, { max: COEFF_LIMIT }));
      pins = [];
      first = solve(pins, ctx.initial);
    }
    const initial: CubicState = { ...ctx.initial, ...(first.ok ? first.coefficients : {}), pins: formatPins(pins) };
    const defaultState: CubicState = {
      a: [...schema.a.default],
      b: [...schema.b.default],
      c: [...schema.c.default],
      d: [...schema.d.default],
      pins: schema.pins.default,
      t: schema.t.default,
    };
    const store = new Store<CubicState>(initial);
    if (problems.length > 0) ctx.notify(problems);
    let pinsText = initial.pins;
    let redundant: number[] = first.ok ? first.redundant : [];

    /** Apply new pins (and coefficients for the free unknowns); refused with a notice on a contradiction. */
    function commit(next: Pin[], coeffs: Pick<CubicState, Unknown> = store.state, extra: Partial<CubicState> = {}): boolean {
      const r = solve(next, coeffs);
      if (!r.ok) {
        // Back to the last good structure's factor before refusing.
        factorFor(pins);
        ctx.notify([r.contradiction >= 0 ? fill(s.contradiction, { k: r.contradiction + 1 }) : fill(s.tooLarge, { max: COEFF_LIMIT })]);
        syncControls();
        return false;
      }
      pins = next;
      redundant = r.redundant;
      pinsText = formatPins(next);
      store.set({ ...r.coefficients, pins: pinsText, ...extra });
      return true;
    }

    // ---- Curve view ------------------------------------------------------------------------------------
    const view = new View(scope, ctx.stage, viewHost(areas.main, s.viewTitle), {
      kind: '2d',
      label: s.viewLabel,
      bounds: { xmin: -0.5, xmax: 1.7, ymin: -0.35, ymax: 1.35 },
      panZoom: true,
      wheelZoom: ctx.embed,
      background: theme.background,
    });
    new Grid2D(view, theme);
    const curveLine = new ThickLine(view, CURVE_SAMPLES, { color: theme.curve, width: theme.curveWidth });
    const curveSamples = new Float64Array(CURVE_SAMPLES * 2);
    const qDisc = new Disc(view, theme.symbol.q, theme.handleRadius * 0.8);
    const qLabel = new Label(view, 'Q(t)', { color: theme.symbol.q, offset: [12, -14] });
    const pinColor = (i: number) => theme.controlPoints[(i + 1) % theme.controlPoints.length];
    const arrows = Array.from({ length: MAX_PINS }, (_, i) => new Arrow(view, pinColor(i), theme.auxWidth + 0.5));
    const bases = Array.from({ length: MAX_PINS }, (_, i) => new Disc(view, pinColor(i), theme.handleRadius * 0.45, { hollow: true }));
    const pinLabels = Array.from({ length: MAX_PINS }, (_, i) => new Label(view, `t_{${i + 1}}`, { color: pinColor(i), offset: [12, 16] }));
    const handles = new HandleLayer(view, theme, { normal: 0.02, coarse: 0.2, fine: 0.002 });
    let pinHandles: Handle[] = [];
    const tmpQ = [0, 0];
    const tip = [0, 0];
    const handlePos = Array.from({ length: MAX_PINS }, () => [0, 0]);

    function evalInto(out: number[], st: Pick<CubicState, Unknown>, t: number, derivative: boolean): number[] {
      for (let j = 0; j < 2; j++) {
        out[j] = derivative ? (3 * st.a[j] * t + 2 * st.b[j]) * t + st.c[j] : ((st.a[j] * t + st.b[j]) * t + st.c[j]) * t + st.d[j];
      }
      return out;
    }
    /** Where pin i's handle is: the point itself, or the tangent's tip drawn from the curve's point. */
    function handleAt(i: number, st: CubicState): number[] {
      const p = pins[i];
      const out = handlePos[i];
      if (p.kind === 'point') {
        out[0] = p.value[0];
        out[1] = p.value[1];
      } else {
        evalInto(tmpQ, st, p.t, false);
        out[0] = tmpQ[0] + p.value[0] * TANGENT_SCALE;
        out[1] = tmpQ[1] + p.value[1] * TANGENT_SCALE;
      }
      return out;
    }
    function movePin(i: number, pos: readonly number[]): void {
      const p = pins[i];
      let value: [number, number];
      if (p.kind === 'point') value = [pos[0], pos[1]];
      else {
        evalInto(tmpQ, store.state, p.t, false);
        value = [(pos[0] - tmpQ[0]) / TANGENT_SCALE, (pos[1] - tmpQ[1]) / TANGENT_SCALE];
      }
      if (!(Math.abs(value[0]) <= VALUE_LIMIT && Math.abs(value[1]) <= VALUE_LIMIT)) return;
      const next = pins.slice();
      next[i] = { ...p, value };
      commit(next);
    }
    function rebuildHandles(): void {
      for (const h of pinHandles) handles.remove(h);
      pinHandles = pins.map((p, i) =>
        handles.add({
          name: `pin${i + 1}`,
          label: fill(p.kind === 'point' ? s.handlePoint : s.handleTangent, { k: i + 1, t: round(p.t, 3) }),
          color: pinColor(i),
          hollow: p.kind === 'tangent',
          get: () => handleAt(i, store.state),
          set: (pos) => movePin(i, pos),
        }),
      );
    }

    // ---- Controls --------------------------------------------------------------------------------------
    const param = new ParameterControl(scope, areas.controls, {
      tex: 't',
      label: s.tLabel,
      playLabel: s.play,
      min: 0,
      max: 1,
      step: 0.001,
      digits: 2,
      get: () => store.state.t,
      set: (t) => store.set({ t }),
      testMode: ctx.testMode,
      lang: ctx.lang,
    });
    const pinPointButton = button(scope, areas.controls, s.pinPoint, () => addPin('point'), s.pinPointLabel);
    const pinTangentButton = button(scope, areas.controls, s.pinTangent, () => addPin('tangent'), s.pinTangentLabel);
    button(scope, areas.controls, s.reset, () => resetAll(), s.resetLabel);
    function addPin(kind: CubicConstraintKind): void {
      if (pins.length >= MAX_PINS) {
        ctx.notify([s.full]);
        return;
      }
      // Pinned where the curve is now, so pinning alone does not move it.
      const t = round(store.state.t, 3);
      const v = evalInto([0, 0], store.state, t, kind === 'tangent');
      commit([...pins, { kind, t, value: [round(v[0], 4), round(v[1], 4)] }]);
    }
    function resetAll(): void {
      pins = parsePins(defaultState.pins)!;
      pinsText = defaultState.pins;
      factorFor(pins);
      redundant = [];
      store.set(defaultState);
    }

    // Side: the coordinate plots, the coefficients, the constraints.
    viewTitle(areas.side, s.plotTitle);
    const plot = new Plot(scope, areas.side, {
      label: s.plotLabel,
      xTex: 't',
      xDomain: [0, 1],
      yDomain: [-0.5, 1.5],
      series: [
        { tex: 'Q_x', label: s.qx, color: theme.symbol.p0 },
        { tex: 'Q_y', label: s.qy, color: theme.symbol.p1, dashed: true },
      ],
      onScrub: (t) => param.setValue(t),
      digits: 2,
    });
    const plotXs = new Float64Array(CURVE_SAMPLES);
    const plotQx = new Float64Array(CURVE_SAMPLES);
    const plotQy = new Float64Array(CURVE_SAMPLES);
    for (let k = 0; k < CURVE_SAMPLES; k++) plotXs[k] = k / (CURVE_SAMPLES - 1);
    const cursorValues = new Float64Array(2);
    let plotRange = '';

    viewTitle(areas.side, s.coefficients);
    const coeffGrid = scope.element(areas.side, 'div', 'ib-cubic-coefficients');
    const coeffFields = {} as Record<Unknown, [NumberField, NumberField]>;
    for (const [r, u] of UNKNOWNS.entries()) {
      coeffFields[u] = [0, 1].map((axis) =>
        numberField(scope, coeffGrid, {
          tex: `${u}_${axis === 0 ? 'x' : 'y'}`,
          label: fill(s.coefficientLabel, { name: u, axis: axis === 0 ? 'x' : 'y', power: POWERS[r] }),
          min: -COEFF_LIMIT,
          max: COEFF_LIMIT,
          step: 0.1,
          digits: 3,
          value: store.state[u][axis],
          onChange: (v) => {
            const next = { a: store.state.a, b: store.state.b, c: store.state.c, d: store.state.d };
            const pair = [...next[u]];
            pair[axis] = v;
            next[u] = pair;
            commit(pins, next);
          },
        }),
      ) as [NumberField, NumberField];
    }
    const presetRow = scope.element(areas.side, 'div', 'ib-cubic-presets');
    setRichText(scope.element(presetRow, 'span', 'ib-cubic-presets-title'), s.presets);
    const presets = [
      { tex: s.preset1, x: [-1, 1, -1, 1] },
      { tex: s.preset2, x: [-1, 3, -1, 1] },
    ];
    for (const p of presets) {
      const b = button(scope, presetRow, '', () => {
        const st = store.state;
        pins = [];
        pinsText = '';
        redundant = [];
        factorFor(pins);
        store.set({ a: [p.x[0], st.a[1]], b: [p.x[1], st.b[1]], c: [p.x[2], st.c[1]], d: [p.x[3], st.d[1]], pins: '' });
      }, fill(s.presetLabel, { text: p.tex.replace(/\$/g, '') }));
      setRichText(b, p.tex);
    }

    viewTitle(areas.side, s.constraints);
    const status = scope.element(areas.side, 'p', 'ib-cubic-status');
    status.setAttribute('role', 'status');
    const pinList = scope.element(areas.side, 'div', 'ib-cubic-pins');
    let pinScope: Scope = scope.child();
    let pinControls: { kind: ChoiceControl<CubicConstraintKind>; t: NumberField }[] = [];
    let pinListKey = '';
    function rebuildPinList(): void {
      pinScope.dispose();
      pinScope = scope.child();
      pinControls = pins.map((p, i) => {
        const row = pinScope.element(pinList, 'div', 'ib-cubic-pin');
        row.style.setProperty('--ib-pin-color', pinColor(i));
        const kind = choice<CubicConstraintKind>(
          pinScope,
          row,
          `${i + 1}.`,
          [
            { value: 'point', label: s.kindPoint },
            { value: 'tangent', label: s.kindTangent },
          ],
          p.kind,
          (k) => {
            const next = pins.slice();
            // A new kind takes the curve's current value there (so the switch alone does not move it).
            const v = evalInto([0, 0], store.state, next[i].t, k === 'tangent');
            next[i] = { kind: k, t: next[i].t, value: [round(v[0], 4), round(v[1], 4)] };
            commit(next);
          },
        );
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
            const next = pins.slice();
            next[i] = { ...next[i], t: v };
            if (commit(next)) return;
            // Refused: the field shows the kept t again, even while it has focus.
            t.set(pins[i].t);
            t.input.value = String(pins[i].t);
          },
        });
        button(pinScope, row, s.remove, () => commit(pins.filter((_, j) => j !== i)), fill(s.removeLabel, { k: i + 1 }));
        return { kind, t };
      });
    }
    const clearButton = button(scope, areas.side, s.clear, () => commit([]), s.clearLabel);
    clearButton.classList.add('ib-cubic-clear');

    // ---- Formula: the coefficient form, and the system of the pins (retypeset when its shape changes) --
    const coeffCells = UNKNOWNS.flatMap((u) => [`${u}x`, `${u}y`]);
    const form = new Formula(
      scope,
      areas.formula,
      `\\begin{aligned} Q_x(t) &= ${texCell('ax')}\\,t^3 + ${texCell('bx')}\\,t^2 + ${texCell('cx')}\\,t + ${texCell('dx')} \\\\ Q_y(t) &= ${texCell('ay')}\\,t^3 + ${texCell('by')}\\,t^2 + ${texCell('cy')}\\,t + ${texCell('dy')} \\end{aligned}`,
      coeffCells,
      { label: s.formLabel },
    );
    const systemHost = scope.element(areas.formula, 'div', 'ib-cubic-system');
    let systemScope: Scope = scope.child();
    let system: { formula: Formula; a: (r: number, c: number) => string | null; b: (r: number, c: number) => string } | null = null;
    let systemKey = '';
    function rebuildSystem(): void {
      systemScope.dispose();
      systemScope = scope.child();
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
      const formula = new Formula(systemScope, systemHost, sys.tex, sys.cells, { label: s.systemLabel });
      system = { formula, a: sys.aCell, b: sys.bCell };
    }

    caption(areas.caption, s.caption);

    // ---- Linking -------------------------------------------------------------------------------------
    const row4 = [0, 0, 0, 0];
    function update(st: CubicState, prev?: CubicState): void {
      if (st.pins !== pinsText) {
        // Pins set from outside (setState, the URL): read and solve them like a commit.
        const next = parsePins(st.pins);
        const r = next ? solve(next, st) : null;
        if (next && r?.ok) {
          pins = next;
          redundant = r.redundant;
          pinsText = st.pins;
        }
      }
      const structure = structureOf(pins);
      const countKey = pins.map((p) => p.kind).join(',');
      if (countKey !== pinListKey) {
        pinListKey = countKey;
        rebuildPinList();
        rebuildHandles();
      }
      if (countKey !== systemKey) {
        systemKey = countKey;
        rebuildSystem();
      }
      const coeffsChanged = !prev || prev.a !== st.a || prev.b !== st.b || prev.c !== st.c || prev.d !== st.d;
      if (coeffsChanged) {
        for (let k = 0; k < CURVE_SAMPLES; k++) {
          evalInto(tmpQ, st, k / (CURVE_SAMPLES - 1), false);
          curveSamples[2 * k] = tmpQ[0];
          curveSamples[2 * k + 1] = tmpQ[1];
          plotQx[k] = tmpQ[0];
          plotQy[k] = tmpQ[1];
        }
        curveLine.setPointsWithGaps(curveSamples, CURVE_SAMPLES, 2);
        plotStale = true;
      }
      // The pins: handles, arrows, the system's numbers.
      pins.forEach((p, i) => {
        evalInto(tmpQ, st, p.t, false);
        bases[i].visible = true;
        bases[i].setPosition(tmpQ);
        pinLabels[i].visible = true;
        pinLabels[i].setPosition(tmpQ);
        if (p.kind === 'tangent') {
          tip[0] = tmpQ[0] + p.value[0] * TANGENT_SCALE;
          tip[1] = tmpQ[1] + p.value[1] * TANGENT_SCALE;
          arrows[i].set(tmpQ, tip);
          arrows[i].visible = true;
        } else arrows[i].visible = false;
      });
      for (let i = pins.length; i < MAX_PINS; i++) {
        arrows[i].visible = false;
        bases[i].visible = false;
        pinLabels[i].visible = false;
      }
      if (!prev || structure !== structureOf(prevPins)) {
        const free = factor && pins.length > 0 ? factor.free : [0, 1, 2, 3];
        const names = free.map((r) => `$\\mathbf{${UNKNOWNS[r]}}$`).join(', ');
        const parts: string[] = [];
        if (pins.length === 0) parts.push(s.none);
        else if (free.length === 0) parts.push(s.unique);
        else parts.push(fill(free.length === 1 ? s.familyOne : s.family, { k: pins.length, free: free.length, names }));
        for (const i of redundant) parts.push(fill(s.redundant, { k: i + 1 }));
        setRichText(status, parts.join(' '));
        plot.setMarkers(pins.map((p) => p.t));
        prevPins = pins;
      }
      const full = pins.length >= MAX_PINS;
      pinPointButton.disabled = full;
      pinTangentButton.disabled = full;
      clearButton.disabled = pins.length === 0;

      // Q(t).
      evalInto(tmpQ, st, st.t, false);
      qDisc.setPosition(tmpQ);
      qLabel.setPosition(tmpQ);
      param.sync(st.t);
      view.invalidate();
      panels.request();
    }

    // The side panels and the formulas (SVG and text: style, layout and paint) follow a drag every third
    // move and once at its end; the curve view follows every move.
    let plotStale = true;
    const panels = new GestureThrottle(() => {
      const st = store.state;
      if (plotStale) {
        plotStale = false;
        plot.setSeriesData(0, plotXs, plotQx, CURVE_SAMPLES);
        plot.setSeriesData(1, plotXs, plotQy, CURVE_SAMPLES);
        // The plot's y range follows the curve in nice steps (not on every move of a drag).
        let lo = Infinity;
        let hi = -Infinity;
        for (let k = 0; k < CURVE_SAMPLES; k++) {
          lo = Math.min(lo, plotQx[k], plotQy[k]);
          hi = Math.max(hi, plotQx[k], plotQy[k]);
        }
        const step = niceStep(Math.max(hi - lo, 0.5) / 4);
        const range = [Math.floor(lo / step - 0.5) * step, Math.ceil(hi / step + 0.5) * step] as const;
        const key = `${range[0]},${range[1]}`;
        if (key !== plotRange) {
          plotRange = key;
          plot.setDomain(null, range);
        }
      }
      for (const u of UNKNOWNS) {
        form.set(`${u}x`, st[u][0], 3);
        form.set(`${u}y`, st[u][1], 3);
      }
      // Coefficient fields: the pinned unknowns are read-only (the system determines them).
      const pivots = factor && pins.length > 0 ? factor.pivots : null;
      UNKNOWNS.forEach((u, r) => {
        for (let axis = 0; axis < 2; axis++) {
          const field = coeffFields[u][axis];
          field.set(st[u][axis]);
          const disabled = pivots !== null && pivots.includes(r);
          if (field.input.disabled !== disabled) {
            field.input.disabled = disabled;
            field.input.setAttribute('aria-label', fill(disabled ? s.coefficientPinned : s.coefficientLabel, { name: u, axis: axis === 0 ? 'x' : 'y', power: POWERS[r] }));
          }
        }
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
      evalInto(tmpQ, st, st.t, false);
      cursorValues[0] = tmpQ[0];
      cursorValues[1] = tmpQ[1];
      plot.setCursor(st.t, cursorValues);
    });
    let prevPins: Pin[] = [];
    function syncControls(): void {
      update(store.state, store.state);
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
      setState: (patch) => {
        if (patch.pins !== undefined && patch.pins !== pinsText) {
          const next = parsePins(patch.pins);
          if (!next) {
            ctx.notify([fill(s.badPins, { text: patch.pins })]);
            return;
          }
          const { pins: _p, ...rest } = patch;
          commit(next, { ...store.state, ...rest }, rest);
          return;
        }
        commit(pins, { ...store.state, ...patch }, patch);
      },
      actions: { ...param.actions, resetView: () => view.resetView(), resetState: () => resetAll() },
      probe: () => {
        const st = store.state;
        const sample = (t: number) => evalInto([0, 0], st, t, false);
        return {
          coefficients: UNKNOWNS.map((u) => [...st[u]]),
          pins: pins.map((p) => ({ kind: p.kind, t: p.t, value: [...p.value] })),
          rank: factor && pins.length > 0 ? factor.rank : 0,
          free: factor && pins.length > 0 ? factor.free.map((r) => UNKNOWNS[r]) : [...UNKNOWNS],
          pinned: factor && pins.length > 0 ? factor.pivots.map((r) => UNKNOWNS[r]) : [],
          redundant: [...redundant],
          condition: factor && pins.length > 0 ? factor.condition : 1,
          curve: [0, 0.25, 0.5, 0.75, 1].map((t) => ({ t, q: sample(t) })),
          point: sample(st.t),
          handles: pins.map((_, i) => [...handleAt(i, st)]),
          disabledFields: UNKNOWNS.filter((u) => coeffFields[u][0].input.disabled),
          systemShown: system !== null,
        };
      },
    };
  },
});
