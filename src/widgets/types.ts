import type { Schema, StateOf } from './schema';
import type { Stage } from '../render/stage';
import type { Theme } from '../render/theme';
import type { ActionName } from '../ui/shortcuts';

/** What the app hands a widget when mounting it. */
export interface WidgetContext<S extends Schema> {
  readonly stage: Stage;
  readonly theme: Theme;
  /** Embed mode: the widget fills the window (wheel zoom needs no modifier, no page scrolls). */
  readonly embed: boolean;
  /** Test mode: no autoplay, fixed time step, seeded randomness. */
  readonly testMode: boolean;
  /** Uniform random numbers in [0, 1): seeded (repeatable) in test mode, Math.random otherwise. */
  readonly random: () => number;
  /** The starting state, already read from the URL (bad values replaced by defaults). */
  readonly initial: StateOf<S>;
  /** Tell the app the state changed (it writes the URL). */
  readonly changed: () => void;
}

/** A mounted widget. */
export interface WidgetInstance<S extends Schema> {
  /** Release every geometry, material, DOM node and listener it created. */
  dispose(): void;
  getState(): StateOf<S>;
  setState(patch: Partial<StateOf<S>>): void;
  /** Handlers for the shared keyboard shortcuts (see src/ui/shortcuts.ts). */
  readonly actions?: Partial<Record<ActionName, () => void>>;
}

/** A widget module: the default export of src/widgets/<id>/index.ts, loaded lazily. */
export interface WidgetModule<S extends Schema = Schema> {
  readonly id: string;
  readonly schema: S;
  mount(host: HTMLElement, context: WidgetContext<S>): WidgetInstance<S>;
}

/** Identity helper that keeps the schema's precise type for mount's context. */
export function defineWidget<S extends Schema>(module: WidgetModule<S>): WidgetModule<S> {
  return module;
}
