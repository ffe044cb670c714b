/**
 * The student's task results, kept in this browser only (localStorage; nothing leaves the machine): per
 * task its best score, whether it was solved, whether its solution was shown, and the link of the answer
 * that scored best (an answer can be handed in as a link). Written by task mode, read by the task sheet.
 */
export interface TaskRecord {
  /** Best score of a check made by the student, in [0, 1] (checks after Show solution do not count). */
  readonly best: number;
  readonly solved: boolean;
  /** Show solution was pressed. */
  readonly shown: boolean;
  /** The answer link of the best check (the current one when nothing scored yet). */
  readonly link: string;
  /** When it was last checked (ISO time). */
  readonly at: string;
}

const KEY = 'inbetween.tasks';

/** The key of a task in the record: `<widget>/<task>`. */
export const taskKey = (widget: string, task: string) => `${widget}/${task}`;

function isRecord(x: unknown): x is TaskRecord {
  if (x === null || typeof x !== 'object') return false;
  const r = x as Record<string, unknown>;
  return typeof r.best === 'number' && r.best >= 0 && r.best <= 1 && typeof r.solved === 'boolean' && typeof r.shown === 'boolean' && typeof r.link === 'string' && typeof r.at === 'string';
}

/** Every record kept (a damaged or foreign entry is left out). */
export function readScores(storage: Storage | null = safeStorage()): Map<string, TaskRecord> {
  const out = new Map<string, TaskRecord>();
  try {
    const parsed: unknown = JSON.parse(storage?.getItem(KEY) ?? '{}');
    if (parsed && typeof parsed === 'object' && !Array.isArray(parsed)) {
      for (const [k, v] of Object.entries(parsed)) if (isRecord(v)) out.set(k, v);
    }
  } catch {
    // Unreadable: start afresh.
  }
  return out;
}

/** One check's result merged into the record: the best score and its link kept, solved and shown only ever set. */
export function mergeRecord(old: TaskRecord | undefined, check: { score: number; solved: boolean; shown: boolean; link: string }, at: string): TaskRecord {
  const counts = !check.shown;
  const better = counts && (!old || check.score > old.best);
  return {
    best: better ? check.score : (old?.best ?? 0),
    solved: (old?.solved ?? false) || (counts && check.solved),
    shown: (old?.shown ?? false) || check.shown,
    link: better || !old ? check.link : old.link,
    at,
  };
}

/** Record a check of task `key`; returns the new record (storage blocked: nothing is kept). */
export function recordScore(key: string, check: { score: number; solved: boolean; shown: boolean; link: string }, storage: Storage | null = safeStorage()): TaskRecord {
  const all = readScores(storage);
  const next = mergeRecord(all.get(key), check, new Date().toISOString());
  all.set(key, next);
  try {
    storage?.setItem(KEY, JSON.stringify(Object.fromEntries(all)));
  } catch {
    // Storage blocked or full: the panel still shows the score.
  }
  return next;
}

function safeStorage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

/** The storage key (the sheet listens for changes made in other tabs). */
export const SCORES_KEY = KEY;
