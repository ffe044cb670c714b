import {
  BEZIER,
  bernstein,
  bezierDerivative,
  bezierPoint,
  convexHull,
  deCasteljauInto,
  deCasteljauLevelStart,
  flattenInto,
  lerpNeighboursInto,
  sampleFlatBezierInto,
  splitFromLevelsInto,
  unflatten,
  vec,
} from '../../core';
import type { Scope } from '../../render/scope';
import { ConvexFill } from '../../render/fill';
import { Dots } from '../../render/dots';
import { Arrow, Disc } from '../../render/marks';
import { ThickLine } from '../../render/thick-line';
import { boundCheckbox, boundParameter, boundPointList, parameterPlot } from '../../ui/bound-controls';
import { button, setRichText } from '../../ui/controls';
import { Formula, alignedFormula } from '../../ui/formula';
import { fill, pick } from '../../ui/i18n';
import { Label } from '../../ui/labels';
import { planeView } from '../../ui/figure-view';
import { caption, viewTitle, widgetFrame } from '../../ui/layout';
import { Plot } from '../../ui/plot';
import { StepPlayer } from '../../ui/step-player';
import { texCell, texCellMatrix, texMatrix } from '../../ui/tex';
import { defineWidget } from '../types';
import { say, spokenNumber, spokenPoint, spokenPoints } from '../../ui/spoken';
import { MAX_POINTS, schema } from './schema';
import { STRINGS } from './strings';
import './style.css';


const SAMPLES = 257;
const HALF_SAMPLES = 129;
/** Room for every level of the largest construction, packed (deCasteljauInto's layout). */
const LEVEL_ROOM = (MAX_POINTS * (MAX_POINTS + 1)) / 2;
const G_CELLS = ['g00', 'g01', 'g10', 'g11', 'g20', 'g21', 'g30', 'g31'] as const;
const T_CELLS = ['t3', 't2', 't1'] as const;
const MATRIX_CELLS = [...T_CELLS, 'qx', 'qy', ...G_CELLS] as const;
const HERMITE_CELLS = ['v0x', 'v0y', 'v1x', 'v1y'] as const;

/** Formula cells set as vectors (constants: no array per move). */
const CELLS_QX_QY = ['qx', 'qy'] as const;

export default defineWidget({
  schema,
  describe(st, lang) {
    const q = bezierPoint(st.points, st.t);
    return say(STRINGS, lang, 'state', { n: st.points.length - 1, points: spokenPoints(st.points, (i) => `P${i}`), t: spokenNumber(st.t), q: spokenPoint(q) });
  },
  // The step is a level of the construction (at most the degree); one shown to the end stays at the end when the degree changes.
  normalize(st, prev) {
    const n = st.points.length - 1;
    const was = prev.points.length - 1;
    const step = st.step === prev.step && prev.step >= was ? n : Math.min(st.step, n);
    return step === st.step ? st : { ...st, step };
  },
  linkProblems: (st, lang) => (st.step < st.points.length ? [] : [fill(pick(lang, STRINGS).stepClamped, { step: st.step, deg: st.points.length - 1 })]),
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'bezier', STRINGS, ['controls', 'main', 'side', 'formula', 'caption']);

    // ---- Curve view: hull, polygon, levels, curve, split halves, Q(t), Hermite arrows -------------
    const view = planeView(ctx, areas.main, s.viewTitle, s.viewLabel, { xmin: -6.5, xmax: 6.5, ymin: -3.6, ymax: 4.2 });
    const hullFill = new ConvexFill(view, MAX_POINTS, theme.shade);
    const hullEdge = new ThickLine(view, MAX_POINTS + 1, { color: theme.symbol.ghost, width: 1.25, opacity: 0.8, renderOrder: -4 });
    // Level 0 (the control polygon) in the light ghost colour: theme.levels starts at level 1.
    const polygon = new ThickLine(view, MAX_POINTS, { color: theme.symbol.ghost, width: theme.auxWidth - 0.5, renderOrder: 1 });
    const curve = new ThickLine(view, SAMPLES, { color: theme.curve, width: theme.curveWidth, renderOrder: 2 });
    // Level r (1 … n − 1) as a polyline in its own colour; level n is a single point.
    const levelLines = Array.from({ length: MAX_POINTS - 2 }, (_, r) => new ThickLine(view, MAX_POINTS - 1 - r, { color: theme.levels[r % theme.levels.length], width: theme.auxWidth, renderOrder: 3 }));
    const levelDots = new Dots(view, LEVEL_ROOM, { radius: theme.handleRadius * 0.55, color: theme.levels[0], renderOrder: 9 });
    // Not v0's and v1's colours: both toggles may be on at once.
    const leftColor = theme.symbol.a;
    const rightColor = theme.symbol.beta;
    const [leftHalf, rightHalf] = [leftColor, rightColor].map((color) => new ThickLine(view, HALF_SAMPLES, { color, width: theme.curveWidth, renderOrder: 4 }));
    const [leftPolygon, rightPolygon] = [leftColor, rightColor].map((color) => new ThickLine(view, MAX_POINTS, { color, width: theme.auxWidth, opacity: 0.9, renderOrder: 4 }));
    const splitDots = new Dots(view, 2 * MAX_POINTS, { radius: theme.handleRadius * 0.6, color: leftColor, hollow: true, renderOrder: 10 });
    // v0 and v1 are drawn at 1/n of their length, as the Hermite widget draws them at a third, along the
    // first and last legs: P0 → P1 and P(n−1) → Pn (full length they leave the view at once: v0 = 3(P1 − P0)).
    const arrowV0 = new Arrow(view, theme.symbol.v0, theme.auxWidth + 1);
    const arrowV1 = new Arrow(view, theme.symbol.v1, theme.auxWidth + 1);
    let labelV0: Label | null = null;
    let labelV1: Label | null = null;
    const qDisc = new Disc(view, theme.symbol.q, theme.handleRadius * 0.8);
    const labelQ = new Label(view, '\\mathbf{Q}(t)', { color: theme.symbol.q, offset: [12, 18] });
    const pointLabels = Array.from({ length: MAX_POINTS }, (_, i) => new Label(view, `P_{${i}}`, { color: theme.controlPoints[i], offset: [12, -14] }));

    // ---- Buffers (allocated once; per move everything is written in place) -----------------------
    const levels = new Float64Array(LEVEL_ROOM * 2);
    /** levels[r] as a view of the packed buffer, rebuilt when the degree changes (not per move). */
    let levelViews: Float64Array[] = [];
    const partial = new Float64Array(MAX_POINTS * 2);
    const samples = new Float64Array(SAMPLES * 2);
    const [leftSamples, rightSamples] = [0, 1].map(() => new Float64Array(HALF_SAMPLES * 2));
    const [leftFlat, rightFlat] = [0, 1].map(() => new Float64Array(MAX_POINTS * 2));
    const hullFlat = new Float64Array((MAX_POINTS + 1) * 2);
    let hullCount = 0;
    const [q, v0, v1, v0Tip, v1Tail, v1Mid] = Array.from({ length: 6 }, () => [0, 0]);
    const weights = new Float64Array(MAX_POINTS);
    /** weights[0 … n] and the Bernstein-sum cell names, made with the degree (not per move). */
    let weightsView = weights.subarray(0, 4);
    let weightCells: string[] = [];
    let degree = 0;
    let position = store.state.step;

    // ---- Controls -------------------------------------------------------------------------------
    const param = boundParameter(ctx, areas.controls, 't', { label: s.tLabel, playLabel: s.play, duration: 4 });
    for (const key of ['hull', 'split', 'hermite'] as const) boundCheckbox(ctx, areas.controls, key, s[key]);
    button(scope, areas.controls, s.reset, ctx.reset, s.resetLabel);

    let plot: Plot | null = null;
    boundPointList(ctx, view, 'points', {
      counts: schema.points,
      label: (i) => fill(s.point, { i }),
      // The dragged point's Bernstein polynomial stands out: how much P_i weighs along the curve.
      onDrag: (i) => plot?.emphasize(i),
      buttonHost: areas.controls,
    });

    // ---- Parts that depend on the degree: steps, basis plot, formulas (rebuilt when it changes) ---
    const stepsHost = scope.element(areas.caption, 'div', 'ib-bezier-steps');
    const { warning: note } = caption(areas.caption, s.caption);
    viewTitle(areas.side, s.basisTitle);
    const plotHost = scope.element(areas.side, 'div', 'ib-bezier-plot');
    const formulaHost = scope.element(areas.formula, 'div', 'ib-bezier-formula');
    const hermiteHost = scope.element(areas.formula, 'div', 'ib-bezier-hermite');
    let degreeScope: Scope = scope.child();
    let steps!: StepPlayer;
    let formula!: Formula;
    let hermiteFormula!: Formula;

    function buildForDegree(n: number): void {
      degreeScope.dispose();
      degreeScope = scope.child();
      const count = n + 1;
      levelViews = Array.from({ length: count }, (_, r) => {
        const start = deCasteljauLevelStart(count, r);
        return levels.subarray(start * 2, (start + count - r) * 2);
      });
      weightsView = weights.subarray(0, count);
      weightCells = Array.from({ length: count }, (_, i) => `b${i}`);
      // Dot k is point i of level r ≥ 1, in the packed order: its colour is its level's.
      for (let r = 1; r < count; r++) {
        const start = deCasteljauLevelStart(count, r) - count;
        for (let i = 0; i < count - r; i++) levelDots.setColor(start + i, theme.levels[(r - 1) % theme.levels.length]);
      }
      for (let i = 0; i < 2 * count; i++) splitDots.setColor(i, i < count ? leftColor : rightColor);
      for (let i = 0; i < MAX_POINTS; i++) pointLabels[i].visible = i < count;
      labelV0?.dispose();
      labelV1?.dispose();
      labelV0 = new Label(view, `\\tfrac{1}{${n}}\\mathbf{v}_0`, { color: theme.symbol.v0, offset: [-14, 16], className: 'ib-label-end' });
      labelV1 = new Label(view, `\\tfrac{1}{${n}}\\mathbf{v}_1`, { color: theme.symbol.v1, offset: [12, 0] });
      levelLines.forEach((line, r) => (line.visible = r + 1 < n));

      steps = new StepPlayer(degreeScope, stepsHost, {
        ...ctx,
        field: 'step',
        steps: Array.from({ length: count }, (_, r) => ({
          id: `level-${r}`,
          caption: r === 0 ? fill(s.step0, { count, deg: n }) : r === n ? fill(s.stepLast, { deg: n }) : fill(s.stepLevel, { level: r, count: count - r, prev: r - 1 }),
        })),
        label: s.stepsLabel,
        onPosition: (p) => {
          position = p;
          drawConstruction();
          view.invalidate();
        },
      });

      plot = parameterPlot({ scope: degreeScope }, plotHost, param, {
        label: fill(s.basisLabel, { deg: n }),
        yDomain: [-0.05, 1.05],
        series: Array.from({ length: count }, (_, i) => ({ tex: `B_{${i},${n}}(t)`, label: `B${i},${n}`, color: theme.controlPoints[i % theme.controlPoints.length] })),
        lineWidth: theme.auxWidth + 0.5,
      });
      for (let i = 0; i < count; i++) plot.setSeriesFunction(i, (t) => bernstein(n, i, t));

      // The cubic in the lecture's matrix form; other degrees as the Bernstein sum, with live weights.
      const Q = '\\mathbf{Q}(t)';
      const terms = Array.from({ length: count }, (_, i) => `${texCell(`b${i}`)}\\,P_{${i}}`);
      // Long sums wrap after six terms.
      const lines = [terms.slice(0, 6).join(' + '), terms.slice(6).join(' + ')].filter(Boolean);
      const tex =
        n === 3
          ? [
              `${Q} &= \\begin{bmatrix} t^3 & t^2 & t & 1 \\end{bmatrix} \\cdot M_B \\cdot \\begin{bmatrix} P_0 & P_1 & P_2 & P_3 \\end{bmatrix}^T \\\\[2pt]`,
              `&= \\begin{bmatrix} ${texCell('t3')} & ${texCell('t2')} & ${texCell('t1')} & 1 \\end{bmatrix} \\cdot ${texMatrix(BEZIER)} \\cdot ${texCellMatrix('g', 4, 2)} = \\begin{bmatrix} ${texCell('qx')} & ${texCell('qy')} \\end{bmatrix}`,
            ]
          : [
              `${Q} &= \\sum_{i=0}^{${n}} B_{i,${n}}(t)\\,P_i \\\\[2pt]`,
              lines.map((l, k) => `&${k === 0 ? '=' : '\\quad +'} ${l}`).join(' \\\\ '),
              `= \\begin{bmatrix} ${texCell('qx')} & ${texCell('qy')} \\end{bmatrix}`,
            ];
      const cells = n === 3 ? MATRIX_CELLS : [...weightCells, 'qx', 'qy'];
      formula = alignedFormula(degreeScope, formulaHost, cells, { label: s.formulaLabel }, tex);
      hermiteFormula = new Formula(
        degreeScope,
        hermiteHost,
        `\\mathbf{v}_0 = \\mathbf{Q}'(0) = ${n}(P_1 - P_0) = \\begin{bmatrix} ${texCell('v0x')} & ${texCell('v0y')} \\end{bmatrix}, \\qquad \\mathbf{v}_1 = \\mathbf{Q}'(1) = ${n}(P_{${n}} - P_{${n - 1}}) = \\begin{bmatrix} ${texCell('v1x')} & ${texCell('v1y')} \\end{bmatrix}`,
        HERMITE_CELLS,
        { label: s.formulaLabel },
      );
      position = steps.displayed;
    }

    /** The construction at the StepPlayer's displayed position: whole levels, and the next one growing. */
    function drawConstruction(): void {
      const n = degree;
      const full = Math.min(Math.floor(position + 1e-9), n);
      const f = Math.min(Math.max(position - full, 0), 1);
      let dots = 0;
      for (let r = 1; r <= n; r++) {
        const m = n + 1 - r;
        const line = r < n ? levelLines[r - 1] : null;
        // The growing level: each new point slides from P_{i,r−1} towards its place, a fraction f·t along.
        const src = r <= full ? levelViews[r] : r === full + 1 && f > 0 ? lerpNeighboursInto(partial, levelViews[r - 1], m, f * store.state.t) : null;
        if (line) {
          line.visible = src !== null;
          if (src) line.setPoints(src, m, 2);
        }
        if (!src) continue;
        for (let i = 0; i < m; i++) levelDots.setXYZ(dots + i, src[2 * i], src[2 * i + 1]);
        dots += m;
      }
      levelDots.setCount(dots);
    }

    // ---- Linking: each part declares the fields it reads ------------------------------------------
    store.watch(['points'], (st) => {
      if (st.points.length - 1 !== degree) buildForDegree((degree = st.points.length - 1));
    });
    // The levels at t; Q(t) is the last level's single point; the weights in the plot and the formula.
    store.watch(['points', 't'], (st) => {
      const n = degree;
      deCasteljauInto(levels, st.points, st.t);
      vec.copy(q, levelViews[n]);
      qDisc.setPosition(q);
      labelQ.setPosition(q);
      for (let i = 0; i <= n; i++) weights[i] = bernstein(n, i, st.t);
      plot?.setCursor(st.t, weightsView);
      if (n === 3) T_CELLS.forEach((cell, k) => formula.set(cell, st.t ** (3 - k), 3));
      else for (let i = 0; i <= n; i++) formula.set(weightCells[i], weights[i], 3);
      formula.setVector(CELLS_QX_QY, q);
      drawConstruction();
      view.invalidate();
    });
    store.watch(['points'], (st) => {
      const n = degree;
      const a = st.points[0];
      const b = st.points[n];
      sampleFlatBezierInto(samples, levelViews[0], n + 1, SAMPLES);
      curve.setPoints(samples, SAMPLES, 2);
      polygon.setPoints(levelViews[0], n + 1, 2);
      for (let i = 0; i <= n; i++) pointLabels[i].setPosition(st.points[i]);
      bezierDerivative(st.points, 0, v0);
      bezierDerivative(st.points, 1, v1);
      // v1 arrives at Pn: drawn from Pn − v1/n (= P(n−1)) to Pn, along the last leg as on the slide.
      arrowV0.set(a, vec.scaleAndAdd(v0Tip, a, v0, 1 / n));
      arrowV1.set(vec.scaleAndAdd(v1Tail, b, v1, -1 / n), b);
      labelV0?.setPosition(v0Tip);
      labelV1?.setPosition(vec.lerp(v1Mid, v1Tail, b, 0.5));
      HERMITE_CELLS.forEach((cell, k) => hermiteFormula.set(cell, (k < 2 ? v0 : v1)[k % 2]));
      if (n === 3) for (let k = 0; k < 8; k++) formula.set(G_CELLS[k], levels[k]);
    });
    store.watch(['points', 'hull'], (st) => {
      // convexHull allocates a few small arrays (≤ 11 points), only while the hull is shown.
      if (st.hull) {
        hullCount = Math.max(0, flattenInto(hullFlat, convexHull(st.points), true) - 1);
        hullFill.setPolygon(hullFlat, hullCount);
        hullEdge.setPoints(hullFlat, hullCount > 1 ? hullCount + 1 : 0, 2);
      }
      hullFill.visible = hullEdge.visible = st.hull;
      view.invalidate();
    });
    // Split at t: first points of the levels (left), last points in reverse (right).
    store.watch(['points', 't', 'split'], (st) => {
      const count = degree + 1;
      if (st.split) {
        splitFromLevelsInto(leftFlat, rightFlat, levels, count);
        leftHalf.setPoints(sampleFlatBezierInto(leftSamples, leftFlat, count, HALF_SAMPLES), HALF_SAMPLES, 2);
        rightHalf.setPoints(sampleFlatBezierInto(rightSamples, rightFlat, count, HALF_SAMPLES), HALF_SAMPLES, 2);
        leftPolygon.setPoints(leftFlat, count, 2);
        rightPolygon.setPoints(rightFlat, count, 2);
        for (let i = 0; i < count; i++) {
          splitDots.setXYZ(i, leftFlat[2 * i], leftFlat[2 * i + 1]);
          splitDots.setXYZ(count + i, rightFlat[2 * i], rightFlat[2 * i + 1]);
        }
        splitDots.setCount(2 * count);
      }
      for (const part of [leftHalf, rightHalf, leftPolygon, rightPolygon, splitDots]) part.visible = st.split;
      view.invalidate();
    });
    store.watch(['points', 'hermite', 'split'], (st) => {
      arrowV0.visible = arrowV1.visible = labelV0!.visible = labelV1!.visible = st.hermite;
      hermiteHost.hidden = !st.hermite;
      const alpha = st.hermite ? s.alphaNote + (degree !== 3 ? fill(s.alphaNoteOther, { deg: degree }) : '') : '';
      setRichText(note, alpha + (st.split ? (st.hermite ? ' ' : '') + s.splitNote : ''));
      view.invalidate();
    });

    return {
      actions: {
        ...param.actions,
        // N / P, the deck's next / prev / goto / reset step the construction; K plays t.
        next: () => steps.next(),
        prev: () => steps.prev(),
        goto: (step: number) => steps.goto(step),
        reset: () => steps.reset(),
        // Present mode shows the levels as build steps (the player is rebuilt with the degree).
        steps: () => steps.actions.steps(),
        resetView: () => view.resetView(),
      },
      probe: () => {
        const st = store.state;
        const shown = Math.min(Math.floor(position + 1e-9), degree);
        return {
          degree,
          position,
          levels: levelViews.map((lv) => unflatten(lv, lv.length / 2)),
          // What the view draws: the deepest whole level and, at the end, its single point.
          revealedLevels: shown,
          finalPoint: shown === degree ? [...q] : null,
          dots: levelDots.drawn,
          q: [...q],
          v0: [...v0],
          v1: [...v1],
          left: st.split ? unflatten(leftFlat, degree + 1) : null,
          right: st.split ? unflatten(rightFlat, degree + 1) : null,
          hull: st.hull ? unflatten(hullFlat, hullCount) : null,
          samples: Array.from(samples),
        };
      },
    };
  },
});
