import {
  ARM_DEFAULTS,
  INTERPOLATIONS,
  applyToPointInto,
  armPathInto,
  armPoseAtInto,
  frameCount,
  identity,
  keyFrames,
  sampleTrack,
  sampleTrackInto,
  trackEdit,
  trackPolylineInto,
  type Interpolation,
  type Keyframe,
  type Track,
} from '../../core';
import { Dots } from '../../render/dots';
import { ArmFigure } from '../../render/arm-figure';
import { button, checkbox, setRichText } from '../../ui/controls';
import { GestureThrottle } from '../../ui/gesture-throttle';
import { GraphEditor, type GraphChannel, type GraphCommand, type KeyRef } from '../../ui/graph-editor';
import { fill } from '../../ui/i18n';
import { planeView } from '../../ui/figure-view';
import { LazyPart } from '../../ui/lazy-part';
import type { KeyCommands, KeyPanel } from './key-panel';
import { caption, viewTitle, widgetFrame } from '../../ui/layout';
import { Timeline, timelineOnStore } from '../../ui/timeline';
import type { StateOf } from '../schema';
import { defineWidget } from '../types';
import { say, spokenNumber } from '../../ui/spoken';
import { CHANNELS, MAX_FPS, MAX_KEYS, MAX_SECONDS, schema, type ChannelId } from './schema';
import { STRINGS } from './strings';
import './style.css';

/**
 * Keyframing the articulated arm: four channels S.x, S.y, α, β (degrees), each a keyframe track
 * (src/core/keyframes.ts) in the URL in its compact text form. The arm is posed at every frame by
 * sampling the tracks and building it with armPoseInto (the seven steps of the arm widget, all applied);
 * the hand's motion path is one dot per frame. The timeline and the graph editor are shared parts.
 */
const D = ARM_DEFAULTS;
const POLY_POINTS = 480;
const ONION_OFFSETS = [-20, -10, 10, 20];
/** The hand: the far end of the forearm A, in A's model coordinates (where the hammer's head sits). */
const HAND = [D.forearm.xmax - 0.15, (D.forearm.ymin + D.forearm.ymax) / 2];
/** The arm with the hammer's head on its forearm. */
const SHAPES = { ...D, onForearm: [{ xmin: D.forearm.xmax - 0.45, xmax: D.forearm.xmax + 0.05, ymin: 0.05, ymax: 1.95, radius: 0.12 }] };

type KeyframesState = StateOf<typeof schema>;

/** The selected key's channel (the choice field holds one of CHANNELS). */
const chOf = (st: KeyframesState): ChannelId => st.ch as ChannelId;

/** The number of frames of a state's animation. */
const framesOf = (st: KeyframesState) => frameCount(st.seconds, st.fps);

export default defineWidget({
  schema,
  describe(st, lang) {
    const at = (t: Track<number>) => spokenNumber(sampleTrack(t, st.frame), 2);
    return say(STRINGS, lang, 'state', { frame: st.frame, time: spokenNumber(st.frame / st.fps, 2), seconds: spokenNumber(st.seconds, 1), fps: st.fps, sx: at(st.sx), sy: at(st.sy), alpha: at(st.alpha), beta: at(st.beta), keys: st.sx.keys.length + st.sy.keys.length + st.alpha.keys.length + st.beta.keys.length });
  },
  // A link can name keys past the end or a frame outside the animation: the key frames win (the length grows
  // to hold them), the frame is clamped, the selection falls on an existing key.
  normalize(st) {
    const seconds = trackEdit.secondsToHold(Math.max(...CHANNELS.map((c) => st[c].keys[st[c].keys.length - 1].frame)), st.seconds, st.fps, MAX_SECONDS);
    const frame = Math.min(st.frame, frameCount(seconds, st.fps) - 1);
    const key = Math.min(st.key, st[chOf(st)].keys.length - 1);
    return seconds === st.seconds && frame === st.frame && key === st.key ? st : { ...st, seconds, frame, key };
  },
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'keyframes', STRINGS, ['controls', 'main', 'side', 'formula', 'caption']);

    // ---- The arm view --------------------------------------------------------------------------
    const view = planeView(ctx, areas.main, s.viewTitle, s.viewLabel, { xmin: -6.5, xmax: 3.5, ymin: -3.8, ymax: 4.9 });
    const ghostStyle = { fill: null, stroke: theme.symbol.ghost, width: 1.2, renderOrder: 0 };
    const onion = ONION_OFFSETS.map(() => new ArmFigure(view, SHAPES, ghostStyle));
    const pathDots = new Dots(view, 2048, { radius: 1.5, color: theme.symbol.q, renderOrder: 2, outline: false, segments: 8 });
    const keyDots = new Dots(view, 16, { radius: 5, color: theme.symbol.q, hollow: true, renderOrder: 3 });
    const arm = new ArmFigure(view, SHAPES, {
      upperArm: { fill: theme.symbol.upperArm, stroke: theme.symbol.upperArm, width: theme.auxWidth, opacity: 0.55, renderOrder: 4 },
      forearm: { fill: theme.symbol.forearm, stroke: theme.symbol.forearm, width: theme.auxWidth, opacity: 0.65, renderOrder: 5 },
      onForearm: [{ fill: theme.muted, stroke: theme.text, width: theme.auxWidth, opacity: 0.85, renderOrder: 6 }],
    });
    const shoulderDot = new Dots(view, 1, { radius: 5, color: theme.symbol.S, renderOrder: 7 });

    // ---- Sampling: every frame of every channel, into buffers that grow, never shrink -------------
    let frames = framesOf(store.state);
    const samples = {} as Record<ChannelId, Float64Array>;
    let handPath = new Float64Array(0);
    let keyFrameList: number[] = [];
    const poly = new Float64Array(2 * POLY_POINTS);
    const A = identity(3);
    const B = identity(3);
    const hand = [0, 0];

    // The hand's path poses the arm at every frame (1800 by default): under a drag it follows every third
    // move and the end, while the arm at the current frame and the graph follow every move.
    const path = new GestureThrottle(() => {
      // The hand alone, in closed form (no matrices): the same point as the drawn arm's A·h.
      armPathInto(handPath, samples, HAND, frames);
      for (let f = 0; f < frames; f++) pathDots.setXYZ(f, handPath[2 * f], handPath[2 * f + 1], 0);
      pathDots.setCount(frames);
      keyDots.setCount(keyFrameList.length);
      keyFrameList.forEach((f, i) => keyDots.setXYZ(i, handPath[2 * f], handPath[2 * f + 1], 0));
      view.invalidate();
    });

    // ---- The graph editor ----------------------------------------------------------------------
    viewTitle(areas.side, s.graphTitle);
    const CHANNEL_SPECS: readonly GraphChannel[] = [
      { id: 'sx', tex: 'S_x', label: s.chSx, color: theme.symbol.S, digits: 2, steps: { normal: 0.1, coarse: 1, fine: 0.01 }, minSpan: 1 },
      { id: 'sy', tex: 'S_y', label: s.chSy, color: theme.symbol.v0, digits: 2, steps: { normal: 0.1, coarse: 1, fine: 0.01 }, minSpan: 1 },
      { id: 'alpha', tex: '\\alpha', label: s.chAlpha, color: theme.symbol.alpha, unit: '°', digits: 1, steps: { normal: 1, coarse: 10, fine: 0.1 }, minSpan: 30 },
      { id: 'beta', tex: '\\beta', label: s.chBeta, color: theme.symbol.beta, unit: '°', digits: 1, steps: { normal: 1, coarse: 10, fine: 0.1 }, minSpan: 30 },
    ];
    /** An edit of channel c's track (null: refused or no change), selecting key `key` of it when given. */
    const edit = (c: ChannelId, track: Track<number> | null, key?: number) => {
      if (track) store.set(key === undefined ? { [c]: track } : { [c]: track, ch: c, key });
    };
    const removeKey = (ci: number, ki: number) => {
      const c = CHANNELS[ci];
      const track = trackEdit.deleteKey(store.state[c], ki);
      ctx.notify(track ? [] : [fill(s.lastKey, { channel: CHANNEL_SPECS[ci].label })]);
      if (track) edit(c, track, Math.min(ki, track.keys.length - 1));
    };
    const LIMITS: readonly (readonly [number, number])[] = [
      [-20, 20],
      [-20, 20],
      [-180, 180],
      [-180, 180],
    ];
    /** The key indices of each channel among `keys`. */
    const byChannel = (keys: readonly KeyRef[]): number[][] => {
      const out: number[][] = CHANNELS.map(() => []);
      for (const r of keys) out[r.channel].push(r.key);
      return out;
    };
    // A drag of a selection: the tracks where it began, and each channel's keys.
    let moveBase: Record<ChannelId, Track<number>> | null = null;
    let moveKeys: number[][] = [];
    /** The view's frames (the curves are sampled there). */
    let viewFrom = 0;
    let viewTo = -1;
    const graph = new GraphEditor(scope, areas.side, {
      lang: ctx.lang,
      label: s.graphLabel,
      channels: CHANNEL_SPECS,
      frames,
      // S within ±20, angles wrapped (their limits ±180 unused).
      onKeyMove: (ci, ki, f, v) => edit(CHANNELS[ci], trackEdit.moveKey(store.state[CHANNELS[ci]], ki, f, v, frames, LIMITS[ci][0], LIMITS[ci][1]), ki),
      onHandleMove: (ci, ki, side, df, dv) => edit(CHANNELS[ci], trackEdit.moveTangent(store.state[CHANNELS[ci]], ki, side, df, dv), ki),
      onKeyDelete: removeKey,
      onKeyFocus: (ci, ki) => store.set({ ch: CHANNELS[ci], key: ki }),
      onScrub: (f) => timeline.setFrame(f),
      onSelectionMove: (keys, df, values, phase) => {
        const st = store.state;
        if (phase === 'start') {
          moveBase = { sx: st.sx, sy: st.sy, alpha: st.alpha, beta: st.beta };
          moveKeys = byChannel(keys);
          return;
        }
        if (!moveBase) return;
        const patch: Partial<KeyframesState> = {};
        for (let ci = 0; ci < CHANNELS.length; ci++) {
          const c = CHANNELS[ci];
          if (moveKeys[ci].length === 0) continue;
          const [min, max] = LIMITS[ci];
          patch[c] = trackEdit.moveKeys(moveBase[c], moveKeys[ci], df, values[ci], frames, min, max) ?? moveBase[c];
        }
        store.set(patch);
      },
      onCommand: (command, keys, dir) => runCommand(command, keys, dir),
      onView: (from, to) => {
        viewFrom = from;
        viewTo = to;
        const st = store.state;
        CHANNELS.forEach((c, ci) => drawChannel(st, c, ci));
      },
    });

    /** The keys a menu or button acts on: the graph's selection, else the selected key; with "all channels", every channel's key on their frames. */
    function targets(): KeyRef[] {
      const st = store.state;
      let refs = graph.selection;
      if (refs.length === 0) {
        const k = st[chOf(st)].keys[st.key];
        if (!k) return [];
        refs = [{ channel: CHANNELS.indexOf(chOf(st)), key: st.key }];
      }
      if (!wholePose.input.checked) return refs;
      const frameSet = new Set(refs.map((r) => st[CHANNELS[r.channel]].keys[r.key]?.frame));
      const out: KeyRef[] = [];
      CHANNELS.forEach((c, channel) => st[c].keys.forEach((k, key) => frameSet.has(k.frame) && out.push({ channel, key })));
      return out;
    }

    /** One edit of every target key (one store change: one undo step). */
    function editEach(keys: readonly KeyRef[], fn: (t: Track<number>, i: number) => Track<number> | null): void {
      const st = store.state;
      const patch: Partial<KeyframesState> = {};
      for (const r of keys) {
        const c = CHANNELS[r.channel];
        patch[c] = fn(patch[c] ?? st[c], r.key) ?? patch[c] ?? st[c];
      }
      store.set(patch);
    }

    function applyMode(keys: readonly KeyRef[], mode: Interpolation): void {
      editEach(keys, (t, i) => trackEdit.setInterpolationAt(t, i, mode));
    }

    // The commands of the selection (handle type, interpolation, easing, delete, copy, paste: V, T, E, Delete,
    // Ctrl+C, Ctrl+V on a focused key) come with the key panel (key-panel.ts): a key has the focus before any of
    // them, which has started the panel's loading; one given before it arrives waits for it.
    let commands: KeyCommands | null = null;
    const waiting: [GraphCommand, readonly KeyRef[], 1 | -1][] = [];
    function runCommand(command: GraphCommand, keys: readonly KeyRef[], dir: 1 | -1): void {
      if (commands) commands.run(command, keys, dir);
      else {
        waiting.push([command, keys, dir]);
        panelPart.request();
      }
    }

    // ---- The key editor: interpolation menu, handle type, easing, TCB, add/delete, onion ----------------
    const editor = scope.element(areas.controls, 'div', 'ib-kf-editor');
    const selectedText = scope.element(editor, 'span', 'ib-kf-selected');
    const modeLabel = scope.element(editor, 'label', 'ib-kf-mode');
    const modeSelect = document.createElement('select');
    modeSelect.setAttribute('aria-label', s.interpolationLabel);
    for (const m of INTERPOLATIONS) modeSelect.appendChild(new Option(s[`mode.${m}`], m));
    modeLabel.append(s.interpolation, modeSelect);
    const wholePose = checkbox(scope, editor, s.wholePose, true, () => undefined);
    modeSelect.addEventListener('change', () => applyMode(targets(), modeSelect.value as Interpolation));
    button(scope, editor, s.frameAll, () => graph.frameAll(), s.frameAllLabel);
    button(scope, editor, s.frameSelected, () => graph.frameSelected(), s.frameSelectedLabel);

    button(scope, editor, s.addKey, addKey, s.addKeyLabel);
    const deleteButton = button(scope, editor, s.deleteKey, () => removeKey(CHANNELS.indexOf(chOf(store.state)), store.state.key), s.deleteKeyLabel);
    // A checkbox on the onion field (not bound-controls' boundCheckbox: that module brings the plot and the point list).
    const onionBox = checkbox(scope, editor, s.onion, store.state.onion, (onion) => store.set({ onion }));
    store.watch(['onion'], (st) => onionBox.set(st.onion));
    button(scope, editor, s.reset, ctx.reset, s.resetLabel);
    // The key panel (key-panel.ts): the handle type and the easing presets at the end of the row (nothing
    // before them moves when they arrive), the Kochanek–Bartels sliders and formula on a row of their own.
    const panelHost = scope.element(editor, 'span', 'ib-kf-panel');
    const tcbHost = scope.element(editor, 'div', 'ib-kf-tcb-row');
    // The key panel loads on first use: a key selected by the user, the key editor touched or focused, or a
    // link that selects a Kochanek–Bartels key (its sliders are the visit's business).
    let panel: KeyPanel | null = null;
    const panelPart = new LazyPart(scope, () => import('./key-panel'), (m) => {
      const cmd = (commands = new m.KeyCommands({
        lang: ctx.lang,
        store,
        notify: ctx.notify,
        frames: () => frames,
        select: (keys) => graph.select(keys),
        channelLabel: (ci) => CHANNEL_SPECS[ci].label,
        lastKey: s.lastKey,
        editEach,
        applyMode,
      }));
      panel = new m.KeyPanel({
        scope,
        lang: ctx.lang,
        host: panelHost,
        tcbHost,
        applyHandleType: (type) => cmd.applyHandleType(targets(), type),
        applyEase: (preset) => cmd.applyEase(targets(), preset),
        selected: () => {
          const st = store.state;
          const c = chOf(st);
          if (!st[c].keys[st.key]) return null;
          return { track: st[c], key: st.key, digits: CHANNEL_SPECS[CHANNELS.indexOf(c)].digits, set: (t) => edit(c, t) };
        },
      });
      for (const w of waiting.splice(0)) cmd.run(...w);
    });
    const wantPanel = () => void panelPart.request();
    for (const el of [editor, areas.side]) {
      el.addEventListener('pointerdown', wantPanel);
      el.addEventListener('focusin', wantPanel);
    }

    /** A key on the current frame in every channel that has none there (and room for one). */
    function addKey(): void {
      const st = store.state;
      const patch: Partial<KeyframesState> = {};
      for (const c of CHANNELS) patch[c] = trackEdit.insertKey(st[c], st.frame, MAX_KEYS) ?? undefined;
      if (CHANNELS.every((c) => !patch[c])) {
        ctx.notify([fill(s.keyExists, { frame: st.frame })]);
        return;
      }
      ctx.notify([]);
      const ch = chOf(st);
      const key = (patch[ch] ?? st[ch]).keys.findIndex((k) => k.frame === st.frame);
      store.set({ ...CHANNELS.reduce((p, c) => (patch[c] ? { ...p, [c]: patch[c] } : p), {}), key });
      graph.focusKey(CHANNELS.indexOf(ch), key);
    }

    // ---- The timeline ---------------------------------------------------------------------------
    const timeline = new Timeline(scope, areas.formula, {
      lang: ctx.lang,
      testMode: ctx.testMode,
      label: s.timelineLabel,
      ...timelineOnStore(store),
      setLength,
      maxSeconds: MAX_SECONDS,
      maxFps: MAX_FPS,
    });

    /** A new length or frame rate: keys keep their place in the animation (their frames scale with the frames). */
    function setLength(seconds: number, fps: number): void {
      const st = store.state;
      const n0 = framesOf(st);
      const n1 = frameCount(seconds, fps);
      if (n1 < 2) return;
      const patch: Partial<KeyframesState> = { seconds, fps, frame: trackEdit.rescaleFrame(st.frame, n0, n1) };
      for (const c of CHANNELS) patch[c] = trackEdit.rescaleTrack(st[c], n0, n1) ?? undefined;
      if (CHANNELS.some((c) => !patch[c])) {
        ctx.notify([fill(s.collide, { frames: n1 })]);
        timeline.sync(frames, keyFrameList); // the fields show the state again
        return;
      }
      ctx.notify([]);
      store.set(patch);
    }

    caption(areas.caption, s.caption);

    // ---- Linking: each part declares the fields it reads -------------------------------------------
    store.watch(['seconds', 'fps'], (st) => {
      frames = framesOf(st);
      if (handPath.length < 2 * frames) {
        for (const c of CHANNELS) samples[c] = new Float64Array(frames);
        handPath = new Float64Array(2 * frames);
      }
      graph.setFrames(frames);
    });
    /** Channel c's lane: its keys with their handles and its curve over the frames shown. */
    function drawChannel(st: KeyframesState, c: ChannelId, ci: number): void {
      const to = viewTo > viewFrom ? Math.min(viewTo, Math.max(frames - 1, 1)) : Math.max(frames - 1, 1);
      const from = viewTo > viewFrom ? Math.min(viewFrom, to - 1) : 0;
      const n = trackPolylineInto(poly, st[c], 0, from, to, POLY_POINTS);
      graph.setChannel(ci, trackEdit.keyHandles(st[c]), poly, n);
    }
    CHANNELS.forEach((c, ci) =>
      store.watch([c, 'seconds', 'fps'], (st) => {
        sampleTrackInto(samples[c], st[c], frames);
        drawChannel(st, c, ci);
      }),
    );
    const TRACKS = [...CHANNELS, 'seconds', 'fps'] as const;
    store.watch(TRACKS, (st) => {
      keyFrameList = keyFrames(CHANNELS.map((c) => st[c]));
      path.request();
    });
    store.watch([...TRACKS, 'frame', 'onion'], (st) => {
      const f = st.frame;
      armPoseAtInto(A, B, samples, f);
      arm.setPose(A, B);
      shoulderDot.setXYZ(0, samples.sx[f], samples.sy[f], 0);
      shoulderDot.setCount(1);
      onion.forEach((g, i) => {
        const g2 = Math.min(Math.max(f + ONION_OFFSETS[i], 0), frames - 1);
        const shown = st.onion && g2 !== f;
        g.visible = shown;
        if (!shown) return;
        armPoseAtInto(A, B, samples, g2);
        g.setPose(A, B);
      });
      graph.setCursor(f);
      view.invalidate();
    });
    store.watch([...TRACKS, 'frame', 'loop', 'speed'], () => timeline.sync(frames, keyFrameList));
    store.watch([...CHANNELS, 'ch', 'key'], (st) => {
      const k: Keyframe<number> | undefined = st[chOf(st)].keys[st.key];
      setRichText(selectedText, k ? fill(s.selected, { channel: `$${CHANNEL_SPECS[CHANNELS.indexOf(chOf(st))].tex}$`, frame: k.frame }) : s.noSelection);
      if (k && modeSelect.value !== k.interpolation) modeSelect.value = k.interpolation;
      if (k?.interpolation === 'tcb') panelPart.request();
      panel?.sync();
      deleteButton.disabled = !k;
    });

    return {
      actions: {
        ...timeline.actions,
        resetView: () => {
          view.resetView();
          graph.frameAll();
        },
      },
      probe: () => {
        const st = store.state;
        const f = st.frame;
        armPoseAtInto(A, B, samples, f);
        applyToPointInto(hand, A, HAND);
        return {
          frames,
          keyFrames: keyFrameList,
          pose: { S: [samples.sx[f], samples.sy[f]], alpha: samples.alpha[f], beta: samples.beta[f] },
          hand: [...hand],
          forearm: arm.forearm.drawnMatrix(),
          path: Array.from(handPath.subarray(0, 2 * frames), (x) => Math.round(x * 1e4) / 1e4),
          dots: pathDots.drawn,
          graphKey: graph.keyPosition(CHANNELS.indexOf(chOf(st)), st.key),
          valueRange: graph.valueRange(CHANNELS.indexOf(chOf(st))),
          valueRanges: CHANNELS.map((_, ci) => graph.valueRange(ci)),
          timeRange: graph.timeRange(),
          selection: graph.selection,
          graphHandles: [graph.handlePosition(CHANNELS.indexOf(chOf(st)), st.key, 'in'), graph.handlePosition(CHANNELS.indexOf(chOf(st)), st.key, 'out')],
          counter: timeline.element.querySelector('.ib-timeline-counter')?.textContent ?? '',
          summary: timeline.element.querySelector('.ib-timeline-summary')?.textContent ?? '',
        };
      },
    };
  },
});
