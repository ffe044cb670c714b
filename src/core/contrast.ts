/**
 * WCAG 2.x colour contrast (https://www.w3.org/TR/WCAG22/#dfn-contrast-ratio): the ratio of the relative
 * luminances of two sRGB colours, (L1 + 0.05) / (L2 + 0.05) with L1 the lighter, from 1 (same) to 21 (black on
 * white). Text needs 4.5:1 (AA; large text — 24 px, or 18.66 px bold — 3:1), graphics and focus rings 3:1.
 * Colours are CSS hex (`#rgb`, `#rrggbb`) or `rgb(r, g, b)`; anything else throws a RangeError.
 */

/** The AA minimums: text, large text, graphical objects and focus indicators (1.4.3, 1.4.11, 2.4.13 uses 3:1 too). */
export const CONTRAST_TEXT = 4.5;
export const CONTRAST_LARGE_TEXT = 3;
export const CONTRAST_GRAPHIC = 3;

/** [r, g, b] in 0…255 of a CSS hex or rgb() colour. */
export function parseRgb(css: string): [number, number, number] {
  const s = css.trim().toLowerCase();
  let m = /^#([0-9a-f]{3})$/.exec(s);
  if (m) return [0, 1, 2].map((i) => parseInt(m![1][i] + m![1][i], 16)) as [number, number, number];
  m = /^#([0-9a-f]{6})$/.exec(s);
  if (m) return [0, 2, 4].map((i) => parseInt(m![1].slice(i, i + 2), 16)) as [number, number, number];
  m = /^rgba?\(\s*(\d{1,3})[\s,]+(\d{1,3})[\s,]+(\d{1,3})\s*(?:[,/]\s*[\d.]+%?\s*)?\)$/.exec(s);
  if (m) {
    const rgb = [Number(m[1]), Number(m[2]), Number(m[3])] as [number, number, number];
    if (rgb.every((c) => c <= 255)) return rgb;
  }
  throw new RangeError(`colour: "${css}" is not a #rgb, #rrggbb or rgb() colour`);
}

/** One sRGB channel (0…255) to linear light (the WCAG 2.x formula with its 0.04045 knee, as in sRGB IEC 61966-2-1). */
function linear(c: number): number {
  const v = c / 255;
  return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
}

/** Relative luminance, 0 (black) … 1 (white). */
export function relativeLuminance(css: string): number {
  const [r, g, b] = parseRgb(css);
  return 0.2126 * linear(r) + 0.7152 * linear(g) + 0.0722 * linear(b);
}

/** The contrast ratio of two colours, 1…21 (symmetric). */
export function contrastRatio(a: string, b: string): number {
  const la = relativeLuminance(a);
  const lb = relativeLuminance(b);
  return (Math.max(la, lb) + 0.05) / (Math.min(la, lb) + 0.05);
}
