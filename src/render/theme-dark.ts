import { Color } from 'three';
import type { Theme } from './theme';

/**
 * The dark variant of a theme (default or projector) for a dark lecture hall: a near-black background,
 * light ink, and every symbol colour raised to at least DARK_MIN_LIGHTNESS (same hue) so it stands out on
 * the dark ground. The page follows with src/app/theme-dark.css (`data-scheme="dark"`).
 */
export const DARK_MIN_LIGHTNESS = 0.66;

const hsl = { h: 0, s: 0, l: 0 };
const tmp = new Color();
function lighten(css: string, min = DARK_MIN_LIGHTNESS): string {
  tmp.set(css).getHSL(hsl);
  tmp.setHSL(hsl.h, hsl.s, Math.max(hsl.l, min));
  return `#${tmp.getHexString()}`;
}

const cache = new Map<Theme, Theme>();

export function darkTheme(base: Theme): Theme {
  let dark = cache.get(base);
  if (dark) return dark;
  const strong = base.name === 'projector';
  const map = <K extends string>(rec: Readonly<Record<K, string>>) => Object.fromEntries(Object.entries(rec).map(([k, v]) => [k, lighten(v as string)])) as Record<K, string>;
  dark = {
    ...base,
    background: strong ? '#000000' : '#11141b',
    gridMajor: strong ? '#4b5563' : '#2b3140',
    axis: strong ? '#9ca3af' : '#6b7385',
    text: strong ? '#ffffff' : '#e6e8ee',
    muted: strong ? '#e5e7eb' : '#a3acbb',
    curve: strong ? '#ffffff' : '#e6e8ee',
    cursor: lighten(base.cursor),
    focus: '#60a5fa',
    symbol: map(base.symbol),
    hammerParts: map(base.hammerParts),
    controlPoints: base.controlPoints.map((c) => lighten(c)),
    levels: base.levels.map((c) => lighten(c)),
    diverging: [lighten(base.diverging[0]), '#6b7280', lighten(base.diverging[2])],
    shade: strong ? 'rgba(96, 165, 250, 0.22)' : 'rgba(96, 165, 250, 0.16)',
  };
  cache.set(base, dark);
  return dark;
}
