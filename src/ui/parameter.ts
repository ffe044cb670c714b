import type { Scope } from '../render/scope';
import type { KeyStep } from './handles';
import type { Lang } from './i18n';
import type { ActionHandlers } from './shortcuts';
import { Animator, Slider, playButton } from './slider';

export interface ParameterOptions {
  /** TeX of the name beside the slider, e.g. "t". */
  readonly tex: string;
  /** Accessible name, e.g. "t, the curve parameter from 0 to 1". */
  readonly label: string;
  /** Accessible name of what play animates, e.g. "t along the curve" (→ "Play t along the curve"). */
  readonly playLabel: string;
  readonly min: number;
  readonly max: number;
  /** Slider resolution; every value set through this control is rounded to it (no 0.30000000004). */
  readonly step: number;
  readonly digits: number;
  /** The ',' and ';' shortcuts step by this (default 0.05 of the range). */
  readonly keyStep?: number;
  /** Arrow keys on a point that slides along the curve (Q(t)): plain, Shift, Alt (default 0.01, 0.1, 0.001 of the range). */
  readonly nudgeSteps?: Readonly<Record<KeyStep, number>>;
  /** A slide deck's next/prev step by this (default 0.1 of the range). */
  readonly deckStep?: number;
  /** Seconds one pass from min to max takes when playing (default 3). */
  readonly duration?: number;
  /** At max while playing: start again at min (default) or stop. */
  readonly loop?: boolean;
  get(): number;
  set(value: number): void;
  readonly testMode: boolean;
  /** The interface language (the play button's text). */
  readonly lang: Lang;
}

/**
 * The parameter every curve widget has (t ∈ [0, 1] by default): a slider with its value, play/pause with a
 * fixed time step in test mode, the ',' / ';' shortcuts, the arrow-key nudge for the point Q(t) on the
 * curve, and the deck actions (next/prev/goto/reset). The value lives in the widget's state; call `sync`
 * from the store subscriber so the slider follows changes made elsewhere (a drag of Q(t), the URL).
 */
export class ParameterControl {
  readonly animator: Animator;
  readonly slider: Slider;
  readonly playButton: HTMLButtonElement;
  readonly actions: Required<Pick<ActionHandlers, 'play' | 'tBack' | 'tForward' | 'next' | 'prev' | 'goto' | 'reset'>>;
  private readonly initial: number;
  /** The range; fixed unless the widget calls setRange (a spline's u ∈ [0, segmentCount] as points come and go). */
  private min: number;
  private max: number;
  private duration: number;

  constructor(
    scope: Scope,
    host: HTMLElement,
    private readonly options: ParameterOptions,
  ) {
    const span = options.max - options.min;
    this.min = options.min;
    this.max = options.max;
    this.duration = options.duration ?? 3;
    this.initial = options.get();
    this.animator = new Animator(
      scope,
      (dt) => {
        const v = options.get() + (dt / this.duration) * (this.max - this.min);
        if (v <= this.max) this.setRaw(v);
        else if (options.loop ?? true) this.setRaw(this.min);
        else {
          this.setRaw(this.max);
          this.animator.pause();
        }
      },
      options.testMode,
    );
    this.playButton = playButton(scope, host, this.animator, options.playLabel, options.lang);
    this.slider = new Slider(scope, host, {
      tex: options.tex,
      label: options.label,
      min: options.min,
      max: options.max,
      step: options.step,
      value: options.get(),
      digits: options.digits,
      onInput: (v) => options.set(v),
    });
    const key = options.keyStep ?? 0.05 * span;
    const deck = options.deckStep ?? 0.1 * span;
    this.actions = {
      play: () => this.animator.toggle(),
      tBack: () => this.stepBy(-key),
      tForward: () => this.stepBy(key),
      next: () => this.stepBy(deck),
      prev: () => this.stepBy(-deck),
      goto: (v: number) => this.setValue(v),
      reset: () => {
        this.animator.pause();
        this.setValue(this.initial);
      },
    };
  }

  /**
   * A new range (and optionally the seconds one pass takes): for a parameter whose extent depends on the
   * state, e.g. u ∈ [0, segmentCount] of a spline whose points are added and removed. The widget clamps its
   * own value; the ',' ';' and deck steps stay what the options gave (pass keyStep and deckStep then).
   */
  setRange(min: number, max: number, duration?: number): void {
    if (duration !== undefined) this.duration = duration;
    if (min === this.min && max === this.max) return;
    this.min = min;
    this.max = max;
    this.slider.setRange(min, max);
  }

  /** Clamp to [min, max] and round to the slider's step. */
  round(v: number): number {
    const { min, max } = this;
    const { step } = this.options;
    const r = Math.round((v - min) / step) * step + min;
    // Rounding again to the step's decimals removes the binary residue of the multiplication.
    const decimals = Math.max(0, Math.ceil(-Math.log10(step)) + 1);
    return Math.min(max, Math.max(min, Number(r.toFixed(decimals))));
  }

  /** Set the value (clamped, rounded). Non-finite input is ignored. */
  setValue(v: number): void {
    if (Number.isFinite(v)) this.options.set(this.round(v));
  }

  /** Step by dv (rounded), clamped at the ends. */
  stepBy(dv: number): void {
    this.setValue(this.options.get() + dv);
  }

  /** Animation frames move the value without the slider's rounding, so slow playback stays smooth. */
  private setRaw(v: number): void {
    this.options.set(Math.min(this.max, Math.max(this.min, v)));
  }

  /** For a HandleSpec's `nudge`: → and ↑ step forward, ← and ↓ back, by the modifier's step. */
  readonly nudge = (dx: number, dy: number, step: KeyStep): void => {
    const span = this.max - this.min;
    const steps = this.options.nudgeSteps ?? { normal: 0.01 * span, coarse: 0.1 * span, fine: 0.001 * span };
    this.setValue(this.options.get() + Math.sign(dx + dy) * steps[step]);
  };

  /** Show the current value (call when the state changed). */
  sync(v: number): void {
    this.slider.set(v);
  }
}
