/**
 * Practice tasks (issue 30): each widget declares at least two in `src/widgets/<id>/tasks.ts`, whose default
 * export is `defineTasks(schema, [...])`. That file is its own code chunk, loaded only when a task is asked
 * for (task mode, `inbetween:getTasks`, the task sheet, a Practise block), never by a plain embed.
 *
 * A task is data plus small pure functions of the widget's state: checks use `src/core` (e.g.
 * `continuity()`), never pixels, so the author test (tests/unit/tasks.test.ts) can run every declaration.
 */
import type { Lang } from '../ui/i18n';
import type { Schema, StateOf } from './schema';

/** A task's words in one language (`$…$` is TeX, as in the strings tables). */
export interface TaskText<M extends string> {
  readonly title: string;
  readonly prompt: string;
  /** One hint per mistake the check can recognise, naming the mistake actually made. */
  readonly hints: Readonly<Record<M, string>>;
}

/** What a check says of a state. */
export interface TaskVerdict<M extends string> {
  /** In [0, 1]; 1 exactly when solved (tolerance bands may give partial credit below). */
  readonly score: number;
  readonly solved: boolean;
  /** The recognised mistake, whose hint is shown; none when solved or when nothing specific is wrong. */
  readonly mistake?: M;
}

export interface TaskDeclaration<St, M extends string = string> {
  /** Kebab-case, unique within its widget: `?embed=<widget>&task=<id>`. */
  readonly id: string;
  readonly text: { readonly en: TaskText<M>; readonly pl: TaskText<M> };
  /** A patch of the widget's state the task opens with (fields left out keep the link's or default values). */
  readonly start?: Partial<St>;
  check(state: St): TaskVerdict<M>;
  /** The model answer, a patch of the given state (it may depend on it: "wherever P0 and P3 are"). */
  answer(state: St): Partial<St>;
  /** For each mistake, a patch of the start state that makes it (the author test checks its hint is given). */
  readonly mistakes: Readonly<Record<M, Partial<St>>>;
}

export interface TaskModule<S extends Schema = Schema> {
  readonly schema: S;
  readonly tasks: readonly TaskDeclaration<StateOf<S>>[];
}

/** Declares one task, checking that its hints, mistakes and check name the same mistakes. */
export type TaskMaker<St> = <const M extends string>(task: TaskDeclaration<St, M>) => TaskDeclaration<St>;

/**
 * A widget's tasks: `defineTasks(schema, (task) => [task({ id: 'c1', … }), …])`. The schema gives the checks
 * the widget's state type (a typo in a field does not compile); `task` checks each declaration's mistakes.
 */
export function defineTasks<S extends Schema>(schema: S, declare: (task: TaskMaker<StateOf<S>>) => readonly TaskDeclaration<StateOf<S>>[]): TaskModule<S> {
  return { schema, tasks: declare((t) => t as unknown as TaskDeclaration<StateOf<S>>) };
}

/** A task's text in one language. */
export function taskText<St>(task: TaskDeclaration<St>, lang: Lang): TaskText<string> {
  return task.text[lang];
}
