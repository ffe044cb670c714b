import { appendRichText, setRichText } from './controls';
import './task-panel.css';

/** The panel's words in the page's language (the app's task strings). */
export interface TaskPanelWords {
  readonly panelLabel: string;
  readonly check: string;
  readonly checkLabel: string;
  readonly showSolution: string;
  readonly showSolutionLabel: string;
  readonly next: string;
  readonly nextLabel: string;
  readonly live: string;
}

export interface TaskPanelHandlers {
  check(): void;
  showSolution(): void;
  next(): void;
}

/**
 * Task mode's panel (issue 30): the task's title and prompt (TeX between `$…$`), Check, Show solution and
 * Next task, and the result — the score and the hint naming the mistake — in a polite live region, so a
 * screen reader hears each verdict once. DOM only: what is checked and how is the app's (src/app/task-mode.ts).
 * Native buttons, in reading order before the widget: all of it works by keyboard, no shortcut is taken.
 */
export class TaskPanel {
  readonly element: HTMLElement;
  private readonly result: HTMLElement;
  private readonly scoreLine: HTMLElement;
  private readonly hintLine: HTMLElement;

  constructor(parent: HTMLElement, before: Node | null, title: string, prompt: string, words: TaskPanelWords, handlers: TaskPanelHandlers, live: boolean) {
    const panel = document.createElement('section');
    panel.className = 'ib-task-panel';
    panel.setAttribute('aria-label', words.panelLabel.replace('{title}', title.replace(/\$/g, '')));
    const text = document.createElement('div');
    text.className = 'ib-task-text';
    const heading = document.createElement('h2');
    heading.className = 'ib-task-title';
    appendRichText(heading, title);
    const body = document.createElement('p');
    body.className = 'ib-task-prompt';
    appendRichText(body, prompt);
    text.append(heading, body);
    const actions = document.createElement('div');
    actions.className = 'ib-task-actions';
    const make = (label: string, aria: string, cls: string, fn: () => void) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = `ib-button ${cls}`;
      b.textContent = label;
      b.setAttribute('aria-label', aria);
      b.addEventListener('click', fn);
      actions.appendChild(b);
      return b;
    };
    make(words.check, words.checkLabel, 'ib-task-check', () => handlers.check());
    make(words.showSolution, words.showSolutionLabel, 'ib-task-show', () => handlers.showSolution());
    make(words.next, words.nextLabel, 'ib-task-next', () => handlers.next());
    this.result = document.createElement('div');
    this.result.className = 'ib-task-result';
    this.result.setAttribute('role', 'status');
    this.result.setAttribute('aria-live', 'polite');
    this.scoreLine = document.createElement('p');
    this.scoreLine.className = 'ib-task-score';
    this.hintLine = document.createElement('p');
    this.hintLine.className = 'ib-task-hint';
    this.result.append(this.scoreLine, this.hintLine);
    if (live) {
      const note = document.createElement('p');
      note.className = 'ib-task-live';
      note.textContent = words.live;
      actions.appendChild(note);
    }
    panel.append(text, actions, this.result);
    parent.insertBefore(panel, before);
    this.element = panel;
  }

  /**
   * Show a verdict: `score` the line with the score and the state (solved, not yet, shown), `hint` the
   * mistake's hint (TeX allowed) or ''. Unchanged text is not written again (a live check runs often).
   */
  show(score: string, hint: string, solved: boolean): void {
    setRichText(this.scoreLine, score);
    setRichText(this.hintLine, hint);
    this.hintLine.hidden = hint === '';
    this.element.classList.toggle('ib-task-solved', solved);
  }

  dispose(): void {
    this.element.remove();
  }
}
