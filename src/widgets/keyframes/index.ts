import {
  ARM_DEFAULTS,
  INTERPOLATIONS,
  applyToPointInto,
  armPointInto,
  armPoseInto,
  bezierHandlesInto,
  formatTrack,
  frameCount,
  identity,
  keyFrames,
  parseTrack,
  sampleTrack,
  sampleTrackInto,
  segmentSlopesInto,
  trackPolylineInto,
  type Interpolation,
  type Keyframe,
  type Track,
} from '../../core';
import { Dots } from '../../render/dots';
import { Grid2D } from '../../render/grid';
import { Piece2D } from '../../render/piece2d';
import { View } from '../../render/view';
import { button, checkbox, numberField, setRichText, type NumberField } from '../../ui/controls';
import { GestureThrottle } from '../../ui/gesture-throttle';
import { GraphEditor, type GraphChannel, type GraphKey } from '../../ui/graph-editor';
import { fill, pick } from '../../ui/i18n';
import { caption, viewHost, viewTitle, widgetLayout } from '../../ui/layout';
import { Store } from '../../ui/store';
import { TIMELINE_SPEEDS, Timeline, type TimelineSpeed } from '../../ui/timeline';
import { bool, choice, coded, int, num, type StateOf } from '../schema';
import { defineWidget } from '../types';
import { STRINGS } from './strings';
import './style.css';

/**
 * Keyframing the articulated arm: four channels S.x, S.y, α, β (degrees), each a keyframe track
 * (src/core/keyframes.ts) in the URL in its compact text form. The arm is posed at every frame by
 * sampling the tracks and building it with armPoseInto (the seven steps of the arm widget, all applied);
 * the hand's motion path is one dot per frame. The timeline and the graph editor are shared parts.
 */
const D = ARM_DEFAULTS;
const MAX_SECONDS = 120;
const MAX_FPS = 60;
const MAX_FRAMES = MAX_SECONDS * MAX_FPS;
const MAX_KEYS = 40;
const RAD = Math.PI / 180;
const POLY_POINTS = 480;
const ONION_OFFSETS = [-20, -10, 10, 20];
/** The hand: the far end of the forearm A, in A's model coordinates (where the hammer's head sits). */
const HAND = [D.forearm.xmax - 0.15, (D.forearm.ymin + D.forearm.ymax) / 2];
const HEAD = { xmin: D.forearm.xmax - 0.45, xmax: D.forearm.xmax + 0.05, ymin: 0.05, ymax: 1.95, radius: 0.12 };

type ChannelId = 'sx' | 'sy' | 'alpha' | 'beta';
const CHANNELS: readonly ChannelId[] = ['sx', 'sy', 'alpha', 'beta'];

/** The slide's six keys over 1800 frames: rest, raise, strike, raise, strike, rest — the arm as a hammer. */
const KEY_FRAMES = [0, 360, 720, 1080, 1440, 1799];
const MODES: readonly Interpolation[] = ['linear', 'catmull-rom', 'bezier', 'hermite', 'tcb', 'catmull-rom'];
const POSES: Readonly<Record<ChannelId, readonly number[]>> = {
  sx: [-3.5, -3.8, -3.1, -3.8, -3.1, -3.5],
  sy: [0.2, 0.4, 0, 0.4, 0, 0.2],
  alpha: [40, 110, 5, 115, 0, 40],
  beta: [0, -45, 30, -50, 35, 0],
};

function defaultTrack(id: ChannelId): Track<number> {
  const keys = KEY_FRAMES.map((frame, i): Keyframe<number> => {
    const k: Keyframe<number> = { frame, value: POSES[id][i], interpolation: MODES[i] };
    return MODES[i] === 'tcb' ? { ...k, tension: 0.5, continuity: 0, bias: 0 } : k;
  });
  return id === 'alpha' || id === 'beta' ? { keys, period: 360 } : { keys };
}

function trackField(id: ChannelId) {
  const angle = id === 'alpha' || id === 'beta';
  const limits = angle ? { period: 360, maxKeys: MAX_KEYS, maxFrame: MAX_FRAMES - 1, min: -180, max: 180 } : { maxKeys: MAX_KEYS, maxFrame: MAX_FRAMES - 1, min: -20, max: 20 };
  return coded<Track<number>>(defaultTrack(id), {
    parse: (raw) => {
      const r = parseTrack(raw, limits);
      return 'track' in r ? { value: r.track } : { problem: r.problem };
    },
    format: (t) => formatTrack(t),
    fallback: 'the default animation',
  });
}

const schema = {
  sx: trackField('sx'),
  sy: trackField('sy'),
  alpha: trackField('alpha'),
  beta: trackField('beta'),
  frame: int(437, 0, MAX_FRAMES - 1),
  seconds: num(60, { min: 1, max: MAX_SECONDS, digits: 1 }),
  fps: int(30, 1, MAX_FPS),
  loop: bool(true),
  speed: choice(TIMELINE_SPEEDS, '1'),
  onion: bool(false),
  /** The selected key: its channel and index. */
  ch: choice(CHANNELS, 'alpha'),
  key: int(1, 0, MAX_KEYS - 1),
};

type KeyframesState = StateOf<typeof schema>;

/** The selected key's channel (the choice field holds one of CHANNELS). */
const chOf = (st: KeyframesState): ChannelId => st.ch as ChannelId;

/** A track with one key replaced (keys stay immutable: the store compares by identity). */
function withKey(t: Track<number>, i: number, key: Keyframe<number>): Track<number> {
  const keys = t.keys.slice();
  keys[i] = key;
  return { ...t, keys };
}

function wrapDeg(d: number): number {
  const w = ((((d + 180) % 360) + 360) % 360) - 180;
  return w === -180 ? 180 : w;
}

export default defineWidget({
  id: 'keyframes',
  schema,
  mount(host, ctx) {
    const { theme, scope } = ctx;
    const s = pick(ctx.lang, STRINGS);
    const framesOf = (st: KeyframesState) => frameCount(st.seconds, st.fps);
    const coherent = (st: KeyframesState): KeyframesState => {
      // A URL can name keys past the end or a frame outside the animation: the key frames win (the length
      // grows to hold them), the frame is clamped, the selection falls on an existing key.
      let st2 = st;
      const last = Math.max(...CHANNELS.map((c) => st[c].keys[st[c].keys.length - 1].frame));
      if (last >= framesOf(st2)) st2 = { ...st2, seconds: Math.min(MAX_SECONDS, Math.ceil(((last + 1) / st2.fps) * 10) / 10) };
      const n = framesOf(st2);
      if (st2.frame > n - 1) st2 = { ...st2, frame: n - 1 };
      if (st2.key > st2[chOf(st2)].keys.length - 1) st2 = { ...st2, key: st2[chOf(st2)].keys.length - 1 };
      return st2;
    };
    const initial = coherent(ctx.initial);
    const store = new Store<KeyframesState>(initial);
    const areas = widgetLayout(scope, host, 'keyframes', ['controls', 'main', 'side', 'formula', 'caption']);

    // ---- The arm view --------------------------------------------------------------------------
    const view = new View(scope, ctx.stage, viewHost(areas.main, s.viewTitle), {
      kind: '2d',
      label: s.viewLabel,
      bounds: { xmin: -6.5, xmax: 3.5, ymin: -3.8, ymax: 4.9 },
      panZoom: true,
      wheelZoom: ctx.embed,
      background: theme.background,
    });
    new Grid2D(view, theme);
    const ghostStyle = { fill: null, stroke: theme.symbol.ghost, width: 1.2, renderOrder: 0 };
    const onion = ONION_OFFSETS.map(() => ({ A: new Piece2D(view, D.forearm, ghostStyle), B: new Piece2D(view, D.upperArm, ghostStyle), head: new Piece2D(view, HEAD, ghostStyle) }));
    const pathDots = new Dots(view, 2048, { radius: 1.5, color: theme.symbol.q, renderOrder: 2, outline: false, segments: 8 });
    const keyDots = new Dots(view, 16, { radius: 5, color: theme.symbol.q, hollow: true, renderOrder: 3 });
    const pieceB = new Piece2D(view, D.upperArm, { fill: theme.symbol.upperArm, stroke: theme.symbol.upperArm, width: theme.auxWidth, opacity: 0.55, renderOrder: 4 });
    const pieceA = new Piece2D(view, D.forearm, { fill: theme.symbol.forearm, stroke: theme.symbol.forearm, width: theme.auxWidth, opacity: 0.65, renderOrder: 5 });
    const head = new Piece2D(view, HEAD, { fill: theme.muted, stroke: theme.text, width: theme.auxWidth, opacity: 0.85, renderOrder: 6 });
    const shoulderDot = new Dots(view, 1, { radius: 5, color: theme.symbol.S, renderOrder: 7 });

    // ---- Sampling: every frame of every channel, into buffers reused while the length stays ----
    let frames = framesOf(initial);
    let samples: Record<ChannelId, Float64Array> = { sx: new Float64Array(frames), sy: new Float64Array(frames), alpha: new Float64Array(frames), beta: new Float64Array(frames) };
    let handPath = new Float64Array(2 * frames);
    const poly = new Float64Array(2 * POLY_POINTS);
    const A = identity(3);
    const B = identity(3);
    const params = { a: D.a, b: D.b, c: D.c, S: [0, 0], alpha: 0, beta: 0 };
    const hand = [0, 0];

    /** The arm's parameters at one frame's samples (angles in degrees). */
    function setParams(sx: number, sy: number, alpha: number, beta: number): void {
      params.S[0] = sx;
      params.S[1] = sy;
      params.alpha = alpha * RAD;
      params.beta = beta * RAD;
    }

    function pose(sx: number, sy: number, alpha: number, beta: number): void {
      setParams(sx, sy, alpha, beta);
      armPoseInto(A, B, params, 6);
    }

    function resample(st: KeyframesState, which: readonly ChannelId[]): void {
      const n = framesOf(st);
      if (n !== frames || samples.sx.length < n) {
        frames = n;
        if (samples.sx.length < n) {
          samples = { sx: new Float64Array(n), sy: new Float64Array(n), alpha: new Float64Array(n), beta: new Float64Array(n) };
          handPath = new Float64Array(2 * n);
          which = CHANNELS;
        }
      }
      for (const c of which) sampleTrackInto(samples[c], st[c], n);
      pathState = st;
      path.request();
    }

    // The hand's path poses the arm at every frame (1800 by default): under a drag it follows every third
    // move and the end, while the arm at the current frame and the graph follow every move.
    let pathState: KeyframesState = initial;
    const path = new GestureThrottle(() => {
      const n = frames;
      for (let f = 0; f < n; f++) {
        // The hand alone, in closed form (no matrices): the same point as the drawn arm's A·h.
        setParams(samples.sx[f], samples.sy[f], samples.alpha[f], samples.beta[f]);
        armPointInto(hand, params, HAND);
        handPath[2 * f] = hand[0];
        handPath[2 * f + 1] = hand[1];
        pathDots.setXYZ(f, hand[0], hand[1], 0);
      }
      pathDots.setCount(n);
      const kf = keyFrames(CHANNELS.map((c) => pathState[c]));
      keyDots.setCount(kf.length);
      kf.forEach((f, i) => keyDots.setXYZ(i, handPath[2 * f], handPath[2 * f + 1], 0));
      view.invalidate();
    });

    function drawPose(st: KeyframesState): void {
      const f = st.frame;
      pose(samples.sx[f], samples.sy[f], samples.alpha[f], samples.beta[f]);
      pieceA.setTransform(A);
      pieceB.setTransform(B);
      head.setTransform(A);
      shoulderDot.setXYZ(0, samples.sx[f], samples.sy[f], 0);
      shoulderDot.setCount(1);
      onion.forEach((g, i) => {
        const g2 = Math.min(Math.max(f + ONION_OFFSETS[i], 0), frames - 1);
        const shown = st.onion && g2 !== f;
        g.A.visible = g.B.visible = g.head.visible = shown;
        if (!shown) return;
        pose(samples.sx[g2], samples.sy[g2], samples.alpha[g2], samples.beta[g2]);
        g.A.setTransform(A);
        g.B.setTransform(B);
        g.head.setTransform(A);
      });
      view.invalidate();
    }

    // ---- The graph editor ----------------------------------------------------------------------
    viewTitle(areas.side, s.graphTitle);
    const channelNames: Record<ChannelId, string> = { sx: s.chSx, sy: s.chSy, alpha: s.chAlpha, beta: s.chBeta };
    const CHANNEL_SPECS: readonly GraphChannel[] = [
      { id: 'sx', tex: 'S_x', label: s.chSx, color: theme.symbol.S, digits: 2, steps: { normal: 0.1, coarse: 1, fine: 0.01 }, minSpan: 1 },
      { id: 'sy', tex: 'S_y', label: s.chSy, color: theme.symbol.v0, digits: 2, steps: { normal: 0.1, coarse: 1, fine: 0.01 }, minSpan: 1 },
      { id: 'alpha', tex: '\\alpha', label: s.chAlpha, color: theme.symbol.alpha, unit: '°', digits: 1, steps: { normal: 1, coarse: 10, fine: 0.1 }, minSpan: 30 },
      { id: 'beta', tex: '\\beta', label: s.chBeta, color: theme.symbol.beta, unit: '°', digits: 1, steps: { normal: 1, coarse: 10, fine: 0.1 }, minSpan: 30 },
    ];
    const limitsOf = (c: ChannelId) => (c === 'alpha' || c === 'beta' ? { min: -180, max: 180 } : { min: -20, max: 20 });

    function moveKey(ci: number, ki: number, frame: number, value: number): void {
      const c = CHANNELS[ci];
      const st = store.state;
      const t = st[c];
      const keys = t.keys;
      const lo = ki > 0 ? keys[ki - 1].frame + 1 : 0;
      const hi = ki + 1 < keys.length ? keys[ki + 1].frame - 1 : frames - 1;
      const f = Math.min(Math.max(Math.round(frame), lo), hi);
      const { min, max } = limitsOf(c);
      let v = t.period ? wrapDeg(value) : Math.min(Math.max(value, min), max);
      v = Math.round(v * 1e4) / 1e4;
      const k = keys[ki];
      if (k.frame === f && k.value === v) return;
      store.set({ [c]: withKey(t, ki, { ...k, frame: f, value: v }), ch: c, key: ki });
    }

    function moveHandle(ci: number, ki: number, side: 'in' | 'out', df: number, dv: number): void {
      const c = CHANNELS[ci];
      const t = store.state[c];
      const keys = t.keys;
      // The segment a handle shapes: out of key ki, or into key ki (from key ki − 1).
      const seg = side === 'out' ? ki : ki - 1;
      if (seg < 0 || seg + 1 >= keys.length) return;
      const span = keys[seg + 1].frame - keys[seg].frame;
      const mode = keys[seg].interpolation;
      const round = (x: number) => Math.round(x * 1e4) / 1e4;
      // Time runs forwards: an out handle points right, an in handle left (at least 1 % of the segment).
      const minF = span * 0.01;
      const f = side === 'out' ? Math.min(Math.max(df, minF), span) : Math.max(Math.min(df, -minF), -span);
      const k = keys[ki];
      let next: Keyframe<number>;
      if (mode === 'bezier') next = side === 'out' ? { ...k, handleOut: { frames: round(f), value: round(dv) } } : { ...k, handleIn: { frames: round(f), value: round(dv) } };
      else next = side === 'out' ? { ...k, tangentOut: round(dv / f) } : { ...k, tangentIn: round(dv / f) };
      store.set({ [c]: withKey(t, ki, next), ch: c, key: ki });
    }

    function deleteKey(ci: number, ki: number): void {
      const c = CHANNELS[ci];
      const t = store.state[c];
      if (t.keys.length <= 1) {
        ctx.notify([fill(s.lastKey, { channel: channelNames[c] })]);
        return;
      }
      const keys = t.keys.filter((_, j) => j !== ki);
      ctx.notify([]);
      store.set({ [c]: { ...t, keys }, ch: c, key: Math.min(ki, keys.length - 1) });
    }

    const graph = new GraphEditor(scope, areas.side, {
      lang: ctx.lang,
      label: s.graphLabel,
      channels: CHANNEL_SPECS,
      frames,
      onKeyMove: moveKey,
      onHandleMove: moveHandle,
      onKeyDelete: deleteKey,
      onKeyFocus: (ci, ki) => store.set({ ch: CHANNELS[ci], key: ki }),
      onScrub: (f) => timeline.setFrame(f),
    });

    const slopes = new Float64Array(2);
    const handles = new Float64Array(4);
    function graphKeys(t: Track<number>): GraphKey[] {
      const keys = t.keys;
      const out: { frame: number; value: number; handleIn?: [number, number]; handleOut?: [number, number] }[] = keys.map((k) => ({ frame: k.frame, value: k.value }));
      for (let i = 0; i + 1 < keys.length; i++) {
        const mode = keys[i].interpolation;
        if (mode !== 'hermite' && mode !== 'bezier') continue;
        if (mode === 'bezier') {
          bezierHandlesInto(handles, t, i);
          out[i].handleOut = [handles[0], handles[1]];
          out[i + 1].handleIn = [handles[2], handles[3]];
        } else {
          segmentSlopesInto(slopes, t, i);
          const L = (keys[i + 1].frame - keys[i].frame) / 3;
          out[i].handleOut = [L, slopes[0] * L];
          out[i + 1].handleIn = [-L, -slopes[1] * L];
        }
      }
      return out;
    }

    function drawChannel(st: KeyframesState, ci: number): void {
      const c = CHANNELS[ci];
      const n = trackPolylineInto(poly, st[c], 0, 0, Math.max(frames - 1, 1), POLY_POINTS);
      graph.setChannel(ci, graphKeys(st[c]), poly, n);
    }

    // ---- The key editor: interpolation menu, TCB, add/delete, onion -------------------------------
    const editor = document.createElement('div');
    editor.className = 'ib-kf-editor';
    areas.controls.appendChild(scope.node(editor));
    const selectedText = document.createElement('span');
    selectedText.className = 'ib-kf-selected';
    editor.appendChild(selectedText);
    const modeLabel = document.createElement('label');
    modeLabel.className = 'ib-kf-mode';
    const modeName = document.createElement('span');
    modeName.textContent = s.interpolation;
    const modeSelect = document.createElement('select');
    modeSelect.setAttribute('aria-label', s.interpolationLabel);
    for (const m of INTERPOLATIONS) {
      const o = document.createElement('option');
      o.value = m;
      o.textContent = s[`mode.${m}`];
      modeSelect.appendChild(o);
    }
    modeLabel.append(modeName, modeSelect);
    editor.appendChild(modeLabel);
    const wholePose = checkbox(scope, editor, s.wholePose, true, () => undefined);
    modeSelect.addEventListener('change', () => setMode(modeSelect.value as Interpolation, wholePose.input.checked));
    const tcbBox = document.createElement('span');
    tcbBox.className = 'ib-kf-tcb';
    editor.appendChild(tcbBox);
    const tcbField = (name: 'tension' | 'continuity' | 'bias', tex: string): NumberField =>
      numberField(scope, tcbBox, { tex, label: s[name], min: -1, max: 1, step: 0.1, digits: 2, value: 0, onChange: (v) => setTcb(name, v) });
    const tcbFields = { tension: tcbField('tension', 'T'), continuity: tcbField('continuity', 'C'), bias: tcbField('bias', 'B') };
    button(scope, editor, s.addKey, addKey, s.addKeyLabel);
    const deleteButton = button(scope, editor, s.deleteKey, () => deleteKey(CHANNELS.indexOf(chOf(store.state)), store.state.key), s.deleteKeyLabel);
    const onionBox = checkbox(scope, editor, s.onion, initial.onion, (v) => store.set({ onion: v }));
    button(scope, editor, s.reset, () => store.set(initial), s.resetLabel);

    function setMode(mode: Interpolation, everyChannel: boolean): void {
      const st = store.state;
      const frame = st[chOf(st)].keys[st.key]?.frame;
      if (frame === undefined) return;
      const patch: Partial<KeyframesState> = {};
      for (const c of everyChannel ? CHANNELS : [chOf(st)]) {
        const t = st[c];
        const i = t.keys.findIndex((k) => k.frame === frame);
        if (i < 0) continue;
        const k = t.keys[i];
        // The mode's own parameters start from the curve as it is (no jump when switching to Hermite).
        const next: Keyframe<number> = { frame: k.frame, value: k.value, interpolation: mode, ...(mode === 'tcb' ? { tension: k.tension ?? 0, continuity: k.continuity ?? 0, bias: k.bias ?? 0 } : {}) };
        patch[c] = withKey(t, i, next);
      }
      store.set(patch);
    }

    function setTcb(name: 'tension' | 'continuity' | 'bias', v: number): void {
      const st = store.state;
      const k = st[chOf(st)].keys[st.key];
      if (!k || k.interpolation !== 'tcb') return;
      store.set({ [chOf(st)]: withKey(st[chOf(st)], st.key, { ...k, [name]: v }) });
    }

    function addKey(): void {
      const st = store.state;
      const f = st.frame;
      const patch: Partial<KeyframesState> = {};
      let added = false;
      for (const c of CHANNELS) {
        const t = st[c];
        if (t.keys.some((k) => k.frame === f) || t.keys.length >= MAX_KEYS) continue;
        const value = Math.round(sampleTrack(t, f) * 1e4) / 1e4;
        const before = t.keys.filter((k) => k.frame < f);
        const mode = before.length ? before[before.length - 1].interpolation : t.keys[0].interpolation;
        const keys = [...before, { frame: f, value: t.period ? wrapDeg(value) : value, interpolation: mode }, ...t.keys.filter((k) => k.frame > f)];
        patch[c] = { ...t, keys };
        added = true;
      }
      if (!added) {
        ctx.notify([fill(s.keyExists, { frame: f })]);
        return;
      }
      ctx.notify([]);
      const ch = chOf(st);
      const track = patch[ch] ?? st[ch];
      const key = track.keys.findIndex((k) => k.frame === f);
      store.set({ ...patch, key });
      graph.focusKey(CHANNELS.indexOf(ch), key);
    }

    // ---- The timeline ---------------------------------------------------------------------------
    const timelineView = (st: KeyframesState) => ({ frame: st.frame, seconds: st.seconds, fps: st.fps, loop: st.loop, speed: st.speed as TimelineSpeed });
    const timeline = new Timeline(scope, areas.formula, {
      lang: ctx.lang,
      testMode: ctx.testMode,
      label: s.timelineLabel,
      get: () => timelineView(store.state),
      setFrame: (frame) => store.set({ frame }),
      setLoop: (loop) => store.set({ loop }),
      setSpeed: (speed: TimelineSpeed) => store.set({ speed }),
      setLength: (seconds, fps) => setLength(seconds, fps),
      maxSeconds: MAX_SECONDS,
      maxFps: MAX_FPS,
    });

    function setLength(seconds: number, fps: number): void {
      const st = store.state;
      const n0 = framesOf(st);
      const n1 = frameCount(seconds, fps);
      if (n1 < 2) return;
      // Keys keep their place in the animation: frames scale with the number of frames.
      const scale = (f: number) => Math.min(Math.round((f * (n1 - 1)) / Math.max(n0 - 1, 1)), n1 - 1);
      const patch: Partial<KeyframesState> = { seconds, fps, frame: scale(st.frame) };
      for (const c of CHANNELS) {
        const keys = st[c].keys.map((k) => ({ ...k, frame: scale(k.frame) }));
        if (keys.some((k, i) => i > 0 && k.frame === keys[i - 1].frame)) {
          ctx.notify([fill(s.collide, { frames: n1 })]);
          timeline.sync(frames, keyFrames(CHANNELS.map((q) => st[q])));
          return;
        }
        patch[c] = { ...st[c], keys };
      }
      ctx.notify([]);
      store.set(patch);
    }

    caption(areas.caption, s.caption);

    // ---- Linking -------------------------------------------------------------------------------
    let keyFrameList: number[] = [];
    function update(st: KeyframesState, prev: KeyframesState | null): void {
      const changed = CHANNELS.filter((c) => !prev || st[c] !== prev[c]);
      const lengthChanged = !prev || framesOf(st) !== framesOf(prev);
      if (changed.length || lengthChanged) {
        resample(st, lengthChanged ? CHANNELS : changed);
        if (lengthChanged) graph.setFrames(frames);
        for (const c of lengthChanged ? CHANNELS : changed) drawChannel(st, CHANNELS.indexOf(c));
        keyFrameList = keyFrames(CHANNELS.map((c) => st[c]));
      }
      drawPose(st);
      graph.setCursor(st.frame);
      timeline.sync(frames, keyFrameList);
      onionBox.set(st.onion);
      const k = st[chOf(st)].keys[st.key];
      const sel = k ? fill(s.selected, { channel: `$${CHANNEL_SPECS[CHANNELS.indexOf(chOf(st))].tex}$`, frame: k.frame }) : s.noSelection;
      setRichText(selectedText, sel);
      if (k && modeSelect.value !== k.interpolation) modeSelect.value = k.interpolation;
      const tcb = k?.interpolation === 'tcb';
      tcbBox.hidden = !tcb;
      if (tcb) {
        tcbFields.tension.set(k.tension ?? 0);
        tcbFields.continuity.set(k.continuity ?? 0);
        tcbFields.bias.set(k.bias ?? 0);
      }
      deleteButton.disabled = !k;
    }
    update(store.state, null);
    scope.onDispose(
      store.subscribe((st, prev) => {
        update(st, prev);
        ctx.changed();
      }),
    );

    return {
      getState: () => store.state,
      setState: (patch) => store.set(coherent({ ...store.state, ...patch })),
      actions: {
        ...timeline.actions,
        resetView: () => view.resetView(),
        resetState: () => store.set(initial),
      },
      probe: () => {
        const st = store.state;
        const f = st.frame;
        pose(samples.sx[f], samples.sy[f], samples.alpha[f], samples.beta[f]);
        applyToPointInto(hand, A, HAND);
        return {
          frames,
          keyFrames: keyFrameList,
          pose: { S: [samples.sx[f], samples.sy[f]], alpha: samples.alpha[f], beta: samples.beta[f] },
          hand: [...hand],
          forearm: pieceA.drawnMatrix(),
          path: Array.from(handPath.subarray(0, 2 * frames), (x) => Math.round(x * 1e4) / 1e4),
          dots: pathDots.drawn,
          graphKey: graph.keyPosition(CHANNELS.indexOf(chOf(st)), st.key),
          valueRange: graph.valueRange(CHANNELS.indexOf(chOf(st))),
          counter: timeline.element.querySelector('.ib-timeline-counter')?.textContent ?? '',
          summary: timeline.element.querySelector('.ib-timeline-summary')?.textContent ?? '',
        };
      },
    };
  },
});
