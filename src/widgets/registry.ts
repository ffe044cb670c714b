import type { Lang, StringTable } from '../ui/i18n';
import { expectTypeset } from '../ui/typeset-table';
import type { ChapterId } from './chapters';
import { ENTRY_STRINGS } from './entry-strings';
import type { Schema } from './schema';
import type { TaskModule } from './tasks';
import { loadTypeset } from './typeset';
import type { EntryKey, WidgetModule } from './types';

export type { EntryKey } from './types';

/**
 * A widget's id: the name of its folder src/widgets/<id>/, its `?embed=` value, its key in ENTRY_STRINGS and
 * its layout class `ib-w-<id>` (tests/unit/widget-ids.test.ts checks that they all agree).
 */
export type WidgetId = keyof typeof ENTRY_STRINGS;

/** One registered widget: its id (the `?embed=` value), lecture chapter, strings and lazy loader. */
export interface WidgetEntry {
  readonly id: WidgetId;
  /** Chapter id in src/widgets/chapters.ts (checked by the compiler). */
  readonly chapter: ChapterId;
  readonly strings: StringTable<EntryKey>;
  readonly load: () => Promise<WidgetModule>;
  /**
   * Its practice tasks (`src/widgets/<id>/tasks.ts`, its own chunk), loaded only when a task is asked for;
   * a module without tasks while the widget has no tasks.ts. Test-only fixtures have none.
   */
  readonly tasks?: () => Promise<TaskModule>;
  /** Only in test mode (`?test=1`): fixtures for the shared parts, never on the lecture page. */
  readonly testOnly?: boolean;
}

/**
 * A lazy loader for a widget module (its own code chunk). The host always hands a widget a context (and a
 * store) built from that widget's own schema, so its precise schema type may be erased here: the one cast
 * (a store is invariant in its state type) stands for that.
 */
export function lazy<S extends Schema>(load: () => Promise<{ default: WidgetModule<S> }>): () => Promise<WidgetModule> {
  return () => load().then((m) => m.default as unknown as WidgetModule);
}

/** The widget's practice tasks, from src/widgets/task-loaders.ts (a chunk of its own: the loaders are not in every embed). */
const tasksLoader = (id: WidgetId) => (): Promise<TaskModule> => import('./task-loaders').then((m) => m.loadTasks(id));

/**
 * A widget's module with its formulas as the build typeset them (src/widgets/typeset.ts, from
 * src/widgets/typeset-keys.json), loaded side by side: the widget then shows its first state without KaTeX.
 */
function withTypeset(id: WidgetId, load: () => Promise<WidgetModule>): () => Promise<WidgetModule> {
  return () => Promise.all([load(), expectTypeset(loadTypeset(id))]).then(([m]) => m);
}

/** A registry entry: its strings are the id's (a typo in the id does not compile). */
function entry<S extends Schema>(id: WidgetId, chapter: ChapterId, load: () => Promise<{ default: WidgetModule<S> }>, testOnly?: true): WidgetEntry {
  const base = { id, chapter, strings: ENTRY_STRINGS[id], load: withTypeset(id, lazy(load)) };
  return testOnly ? { ...base, testOnly } : { ...base, tasks: tasksLoader(id) };
}

/** Every widget, in lecture order. Each loader is its own code chunk (`import('./<id>/index')`, checked against the id). */
const ALL: readonly WidgetEntry[] = [
  entry('transforms', 'modeling', () => import('./transforms/index')),
  entry('robot-hammer', 'model-world', () => import('./robot-hammer/index')),
  entry('arm', 'hierarchy', () => import('./arm/index')),
  entry('scene-graph', 'scene-graph', () => import('./scene-graph/index')),
  entry('keyframes', 'keyframing', () => import('./keyframes/index')),
  entry('linear', 'keyframing', () => import('./linear/index')),
  entry('parametric', 'parametric', () => import('./parametric/index')),
  entry('cubic', 'cubic', () => import('./cubic/index')),
  entry('natural-cubic', 'cubic', () => import('./natural-cubic/index')),
  entry('continuity', 'continuity', () => import('./continuity/index')),
  entry('hermite', 'hermite', () => import('./hermite/index')),
  entry('bezier', 'bezier', () => import('./bezier/index')),
  entry('bspline', 'bspline', () => import('./bspline/index')),
  entry('catmull-rom', 'catmull-rom', () => import('./catmull-rom/index')),
  entry('cubic-compare', 'cubic-compare', () => import('./cubic-compare/index')),
  entry('motion', 'animation-paths', () => import('./motion/index')),
  entry('surface', 'surfaces', () => import('./surface/index')),
  entry('frenet', 'framing', () => import('./frenet/index')),
  entry('parallel-transport', 'framing', () => import('./parallel-transport/index')),
  entry('ribbon', 'framing', () => import('./ribbon/index')),
  entry('fixture-3d', 'surfaces', () => import('./fixture-3d/index'), true),
  entry('fixture-fail', 'hierarchy', () => import('./fixture-fail/index'), true),
  entry('fixture-parts', 'bezier', () => import('./fixture-parts/index'), true),
];

/** The widgets of this page: test-only fixtures appear in test mode only. */
export function widgets(testMode: boolean): readonly WidgetEntry[] {
  return ALL.filter((w) => testMode || !w.testOnly);
}

/** The lecture's widgets (no fixtures): the lecture page, the README gallery, the bench. */
export const WIDGETS: readonly WidgetEntry[] = widgets(false);

export function widgetById(id: string, testMode = false): WidgetEntry | undefined {
  return widgets(testMode).find((w) => w.id === id);
}

/** A widget's title in a language. */
export function titleOf(entry: WidgetEntry, lang: Lang): string {
  return entry.strings[lang].title;
}
