import { catmullRom, linearSpline, magnitudesInto, segmentOf, stepFrameTime, stepSeriesInto, vec, type Spline } from '../../core';
import { Dots } from '../../render/dots';
import { Arrow, Disc } from '../../render/marks';
import { ThickLine } from '../../render/thick-line';
import { button, setRichText } from '../../ui/controls';
import { alignedFormula } from '../../ui/formula';
import { fill } from '../../ui/i18n';
import { Label } from '../../ui/labels';
import { planeView } from '../../ui/figure-view';
import { caption, statusLine, viewTitle, widgetFrame } from '../../ui/layout';
import { boundCheckbox, boundParameter, boundPointList, boundSlider, boundVisible, parameterPlot } from '../../ui/bound-controls';
import { texCell } from '../../ui/tex';
import { defineWidget } from '../types';
import { say, spokenNumber, spokenPoint, spokenPoints } from '../../ui/spoken';
import { MAX_FPS, MAX_KEYS, schema } from './schema';
import { STRINGS } from './strings';
import './style.css';

const SMOOTH_SAMPLES = 321;
const SPEED_SAMPLES = 241;
const MAX_FRAMES = (MAX_KEYS - 1) * MAX_FPS + 1;
/** The velocity arrow shows where the object would be this many seconds later at its current velocity. */
const ARROW_SECONDS = 0.5;
const CELLS = ['i', 't1', 't2', 't3', 'ax', 'ay', 'bx', 'by', 'qx', 'qy', 'vx', 'vy', 'speed'] as const;

/** Formula cells set as vectors (constants: no array per move). */
const CELLS_AX_AY = ['ax', 'ay'] as const;
const CELLS_BX_BY = ['bx', 'by'] as const;
const CELLS_QX_QY = ['qx', 'qy'] as const;
const CELLS_VX_VY = ['vx', 'vy'] as const;

export default defineWidget({
  schema,
  describe(st, lang) {
    const time = Math.min(st.time, st.keys.length - 1);
    return say(STRINGS, lang, 'state', { n: st.keys.length, keys: spokenPoints(st.keys, (i) => `p${i}`), time: spokenNumber(time), q: spokenPoint(linearSpline(st.keys).point(time, [0, 0])) });
  },
  // The time lies within the keys (n keys: 0 … n − 1 s).
  normalize: (st) => (st.time > st.keys.length - 1 ? { ...st, time: st.keys.length - 1 } : st),
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'linear', STRINGS, ['controls', 'main', 'side', 'formula', 'caption']);

    // ---- Keyframe view ------------------------------------------------------------------------------
    const view = planeView(ctx, areas.main, s.viewTitle, s.viewLabel, { xmin: -5.8, xmax: 5.8, ymin: -3.3, ymax: 3.5 });
    const smoothColor = theme.symbol.beta;
    const frameColor = theme.levels[1];
    const smoothPath = new ThickLine(view, SMOOTH_SAMPLES, { color: smoothColor, width: theme.auxWidth, opacity: 0.85, renderOrder: 1 });
    const linearPath = new ThickLine(view, MAX_KEYS, { color: theme.curve, width: theme.auxWidth + 0.5, renderOrder: 2 });
    const smoothDots = new Dots(view, MAX_FRAMES, { radius: theme.handleRadius * 0.42, color: smoothColor, hollow: true, renderOrder: 8 });
    const frameDots = new Dots(view, MAX_FRAMES, { radius: theme.handleRadius * 0.42, color: frameColor, renderOrder: 10 });
    const velocity = new Arrow(view, theme.symbol.q, theme.auxWidth);
    const smoothObject = new Disc(view, smoothColor, theme.handleRadius * 0.95, { hollow: true });
    const object = new Disc(view, theme.symbol.q, theme.handleRadius * 1.05);
    const objectLabel = new Label(view, 'Q(t)', { color: theme.symbol.q, offset: [14, 18] });

    // ---- Buffers (allocated once) ---------------------------------------------------------------------
    const keysFlat = new Float64Array(MAX_KEYS * 2);
    const smoothSamples = new Float64Array(SMOOTH_SAMPLES * 2);
    const frames = new Float64Array(MAX_FRAMES * 2);
    const smoothFrames = new Float64Array(MAX_FRAMES * 2);
    const stepXs = new Float64Array(2 * (MAX_KEYS - 1));
    const stepYs = new Float64Array(2 * (MAX_KEYS - 1));
    const smoothVelocities = new Float64Array(SPEED_SAMPLES * 2);
    const smoothSpeeds = new Float64Array(SPEED_SAMPLES);
    const segmentSpeeds = new Float64Array(MAX_KEYS - 1);
    const q = [0, 0];
    const v = [0, 0];
    const tip = [0, 0];
    const qs = [0, 0];
    const vs = [0, 0];
    const seg = [0, 0];
    const cursorValues = new Float64Array(2);
    let lin: Spline = linearSpline(store.state.keys);
    let smooth: Spline = catmullRom(store.state.keys);
    let frameCount = 0;
    let keyCount = 0;

    // ---- Controls: the time control spans the keys (0 … n − 1 s; the deck's next / prev step half a second) -----
    const param = boundParameter(ctx, scope.element(areas.controls, 'div', 'ib-linear-param'), 'time', {
      tex: '\\text{time}',
      label: s.timeLabel,
      playLabel: s.play,
      min: 0,
      max: store.state.keys.length - 1,
      step: 0.01,
      digits: 2,
      deckStep: 0.5,
      // Real time: one second of the animation per second.
      duration: store.state.keys.length - 1,
    });
    boundSlider(ctx, areas.controls, 'fps', {
      tex: s.fpsTex,
      label: s.fpsLabel,
      min: 1,
      max: MAX_FPS,
      step: 1,
      digits: 0,
    });
    boundCheckbox(ctx, areas.controls, 'smooth', s.smooth);
    boundPointList(ctx, view, 'keys', {
      counts: schema.keys,
      name: 'p',
      label: (i) => fill(s.key, { i }),
      // A new key joins the motion where it is nearest: keys stay in time order along the path.
      insert: 'nearest',
      tex: (i) => `p_{${i}}`,
      buttonHost: areas.controls,
    });
    button(scope, areas.controls, s.reset, ctx.reset, s.resetLabel);

    // ---- Speed plot -----------------------------------------------------------------------------------
    viewTitle(areas.side, s.plotTitle);
    const plot = parameterPlot(ctx, areas.side, param, {
      label: s.plotLabel,
      xTex: 'time',
      xDomain: [0, store.state.keys.length - 1],
      yDomain: [0, 5],
      yRange: { fromZero: true, minSpan: 1 },
      series: [
        { tex: "|Q'|_{\\text{lin}}", label: s.speedLinear, color: theme.symbol.q },
        { tex: "|Q'|_{\\text{CR}}", label: s.speedSmooth, color: smoothColor, dashed: true },
      ],
      lineWidth: theme.auxWidth + 0.5,
      digits: 2,
    });

    // ---- Formula -------------------------------------------------------------------------------------
    const row = (a: string, b: string) => `\\begin{bmatrix} ${texCell(a)} & ${texCell(b)} \\end{bmatrix}`;
    const formula = alignedFormula(scope, areas.formula, CELLS, { label: s.formulaLabel }, [
      `Q(t) &= (1 - t)\\,p_i + t\\,p_{i+1}, \\qquad i = ${texCell('i', 0, 0)}, \\quad t = \\text{time} - i = ${texCell('t1')} \\\\[2pt]`,
      `&= (1 - ${texCell('t2')})\\,${row('ax', 'ay')} + ${texCell('t3')}\\,${row('bx', 'by')} = ${row('qx', 'qy')}, \\qquad Q' = p_{i+1} - p_i = ${row('vx', 'vy')}, \\quad |Q'| = ${texCell('speed')}`,
    ]);

    caption(areas.caption, s.caption);
    const status = statusLine(scope, areas.caption, 'ib-linear-status');

    // ---- Linking: each part declares the fields it reads ----------------------------------------------
    store.watch(['keys'], (st) => {
      const n = st.keys.length;
      if (n !== keyCount) {
        // The time spans the keys: 0 … n − 1 s, a marker at each key.
        keyCount = n;
        param.setRange(0, n - 1, n - 1);
        plot.setDomain([0, n - 1], null);
        plot.setMarkers(Array.from({ length: n }, (_, i) => i));
      }
      lin = linearSpline(st.keys);
      smooth = catmullRom(st.keys);
      for (let i = 0; i < n; i++) {
        keysFlat.set(st.keys[i], 2 * i);
        if (i + 1 < n) segmentSpeeds[i] = vec.distance(st.keys[i], st.keys[i + 1]);
      }
      linearPath.setPoints(keysFlat, n, 2);
      smoothPath.setPoints(smooth.sampleInto(smoothSamples, SMOOTH_SAMPLES), SMOOTH_SAMPLES, 2);
      // Speed: a step per key interval (its jumps vertical), and Catmull-Rom's continuous speed over the whole time.
      plot.setSeriesData(0, stepXs, stepYs, stepSeriesInto(stepXs, stepYs, segmentSpeeds, n - 1));
      plot.setSeriesData(1, null, magnitudesInto(smoothSpeeds, smooth.sampleInto(smoothVelocities, SPEED_SAMPLES, 1), SPEED_SAMPLES), SPEED_SAMPLES);
    });
    store.watch(['keys', 'fps'], (st) => {
      // One dot per frame: frame k at time k / fps, evenly spaced over the keys' time (the keys are frames too).
      const n = st.keys.length;
      frameCount = (n - 1) * st.fps + 1;
      lin.sampleInto(frames, frameCount);
      smooth.sampleInto(smoothFrames, frameCount);
      for (let k = 0; k < frameCount; k++) {
        frameDots.setXYZ(k, frames[2 * k], frames[2 * k + 1]);
        smoothDots.setXYZ(k, smoothFrames[2 * k], smoothFrames[2 * k + 1]);
      }
      frameDots.setCount(frameCount);
      smoothDots.setCount(frameCount);
      const counts = { keys: n, seconds: n - 1, fps: st.fps, frames: frameCount, inbetweens: frameCount - n };
      setRichText(status, fill(st.fps === 1 ? s.frameSingular : s.frames, counts));
    });
    boundVisible(ctx, view, 'smooth', [smoothPath, smoothDots, smoothObject]);
    store.watch(['smooth'], (st) => plot.setSeriesVisible(1, st.smooth));
    store.watch(['keys', 'fps', 'time'], (st) => {
      // The object at the current time, its velocity, the formula.
      const [i, t] = segmentOf(seg, st.time, st.keys.length - 1);
      lin.point(st.time, q);
      lin.derivative(st.time, 1, v);
      object.setPosition(q);
      objectLabel.setPosition(q);
      velocity.set(q, vec.scaleAndAdd(tip, q, v, ARROW_SECONDS));
      smooth.point(st.time, qs);
      smooth.derivative(st.time, 1, vs);
      smoothObject.setPosition(qs);
      cursorValues[0] = segmentSpeeds[i];
      cursorValues[1] = vec.length(vs);
      plot.setCursor(st.time, cursorValues);
      formula.set('i', i, 0);
      for (let c = 1; c <= 3; c++) formula.set(CELLS[c], t); // t1, t2, t3
      formula.setVector(CELLS_AX_AY, st.keys[i]);
      formula.setVector(CELLS_BX_BY, st.keys[i + 1]);
      formula.setVector(CELLS_QX_QY, q);
      formula.setVector(CELLS_VX_VY, v);
      formula.set('speed', segmentSpeeds[i]);
      view.invalidate();
    });

    /** ',' and ';': to the previous or next frame (frame k is at k / fps s), exactly, not rounded to the slider. */
    const stepFrame = (direction: 1 | -1) => store.set({ time: stepFrameTime(store.state.time, store.state.fps, direction, store.state.keys.length - 1) });
    const pairs = (buf: Float64Array, count: number) => Array.from({ length: count }, (_, k) => [buf[2 * k], buf[2 * k + 1]]);
    return {
      actions: { ...param.actions, tBack: () => stepFrame(-1), tForward: () => stepFrame(1), resetView: () => view.resetView() },
      probe: () => {
        const st = store.state;
        const n = st.keys.length;
        // The velocity just before and just after every inner key, for both motions.
        const jumps = Array.from({ length: Math.max(n - 2, 0) }, (_, j) => {
          const key = j + 1;
          const before = key - 1e-9;
          return { key, linear: [lin.derivative(before, 1), lin.derivative(key, 1)], smooth: [smooth.derivative(before, 1), smooth.derivative(key, 1)] };
        });
        return {
          keys: st.keys.map((p) => [...p]),
          frameCount,
          framesDrawn: frameDots.drawn,
          frames: pairs(frames, frameCount),
          smoothFrames: pairs(smoothFrames, frameCount),
          smoothShown: st.smooth,
          segmentSpeeds: Array.from(segmentSpeeds.subarray(0, n - 1)),
          jumps,
          object: [...q],
          velocity: [...v],
          segment: segmentOf([0, 0], st.time, n - 1),
          paramMax: Number(param.slider.input.max),
          speedTop: plot.domain.y[1],
        };
      },
    };
  },
});
