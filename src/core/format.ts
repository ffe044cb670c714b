/**
 * Number formatting shared by every layer (formula cells, tick labels, URL values, descriptions). Pure: no
 * DOM, so src/render (grid ticks) and src/ui (formulas, plots) both use it without importing each other.
 */

/**
 * A number with fixed decimals, a true minus sign and no "−0". `plus` stands before non-negative values:
 * a figure space by default, so formula columns keep their width while the sign flips.
 */
export function formatNumber(x: number, digits = 2, plus = '\u2007'): string {
  if (!Number.isFinite(x)) return Number.isNaN(x) ? '—' : x > 0 ? `${plus}∞` : '\u2212∞';
  const v = Math.abs(x) < 0.5 * 10 ** -digits ? 0 : x;
  const s = Math.abs(v).toFixed(digits);
  return (v < 0 ? '\u2212' : plus) + s;
}

/** An axis tick label: formatNumber without the leading figure space. */
export function formatTick(x: number, digits: number): string {
  return formatNumber(x, digits, '');
}

/** The "nice" step (1, 2 or 5 × 10^k) nearest above `raw` (grid lines, plot ticks). */
export function niceStep(raw: number): number {
  const k = Math.floor(Math.log10(raw));
  const base = 10 ** k;
  const f = raw / base;
  return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * base;
}
