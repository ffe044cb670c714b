import fc from 'fast-check';
import katex from 'katex';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { typesetHtml, typesetShape } from '../../build/typeset';
import { formatNumber } from '../../src/core/format';
import { texCells, texShape, textSegments, withCellDigits } from '../../src/ui/tex-cells';
import { texCell } from '../../src/ui/tex';
import { WIDGETS } from '../../src/widgets/registry';

/**
 * The build's typesetting (build/typeset.ts) and the cell reading it shares with the page (src/ui/tex-cells.ts).
 * In the browser, tests/e2e/a11y.spec.ts compares every copied formula with KaTeX's own `render`.
 */
describe('the cells of a TeX string', () => {
  it('are found with their names, contents and digits, nested and escaped braces included', () => {
    const tex = `x = ${texCell('a', -1.25)} + \\frac{${texCell('b', 0.5)}}{2} \\{ ${texCell('c', 10, 0)} \\}`;
    const cells = texCells(tex);
    expect(cells.map((c) => [c.name, tex.slice(c.from, c.to), c.digits])).toEqual([
      ['a', '-1.25', '125'],
      ['b', '\\phantom{-}0.50', '050'],
      ['c', '\\phantom{-}10', '10'],
    ]);
  });

  it('stop at a malformed cell and leave the rest alone', () => {
    expect(texCells('\\htmlData{cell=a}{1.0')).toEqual([]);
    expect(texCells('no cells: \\mathbf{Q}(t) = 3')).toEqual([]);
  });

  it("a shape writes only the cells' digits as 0, and one value's shape is every value's", () => {
    expect(texShape(`P_2 = ${texCell('x', 3.75)}`)).toBe('P_2 = \\htmlData{cell=x}{\\phantom{-}0.00}');
    fc.assert(
      fc.property(fc.double({ min: -99, max: 99, noNaN: true }), fc.double({ min: -99, max: 99, noNaN: true }), (a, b) => {
        const shape = (x: number) => texShape(`t^3 ${texCell('c', x)}`);
        // Same sign and number of digits, same shape (formatNumber pads with a figure space, not digits).
        const sameForm = formatNumber(a).replace(/\d/g, '0') === formatNumber(b).replace(/\d/g, '0');
        expect(shape(a) === shape(b)).toBe(sameForm);
      }),
    );
  });

  it('withCellDigits writes one cell and keeps the others', () => {
    const tex = `${texCell('a', 1.5)} ${texCell('b', 2.5)}`;
    const [, b] = texCells(tex);
    expect(withCellDigits(tex, [b], '1')).toBe(`${texCell('a', 1.5)} \\htmlData{cell=b}{\\phantom{-}1.11}`);
  });

  it('text segments are the runs between tags, as a parser makes text nodes', () => {
    expect(textSegments('<a>x</a><b></b><c>y<d>z</d></c>')).toEqual(['x', 'y', 'z']);
  });
});

describe('the build typesets as katex.render does', () => {
  /** Markup with attributes in name order, a style without spaces, and no empty class: what a page compares. */
  const normal = (html: string) =>
    html.replace(/<([a-z]+)((?:\s[^>]*?)?)(\/?)>/g, (_, tag: string, attrs: string, close: string) => {
      const list = [...attrs.matchAll(/([\w-]+)\s*=\s*"([^"]*)"/g)]
        .map(([, n, v]) => [n, n === 'style' ? v.replace(/\s+/g, '') : v] as const)
        .filter(([n, v]) => !(n === 'class' && v === ''))
        .sort((x, y) => (x[0] < y[0] ? -1 : 1));
      return `<${tag}${list.map(([n, v]) => ` ${n}="${v}"`).join('')}${close}>`;
    });
  const options = { throwOnError: false, strict: 'ignore', trust: (c: { command: string }) => c.command === '\\htmlData' } as const;

  // Where KaTeX's string and DOM differ by more than attribute order (MathML spaces; an <svg>'s xmlns and its
  // self-closed paths), the page's comparison with KaTeX's own typesetting (a11y.spec) is the reference.
  it("is KaTeX's HTML string where that agrees with its DOM (no MathML spaces, no SVG)", () => {
    for (const [tex, display] of [
      ['\\mathbf{Q}(t) = [t^3\\ t^2\\ t\\ 1] \\cdot M_H', false],
      [`\\begin{bmatrix} ${texCell('m00', -0.5)} & 1 \\\\ \\tfrac{1}{2} & ${texCell('m11', 2)} \\end{bmatrix}`, true],
      ['\\hat{\\mathbf{T}} \\times \\mathbf{V}_0', false],
      ['\\frac{x^2 + y^2}{2}', true],
    ] as const) {
      expect(normal(typesetHtml(tex, display)), tex).toBe(normal(katex.renderToString(tex, { ...options, displayMode: display })));
    }
  });

  it("writes a MathML space as the DOM's text, where KaTeX's string has an <mtext>", () => {
    const html = typesetHtml('T\\,R\\,S', false);
    // \, is a thin space (U+2009).
    expect(html).toContain('<mi>T</mi>\u2009<mi>R</mi>\u2009<mi>S</mi>');
    expect(katex.renderToString('T\\,R\\,S')).toContain('<mi>T</mi><mtext>\u2009</mtext><mi>R</mi>');
  });

  it("says which MathML text nodes hold which cell's digits", () => {
    const key = `Ix = ${texShape(`${texCell('a', -1.25)} + ${texCell('b', 0.5)}`)}`;
    const [html, mathDigits] = typesetShape(key) as [string, number[]];
    const math = textSegments(html.slice(html.indexOf('<math'), html.indexOf('<annotation')));
    expect(math).toEqual(['x', '=', '−', '0.00', '+', '−', '0.00']);
    expect(mathDigits).toEqual([3, 0, 6, 1]);
    expect(typesetShape('It')).toBe(typesetHtml('t', false));
  });

  it('every recorded group is a registered widget or the page, and every key is a shape', () => {
    const keys = JSON.parse(readFileSync(resolve(__dirname, '../../src/widgets/typeset-keys.json'), 'utf8')) as Record<string, string[]>;
    expect(Object.keys(keys).sort()).toEqual([...WIDGETS.map((w) => w.id), 'page'].sort());
    for (const list of Object.values(keys)) {
      for (const k of list) {
        expect(['D', 'I']).toContain(k[0]);
        expect(texShape(k.slice(1))).toBe(k.slice(1));
      }
    }
  });
});
