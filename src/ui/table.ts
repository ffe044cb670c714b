import type { Scope } from '../render/scope';
import { appendRichText } from './controls';
import './table.css';

/** One row or column of a Table: a name (code and tests use it) and a header (`$…$` is TeX). */
export interface TableAxis<N extends string> {
  readonly name: N;
  readonly header: string;
  /** Rows only: a colour swatch before the header (the curve or point the row describes). */
  readonly color?: string;
}

export interface TableOptions<R extends string, C extends string> {
  /** The visible caption, also the table's accessible name (`$…$` is TeX). */
  readonly caption: string;
  readonly rows: readonly TableAxis<R>[];
  readonly columns: readonly TableAxis<C>[];
}

/**
 * A small accessible HTML table whose cells are updated in place by name: headers (rich text) are built
 * once, `set(row, column, text)` rewrites one text node only when its text changed, so a table refreshed on
 * every drag move costs a few string compares. Cells hold plain text, never HTML. Rows have `<th
 * scope="row">` headers and columns `<th scope="col">`, so a screen reader reads each cell with both; cells
 * carry `data-row` and `data-col` for tests.
 */
export class Table<R extends string, C extends string> {
  readonly element: HTMLTableElement;
  private readonly cells = new Map<string, HTMLTableCellElement>();
  private readonly rows = new Map<R, HTMLTableRowElement>();

  constructor(scope: Scope, host: HTMLElement, options: TableOptions<R, C>) {
    const table = scope.element(host, 'table', 'ib-table');
    const caption = table.createCaption();
    appendRichText(caption, options.caption);
    const head = table.createTHead().insertRow();
    head.appendChild(document.createElement('td'));
    for (const c of options.columns) {
      const th = document.createElement('th');
      th.scope = 'col';
      appendRichText(th, c.header);
      head.appendChild(th);
    }
    const body = table.createTBody();
    for (const r of options.rows) {
      const tr = body.insertRow();
      tr.dataset.row = r.name;
      const th = document.createElement('th');
      th.scope = 'row';
      if (r.color) {
        const swatch = document.createElement('span');
        swatch.className = 'ib-table-swatch';
        swatch.style.background = r.color;
        swatch.setAttribute('aria-hidden', 'true');
        th.appendChild(swatch);
      }
      appendRichText(th, r.header);
      tr.appendChild(th);
      for (const c of options.columns) {
        const td = tr.insertCell();
        td.dataset.row = r.name;
        td.dataset.col = c.name;
        this.cells.set(key(r.name, c.name), td);
      }
      this.rows.set(r.name, tr);
    }
    this.element = table;
  }

  /** Show `text` in a cell (no DOM write when it already shows it). */
  set(row: R, column: C, text: string): void {
    const td = this.cell(row, column);
    if (td.textContent !== text) td.textContent = text;
  }

  /** The text a cell shows now. */
  get(row: R, column: C): string {
    return this.cell(row, column).textContent ?? '';
  }

  /** Grey a row out (what it describes is hidden) without removing it: the layout does not jump. */
  setRowDimmed(row: R, dimmed: boolean): void {
    const tr = this.rows.get(row);
    if (!tr) throw new RangeError(`Table has no row named "${row}"`);
    tr.classList.toggle('ib-table-dimmed', dimmed);
  }

  private cell(row: R, column: C): HTMLTableCellElement {
    const td = this.cells.get(key(row, column));
    if (!td) throw new RangeError(`Table has no cell "${row}", "${column}"`);
    return td;
  }
}

function key(row: string, column: string): string {
  return `${row}\u0000${column}`;
}
