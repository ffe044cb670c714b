/**
 * The live number cells of a TeX string (`\htmlData{cell=<name>}{<number>}`, written by `texCell`), as plain
 * string work: no DOM and no KaTeX, so the build (vite.config.ts, which typesets the recorded formulas) and
 * the page (src/ui/tex.ts, which fills those typeset formulas in) share one reading of them.
 *
 * A formula's *shape* is its TeX with every digit inside a cell written as 0. KaTeX's output for a formula
 * depends on the digits of a cell only through their text (every digit of KaTeX_Main has the same height,
 * depth and italic correction), so one typesetting of the shape serves every value of the cells: the page
 * copies it and writes the digits in.
 */

const CELL_OPEN = '\\htmlData{cell=';

/** One cell of a TeX string: its name, where its content is, and the content's digits in order. */
export interface TexCell {
  readonly name: string;
  /** The content's first character and one past its last, in the TeX string (inside the braces). */
  readonly from: number;
  readonly to: number;
  readonly digits: string;
}

/** The index one past the `}` that closes the `{` at `open`, or -1 when the braces do not balance. */
function closingBrace(tex: string, open: number): number {
  let depth = 0;
  for (let i = open; i < tex.length; i++) {
    const c = tex[i];
    if (c === '\\') i++; // an escaped brace (\{ or \}) does not count
    else if (c === '{') depth++;
    else if (c === '}' && --depth === 0) return i + 1;
  }
  return -1;
}

/** Every cell of `tex`, in the order of the TeX. A malformed cell (unbalanced braces) ends the list. */
export function texCells(tex: string): TexCell[] {
  const cells: TexCell[] = [];
  let at = tex.indexOf(CELL_OPEN);
  while (at >= 0) {
    const nameEnd = tex.indexOf('}', at + CELL_OPEN.length);
    if (nameEnd < 0 || tex[nameEnd + 1] !== '{') break;
    const end = closingBrace(tex, nameEnd + 1);
    if (end < 0) break;
    const from = nameEnd + 2;
    const to = end - 1;
    cells.push({ name: tex.slice(at + CELL_OPEN.length, nameEnd), from, to, digits: tex.slice(from, to).replace(/\D/g, '') });
    at = tex.indexOf(CELL_OPEN, end);
  }
  return cells;
}

/** `tex` with every digit inside the given cells written as `digit`. */
export function withCellDigits(tex: string, cells: readonly TexCell[], digit = '0'): string {
  let out = '';
  let last = 0;
  for (const c of cells) {
    out += tex.slice(last, c.from) + tex.slice(c.from, c.to).replace(/\d/g, digit);
    last = c.to;
  }
  return out + tex.slice(last);
}

/** The shape of a formula: its TeX with each cell's digits as 0 (the key its typesetting is kept under). */
export function texShape(tex: string, cells: readonly TexCell[] = texCells(tex)): string {
  return cells.length ? withCellDigits(tex, cells) : tex;
}

/**
 * The text segments of an HTML or MathML fragment as a browser's parser makes its text nodes: the non-empty
 * runs between tags, in document order (KaTeX writes no comments, no CDATA and no raw `<` in text). The
 * build uses it to find which of a typeset formula's MathML text nodes carry a cell's digits.
 */
export function textSegments(markup: string): string[] {
  const out: string[] = [];
  for (const m of markup.matchAll(/>([^<]+)</g)) out.push(m[1]);
  return out;
}
