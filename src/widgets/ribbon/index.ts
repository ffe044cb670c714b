import { Vector2, Vector3 } from 'three';
import {
  chordLengthsInto,
  countFlips,
  cumulativeIntegralInto,
  distributeTwistInto,
  finiteExtent,
  firstNormalInto,
  formatNumber,
  frenetFramesInto,
  holonomyAngle,
  nearestFramed,
  nearestSample,
  niceEnd,
  niceRange,
  normalAnglesInto,
  parallelTransportFramesInto,
  ribbonInto,
  ridingCameraInto,
  rollKeysProblem,
  rotationMinimizingFramesInto,
  spreadSamplesInto,
  tubeInto,
  vec,
} from '../../core';
import { DivergingScale, niceCeiling } from '../../render/colormap';
import { FrameClones } from '../../render/frame-clones';
import { GroundGrid } from '../../render/ground';
import { addStudioLights } from '../../render/parts';
import { SweptMesh } from '../../render/swept-mesh';
import { View } from '../../render/view';
import { ColorLegend } from '../../ui/color-legend';
import { boundCheckbox, boundChoice, boundInteger, boundParameter } from '../../ui/bound-controls';
import { appendRichText, button, setHidden } from '../../ui/controls';
import { } from '../../ui/curve-editor-3d';
import { FrameArrows, curvatureSeries, curveStage, framingPlot, keepMovingCurve } from '../../ui/curve-widget-3d';
import { AT_GESTURE_END, GestureThrottle } from '../../ui/gesture-throttle';
import { afterGesture, inGesture } from '../../ui/interaction';
import { fill, pick } from '../../ui/i18n';
import { caption, statusLine, viewHost, viewTitle, widgetFrame } from '../../ui/layout';
import { LazyPart } from '../../ui/lazy-part';
import type { StateOf } from '../schema';
import { defineWidget } from '../types';
import { plainText } from '../../ui/announce';
import { say, spokenNumber } from '../../ui/spoken';
import { MAX_ROLL_KEYS, schema } from './schema';
import { STRINGS } from './strings';
import './style.css';

type RibbonState = StateOf<typeof schema>;
type FrameId = 'frenet' | 'transport' | 'rmf' | 'three';

/** Samples of the swept surface (the 4096: a drag re-sweeps all of them). */
const N = 4096;
/** Points per plotted series: a plot is a few hundred px wide. */
const PLOT_N = 129;
const HALF_WIDTH = 0.28;
const TUBE_RADIUS = 0.13;
const TUBE_SIDES = 8;
const ARROW = 0.9;
/** Arrows of the frame at s (T̂, V⃗, T̂ × V⃗); the seam's two follow them in the same set. */
const FRAME_ARROWS = 3;
/** Where the riding camera sits: above the curve (along T̂ × V⃗), a little behind, looking ahead along T̂. */
const RIDE_HEIGHT = 0.8;
const RIDE_BEHIND = 0.9;
const RIDE_AHEAD = 3;
/** Sample indices reported by the probe: the ends, quarters and both sides of the middle (the S-curve's inflection). */
const PROBE_AT = [0, 1024, 1800, 2000, 2040, 2048, 2056, 2100, 2300, 3072, N - 1];
const DEG = Math.PI / 180;
/** The sample behind plot point k. */
const plotIndex = (k: number) => Math.round((k * (N - 1)) / (PLOT_N - 1));

export default defineWidget({
  schema,
  describe(st, lang) {
    const s = STRINGS[lang];
    const frame = { frenet: s.frenet, transport: s.transport, rmf: s.rmf, three: s.three }[st.frame as 'frenet' | 'transport' | 'rmf' | 'three'];
    return plainText(say(STRINGS, lang, st.closed ? 'stateClosed' : 'state', { shape: st.shape === 'tube' ? s.tube : s.ribbon, n: st.points.length, frame, clones: st.clones, s: spokenNumber(st.s) }));
  },
  normalize(state, prev) {
    const st = keepMovingCurve(state, prev);
    // Roll keys set directly (not through the URL codec) are checked the same way.
    return st.roll !== prev.roll && rollKeysProblem(st.roll, MAX_ROLL_KEYS) ? { ...st, roll: prev.roll } : st;
  },
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'ribbon', STRINGS, ['controls', 'main', 'side', 'formula', 'caption']);

    // ---- Controls and views --------------------------------------------------------------------------
    boundChoice(ctx, areas.controls, 'frame', { legend: s.frame, values: ['frenet', 'transport', 'rmf', 'three'], labels: s });
    boundChoice(ctx, areas.controls, 'shape', { legend: s.shape, values: ['ribbon', 'tube'], labels: s });
    const stage = { title: s.viewTitle, label: s.viewLabel, position: [3.1, 9, 6.2], target: [0, 1.2, 0.4], fallback: 'trefoil' } as const;
    const { view, editor } = curveStage(ctx, areas.main, areas.controls, stage);
    addStudioLights(view);
    const riderHost = viewHost(areas.side, s.riderTitle);
    const rider = new View(scope, ctx.stage, riderHost, { kind: '3d', label: s.riderLabel, fov: 70, background: theme.background });
    if (rider.orbit) rider.orbit.enabled = false; // the frame steers this camera
    new GroundGrid(rider, theme, 40, 1);
    addStudioLights(rider);
    const legend = new ColorLegend(scope, areas.side, { title: s.legendTitle, label: s.legendLabel, colors: theme.diverging, digits: 2 });
    const seamWrap = boundCheckbox(ctx, areas.controls, 'seam', s.seam).input.closest('label')!;
    boundCheckbox(ctx, areas.controls, 'bank', s.bank);
    boundInteger(ctx, areas.controls, 'clones', { tex: s.clonesTex, label: s.clones, min: 0, max: 48 });
    const param = boundParameter(ctx, areas.controls, 's', { tex: 's/L', label: s.sLabel, playLabel: s.play, duration: 12 });
    button(scope, areas.controls, s.reset, ctx.reset, s.resetLabel);

    // ---- Drawn parts -------------------------------------------------------------------------------
    const meshes = {
      ribbon: new SweptMesh(view, { kind: 'ribbon', capacity: N }),
      tube: new SweptMesh(view, { kind: 'tube', capacity: N, sides: TUBE_SIDES }),
    };
    meshes.ribbon.showIn(rider);
    meshes.tube.showIn(rider);
    const clones = new FrameClones(view, 48, theme.symbol.V, theme.symbol.B);
    clones.showIn(rider);
    // The frame at s (T̂, V⃗, T̂ × V⃗) and a closed loop's seam (its first normal, then its last where they
    // differ): one set, two draw calls (not ten; each move of a drag draws them). FRAME_ARROWS come first.
    const frameMarks = [
      { tex: '\\hat{\\mathbf{T}}', color: theme.symbol.T },
      { tex: '\\vec{\\mathbf{V}}', color: theme.symbol.V },
      { tex: '\\hat{\\mathbf{T}} \\times \\vec{\\mathbf{V}}', color: theme.symbol.B },
    ];
    const frameArrows = new FrameArrows(view, frameMarks, theme.auxWidth, [theme.symbol.V, theme.symbol.q]);
    const scale = new DivergingScale(theme.diverging);

    // ---- Plots ---------------------------------------------------------------------------------------
    const plotHosts = [scope.element(areas.formula, 'div', 'ib-ribbon-plot'), scope.element(areas.formula, 'div', 'ib-ribbon-plot')];
    viewTitle(plotHosts[0], s.kappaTitle);
    const onScrub = (x: number) => store.set({ s: param.round(length > 0 ? x / length : 0) });
    const kappaPlot = framingPlot(ctx, plotHosts[0], { label: s.kappaLabel, xTex: 's', series: curvatureSeries(theme, s.kappaSeries, s.tauSeries), onScrub });
    viewTitle(plotHosts[1], s.angleTitle);
    const anglePlot = framingPlot(ctx, plotHosts[1], {
      label: s.angleLabel,
      xTex: 's',
      series: [
        { tex: '\\angle(\\vec{\\mathbf{V}}, \\hat{\\mathbf{N}})', label: s.angleSeries, color: theme.symbol.V },
        { tex: '\\textstyle\\int_0^s \\tau\\, ds', label: s.intSeries, color: theme.symbol.B, dashed: true },
      ],
      onScrub,
    });

    // ---- The roll keys (banking): shown only when banking is on -------------------------------------------
    // The banking code (roll math and plot) and three.js's frames load on first use (an embed's JavaScript has
    // a budget, and most visits never bank or pick three's option); until they arrive the last picture stays.
    const rollHost = scope.element(areas.formula, 'div', 'ib-ribbon-plot ib-ribbon-roll');
    let rollEditor: InstanceType<typeof import('./roll-editor')['RollEditor']> | null = null;
    const banking = new LazyPart(scope, () => import('./roll-editor'), (m) => {
      rollEditor = new m.RollEditor(scope, rollHost, {
        lang: ctx.lang,
        color: theme.symbol.V,
        maxKeys: MAX_ROLL_KEYS,
        noteHost: areas.caption,
        get: () => store.state,
        setRoll: (roll) => store.set({ roll }),
        scrub: (fraction) => store.set({ s: param.round(fraction) }),
        notify: ctx.notify,
      });
      setHidden(rollEditor.note, !store.state.bank);
      redraw();
    });
    const threeFrames = new LazyPart(scope, () => import('./three-option'), (m) => {
      threeNote = scope.element(areas.caption, 'p', 'ib-ribbon-readout');
      appendRichText(threeNote, pick(ctx.lang, m.THREE_STRINGS).threeNote);
      redraw();
    });
    /** A lazy part arrived: sweep and ride again with the current state. */
    function redraw(): void {
      sweep(store.state);
      ride(store.state);
      view.invalidate();
    }

    const { warning } = caption(areas.caption, s.caption);
    const readout = statusLine(scope, areas.caption, 'ib-ribbon-readout');
    const span = (text: string | null, className?: string) => {
      const e = document.createElement('span');
      if (className) e.className = className;
      if (text) appendRichText(e, text);
      return e;
    };
    const [holonomyPrefix, holonomyValue, holonomySuffixFixed, holonomySuffixOpen, frenetClosed] = [
      span(s.holonomy),
      span(null, 'ib-num'),
      span(s.holonomyFixed),
      span(s.holonomyOpen),
      span(s.frenetClosed),
    ];
    readout.append(holonomyPrefix, ' ', holonomyValue, ' ', holonomySuffixFixed, holonomySuffixOpen, frenetClosed);
    /** The caption's sentence on three.js's frames, made when that option first loads. */
    let threeNote: HTMLElement | null = null;

    // ---- Buffers (allocated once; every update writes into them) ------------------------------------
    const pos = new Float64Array(3 * N), d1 = new Float64Array(3 * N), d2 = new Float64Array(3 * N), d3 = new Float64Array(3 * N);
    const frenetN = new Float64Array(3 * N), pt = new Float64Array(3 * N), rmf = new Float64Array(3 * N), seamFixed = new Float64Array(3 * N);
    const threeN = new Float64Array(3 * N), banked = new Float64Array(3 * N), rolls = new Float64Array(N);
    const kappa = new Float64Array(N), tau = new Float64Array(N), arc = new Float64Array(N), intTau = new Float64Array(N);
    const angle = new Float64Array(PLOT_N), subT = new Float64Array(3 * PLOT_N), subV = new Float64Array(3 * PLOT_N), subN = new Float64Array(3 * PLOT_N);
    const plotX = new Float64Array(PLOT_N), plotA = new Float64Array(PLOT_N), plotB = new Float64Array(PLOT_N), absTau = new Float64Array(PLOT_N);
    const v0 = [0, 0, 0];
    let chosen: Float64Array = pt;
    /** The chosen frame before banking (the probe compares the two). */
    let unbanked: Float64Array = pt;
    let threeStale = true;
    let threeClosed = false;
    let length = 1;
    let undefinedCount = 0;
    let holonomy = 0;
    let tauMax = 1;
    /** ∫τ ds + angleOffset is compared with the angle (they agree up to this constant). */
    let angleOffset = 0;
    let sweeps = 0;
    let rmfStale = true;
    // Under a control-point drag the plots, their cursors, the roll plot, the readout and the rider view wait
    // for the drag's end, dimmed meanwhile (.ib-ribbon-waiting), and the frame's labels are hidden; the main
    // view (the frame's arrows included) and the ribbon's τ colours follow every move.
    // Measured (bench:interaction, ribbon against the reference): any of the plots redrawn every third move
    // kept the drag at 2.1–2.4×, over its 2× budget; deferred, 1.8–2.0×. The rider view every third move was
    // another 0.6 ms of main-thread CPU a move (7.0 → 6.4). A scrub of s moves the cursors and the rider as it goes.
    const plots = new GestureThrottle(() => refreshPlots(), AT_GESTURE_END);
    /** Whether the gesture under way changes the curve (a control-point drag), not just s. */
    let curveDrag = false;
    const cursorValues = [0, 0];
    const extent: [number, number] = [0, 0];
    const tmpA = [0, 0, 0], tmpB = [0, 0, 0];
    const camera = { position: [0, 0, 0], target: [0, 0, 0], up: [0, 0, 0], tangent: [0, 0, 0] };

    const sampleAt = (d: number) => nearestSample(arc, d, N);
    const sampleOf = (out: number[], buf: Float64Array, i: number) => {
      for (let j = 0; j < 3; j++) out[j] = buf[3 * i + j];
      return out;
    };
    /** Sample the curve, all three frames, κ, τ, the plots' data; then sweep the chosen frame. */
    function computeCurve(): void {
      const spline = editor.spline;
      spline.sampleInto(pos, N);
      spline.sampleInto(d1, N, 1);
      spline.sampleInto(d2, N, 2);
      spline.sampleInto(d3, N, 3);
      undefinedCount = frenetFramesInto(frenetN, d1, d2, d3, kappa, tau);
      // Start both transported frames on the Frenet normal if it exists there, else on T̂₀ × ŷ (or × x̂).
      parallelTransportFramesInto(pt, d1, firstNormalInto(v0, frenetN, d1));
      rmfStale = true; // computed in sweep, only when it is the chosen frame
      threeStale = true;
      length = chordLengthsInto(arc, pos);
      cumulativeIntegralInto(intTau, tau, arc);
      // The angle from V⃗ to N̂ is only plotted: compute it at the plot's samples (unwrapped along them).
      normalAnglesInto(angle, spreadSamplesInto(subT, d1, 3), spreadSamplesInto(subV, pt, 3), spreadSamplesInto(subN, frenetN, 3));
      // ∫τ ds starts where the angle has its first defined value, so the two curves can be compared.
      let first = 0;
      while (first < PLOT_N && !(angle[first] === angle[first])) first++;
      angleOffset = first < PLOT_N ? angle[first] - intTau[plotIndex(first)] : 0;
      spreadSamplesInto(plotX, arc);
      for (let k = 0; k < PLOT_N; k++) absTau[k] = Math.abs(tau[plotIndex(k)]);
      // The colour scale: ±(95th percentile of |τ|), rounded, so a spike near an inflection does not wash it out.
      absTau.sort();
      tauMax = niceCeiling(absTau[Math.floor(0.95 * (PLOT_N - 1))]);
      legend.setRange(tauMax);
      plots.request(); // at the end of a drag (SVG is dear; the 3D views follow every move)
    }

    /** The two plots' series and domains from the current samples (rounded: a new domain rebuilds a plot's axes). */
    function refreshPlots(): void {
      const xMax = niceEnd(length);
      for (const [plot, a, b] of [
        [anglePlot, (k: number) => angle[k], (_: number, i: number) => intTau[i] + angleOffset],
        [kappaPlot, (_: number, i: number) => kappa[i], (_: number, i: number) => (frenetN[3 * i] !== 0 || frenetN[3 * i + 1] !== 0 || frenetN[3 * i + 2] !== 0 ? tau[i] : NaN)],
      ] as const) {
        for (let k = 0; k < PLOT_N; k++) {
          plotA[k] = a(k, plotIndex(k));
          plotB[k] = b(k, plotIndex(k));
        }
        finiteExtent([plotA, plotB], PLOT_N, extent);
        plot.setDomain([0, xMax], niceRange(extent[0], extent[1]));
        plot.setSeriesData(0, plotX, plotA, PLOT_N);
        plot.setSeriesData(1, plotX, plotB, PLOT_N);
      }
    }

    /** Pick the frame, close the seam if asked, and re-sweep the surface, clones and seam marks. */
    function sweep(st: RibbonState, rollMoved = true): void {
      swept = st;
      const frame = st.frame as FrameId;
      if (frame === 'rmf' && rmfStale) {
        rotationMinimizingFramesInto(rmf, pos, d1, v0);
        rmfStale = false;
      }
      // three.js closes the seam itself (its `closed` argument), spreading the twist over its samples.
      const threeWantsClosed = st.closed && st.seam;
      const three = frame === 'three' ? threeFrames.request() : null;
      if (frame === 'three' && !three) return; // sweeps again when it has arrived
      if (three && (threeStale || threeClosed !== threeWantsClosed)) {
        three.threeFrenetNormalsInto(threeN, editor.spline, N, threeWantsClosed);
        threeStale = false;
        threeClosed = threeWantsClosed;
      }
      const raw = frame === 'frenet' ? frenetN : frame === 'transport' ? pt : frame === 'rmf' ? rmf : threeN;
      // three's normals are a transport of the same tangents, so their holonomy is the transported one's.
      holonomy = st.closed && frame !== 'frenet' ? holonomyAngle(d1, frame === 'three' ? pt : raw) : 0;
      if (st.closed && frame !== 'frenet' && frame !== 'three' && st.seam) {
        distributeTwistInto(seamFixed, pos, d1, raw, holonomy);
        chosen = seamFixed;
      } else chosen = raw;
      unbanked = chosen;
      const bank = st.bank ? banking.request() : null;
      if (st.bank && !bank) return; // sweeps again when it has arrived
      if (bank) {
        chosen = bank.bankInto(banked, rolls, st.roll, arc, length, st.closed, d1, chosen, N);
        // A dragged roll key follows every move; a control-point drag redraws the roll plot like the others.
        if (rollMoved) drawRoll(st);
        else rollPlot.request();
      }
      const tube = st.shape === 'tube';
      const mesh = tube ? meshes.tube : meshes.ribbon;
      if (tube) tubeInto(mesh.positions, mesh.normals, pos, d1, chosen, TUBE_RADIUS, TUBE_SIDES);
      else ribbonInto(mesh.positions, mesh.normals, pos, d1, chosen, HALF_WIDTH);
      scale.fillSamples(mesh.colors, tau, N, mesh.verticesPerSample, tauMax);
      mesh.update(N);
      meshes.ribbon.visible = !tube;
      meshes.tube.visible = tube;
      sweeps++;

      const count = st.clones;
      for (let k = 0; k < count; k++) clones.set(k, pos, d1, chosen, 3 * sampleAt(((k + 0.5) / count) * length));
      clones.count = count;
      clones.commit();

      // The seam of a closed loop: the first normal and the last, drawn where they meet.
      const showSeam = st.closed && frame !== 'frenet';
      frameArrows.arrows.setCount(FRAME_ARROWS + (showSeam ? (st.seam ? 1 : 2) : 0));
      if (showSeam) {
        frameArrows.set(FRAME_ARROWS, sampleOf(tmpA, pos, 0), sampleOf(tmpB, chosen, 0), ARROW);
        frameArrows.set(FRAME_ARROWS + 1, tmpA, sampleOf(tmpB, chosen, N - 1), ARROW);
      }
      readoutText.request(); // the text below: at the end of a drag (a text change lays the page out again)
    }

    /** The holonomy readout, the seam toggle's visibility and the undefined-frame note, for the current state. */
    let swept: RibbonState = store.state;
    const readoutText = new GestureThrottle(() => {
      const st = swept;
      const frame = st.frame as FrameId;
      const showSeam = st.closed && frame !== 'frenet';
      setHidden(holonomyPrefix, !showSeam);
      setHidden(holonomyValue, !showSeam);
      setHidden(holonomySuffixFixed, !showSeam || !st.seam);
      setHidden(holonomySuffixOpen, !showSeam || st.seam);
      setHidden(frenetClosed, !(st.closed && frame === 'frenet'));
      const deg = formatNumber((holonomy * 180) / Math.PI, 1, '') + '°';
      if (holonomyValue.textContent !== deg) holonomyValue.textContent = deg;
      setHidden(seamWrap, !st.closed || frame === 'frenet');
      if (threeNote) setHidden(threeNote, frame !== 'three');
      const note = undefinedCount > 0 && frame === 'frenet' ? fill(s.undefinedFrames, { n: undefinedCount, total: N }) : '';
      if (warning.textContent !== note) warning.textContent = note;
    }, AT_GESTURE_END);

    const rollPlot = new GestureThrottle(() => drawRoll(swept), AT_GESTURE_END);
    /** The roll plot: its keys and the applied roll φ(s) at the plot's samples (degrees over s/L in %). */
    function drawRoll(st: RibbonState): void {
      rollEditor?.draw(st.roll, rolls, arc, length, N, PLOT_N);
    }

    /** The plots' cursors at s: every third move of a scrub of s, at the end of a control-point drag. */
    let cursorS = 0;
    const drawCursors = () => {
      const at = sampleAt(cursorS * length);
      cursorValues[0] = kappa[at];
      cursorValues[1] = tau[at];
      kappaPlot.setCursor(cursorS * length, cursorValues);
      const k = Math.round((at * (PLOT_N - 1)) / (N - 1));
      cursorValues[0] = angle[k];
      cursorValues[1] = intTau[plotIndex(k)] + angleOffset;
      anglePlot.setCursor(cursorS * length, cursorValues);
    };
    const plotCursors = new GestureThrottle(drawCursors);
    const plotCursorsAtEnd = new GestureThrottle(drawCursors, AT_GESTURE_END);
    /** The camera riding the curve, the frame arrows at it and the plots' cursors. */
    function ride(st: RibbonState): void {
      const i = nearestFramed(chosen, sampleAt(st.s * length), N); // a Frenet frame may be undefined there
      cursorS = st.s;
      (curveDrag ? plotCursorsAtEnd : plotCursors).request();
      if (st.bank) rollEditor?.setCursor(st.s);
      if (i < 0) return;
      const { position, target, up, tangent } = ridingCameraInto(camera, pos, d1, chosen, i, RIDE_HEIGHT, RIDE_BEHIND, RIDE_AHEAD);
      rider.camera.position.set(position[0], position[1], position[2]);
      rider.camera.up.set(up[0], up[1], up[2]);
      rider.camera.lookAt(target[0], target[1], target[2]);
      rider.invalidate();
      frameArrows.set(0, sampleOf(tmpA, pos, i), tangent, ARROW);
      frameArrows.set(1, tmpA, sampleOf(tmpB, chosen, i), ARROW);
      frameArrows.set(2, tmpA, up, ARROW);
    }

    /** A control-point drag starts or ends: the plots, readout and rider view dimmed, the frame's labels hidden, till its end. */
    function setCurveDrag(on: boolean): void {
      curveDrag = on;
      for (const waiting of [areas.formula, readout, riderHost]) waiting.classList.toggle('ib-ribbon-waiting', on);
      // The rider view's render of the 4096-sample ribbon was a fifth of a move: it is held till the end.
      if (on) rider.hold();
      else rider.release();
      // The labels are DOM moved per move (0.1× of the budget); the frame's arrows stay.
      for (const label of frameArrows.labels) label.visible = !on;
    }

    // ---- Linking ------------------------------------------------------------------------------------
    store.watch(['points', 'closed'], () => {
      // Scrubbing s moves the rider view every move; a control-point drag holds it (setCurveDrag).
      if (inGesture() && !curveDrag) {
        setCurveDrag(true);
        afterGesture(() => setCurveDrag(false));
      }
      computeCurve();
    });
    // The roll's own watcher runs first and says whether the sweep must roll the frames again.
    let rollMoved = true;
    store.watch(['bank', 'roll'], () => (rollMoved = true));
    store.watch(['points', 'closed', 'frame', 'shape', 'seam', 'clones', 'bank', 'roll'], (st) => {
      sweep(st, rollMoved);
      rollMoved = false;
      view.invalidate();
    });
    store.watch(['points', 'closed', 'frame', 'seam', 'bank', 'roll', 's'], (st) => ride(st));
    store.watch(['bank'], (st) => {
      setHidden(rollHost, !st.bank);
      if (rollEditor) setHidden(rollEditor.note, !st.bank);
    });

    const triple = (b: Float64Array, i: number) => [b[3 * i], b[3 * i + 1], b[3 * i + 2]].map((x) => Math.round(x * 1e6) / 1e6);
    return {
      actions: { ...param.actions, resetView: () => view.resetView() },
      probe: () => {
        // Where the Frenet frame exists, the angle from V⃗ to N̂ and ∫τ ds + const agree (to O(h²)).
        let worst = 0;
        for (let k = 0; k < PLOT_N; k++) if (angle[k] === angle[k]) worst = Math.max(worst, Math.abs(angle[k] - intTau[plotIndex(k)] - angleOffset));
        const middle = view.worldToLocal(new Vector2(), new Vector3(pos[3 * (N >> 1)], pos[3 * (N >> 1) + 1], pos[3 * (N >> 1) + 2]));
        return {
          samples: N,
          frame: store.state.frame,
          preset: editor.preset,
          undefinedFrames: undefinedCount,
          holonomyDeg: (holonomy * 180) / Math.PI,
          seamGapDeg: !store.state.closed ? null : (Math.acos(Math.min(1, Math.max(-1, vec.dot(chosen.subarray(3 * N - 3), chosen)))) * 180) / Math.PI,
          normalsAt: PROBE_AT.map((i) => ({ i, V: triple(chosen, i) })),
          bank: store.state.bank,
          // At the same samples: the frame before banking U, the Frenet normal N, the unit tangent T, the roll (°).
          at: PROBE_AT.map((i) => ({ U: triple(unbanked, i), N: triple(frenetN, i), T: triple(d1, i), deg: store.state.bank ? rolls[i] / DEG : 0 })),
          // What three's computeFrenetFrames was given (our samples and their tangents), when it is shown.
          threeInput: store.state.frame === 'three' ? { closed: threeClosed, points: Array.from(pos), tangents: Array.from(d1) } : null,
          // Both load on first use: a test waits for them.
          ready: (!store.state.bank || rollEditor !== null) && (store.state.frame !== 'three' || threeFrames.module !== null),
          flips: countFlips(chosen, N),
          angleMinusIntegral: worst,
          tauMax,
          length,
          sweeps,
          geometries: [meshes.ribbon.geometry.id, meshes.tube.geometry.id],
          rider: { position: rider.camera.position.toArray(), up: rider.camera.up.toArray() },
          // Where the middle sample (the S-curve's inflection) is drawn in the main view, local CSS px.
          middle: [middle.x, middle.y],
        };
      },
    };
  },
});
