import {
  bezierJoint,
  bezierSegments,
  continuity,
  continuityClass,
  curvatureCombInto,
  directionsInto,
  magnitudesInto,
  segmentSampleInto,
  vec,
  type ContinuityClass,
  type ContinuityLevel,
  type ContinuityReport,
  type Spline,
} from '../../core';
import { Arrow, ArrowSet, Disc } from '../../render/marks';
import { ThickLine } from '../../render/thick-line';
import { button, setRichText } from '../../ui/controls';
import { alignedFormula } from '../../ui/formula';
import { GestureThrottle } from '../../ui/gesture-throttle';
import { HandleLayer } from '../../ui/handles';
import { fill } from '../../ui/i18n';
import { Label } from '../../ui/labels';
import { curveParameterHandle } from '../../ui/curve-points';
import { planeView } from '../../ui/figure-view';
import { snapToGrid } from '../../ui/constraints';
import { caption, viewTitle, widgetFrame } from '../../ui/layout';
import { boundCheckbox, boundParameter, boundVisible } from '../../ui/bound-controls';
import { Plot, type PlotOptions } from '../../ui/plot';
import { Table } from '../../ui/table';
import { texCell } from '../../ui/tex';
import { defineWidget } from '../types';
import { plainText } from '../../ui/announce';
import { say, spokenNumber, spokenPoint, spokenPoints } from '../../ui/spoken';
import { DEFAULT_POINTS, schema } from './schema';
import { STRINGS } from './strings';
import './style.css';

/** Dragged points snap to this grid, so their link is short; imposed ones may not lie on it (G¹ needs a root). */
const GRID = 0.001;


const LEVELS: readonly ContinuityLevel[] = ['C0', 'G1', 'C1', 'C2'];

const PER_SEGMENT = 96;
const CURVE_SAMPLES = PER_SEGMENT + 1;
const TEETH = 33;
const COMB_SCALE = 2.2;
const COMB_MAX = 2.5;
/** Plot samples per segment (both ends, so the value on each side of the joint is plotted). */
const PLOT_PER_SEGMENT = 101;
/** Tangent arrows at a third of Q′: then they are the Bezier legs P3 − P2 and P5 − P4 themselves. */
const ARROW_SCALE = 1 / 3;
const CELLS = ['v1x', 'v1y', 'v2x', 'v2y', 'a1x', 'a1y', 'a2x', 'a2y'] as const;
const ROWS = ['c0', 'g1', 'c1', 'c2'] as const;

/** The verdict at the joint in words (plain text): what the status line shows, what is announced when it changes. */
function verdictText(s: (typeof STRINGS)['en'], report: ContinuityReport): string {
  const angle = report.jumps.tangentAngle === null ? '—' : ((report.jumps.tangentAngle * 180) / Math.PI).toFixed(1);
  return plainText(fill({ C2: s.classC2, C1: s.classC1, G1: s.classG1, C0: s.classC0, none: s.classNone }[continuityClass(report)], { angle }));
}

export default defineWidget({
  schema,
  describe(st, lang) {
    const spline = bezierSegments(st.points);
    return say(STRINGS, lang, 'state', { points: spokenPoints(st.points, (i) => `P${i}`), verdict: verdictText(STRINGS[lang], continuity(spline, 1)), u: spokenNumber(st.u), q: spokenPoint(spline.point(st.u, [0, 0])) });
  },
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'continuity', STRINGS, ['controls', 'main', 'side', 'formula', 'caption']);
    const segColor = [theme.symbol.p0, theme.symbol.p1];

    // ---- The curve view ----------------------------------------------------------------------------------
    const view = planeView(ctx, areas.main, s.viewTitle, s.viewLabel, { xmin: -6.8, xmax: 6.8, ymin: -2.6, ymax: 3.4 });
    const polygons = [0, 1].map(() => new ThickLine(view, 4, { color: theme.symbol.ghost, width: 1.5, opacity: 0.7 }));
    const curves = [0, 1].map((k) => new ThickLine(view, CURVE_SAMPLES, { color: segColor[k], width: theme.curveWidth, renderOrder: 2 }));
    const curveSamples = new Float32Array(2 * CURVE_SAMPLES * 2);
    const polygonFlat = new Float32Array(8);
    const combTeeth = new ThickLine(view, 2 * TEETH + 1, { color: theme.symbol.N, width: 1, opacity: 0.75 });
    const combEdge = new ThickLine(view, 2 * TEETH + 1, { color: theme.symbol.N, width: 1.5, opacity: 0.9 });
    const comb = new Float32Array(2 * 2 * 2 * TEETH);
    const edgePairs = new Float32Array(2 * 2 * 2 * (TEETH - 1));
    // The tangents into and out of the joint: one set, two draw calls (two Arrows were four, each move).
    const jointArrows = new ArrowSet(view, 2, [theme.symbol.v0, theme.symbol.v1], theme.auxWidth + 0.5);
    jointArrows.setCount(2);
    const object = new Disc(view, theme.symbol.q, theme.handleRadius * 0.9);
    const objectVelocity = new Arrow(view, theme.symbol.q, theme.auxWidth);
    const labels = DEFAULT_POINTS.map((_, i) => new Label(view, `P_${i}`, { color: theme.text, offset: i === 4 ? [10, 16] : i === 3 ? [-22, -12] : [10, -12] }));
    const arrowLabels = [
      new Label(view, "\\tfrac13\\mathbf{Q}_1'(1)", { color: theme.symbol.v0, offset: [8, -14] }),
      new Label(view, "\\tfrac13\\mathbf{Q}_2'(0)", { color: theme.symbol.v1, offset: [8, 16] }),
    ];

    // ---- Controls ---------------------------------------------------------------------------------------
    const param = boundParameter(ctx, areas.controls, 'u', { tex: 'u', label: s.uLabel, playLabel: s.play, max: 2, duration: 4 });
    const imposeBar = scope.element(areas.controls, 'span', 'ib-ct-impose');
    imposeBar.append(s.impose);
    const levelTex: Record<ContinuityLevel, string> = { C0: '$C^0$', G1: '$G^1$', C1: '$C^1$', C2: '$C^2$' };
    for (const level of LEVELS) {
      const b = button(scope, imposeBar, levelTex[level], () => impose(level), fill(s.imposeLabel, { level }));
      b.dataset.level = level;
    }
    boundCheckbox(ctx, areas.controls, 'comb', s.comb);
    button(scope, areas.controls, s.reset, ctx.reset, s.resetLabel);

    function impose(level: ContinuityLevel): void {
      try {
        const points = bezierJoint.impose(store.state.points, level);
        ctx.notify([]);
        store.set({ points });
      } catch {
        // Only G¹ can refuse: P3 = P2 leaves no tangent direction. The shape stays as it was.
        ctx.notify([s.noDirection]);
      }
    }

    // ---- Handles: P0 … P7, then the object ------------------------------------------------------------------
    const layer = new HandleLayer(view, theme);
    for (let i = 0; i < 8; i++) {
      layer.add({
        name: `P${i}`,
        label: i === 3 ? s.jointPoint : fill(s.point, { i }),
        color: i < 4 ? segColor[0] : segColor[1],
        // P3 over P4 at a closed joint (dragging the joint keeps it closed); P4 is reached by Tab.
        layer: i === 3 ? 3 : i === 4 ? 1 : 2,
        hollow: i !== 0 && i !== 3 && i !== 4 && i !== 7,
        constrain: snapToGrid(GRID),
        get: () => store.state.points[i],
        // The joint carries its neighbours along (and P4 while the joint is closed).
        set: (p) => store.set({ points: bezierJoint.movePoint(store.state.points, i, p) }),
      });
    }
    let spline: Spline = bezierSegments(store.state.points);
    const q = [0, 0];
    const dq = [0, 0];
    const qTip = [0, 0];
    const objectHandle = { name: 'object', label: s.object, color: theme.symbol.q, layer: 0, point: q };
    layer.add(curveParameterHandle({ ...objectHandle, curve: () => spline, set: (u) => store.set({ u }), nudge: param.nudge, spoken: () => `Q(${spokenNumber(store.state.u)}) = ${spokenPoint(q)}` }));

    // ---- Plots: speed and direction over u ---------------------------------------------------------------------
    const plotHost = scope.element(areas.side, 'div', 'ib-ct-plots');
    // Speed and direction over u, the joint at u = 1 marked; both range themselves (the direction in degrees).
    const plot = (title: string, options: Pick<PlotOptions, 'label' | 'yRange' | 'digits' | 'series'>) => {
      viewTitle(plotHost, title);
      const p = new Plot(scope, plotHost, { ...options, xTex: 'u', xDomain: [0, 2], onScrub: (u) => store.set({ u }), lineWidth: theme.auxWidth + 0.5 });
      p.setMarkers([1]);
      return p;
    };
    const speedSeries = { tex: "|\\mathbf{Q}'(u)|", label: 'speed', color: theme.symbol.q };
    const directionSeries = { tex: '\\theta(u)', label: 'direction', color: theme.symbol.V };
    const speedPlot = plot(s.speedTitle, { label: s.speedLabel, yRange: { fromZero: true, minSpan: 1 }, digits: 2, series: [speedSeries] });
    const directionPlot = plot(s.directionTitle, { label: s.directionLabel, yRange: { minSpan: 90 }, digits: 1, series: [directionSeries] });
    const plotX = new Float64Array(2 * PLOT_PER_SEGMENT);
    const velocities = new Float64Array(2 * 2 * PLOT_PER_SEGMENT);
    const speeds = new Float64Array(2 * PLOT_PER_SEGMENT);
    const angles = new Float64Array(2 * PLOT_PER_SEGMENT);
    for (let k = 0; k < 2 * PLOT_PER_SEGMENT; k++) plotX[k] = Math.floor(k / PLOT_PER_SEGMENT) + (k % PLOT_PER_SEGMENT) / (PLOT_PER_SEGMENT - 1);

    // ---- Formula and table ---------------------------------------------------------------------------------
    const formula = alignedFormula(scope, areas.formula, CELLS, { label: s.formulaLabel }, [
      `\\mathbf{Q}_1'(1) &= 3(P_3 - P_2) = (${texCell('v1x')},\\ ${texCell('v1y')}), & \\mathbf{Q}_2'(0) &= 3(P_5 - P_4) = (${texCell('v2x')},\\ ${texCell('v2y')}) \\\\`,
      `\\mathbf{Q}_1''(1) &= 6(P_1 - 2P_2 + P_3) = (${texCell('a1x')},\\ ${texCell('a1y')}), & \\mathbf{Q}_2''(0) &= 6(P_4 - 2P_5 + P_6) = (${texCell('a2x')},\\ ${texCell('a2y')})`,
    ]);
    const table = new Table(scope, areas.formula, {
      caption: s.tableCaption,
      rows: ROWS.map((name) => ({ name, header: { c0: s.rowC0, g1: s.rowG1, c1: s.rowC1, c2: s.rowC2 }[name] })),
      columns: [{ name: 'jump', header: s.colJump }, { name: 'holds', header: s.colHolds }],
    });
    // The verdict is text on the page; a change of class is said through the widget's one live region
    // (ctx.announce, below), not every change of the angle in it.
    const status = scope.element(areas.formula, 'p', 'ib-ct-status');
    let saidClass: ContinuityClass | null = null;
    caption(areas.caption, s.caption);

    // ---- Linking: each part declares the fields it reads ------------------------------------------------------
    let report: ContinuityReport = continuity(spline, 1);
    let klass: ContinuityClass = continuityClass(report);
    const tip = [0, 0];
    const derivatives = new Float64Array(8);
    store.watch(['points'], (st) => {
      const pts = st.points;
      spline = bezierSegments(pts);
      for (let k = 0; k < 2; k++) {
        // Each segment on its own (the joint may be open), with its velocity, both ends included: the plotted
        // speed and direction jump where the joint does.
        segmentSampleInto(curveSamples, spline, k, CURVE_SAMPLES, 0, k * CURVE_SAMPLES);
        curves[k].setPoints(curveSamples.subarray(2 * k * CURVE_SAMPLES), CURVE_SAMPLES, 2);
        for (let m = 0; m < 4; m++) polygonFlat.set(pts[4 * k + m], 2 * m);
        polygons[k].setPoints(polygonFlat, 4, 2);
        segmentSampleInto(velocities, spline, k, PLOT_PER_SEGMENT, 1, k * PLOT_PER_SEGMENT);
      }
      // The direction unwrapped along both (the second segment starts as close as it can to where the first ended).
      magnitudesInto(speeds, velocities, 2 * PLOT_PER_SEGMENT);
      directionsInto(angles, velocities, 2 * PLOT_PER_SEGMENT);
      // The comb: teeth and the line through their tips, per segment (not joined across the joint).
      curvatureCombInto(comb, spline, TEETH, COMB_SCALE, COMB_MAX);
      combTeeth.setSegments(comb, 2 * TEETH, 2);
      combEdge.setSegments(edgePairs, bezierJoint.combEdgeInto(edgePairs, comb, TEETH, 2), 2);
      // Tangents from both sides of the joint, at a third: P3 → P3 + (P3 − P2) and P4 → P5.
      vec.lerp(tip, pts[2], pts[3], 2);
      jointArrows.set(0, pts[3], tip);
      arrowLabels[0].setPosition(tip);
      jointArrows.set(1, pts[4], pts[5]);
      arrowLabels[1].setPosition(pts[5]);
      for (let i = 0; i < 8; i++) labels[i].setPosition(pts[i]);
      labels[4].visible = !bezierJoint.closed(pts[3], pts[4]);
      report = continuity(spline, 1);
      klass = continuityClass(report);
      bezierJoint.derivativesInto(derivatives, pts);
      view.invalidate();
    });
    boundVisible(ctx, view, 'comb', [combTeeth, combEdge]);
    const speedAtU = [0];
    const angleAtU = [0];
    // The plots, the derivative formulas, the table and the verdict are DOM: under a drag they follow every
    // third move and its end (the curve view follows every move).
    const panels = new GestureThrottle(() => {
      const u = store.state.u;
      speedPlot.setSeriesData(0, plotX, speeds);
      directionPlot.setSeriesData(0, plotX, angles);
      for (let c = 0; c < CELLS.length; c++) formula.set(CELLS[c], derivatives[c]);
      const { jumps } = report;
      const holds = { c0: report.c0, g1: report.g1, c1: report.c1, c2: report.c2 };
      const angle = jumps.tangentAngle === null ? '—' : ((jumps.tangentAngle * 180) / Math.PI).toFixed(1);
      table.set('c0', 'jump', jumps.position.toFixed(2));
      table.set('g1', 'jump', jumps.tangentAngle === null ? '—' : `${angle}°`);
      table.set('c1', 'jump', jumps.velocity.toFixed(2));
      table.set('c2', 'jump', jumps.acceleration.toFixed(2));
      for (const r of ROWS) {
        table.set(r, 'holds', holds[r] ? s.yes : s.no);
        table.setRowDimmed(r, !holds[r]);
      }
      setRichText(status, { C2: s.classC2, C1: s.classC1, G1: s.classG1, C0: fill(s.classC0, { angle }), none: s.classNone }[klass]);
      status.dataset.class = klass;
      if (saidClass !== null && saidClass !== klass) ctx.announce(verdictText(s, report));
      saidClass = klass;
      speedPlot.setCursor(u, speedAtU);
      // The direction at u on the plotted (unwrapped) branch.
      const k = Math.min(Math.floor(u), 1);
      angleAtU[0] = angles[k * PLOT_PER_SEGMENT + Math.round((u - k) * (PLOT_PER_SEGMENT - 1))];
      directionPlot.setCursor(u, angleAtU);
    });
    store.watch(['points', 'u'], (st) => {
      spline.point(st.u, q);
      spline.derivative(st.u, 1, dq);
      object.setPosition(q);
      objectVelocity.set(q, vec.scaleAndAdd(qTip, q, dq, ARROW_SCALE));
      speedAtU[0] = vec.length(dq);
      panels.request();
      view.invalidate();
    });

    return {
      actions: { ...param.actions, resetView: () => view.resetView() },
      probe: () => ({
        class: klass,
        report: { c0: report.c0, g1: report.g1, c1: report.c1, c2: report.c2, jumps: { ...report.jumps } },
        curves: Array.from(curveSamples),
        comb: Array.from(comb),
        speeds: Array.from(speeds),
        angles: Array.from(angles),
        object: [...q],
        velocity: [...dq],
      }),
    };
  },
});
