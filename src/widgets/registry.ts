import type { ChapterId } from './chapters';
import type { Schema } from './schema';
import type { WidgetModule } from './types';

/** One registered widget: its id (the `?embed=` value), title, lecture chapter and lazy loader. */
export interface WidgetEntry {
  readonly id: string;
  readonly title: string;
  /** Chapter id in src/widgets/chapters.ts (checked by the compiler). */
  readonly chapter: ChapterId;
  /** One-line summary for the lecture page and the embed picker. */
  readonly summary: string;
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
  {
    id: 'hermite',
    title: 'Hermite curves',
    chapter: 'hermite',
    summary: 'Drag p0, p1 and the tangents v0, v1; scrub t and watch Q(t) = [t³ t² t 1]·M_H·G.',
    load: lazy(() => import('./hermite/index')),
  },
  {
    id: 'fixture-3d',
    title: '3D handles (test fixture)',
    chapter: 'surfaces',
    summary: 'Test-only: two draggable 3D points and an arrow in an orbit view.',
    load: lazy(() => import('./fixture-3d/index')),
    testOnly: true,
  },
  {
    id: 'fixture-parts',
    title: 'Shared 2D parts (test fixture)',
    chapter: 'bezier',
    summary: 'Test-only: a point list, a step player and a parameter control.',
    load: lazy(() => import('./fixture-parts/index')),
    testOnly: true,
  },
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
