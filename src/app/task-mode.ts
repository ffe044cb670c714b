import { fill, pick, type Lang } from '../ui/i18n';
import { unrecorded } from '../ui/history';
import { afterGesture, inGesture } from '../ui/interaction';
import { TaskPanel } from '../ui/task-panel';
import { widgets, type WidgetEntry } from '../widgets/registry';
import { taskText, type TaskDeclaration, type TaskModule } from '../widgets/tasks';
import type { InboundMessage } from './protocol';
import { scoreMessage, tasksMessage, type TaskScore, type TaskSummary } from './task-protocol';
import { TASK_STRINGS } from './task-strings';
import { recordScore, taskKey } from './task-scores';
import { readParam } from './url';
import type { WidgetHost } from './widget-host';

/**
 * Task mode (issue 30), loaded only when a task is asked for: `?embed=<id>&task=<task-id>` (the panel,
 * checks, Show solution, Next task, scores kept in this browser), `inbetween:getTasks` and
 * `inbetween:check` from a hosting page (src/app/deck-bridge.ts). The declarations are the widget's
 * `src/widgets/<id>/tasks.ts` (src/widgets/tasks.ts has the contract).
 */

type State = Record<string, unknown>;
type Task = TaskDeclaration<State>;

/** Show solution's tween, in ms (a jump under prefers-reduced-motion). */
const TWEEN_MS = 600;

interface Session {
  readonly host: WidgetHost;
  readonly task: Task;
  readonly tasks: readonly Task[];
  shown: boolean;
  panel: TaskPanel | null;
  tweening: boolean;
}

const sessions = new WeakMap<WidgetHost, Session>();

/** A widget's task declarations (null when it has none or they fail to load). */
export async function tasksOf(entry: WidgetEntry): Promise<TaskModule | null> {
  try {
    return (await entry.tasks?.()) ?? null;
  } catch (err) {
    console.error(err);
    return null;
  }
}

/** Each task's id and title in a language (`inbetween:tasks`, the task sheet). */
export async function taskSummaries(entry: WidgetEntry, lang: Lang): Promise<TaskSummary[]> {
  const module = await tasksOf(entry);
  return (module?.tasks ?? []).map((t) => ({ id: t.id, title: taskText(t, lang).title }));
}

/** A check of a state: the score, solved, and the hint of the mistake found (in the page's language). */
export function evaluate(task: Task, state: State, lang: Lang, shown: boolean): TaskScore {
  const verdict = task.check(state);
  const score = Math.min(1, Math.max(0, Number.isFinite(verdict.score) ? verdict.score : 0));
  const hints = taskText(task, lang).hints as Readonly<Record<string, string>>;
  const hint = verdict.mistake !== undefined && !verdict.solved ? (hints[verdict.mistake] ?? null) : null;
  return { task: task.id, score, solved: verdict.solved, hint, shown };
}

/** A hosting page's `inbetween:getTasks` or `inbetween:check` (src/app/deck-bridge.ts), answered through `reply`. */
export async function answer(host: WidgetHost, m: InboundMessage, reply: (message: object) => void): Promise<void> {
  if (m.kind === 'getTasks') reply(tasksMessage(host.entry.id, m.requestId, await taskSummaries(host.entry, host.lang)));
  else if (m.kind === 'check') reply(scoreMessage(host.entry.id, await checkFor(host, m.task), m.requestId));
}

const NO_TASK: TaskScore = { task: null, score: null, solved: false, hint: null, shown: false };

/** `inbetween:check`: the open task (task mode) or the one named, on the widget's state now; unrecorded. */
export async function checkFor(host: WidgetHost, name: string | null): Promise<TaskScore> {
  await host.load();
  const state = host.getState();
  if (!state) return NO_TASK;
  const session = sessions.get(host);
  if (session && (name === null || name === session.task.id)) return evaluate(session.task, state, host.lang, session.shown);
  if (name === null) return NO_TASK;
  const task = (await tasksOf(host.entry))?.tasks.find((t) => t.id === name);
  return task ? evaluate(task as Task, state, host.lang, false) : { ...NO_TASK, task: name };
}

/**
 * Task mode's start (WidgetHost.prepare): the task's start state for the fields the link does not set (an
 * answer link keeps its own), or a notice naming the widget's tasks when there is no such task; once
 * mounted, the panel.
 */
export async function openTask(host: WidgetHost, name: string, inLink: (field: string) => boolean, reducedMotion: boolean): Promise<{ patch: State; problems: string[]; started?: () => void }> {
  const s = pick(host.lang, TASK_STRINGS);
  const problems: string[] = [];
  const check = readParam('check');
  if (check !== null && check !== 'live') problems.push(fill(s.badCheck, { value: check.slice(0, 20) }));
  const module = await tasksOf(host.entry);
  const tasks = (module?.tasks ?? []) as readonly Task[];
  const task = tasks.find((t) => t.id === name);
  if (!task) {
    problems.push(tasks.length ? fill(s.unknownTask, { task: name.slice(0, 40), list: tasks.map((t) => t.id).join(', ') }) : s.noTasks);
    return { patch: {}, problems };
  }
  const patch: State = {};
  for (const [field, value] of Object.entries(task.start ?? {})) if (!inLink(field)) patch[field] = value;
  return { patch, problems, started: () => startPanel(host, task, tasks, check === 'live', reducedMotion) };
}

function startPanel(host: WidgetHost, task: Task, tasks: readonly Task[], live: boolean, reducedMotion: boolean): void {
  const s = pick(host.lang, TASK_STRINGS);
  const text = taskText(task, host.lang);
  const session: Session = { host, task, tasks, shown: false, panel: null, tweening: false };
  sessions.set(host, session);
  session.panel = new TaskPanel(host.frame, host.body, text.title, text.prompt, s, {
    check: () => studentCheck(session),
    showSolution: () => showSolution(session, reducedMotion),
    next: () => void nextTask(session),
  }, live);
  if (!live) return;
  // Checked as the student goes: once per change, after a drag has ended (a check per move is not needed).
  let pending = false;
  host.observe((event) => {
    if (event !== 'changed' || session.tweening || pending) return;
    pending = true;
    requestAnimationFrame(() => {
      const run = () => {
        pending = false;
        if (!session.tweening) studentCheck(session);
      };
      if (inGesture()) afterGesture(run);
      else run();
    });
  });
}

/** A check the student made (Check, a live change, Show solution): shown, recorded, told to the hosting page. */
function studentCheck(session: Session): TaskScore | null {
  const { host, task } = session;
  const state = host.getState();
  if (!state) return null;
  const result = evaluate(task, state, host.lang, session.shown);
  const s = pick(host.lang, TASK_STRINGS);
  const line = `${fill(s.score, { score: Math.round((result.score ?? 0) * 100) })} ${result.solved && !session.shown ? s.solved : session.shown ? s.shown : s.notYet}`;
  session.panel?.show(line, result.hint ?? '', result.solved && !session.shown);
  recordScore(taskKey(host.entry.id, task.id), { score: result.score ?? 0, solved: result.solved, shown: session.shown, link: host.link() });
  if (window.parent !== window) window.parent.postMessage(scoreMessage(host.entry.id, result), readParam('origin') || '*');
  return result;
}

/** Numbers, vectors and point lists of one shape blend; anything else switches at the end. */
function blend(from: unknown, to: unknown, k: number): unknown {
  if (typeof from === 'number' && typeof to === 'number') return from + (to - from) * k;
  if (Array.isArray(from) && Array.isArray(to) && from.length === to.length) {
    const out = from.map((f, i) => blend(f, to[i], k));
    return out.every((x, i) => typeof x === typeof to[i]) ? out : k < 1 ? from : to;
  }
  return k < 1 ? from : to;
}

/**
 * Show solution: the state moves to the model answer in a short tween through the store (frames unrecorded,
 * then the whole move is one undo step), a jump under reduced motion; the task is marked shown, not solved.
 */
function showSolution(session: Session, reducedMotion: boolean): void {
  const { host, task } = session;
  const state = host.getState();
  if (!state || session.tweening) return;
  const target = task.answer(state) as State;
  const from: State = {};
  for (const key of Object.keys(target)) from[key] = state[key];
  session.shown = true;
  const finish = () => {
    session.tweening = true;
    unrecorded(() => host.setState(from));
    host.setState(target);
    session.tweening = false;
    studentCheck(session);
  };
  if (reducedMotion) {
    finish();
    return;
  }
  session.tweening = true;
  const t0 = performance.now();
  const frame = (now: number) => {
    const u = Math.min(1, (now - t0) / TWEEN_MS);
    if (u >= 1) {
      finish();
      return;
    }
    const k = u * u * (3 - 2 * u);
    const patch: State = {};
    for (const key of Object.keys(target)) patch[key] = blend(from[key], target[key], k);
    unrecorded(() => host.setState(patch));
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
}

/** A task's link: its widget in task mode, keeping the page's language, theme and checking mode. */
export function taskLink(widget: string, task: string, base: string = window.location.href): string {
  const from = new URL(base);
  const url = new URL(from.pathname, from);
  url.searchParams.set('embed', widget);
  url.searchParams.set('task', task);
  for (const key of ['lang', 'theme', 'scheme', 'check', 'test', 'origin']) {
    const value = from.searchParams.get(key);
    if (value !== null) url.searchParams.set(key, value);
  }
  return url.toString();
}

/** Next task: the widget's next one, else the first of the next widget (in lecture order) that has tasks. */
async function nextTask(session: Session): Promise<void> {
  const { host, task, tasks } = session;
  const i = tasks.indexOf(task);
  if (i + 1 < tasks.length) {
    window.location.assign(taskLink(host.entry.id, tasks[i + 1].id));
    return;
  }
  const all = widgets(false).filter((w) => w.tasks);
  const start = all.findIndex((w) => w.id === host.entry.id);
  for (let k = 1; k <= all.length; k++) {
    const entry = all[(start + k) % all.length];
    const first = (await tasksOf(entry))?.tasks[0];
    if (first) {
      window.location.assign(taskLink(entry.id, first.id));
      return;
    }
  }
}
