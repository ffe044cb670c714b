import type { Scope } from '../render/scope';
import { button, checkbox, choice, numberField, type Checkbox, type ChoiceControl, type NumberField } from './controls';
import { editAs, endEdit } from './history';
import { defineStrings, fill, pick, type Lang } from './i18n';
import type { ActionHandlers } from './shortcuts';
import type { Store } from './store';
import { Animator, playButton } from './slider';
import './timeline.css';

/**
 * A keyframe timeline (shared: any widget that animates by key frames): play/pause, one frame back and
 * forward, a frame scrubber with the key frames marked, loop, playback speed, the animation's length and
 * frame rate, a frame counter ("frame 437 / 1800 — inbetween", "… — key 3") and the slide's count
 * ("1800 frames, 6 keys, 1794 generated"). The state (frame, length, fps, loop, speed) lives in the widget:
 * the timeline calls back and `sync` shows it. Playback advances by fps × speed frames per second (a fixed
 * 1/60 s per animation frame in test mode); the K, ',' and ';' shortcuts and the deck's next/prev (the next
 * and previous key frame) come through `actions`.
 */
const STRINGS = defineStrings({
  en: {
    counter: 'frame {frame} / {frames}',
    inbetween: 'inbetween',
    key: 'key {index}',
    summary: '{frames} frames, {keys} keys, {generated} generated',
    first: '|◀',
    firstLabel: 'First frame',
    back: '◀ 1',
    backLabel: '1 frame back',
    forward: '1 ▶',
    forwardLabel: '1 frame forward',
    scrubLabel: 'Current frame',
    loop: 'loop',
    speed: 'speed',
    seconds: 's',
    secondsLabel: 'Length of the animation in seconds',
    fps: 'fps',
    fpsLabel: 'Frames per second',
    playWhat: 'the animation',
  },
  pl: {
    counter: 'klatka {frame} / {frames}',
    inbetween: 'pośrednia',
    key: 'kluczowa {index}',
    summary: '{frames} klatek, {keys} kluczowych, {generated} wygenerowanych',
    first: '|◀',
    firstLabel: 'Pierwsza klatka',
    back: '◀ 1',
    backLabel: '1 klatka wstecz',
    forward: '1 ▶',
    forwardLabel: '1 klatka naprzód',
    scrubLabel: 'Bieżąca klatka',
    loop: 'pętla',
    speed: 'tempo',
    seconds: 's',
    secondsLabel: 'Długość animacji w sekundach',
    fps: 'kl./s',
    fpsLabel: 'Klatki na sekundę',
    playWhat: 'animację',
  },
});

export { TIMELINE_SPEEDS, type TimelineSpeed } from './timeline-speeds';
import { TIMELINE_SPEEDS, type TimelineSpeed } from './timeline-speeds';

export interface TimelineState {
  /** The current frame, 0 … frames − 1. */
  readonly frame: number;
  readonly seconds: number;
  readonly fps: number;
  readonly loop: boolean;
  readonly speed: TimelineSpeed;
}

export interface TimelineOptions {
  readonly lang: Lang;
  readonly testMode: boolean;
  /** Accessible name of the whole timeline. */
  readonly label: string;
  readonly get: () => TimelineState;
  readonly setFrame: (frame: number) => void;
  readonly setLoop: (loop: boolean) => void;
  readonly setSpeed: (speed: TimelineSpeed) => void;
  /** A new length or frame rate (the widget rescales its keys and refuses what it cannot). */
  readonly setLength: (seconds: number, fps: number) => void;
  /** Bounds of the length fields. */
  readonly maxSeconds: number;
  readonly maxFps: number;
}

/** A timeline's state callbacks on a widget's store whose state has the timeline's fields (frame, seconds, fps, loop, speed). */
export function timelineOnStore<S extends { frame: number; seconds: number; fps: number; loop: boolean; speed: string }>(
  store: Store<S>,
): Pick<TimelineOptions, 'get' | 'setFrame' | 'setLoop' | 'setSpeed'> {
  return {
    get: () => store.state as unknown as TimelineState,
    setFrame: (frame) => store.set({ frame } as Partial<S>),
    setLoop: (loop) => store.set({ loop } as Partial<S>),
    setSpeed: (speed) => store.set({ speed } as Partial<S>),
  };
}

/** The counter's text: "frame 437 / 1800 — inbetween", or "… — key 3" on the third key frame. */
export function frameStatus(lang: Lang, frame: number, frames: number, keyFrames: readonly number[]): string {
  const s = pick(lang, STRINGS);
  const i = keyFrames.indexOf(frame);
  return `${fill(s.counter, { frame, frames })} — ${i >= 0 ? fill(s.key, { index: i + 1 }) : s.inbetween}`;
}

/** The slide's count: "1800 frames, 6 keys, 1794 generated". */
export function frameSummary(lang: Lang, frames: number, keys: number): string {
  return fill(pick(lang, STRINGS).summary, { frames, keys, generated: Math.max(frames - keys, 0) });
}

/**
 * The playhead after dt seconds: it moves by dt·fps·speed frames; past the last frame it wraps to 0 when
 * looping, else it stops on the last frame (ended). Positions are real frames; the shown frame is ⌊position⌋.
 */
export function advancePlayhead(position: number, dt: number, fps: number, speed: number, frames: number, loop: boolean): { position: number; ended: boolean } {
  const n = Math.max(frames, 1);
  const next = position + dt * fps * speed;
  // Frame k is shown for positions in [k, k + 1): the last frame lasts as long as the others.
  if (next < n) return { position: next, ended: false };
  if (loop) return { position: next % n, ended: false };
  return { position: n - 1, ended: true };
}

/** The key frame after (direction 1) or before (−1) a frame, or null. */
export function adjacentKeyFrame(keyFrames: readonly number[], frame: number, direction: 1 | -1): number | null {
  if (direction > 0) {
    for (const k of keyFrames) if (k > frame) return k;
    return null;
  }
  for (let i = keyFrames.length - 1; i >= 0; i--) if (keyFrames[i] < frame) return keyFrames[i];
  return null;
}

export class Timeline {
  readonly element: HTMLElement;
  readonly animator: Animator;
  readonly scrubber: HTMLInputElement;
  readonly actions: Required<Pick<ActionHandlers, 'play' | 'tBack' | 'tForward' | 'next' | 'prev' | 'goto' | 'reset'>>;
  private readonly counter: HTMLElement;
  private readonly summary: HTMLElement;
  private readonly ticks: HTMLElement;
  private readonly loopBox: Checkbox;
  private readonly speedChoice: ChoiceControl<TimelineSpeed>;
  private readonly secondsField: NumberField;
  private readonly fpsField: NumberField;
  private keyFrames: readonly number[] = [];
  private shownTicks = '';
  private frames = 1;
  /** Real-valued playhead while playing (the state holds whole frames). */
  private position = 0;
  private readonly initialFrame: number;

  constructor(
    scope: Scope,
    host: HTMLElement,
    private readonly options: TimelineOptions,
  ) {
    const s = pick(options.lang, STRINGS);
    const st = options.get();
    this.initialFrame = st.frame;
    this.element = scope.element(host, 'div', 'ib-timeline');
    this.element.setAttribute('role', 'group');
    this.element.setAttribute('aria-label', options.label);
    const transport = document.createElement('div');
    transport.className = 'ib-timeline-transport';
    this.element.appendChild(transport);
    this.animator = new Animator(
      scope,
      (dt) => {
        const now = options.get();
        // A frame set elsewhere (scrub, key) while playing moves the playhead there.
        if (Math.floor(this.position) !== now.frame) this.position = now.frame;
        const r = advancePlayhead(this.position, dt, now.fps, Number(now.speed), this.frames, now.loop);
        this.position = r.position;
        options.setFrame(Math.floor(r.position));
        if (r.ended) this.animator.pause();
      },
      options.testMode,
    );
    button(scope, transport, s.first, () => this.setFrame(0), s.firstLabel);
    button(scope, transport, s.back, () => this.stepBy(-1), s.backLabel);
    playButton(scope, transport, this.animator, s.playWhat, options.lang);
    button(scope, transport, s.forward, () => this.stepBy(1), s.forwardLabel);
    this.loopBox = checkbox(scope, transport, s.loop, st.loop, (v) => options.setLoop(v));
    this.speedChoice = choice(scope, transport, s.speed, TIMELINE_SPEEDS.map((v) => ({ value: v, label: `${v}×` })), st.speed, (v) => options.setSpeed(v));
    this.secondsField = numberField(scope, transport, { tex: '\\text{' + s.seconds + '}', label: s.secondsLabel, min: 1, max: options.maxSeconds, step: 1, digits: 1, value: st.seconds, onChange: (v) => options.setLength(v, options.get().fps) });
    this.fpsField = numberField(scope, transport, { tex: '\\text{' + s.fps + '}', label: s.fpsLabel, min: 1, max: options.maxFps, step: 1, digits: 0, value: st.fps, onChange: (v) => options.setLength(options.get().seconds, Math.round(v)) });

    const track = document.createElement('div');
    track.className = 'ib-timeline-track';
    this.scrubber = document.createElement('input');
    this.scrubber.type = 'range';
    this.scrubber.min = '0';
    this.scrubber.step = '1';
    this.scrubber.className = 'ib-timeline-scrub';
    this.scrubber.setAttribute('aria-label', s.scrubLabel);
    // One drag of the scrubber (or one run of arrow keys on it) is one undo step, as a Slider's.
    this.scrubber.addEventListener('input', () => editAs('timeline:scrub', () => this.setFrame(Number(this.scrubber.value))));
    this.scrubber.addEventListener('change', endEdit);
    this.ticks = document.createElement('div');
    this.ticks.className = 'ib-timeline-keys';
    this.ticks.setAttribute('aria-hidden', 'true');
    track.append(this.ticks, this.scrubber);
    this.element.appendChild(track);

    const status = document.createElement('div');
    status.className = 'ib-timeline-status';
    this.counter = document.createElement('span');
    this.counter.className = 'ib-timeline-counter';
    this.summary = document.createElement('span');
    this.summary.className = 'ib-timeline-summary';
    status.append(this.counter, this.summary);
    this.element.appendChild(status);

    this.actions = {
      play: () => this.animator.toggle(),
      tBack: () => this.stepBy(-1),
      tForward: () => this.stepBy(1),
      next: () => {
        const k = adjacentKeyFrame(this.keyFrames, options.get().frame, 1);
        this.setFrame(k ?? this.frames - 1);
      },
      prev: () => {
        const k = adjacentKeyFrame(this.keyFrames, options.get().frame, -1);
        this.setFrame(k ?? 0);
      },
      goto: (frame: number) => this.setFrame(frame),
      reset: () => {
        this.animator.pause();
        this.setFrame(this.initialFrame);
      },
    };
  }

  /** Clamp to the frames and round to a whole frame; non-finite input is ignored. */
  setFrame(frame: number): void {
    if (!Number.isFinite(frame)) return;
    const f = Math.min(Math.max(Math.round(frame), 0), this.frames - 1);
    this.position = f;
    this.options.setFrame(f);
  }

  stepBy(df: number): void {
    this.setFrame(this.options.get().frame + df);
  }

  /** Show the state and the key frames (call from the widget's store subscriber; writes only what changed). */
  sync(frames: number, keyFrames: readonly number[]): void {
    const st = this.options.get();
    if (frames !== this.frames) {
      this.frames = Math.max(frames, 1);
      this.scrubber.max = String(this.frames - 1);
    }
    const value = String(st.frame);
    if (this.scrubber.value !== value) this.scrubber.value = value;
    this.keyFrames = keyFrames;
    const counter = frameStatus(this.options.lang, st.frame, this.frames, keyFrames);
    if (this.counter.textContent !== counter) this.counter.textContent = counter;
    const summary = frameSummary(this.options.lang, this.frames, keyFrames.length);
    if (this.summary.textContent !== summary) this.summary.textContent = summary;
    const ticks = `${this.frames}:${keyFrames.join(',')}`;
    if (ticks !== this.shownTicks) {
      this.shownTicks = ticks;
      this.ticks.replaceChildren();
      for (const k of keyFrames) {
        const tick = document.createElement('span');
        tick.className = 'ib-timeline-key';
        tick.style.left = `${(100 * k) / Math.max(this.frames - 1, 1)}%`;
        this.ticks.appendChild(tick);
      }
    }
    this.loopBox.set(st.loop);
    this.speedChoice.set(st.speed);
    this.secondsField.set(st.seconds);
    this.fpsField.set(st.fps);
  }
}
