import { angleAboutAxis, firstNormalInto, frenetFrame, parallelTransportSteps, rotateAboutAxis, vec, wrapDegrees, type TransportStep } from '../../core';
import type { Scope } from '../../render/scope';
import { Dots } from '../../render/dots';
import { Arrow, ArrowSet } from '../../render/marks';
import { ThickLine } from '../../render/thick-line';
import { boundInteger, boundSlider, fieldAccess } from '../../ui/bound-controls';
import { button, setRichText } from '../../ui/controls';
import { } from '../../ui/curve-editor-3d';
import { curveStage, keepMovingCurve } from '../../ui/curve-widget-3d';
import { Formula } from '../../ui/formula';
import { GestureThrottle } from '../../ui/gesture-throttle';
import { fill } from '../../ui/i18n';
import { Label } from '../../ui/labels';
import { caption, widgetFrame } from '../../ui/layout';
import { CodeListing } from '../../ui/code-listing';
import { StepPlayer } from '../../ui/step-player';
import { texCell } from '../../ui/tex';
import { defineWidget } from '../types';
import { handleShortName } from '../../ui/handles';
import { say, spokenNumber } from '../../ui/spoken';
import { MAX_N, schema } from './schema';
import { STRINGS } from './strings';
import './style.css';

const CURVE_SAMPLES = 129;
const T_LEN = 0.9;
const V_LEN = 1.1;
const ARC_N = 25;
/** Lines of the slide's pseudo-code (indices into CODE below). */
const LINE = { input: 0, for: 1, cross: 2, if: 3, keep: 4, else: 5, normalize: 6, theta: 7, rotate: 8, endIf: 9, endFor: 10, output: 11 } as const;
/** The lines each part of a step highlights (where ‖B⃗‖ = 0 the angle and the rotation take the keep branch). */
const HIGHLIGHT = {
  input: [LINE.input],
  cross: [LINE.for, LINE.cross],
  angle: [LINE.else, LINE.normalize, LINE.theta],
  angleKeep: [LINE.if, LINE.keep],
  rotate: [LINE.rotate],
  rotateKeep: [LINE.endIf],
  output: [LINE.endFor, LINE.output],
} as const;
const CELLS = ['i', 'bx', 'by', 'bz', 'blen', 'theta', 'vix', 'viy', 'viz', 'vjx', 'vjy', 'vjz', 'dot'] as const;

/** Which part of the algorithm step k of the replay shows (N steps of the loop, 3 parts each). */
type StepPart = { kind: 'input' } | { kind: 'output' } | { kind: 'cross' | 'angle' | 'rotate'; i: number };

function stepPart(k: number, n: number): StepPart {
  if (k <= 0) return { kind: 'input' };
  if (k > 3 * n) return { kind: 'output' };
  const i = Math.floor((k - 1) / 3);
  return { kind: (['cross', 'angle', 'rotate'] as const)[(k - 1) % 3], i };
}

/** Formula cells set as vectors (constants: no array per move). */
const CELLS_BX_BY_BZ = ['bx', 'by', 'bz'] as const;
const CELLS_VIX_VIY_VIZ = ['vix', 'viy', 'viz'] as const;
const CELLS_VJX_VJY_VJZ = ['vjx', 'vjy', 'vjz'] as const;

export default defineWidget({
  schema,
  describe(st, lang) {
    return say(STRINGS, lang, st.closed ? 'stateClosed' : 'state', { n: st.points.length, frames: st.n, phi: spokenNumber(st.phi, 1), step: st.step });
  },
  normalize(state, prev) {
    const st = keepMovingCurve(state, prev);
    return st.step > 3 * st.n + 1 ? { ...st, step: 3 * st.n + 1 } : st;
  },
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'parallel-transport', STRINGS, ['controls', 'main', 'side', 'formula', 'caption']);

    // ---- Controls ------------------------------------------------------------------------------------
    const stage = { title: s.viewTitle, label: s.viewLabel, position: [3.4, 8.6, 5.3], target: [0, 1.7, 0], fallback: 'helix' } as const;
    const { view, handles, editor } = curveStage(ctx, areas.main, areas.controls, stage);
    boundInteger(ctx, areas.controls, 'n', { tex: 'N', label: s.samples, min: 2, max: MAX_N });
    boundSlider(ctx, areas.controls, 'phi', { tex: '\\varphi_0', label: s.phiLabel, min: -180, max: 180, step: 1, digits: 0 });
    button(scope, areas.controls, s.reset, ctx.reset, s.resetLabel);

    // ---- The slide's algorithm and the step player ----------------------------------------------------
    const code = new CodeListing(scope, areas.side, {
      label: s.codeLabel,
      lines: [
        { text: s.codeInput },
        { text: s.codeFor },
        { text: s.codeCross, indent: 1 },
        { text: s.codeIf, indent: 1 },
        { text: s.codeKeep, indent: 2 },
        { text: s.codeElse, indent: 1 },
        { text: s.codeNormalize, indent: 2 },
        { text: s.codeTheta, indent: 2, comment: s.codeThetaComment },
        { text: s.codeRotate, indent: 2, comment: s.codeRotateComment },
        { text: s.codeEndIf, indent: 1 },
        { text: s.codeEndFor },
        { text: s.codeOutput },
      ],
    });
    const playerHost = scope.element(areas.side, 'div', 'ib-pt-player');
    let playerScope: Scope | null = null;
    let player: StepPlayer | null = null;
    let position = store.state.step;

    const formula = new Formula(
      scope,
      areas.formula,
      [
        `i = ${texCell('i', 0, 0)}:\\quad`,
        `\\vec{\\mathbf{B}} = (${texCell('bx')}, ${texCell('by')}, ${texCell('bz')}),\\ \\|\\vec{\\mathbf{B}}\\| = ${texCell('blen')},\\ \\theta = ${texCell('theta')}^\\circ`,
        `\\quad \\vec{\\mathbf{V}}_i = (${texCell('vix')}, ${texCell('viy')}, ${texCell('viz')}) \\;\\to\\; \\vec{\\mathbf{V}}_{i+1} = (${texCell('vjx')}, ${texCell('vjy')}, ${texCell('vjz')}),\\ \\vec{\\mathbf{V}}_{i+1} \\cdot \\hat{\\mathbf{T}}_{i+1} = ${texCell('dot')}`,
      ].join(' '),
      CELLS,
      { label: s.formulaLabel, display: false, widest: '−0.000' },
    );
    const { warning } = caption(areas.caption, s.caption);

    // ---- Drawn parts (pools for up to MAX_N + 1 samples) ----------------------------------------------
    const curve = new ThickLine(view, CURVE_SAMPLES, { color: theme.curve, width: 2, opacity: 0.8, renderOrder: 1 });
    const curveBuf = new Float32Array(3 * CURVE_SAMPLES);
    // The samples and their frames: instanced sets, so N = 40 costs the draw calls of N = 2 (a drag redraws them all).
    const dots = new Dots(view, MAX_N + 1, { radius: 3.5, color: theme.curve, renderOrder: 20 });
    const tangentArrows = new ArrowSet(view, MAX_N + 1, theme.symbol.T, theme.auxWidth, 10);
    const normalArrows = new ArrowSet(view, MAX_N + 1, theme.symbol.V, theme.auxWidth + 0.5, 11);
    const bArrow = new Arrow(view, theme.symbol.B, theme.auxWidth + 1);
    const nextTangent = new Arrow(view, theme.symbol.ghost, theme.auxWidth, 10);
    const moving = new Arrow(view, theme.symbol.V, theme.auxWidth + 1.5, 13);
    const arc = new ThickLine(view, ARC_N, { color: theme.symbol.q, width: 2.5, renderOrder: 4 });
    const arcBuf = new Float32Array(3 * ARC_N);
    const labels = {
      Ti: new Label(view, '\\hat{\\mathbf{T}}_i', { color: theme.symbol.T, offset: [6, -10] }),
      Tj: new Label(view, '\\hat{\\mathbf{T}}_{i+1}', { color: theme.muted, offset: [6, -10] }),
      B: new Label(view, '\\hat{\\mathbf{B}}', { color: theme.symbol.B, offset: [6, -10] }),
      theta: new Label(view, '\\theta', { color: theme.symbol.q, offset: [6, 6] }),
      Vi: new Label(view, '\\vec{\\mathbf{V}}_i', { color: theme.symbol.V, offset: [6, -10] }),
      Vj: new Label(view, '\\vec{\\mathbf{V}}_{i+1}', { color: theme.symbol.V, offset: [6, -10] }),
      V0: new Label(view, '\\vec{\\mathbf{V}}_0', { color: theme.symbol.V, offset: [8, 14] }),
    };

    // ---- The algorithm's data ------------------------------------------------------------------------
    const pointPool = Array.from({ length: MAX_N + 1 }, () => [0, 0, 0]);
    const tangentPool = Array.from({ length: MAX_N + 1 }, () => [0, 0, 0]);
    let xs: number[][] = [];
    let ts: number[][] = [];
    let steps: TransportStep[] = [];
    let normals: number[][] = [];
    const ref = [0, 0, 0], v0 = [0, 0, 0], tip0 = [0, 0, 0], d1 = [0, 0, 0], d2 = [0, 0, 0], d3 = [0, 0, 0], d = [0, 0, 0];
    const a = [0, 0, 0], b = [0, 0, 0], tmp = [0, 0, 0];
    const at = (base: readonly number[], dir: readonly number[], len: number, out: number[] = tmp) => vec.scaleAndAdd(out, base, dir, len);

    /** Samples, tangents, V⃗₀ from φ₀ and the whole run of the algorithm (cheap: N ≤ 40). */
    store.watch(['points', 'closed', 'n', 'phi'], (st) => {
      const spline = editor.spline;
      xs = pointPool.slice(0, st.n + 1);
      ts = tangentPool.slice(0, st.n + 1);
      for (let k = 0; k <= st.n; k++) {
        const u = (k * spline.segmentCount) / st.n;
        spline.point(u, xs[k]);
        vec.normalize(ts[k], spline.derivative(u, 1, d1));
      }
      // φ₀ = 0 is the Frenet normal at the start, or (without one) a fixed perpendicular of T̂₀.
      const f = frenetFrame(spline.derivative(0, 1, d1), spline.derivative(0, 2, d2), spline.derivative(0, 3, d3));
      firstNormalInto(ref, f && f.N, ts[0]);
      rotateAboutAxis(ref, ts[0], (st.phi * Math.PI) / 180, v0);
      steps = parallelTransportSteps(ts, v0);
      normals = [v0.slice(), ...steps.map((p) => p.after)];
      at(xs[0], v0, V_LEN, tip0);
      spline.sampleInto(curveBuf, CURVE_SAMPLES);
      curve.setPoints(curveBuf, CURVE_SAMPLES, 3);
    });

    /** The step player for N steps of the loop (rebuilt when N changes: its step list does). */
    store.watch(['n'], ({ n }) => {
      playerScope?.dispose();
      playerScope = scope.child();
      const list = [{ id: 'input', caption: fill(s.inputStep, { N: n }) }];
      for (let i = 0; i < n; i++) {
        const v = { i, j: i + 1 };
        list.push({ id: `cross-${i}`, caption: fill(s.crossStep, v) }, { id: `angle-${i}`, caption: fill(s.angleStep, v) }, { id: `rotate-${i}`, caption: fill(s.rotateStep, v) });
      }
      list.push({ id: 'output', caption: fill(s.outputStep, { N: n }) });
      player = new StepPlayer(playerScope, playerHost, {
        ...fieldAccess(store, 'step'),
        steps: list,
        label: s.stepsLabel,
        onPosition: (p) => {
          position = p;
          draw();
        },
        testMode: ctx.testMode,
        reducedMotion: ctx.reducedMotion,
        lang: ctx.lang,
      });
    });

    /** The numbers of step i in the formula's cells. */
    const shown: { i: number; step: TransportStep | null } = { i: 0, step: null };
    const numbers = new GestureThrottle(() => {
      const { i, step } = shown;
      formula.set('i', i, 0);
      if (step) {
        formula.setVector(CELLS_BX_BY_BZ, step.B, 3);
        formula.set('blen', step.length, 3);
        if (step.axis) formula.set('theta', (step.theta * 180) / Math.PI, 2);
        else formula.setText('theta', '—');
        formula.setVector(CELLS_VIX_VIY_VIZ, step.before, 3);
        formula.setVector(CELLS_VJX_VJY_VJZ, step.after, 3);
        formula.set('dot', vec.dot(step.after, ts[i + 1]), 3);
      } else {
        for (const c of ['bx', 'by', 'bz', 'blen', 'theta', 'vjx', 'vjy', 'vjz', 'dot'] as const) formula.setText(c, '—');
        formula.setVector(CELLS_VIX_VIY_VIZ, normals[0], 3);
      }
    });

    /** Draw the state at the player's displayed position (a fraction while it moves to the next step). */
    function draw(): void {
      const n = store.state.n;
      const k = Math.min(Math.floor(position + 1e-9), 3 * n + 1);
      const f = position - k;
      const part = stepPart(k, n);
      // How many normals are known: V⃗₀ … V⃗_done.
      const done = part.kind === 'input' ? 0 : part.kind === 'output' ? n : part.i + (part.kind === 'rotate' ? 1 : 0);
      for (let m = 0; m <= n; m++) {
        dots.setPosition(m, xs[m]);
        tangentArrows.set(m, xs[m], at(xs[m], ts[m], T_LEN));
        if (m <= done) normalArrows.set(m, xs[m], at(xs[m], normals[m], V_LEN));
      }
      dots.setCount(n + 1);
      tangentArrows.setCount(n + 1);
      normalArrows.setCount(done + 1);
      labels.V0.setPosition(tip0);
      const inLoop = part.kind === 'cross' || part.kind === 'angle' || part.kind === 'rotate';
      const step = inLoop ? steps[part.i] : null;
      const i = inLoop ? part.i : 0;
      bArrow.visible = nextTangent.visible = labels.Ti.visible = labels.Tj.visible = labels.B.visible = inLoop;
      const angleShown = inLoop && part.kind !== 'cross' && !!step?.axis;
      arc.visible = labels.theta.visible = angleShown;
      labels.Vi.visible = inLoop;
      labels.Vj.visible = part.kind === 'rotate';
      moving.visible = false;
      if (inLoop && step) {
        const x = xs[i];
        labels.Ti.setPosition(at(x, ts[i], T_LEN));
        nextTangent.set(x, at(x, ts[i + 1], T_LEN));
        labels.Tj.setPosition(tmp);
        if (step.axis) {
          bArrow.set(x, at(x, step.axis, T_LEN));
          labels.B.setPosition(tmp);
        } else bArrow.visible = labels.B.visible = false;
        labels.Vi.setPosition(at(x, normals[i], V_LEN));
        if (angleShown && step.axis) {
          // The arc from T̂ᵢ to T̂ᵢ₊₁ about B̂, at 60% of the tangent length.
          for (let m = 0; m < ARC_N; m++) arcBuf.set(at(x, rotateAboutAxis(ts[i], step.axis, (step.theta * m) / (ARC_N - 1), a), 0.6 * T_LEN, b), 3 * m);
          arc.setPoints(arcBuf, ARC_N, 3);
          labels.theta.setPosition(b);
        }
        if (part.kind === 'rotate') labels.Vj.setPosition(at(xs[i + 1], normals[i + 1], V_LEN));
      }
      // Between "θ" and "rotate", V⃗ᵢ turns about B̂ while it moves to the next sample.
      const next = stepPart(k + 1, n);
      if (f > 0 && next.kind === 'rotate') {
        const st = steps[next.i];
        const v = st.axis ? rotateAboutAxis(st.before, st.axis, f * st.theta, a) : st.before;
        vec.lerp(b, xs[next.i], xs[next.i + 1], f);
        moving.set(b, at(b, v, V_LEN));
        moving.visible = true;
      }
      const branch = part.kind === 'angle' || part.kind === 'rotate' ? (step?.axis ? part.kind : (`${part.kind}Keep` as const)) : part.kind;
      code.highlight(HIGHLIGHT[branch]);
      shown.i = i;
      shown.step = step;
      numbers.request(); // the formula's cells: every third move of a drag, every change otherwise
      setRichText(warning, step && !step.axis && part.kind !== 'cross' ? s.zeroBranch : '');
      view.invalidate();
    }

    // The tip of V⃗₀: dragged in the plane through it facing the camera, then projected onto the circle
    // of radius |V⃗₀| around T̂₀ at x₀ — only its angle φ₀ about T̂₀ counts.
    const setPhi = (phi: number) => store.set({ phi: Math.round(wrapDegrees(phi) * 10) / 10 });
    handles.add({
      name: 'v0',
      label: s.v0Tip,
      spoken: () => `${handleShortName(s.v0Tip)}: φ = ${spokenNumber(store.state.phi, 1)}°`,
      color: theme.symbol.V,
      hollow: true,
      layer: 3,
      get: () => tip0,
      set: (p) => {
        const phi = angleAboutAxis(ref, vec.sub(d, p, xs[0]), ts[0]);
        if (phi !== null) setPhi((phi * 180) / Math.PI);
      },
      // ← → (and ↑ ↓) turn V⃗₀ about T̂₀: 5°, Shift 15°, Alt 1°.
      nudge: (dx, dy, size) => setPhi(store.state.phi + Math.sign(dx + dy) * (size === 'coarse' ? 15 : size === 'fine' ? 1 : 5)),
    });

    store.watch(null, (st, prev) => {
      player?.sync(st.step);
      if (st === prev || prev.step === st.step || ctx.reducedMotion) position = player?.displayed ?? st.step;
      draw();
    });

    // The player is rebuilt when N changes: the actions go to the current one.
    return {
      actions: {
        next: () => player?.next(),
        prev: () => player?.prev(),
        reset: () => player?.reset(),
        play: () => player?.togglePlay(),
        goto: (step: number) => player?.goto(step),
        resetView: () => view.resetView(),
      },
      probe: () => ({
        step: store.state.step,
        position,
        part: stepPart(Math.floor(position + 1e-9), store.state.n),
        highlighted: [...code.highlighted],
        tangents: ts,
        normals,
        v0: [...v0],
        thetas: steps.map((p) => p.theta),
        axes: steps.map((p) => p.axis),
        preset: editor.preset,
      }),
    };
  },
});
