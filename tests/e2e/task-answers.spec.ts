import { expect, test } from '@playwright/test';
import { defaults, serializeState, type Schema } from '../../src/widgets/schema';
import type { TaskDeclaration, TaskModule } from '../../src/widgets/tasks';
import { openWidget, watchConsole, widgetState } from './helpers';
import bspline from '../../src/widgets/bspline/tasks';
import catmullRom from '../../src/widgets/catmull-rom/tasks';
import cubic from '../../src/widgets/cubic/tasks';
import cubicCompare from '../../src/widgets/cubic-compare/tasks';
import frenet from '../../src/widgets/frenet/tasks';
import keyframes from '../../src/widgets/keyframes/tasks';
import linear from '../../src/widgets/linear/tasks';
import motion from '../../src/widgets/motion/tasks';
import naturalCubic from '../../src/widgets/natural-cubic/tasks';
import parallelTransport from '../../src/widgets/parallel-transport/tasks';
import parametric from '../../src/widgets/parametric/tasks';
import ribbon from '../../src/widgets/ribbon/tasks';
import robotHammer from '../../src/widgets/robot-hammer/tasks';
import sceneGraph from '../../src/widgets/scene-graph/tasks';
import surface from '../../src/widgets/surface/tasks';
import transforms from '../../src/widgets/transforms/tasks';

// A task's model answer as a link (what Copy link gives, what Show solution leaves): the widget opens it, its
// normalize runs, and the state it then holds — read back from the app — still solves the task (the unit test,
// tests/unit/tasks.test.ts, checks the rest on the declarations alone).
const MODULES: Record<string, TaskModule> = {
  transforms,
  'robot-hammer': robotHammer,
  'scene-graph': sceneGraph,
  keyframes,
  linear,
  parametric,
  cubic,
  'natural-cubic': naturalCubic,
  bspline,
  'catmull-rom': catmullRom,
  'cubic-compare': cubicCompare,
  motion,
  surface,
  frenet,
  'parallel-transport': parallelTransport,
  ribbon,
} as Record<string, TaskModule>;

type State = Record<string, unknown>;
const link = (schema: Schema, st: State) => Object.fromEntries(serializeState(schema, st as never));

test.describe('task answers as links', () => {
  test.describe.configure({ timeout: 180_000 });
  for (const [id, module] of Object.entries(MODULES)) {
    test(`${id}: every task’s model answer opens solved, after the widget’s own normalize, without a notice`, async ({ page }) => {
      const problems = watchConsole(page);
      for (const raw of module.tasks) {
        const task = raw as TaskDeclaration<State>;
        const start = { ...structuredClone(defaults(module.schema)), ...structuredClone(task.start ?? {}) } as State;
        const answered = { ...start, ...structuredClone(task.answer(structuredClone(start))) };
        await openWidget(page, id, link(module.schema, answered));
        await expect(page.locator(`[data-widget="${id}"] .ib-notice`)).toBeHidden();
        expect(task.check(await widgetState<State>(page, id)), `${id} / ${task.id} answer`).toEqual({ score: 1, solved: true });
      }
      expect(problems).toEqual([]);
    });
  }
});
