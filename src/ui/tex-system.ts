import { texCell } from './tex';

/**
 * TeX for a linear system A·x = B typeset once with live number cells (see Formula): every entry of A is
 * a cell `${aPrefix}${row}${col}` unless `fixed` gives it as constant TeX (the 1s and 0s of a row of
 * powers), every entry of B a cell `${bPrefix}${row}${col}`. Shared by the widgets that show the system
 * a curve's constraints make ("four constraints determine a cubic", the natural cubic's T·[a b c d]ᵀ).
 */
export interface LinearSystemTexOptions {
  /** Number of equations (rows). */
  readonly rows: number;
  /** TeX of the unknowns, one per column of A: e.g. ['\\mathbf{a}', '\\mathbf{b}', '\\mathbf{c}', '\\mathbf{d}']. */
  readonly unknowns: readonly string[];
  /** Columns of B (1, or the coordinates x, y of vector unknowns). */
  readonly rhsColumns: number;
  /** TeX naming each equation's left-hand side, e.g. 'Q(t_1)', "Q'(t_2)": shown as a column before B. */
  readonly rhsNames?: readonly string[];
  /** A constant entry of A as TeX (not a live cell), or null for a cell. */
  readonly fixed?: (row: number, col: number) => string | null;
  readonly aPrefix?: string;
  readonly bPrefix?: string;
  /** Digits the cells start with (Formula.set decides later). */
  readonly digits?: number;
}

export interface LinearSystemTex {
  readonly tex: string;
  /** The live cells, for Formula's declared cell list. */
  readonly cells: readonly string[];
  /** The cell name of A's entry (row, col), or null when it is fixed. */
  aCell(row: number, col: number): string | null;
  /** The cell name of B's entry (row, col). */
  bCell(row: number, col: number): string;
}

export function texLinearSystem(o: LinearSystemTexOptions): LinearSystemTex {
  const a = o.aPrefix ?? 'A';
  const b = o.bPrefix ?? 'B';
  const digits = o.digits ?? 2;
  const n = o.unknowns.length;
  const cells: string[] = [];
  const aNames: (string | null)[][] = [];
  const aRows: string[] = [];
  for (let r = 0; r < o.rows; r++) {
    const names: (string | null)[] = [];
    const entries: string[] = [];
    for (let c = 0; c < n; c++) {
      const constant = o.fixed?.(r, c) ?? null;
      if (constant !== null) {
        names.push(null);
        entries.push(constant);
      } else {
        const name = `${a}${r}${c}`;
        names.push(name);
        cells.push(name);
        entries.push(texCell(name, 0, digits));
      }
    }
    aNames.push(names);
    aRows.push(entries.join(' & '));
  }
  const bRows: string[] = [];
  for (let r = 0; r < o.rows; r++) {
    const entries: string[] = [];
    for (let c = 0; c < o.rhsColumns; c++) {
      const name = `${b}${r}${c}`;
      cells.push(name);
      entries.push(texCell(name, 0, digits));
    }
    bRows.push(entries.join(' & '));
  }
  const matrix = (rows: readonly string[]) => `\\begin{bmatrix} ${rows.join(' \\\\ ')} \\end{bmatrix}`;
  const names = o.rhsNames ? ` = ${matrix(o.rhsNames)}` : '';
  const tex = `${matrix(aRows)} ${matrix(o.unknowns)}${names} = ${matrix(bRows)}`;
  return {
    tex,
    cells,
    aCell: (row, col) => aNames[row]?.[col] ?? null,
    bCell: (row, col) => `${b}${row}${col}`,
  };
}
