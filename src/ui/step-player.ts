import { EASINGS, shownStep, stepProgress } from '../core';
import type { Scope } from '../render/scope';
import { announceFrom, plainText } from './announce';
import { button, setRichText } from './controls';
import { editAs, endEdit } from './history';
import { pick, type Lang, defineStrings } from './i18n';
import { Animator, playButton } from './slider';
import type { ActionHandlers } from './shortcuts';
import type { Store } from './store';
import './step-player.css';

/**
 * One step of a construction: a stable id, the sentence shown while it is current (`$…$` is TeX) and, where the
 * widget departs from the slide, a note shown under it on that step.
 */
export interface StepDef {
  readonly id: string;
  readonly caption: string;
  readonly note?: string;
}

type NumberKey<S> = { [K in keyof S]: S[K] extends number ? K : never }[keyof S];

/** The options; a widget's context can be spread in (`{ ...ctx, steps, … }`): its store, testMode, reducedMotion and lang are read. */
export interface StepPlayerOptions<T extends StepDef, S extends object> {
  readonly steps: readonly T[];
  /** Accessible name of the step scrubber, e.g. "Arm construction step". */
  readonly label: string;
  /**
   * The widget's store and its step field: the player follows the field (a watcher) and sets it. Without them,
   * `get`/`set` and `sync` do (the older way, which also reports the start position from the constructor).
   */
  readonly store?: Store<S>;
  readonly field?: NumberKey<S>;
  get?(): number;
  set?(step: number): void;
  /**
   * Called with the displayed position — step i plus the fraction f ∈ [0, 1) of the way to step i + 1 —
   * on every frame of a transition and once when it settles (a jump: once). Widgets draw the in-between state from it.
   */
  onPosition(position: number): void;
  /** Seconds per step of a transition (default 0.7). */
  readonly duration?: number;
  /** Seconds each step is shown while playing (default 1.6). */
  readonly dwell?: number;
  readonly testMode: boolean;
  readonly reducedMotion: boolean;
  readonly lang: Lang;
}

const STRINGS = defineStrings({
  en: { reset: '⇤ Start', prev: '◀ Previous', next: 'Next ▶', play: '▶ Play steps', pause: '❚❚ Pause', steps: 'steps', step: 'Step {i} of {n}', resetLabel: 'Go to the first step', prevLabel: 'Previous step (P)', nextLabel: 'Next step (N)' },
  pl: { reset: '⇤ Początek', prev: '◀ Wstecz', next: 'Dalej ▶', play: '▶ Odtwórz kroki', pause: '❚❚ Pauza', steps: 'kroki', step: 'Krok {i} z {n}', resetLabel: 'Przejdź do pierwszego kroku', prevLabel: 'Poprzedni krok (P)', nextLabel: 'Następny krok (N)' },
});

/**
 * Replays a construction step by step: ⏮ / ◀ / ▶ / play buttons, a step scrubber with the current step's
 * caption (and note), keys N and P (through the shortcut table), and a smoothstep transition between steps
 * (an `Animator`: fixed time step in test mode, none with reduced motion, never an undo step). The step lives in
 * the widget's state; the player animates the displayed position towards it. Its `actions` are what a slide
 * deck drives; `progress(id)` and `shown` tell the drawing code what the position shows, by step.
 */
export class StepPlayer<T extends StepDef = StepDef, S extends object = any> {
  readonly element: HTMLElement;
  readonly actions: Required<Pick<ActionHandlers, 'next' | 'prev' | 'reset' | 'play' | 'goto' | 'steps'>>;
  private readonly range: HTMLInputElement;
  private readonly counter: HTMLElement;
  private readonly captionEl: HTMLElement;
  private readonly noteEl: HTMLElement | null = null;
  private readonly s: (typeof STRINGS)['en'];
  private readonly transition: Animator;
  private readonly autoplay: Animator;
  private position: number;
  private target: number;
  private from: number;
  private elapsed = 0;
  private dwellLeft = 0;
  private captions: readonly string[];

  constructor(
    scope: Scope,
    host: HTMLElement,
    private readonly options: StepPlayerOptions<T, S>,
  ) {
    if (options.steps.length < 1) throw new RangeError('StepPlayer needs at least one step');
    const s = (this.s = pick(options.lang, STRINGS));
    this.captions = options.steps.map((st) => st.caption);
    this.transition = new Animator(scope, (dt) => this.move(dt), options.testMode);
    this.autoplay = new Animator(scope, (dt) => this.dwell(dt), options.testMode);
    this.element = scope.element(host, 'div', 'ib-steps');
    this.element.setAttribute('role', 'group');
    this.element.setAttribute('aria-label', options.label);
    const bar = scope.element(this.element, 'div', 'ib-steps-bar');
    button(scope, bar, s.reset, () => this.reset(), s.resetLabel);
    button(scope, bar, s.prev, () => this.prev(), s.prevLabel);
    button(scope, bar, s.next, () => this.next(), s.nextLabel);
    playButton(scope, bar, this.autoplay, s.steps, options.lang, s);
    this.range = scope.element(bar, 'input');
    this.range.type = 'range';
    this.range.min = '0';
    this.range.max = String(options.steps.length - 1);
    this.range.step = '1';
    this.range.setAttribute('aria-label', options.label);
    // One drag of the scrubber is one undo step (as a Slider's), the buttons and N/P one each.
    this.range.addEventListener('input', () => editAs(`steps:${options.label}`, () => this.goto(Number(this.range.value))));
    this.range.addEventListener('change', endEdit);
    this.counter = scope.element(bar, 'output', 'ib-steps-counter');
    // The caption is said through the widget's one live region when the step changes (`sync`), not by a
    // live region of its own (two regions would say it twice).
    this.captionEl = scope.element(this.element, 'p', 'ib-steps-caption');
    if (options.steps.some((st) => st.note)) this.noteEl = scope.element(this.element, 'p', 'ib-steps-note');

    const { store, field } = options;
    const start = this.clampStep(store && field ? (store.state[field] as number) : options.get!());
    this.position = this.target = this.from = start;
    this.showStep(start);
    this.actions = {
      next: () => this.next(),
      prev: () => this.prev(),
      reset: () => this.reset(),
      play: () => this.togglePlay(),
      goto: (step: number) => this.goto(step),
      steps: () => ({ current: this.target, count: this.count }),
    };
    // With the store, the widget's own watchers draw the start (they read `displayed`); the player reports moves.
    if (store && field) scope.onDispose(store.watch([field], (st) => this.sync(st[field] as number)));
    else options.onPosition(start);
  }

  get count(): number {
    return this.options.steps.length;
  }

  /** The step the player is at or moving to. */
  get current(): number {
    return this.target;
  }

  /** The displayed position (a fraction while a transition runs). */
  get displayed(): number {
    return this.position;
  }

  /** The step the displayed position shows: the one under way, or the one reached. */
  get shown(): T {
    return this.options.steps[Math.min(shownStep(this.position), this.count - 1)];
  }

  /** How far the step `id` has got at the displayed position (or at `position`): 0 before, 1 once done. */
  progress(id: string, position = this.position): number {
    return stepProgress(position, this.options.steps.findIndex((st) => st.id === id));
  }

  get playing(): boolean {
    return this.autoplay.playing;
  }

  /** Whether a transition is under way. */
  get moving(): boolean {
    return this.position !== this.target;
  }

  next(): void {
    this.goto(this.target + 1);
  }

  prev(): void {
    this.goto(this.target - 1);
  }

  reset(): void {
    this.pause();
    this.goto(0);
  }

  goto(step: number): void {
    if (!Number.isFinite(step)) return;
    const to = this.clampStep(step);
    const { store, field } = this.options;
    if (store && field) store.set({ [field]: to } as Partial<S>);
    else this.options.set!(to);
  }

  /** Follow the widget's state (without `store`: call from its store subscriber): starts a transition when the step changed. */
  sync(step: number): void {
    const to = this.clampStep(step);
    if (to === this.target) return;
    this.from = this.position;
    this.target = to;
    this.elapsed = 0;
    this.showStep(to);
    announceFrom(this.element, this.spokenStep(to), 'step');
    if (this.options.reducedMotion) {
      this.position = to;
      this.options.onPosition(to);
    } else this.transition.play();
  }

  /** Replace the steps' captions (one per step), e.g. when a toggle changes what they say. */
  setCaptions(captions: readonly string[]): void {
    if (captions.length !== this.count) throw new RangeError(`captions must have ${this.count} entries, got ${captions.length}`);
    this.captions = captions.slice();
    this.showStep(this.target);
  }

  togglePlay(): void {
    if (this.playing) this.pause();
    else this.play();
  }

  play(): void {
    if (this.playing) return;
    if (this.target >= this.count - 1) this.goto(0);
    this.dwellLeft = this.options.dwell ?? 1.6;
    this.autoplay.play();
  }

  pause(): void {
    this.autoplay.pause();
  }

  private clampStep(step: number): number {
    return Math.min(Math.max(Number.isFinite(step) ? Math.round(step) : 0, 0), this.count - 1);
  }

  /** What a step change says: "Step 2 of 5: <caption>" (the note too), as plain text. */
  spokenStep(step: number): string {
    const note = this.options.steps[step].note;
    return plainText(`${this.counterText(step)}: ${this.captions[step]}${note ? ` ${note}` : ''}`);
  }

  private counterText(step: number): string {
    return this.s.step.replace('{i}', String(step + 1)).replace('{n}', String(this.count));
  }

  private showStep(step: number): void {
    this.range.value = String(step);
    this.counter.textContent = this.counterText(step);
    setRichText(this.captionEl, this.captions[step]);
    if (this.noteEl) {
      const note = this.options.steps[step].note;
      if (note) setRichText(this.noteEl, note);
      this.noteEl.classList.toggle('ib-steps-note-off', !note);
    }
  }

  /** A transition's frame: smoothstep from the position it started at to the target (two steps' time at most). */
  private move(dt: number): void {
    const total = (this.options.duration ?? 0.7) * Math.min(Math.abs(this.target - this.from), 2);
    this.elapsed += dt;
    const f = total > 0 ? Math.min(this.elapsed / total, 1) : 1;
    this.position = f >= 1 ? this.target : this.from + (this.target - this.from) * EASINGS.smoothstep.value(f);
    this.options.onPosition(this.position);
    if (this.position === this.target) this.transition.pause();
  }

  /** Auto-play's frame: each step shown for `dwell` seconds once its transition is over, then the next. */
  private dwell(dt: number): void {
    if (this.moving) return;
    this.dwellLeft -= dt;
    if (this.dwellLeft > 0) return;
    if (this.target >= this.count - 1) this.pause();
    else {
      this.dwellLeft = this.options.dwell ?? 1.6;
      this.next();
    }
  }
}
