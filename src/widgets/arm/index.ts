import {
  ARM_DEFAULTS,
  ARM_STEP_COUNT,
  angleMarkInto,
  applyToPointInto,
  armConstruction,
  armFactorInto,
  armHandlesInto,
  armPoseInto,
  armStepsOf,
  identity,
  shownStep,
  turnDegrees,
  wrapDegrees,
  type AngleMark,
  type ArmParams,
} from '../../core';
import { Disc } from '../../render/marks';
import { Piece2D } from '../../render/piece2d';
import { ThickLine } from '../../render/thick-line';
import { boundCheckbox, boundSlider } from '../../ui/bound-controls';
import { clampToRect } from '../../ui/constraints';
import { appendRichText, button } from '../../ui/controls';
import { planeView } from '../../ui/figure-view';
import { HandleLayer, type KeyStep } from '../../ui/handles';
import { Label } from '../../ui/labels';
import { caption, widgetFrame } from '../../ui/layout';
import { FormulaSlot, affineCells, setAffine, texAffine } from '../../ui/live-formula';
import { StepPlayer } from '../../ui/step-player';
import { defineWidget } from '../types';
import { say, spokenNumber, spokenPoint } from '../../ui/spoken';
import { schema } from './schema';
import { STRINGS } from './strings';
import './style.css';

/**
 * The articulated arm of the slides, built in seven steps (src/core/arm.ts does the math). State: the step,
 * the parameters S, α, β (degrees here, radians in the core) and the structural constants a, b, c, which
 * are edited on the untransformed pieces (step 1) in "edit structure" mode.
 */
const D = ARM_DEFAULTS;

/** The step list (ids, TeX labels, which pieces move): independent of the parameters. */
const STEPS = armConstruction(D);
/** The factors in each piece's product at each step. */
const FACTORS = { A: STEPS.map((_, k) => armStepsOf('A', k)), B: STEPS.map((_, k) => armStepsOf('B', k)) };
const ARC_POINTS = 33;
const RAD = Math.PI / 180;
const ANGLE_STEPS: Readonly<Record<KeyStep, number>> = { normal: 1, coarse: 10, fine: 0.1 };
/** Labels where no point or handle sits: A near its far end, B between b and its handle (model coordinates). */
const LABEL_A = [D.forearm.xmax - 0.3, (D.forearm.ymin + D.forearm.ymax) / 2];
const LABEL_B = [D.upperArm.xmin + 0.3 * (D.upperArm.xmax - D.upperArm.xmin), (D.upperArm.ymin + D.upperArm.ymax) / 2];

export default defineWidget({
  schema,
  describe(st, lang) {
    return say(STRINGS, lang, 'state', { i: st.step + 1, n: ARM_STEP_COUNT, S: spokenPoint(st.S), alpha: spokenNumber(st.alpha, 1), beta: spokenNumber(st.beta, 1), a: spokenPoint(st.a), b: spokenPoint(st.b), c: spokenPoint(st.c) });
  },
  // The structure is edited on the untransformed pieces (step 1): editing goes to step 1, stepping on leaves it.
  normalize: (st, prev) => (st.edit && st.step !== 0 ? (st.edit !== prev.edit ? { ...st, step: 0 } : { ...st, edit: false }) : st),
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'arm', STRINGS, ['controls', 'main', 'formula', 'caption']);

    // ---- The arm view --------------------------------------------------------------------------
    const view = planeView(ctx, areas.main, s.viewTitle, s.viewLabel, { xmin: -5, xmax: 6.5, ymin: -4, ymax: 4.2 });
    // The pose before the step: an outline only (a drag redraws every object of the view).
    const ghostStyle = { fill: null, stroke: theme.symbol.ghost, width: 1.5, renderOrder: 0 };
    const ghostB = new Piece2D(view, D.upperArm, ghostStyle);
    const ghostA = new Piece2D(view, D.forearm, ghostStyle);
    const pieceB = new Piece2D(view, D.upperArm, { fill: theme.symbol.upperArm, stroke: theme.symbol.upperArm, width: theme.auxWidth, opacity: 0.5, renderOrder: 1 });
    const pieceA = new Piece2D(view, D.forearm, { fill: theme.symbol.forearm, stroke: theme.symbol.forearm, width: theme.auxWidth, opacity: 0.6, renderOrder: 3 });
    const dot = (key: 'a' | 'b' | 'c') => new Disc(view, theme.symbol[key], theme.handleRadius * 0.7);
    const dots = { a: dot('a'), b: dot('b'), c: dot('c') };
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

    // ---- The pose, from the displayed step position (allocation-free per frame) ------------------
    // The pieces' transforms A and B, the pose before the step shown, the step's own factor F.
    const [A, B, prevA, prevB, F] = Array.from({ length: 5 }, () => identity(3));
    const params = { ...store.state };
    // World points: the elbow a, the shoulder b, c, the angle handles, a label's or a ray's end.
    const [aW, bW, cW, alphaTip, betaTip, worldPt, refEnd] = Array.from({ length: 7 }, () => [0, 0]);
    const points = [['a', A, aW], ['b', B, bW], ['c', B, cW]] as const;
    const arcBuf = new Float32Array(ARC_POINTS * 2);
    /** An angle's arc, reference ray and label, shown growing with its step. */
    const angleMark = (key: 'alpha' | 'beta', spec: AngleMark) => {
      const arc = new ThickLine(view, ARC_POINTS, { color: theme.symbol[key], width: theme.auxWidth, renderOrder: 6 });
      const ray = new ThickLine(view, 2, { color: theme.symbol.ghost, width: 1.5, renderOrder: 5 });
      return (center: readonly number[], from: number, sweep: number, shown: boolean) => {
        arc.visible = ray.visible = labels[key].visible = shown;
        if (!shown) return;
        angleMarkInto(arcBuf, refEnd, worldPt, center, from, sweep, spec);
        arc.setPoints(arcBuf, ARC_POINTS, 2);
        ray.setSegment(center, refEnd);
        labels[key].setPosition(worldPt);
      };
    };
    // α: the forearm's turn against the frame it was rotated in; β: B turned by −β about b.
    const alphaMark = angleMark('alpha', { radius: 0.8, ray: 1.5, label: 0.9 });
    const betaMark = angleMark('beta', { radius: 1.1, ray: 1.9, label: 1.25 });
    let position = store.state.step;
    let shown = -1; // the step the formula is typeset for

    function draw(): void {
      const st = store.state;
      // a, b, c, S and the angles (degrees in the state, radians in the core), into the one params object.
      Object.assign(params, st);
      params.alpha *= RAD;
      params.beta *= RAD;
      const pos = (position = st.edit ? 0 : steps.displayed);
      armPoseInto(A, B, params, pos);
      pieceA.setTransform(A);
      pieceB.setTransform(B);
      pieceA.setOpacity(st.edit ? 0.35 : 0.6);
      // The ghost is the pose before the step being shown, for the pieces that step moves.
      const k = shownStep(pos);
      armPoseInto(prevA, prevB, params, Math.max(k - 1, 0));
      ghostA.visible = STEPS[k].moves !== 'none';
      ghostB.visible = STEPS[k].moves === 'both';
      ghostA.setTransform(prevA);
      ghostB.setTransform(prevB);

      for (const [key, M, at] of points) {
        dots[key].setPosition(applyToPointInto(at, M, st[key]));
        dots[key].visible = !st.edit;
        labels[key].setPosition(at);
      }
      labels.S.setPosition(st.S);
      labels.A.setPosition(applyToPointInto(worldPt, A, LABEL_A));
      labels.B.setPosition(applyToPointInto(worldPt, B, LABEL_B));

      const alphaDone = steps.progress('elbow-angle', pos);
      const betaDone = steps.progress('shoulder-angle', pos);
      alphaMark(aW, Math.atan2(A[1][0], A[0][0]) - params.alpha * alphaDone, params.alpha * alphaDone, alphaDone > 0 && !st.edit);
      betaMark(bW, 0, -params.beta * betaDone, betaDone > 0 && !st.edit);
      armHandlesInto(alphaTip, betaTip, A, B, params, D.forearm);
      alphaHandle.visible = alphaDone >= 1 && !st.edit;
      betaHandle.visible = betaDone >= 1 && !st.edit;
      sHandle.visible = !st.edit;
      for (const h of structure) h.visible = st.edit;

      updateFormula(params, pos);
      view.invalidate();
    }

    // ---- Handles: S, α, β (parameters); a, b, c in edit mode (structural constants) -------------
    const handles = new HandleLayer(view, theme);
    const sHandle = handles.add({ name: 'S', label: s.S, color: theme.symbol.S, layer: 3, get: () => store.state.S, set: (q) => store.set({ S: q }) });
    // Each turns by the change of direction of its handle as seen from its pivot (arrow keys: 1°, Shift 10°,
    // Alt 0.1°); B turns by −β, so a counter-clockwise drag lowers β.
    const angleHandle = (key: 'alpha' | 'beta', label: string, tip: number[], pivot: number[], sign: number) =>
      handles.add({
        name: key,
        label,
        color: theme.symbol[key],
        hollow: true,
        layer: 2,
        get: () => tip,
        set: (q) => store.set({ [key]: wrapDegrees(store.state[key] + sign * turnDegrees(pivot, tip, q)) }),
        nudge: (dx, dy, step) => store.set({ [key]: Math.min(Math.max(store.state[key] + sign * (dx + dy) * ANGLE_STEPS[step], -180), 180) }),
        spoken: () => `${key === 'alpha' ? 'α' : 'β'} = ${spokenNumber(store.state[key], 1)}°`,
      });
    const alphaHandle = angleHandle('alpha', s.alphaHandle, alphaTip, aW, 1);
    const betaHandle = angleHandle('beta', s.betaHandle, betaTip, bW, -1);
    const inset = 0.05;
    const structure = (['a', 'b', 'c'] as const).map((key) =>
      handles.add({ name: key, label: s[key], color: theme.symbol[key], layer: 4, get: () => store.state[key], set: (q) => store.set({ [key]: q }), constrain: clampToRect(key === 'a' ? D.forearm : D.upperArm, inset) }),
    );

    // ---- Controls: the steps, α, β, edit structure ---------------------------------------------
    const steps = new StepPlayer(scope, areas.controls, {
      ...ctx, // its store, testMode, reducedMotion and lang
      steps: STEPS.map((st) => ({ id: st.id, caption: s[`step.${st.id}`], note: st.id === 'shoulder-to-origin' ? s.step5Note : undefined })),
      label: s.stepsLabel,
      field: 'step',
      onPosition: draw,
      duration: 0.9,
    });
    const sliders = scope.element(areas.controls, 'div', 'ib-arm-sliders');
    const angleSlider = (key: 'alpha' | 'beta', tex: string, label: string) =>
      boundSlider(ctx, sliders, key, { tex, label, min: -180, max: 180, step: 1, digits: 0 });
    angleSlider('alpha', '\\alpha', s.alphaSlider);
    angleSlider('beta', '\\beta', s.betaSlider);
    boundCheckbox(ctx, sliders, 'edit', s.edit);
    button(scope, sliders, s.reset, ctx.reset, s.resetLabel);
    const { paragraph } = caption(areas.caption, s.caption);
    const hint = areas.caption.insertBefore(scope.element(areas.caption, 'p', 'ib-arm-hint'), paragraph);
    appendRichText(hint, s.editHint);

    // ---- The products so far, with live numbers: per piece I, or the new factor times the product before -----
    const products = new FormulaSlot(scope, areas.formula, { label: s.formulaLabel, widest: '−00.00' });
    function productsTex(k: number): { tex: string; cells: string[] } {
      const lines: string[] = [];
      const cells: string[] = [];
      for (const piece of ['A', 'B'] as const) {
        const factors = FACTORS[piece][k];
        if (!factors.length) {
          lines.push(`${piece} &= I`);
          continue;
        }
        const before = factors.length === 1 ? 'I' : texAffine(`${piece}P`, 3);
        const symbolic = factors.map((i) => STEPS[i].label).reverse().join('\\,');
        lines.push(`${piece} &= ${symbolic} = ${texAffine(`${piece}F`, 3)} \\cdot ${before} = ${texAffine(`${piece}R`, 3)}`);
        cells.push(...affineCells(`${piece}F`, 3), ...affineCells(`${piece}R`, 3));
        if (factors.length > 1) cells.push(...affineCells(`${piece}P`, 3));
      }
      return { tex: `\\begin{aligned} ${lines.join(' \\\\[3pt] ')} \\end{aligned}`, cells };
    }

    function updateFormula(p: ArmParams, pos: number): void {
      const k = (shown = shownStep(pos));
      const formula = products.show(k, () => productsTex(k));
      if (k === 0) return;
      // The step's own transform at the fraction reached so far (the numbers slide with the picture).
      armFactorInto(F, STEPS[k].factor!, p, steps.progress(STEPS[k].id, pos));
      for (const piece of ['A', 'B'] as const) {
        const factors = FACTORS[piece][k];
        if (!factors.length) continue;
        setAffine(formula, `${piece}F`, F);
        setAffine(formula, `${piece}R`, piece === 'A' ? A : B);
        if (factors.length > 1) setAffine(formula, `${piece}P`, piece === 'A' ? prevA : prevB);
      }
    }

    // ---- Linking -------------------------------------------------------------------------------
    store.watch(['edit'], (st) => (hint.hidden = !st.edit));
    store.watch(['S', 'alpha', 'beta', 'a', 'b', 'c', 'edit'], draw);

    return {
      actions: { ...steps.actions, resetView: () => view.resetView() },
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
