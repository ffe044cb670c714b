import katex from 'katex';
import 'katex/dist/katex.min.css';
import { formatNumber } from '../core/format';

export { formatNumber, formatTick } from '../core/format';

/** What KaTeX made of each TeX (by display mode and source), cloned for every later use of the same TeX. */
const typeset = new Map<string, Node>();
/** Enough for every formula of the lecture page in one language (about 1,900 distinct), bounded for live forms. */
const TYPESET_KEPT = 4000;

/**
 * Typeset TeX into an element with KaTeX. Only `\htmlData` is trusted (it marks live number cells);
 * everything else is plain KaTeX, and errors render in red instead of throwing. KaTeX's output depends on
 * nothing but the TeX and the mode, so each is typeset once and cloned after that: the same handle name,
 * label and caption recur across widgets and on every remount (cloning is several times cheaper than
 * parsing and building, which was a large share of a widget's mount).
 */
export function renderTex(element: HTMLElement, tex: string, displayMode = false): void {
  const key = (displayMode ? 'D' : 'I') + tex;
  let node = typeset.get(key);
  if (!node) {
    const holder = element.ownerDocument.createElement('span');
    katex.render(tex, holder, {
      displayMode,
      throwOnError: false,
      strict: 'ignore',
      trust: (ctx) => ctx.command === '\\htmlData',
    });
    node = holder.firstChild!;
    if (typeset.size >= TYPESET_KEPT) typeset.clear();
    typeset.set(key, node);
  }
  element.textContent = '';
  element.appendChild(node.cloneNode(true));
}

/** TeX for a live number cell named `name`, initially showing `x`. */
export function texCell(name: string, x = 0, digits = 2): string {
  const shown = formatNumber(x, digits).replace('\u2212', '-').replace('\u2007', '\\phantom{-}');
  return `\\htmlData{cell=${name}}{${shown}}`;
}

/** TeX for a numeric matrix (row-major, as printed in the lecture); fractions shown as \tfrac when exact halves/sixths. */
export function texMatrix(M: readonly (readonly number[])[]): string {
  const entry = (x: number) => {
    for (const d of [1, 2, 3, 6]) {
      const n = Math.round(x * d);
      if (Math.abs(n / d - x) < 1e-12) {
        if (d === 1) return String(n);
        return `${n < 0 ? '-' : ''}\\tfrac{${Math.abs(n)}}{${d}}`;
      }
    }
    return x.toFixed(3);
  };
  return `\\begin{bmatrix} ${M.map((row) => row.map(entry).join(' & ')).join(' \\\\ ')} \\end{bmatrix}`;
}

/** TeX for a matrix of live cells named `${prefix}${row}${col}`. */
export function texCellMatrix(prefix: string, rows: number, cols: number, values?: (r: number, c: number) => number, digits = 2): string {
  const lines: string[] = [];
  for (let r = 0; r < rows; r++) {
    const cells: string[] = [];
    for (let c = 0; c < cols; c++) cells.push(texCell(`${prefix}${r}${c}`, values ? values(r, c) : 0, digits));
    lines.push(cells.join(' & '));
  }
  return `\\begin{bmatrix} ${lines.join(' \\\\ ')} \\end{bmatrix}`;
}
