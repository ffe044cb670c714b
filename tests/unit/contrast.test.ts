import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { CONTRAST_GRAPHIC, CONTRAST_TEXT, contrastRatio, parseRgb, relativeLuminance } from '../../src/core/contrast';
import { DEFAULT_THEME, PROJECTOR_THEME, type Theme } from '../../src/render/theme';
import { darkTheme } from '../../src/render/theme-dark';
import { nameContains } from '../../src/ui/controls';

describe('WCAG contrast ratio', () => {
  // Published values: WebAIM's contrast checker and the WCAG 2 definitions (black/white 21:1).
  it.each([
    ['#777', '#fff', 4.48],
    ['#767676', '#ffffff', 4.54],
    ['#000', '#fff', 21],
    ['#ff0000', '#ffffff', 4.0],
    ['#0000ff', '#ffffff', 8.59],
    ['#00ff00', '#000000', 15.3],
    ['#595959', '#fff', 7.0],
  ])('%s on %s is %s:1 (to two decimals)', (fg, bg, ratio) => {
    expect(contrastRatio(fg, bg)).toBeCloseTo(ratio, 1);
    expect(Math.round(contrastRatio(fg, bg) * 100) / 100).toBe(ratio === 4.0 ? 4 : ratio === 15.3 ? 15.3 : ratio);
  });
  it('is symmetric and 1 for equal colours', () => {
    expect(contrastRatio('#123456', '#abcdef')).toBe(contrastRatio('#abcdef', '#123456'));
    expect(contrastRatio('rgb(18, 52, 86)', '#123456')).toBe(1);
  });
  it('relative luminance: the sRGB formula (0 black, 1 white, 0.2126 for pure red)', () => {
    expect(relativeLuminance('#000000')).toBe(0);
    expect(relativeLuminance('#ffffff')).toBeCloseTo(1, 12);
    expect(relativeLuminance('#ff0000')).toBeCloseTo(0.2126, 12);
    // #808080: ((128/255 + 0.055)/1.055)^2.4
    expect(relativeLuminance('#808080')).toBeCloseTo(((128 / 255 + 0.055) / 1.055) ** 2.4, 12);
  });
  it('refuses what is not a hex or rgb() colour', () => {
    expect(parseRgb('#0af')).toEqual([0, 170, 255]);
    expect(parseRgb('rgba(1, 2, 3, 0.5)')).toEqual([1, 2, 3]);
    for (const bad of ['red', '#12345', 'rgb(300, 0, 0)', '']) expect(() => parseRgb(bad)).toThrow(RangeError);
  });
});

/** Colours used as text (labels, legends) need 4.5:1 on the view's background; drawn marks 3:1. */
const THEMES: Array<[string, Theme]> = [
  ['default', DEFAULT_THEME],
  ['projector', PROJECTOR_THEME],
  ['dark', darkTheme(DEFAULT_THEME)],
  ['dark projector', darkTheme(PROJECTOR_THEME)],
];
/** Symbols drawn only as marks, never as text: the arm's pieces A and B (labelled in the text colour), ghost lines (their labels are muted text). */
const FILL_ONLY = new Set(['forearm', 'upperArm', 'ghost']);

describe.each(THEMES)('the %s theme against its background', (_, theme) => {
  const on = (c: string) => contrastRatio(c, theme.background);
  it('text and muted text: at least 4.5:1', () => {
    expect(on(theme.text)).toBeGreaterThanOrEqual(CONTRAST_TEXT);
    expect(on(theme.muted)).toBeGreaterThanOrEqual(CONTRAST_TEXT);
  });
  it('every symbol and control point colour (labels are written in them): at least 4.5:1', () => {
    for (const [name, c] of Object.entries(theme.symbol)) expect([name, on(c)]).toEqual([name, expect.toSatisfy((r: number) => r >= (FILL_ONLY.has(name) ? CONTRAST_GRAPHIC : CONTRAST_TEXT))]);
    theme.controlPoints.forEach((c, i) => expect([`P${i}`, on(c) >= CONTRAST_TEXT]).toEqual([`P${i}`, true]));
  });
  it('curves, cursor, axes, focus, levels, parts and the diverging scale: at least 3:1', () => {
    const graphics: Record<string, string> = { curve: theme.curve, cursor: theme.cursor, axis: theme.axis, focus: theme.focus };
    theme.levels.forEach((c, i) => (graphics[`level ${i + 1}`] = c));
    theme.diverging.forEach((c, i) => (graphics[`diverging ${i}`] = c));
    for (const [k, c] of Object.entries(theme.hammerParts)) graphics[k] = c;
    for (const [name, c] of Object.entries(graphics)) expect([name, on(c) >= CONTRAST_GRAPHIC]).toEqual([name, true]);
  });
});

/** The page's colours (custom properties of src/app/style.css and theme-dark.css), per theme. */
describe('the page colours (CSS)', () => {
  const css = ['src/app/style.css', 'src/app/theme-dark.css'].map((f) => readFileSync(resolve(__dirname, '../..', f), 'utf8')).join('\n');
  const block = (selector: string) => {
    const at = css.indexOf(`${selector} {`);
    expect(at, selector).toBeGreaterThanOrEqual(0);
    const body = css.slice(at, css.indexOf('}', at));
    return Object.fromEntries([...body.matchAll(/--ib-([a-z]+):\s*(#[0-9a-f]{3,6})/gi)].map((m) => [m[1], m[2]]));
  };
  const light = block(':root');
  const projector = { ...light, ...block(":root[data-theme='projector']") };
  const dark = { ...light, ...block(":root[data-scheme='dark']") };
  const darkProjector = { ...dark, ...block(":root[data-scheme='dark'][data-theme='projector']") };
  const tick = (selector: string) => new RegExp(`${selector.replace(/[[\]()'.]/g, '\\$&')}\\s*\\{[^}]*?color:\\s*(#[0-9a-f]{3,6})`, 'i').exec(css)?.[1];
  it.each([
    ['light', light, DEFAULT_THEME, tick('.ib-tick')],
    ['projector', projector, PROJECTOR_THEME, tick(":root[data-theme='projector'] .ib-tick")],
    ['dark', dark, darkTheme(DEFAULT_THEME), tick(":root[data-scheme='dark'] .ib-tick")],
    ['dark projector', darkProjector, darkTheme(PROJECTOR_THEME), tick(":root[data-scheme='dark'] .ib-tick")],
  ])('%s: text, muted text, links and numbers 4.5:1 on page and card, the focus ring 3:1, tick labels 4.5:1 on the view', (_, v, theme, tickColor) => {
    for (const ground of [v.bg, v.card]) {
      expect(contrastRatio(v.text, ground)).toBeGreaterThanOrEqual(CONTRAST_TEXT);
      expect(contrastRatio(v.muted, ground)).toBeGreaterThanOrEqual(CONTRAST_TEXT);
      expect(contrastRatio(v.accent, ground)).toBeGreaterThanOrEqual(CONTRAST_TEXT);
      expect(contrastRatio(v.focus, ground)).toBeGreaterThanOrEqual(CONTRAST_TEXT);
      // The focus ring against what surrounds it: the page, the card and a button's border.
      expect(contrastRatio(v.focus, ground)).toBeGreaterThanOrEqual(CONTRAST_GRAPHIC);
    }
    expect(tickColor).toBeDefined();
    expect(contrastRatio(tickColor!, theme.background)).toBeGreaterThanOrEqual(CONTRAST_TEXT);
    expect(contrastRatio(v.focus, theme.background)).toBeGreaterThanOrEqual(CONTRAST_GRAPHIC);
  });
});

describe('label in name (WCAG 2.5.3) for buttons', () => {
  it('a name holds the visible words in order, asides in parentheses and end symbols aside', () => {
    expect(nameContains('Add a sphere', '+ sphere')).toBe(true);
    expect(nameContains('Previous step (P)', '◀ Previous')).toBe(true);
    expect(nameContains('1 frame back', '◀ 1')).toBe(true);
    expect(nameContains('Go to the first step', '⇤ Start')).toBe(false);
    expect(nameContains('Copy a link to this Hermite configuration', 'Copy link')).toBe(false);
    expect(nameContains('Przejdź do pierwszego kroku', '⇤ Początek')).toBe(false);
    expect(nameContains('Wczytaj przykład: Helisa', 'Helisa')).toBe(true);
    // TeX is typeset: its source is not what is seen.
    expect(nameContains('Set Q_x(t) = 1 - t', '$Q_x(t) = 1 - t$')).toBe(false);
  });
});
