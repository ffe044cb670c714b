import { defineStrings, type Lang } from '../ui/i18n';
import type { WidgetEntry } from '../widgets/registry';

/** The block's summary (the lecture page's chunk; the rest of the words load with the block). */
const STRINGS = defineStrings({ en: { practise: 'Practise: this chapter’s tasks' }, pl: { practise: 'Ćwiczenia: zadania z tego rozdziału' } });

/**
 * The lecture page's "Practise" block at the end of a chapter (issue 30): a closed <details>; opening it
 * loads the task sheet's code and the chapter's task declarations (src/app/task-sheet.ts) and lists them.
 * Null when none of the chapter's widgets has tasks.
 */
export function practiseBlock(entries: readonly WidgetEntry[], lang: Lang): HTMLElement | null {
  const withTasks = entries.filter((w) => w.tasks);
  if (withTasks.length === 0) return null;
  const details = document.createElement('details');
  details.className = 'ib-practise';
  const head = document.createElement('summary');
  head.textContent = STRINGS[lang].practise;
  const body = document.createElement('div');
  body.className = 'ib-practise-body';
  details.append(head, body);
  let filled = false;
  details.addEventListener('toggle', () => {
    if (!details.open || filled) return;
    filled = true;
    void import('./task-sheet').then((m) => m.fillPractise(body, withTasks, lang));
  });
  return details;
}
