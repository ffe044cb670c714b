import type { WidgetId } from './registry';
import type { Schema } from './schema';
import type { TaskModule } from './tasks';

/**
 * One loader per `src/widgets/<id>/tasks.ts` (issue 30), each its own code chunk. This module is itself a
 * lazy chunk (the registry's `tasks` loads it), so a plain embed carries none of these imports.
 * A new tasks.ts adds its line here (tests/unit/tasks-fixed.test.ts checks that files and lines agree).
 */
const TASK_LOADERS: Partial<Record<WidgetId, () => Promise<{ default: TaskModule<Schema> }>>> = {
  arm: () => import('./arm/tasks'),
  continuity: () => import('./continuity/tasks'),
  hermite: () => import('./hermite/tasks'),
  bezier: () => import('./bezier/tasks'),
};

/** A widget without tasks yet. */
const NONE: TaskModule = { schema: {}, tasks: [] };

/** The widget's task declarations (no tasks when it has no tasks.ts). */
export async function loadTasks(id: WidgetId): Promise<TaskModule> {
  const load = TASK_LOADERS[id];
  return load ? ((await load()).default as unknown as TaskModule) : NONE;
}
