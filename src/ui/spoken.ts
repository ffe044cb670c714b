import { formatNumber } from '../core/format';
import { fill, type Lang, type StringTable } from './i18n';

/**
 * Numbers and points in words for screen readers (announcements, figure descriptions): the core's
 * formatting (true minus sign, no "−0"), no padding.
 */
export function spokenNumber(x: number, digits = 2): string {
  return formatNumber(x, digits, '');
}

/** A point as "(−4.00, −1.50)" (2 or 3 coordinates). */
export function spokenPoint(p: ArrayLike<number>, digits = 2): string {
  let s = '(';
  for (let i = 0; i < p.length; i++) s += (i ? ', ' : '') + formatNumber(p[i], digits, '');
  return `${s})`;
}

/** Named points as "P0 (1.00, 2.00), P1 (…)"; `name(i)` names point i. */
export function spokenPoints(points: readonly ArrayLike<number>[], name: (i: number) => string, digits = 2): string {
  return points.map((p, i) => `${name(i)} ${spokenPoint(p, digits)}`).join(', ');
}

/** `fill` of one language's template: the describe hooks' one call ("{n} points" → "3 points"). */
export function say<K extends string>(table: StringTable<K>, lang: Lang, key: K, values: Readonly<Record<string, string | number>>): string {
  return fill(table[lang][key], values);
}
