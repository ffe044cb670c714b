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
  transforms: () => import('./transforms/tasks'),
  'robot-hammer': () => import('./robot-hammer/tasks'),
  'scene-graph': () => import('./scene-graph/tasks'),
  keyframes: () => import('./keyframes/tasks'),
  linear: () => import('./linear/tasks'),
  parametric: () => import('./parametric/tasks'),
  cubic: () => import('./cubic/tasks'),
  'natural-cubic': () => import('./natural-cubic/tasks'),
  bspline: () => import('./bspline/tasks'),
  'catmull-rom': () => import('./catmull-rom/tasks'),
  'cubic-compare': () => import('./cubic-compare/tasks'),
  motion: () => import('./motion/tasks'),
  surface: () => import('./surface/tasks'),
  frenet: () => import('./frenet/tasks'),
  'parallel-transport': () => import('./parallel-transport/tasks'),
  ribbon: () => import('./ribbon/tasks'),
};

/** A widget without tasks yet. */
const NONE: TaskModule = { schema: {}, tasks: [] };

/** The widget's task declarations (no tasks when it has no tasks.ts). */
export async function loadTasks(id: WidgetId): Promise<TaskModule> {
  const load = TASK_LOADERS[id];
  return load ? ((await load()).default as unknown as TaskModule) : NONE;
}
