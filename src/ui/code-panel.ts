import type { Scope } from '../render/scope';
import { appendRichText } from './controls';
import './code-panel.css';

export interface CodePanelOptions {
  /** Heading above the code; `$…$` is TeX. */
  readonly title: string;
  /** Accessible name of the listing. */
  readonly label: string;
  readonly lines: readonly string[];
}

/**
 * A short program listing (the lecture's code) with line numbers, one current line highlighted (a
 * stepper follows the program with it) and lines marked as changed (a corrected version beside the
 * slide's). Text only: the code is never parsed as HTML.
 */
export class CodePanel {
  readonly element: HTMLElement;
  private readonly heading: HTMLElement;
  private readonly list: HTMLOListElement;
  private readonly noteEl: HTMLElement;
  private rows: HTMLLIElement[] = [];
  private current = -1;

  constructor(scope: Scope, host: HTMLElement, options: CodePanelOptions) {
    this.element = scope.element(host, 'figure', 'ib-code');
    this.heading = document.createElement('figcaption');
    this.heading.className = 'ib-code-title';
    appendRichText(this.heading, options.title);
    this.list = document.createElement('ol');
    this.list.className = 'ib-code-lines';
    this.list.setAttribute('aria-label', options.label);
    this.noteEl = document.createElement('p');
    this.noteEl.className = 'ib-code-note';
    this.noteEl.hidden = true;
    this.element.append(this.heading, this.list, this.noteEl);
    this.setLines(options.lines);
  }

  /** Replace the listing; `changed` lines (0-based) are marked with the text `mark` (e.g. "≠ slide"). */
  setLines(lines: readonly string[], changed: ReadonlySet<number> = new Set(), mark = ''): void {
    this.list.replaceChildren();
    this.rows = lines.map((text, i) => {
      const li = document.createElement('li');
      li.className = 'ib-code-line';
      const code = document.createElement('code');
      code.textContent = text.length ? text : ' ';
      li.appendChild(code);
      if (changed.has(i)) {
        li.classList.add('ib-code-changed');
        if (mark) {
          const m = document.createElement('span');
          m.className = 'ib-code-mark';
          m.textContent = `  ${mark}`;
          li.appendChild(m);
        }
      }
      this.list.appendChild(li);
      return li;
    });
    const at = this.current;
    this.current = -1;
    this.highlight(at);
  }

  /** Highlight line i (0-based), or none with −1. */
  highlight(i: number): void {
    if (i === this.current) return;
    this.rows[this.current]?.classList.remove('ib-code-current');
    this.rows[this.current]?.removeAttribute('aria-current');
    this.current = i;
    const row = this.rows[i];
    if (row) {
      row.classList.add('ib-code-current');
      row.setAttribute('aria-current', 'step');
    }
  }

  get highlighted(): number {
    return this.current;
  }

  setTitle(text: string): void {
    this.heading.replaceChildren();
    appendRichText(this.heading, text);
  }

  /** A line of rich text under the code ('' hides it). */
  setNote(text: string): void {
    this.noteEl.replaceChildren();
    appendRichText(this.noteEl, text);
    this.noteEl.hidden = text === '';
  }
}
