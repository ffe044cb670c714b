import type { WidgetModule } from './types';

/** One registered widget: its id (the `?embed=` value), title, lecture chapter and lazy loader. */
export interface WidgetEntry {
  readonly id: string;
  readonly title: string;
  /** Chapter id in src/app/chapters.ts. */
  readonly chapter: string;
  /** One-line summary for the lecture page and the embed picker. */
  readonly summary: string;
  readonly load: () => Promise<WidgetModule>;
}

/** Every widget, in lecture order. Each loader is its own code chunk. */
export const WIDGETS: readonly WidgetEntry[] = [
  {
    id: 'hermite',
    title: 'Hermite curves',
    chapter: 'hermite',
    summary: 'Drag p0, p1 and the tangents v0, v1; scrub t and watch Q(t) = [t³ t² t 1]·M_H·G.',
    load: () => import('./hermite/index').then((m) => m.default as unknown as WidgetModule),
  },
];

export function widgetById(id: string): WidgetEntry | undefined {
  return WIDGETS.find((w) => w.id === id);
}
