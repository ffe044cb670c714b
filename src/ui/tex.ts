import type katexModule from 'katex';
import 'katex/dist/katex.min.css';
import { formatNumber } from '../core/format';
import { texCells, texShape, type TexCell } from './tex-cells';
import { takeTypeset, typesetArriving } from './typeset-table';

export { formatNumber, formatTick } from '../core/format';

const OPTIONS = {
  throwOnError: false,
  strict: 'ignore',
  trust: (ctx: { command: string }) => ctx.command === '\\htmlData',
} as const;

/** What each TeX became (by mode and source), cloned for every later use of the same TeX. */
const typeset = new Map<string, Node>();
/** Enough for every formula of the lecture page in one language (about 1,900 distinct), bounded for live forms. */
const TYPESET_KEPT = 4000;
/** The build's formulas (src/ui/typeset-table.ts) parsed so far, by shape key. */
const parsedShapes = new Map<string, { readonly node: Node; readonly mathDigits: readonly number[] }>();
/** KaTeX itself, once a formula the build did not typeset has asked for it. */
let katex: typeof katexModule | null = null;
let katexLoading: Promise<void> | null = null;
/** Elements waiting for KaTeX: the TeX each shows next (the last asked for) and what runs once it is in. */
const waiting = new Map<HTMLElement, { tex: string; displayMode: boolean }>();
const whenDone = new WeakMap<HTMLElement, Array<() => void>>();
/**
 * Shape keys of every formula typeset here, with a few of the elements each went into, and the TeX KaTeX had
 * to typeset (test hooks and the recorder of src/widgets/typeset-keys.json).
 */
const shapesSeen = new Map<string, WeakRef<HTMLElement>[]>();
const typesetByKatex: string[] = [];

/**
 * The KaTeX faces the lecture page's text sets (its intros, chapters and widget captions), as CSS font
 * shorthands. A face is otherwise fetched only once a layout has met text in it, and its arrival lays out
 * again all the text set in its family: on the lecture page, one layout of the whole page (~100-200 ms
 * under SwiftShader) just as it began to be scrolled.
 */
const PAGE_FACES = ['1em KaTeX_Main', 'bold 1em KaTeX_Main', 'italic 1em KaTeX_Math', '1em KaTeX_Size1', '1em KaTeX_Typewriter'];

/** Fetch the faces the page's formulas use now, before its first layout; resolves when they are in (or failed). */
export function loadFormulaFaces(doc: Document = document): Promise<void> {
  if (!doc.fonts?.load) return Promise.resolve();
  return Promise.all(PAGE_FACES.map((face) => doc.fonts.load(face).catch(() => []))).then(() => undefined);
}

/**
 * Typeset TeX into an element. A formula the build typeset (every formula a widget shows in its first
 * state, src/widgets/typeset-keys.json) is copied from the build's HTML with its cells' digits written in;
 * any other TeX is typeset by KaTeX, loaded on first need (the element stays empty until it is in, and
 * `whenTypeset` callbacks run then). Only `\htmlData` is trusted (it marks live number cells); errors render
 * in red instead of throwing. Each TeX is typeset once and cloned after that: the same handle name, label
 * and caption recur across widgets and on every remount.
 */
export function renderTex(element: HTMLElement, tex: string, displayMode = false): void {
  const key = (displayMode ? 'D' : 'I') + tex;
  const node = typeset.get(key) ?? fromBuild(key, tex) ?? fromKatex(element, key, tex, displayMode);
  noteShape(key, tex, element);
  if (!node) {
    waiting.set(element, { tex, displayMode });
    element.textContent = '';
    retryLater();
    return;
  }
  waiting.delete(element);
  element.textContent = '';
  element.appendChild(node.cloneNode(true));
  settle(element);
}

/** Run `done` once `element` shows its typeset TeX: at once, or when KaTeX has typeset it. */
export function whenTypeset(element: HTMLElement, done: () => void): void {
  if (!waiting.has(element)) done();
  else {
    let list = whenDone.get(element);
    if (!list) whenDone.set(element, (list = []));
    list.push(done);
  }
}

function settle(element: HTMLElement): void {
  const list = whenDone.get(element);
  if (!list) return;
  whenDone.delete(element);
  for (const f of list) f();
}

function keep(key: string, node: Node): Node {
  if (typeset.size >= TYPESET_KEPT) typeset.clear();
  typeset.set(key, node);
  return node;
}

/** The build's typesetting of `tex`'s shape with the cells' digits written in, or null when it has none. */
function fromBuild(key: string, tex: string): Node | null {
  const cells = tex.includes('\\htmlData') ? texCells(tex) : [];
  const shapeKey = key[0] + texShape(tex, cells);
  let shape = parsedShapes.get(shapeKey);
  const entry = shape ? undefined : takeTypeset(shapeKey);
  if (entry !== undefined) {
    const holder = document.createElement('template');
    holder.innerHTML = typeof entry === 'string' ? entry : entry[0];
    shape = { node: document.importNode(holder.content.firstChild!, true), mathDigits: typeof entry === 'string' ? [] : entry[1] };
    parsedShapes.set(shapeKey, shape);
  }
  if (!shape) return null;
  const node = shape.node.cloneNode(true) as Element;
  if (cells.length) writeCells(node, cells, shape.mathDigits, tex);
  return keep(key, node);
}

/** Write each cell's digits over the shape's zeros: in its HTML slot, in its MathML text, and the TeX annotation. */
function writeCells(node: Element, cells: readonly TexCell[], mathDigits: readonly number[], tex: string): void {
  const byName = new Map(cells.map((c) => [c.name, c.digits]));
  for (const slot of node.querySelectorAll<HTMLElement>('[data-cell]')) {
    const digits = byName.get(slot.dataset.cell ?? '');
    if (digits) writeDigits(slot, digits, 0);
  }
  const math = node.querySelector('math');
  if (math && mathDigits.length) {
    const texts: Text[] = [];
    const walker = document.createTreeWalker(math, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) texts.push(n as Text);
    const used = new Array<number>(cells.length).fill(0);
    for (let i = 0; i < mathDigits.length; i += 2) {
      const text = texts[mathDigits[i]];
      const cell = mathDigits[i + 1];
      if (text && cells[cell]) used[cell] = writeDigits(text, cells[cell].digits, used[cell]);
    }
  }
  const annotation = node.querySelector('annotation');
  if (annotation) annotation.textContent = tex;
}

/** Replace the digits of `node`'s text, in order, by `digits` from `from` on; returns where it stopped. */
function writeDigits(node: Node, digits: string, from: number): number {
  let at = from;
  const write = (t: Text) => {
    const before = t.nodeValue ?? '';
    const after = before.replace(/\d/g, (d) => (at < digits.length ? digits[at++] : d));
    if (after !== before) t.nodeValue = after;
  };
  if (node.nodeType === Node.TEXT_NODE) write(node as Text);
  else {
    const walker = document.createTreeWalker(node, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) write(n as Text);
  }
  return at;
}

/** KaTeX's typesetting of `tex`, when KaTeX is loaded; null while it is not. */
function fromKatex(element: HTMLElement, key: string, tex: string, displayMode: boolean): Node | null {
  if (!katex) return null;
  const holder = element.ownerDocument.createElement('span');
  katex.render(tex, holder, { ...OPTIONS, displayMode });
  typesetByKatex.push(key);
  return keep(key, holder.firstChild!);
}

const shapeOfKey = new Map<string, string>();
function noteShape(key: string, tex: string, element: HTMLElement): void {
  let shapeKey = shapeOfKey.get(key);
  if (shapeKey === undefined) {
    if (shapeOfKey.size >= TYPESET_KEPT) shapeOfKey.clear();
    shapeOfKey.set(key, (shapeKey = key[0] + texShape(tex)));
  }
  let seen = shapesSeen.get(shapeKey);
  if (!seen) shapesSeen.set(shapeKey, (seen = []));
  if (seen.length < 4 && !seen.some((r) => r.deref() === element)) seen.push(new WeakRef(element));
}

let retrying = false;
/** Typeset the waiting elements again once the build's tables still loading are in, else once KaTeX is. */
function retryLater(): void {
  if (retrying) return;
  retrying = true;
  const arriving = typesetArriving();
  void (arriving ?? loadKatex()).then(() => {
    retrying = false;
    const list = [...waiting];
    waiting.clear();
    for (const [element, { tex, displayMode }] of list) renderTex(element, tex, displayMode);
  });
}

/** Load KaTeX (its own chunk). */
function loadKatex(): Promise<void> {
  katexLoading ??= import('katex').then((m) => {
    katex = m.default;
  });
  return katexLoading;
}

/**
 * Test hooks: the shapes typeset so far; those shown outside any widget (the page's own text: its header,
 * chapters, intros, task sheet); and the TeX that needed KaTeX (none, for a widget's first state).
 */
export function typesetReport(): { shapes: string[]; pageShapes: string[]; byKatex: string[] } {
  const onPage = (refs: WeakRef<HTMLElement>[]) => refs.some((r) => r.deref()?.isConnected && !r.deref()!.closest('.ib-widget'));
  return { shapes: [...shapesSeen.keys()], pageShapes: [...shapesSeen].filter(([, refs]) => onPage(refs)).map(([k]) => k), byKatex: [...typesetByKatex] };
}

/**
 * Test hook: every formula copied from the build so far against KaTeX's own typesetting of its TeX (KaTeX is
 * loaded for it); for each whose markup differs, its key and where. Attributes are compared in name order
 * (Chromium writes a style set through CSSOM last), a style as the browser reads it, an empty class as none.
 */
export async function auditTypeset(): Promise<string[]> {
  await loadKatex();
  const bad: string[] = [];
  const markup = (n: Node) => {
    const copy = n.cloneNode(true) as Element;
    for (const el of [copy, ...copy.querySelectorAll('*')]) {
      const attrs = [...el.attributes].map((a) => [a.name, a.name === 'style' ? (el as HTMLElement).style.cssText : a.value] as const);
      for (const [name] of attrs) el.removeAttribute(name);
      for (const [name, value] of attrs.sort((a, b) => (a[0] < b[0] ? -1 : 1))) if (!(name === 'class' && value === '')) el.setAttribute(name, value);
    }
    return copy.outerHTML;
  };
  for (const [key, node] of typeset) {
    const holder = document.createElement('span');
    katex!.render(key.slice(1), holder, { ...OPTIONS, displayMode: key[0] === 'D' });
    const want = markup(holder.firstChild!);
    const have = markup(node);
    if (want === have) continue;
    let at = 0;
    while (want[at] === have[at]) at++;
    bad.push(`${key}: copied …${have.slice(Math.max(0, at - 60), at + 60)}… where KaTeX has …${want.slice(Math.max(0, at - 60), at + 60)}…`);
  }
  return bad;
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
