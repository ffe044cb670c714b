import { catmullRom, linearSpline, niceStep, type Spline } from '../../core';
import { Dots } from '../../render/dots';
import { Grid2D } from '../../render/grid';
import { Arrow, Disc } from '../../render/marks';
import type { Scope } from '../../render/scope';
import { ThickLine } from '../../render/thick-line';
import { View } from '../../render/view';
import { button, checkbox, setRichText } from '../../ui/controls';
import { Formula } from '../../ui/formula';
import { HandleLayer } from '../../ui/handles';
import { fill, pick } from '../../ui/i18n';
import { Label } from '../../ui/labels';
import { caption, viewHost, viewTitle, widgetLayout } from '../../ui/layout';
import { ParameterControl } from '../../ui/parameter';
import { Plot } from '../../ui/plot';
import { PointList } from '../../ui/point-list';
import { Slider } from '../../ui/slider';
import { Store } from '../../ui/store';
import { texCell } from '../../ui/tex';
import { bool, int, num, points2, type StateOf } from '../schema';
import { defineWidget } from '../types';
import { STRINGS } from './strings';
import './style.css';

const MAX_KEYS = 12;
const MAX_FPS = 30;
/**
 * Keys one second apart, time = the key index; fps frames per second, so each key interval gets fps − 1
 * inbetweens; the object plays the motion at `time`; `smooth` overlays Catmull-Rom.
 *
 * The default keys are a thrown ball: fast up, slowing at the top, faster down — a non-linear motion whose
 * step distances (4.0, 2.2, 1.0, 2.6, 4.5 per second) make the speed jump at every key.
 */
const schema = {
  keys: points2(
    [
      [-4.6, -2.4],
      [-3, 1.3],
      [-1.2, 2.6],
      [-0.2, 2.7],
      [2, 1.3],
      [4.6, -2.4],
    ],
    { minCount: 2, maxCount: MAX_KEYS, min: -50, max: 50 },
  ),
  fps: int(6, 1, MAX_FPS),
  time: num(1.6, { min: 0, max: MAX_KEYS - 1 }),
  smooth: bool(false),
};

type LinearState = StateOf<typeof schema>;

const SMOOTH_SAMPLES = 321;
const SPEED_SAMPLES = 241;
const MAX_FRAMES = (MAX_KEYS - 1) * MAX_FPS + 1;
/** The velocity arrow shows where the object would be this many seconds later at its current velocity. */
const ARROW_SECONDS = 0.5;
const CELLS = ['i', 't1', 't2', 't3', 'ax', 'ay', 'bx', 'by', 'qx', 'qy', 'vx', 'vy', 'speed'] as const;

export default defineWidget({
  id: 'linear',
  schema,
  mount(host, ctx) {
    const { theme, scope } = ctx;
    const s = pick(ctx.lang, STRINGS);
    const initial: LinearState = { ...ctx.initial, time: Math.min(ctx.initial.time, ctx.initial.keys.length - 1) };
    const store = new Store<LinearState>(initial);
    const areas = widgetLayout(scope, host, 'linear', ['controls', 'main', 'side', 'formula', 'caption']);

    // ---- Keyframe view ------------------------------------------------------------------------------
    const view = new View(scope, ctx.stage, viewHost(areas.main, s.viewTitle), {
      kind: '2d',
      label: s.viewLabel,
      bounds: { xmin: -5.8, xmax: 5.8, ymin: -3.3, ymax: 3.5 },
      panZoom: true,
      wheelZoom: ctx.embed,
      background: theme.background,
    });
    new Grid2D(view, theme);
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
    const keyLabels = Array.from({ length: MAX_KEYS }, (_, i) => new Label(view, `p_{${i}}`, { color: theme.controlPoints[i % theme.controlPoints.length], offset: [12, -16] }));

    // ---- Buffers (allocated once) ---------------------------------------------------------------------
    const keysFlat = new Float64Array(MAX_KEYS * 2);
    const smoothSamples = new Float64Array(SMOOTH_SAMPLES * 2);
    const frames = new Float64Array(MAX_FRAMES * 2);
    const smoothFrames = new Float64Array(MAX_FRAMES * 2);
    const stepXs = new Float64Array(2 * (MAX_KEYS - 1));
    const stepYs = new Float64Array(2 * (MAX_KEYS - 1));
    const smoothSpeeds = new Float64Array(SPEED_SAMPLES);
    const segmentSpeeds = new Float64Array(MAX_KEYS - 1);
    const q = [0, 0];
    const v = [0, 0];
    const tip = [0, 0];
    const qs = [0, 0];
    const vs = [0, 0];
    const cursorValues = new Float64Array(2);
    let lin: Spline = linearSpline(store.state.keys);
    let smooth: Spline = catmullRom(store.state.keys);
    let keyCount = 0;
    let frameCount = 0;
    let speedTop = 0;

    // ---- Controls -----------------------------------------------------------------------------------
    // The time control spans the keys (0 … n − 1 s): rebuilt in its own slot when the key count changes.
    const paramHost = scope.element(areas.controls, 'div', 'ib-linear-param');
    let paramScope: Scope = scope.child();
    let param!: ParameterControl;
    let paramFor = '';
    /** The time control for n keys (the deck's next / prev step half a second). */
    function buildParam(n: number): void {
      if (paramFor === `${n}`) return;
      paramFor = `${n}`;
      paramScope.dispose();
      paramScope = scope.child();
      param = new ParameterControl(paramScope, paramHost, {
        tex: '\\text{time}',
        label: s.timeLabel,
        playLabel: s.play,
        min: 0,
        max: n - 1,
        step: 0.01,
        digits: 2,
        deckStep: 0.5,
        // Real time: one second of the animation per second.
        duration: n - 1,
        get: () => store.state.time,
        set: (time) => store.set({ time }),
        testMode: ctx.testMode,
        lang: ctx.lang,
      });
    }
    const fpsSlider = new Slider(scope, areas.controls, {
      tex: s.fpsTex,
      label: s.fpsLabel,
      min: 1,
      max: MAX_FPS,
      step: 1,
      value: store.state.fps,
      digits: 0,
      onInput: (fps) => store.set({ fps }),
    });
    const smoothToggle = checkbox(scope, areas.controls, s.smooth, store.state.smooth, (on) => store.set({ smooth: on }));
    const handles = new HandleLayer(view, theme);
    const list = new PointList(view, handles, {
      name: 'p',
      label: (i) => fill(s.key, { i }),
      color: (i) => theme.controlPoints[i % theme.controlPoints.length],
      minCount: 2,
      maxCount: MAX_KEYS,
      // A new key joins the motion where it is nearest: keys stay in time order along the path.
      insert: 'nearest',
      get: () => store.state.keys,
      set: (keys) => {
        const time = Math.min(store.state.time, keys.length - 1);
        store.set(time === store.state.time ? { keys } : { keys, time });
      },
      buttonHost: areas.controls,
      lang: ctx.lang,
    });
    button(scope, areas.controls, s.reset, () => store.set(initial), s.resetLabel);

    // ---- Speed plot -----------------------------------------------------------------------------------
    viewTitle(areas.side, s.plotTitle);
    const plot = new Plot(scope, areas.side, {
      label: s.plotLabel,
      xTex: 'time',
      xDomain: [0, store.state.keys.length - 1],
      yDomain: [0, 5],
      series: [
        { tex: "|Q'|_{\\text{lin}}", label: s.speedLinear, color: theme.symbol.q },
        { tex: "|Q'|_{\\text{CR}}", label: s.speedSmooth, color: smoothColor, dashed: true },
      ],
      onScrub: (x) => param.setValue(x),
      lineWidth: theme.auxWidth + 0.5,
      digits: 2,
    });

    // ---- Formula -------------------------------------------------------------------------------------
    const row = (a: string, b: string) => `\\begin{bmatrix} ${texCell(a)} & ${texCell(b)} \\end{bmatrix}`;
    const formula = new Formula(
      scope,
      areas.formula,
      [
        '\\begin{aligned}',
        `Q(t) &= (1 - t)\\,p_i + t\\,p_{i+1}, \\qquad i = ${texCell('i', 0, 0)}, \\quad t = \\text{time} - i = ${texCell('t1')} \\\\[2pt]`,
        `&= (1 - ${texCell('t2')})\\,${row('ax', 'ay')} + ${texCell('t3')}\\,${row('bx', 'by')} = ${row('qx', 'qy')}, \\qquad Q' = p_{i+1} - p_i = ${row('vx', 'vy')}, \\quad |Q'| = ${texCell('speed')}`,
        '\\end{aligned}',
      ].join(' '),
      CELLS,
      { label: s.formulaLabel },
    );

    caption(areas.caption, s.caption);
    const status = scope.element(areas.caption, 'p', 'ib-linear-status');
    status.setAttribute('role', 'status');

    // ---- Linking ---------------------------------------------------------------------------------------
    /** The key interval a time lies in (the last interval includes its end) and the local t. */
    function segmentOf(time: number): [number, number] {
      const i = Math.min(Math.floor(time), keyCount - 2);
      return [i, time - i];
    }

    function update(st: LinearState, prev?: LinearState): void {
      const n = st.keys.length;
      const keysChanged = !prev || prev.keys !== st.keys;
      const countChanged = n !== keyCount;
      if (countChanged) {
        keyCount = n;
        plot.setDomain([0, n - 1], null);
        plot.setMarkers(Array.from({ length: n }, (_, i) => i));
        keyLabels.forEach((l, i) => (l.visible = i < n));
      }
      buildParam(n);
      list.sync();
      if (keysChanged) {
        lin = linearSpline(st.keys);
        smooth = catmullRom(st.keys);
        for (let i = 0; i < n; i++) {
          keysFlat[2 * i] = st.keys[i][0];
          keysFlat[2 * i + 1] = st.keys[i][1];
          keyLabels[i].setPosition(st.keys[i]);
        }
        linearPath.setPoints(keysFlat, n, 2);
        smooth.sampleInto(smoothSamples, SMOOTH_SAMPLES);
        smoothPath.setPoints(smoothSamples, SMOOTH_SAMPLES, 2);
        // Speed: a step per key interval (two points per step, so the jumps are vertical lines), and
        // Catmull-Rom's continuous speed sampled over the whole time.
        let top = 0;
        for (let i = 0; i + 1 < n; i++) {
          const sp = Math.hypot(st.keys[i + 1][0] - st.keys[i][0], st.keys[i + 1][1] - st.keys[i][1]);
          segmentSpeeds[i] = sp;
          stepXs[2 * i] = i;
          stepXs[2 * i + 1] = i + 1;
          stepYs[2 * i] = sp;
          stepYs[2 * i + 1] = sp;
          top = Math.max(top, sp);
        }
        for (let k = 0; k < SPEED_SAMPLES; k++) {
          smooth.derivative(((n - 1) * k) / (SPEED_SAMPLES - 1), 1, vs);
          smoothSpeeds[k] = Math.hypot(vs[0], vs[1]);
          top = Math.max(top, smoothSpeeds[k]);
        }
        plot.setSeriesData(0, stepXs, stepYs, 2 * (n - 1));
        plot.setSeriesData(1, null, smoothSpeeds, SPEED_SAMPLES);
        // The axis changes only when the largest speed passes a nice step (not on every move of a drag).
        const ceiling = Math.max(1, Math.ceil((top * 1.12) / niceStep(top / 3)) * niceStep(top / 3));
        if (ceiling !== speedTop) {
          speedTop = ceiling;
          plot.setDomain(null, [0, ceiling]);
        }
      }
      if (keysChanged || !prev || prev.fps !== st.fps) {
        // One dot per frame: frame k at time k / fps, the keys included (they are frames too).
        frameCount = (n - 1) * st.fps + 1;
        for (let k = 0; k < frameCount; k++) {
          const time = k / st.fps;
          lin.point(time, q);
          frames[2 * k] = q[0];
          frames[2 * k + 1] = q[1];
          frameDots.setXYZ(k, q[0], q[1]);
          smooth.point(time, qs);
          smoothFrames[2 * k] = qs[0];
          smoothFrames[2 * k + 1] = qs[1];
          smoothDots.setXYZ(k, qs[0], qs[1]);
        }
        frameDots.setCount(frameCount);
        smoothDots.setCount(frameCount);
        const seconds = n - 1;
        setRichText(status, fill(st.fps === 1 ? s.frameSingular : s.frames, { keys: n, seconds, fps: st.fps, frames: frameCount, inbetweens: frameCount - n }));
      }

      // The object at the current time, its velocity, the formula.
      const [i, t] = segmentOf(st.time);
      lin.point(st.time, q);
      lin.derivative(st.time, 1, v);
      object.setPosition(q);
      objectLabel.setPosition(q);
      tip[0] = q[0] + v[0] * ARROW_SECONDS;
      tip[1] = q[1] + v[1] * ARROW_SECONDS;
      velocity.set(q, tip);
      smooth.point(st.time, qs);
      smooth.derivative(st.time, 1, vs);
      smoothObject.setPosition(qs);
      for (const part of [smoothPath, smoothDots, smoothObject]) part.visible = st.smooth;
      plot.setSeriesVisible(1, st.smooth);
      cursorValues[0] = segmentSpeeds[i];
      cursorValues[1] = Math.hypot(vs[0], vs[1]);
      plot.setCursor(st.time, cursorValues);
      formula.set('i', i, 0);
      formula.set('t1', t);
      formula.set('t2', t);
      formula.set('t3', t);
      formula.set('ax', st.keys[i][0]);
      formula.set('ay', st.keys[i][1]);
      formula.set('bx', st.keys[i + 1][0]);
      formula.set('by', st.keys[i + 1][1]);
      formula.set('qx', q[0]);
      formula.set('qy', q[1]);
      formula.set('vx', v[0]);
      formula.set('vy', v[1]);
      formula.set('speed', segmentSpeeds[i]);

      param.sync(st.time);
      fpsSlider.set(st.fps);
      smoothToggle.set(st.smooth);
      view.invalidate();
    }
    update(store.state);
    scope.onDispose(
      store.subscribe((st, prev) => {
        update(st, prev);
        ctx.changed();
      }),
    );

    /** ',' and ';': to the previous or next frame (frame k is at k / fps s), exactly, not rounded to the slider. */
    function stepFrame(direction: 1 | -1): void {
      const st = store.state;
      const k = Math.round(st.time * st.fps) + direction;
      store.set({ time: Math.min(Math.max(k / st.fps, 0), st.keys.length - 1) });
    }

    const pairs = (buf: Float64Array, count: number) => Array.from({ length: count }, (_, k) => [buf[2 * k], buf[2 * k + 1]]);
    return {
      getState: () => store.state,
      setState: (patch) => store.set(patch),
      // The time control is rebuilt with the key count: its actions are looked up when used.
      actions: {
        play: () => param.actions.play(),
        tBack: () => stepFrame(-1),
        tForward: () => stepFrame(1),
        next: () => param.actions.next(),
        prev: () => param.actions.prev(),
        goto: (time: number) => param.actions.goto(time),
        reset: () => param.actions.reset(),
        resetView: () => view.resetView(),
        resetState: () => store.set(initial),
      },
      probe: () => {
        const st = store.state;
        const n = st.keys.length;
        // The velocity just before and just after every inner key, for both motions.
        const jumps = Array.from({ length: Math.max(n - 2, 0) }, (_, j) => {
          const key = j + 1;
          const left = lin.derivative(key - 1e-9, 1);
          const right = lin.derivative(key, 1);
          const sl = smooth.derivative(key - 1e-9, 1);
          const sr = smooth.derivative(key, 1);
          return { key, linear: [left, right], smooth: [sl, sr] };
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
          segment: segmentOf(st.time),
          paramMax: Number(param.slider.input.max),
          speedTop,
        };
      },
    };
  },
});
