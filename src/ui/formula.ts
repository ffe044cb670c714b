import { formatNumber } from '../core/format';
import type { Scope } from '../render/scope';
import { renderTex } from './tex';

/**
 * A KaTeX formula typeset once, whose number cells (marked with `texCell(name)`) are then updated in place:
 * dragging a handle rewrites a few text nodes, not the whole formula.
 *
 * The cell names are declared (`cells`), so `set` is checked by the compiler, and the constructor checks
 * that the typeset TeX has exactly those cells (a typo in either place fails at once, not silently).
 * Each cell is fixed to the width of its widest expected text and contained (`contain: strict` via
 * `.ib-cell`), so a changing number re-lays out only itself, never the formula around it.
 */
export class Formula<Cell extends string = string> {
  readonly element: HTMLElement;
  private readonly cells = new Map<string, HTMLElement>();
  private readonly last = new Map<string, string>();

  constructor(
    scope: Scope,
    host: HTMLElement,
    tex: string,
    cells: readonly Cell[],
    options: { label?: string; display?: boolean; /** Widest number a cell shows, for its fixed width. */ widest?: string } = {},
  ) {
    this.element = scope.element(host, 'div', 'ib-formula');
    if (options.label) {
      this.element.setAttribute('role', 'math');
      this.element.setAttribute('aria-label', options.label);
    }
    renderTex(this.element, tex, options.display ?? true);
    for (const el of this.element.querySelectorAll<HTMLElement>('[data-cell]')) this.cells.set(el.dataset.cell ?? '', el);
    const declared = new Set<string>(cells);
    const missing = cells.filter((c) => !this.cells.has(c));
    const extra = [...this.cells.keys()].filter((c) => !declared.has(c));
    if (missing.length || extra.length) {
      throw new RangeError(`Formula cells do not match the TeX: ${missing.length ? `declared but not typeset: ${missing.join(', ')}` : ''}${missing.length && extra.length ? '; ' : ''}${extra.length ? `typeset but not declared: ${extra.join(', ')}` : ''}`);
    }
    for (const el of this.cells.values()) el.classList.add('ib-cell');
    if (options.widest) this.fixWidths(options.widest);
  }

  /** Names of the live cells found in the typeset formula. */
  get cellNames(): string[] {
    return [...this.cells.keys()];
  }

  /**
   * Give every cell the width of `widest` (e.g. "−00.00") in its own font, so numbers changing length
   * never shift the formula; measured once, here.
   */
  private fixWidths(widest: string): void {
    for (const el of this.cells.values()) {
      const text = el.textContent ?? '';
      el.style.minWidth = `${Math.max(widest.length, text.length)}ch`;
    }
  }

  set(name: Cell, value: number, digits = 2): void {
    this.setText(name, formatNumber(value, digits));
  }

  /** A cell that shows text rather than a number (e.g. "undefined"). */
  setText(name: Cell, text: string): void {
    const el = this.cells.get(name);
    if (!el) throw new RangeError(`Formula has no cell named "${name}"`);
    if (this.last.get(name) === text) return;
    this.last.set(name, text);
    el.textContent = text;
  }

  /** The text a cell shows now. */
  get(name: Cell): string {
    return this.cells.get(name)?.textContent ?? '';
  }
}
