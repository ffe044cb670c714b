import type { Lang, StringTable } from '../ui/i18n';
import type { ChapterId } from './chapters';
import { STRINGS as ARM } from './arm/strings';
import { STRINGS as FIXTURE_3D } from './fixture-3d/strings';
import { STRINGS as FIXTURE_PARTS } from './fixture-parts/strings';
import { STRINGS as FIXTURE_FAIL } from './fixture-fail/strings';
import { STRINGS as BEZIER } from './bezier/strings';
import { STRINGS as BSPLINE } from './bspline/strings';
import { STRINGS as CATMULL_ROM } from './catmull-rom/strings';
import { STRINGS as CONTINUITY } from './continuity/strings';
import { STRINGS as CUBIC_COMPARE } from './cubic-compare/strings';
import { STRINGS as CUBIC } from './cubic/strings';
import { STRINGS as HERMITE } from './hermite/strings';
import { STRINGS as ROBOT_HAMMER } from './robot-hammer/strings';
import { STRINGS as KEYFRAMES } from './keyframes/strings';
import { STRINGS as NATURAL_CUBIC } from './natural-cubic/strings';
import { STRINGS as SCENE_GRAPH } from './scene-graph/strings';
import { STRINGS as FRENET } from './frenet/strings';
import { STRINGS as PARALLEL_TRANSPORT } from './parallel-transport/strings';
import { STRINGS as RIBBON } from './ribbon/strings';
import { STRINGS as TRANSFORMS } from './transforms/strings';
import { STRINGS as LINEAR } from './linear/strings';
import { STRINGS as PARAMETRIC } from './parametric/strings';
import { STRINGS as MOTION } from './motion/strings';
import { STRINGS as SURFACE } from './surface/strings';
import type { Schema } from './schema';
import type { WidgetModule } from './types';

/**
 * The strings every widget's table has (src/widgets/<id>/strings.ts), loaded with the registry (small) so
 * the page can name and introduce a widget before its code arrives.
 */
export type EntryKey =
  /** The section heading and the widget's accessible name. */
  | 'title'
  /** One line for the embed picker and the README gallery. */
  | 'summary'
  /** A few sentences for the lecture page, in the lecture's words and notation (`$…$` is TeX). */
  | 'intro'
  /** What the picture shows, in words: the accessible description and the printed picture's alt text. */
  | 'description';

/** One registered widget: its id (the `?embed=` value), lecture chapter, strings and lazy loader. */
export interface WidgetEntry {
  readonly id: string;
  /** Chapter id in src/widgets/chapters.ts (checked by the compiler). */
  readonly chapter: ChapterId;
  readonly strings: StringTable<EntryKey>;
  readonly load: () => Promise<WidgetModule>;
  /** Only in test mode (`?test=1`): fixtures for the shared parts, never on the lecture page. */
  readonly testOnly?: boolean;
}

/**
 * A lazy loader for a widget module (its own code chunk), typed without casts: the host always hands a
 * widget a context built from that widget's own schema, so its precise schema type may be erased here.
 */
export function lazy<S extends Schema>(load: () => Promise<{ default: WidgetModule<S> }>): () => Promise<WidgetModule> {
  return () => load().then((m) => m.default);
}

/** Every widget, in lecture order. Each loader is its own code chunk. */
const ALL: readonly WidgetEntry[] = [
  { id: 'transforms', chapter: 'modeling', strings: TRANSFORMS, load: lazy(() => import('./transforms/index')) },
  { id: 'robot-hammer', chapter: 'model-world', strings: ROBOT_HAMMER, load: lazy(() => import('./robot-hammer/index')) },
  { id: 'arm', chapter: 'hierarchy', strings: ARM, load: lazy(() => import('./arm/index')) },
  { id: 'scene-graph', chapter: 'scene-graph', strings: SCENE_GRAPH, load: lazy(() => import('./scene-graph/index')) },
  { id: 'keyframes', chapter: 'keyframing', strings: KEYFRAMES, load: lazy(() => import('./keyframes/index')) },
  { id: 'linear', chapter: 'keyframing', strings: LINEAR, load: lazy(() => import('./linear/index')) },
  { id: 'parametric', chapter: 'parametric', strings: PARAMETRIC, load: lazy(() => import('./parametric/index')) },
  { id: 'cubic', chapter: 'cubic', strings: CUBIC, load: lazy(() => import('./cubic/index')) },
  { id: 'natural-cubic', chapter: 'cubic', strings: NATURAL_CUBIC, load: lazy(() => import('./natural-cubic/index')) },
  { id: 'continuity', chapter: 'continuity', strings: CONTINUITY, load: lazy(() => import('./continuity/index')) },
  { id: 'hermite', chapter: 'hermite', strings: HERMITE, load: lazy(() => import('./hermite/index')) },
  { id: 'bezier', chapter: 'bezier', strings: BEZIER, load: lazy(() => import('./bezier/index')) },
  { id: 'bspline', chapter: 'bspline', strings: BSPLINE, load: lazy(() => import('./bspline/index')) },
  { id: 'catmull-rom', chapter: 'catmull-rom', strings: CATMULL_ROM, load: lazy(() => import('./catmull-rom/index')) },
  { id: 'cubic-compare', chapter: 'cubic-compare', strings: CUBIC_COMPARE, load: lazy(() => import('./cubic-compare/index')) },
  { id: 'frenet', chapter: 'framing', strings: FRENET, load: lazy(() => import('./frenet/index')) },
  { id: 'parallel-transport', chapter: 'framing', strings: PARALLEL_TRANSPORT, load: lazy(() => import('./parallel-transport/index')) },
  { id: 'ribbon', chapter: 'framing', strings: RIBBON, load: lazy(() => import('./ribbon/index')) },
  { id: 'motion', chapter: 'animation-paths', strings: MOTION, load: lazy(() => import('./motion/index')) },
  { id: 'surface', chapter: 'surfaces', strings: SURFACE, load: lazy(() => import('./surface/index')) },
  { id: 'fixture-3d', chapter: 'surfaces', strings: FIXTURE_3D, load: lazy(() => import('./fixture-3d/index')), testOnly: true },
  { id: 'fixture-fail', chapter: 'hierarchy', strings: FIXTURE_FAIL, load: lazy(() => import('./fixture-fail/index')), testOnly: true },
  { id: 'fixture-parts', chapter: 'bezier', strings: FIXTURE_PARTS, load: lazy(() => import('./fixture-parts/index')), testOnly: true },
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
