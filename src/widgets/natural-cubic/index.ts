import {
  axisTicksInto,
  compactNumber,
  conditionNumber,
  continuity,
  continuityClass,
  increasingBy,
  naturalCubic,
  naturalSpline,
  sampleIntervalInto,
  smallestGap,
  snapBetween,
  vec,
  type NaturalCubic,
  type Spline,
} from '../../core';
import { ControlPolygon } from '../../render/polygon';
import { Arrow } from '../../render/marks';
import { ThickLine } from '../../render/thick-line';
import { View } from '../../render/view';
import { button, setRichText } from '../../ui/controls';
import { Formula, alignedFormula } from '../../ui/formula';
import { boundPointList } from '../../ui/bound-controls';
import { planeView } from '../../ui/figure-view';
import { HandleLayer } from '../../ui/handles';
import { fill, pick } from '../../ui/i18n';
import { Label } from '../../ui/labels';
import { caption, viewHost, widgetLayout } from '../../ui/layout';
import { texCell, texCellMatrix } from '../../ui/tex';
import { unrecorded } from '../../ui/history';
import type { StateOf } from '../schema';
import { defineWidget } from '../types';
import { say, spokenNumber, spokenPoint, spokenPoints } from '../../ui/spoken';
import { DEFAULT_TS, MAX_SPLINE, schema } from './schema';
import { STRINGS } from './strings';
import './style.css';

/**
 * The t handles snap to this and keep at least this far apart: every tᵢ is then exact in the URL (4
 * decimals) and T never becomes singular to double precision (naturalCubic refuses equal tᵢ).
 */
const T_STEP = 0.001;
/**
 * Above this condition number the cubic is not drawn. About log₁₀ κ digits of the data are lost in T⁻¹;
 * the tᵢ are given to 3 decimals (the axis, the link), so beyond κ = 10⁴ their rounding alone can change
 * the coefficients completely: the curve on screen would be an accident of rounding.
 */
const ILL_CONDITIONED = 1e4;

type NaturalState = StateOf<typeof schema>;
const T_KEYS = ['t1', 't2', 't3', 't4'] as const;

const SAMPLES = 241;
const SPLINE_PER_SEGMENT = 40;
const SPLINE_SAMPLES = (MAX_SPLINE - 1) * SPLINE_PER_SEGMENT + 1;
/** Second-derivative arrows at a tenth of Q'' (world units per unit of u²). */
const ACCEL_SCALE = 0.1;
const TICKS = 11;

const T_CELLS = [0, 1, 2, 3].flatMap((r) => [0, 1, 2, 3].map((c) => `T${r}${c}`));
const I_CELLS = [0, 1, 2, 3].flatMap((r) => [0, 1, 2, 3].map((c) => `I${r}${c}`));
const CELLS = [...T_CELLS, ...I_CELLS, 'k'] as const;
const END_CELLS = ['e0x', 'e0y', 'e1x', 'e1y'] as const;

const tsOf = (st: NaturalState): number[] => [st.t1, st.t2, st.t3, st.t4];
const DEFAULT_T_STATE = { t1: DEFAULT_TS[0], t2: DEFAULT_TS[1], t3: DEFAULT_TS[2], t4: DEFAULT_TS[3] };

/** Formula cells set as vectors (constants: no array per move). */
const CELLS_E0X_E0Y = ['e0x', 'e0y'] as const;
const CELLS_E1X_E1Y = ['e1x', 'e1y'] as const;

export default defineWidget({
  schema,
  describe(st, lang) {
    const ts = [st.t1, st.t2, st.t3, st.t4];
    const through = st.points.map((p, i) => `Q(${spokenNumber(ts[i], 3)}) = ${spokenPoint(p)}`).join(', ');
    return say(STRINGS, lang, 'state', { through, n: st.spline.length, points: spokenPoints(st.spline, (i) => `P${i}`) });
  },
  /**
   * tᵢ out of order (setState, Reset to such a link) are refused: the last good ones stay. The link the widget
   * opens with is left to mount, which says why it falls back to the default tᵢ.
   */
  normalize(st, prev) {
    if (st === prev || increasingBy(tsOf(st), T_STEP)) return st;
    return { ...st, ...(increasingBy(tsOf(prev), T_STEP) ? { t1: prev.t1, t2: prev.t2, t3: prev.t3, t4: prev.t4 } : DEFAULT_T_STATE) };
  },
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const s = pick(ctx.lang, STRINGS);
    if (!increasingBy(tsOf(store.state), T_STEP)) {
      ctx.notify([fill(s.badTs, { gap: T_STEP, ts: tsOf(store.state).join(', ') })]);
      unrecorded(() => store.set(DEFAULT_T_STATE));
    }
    const areas = widgetLayout(scope, host, 'natural-cubic', ['controls', 'main', 'side', 'formula', 'caption']);

    // ---- 1. The cubic through four points --------------------------------------------------------
    const view = planeView(ctx, areas.main, s.viewTitle, s.viewLabel, { xmin: -6.5, xmax: 6.5, ymin: -3.2, ymax: 3.2 });
    const ghost = new ThickLine(view, SAMPLES, { color: theme.symbol.ghost, width: theme.curveWidth, opacity: 0.5, renderOrder: 1 });
    const curve = new ThickLine(view, SAMPLES, { color: theme.curve, width: theme.curveWidth, renderOrder: 2 });
    const samples = new Float32Array(SAMPLES * 2);
    let drawn = false;
    const colors = [0, 1, 2, 3].map((i) => theme.controlPoints[i]);
    const pointLabels = [0, 1, 2, 3].map((i) => new Label(view, `\\mathbf{Q}(t_${i + 1})`, { color: colors[i], offset: [12, -14] }));
    const layer = new HandleLayer(view, theme);
    [0, 1, 2, 3].forEach((i) => {
      layer.add({
        name: `Q${i + 1}`,
        label: fill(s.point, { i: i + 1 }),
        color: colors[i],
        get: () => store.state.points[i],
        set: (p) => store.set({ points: store.state.points.map((q, k) => (k === i ? p : q)) }),
      });
    });

    // ---- The t axis: a strip view whose x is t ------------------------------------------------------
    const axisHost = viewHost(areas.main, s.axisTitle);
    axisHost.classList.add('ib-nc-axis');
    const axis = new View(scope, ctx.stage, axisHost, {
      kind: '2d',
      label: s.axisLabel,
      bounds: { xmin: -0.05, xmax: 1.05, ymin: -0.07, ymax: 0.07 },
      panZoom: false,
      background: theme.background,
    });
    const axisLine = new ThickLine(axis, 2, { color: theme.axis, width: 1.5 });
    axisLine.setSegment([0, 0], [1, 0]);
    const ticks = new ThickLine(axis, TICKS + 1, { color: theme.axis, width: 1.5 });
    ticks.setSegments(axisTicksInto(new Float32Array(TICKS * 4), TICKS, 0.02, 0.01, 5), TICKS, 2);
    for (const x of [0, 0.5, 1]) new Label(axis, String(x), { color: theme.muted, offset: [-4, 20] }).setPosition([x, 0]);
    new Label(axis, 't', { color: theme.muted, offset: [10, 4] }).setPosition([1.02, 0]);
    const tLabels = [0, 1, 2, 3].map((i) => new Label(axis, `t_${i + 1}`, { color: colors[i], offset: [-6, -16] }));
    const axisLayer = new HandleLayer(axis, theme, { normal: 0.01, coarse: 0.1, fine: T_STEP });
    const tHandles = T_KEYS.map((key, i) =>
      axisLayer.add({
        name: key,
        label: fill(s.tHandle, { i: i + 1, t: store.state[key].toFixed(3) }),
        spoken: () => fill(s.tHandle, { i: i + 1, t: spokenNumber(store.state[key], 3) }),
        color: colors[i],
        get: () => [store.state[key], 0],
        // On the axis, on the 0.001 grid, between its neighbours: at least one step from each (the default
        // ⅓ and ⅔ are off the grid, so the bounds are rounded inwards onto it).
        constrain: (p) => [snapBetween(tsOf(store.state), i, p[0], T_STEP), 0],
        set: (p) => store.set({ [key]: p[0] }),
      }),
    );

    // ---- 2. The natural cubic spline through N points ---------------------------------------------------
    const splineView = planeView(ctx, areas.side, s.splineTitle, s.splineLabel, { xmin: -5.5, xmax: 5.5, ymin: -3, ymax: 3.2 });
    const polygon = new ControlPolygon(splineView, MAX_SPLINE, { color: theme.symbol.ghost, width: 1.5, opacity: 0.45 });
    const splineCurve = new ThickLine(splineView, SPLINE_SAMPLES, { color: theme.curve, width: theme.curveWidth, renderOrder: 2 });
    const splineSamples = new Float32Array(SPLINE_SAMPLES * 2);
    const accel = Array.from({ length: MAX_SPLINE }, () => new Arrow(splineView, theme.symbol.a, theme.auxWidth));
    const endLabels = [0, 1].map(() => new Label(splineView, "\\mathbf{Q}''=\\mathbf{0}", { color: theme.symbol.a, offset: [-30, 26] }));
    const splineBar = scope.element(areas.side, 'div', 'ib-nc-bar');
    boundPointList(ctx, splineView, 'spline', {
      counts: schema.spline,
      label: (i) => fill(s.splinePoint, { i }),
      insert: 'nearest',
      tex: (i) => `P_{${i}}`,
      labelColor: theme.text,
      buttonHost: splineBar,
    });

    // ---- Controls -----------------------------------------------------------------------------------
    button(scope, areas.controls, s.even, () => store.set(DEFAULT_T_STATE), s.evenLabel);
    button(scope, areas.controls, s.crowd, () => store.set({ t1: 0, t2: 0.332, t3: 0.334, t4: 1 }), s.crowdLabel);
    button(scope, areas.controls, s.reset, ctx.reset, s.resetLabel);

    // ---- Formulas -------------------------------------------------------------------------------------
    const formula = alignedFormula(scope, areas.formula, CELLS, { label: s.formulaLabel, widest: '\u2212000.00' }, [
      '\\mathbf{Q}(t) &= \\begin{bmatrix} t^3 & t^2 & t & 1 \\end{bmatrix} T^{-1} \\begin{bmatrix} \\mathbf{Q}(t_1) \\\\ \\mathbf{Q}(t_2) \\\\ \\mathbf{Q}(t_3) \\\\ \\mathbf{Q}(t_4) \\end{bmatrix}, \\qquad',
      `\\kappa_\\infty(T) = \\|T\\|_\\infty \\, \\|T^{-1}\\|_\\infty = ${texCell('k', 216, 0)} \\\\[4pt]`,
      `T &= ${texCellMatrix('T', 4, 4, undefined, 3)}, \\qquad T^{-1} = ${texCellMatrix('I', 4, 4)}`,
    ]);
    const splineFormula = new Formula(
      scope,
      areas.formula,
      `\\mathbf{Q}''(\\tau_0) = (${texCell('e0x')},\\ ${texCell('e0y')}), \\qquad \\mathbf{Q}''(\\tau_{N-1}) = (${texCell('e1x')},\\ ${texCell('e1y')})`,
      END_CELLS,
      { label: s.splineFormulaLabel, display: false },
    );
    const splineStatus = scope.element(areas.formula, 'p', 'ib-nc-status');
    const { warning } = caption(areas.caption, s.caption);

    // ---- One update from the state to every view ---------------------------------------------------------
    /** The cubic of the current tᵢ, and the last well-conditioned one (drawn faded when T is not). */
    let current: NaturalCubic | null = null;
    let cubic: NaturalCubic | null = null;
    let kappa = NaN;
    let spline: Spline = naturalSpline(store.state.spline);
    const joints: string[] = [];
    const secondDerivatives: number[][] = [];
    const d2 = [0, 0];
    const tip = [0, 0];

    store.watch(['points', ...T_KEYS], (st) => {
      const ts = tsOf(st);
      // normalize keeps the tᵢ increasing, so naturalCubic cannot refuse them.
      const next = naturalCubic(st.points, ts);
      current = next;
      kappa = conditionNumber(next.matrix);
      for (let r = 0; r < 4; r++) {
        for (let c = 0; c < 4; c++) {
          formula.set(T_CELLS[4 * r + c] as (typeof CELLS)[number], next.matrix[r][c], 3);
          formula.setText(I_CELLS[4 * r + c] as (typeof CELLS)[number], compactNumber(next.inverse[r][c]));
        }
      }
      formula.setText('k', compactNumber(kappa).replace(/\.00$/, ''));
      const ill = !(kappa <= ILL_CONDITIONED);
      if (!ill) {
        cubic = next;
        sampleIntervalInto(samples, next.point, ts[0], ts[3], SAMPLES);
        curve.setPoints(samples, SAMPLES, 2);
        ghost.setPoints(samples, SAMPLES, 2);
      }
      drawn = !ill;
      curve.visible = !ill;
      ghost.visible = ill && cubic !== null;
      const { gap, at } = smallestGap(ts);
      setRichText(warning, ill ? fill(s.illConditioned, { kappa: compactNumber(kappa), i: at, j: at + 1, gap: gap.toFixed(3) }) : '');
      warning.classList.toggle('ib-nc-ill', ill);
      for (let i = 0; i < 4; i++) {
        pointLabels[i].setPosition(st.points[i]);
        tLabels[i].setPosition([ts[i], 0]);
      }
      view.invalidate();
      axis.invalidate();
    });
    store.watch(T_KEYS, (st) => T_KEYS.forEach((k, i) => tHandles[i].setLabel(fill(s.tHandle, { i: i + 1, t: st[k].toFixed(3) }))));
    store.watch(['spline'], (st) => {
      spline = naturalSpline(st.spline);
      const n = st.spline.length;
      const segs = spline.segmentCount;
      const count = segs * SPLINE_PER_SEGMENT + 1;
      spline.sampleInto(splineSamples, count);
      splineCurve.setPoints(splineSamples, count, 2);
      polygon.set(st.spline);
      secondDerivatives.length = 0;
      let max = 0;
      for (let i = 0; i < MAX_SPLINE; i++) {
        accel[i].visible = i < n;
        if (i >= n) continue;
        spline.derivative(i, 2, d2);
        secondDerivatives.push([d2[0], d2[1]]);
        if (i > 0 && i < n - 1) max = Math.max(max, vec.length(d2));
        accel[i].set(st.spline[i], vec.scaleAndAdd(tip, st.spline[i], d2, ACCEL_SCALE));
      }
      endLabels[0].setPosition(st.spline[0]);
      endLabels[1].setPosition(st.spline[n - 1]);
      const first = secondDerivatives[0];
      const last = secondDerivatives[n - 1];
      splineFormula.setVector(CELLS_E0X_E0Y, first);
      splineFormula.setVector(CELLS_E1X_E1Y, last);
      joints.length = 0;
      for (let j = 1; j < segs; j++) joints.push(continuityClass(continuity(spline, j)));
      const allC2 = joints.every((c) => c === 'C2');
      const classes = allC2 ? fill(s.allC2, { n: joints.length }) : joints.map((c, j) => `$P_{${j + 1}}$: ${c === 'none' ? '—' : `$${c[0]}^${c[1]}$`}`).join(', ');
      setRichText(splineStatus, `${fill(s.joints, { last: n - 2, classes })} ${fill(s.ends, { max: max.toFixed(2) })}`);
      splineView.invalidate();
    });

    return {
      actions: {
        resetView: () => {
          view.resetView();
          splineView.resetView();
        },
      },
      probe: () => ({
        kappa,
        drawn,
        ghost: !drawn && cubic !== null,
        samples: Array.from(samples),
        ts: current ? [...current.ts] : null,
        coefficients: current ? current.coefficients.map((r) => [...r]) : null,
        inverse: current ? current.inverse.map((r) => [...r]) : null,
        spline: {
          segments: spline.segmentCount,
          samples: Array.from(splineSamples.subarray(0, 2 * (spline.segmentCount * SPLINE_PER_SEGMENT + 1))),
          secondDerivatives: secondDerivatives.map((d) => [...d]),
          joints: [...joints],
        },
      }),
    };
  },
});
