import {
  ARM_DEFAULTS,
  ARM_STEP_COUNT,
  applyToPointInto,
  armConstruction,
  armFactorInto,
  armPoseInto,
  identity,
  type ArmParams,
  type Matrix,
} from '../../core';
import { Grid2D } from '../../render/grid';
import { Disc } from '../../render/marks';
import { Piece2D } from '../../render/piece2d';
import type { Scope } from '../../render/scope';
import { ThickLine } from '../../render/thick-line';
import { View } from '../../render/view';
import { clampToRect } from '../../ui/constraints';
import { appendRichText, button, checkbox } from '../../ui/controls';
import { Formula } from '../../ui/formula';
import { HandleLayer, type KeyStep } from '../../ui/handles';
import { pick } from '../../ui/i18n';
import { Label } from '../../ui/labels';
import { caption, viewHost, widgetLayout } from '../../ui/layout';
import { Slider } from '../../ui/slider';
import { StepPlayer, stepNote } from '../../ui/step-player';
import { Store } from '../../ui/store';
import { texCell } from '../../ui/tex';
import { bool, int, num, vec2, type StateOf } from '../schema';
import { defineWidget } from '../types';
import { STRINGS } from './strings';
import './style.css';

/**
 * The articulated arm of the slides, built in seven steps (src/core/arm.ts does the math). State: the step,
 * the parameters S, α, β (degrees here, radians in the core) and the structural constants a, b, c, which
 * are edited on the untransformed pieces (step 1) in "edit structure" mode.
 */
const D = ARM_DEFAULTS;
const deg = (r: number) => Math.round(((r * 180) / Math.PI) * 1e6) / 1e6;
const schema = {
  step: int(0, 0, ARM_STEP_COUNT - 1),
  S: vec2(D.S[0], D.S[1], { min: -20, max: 20 }),
  alpha: num(deg(D.alpha), { min: -180, max: 180, digits: 2 }),
  beta: num(deg(D.beta), { min: -180, max: 180, digits: 2 }),
  a: vec2(D.a[0], D.a[1], { min: -20, max: 20 }),
  b: vec2(D.b[0], D.b[1], { min: -20, max: 20 }),
  c: vec2(D.c[0], D.c[1], { min: -20, max: 20 }),
  edit: bool(false),
};

type ArmState = StateOf<typeof schema>;

/** The step list (ids, TeX labels, which pieces move): independent of the parameters. */
const STEPS = armConstruction(D);
const ARC_POINTS = 33;
const RAD = Math.PI / 180;
const ANGLE_STEPS: Readonly<Record<KeyStep, number>> = { normal: 1, coarse: 10, fine: 0.1 };

/** Angle difference wrapped to (−180°, 180°]. */
function wrapDeg(d: number): number {
  const w = ((((d + 180) % 360) + 360) % 360) - 180;
  return w === -180 ? 180 : w;
}

export default defineWidget({
  id: 'arm',
  schema,
  mount(host, ctx) {
    const { theme, scope } = ctx;
    const s = pick(ctx.lang, STRINGS);
    const initial = ctx.initial.edit && ctx.initial.step !== 0 ? { ...ctx.initial, edit: false } : ctx.initial;
    const store = new Store<ArmState>(initial);
    const areas = widgetLayout(scope, host, 'arm', ['controls', 'main', 'formula', 'caption']);

    // ---- The arm view --------------------------------------------------------------------------
    const view = new View(scope, ctx.stage, viewHost(areas.main, s.viewTitle), {
      kind: '2d',
      label: s.viewLabel,
      bounds: { xmin: -5, xmax: 6.5, ymin: -4, ymax: 4.2 },
      panZoom: true,
      wheelZoom: ctx.embed,
      background: theme.background,
    });
    new Grid2D(view, theme);
    // The pose before the step: an outline only (a drag redraws every object of the view).
    const ghostStyle = { fill: null, stroke: theme.symbol.ghost, width: 1.5, renderOrder: 0 };
    const ghostB = new Piece2D(view, D.upperArm, ghostStyle);
    const ghostA = new Piece2D(view, D.forearm, ghostStyle);
    const pieceB = new Piece2D(view, D.upperArm, { fill: theme.symbol.upperArm, stroke: theme.symbol.upperArm, width: theme.auxWidth, opacity: 0.5, renderOrder: 1 });
    const pieceA = new Piece2D(view, D.forearm, { fill: theme.symbol.forearm, stroke: theme.symbol.forearm, width: theme.auxWidth, opacity: 0.6, renderOrder: 3 });
    const alphaArc = new ThickLine(view, ARC_POINTS, { color: theme.symbol.alpha, width: theme.auxWidth, renderOrder: 6 });
    const betaArc = new ThickLine(view, ARC_POINTS, { color: theme.symbol.beta, width: theme.auxWidth, renderOrder: 6 });
    const alphaRef = new ThickLine(view, 2, { color: theme.symbol.ghost, width: 1.5, renderOrder: 5 });
    const betaRef = new ThickLine(view, 2, { color: theme.symbol.ghost, width: 1.5, renderOrder: 5 });
    const dotRadius = theme.handleRadius * 0.7;
    const dots = { a: new Disc(view, theme.symbol.a, dotRadius), b: new Disc(view, theme.symbol.b, dotRadius), c: new Disc(view, theme.symbol.c, dotRadius) };
    const labels = {
      A: new Label(view, 'A', { color: theme.text, offset: [-6, 0] }),
      B: new Label(view, 'B', { color: theme.text, offset: [-6, 0] }),
      a: new Label(view, 'a', { color: theme.symbol.a, offset: [-14, 16], className: 'ib-label-end' }),
      b: new Label(view, 'b', { color: theme.symbol.b, offset: [-14, -16], className: 'ib-label-end' }),
      c: new Label(view, 'c', { color: theme.symbol.c, offset: [10, -16] }),
      S: new Label(view, 'S', { color: theme.symbol.S, offset: [-14, 18], className: 'ib-label-end' }),
      alpha: new Label(view, '\\alpha', { color: theme.symbol.alpha, offset: [8, -12] }),
      beta: new Label(view, '\\beta', { color: theme.symbol.beta, offset: [8, 12] }),
    };

    // ---- The pose, from the displayed step position --------------------------------------------
    const A = identity(3);
    const B = identity(3);
    const prevA = identity(3);
    const prevB = identity(3);
    const F = identity(3);
    const params = { a: [0, 0], b: [0, 0], c: [0, 0], S: [0, 0], alpha: 0, beta: 0 };
    const aW = [0, 0];
    const bW = [0, 0];
    const cW = [0, 0];
    const alphaTip = [0, 0];
    const betaTip = [0, 0];
    const modelPt = [0, 0];
    const worldPt = [0, 0];
    const arcBuf = new Float32Array(ARC_POINTS * 2);
    const refEnd = [0, 0];
    let position = store.state.step;
    let shown = -1; // the step the formula is typeset for
    let ready = false;

    function readParams(st: ArmState): ArmParams {
      params.a = st.a;
      params.b = st.b;
      params.c = st.c;
      params.S = st.S;
      params.alpha = st.alpha * RAD;
      params.beta = st.beta * RAD;
      return params;
    }

    /** World position of a model point under M, into out. */
    function place(out: number[], M: Matrix, x: number, y: number): number[] {
      modelPt[0] = x;
      modelPt[1] = y;
      return applyToPointInto(out, M, modelPt);
    }

    function drawArc(line: ThickLine, center: readonly number[], radius: number, from: number, to: number): void {
      for (let i = 0; i < ARC_POINTS; i++) {
        const t = from + ((to - from) * i) / (ARC_POINTS - 1);
        arcBuf[2 * i] = center[0] + radius * Math.cos(t);
        arcBuf[2 * i + 1] = center[1] + radius * Math.sin(t);
      }
      line.setPoints(arcBuf, ARC_POINTS, 2);
    }

    /** The forearm handle sits on A, from a towards A's far end; the upper-arm handle on B, from b towards c. */
    function forearmReach(st: ArmState): number {
      const far = Math.abs(D.forearm.xmax - st.a[0]) >= Math.abs(D.forearm.xmin - st.a[0]) ? D.forearm.xmax : D.forearm.xmin;
      return 0.65 * (far - st.a[0]);
    }

    function draw(st: ArmState): void {
      const p = readParams(st);
      const pos = st.edit ? 0 : position;
      armPoseInto(A, B, p, pos);
      pieceA.setTransform(A);
      pieceB.setTransform(B);
      pieceA.setOpacity(st.edit ? 0.35 : 0.6);
      // The ghost is the pose before the step being shown, for the pieces that step moves.
      const k = Math.ceil(pos - 1e-9);
      const moving = k >= 1 ? STEPS[k].moves : 'none';
      armPoseInto(prevA, prevB, p, Math.max(k - 1, 0));
      ghostA.visible = moving !== 'none';
      ghostB.visible = moving === 'both';
      ghostA.setTransform(prevA);
      ghostB.setTransform(prevB);

      applyToPointInto(aW, A, st.a);
      applyToPointInto(bW, B, st.b);
      applyToPointInto(cW, B, st.c);
      dots.a.setPosition(aW);
      dots.b.setPosition(bW);
      dots.c.setPosition(cW);
      dots.a.visible = dots.b.visible = dots.c.visible = !st.edit;
      labels.a.setPosition(aW);
      labels.b.setPosition(bW);
      labels.c.setPosition(cW);
      labels.S.setPosition(st.S);
      const midA = (D.forearm.ymin + D.forearm.ymax) / 2;
      const midB = (D.upperArm.ymin + D.upperArm.ymax) / 2;
      // Labels where no point or handle sits: A near its far end, B between b and its handle.
      labels.A.setPosition(place(worldPt, A, D.forearm.xmax - 0.3, midA));
      labels.B.setPosition(place(worldPt, B, D.upperArm.xmin + 0.3 * (D.upperArm.xmax - D.upperArm.xmin), midB));

      // α: the forearm's turn against the frame it was rotated in (drawn once the rotation has begun).
      const alphaShown = p.alpha * Math.min(Math.max(pos - 1, 0), 1);
      const thetaA = Math.atan2(A[1][0], A[0][0]);
      const showAlpha = pos > 1 && !st.edit;
      alphaArc.visible = alphaRef.visible = labels.alpha.visible = showAlpha;
      if (showAlpha) {
        const from = thetaA - alphaShown;
        drawArc(alphaArc, aW, 0.8, from, thetaA);
        refEnd[0] = aW[0] + 1.5 * Math.cos(from);
        refEnd[1] = aW[1] + 1.5 * Math.sin(from);
        alphaRef.setSegment(aW, refEnd);
        labels.alpha.setPosition(place(worldPt, A, st.a[0] + 0.9 * Math.cos(-alphaShown / 2), st.a[1] + 0.9 * Math.sin(-alphaShown / 2)));
      }
      // β: B turned by −β about b (drawn once the shoulder rotation has begun).
      const betaShown = p.beta * Math.min(Math.max(pos - 4, 0), 1);
      const showBeta = pos > 4 && !st.edit;
      betaArc.visible = betaRef.visible = labels.beta.visible = showBeta;
      if (showBeta) {
        drawArc(betaArc, bW, 1.1, 0, -betaShown);
        refEnd[0] = bW[0] + 1.9;
        refEnd[1] = bW[1];
        betaRef.setSegment(bW, refEnd);
        worldPt[0] = bW[0] + 1.25 * Math.cos(-betaShown / 2);
        worldPt[1] = bW[1] + 1.25 * Math.sin(-betaShown / 2);
        labels.beta.setPosition(worldPt);
      }
      place(alphaTip, A, st.a[0] + forearmReach(st), st.a[1]);
      const dx = st.c[0] - st.b[0];
      const dy = st.c[1] - st.b[1];
      const len = Math.hypot(dx, dy);
      if (len > 0.3) place(betaTip, B, st.b[0] + 0.55 * dx, st.b[1] + 0.55 * dy);
      else place(betaTip, B, st.b[0] + 1, st.b[1]);
      alphaHandle.visible = pos >= 2 && !st.edit;
      betaHandle.visible = pos >= 5 && !st.edit;
      sHandle.visible = !st.edit;
      for (const h of structure) h.visible = st.edit;

      updateFormula(p, pos);
      view.invalidate();
    }

    // ---- Handles: S, α, β (parameters); a, b, c in edit mode (structural constants) -------------
    const handles = new HandleLayer(view, theme);
    const sHandle = handles.add({ name: 'S', label: s.S, color: theme.symbol.S, layer: 3, get: () => store.state.S, set: (q) => store.set({ S: q }) });
    const angleNudge = (key: 'alpha' | 'beta') => (dx: number, dy: number, step: KeyStep) => {
      const v = store.state[key] + (dx + dy) * ANGLE_STEPS[step];
      store.set({ [key]: Math.min(Math.max(v, -180), 180) });
    };
    const alphaHandle = handles.add({
      name: 'alpha',
      label: s.alphaHandle,
      color: theme.symbol.alpha,
      hollow: true,
      layer: 2,
      get: () => alphaTip,
      set: (q) => {
        // Turn by the change of direction of the handle as seen from the elbow.
        const d = (Math.atan2(q[1] - aW[1], q[0] - aW[0]) - Math.atan2(alphaTip[1] - aW[1], alphaTip[0] - aW[0])) / RAD;
        store.set({ alpha: wrapDeg(store.state.alpha + wrapDeg(d)) });
      },
      nudge: angleNudge('alpha'),
    });
    const betaHandle = handles.add({
      name: 'beta',
      label: s.betaHandle,
      color: theme.symbol.beta,
      hollow: true,
      layer: 2,
      get: () => betaTip,
      set: (q) => {
        // B turns by −β: a counter-clockwise drag lowers β.
        const d = (Math.atan2(q[1] - bW[1], q[0] - bW[0]) - Math.atan2(betaTip[1] - bW[1], betaTip[0] - bW[0])) / RAD;
        store.set({ beta: wrapDeg(store.state.beta - wrapDeg(d)) });
      },
      nudge: (dx, dy, step) => angleNudge('beta')(-dx, -dy, step),
    });
    const inset = 0.05;
    const structure = [
      handles.add({ name: 'a', label: s.a, color: theme.symbol.a, layer: 4, get: () => store.state.a, set: (q) => store.set({ a: q }), constrain: clampToRect(D.forearm, inset) }),
      handles.add({ name: 'b', label: s.b, color: theme.symbol.b, layer: 4, get: () => store.state.b, set: (q) => store.set({ b: q }), constrain: clampToRect(D.upperArm, inset) }),
      handles.add({ name: 'c', label: s.c, color: theme.symbol.c, layer: 4, get: () => store.state.c, set: (q) => store.set({ c: q }), constrain: clampToRect(D.upperArm, inset) }),
    ];

    // ---- Controls: the steps, α, β, edit structure ---------------------------------------------
    const steps = new StepPlayer(scope, areas.controls, {
      steps: STEPS.map((st) => ({ id: st.id, caption: s[`step.${st.id}`] })),
      label: s.stepsLabel,
      get: () => store.state.step,
      // Stepping on leaves the structure editor (a, b, c are edited on the untransformed pieces).
      set: (step) => store.set(step === 0 ? { step } : { step, edit: false }),
      onPosition: (pos) => {
        position = pos;
        if (ready) draw(store.state);
      },
      duration: 0.9,
      testMode: ctx.testMode,
      reducedMotion: ctx.reducedMotion,
      lang: ctx.lang,
    });
    const note = stepNote(steps.element, s.step5Note);
    const sliders = document.createElement('div');
    sliders.className = 'ib-arm-sliders';
    areas.controls.appendChild(scope.node(sliders));
    const alphaSlider = new Slider(scope, sliders, { tex: '\\alpha', label: s.alphaSlider, min: -180, max: 180, step: 1, value: store.state.alpha, digits: 0, onInput: (v) => store.set({ alpha: v }) });
    const betaSlider = new Slider(scope, sliders, { tex: '\\beta', label: s.betaSlider, min: -180, max: 180, step: 1, value: store.state.beta, digits: 0, onInput: (v) => store.set({ beta: v }) });
    const editToggle = checkbox(scope, sliders, s.edit, store.state.edit, (v) => store.set(v ? { edit: true, step: 0 } : { edit: false }));
    button(scope, sliders, s.reset, () => store.set(initial), s.resetLabel);
    const { paragraph } = caption(areas.caption, s.caption);
    const hint = document.createElement('p');
    hint.className = 'ib-arm-hint';
    appendRichText(hint, s.editHint);
    areas.caption.insertBefore(scope.node(hint), paragraph);

    // ---- The products so far, with live numbers ------------------------------------------------
    let formulaScope: Scope | null = null;
    let formula: Formula | null = null;
    type Piece = 'A' | 'B';
    const liveRows = (name: string) => `\\begin{bmatrix} ${[0, 1].map((r) => [0, 1, 2].map((c) => texCell(`${name}${r}${c}`)).join(' & ')).join(' \\\\ ')} \\\\ 0 & 0 & 1 \\end{bmatrix}`;
    const cellsOf = (name: string) => [0, 1].flatMap((r) => [0, 1, 2].map((c) => `${name}${r}${c}`));
    /** What the line of a piece shows at step k: 'I', or the new factor times the product before (I or cells). */
    const lineKind = (piece: Piece, k: number): 'identity' | 'first' | 'product' => {
      const first = piece === 'A' ? 1 : 4;
      return k < first ? 'identity' : k === first ? 'first' : 'product';
    };
    const symbolic = (piece: Piece, k: number) => {
      const first = piece === 'A' ? 1 : 4;
      const labelsOf: string[] = [];
      for (let i = k; i >= first; i--) labelsOf.push(STEPS[i].label);
      return labelsOf.join('\\,');
    };

    function buildFormula(k: number): void {
      formulaScope?.dispose();
      formulaScope = scope.child();
      const lines: string[] = [];
      const cells: string[] = [];
      for (const piece of ['A', 'B'] as const) {
        const kind = lineKind(piece, k);
        if (kind === 'identity') {
          lines.push(`${piece} &= I`);
          continue;
        }
        const before = kind === 'first' ? 'I' : liveRows(`${piece}P`);
        lines.push(`${piece} &= ${symbolic(piece, k)} = ${liveRows(`${piece}F`)} \\cdot ${before} = ${liveRows(`${piece}R`)}`);
        cells.push(...cellsOf(`${piece}F`), ...cellsOf(`${piece}R`));
        if (kind === 'product') cells.push(...cellsOf(`${piece}P`));
      }
      formula = new Formula(formulaScope, areas.formula, `\\begin{aligned} ${lines.join(' \\\\[3pt] ')} \\end{aligned}`, cells, { label: s.formulaLabel, widest: '−00.00' });
      shown = k;
    }

    function setCells(name: string, M: Matrix): void {
      for (let r = 0; r < 2; r++) for (let c = 0; c < 3; c++) formula!.set(`${name}${r}${c}`, M[r][c]);
    }

    function updateFormula(p: ArmParams, pos: number): void {
      const k = Math.ceil(pos - 1e-9);
      if (k !== shown) buildFormula(k);
      if (k === 0) return;
      // The step's own transform at the fraction reached so far (the numbers slide with the picture).
      const f = Math.min(Math.max(pos - (k - 1), 0), 1);
      armFactorInto(F, STEPS[k].factor!, p, f);
      for (const piece of ['A', 'B'] as const) {
        const kind = lineKind(piece, k);
        if (kind === 'identity') continue;
        setCells(`${piece}F`, F);
        setCells(`${piece}R`, piece === 'A' ? A : B);
        if (kind === 'product') setCells(`${piece}P`, piece === 'A' ? prevA : prevB);
      }
    }

    // ---- Linking -------------------------------------------------------------------------------
    function update(st: ArmState): void {
      steps.sync(st.step);
      if (st.edit) position = 0;
      note.classList.toggle('ib-arm-note-off', st.step !== 4);
      alphaSlider.set(st.alpha);
      betaSlider.set(st.beta);
      editToggle.set(st.edit);
      hint.hidden = !st.edit;
      draw(st);
    }
    ready = true;
    update(store.state);
    scope.onDispose(store.subscribe((st) => {
      update(st);
      ctx.changed();
    }));

    return {
      getState: () => store.state,
      setState: (patch) => store.set(patch),
      actions: {
        ...steps.actions,
        resetView: () => view.resetView(),
        resetState: () => store.set(initial),
      },
      probe: () => ({
        position,
        forearm: pieceA.drawnMatrix(),
        upperArm: pieceB.drawnMatrix(),
        elbow: [...aW],
        shoulder: [...bW],
        formulaStep: shown,
        handles: { S: [...store.state.S], alpha: [...alphaTip], beta: [...betaTip] },
      }),
    };
  },
});
