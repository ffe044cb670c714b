import type { Scope } from '../render/scope';
import type { Stage } from '../render/stage';
import type { Theme } from '../render/theme';
import type { Lang } from '../ui/i18n';
import type { ActionHandlers } from '../ui/shortcuts';
import type { Store } from '../ui/store';
import type { Schema, StateOf } from './schema';

/**
 * The strings of every widget's table (src/widgets/<id>/strings.ts) loaded with the registry (small) so
 * the page can name a widget before its code arrives. Every table also has a `summary`, one line for the
 * README gallery, which no page shows (so it is not loaded with the registry). Every table also has an `intro` (a few sentences for
 * the lecture page, in the lecture's words and notation, `$…$` is TeX), which the lecture page loads on its
 * own (src/widgets/intro-strings.ts): no embed needs it.
 */
export type EntryKey =
  /** The section heading and the widget's accessible name. */
  | 'title'
  /** What the picture shows, in words: the accessible description and the printed picture's alt text. */
  | 'description';

/** What the app hands a widget when mounting it. */
export interface WidgetContext<S extends Schema> {
  readonly stage: Stage;
  readonly theme: Theme;
  /**
   * Owns everything the widget creates: register views, DOM, listeners and GPU resources here (most
   * shared parts register themselves when given the scope or a view). The host disposes it after the
   * instance's own `dispose`, so a widget needs no hand-written dispose list.
   */
  readonly scope: Scope;
  /** Interface language ('en' or 'pl'); pick strings with `pick(ctx.lang, table)` (src/ui/i18n.ts). */
  readonly lang: Lang;
  /** Embed mode: the widget fills the window (wheel zoom needs no modifier, no page scrolls). */
  readonly embed: boolean;
  /** Test mode: no autoplay, fixed time step, seeded randomness. */
  readonly testMode: boolean;
  /** The user asked for reduced motion: no autoplay, step transitions jump. */
  readonly reducedMotion: boolean;
  /** Uniform random numbers in [0, 1): seeded (repeatable) in test mode, Math.random otherwise. */
  readonly random: () => number;
  /**
   * The widget's state, created by the host from the schema and the URL (bad values replaced by defaults).
   * The host writes the URL, answers getState/setState, keeps the undo history and the window sync from it:
   * a widget only sets it and declares what each of its parts reads with `store.watch(fields, fn)`.
   */
  readonly store: Store<StateOf<S>>;
  /** Back to the state the widget was opened with (a Reset button; one undo step). */
  readonly reset: () => void;
  /** Show (or, with an empty list, clear) a notice in the widget's frame, e.g. for refused input. */
  readonly notify: (problems: readonly string[]) => void;
  /**
   * Say `text` (plain text, the page's language) in the widget's polite live region, debounced: of a burst of
   * calls only the last is said, once the burst is quiet (src/ui/announce.ts), after what a handle's move or a
   * step said in the same burst. For what a screen reader user would otherwise miss, e.g. a verdict that
   * changed. Handle moves and StepPlayer steps announce themselves.
   */
  readonly announce: (text: string) => void;
}

/**
 * What a widget does when asked by a shortcut or by a slide deck (src/ui/shortcuts.ts for the keys; the
 * postMessage protocol routes `next`, `prev`, `goto` and `reset` here). Widgets with steps route them to
 * their StepPlayer; widgets with a parameter to their ParameterControl.
 */
export type WidgetActions = ActionHandlers;

/** A mounted widget: what it adds to the host's store (the host answers getState/setState from the store). */
export interface WidgetInstance {
  /** Handlers for the shared keyboard shortcuts and the deck protocol. */
  readonly actions?: WidgetActions;
  /** Test mode: values tests read instead of pixels (sampled curves, poses); JSON-serialisable. */
  readonly probe?: () => Record<string, unknown>;
  /** Extra release work beyond the scope (rarely needed: the scope is disposed right after). */
  dispose?(): void;
}

/** A widget module: the default export of src/widgets/<id>/index.ts, loaded lazily. */
export interface WidgetModule<S extends Schema = Schema> {
  readonly schema: S;
  /**
   * Keeps fields that depend on each other consistent, on the state read from a link and on every change
   * (e.g. a step index within the number of steps a setting gives). Pure; returns `state` itself when it is
   * already consistent.
   */
  normalize?(state: StateOf<S>, previous: StateOf<S>): StateOf<S>;
  /** What `normalize` corrects in a link's state, as sentences for the frame's notice (e.g. a step past the last). */
  linkProblems?(state: StateOf<S>, lang: Lang): string[];
  /**
   * The figure's current state in words, plain text in `lang`: what is drawn and its key values ("Hermite curve
   * from p0 (−4.00, −1.50) to p1 (3.00, 1.00), Q(0.35) = (−0.90, 1.20)"). Pure (math from src/core). The host
   * puts it into the main view's accessible description, updated when the state has changed and is still (not
   * per frame of a drag), and the print handout uses it as the picture's alternative text.
   */
  describe?(state: StateOf<S>, lang: Lang): string;
  mount(host: HTMLElement, context: WidgetContext<S>): WidgetInstance;
}

/** Identity helper that keeps the schema's precise type for mount's context. */
export function defineWidget<S extends Schema>(module: WidgetModule<S>): WidgetModule<S> {
  return module;
}
