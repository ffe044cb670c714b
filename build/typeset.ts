/**
 * The build's typesetting of the recorded formulas: src/widgets/typeset.ts and `virtual:typeset/<id>`.
 *
 * Every formula a widget shows in its first state is typeset by KaTeX here, at build time, so that an embed
 * needs no KaTeX to draw (75 KB of gzip it used to load and run before its first frame). The formulas are
 * recorded by `npm run gen:typeset` in src/widgets/typeset-keys.json, by their shape (a cell's digits as 0,
 * src/ui/tex-cells.ts); each widget's are a chunk of their own, loaded with the widget (src/widgets/registry.ts),
 * and the page's own text (`page`) with the lecture page (src/app/main.ts). For a shape with cells the chunk
 * also says which text nodes of its MathML hold which cell's digits (found by typesetting the shape again with
 * one cell's digits as 1), so the page can write the real digits into both halves of KaTeX's output. A formula
 * not recorded is typeset in the page by KaTeX, loaded then.
 *
 * KaTeX's own HTML string (renderToString) is not what `katex.render` puts in a page: its MathML spaces are
 * <mtext> elements where the DOM has text, and it leaves out empty class attributes. So the formulas are built
 * as `katex.render` builds them (the DOM tree's `toNode`) into a small stand-in for `document`, and that is
 * written out as HTML: the page parses it into the DOM KaTeX would have made (tests/e2e/a11y.spec.ts compares
 * every copied formula with KaTeX's own typesetting in the page, `typesetAudit`).
 */
import katex from 'katex';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { Plugin } from 'vite';
import { texCells, textSegments, withCellDigits } from '../src/ui/tex-cells.ts';

const TYPESET_KEYS = 'src/widgets/typeset-keys.json';
/** The module whose stand-in (no formulas) Vite replaces with a loader per recorded group of formulas. */
const LOADER = 'src/widgets/typeset.ts';
const PREFIX = 'virtual:typeset';
const OPTIONS = { throwOnError: false, strict: 'ignore', trust: (ctx: { command: string }) => ctx.command === '\\htmlData' } as const;

const HTML_NS = 'http://www.w3.org/1999/xhtml';
const VOID = new Set(['img', 'br', 'hr', 'wbr']);

/** The part of a DOM element KaTeX's `toNode` uses, recorded in the order it is written (as a browser keeps attributes). */
class StandInElement {
  readonly attributes = new Map<string, string>();
  readonly children: Array<StandInElement | StandInText> = [];
  readonly style: Record<string, string>;
  constructor(
    readonly tagName: string,
    readonly ns: string,
  ) {
    // The style attribute takes its place among the attributes when the first property is set, as in a browser.
    this.style = new Proxy({} as Record<string, string>, {
      set: (target, prop: string, value: unknown) => {
        if (value === undefined || value === null || value === '') return true;
        if (!this.attributes.has('style')) this.attributes.set('style', '');
        target[prop] = String(value);
        return true;
      },
    });
  }
  set className(v: string) {
    this.attributes.set('class', v);
  }
  setAttribute(name: string, value: string): void {
    this.attributes.set(name, String(value));
  }
  appendChild<T extends StandInElement | StandInText | StandInFragment>(child: T): T {
    if (child instanceof StandInFragment) this.children.push(...child.children);
    else this.children.push(child);
    return child;
  }
}
class StandInText {
  constructor(readonly text: string) {}
}
class StandInFragment {
  readonly children: Array<StandInElement | StandInText> = [];
  appendChild<T extends StandInElement | StandInText>(child: T): T {
    this.children.push(child);
    return child;
  }
}
const standInDocument = {
  createElement: (tag: string) => new StandInElement(tag, HTML_NS),
  createElementNS: (ns: string, tag: string) => new StandInElement(tag, ns),
  createTextNode: (text: string) => new StandInText(text),
  createDocumentFragment: () => new StandInFragment(),
};

const escapeText = (s: string) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
const escapeAttr = (s: string) => s.replace(/&/g, '&amp;').replace(/"/g, '&quot;');
const kebab = (prop: string) => prop.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`);

/** A stand-in node as HTML, as a browser's `outerHTML` writes it (style as its cssText). */
function serialize(node: StandInElement | StandInText | StandInFragment): string {
  if (node instanceof StandInText) return escapeText(node.text);
  if (node instanceof StandInFragment) return node.children.map(serialize).join('');
  let out = `<${node.tagName}`;
  for (const [name, value] of node.attributes) {
    // A style set property by property (KaTeX's spans) or as an attribute (its SVG).
    const set = Object.entries(node.style);
    const v = name === 'style' && set.length ? set.map(([k, x]) => `${kebab(k)}: ${x};`).join(' ') : value;
    out += ` ${name}="${escapeAttr(v)}"`;
  }
  out += '>';
  if (node.ns === HTML_NS && VOID.has(node.tagName)) return out;
  return `${out}${node.children.map(serialize).join('')}</${node.tagName}>`;
}

/** KaTeX's typesetting of `tex` as `katex.render` builds it in a page, written out as HTML. */
export function typesetHtml(tex: string, displayMode: boolean): string {
  // `__renderToDomTree` is what `katex.render` calls (exported, not in its type declarations).
  const tree = (katex as unknown as { __renderToDomTree(tex: string, options: object): { toNode(): unknown } }).__renderToDomTree(tex, { ...OPTIONS, displayMode });
  const g = globalThis as { document?: unknown };
  const saved = g.document;
  g.document = standInDocument;
  try {
    return serialize(tree.toNode() as unknown as StandInElement);
  } finally {
    g.document = saved;
  }
}

const mathText = (html: string) => textSegments(html.slice(html.indexOf('<math'), html.indexOf('<annotation')));

/** A recorded shape ('D' or 'I', then its TeX) as the page's table holds it (src/ui/typeset-table.ts). */
export function typesetShape(key: string): string | [string, number[]] {
  const tex = key.slice(1);
  const display = key[0] === 'D';
  const html = typesetHtml(tex, display);
  const cells = texCells(tex);
  if (!cells.length) return html;
  const base = mathText(html);
  const mathDigits: number[] = [];
  cells.forEach((cell, ordinal) => {
    if (!cell.digits) return;
    const other = mathText(typesetHtml(withCellDigits(tex, [cell], '1'), display));
    if (other.length !== base.length) throw new Error(`typesetAtBuild: cell ${cell.name} changes the MathML of ${key}`);
    for (let i = 0; i < base.length; i++) if (other[i] !== base[i]) mathDigits.push(i, ordinal);
  });
  return [html, mathDigits];
}

export function typesetAtBuild(): Plugin {
  const keysFile = fileURLToPath(new URL(`../${TYPESET_KEYS}`, import.meta.url));
  const keys = () => JSON.parse(readFileSync(keysFile, 'utf8')) as Record<string, string[]>;
  return {
    name: 'inbetween:typeset-at-build',
    resolveId: (id) => (id.startsWith(`${PREFIX}/`) ? `\0${id}` : null),
    load(id) {
      const loader = id.replace(/\\/g, '/').endsWith(LOADER);
      if (!loader && !id.startsWith(`\0${PREFIX}/`)) return null;
      this.addWatchFile(keysFile);
      const all = keys();
      if (loader) {
        const loaders = Object.keys(all).map((w) => `  ${JSON.stringify(w)}: () => import(${JSON.stringify(`${PREFIX}/${w}`)}),`);
        return `const loaders = {\n${loaders.join('\n')}\n};\nexport function loadTypeset(id) {\n  const load = loaders[id];\n  return load ? load().then((m) => m.default) : Promise.resolve(undefined);\n}\n`;
      }
      const group = id.slice(`\0${PREFIX}/`.length);
      const table = Object.fromEntries((all[group] ?? []).map((k) => [k, typesetShape(k)]));
      return `export default ${JSON.stringify(table)};\n`;
    },
  };
}
