import { EASINGS, arcLength, bezierPath, catmullRom, headingAt, pathTiming, type ArcLength, type EasingName, type PathTiming, type Spline, type TimingKind } from '../../core';
import type { Scope } from '../../render/scope';
import { Dots } from '../../render/dots';
import { OrientedGlyph } from '../../render/glyph';
import { ThickLine } from '../../render/thick-line';
import { button, setHidden, setRichText } from '../../ui/controls';
import { Formula } from '../../ui/formula';
import { GestureThrottle } from '../../ui/gesture-throttle';
import { fill } from '../../ui/i18n';
import { planeView } from '../../ui/figure-view';
import { caption, viewTitle, widgetFrame } from '../../ui/layout';
import { boundCheckbox, boundChoice, boundParameter, boundPointList, parameterPlot } from '../../ui/bound-controls';
import { texCell } from '../../ui/tex';
import { defineWidget } from '../types';
import { plainText } from '../../ui/announce';
import { say, spokenNumber, spokenPoints } from '../../ui/spoken';
import { FPS, MAX_POINTS, PROFILES, SECONDS, TIMINGS, schema, type TimingId } from './schema';
import { STRINGS } from './strings';
import './style.css';

const FRAMES = SECONDS * FPS;
/** A dot every 4 frames (7.5 per second): 31 dots from frame 0 to frame 120. */
const DOT_EVERY = 4;
const DOTS = FRAMES / DOT_EVERY + 1;
/** Curve samples per segment (the most segments: Catmull-Rom through 12 points has 11). */
const PER_SEGMENT = 48;
const MAX_SAMPLES = PER_SEGMENT * (MAX_POINTS - 1) + 1;
const KIND: Record<TimingId, TimingKind> = { t: 'parameter', arc: 'arc-length', ease: 'eased' };
/** The profiles as the core writes them (src/core/easing.ts). */
const EASE_TEX: Record<EasingName, string> = {
  linear: '\\tau',
  smoothstep: '3\\tau^2 - 2\\tau^3',
  cubic: '\\begin{cases} 4\\tau^3 & \\tau < \\frac12 \\\\ 1 - 4(1 - \\tau)^3 & \\tau \\ge \\frac12 \\end{cases}',
  sine: '\\tfrac12 (1 - \\cos \\pi\\tau)',
};

export default defineWidget({
  schema,
  describe(st, lang) {
    const s = STRINGS[lang];
    const timing = { t: s.timingT, arc: s.timingArc, ease: s.timingEase }[st.timing as TimingId];
    const ease = st.timing === 'ease' ? ` (${{ smoothstep: s.easeSmoothstep, cubic: s.easeCubic, sine: s.easeSine }[st.ease as (typeof PROFILES)[number]]})` : '';
    return plainText(say(STRINGS, lang, 'state', { curve: st.curve === 'bezier' ? s.bezier : s.catmullRom, n: st.points.length, points: spokenPoints(st.points, (i) => `P${i}`), timing, ease, time: spokenNumber(st.time, 2), total: SECONDS }));
  },
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'motion', STRINGS, ['controls', 'main', 'side', 'formula', 'caption']);
    /** One colour per timing: the dots, the plot's series and the formula's highlight. */
    const timingColor: Record<TimingId, string> = { t: theme.symbol.q, arc: theme.symbol.p0, ease: theme.symbol.v1 };
    const timingLabel: Record<TimingId, string> = { t: s.timingT, arc: s.timingArc, ease: s.timingEase };
    const easeLabel: Record<EasingName, string> = { linear: '', smoothstep: s.easeSmoothstep, cubic: s.easeCubic, sine: s.easeSine };
    const seriesTex: Record<TimingId, string> = { t: s.seriesT, arc: s.seriesArc, ease: s.seriesEase };
    const seriesLabel: Record<TimingId, string> = { t: s.seriesLabelT, arc: s.seriesLabelArc, ease: s.seriesLabelEase };
    const formulaLabel: Record<TimingId, string> = { t: s.formulaT, arc: s.formulaArc, ease: s.formulaEase };

    // ---- Path view --------------------------------------------------------------------------------
    const view = planeView(ctx, areas.main, s.viewTitle, s.viewLabel, { xmin: -6.5, xmax: 6.5, ymin: -3.4, ymax: 3.4 });
    const polygon = new ThickLine(view, MAX_POINTS, { color: theme.symbol.ghost, width: theme.auxWidth - 0.5, renderOrder: 1 });
    const path = new ThickLine(view, MAX_SAMPLES, { color: theme.curve, width: theme.curveWidth, renderOrder: 2 });
    const dots = new Dots(view, DOTS, { radius: theme.handleRadius * 0.5, color: timingColor.t, renderOrder: 9 });
    const glyph = new OrientedGlyph(view, theme.symbol.q, 34);

    // ---- State derived from the points (rebuilt per drag; the queries allocate nothing) ---------------
    let spline: Spline = catmullRom(store.state.points);
    let arc: ArcLength = arcLength(spline);
    const timings = {} as Record<TimingId, PathTiming>;
    const samples = new Float64Array(MAX_SAMPLES * 2);
    const dotU = new Float64Array(DOTS);
    const q = [0, 0];
    let heading = 0;
    let u = 0;

    // ---- Controls -----------------------------------------------------------------------------------
    const param = boundParameter(ctx, areas.controls, 'time', {
      tex: '\\text{time}',
      label: s.timeLabel,
      playLabel: s.play,
      min: 0,
      max: SECONDS,
      step: 1 / FPS,
      digits: 2,
      duration: SECONDS, // real time: one second of animation per second
      keyStep: 1 / FPS, // ',' and ';' step one frame
      deckStep: DOT_EVERY / FPS,
      nudgeSteps: { normal: 1 / FPS, coarse: 10 / FPS, fine: 1 / FPS },
      loopField: 'loop',
    });
    const frameOut = scope.element(areas.controls, 'output', 'ib-motion-frame');
    boundCheckbox(ctx, areas.controls, 'loop', s.loop);
    boundChoice(ctx, areas.controls, 'timing', { legend: s.timingLegend, values: TIMINGS, labels: timingLabel });
    const easeChoice = boundChoice(ctx, areas.controls, 'ease', { legend: s.easeLegend, values: PROFILES, labels: easeLabel });
    boundChoice(ctx, areas.controls, 'curve', {
      legend: s.curveLegend,
      values: ['catmull-rom', 'bezier'],
      labels: { 'catmull-rom': s.catmullRom, bezier: s.bezier },
    });
    boundPointList(ctx, view, 'points', {
      counts: schema.points,
      label: (i) => fill(s.point, { i }),
      insert: 'nearest',
      tex: (i) => `P_{${i}}`,
      buttonHost: areas.controls,
    });
    button(scope, areas.controls, s.reset, ctx.reset, s.resetLabel);

    // ---- Speed plot: the y axis ranges itself (core's niceRange) --------------------------------------
    viewTitle(areas.side, s.plotTitle);
    const plot = parameterPlot(ctx, areas.side, param, {
      label: s.plotLabel,
      xTex: s.plotAxis,
      xDomain: [0, SECONDS],
      yDomain: [0, 10],
      yRange: { fromZero: true },
      series: TIMINGS.map((id) => ({ tex: seriesTex[id], label: seriesLabel[id], color: timingColor[id] })),
      lineWidth: theme.auxWidth + 0.5,
      digits: 2,
    });
    /** Each timing's speed over the animation's time (units per second), made once. */
    const speedOf = TIMINGS.map((id) => (time: number) => timings[id].speedAt(time / SECONDS) / SECONDS);
    const cursorSpeeds = new Float64Array(3);
    // The plot and the formula's numbers are DOM: under a drag they follow every third move and its end.
    const speedPlot = new GestureThrottle(() => {
      for (let i = 0; i < TIMINGS.length; i++) plot.setSeriesFunction(i, speedOf[i]);
    });

    // ---- Formula (typeset per timing, numbers live) ---------------------------------------------------
    const formulaHost = scope.element(areas.formula, 'div', 'ib-motion-formula');
    let formulaScope: Scope = scope.child();
    let formula!: Formula;
    /** The live cells of the current timing's line (the others have none of L, e or n). */
    let cells = new Set<string>();
    const put = (name: string, value: number, digits = 2) => {
      if (cells.has(name)) formula.set(name, value, digits);
    };
    function buildFormula(timing: TimingId, ease: EasingName): void {
      formulaScope.dispose();
      formulaScope = scope.child();
      const frame = `\\tau = f / ${FRAMES} = ${texCell('f', 0, 0)} / ${FRAMES} = ${texCell('tau', 0, 3)}`;
      const point = `\\mathbf{Q}(t) = \\begin{bmatrix} ${texCell('qx')} & ${texCell('qy')} \\end{bmatrix}`;
      let tex: string;
      let names: string[];
      if (timing === 't') {
        tex = `${frame} \\qquad t = n\\,\\tau = ${texCell('n', 0, 0)} \\cdot \\tau = ${texCell('t', 0, 3)} \\qquad s(t) = ${texCell('s')} \\qquad ${point}`;
        names = ['f', 'tau', 'n', 't', 's', 'qx', 'qy'];
      } else if (timing === 'arc') {
        tex = `${frame} \\qquad s = L\\,\\tau = ${texCell('L')} \\cdot \\tau = ${texCell('s')} \\qquad t = s^{-1}(s) = ${texCell('t', 0, 3)} \\qquad ${point}`;
        names = ['f', 'tau', 'L', 's', 't', 'qx', 'qy'];
      } else {
        tex = `\\begin{gathered} ${frame} \\qquad e(\\tau) = ${EASE_TEX[ease]} = ${texCell('e', 0, 3)} \\\\[3pt] s = L\\,e(\\tau) = ${texCell('L')} \\cdot e(\\tau) = ${texCell('s')} \\qquad t = s^{-1}(s) = ${texCell('t', 0, 3)} \\qquad ${point} \\end{gathered}`;
        names = ['f', 'tau', 'e', 'L', 's', 't', 'qx', 'qy'];
      }
      formula = new Formula(formulaScope, formulaHost, tex, names, { label: formulaLabel[timing] });
      cells = new Set(names);
    }

    const { warning } = caption(areas.caption, s.caption);

    // ---- Linking: each part declares the fields it reads ----------------------------------------------
    const PATH = ['points', 'curve', 'ease'] as const;
    store.watch(PATH, (st) => {
      spline = st.curve === 'bezier' ? bezierPath(st.points) : catmullRom(st.points);
      arc = arcLength(spline);
      const easing = EASINGS[st.ease as (typeof PROFILES)[number]];
      for (const id of TIMINGS) timings[id] = pathTiming(spline, KIND[id], { arcLength: arc, easing });
      const bezier = st.curve === 'bezier';
      polygon.visible = bezier;
      if (bezier) {
        for (let i = 0; i < st.points.length; i++) samples.set(st.points[i], 2 * i);
        polygon.setPoints(samples, st.points.length, 2);
      }
      const count = PER_SEGMENT * spline.segmentCount + 1;
      path.setPoints(spline.sampleInto(samples, count), count, 2);
      const short = (st.points.length - 1) % 3;
      setRichText(warning, arc.length < 1e-9 ? s.noLength : bezier && short !== 0 ? fill(s.shortLast, { k: short === 1 ? s.line : s.quadratic }) : '');
      speedPlot.request();
    });
    let shownMarkers = -1;
    store.watch([...PATH, 'timing'], (st) => {
      const timing = timings[st.timing as TimingId];
      for (let k = 0; k < DOTS; k++) {
        dotU[k] = timing.parameterAt(k / (DOTS - 1));
        spline.point(dotU[k], q);
        dots.setXYZ(k, q[0], q[1]);
      }
      dots.setCount(DOTS);
      // Under t as time every segment takes the same time: the joints are at equal times (redrawn only
      // when they change, not per drag move).
      const n = spline.segmentCount;
      const markers = st.timing === 't' ? n : 0;
      if (markers !== shownMarkers) {
        shownMarkers = markers;
        plot.setMarkers(Array.from({ length: Math.max(markers - 1, 0) }, (_, i) => ((i + 1) * SECONDS) / n));
      }
    });
    store.watch(['timing', 'ease'], (st) => {
      const c = timingColor[st.timing as TimingId];
      for (let k = 0; k < DOTS; k++) dots.setColor(k, c);
      plot.emphasize(TIMINGS.indexOf(st.timing as TimingId));
      buildFormula(st.timing as TimingId, st.ease as EasingName);
      setHidden(easeChoice.element, st.timing !== 'ease');
    });

    const readout = new GestureThrottle(() => {
      const st = store.state;
      const tau = st.time / SECONDS;
      for (let i = 0; i < TIMINGS.length; i++) cursorSpeeds[i] = speedOf[i](st.time);
      plot.setCursor(st.time, cursorSpeeds);
      put('f', Math.round(st.time * FPS), 0);
      put('tau', tau, 3);
      put('n', spline.segmentCount, 0);
      put('L', arc.length);
      put('e', EASINGS[st.ease as (typeof PROFILES)[number]].value(tau), 3);
      put('s', timings[st.timing as TimingId].distanceAt(tau));
      put('t', u, 3);
      put('qx', q[0]);
      put('qy', q[1]);
    });
    store.watch([...PATH, 'timing', 'time'], (st) => {
      // The object at the current time.
      u = timings[st.timing as TimingId].parameterAt(st.time / SECONDS);
      spline.point(u, q);
      heading = headingAt(spline, u, heading);
      glyph.setPose(q, heading);
      const frameText = fill(s.frame, { f: Math.round(st.time * FPS), n: FRAMES });
      if (frameOut.textContent !== frameText) frameOut.textContent = frameText;
      readout.request();
      view.invalidate();
    });

    return {
      actions: { ...param.actions, goto: (frame: number) => param.setValue(frame / FPS), resetView: () => view.resetView() },
      probe: () => {
        // Test mode only: the drawn path densely at equal steps of u, and where the dots sit.
        const count = 256 * spline.segmentCount + 1;
        return {
          segments: spline.segmentCount,
          length: arc.length,
          path: Array.from(spline.sampleInto(new Float64Array(2 * count), count)),
          dotParameters: Array.from(dotU),
          dots: Array.from(dotU, (du) => spline.point(du)),
          object: { position: [...q], heading, u },
          frame: Math.round(store.state.time * FPS),
          dotCount: dots.drawn,
        };
      },
    };
  },
});
