/**
 * The task messages a widget sends to its hosting page (issue 30; the protocol is in protocol.ts). Here,
 * not in protocol.ts, so that they load with task mode rather than with every embed. Pure.
 */
/** A task as a hosting page sees it (`inbetween:tasks`). */
export interface TaskSummary {
  readonly id: string;
  readonly title: string;
}

/** The reply to `inbetween:getTasks`. */
export function tasksMessage(id: string, requestId: string | number | null, tasks: readonly TaskSummary[]) {
  return { type: 'inbetween:tasks', id, requestId, tasks: tasks.map((t) => ({ id: t.id, title: t.title })) } as const;
}

/** What a check found: the task (null when there is none to check), its score in [0, 1], the hint shown. */
export interface TaskScore {
  readonly task: string | null;
  readonly score: number | null;
  readonly solved: boolean;
  readonly hint: string | null;
  /** The model answer was shown (Show solution): a solved state then does not count as the student's. */
  readonly shown: boolean;
}

/** `inbetween:score`: the reply to `inbetween:check` (with its requestId) or a check in task mode (without). */
export function scoreMessage(id: string, score: TaskScore, requestId?: string | number | null) {
  const body = { type: 'inbetween:score', id, task: score.task, score: score.score, solved: score.solved, hint: score.hint, shown: score.shown } as const;
  return requestId === undefined ? body : { ...body, requestId };
}
