import { appendRichText } from '../ui/controls';
import { fill, pick, type Lang } from '../ui/i18n';
import { CHAPTERS, chapterText } from '../widgets/chapters';
import { titleOf, widgets, type WidgetEntry } from '../widgets/registry';
import { download } from './export';
import { taskLink, taskSummaries } from './task-mode';
import { readScores, SCORES_KEY, taskKey, type TaskRecord } from './task-scores';
import { TASK_STRINGS } from './task-strings';
import './task-sheet.css';

/**
 * `?tasks`: the task sheet — every task of every widget by chapter, each a link that opens it in task mode,
 * with its best score kept in this browser (src/app/task-scores.ts), and "Download my results" (JSON).
 * The lecture page's Practise blocks (`practiseBlock`, one per chapter) list a chapter's tasks the same way,
 * loading this module and the declarations only when a block is opened.
 */

interface Row {
  readonly entry: WidgetEntry;
  readonly id: string;
  readonly title: string;
  readonly status: HTMLElement;
}

/** A task's status: not tried, best score, solved, solution shown, with the answer's link. */
function fillStatus(el: HTMLElement, record: TaskRecord | undefined, lang: Lang): void {
  const s = pick(lang, TASK_STRINGS);
  el.replaceChildren();
  if (!record) {
    el.textContent = s.notTried;
    el.dataset.best = '';
    return;
  }
  el.dataset.best = String(record.best);
  const marks = [fill(s.best, { score: Math.round(record.best * 100) })];
  if (record.solved) marks.push(s.solvedMark);
  if (record.shown) marks.push(s.shownMark);
  el.append(`${marks.join(' · ')} · `);
  const a = document.createElement('a');
  a.href = record.link;
  a.textContent = s.answerLink;
  el.appendChild(a);
  el.classList.toggle('ib-task-status-solved', record.solved);
}

/** A list of the tasks of some widgets, each row a link to it in task mode and its status; returns the rows. */
async function taskList(parent: HTMLElement, entries: readonly WidgetEntry[], lang: Lang): Promise<Row[]> {
  const rows: Row[] = [];
  const ul = document.createElement('ul');
  ul.className = 'ib-task-list';
  const scores = readScores();
  const lists = await Promise.all(entries.map(async (entry) => [entry, await taskSummaries(entry, lang)] as const));
  for (const [entry, tasks] of lists) {
    for (const t of tasks) {
      const li = document.createElement('li');
      li.dataset.task = taskKey(entry.id, t.id);
      const a = document.createElement('a');
      a.href = taskLink(entry.id, t.id);
      a.className = 'ib-task-link';
      appendRichText(a, t.title);
      const widget = document.createElement('span');
      widget.className = 'ib-task-widget';
      widget.textContent = ` — ${titleOf(entry, lang)} `;
      const status = document.createElement('span');
      status.className = 'ib-task-status';
      fillStatus(status, scores.get(taskKey(entry.id, t.id)), lang);
      li.append(a, widget, status);
      ul.appendChild(li);
      rows.push({ entry, id: t.id, title: t.title, status });
    }
  }
  if (rows.length) parent.appendChild(ul);
  return rows;
}

/** Rows follow the scores another tab records (the storage event). */
function followScores(rows: readonly Row[], lang: Lang): void {
  window.addEventListener('storage', (e) => {
    if (e.key !== SCORES_KEY && e.key !== null) return;
    const scores = readScores();
    for (const r of rows) fillStatus(r.status, scores.get(taskKey(r.entry.id, r.id)), lang);
  });
}

/** The results file: every task with its best score, whether solved or shown, and the answer's link. */
export function resultsFile(rows: readonly { widget: string; task: string; title: string }[], scores: ReadonlyMap<string, TaskRecord>, lang: Lang, now: Date = new Date()) {
  return {
    app: 'Inbetween',
    kind: 'task-results',
    version: 1,
    generated: now.toISOString(),
    lang,
    results: rows.map((r) => {
      const rec = scores.get(taskKey(r.widget, r.task));
      return { widget: r.widget, task: r.task, title: r.title, best: rec?.best ?? null, solved: rec?.solved ?? false, shown: rec?.shown ?? false, answer: rec?.link ?? null, checked: rec?.at ?? null };
    }),
  };
}

export async function startTaskSheet(root: HTMLElement, toc: HTMLElement | null, lang: Lang): Promise<void> {
  const s = pick(lang, TASK_STRINGS);
  document.body.classList.add('ib-task-sheet-page');
  document.title = `${s.sheetTitle} — Inbetween`;
  root.replaceChildren();
  const h = document.createElement('h2');
  h.textContent = s.sheetTitle;
  const intro = document.createElement('p');
  intro.textContent = s.sheetIntro;
  const tools = document.createElement('p');
  tools.className = 'ib-task-sheet-tools';
  const dl = document.createElement('button');
  dl.type = 'button';
  dl.className = 'ib-button ib-task-download';
  dl.textContent = s.download;
  const back = document.createElement('a');
  back.href = './';
  back.textContent = s.backToLecture;
  tools.append(dl, ' ', back);
  root.append(h, intro, tools);
  const rows: Row[] = [];
  // The chapters' task lists load one after another; a press before the last has arrived waits for it (the file
  // lists every task), and is heard however early it comes.
  let allListed = () => {};
  const listed = new Promise<void>((resolve) => (allListed = resolve));
  dl.addEventListener('click', () => {
    void listed.then(() => {
      const file = resultsFile(rows.map((r) => ({ widget: r.entry.id, task: r.id, title: r.title })), readScores(), lang);
      download('inbetween-results.json', new Blob([JSON.stringify(file, null, 2)], { type: 'application/json' }));
    });
  });
  const all = widgets(false).filter((w) => w.tasks);
  for (const chapter of CHAPTERS) {
    const inChapter = all.filter((w) => w.chapter === chapter.id);
    if (inChapter.length === 0) continue;
    const section = document.createElement('section');
    section.className = 'ib-task-chapter';
    section.id = `tasks-${chapter.id}`;
    const h3 = document.createElement('h3');
    appendRichText(h3, chapterText(chapter, lang).title);
    section.appendChild(h3);
    const found = await taskList(section, inChapter, lang);
    // A chapter whose widgets have no tasks yet is left out.
    if (found.length === 0) continue;
    rows.push(...found);
    root.appendChild(section);
    if (toc) {
      const li = document.createElement('li');
      const a = document.createElement('a');
      a.href = `#${section.id}`;
      appendRichText(a, chapterText(chapter, lang).title);
      li.appendChild(a);
      toc.appendChild(li);
    }
  }
  followScores(rows, lang);
  allListed();
  root.dataset.ready = '';
}

/** A Practise block's contents (the lecture page, when the block is opened): the chapter's tasks, and the sheet. */
export async function fillPractise(body: HTMLElement, entries: readonly WidgetEntry[], lang: Lang): Promise<void> {
  const s = pick(lang, TASK_STRINGS);
  body.replaceChildren();
  const rows = await taskList(body, entries, lang);
  followScores(rows, lang);
  if (rows.length === 0) {
    const none = document.createElement('p');
    none.textContent = s.noChapterTasks;
    body.appendChild(none);
  }
  const all = document.createElement('a');
  all.href = '?tasks';
  all.textContent = s.practiseAll;
  const p = document.createElement('p');
  p.appendChild(all);
  body.appendChild(p);
}
