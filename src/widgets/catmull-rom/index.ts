import {
  CATMULL_ROM,
  HERMITE,
  catmullRom,
  catmullRomSegmentCount,
  catmullRomSequence,
  samplePowerCubicInto,
  sequencePointIndex,
  vec,
  selfIntersections,
  type CatmullRomEnds,
  type ReadonlyVec,
  type SelfIntersection,
  type Spline,
} from '../../core';
import { ControlPolygon } from '../../render/polygon';
import { Arrow, Disc } from '../../render/marks';
import { ThickLine } from '../../render/thick-line';
import { boundCheckbox, boundChoice, boundParameter, boundPointList } from '../../ui/bound-controls';
import { button, setRichText } from '../../ui/controls';
import { Formula, alignedFormula } from '../../ui/formula';
import { HandleLayer } from '../../ui/handles';
import { fill } from '../../ui/i18n';
import { Label } from '../../ui/labels';
import { caption, widgetFrame } from '../../ui/layout';
import { curveParameterHandle } from '../../ui/curve-points';
import { planeView } from '../../ui/figure-view';
import { texCell, texCellMatrix, texMatrix } from '../../ui/tex';
import type { StateOf } from '../schema';
import { defineWidget } from '../types';
import { say, spokenNumber, spokenPoint, spokenPoints } from '../../ui/spoken';
import { ALPHA, ENDS, MAX_POINTS, PARAMS, PRESET_POINTS, schema, type Param } from './schema';
import { STRINGS } from './strings';
import './style.css';

type CatmullState = StateOf<typeof schema>;

const SAMPLES_PER_SEGMENT = 48;
const MAX_SAMPLES = MAX_POINTS * SAMPLES_PER_SEGMENT + 1;
const MAX_CROSSINGS = 6;
const UNIFORM_CELLS = ['i', 't3', 't2', 't1', 'g00', 'g01', 'g10', 'g11', 'g20', 'g21', 'g30', 'g31', 'qx', 'qy'] as const;
const HERMITE_CELLS = ['hi', 'ht3', 'ht2', 'ht1', 'h00', 'h01', 'h10', 'h11', 'h20', 'h21', 'h30', 'h31', 'hqx', 'hqy'] as const;
const RULE_CELLS = ['ti', 'tx', 'ty'] as const;
const CURVE_TANGENT_CELLS = ['qdx', 'qdy'] as const;

/** The spline of a state (the one place the options are read). */
function splineOf(st: Pick<CatmullState, 'points' | 'closed' | 'ends'>, param: Param): Spline {
  return catmullRom(st.points, { alpha: ALPHA[param], closed: st.closed, ends: st.ends as CatmullRomEnds });
}

const segmentCountOf = (st: Pick<CatmullState, 'points' | 'closed' | 'ends'>) => catmullRomSegmentCount(st.points.length, st.closed, st.ends as CatmullRomEnds);

/** Formula cells set as vectors (constants: no array per move). */
const CELLS_TX_TY = ['tx', 'ty'] as const;
const CELLS_QDX_QDY = ['qdx', 'qdy'] as const;
/** Q(u)'s two cells (12 and 13 of each formula's cells): not sliced again on every move. */
const UNIFORM_Q_CELLS = UNIFORM_CELLS.slice(12, 14);
const HERMITE_Q_CELLS = HERMITE_CELLS.slice(12, 14);

export default defineWidget({
  schema,
  describe(st, lang) {
    const param = st.param as Param;
    const spline = splineOf(st, param);
    const u = Math.min(st.u, spline.segmentCount);
    const name = STRINGS[lang][param === 'uniform' ? 'nameUniform' : param === 'centripetal' ? 'nameCentripetal' : 'nameChordal'];
    return say(STRINGS, lang, st.closed ? 'stateClosed' : 'state', { param: name, n: st.points.length, points: spokenPoints(st.points, (i) => `P${i}`), u: spokenNumber(u), q: spokenPoint(spline.point(u, [0, 0])) });
  },
  /** Keep u and the focused point inside what the current points allow. */
  normalize(st) {
    const u = Math.min(Math.max(st.u, 0), segmentCountOf(st));
    const focus = Math.min(st.focus, st.points.length - 1);
    return u === st.u && focus === st.focus ? st : { ...st, u, focus };
  },
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'catmull-rom', STRINGS, ['controls', 'main', 'formula', 'caption']);
    const paramName: Record<Param, string> = { uniform: s.nameUniform, centripetal: s.nameCentripetal, chordal: s.nameChordal };
    const paramColor: Record<Param, string> = { uniform: theme.symbol.v1, centripetal: theme.symbol.N, chordal: theme.symbol.a };
    const swatch = (color: string) => `$\\textcolor{${color}}{\\rule{0.9em}{0.3em}}$`;

    // ---- The spline view -------------------------------------------------------------------------
    const view = planeView(ctx, areas.main, s.viewTitle, s.viewLabel, { xmin: -8, xmax: 8, ymin: -3.4, ymax: 3.4 });
    const polygon = new ControlPolygon(view, MAX_POINTS, { color: theme.symbol.ghost, width: 1.5, opacity: 0.45 });
    const segmentGlow = new ThickLine(view, SAMPLES_PER_SEGMENT + 1, { color: theme.symbol.q, width: theme.curveWidth * 3, opacity: 0.22, renderOrder: 1 });
    const curve = new ThickLine(view, MAX_SAMPLES, { color: theme.curve, width: theme.curveWidth, renderOrder: 3 });
    const others = PARAMS.map((p) => new ThickLine(view, MAX_SAMPLES, { color: paramColor[p], width: theme.auxWidth, renderOrder: 2 }));
    const samples = new Float32Array(MAX_SAMPLES * 2);
    const otherSamples = new Float32Array(MAX_SAMPLES * 2);
    const glowSamples = new Float32Array((SAMPLES_PER_SEGMENT + 1) * 2);
    // The tangent construction: the chord Pᵢ₋₁ → Pᵢ₊₁, its half placed at Pᵢ, and (α > 0) the curve's own tangent.
    const chordArrow = new Arrow(view, theme.symbol.v0, theme.auxWidth - 0.5, 10);
    const ruleArrow = new Arrow(view, theme.symbol.v0, theme.auxWidth + 0.5);
    const curveTangentArrow = new Arrow(view, theme.symbol.v1, theme.auxWidth);
    const chordLabel = new Label(view, '\\mathbf{p}_{i+1} - \\mathbf{p}_{i-1}', { color: theme.symbol.v0, offset: [8, -14] });
    const ruleLabel = new Label(view, "\\mathbf{p}'_i", { color: theme.symbol.v0, offset: [10, -12] });
    const virtualDiscs = [0, 1].map(() => new Disc(view, theme.symbol.ghost, theme.handleRadius * 0.75, { hollow: true }));
    const virtualLegs = [0, 1].map(() => new ThickLine(view, 2, { color: theme.symbol.ghost, width: 1.5, opacity: 0.7 }));
    // The virtual end points (reflect): P₋₁, and Pₙ whose label is made once per n (n changes rarely).
    const virtualLabel = (tex: string) => new Label(view, tex, { color: theme.muted, offset: [10, 14] });
    const firstVirtualLabel = virtualLabel('P_{-1}');
    const lastVirtualLabels = new Map<number, Label>();
    const crossingDiscs = Array.from({ length: MAX_CROSSINGS }, () => new Disc(view, theme.cursor, theme.handleRadius * 1.5, { hollow: true }));
    const qLabel = new Label(view, '\\mathbf{Q}(t)', { color: theme.symbol.q, offset: [12, 16] });

    // ---- Controls ----------------------------------------------------------------------------------
    boundChoice(ctx, areas.controls, 'param', { legend: s.paramLegend, values: PARAMS, labels: s });
    const endsLabel: Record<CatmullRomEnds, string> = { none: s.endsNone, duplicate: s.endsDuplicate, reflect: s.endsReflect };
    const endsChoice = boundChoice(ctx, areas.controls, 'ends', { legend: s.endsLegend, values: ENDS, labels: endsLabel });
    boundCheckbox(ctx, areas.controls, 'closed', s.closed);
    boundCheckbox(ctx, areas.controls, 'compare', s.compare);
    const param = boundParameter(ctx, areas.controls, 'u', {
      tex: 'u',
      label: s.uLabel,
      playLabel: s.play,
      max: segmentCountOf(store.state),
      keyStep: 0.1,
      deckStep: 0.5,
      nudgeSteps: { normal: 0.05, coarse: 0.25, fine: 0.005 },
      duration: 1.5 * segmentCountOf(store.state), // 1.5 s per segment
    });
    button(scope, areas.controls, s.preset, () => store.set({ points: PRESET_POINTS.map((p) => [...p]), param: 'uniform', ends: 'none', closed: false, compare: true, u: 1.5, focus: 1 }), s.presetLabel);
    button(scope, areas.controls, s.reset, ctx.reset, s.resetLabel);

    // ---- Handles: the points (a list), then Q(t) ------------------------------------------------------
    const layer = new HandleLayer(view, theme);
    const list = boundPointList(ctx, view, 'points', {
      counts: schema.points,
      layer,
      label: (i) => fill(s.point, { i }),
      insert: 'nearest',
      tex: (i) => `P_{${i}}`,
      labelColor: theme.text,
      closed: () => store.state.closed,
      focusField: 'focus',
      buttonHost: areas.controls,
    });
    let spline: Spline = splineOf(store.state, store.state.param as Param);
    const q = [0, 0];
    const qSpec = curveParameterHandle({ label: s.q, color: theme.symbol.q, layer: 0, point: q, curve: () => spline, set: (u) => store.set({ u }), nudge: param.nudge, spoken: () => `Q(u = ${spokenNumber(store.state.u)}) = ${spokenPoint(q)}` });
    let qHandle = layer.add(qSpec);
    /** Q(t) stays last in the Tab order (the list has given new points their handles already). */
    function syncHandles(): void {
      const last = list.handle(list.count - 1);
      if (last && qHandle.proxy.compareDocumentPosition(last.proxy) & Node.DOCUMENT_POSITION_FOLLOWING) {
        layer.remove(qHandle);
        qHandle = layer.add(qSpec);
      }
    }

    // ---- Formulas: the segment under Q(t), and the tangent at the chosen point ------------------------------
    const status = scope.element(areas.formula, 'p', 'ib-cr-status');
    const gCells = (prefix: string) => texCellMatrix(prefix, 4, 2);
    const uniformFormula = alignedFormula(scope, areas.formula, UNIFORM_CELLS, { label: s.formulaUniformLabel }, [
      `\\mathbf{Q}(t) &= \\tfrac12 \\begin{bmatrix} t^3 & t^2 & t & 1 \\end{bmatrix} \\cdot M_{CR} \\cdot \\begin{bmatrix} \\mathbf{p}_{i-1} & \\mathbf{p}_i & \\mathbf{p}_{i+1} & \\mathbf{p}_{i+2} \\end{bmatrix}^T, \\quad i = ${texCell('i', 0, 0)} \\\\[2pt]`,
      `&= \\tfrac12 \\begin{bmatrix} ${texCell('t3')} & ${texCell('t2')} & ${texCell('t1')} & 1 \\end{bmatrix} \\cdot ${texMatrix(CR_PRINTED)} \\cdot ${gCells('g')} = \\begin{bmatrix} ${texCell('qx')} & ${texCell('qy')} \\end{bmatrix}`,
    ]);
    const hermiteFormula = alignedFormula(scope, areas.formula, HERMITE_CELLS, { label: s.formulaHermiteLabel }, [
      `\\mathbf{Q}(t) &= \\begin{bmatrix} t^3 & t^2 & t & 1 \\end{bmatrix} \\cdot M_H \\cdot \\begin{bmatrix} \\mathbf{p}_i & \\mathbf{p}_{i+1} & \\mathbf{m}_i & \\mathbf{m}_{i+1} \\end{bmatrix}^T, \\quad i = ${texCell('hi', 0, 0)} \\\\[2pt]`,
      `&= \\begin{bmatrix} ${texCell('ht3')} & ${texCell('ht2')} & ${texCell('ht1')} & 1 \\end{bmatrix} \\cdot ${texMatrix(HERMITE)} \\cdot ${gCells('h')} = \\begin{bmatrix} ${texCell('hqx')} & ${texCell('hqy')} \\end{bmatrix}`,
    ]);
    const note = scope.element(areas.formula, 'p', 'ib-cr-note');
    const tangentFormula = new Formula(
      scope,
      areas.formula,
      `\\textcolor{${theme.symbol.v0}}{\\mathbf{p}'_i} = \\tfrac12\\,(\\mathbf{p}_{i+1} - \\mathbf{p}_{i-1}) = (${texCell('tx')},\\ ${texCell('ty')}), \\quad i = ${texCell('ti', 0, 0)}`,
      RULE_CELLS,
      { label: s.tangentLabel, display: false },
    );
    const curveTangentFormula = new Formula(
      scope,
      areas.formula,
      `\\textcolor{${theme.symbol.v1}}{\\mathbf{Q}'(u_i)} = (${texCell('qdx')},\\ ${texCell('qdy')})`,
      CURVE_TANGENT_CELLS,
      { label: s.curveTangentLabel, display: false },
    );
    const tangentStatus = scope.element(areas.formula, 'p', 'ib-cr-status');
    const { warning } = caption(areas.caption, s.caption);

    // ---- Linking: each part declares the fields it reads ------------------------------------------------
    const dq = [0, 0];
    const tip = [0, 0];
    const chordTip = [0, 0];
    const tangentTip = [0, 0];
    const coefficients: number[][] = [[0, 0], [0, 0], [0, 0], [0, 0]];
    const rows: ReadonlyVec[] = [q, q, q, q];
    const endTangent = [0, 0];
    let crossings: SelfIntersection[] = [];
    const otherCrossings: Partial<Record<Param, number>> = {};
    let tangent: number[] | null = null;
    let curveTangent: number[] | null = null;
    let segment = 0;
    let glowFor = -1;
    let sampleCount = 0;
    let sequence: readonly ReadonlyVec[] = [];
    let offset = 0;
    const GEOMETRY = ['points', 'closed', 'ends'] as const;
    const SHAPE = [...GEOMETRY, 'param'] as const;

    store.watch(GEOMETRY, (st) => {
      const n = st.points.length;
      const segs = segmentCountOf(st);
      ({ sequence, offset } = catmullRomSequence(st.points, { closed: st.closed, ends: st.ends as CatmullRomEnds }));
      polygon.set(st.points, st.closed);
      // 'duplicate' puts the virtual end points on P₀ and Pₙ₋₁ themselves: nothing to draw (the segment sentence names them).
      const virtual = !st.closed && st.ends === 'reflect';
      if (virtual && !lastVirtualLabels.has(n)) lastVirtualLabels.set(n, virtualLabel(`P_{${n}}`));
      for (const [count, label] of lastVirtualLabels) label.visible = virtual && count === n;
      firstVirtualLabel.visible = virtual;
      for (let k = 0; k < 2; k++) {
        virtualDiscs[k].visible = virtual;
        virtualLegs[k].visible = virtual;
        if (!virtual) continue;
        const at = k === 0 ? sequence[0] : sequence[sequence.length - 1];
        virtualDiscs[k].setPosition(at);
        virtualLegs[k].setSegment(k === 0 ? st.points[0] : st.points[n - 1], at);
        (k === 0 ? firstVirtualLabel : lastVirtualLabels.get(n)!).setPosition(at);
      }
      syncHandles();
      param.setRange(0, segs, 1.5 * segs);
      (endsChoice.element as HTMLFieldSetElement).disabled = st.closed;
    });
    store.watch(SHAPE, (st) => {
      spline = splineOf(st, st.param as Param);
      sampleCount = segmentCountOf(st) * SAMPLES_PER_SEGMENT + 1;
      spline.sampleInto(samples, sampleCount);
      curve.setPoints(samples, sampleCount, 2);
      crossings = selfIntersections(spline);
      for (let k = 0; k < MAX_CROSSINGS; k++) {
        crossingDiscs[k].visible = k < crossings.length;
        if (k < crossings.length) crossingDiscs[k].setPosition(crossings[k].point);
      }
      setRichText(warning, crossings.length ? fill(s.loops, { list: [...new Set(crossings.map((c) => c.segment + 1))].join(', ') }) : '');
      glowFor = -1;
    });
    store.watch([...SHAPE, 'compare'], (st) => {
      const current = st.param as Param;
      const notes: string[] = [];
      for (const p of PARAMS) delete otherCrossings[p];
      PARAMS.forEach((p, k) => {
        const shown = st.compare && p !== current;
        others[k].visible = shown;
        if (!shown) return;
        const other = splineOf(st, p);
        other.sampleInto(otherSamples, sampleCount);
        others[k].setPoints(otherSamples, sampleCount, 2);
        otherCrossings[p] = selfIntersections(other).length;
        notes.push(`${swatch(paramColor[p])} ${fill(otherCrossings[p] ? s.compareLoops : s.compareClean, { name: paramName[p] })}`);
      });
      // α > 0: say why the formula is in Hermite form; with the comparison, which curves loop.
      const parts: string[] = [];
      if (current !== 'uniform') parts.push(fill(s.nonUniformNote, { alpha: current === 'centripetal' ? '\\tfrac12' : '1' }));
      if (st.compare) parts.push(fill(s.compareLegend, { others: notes.join('; ') }));
      setRichText(note, parts.join(' '));
    });
    store.watch([...SHAPE, 'u'], (st) => {
      // The segment under Q(t): its four blended points, in the matrix (uniform) or Hermite (α > 0) form.
      const n = st.points.length;
      const segs = segmentCountOf(st);
      segment = Math.min(Math.floor(st.u), segs - 1);
      const t = st.u - segment;
      spline.point(st.u, q);
      qLabel.setPosition(q);
      // From the segment's own power form, so the last sample is its end (a closed loop wraps u there).
      const [a, b, c] = spline.segmentCoefficients(segment, coefficients);
      if (segment !== glowFor) {
        glowFor = segment;
        segmentGlow.setPoints(samplePowerCubicInto(glowSamples, coefficients, SAMPLES_PER_SEGMENT + 1), SAMPLES_PER_SEGMENT + 1, 2);
        const name = (k: number) => pointName(k, offset, n, st.closed, st.ends as CatmullRomEnds, s);
        const blend = [0, 1, 2, 3].map((k) => name(segment + k)).join(', ');
        const [from, to] = [1, 2].map((k) => sequencePointIndex(segment + k, offset, n, st.closed));
        setRichText(status, fill(s.segment, { s: segment + 1, n: segs, from, to, blend }));
      }
      const uniform = st.param === 'uniform';
      const formula = (uniform ? uniformFormula : hermiteFormula) as Formula;
      const cells: readonly string[] = uniform ? UNIFORM_CELLS : HERMITE_CELLS;
      uniformFormula.element.hidden = !uniform;
      hermiteFormula.element.hidden = uniform;
      formula.setText(cells[0], String(sequencePointIndex(segment + 1, offset, n, st.closed)));
      formula.set(cells[1], t ** 3, 3);
      formula.set(cells[2], t ** 2, 3);
      formula.set(cells[3], t, 3);
      // Uniform: the four blended points; α > 0: pᵢ, pᵢ₊₁, mᵢ = Q′(0) = c and mᵢ₊₁ = Q′(1) = 3a + 2b + c.
      for (let j = 0; j < 2; j++) endTangent[j] = 3 * a[j] + 2 * b[j] + c[j];
      if (uniform) for (let r = 0; r < 4; r++) rows[r] = sequence[segment + r];
      else {
        rows[0] = sequence[segment + 1];
        rows[1] = sequence[segment + 2];
        rows[2] = c;
        rows[3] = endTangent;
      }
      for (let r = 0; r < 4; r++) for (let j = 0; j < 2; j++) formula.set(cells[4 + 2 * r + j], rows[r][j]);
      formula.setVector(uniform ? UNIFORM_Q_CELLS : HERMITE_Q_CELLS, q);
      view.invalidate();
    });
    store.watch([...SHAPE, 'focus'], (st) => {
      // The tangent construction at the chosen point Pᵢ: Pᵢ₋₁ → Pᵢ₊₁, and its half at Pᵢ.
      const n = st.points.length;
      const uniform = st.param === 'uniform';
      const f = st.focus;
      const k = f + offset;
      const has = k >= 1 && k + 1 < sequence.length;
      chordArrow.visible = has;
      ruleArrow.visible = has;
      chordLabel.visible = has;
      ruleLabel.visible = has;
      curveTangentArrow.visible = has && !uniform;
      tangentFormula.element.hidden = !has;
      curveTangentFormula.element.hidden = !has || uniform;
      tangent = null;
      curveTangent = null;
      if (has) {
        const before = sequence[k - 1], after = sequence[k + 1], at = st.points[f];
        tangent = vec.scale([0, 0], vec.sub([0, 0], after, before), 0.5);
        chordArrow.set(before, after);
        chordLabel.setPosition(vec.lerp(chordTip, before, after, 0.5));
        ruleArrow.set(at, vec.add(tip, at, tangent));
        ruleLabel.setPosition(tip);
        // Pᵢ sits at u = k − 1 (the start of the segment it begins; the end of the last one).
        spline.derivative(k - 1, 1, dq);
        curveTangent = [dq[0], dq[1]];
        curveTangentArrow.set(at, vec.add(tangentTip, at, dq));
        tangentFormula.setText('ti', String(f));
        tangentFormula.setVector(CELLS_TX_TY, tangent);
        curveTangentFormula.setVector(CELLS_QDX_QDY, dq);
      }
      const ruleNote = uniform ? '' : fill(s.tangentNote, { ruleSwatch: swatch(theme.symbol.v0), curveSwatch: swatch(theme.symbol.v1), param: paramName[st.param as Param] });
      setRichText(tangentStatus, !has ? (f === 0 ? s.noTangentStart : fill(s.noTangentEnd, { i: f, j: n - 2 })) : ruleNote);
      view.invalidate();
    });

    return {
      actions: { ...param.actions, resetView: () => view.resetView() },
      probe: () => ({
        sampleCount,
        samples: Array.from(samples.subarray(0, 2 * sampleCount)),
        segmentCount: spline.segmentCount,
        segment,
        q: [...q],
        tangent,
        curveTangent,
        crossings: crossings.map((c) => ({ segment: c.segment, point: [...c.point] })),
        otherCrossings: { ...otherCrossings },
        handles: list.count,
      }),
    };
  },
});

/** The slide's matrix without its ½ (the formula prints the ½ in front, as the slide does). */
const CR_PRINTED = CATMULL_ROM.map((row) => row.map((x) => 2 * x));
/** TeX-bearing name of sequence entry k for the segment caption: P₃, or the virtual P₋₁ = 2P₀ − P₁. */
function pointName(k: number, offset: number, n: number, closed: boolean, ends: CatmullRomEnds, s: (typeof STRINGS)['en']): string {
  const j = sequencePointIndex(k, offset, n, closed);
  if (j >= 0 && j < n) return fill(s.wrapped, { k: j });
  const first = j < 0;
  return fill(ends === 'reflect' ? s.virtualReflect : s.virtualDuplicate, { k: j, a: first ? 0 : n - 1, b: first ? 1 : n - 2 });
}
