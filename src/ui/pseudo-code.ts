import type { Scope } from '../render/scope';
import { appendRichText } from './controls';
import './pseudo-code.css';

export interface PseudoCodeLine {
  /** The line's text; `$…$` is TeX. */
  readonly text: string;
  /** Indentation level (0 = flush). */
  readonly indent?: number;
  /** A comment shown dimmed at the end of the line (`$…$` is TeX). */
  readonly comment?: string;
}

/**
 * An algorithm as printed on a slide, one line per row, typeset once; `highlight` marks the lines the
 * current step executes (a class and aria-current, so the highlight is announced as well as seen).
 */
export class PseudoCode {
  readonly element: HTMLElement;
  private readonly rows: HTMLElement[] = [];
  private current: readonly number[] = [];

  constructor(scope: Scope, host: HTMLElement, lines: readonly PseudoCodeLine[], label: string) {
    this.element = scope.element(host, 'ol', 'ib-pseudo');
    this.element.setAttribute('aria-label', label);
    for (const line of lines) {
      const li = document.createElement('li');
      li.style.setProperty('--ib-indent', String(line.indent ?? 0));
      appendRichText(li, line.text);
      if (line.comment) {
        const c = document.createElement('span');
        c.className = 'ib-pseudo-comment';
        appendRichText(c, line.comment);
        li.append(' ', c);
      }
      this.element.appendChild(li);
      this.rows.push(li);
    }
  }

  /** Highlight these line indices (0-based), un-highlight the others. */
  highlight(lines: readonly number[]): void {
    if (lines.length === this.current.length && lines.every((l, i) => l === this.current[i])) return;
    for (const i of this.current) {
      this.rows[i]?.classList.remove('ib-pseudo-current');
      this.rows[i]?.removeAttribute('aria-current');
    }
    this.current = [...lines];
    for (const i of lines) {
      this.rows[i]?.classList.add('ib-pseudo-current');
      this.rows[i]?.setAttribute('aria-current', 'step');
    }
  }

  /** The highlighted line indices. */
  get highlighted(): readonly number[] {
    return this.current;
  }
}
