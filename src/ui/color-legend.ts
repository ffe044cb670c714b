import { formatNumber } from '../core/format';
import type { Scope } from '../render/scope';
import { appendRichText } from './controls';
import './color-legend.css';

export interface ColorLegendOptions {
  /** What the colours mean; `$…$` is TeX (e.g. "torsion $\\tau(s)$"). */
  readonly title: string;
  /** Accessible description of the scale. */
  readonly label: string;
  /** The scale's colours from −max through 0 to +max (e.g. theme.diverging). */
  readonly colors: readonly [string, string, string];
  readonly digits?: number;
}

/**
 * The key of a diverging colour scale: a gradient bar with −max, 0 and +max under it. `setRange` rewrites
 * the two end labels only when their text changes (a drag may call it per move).
 */
export class ColorLegend {
  readonly element: HTMLElement;
  private readonly low: HTMLElement;
  private readonly high: HTMLElement;
  private max = NaN;

  constructor(scope: Scope, host: HTMLElement, private readonly options: ColorLegendOptions) {
    this.element = scope.element(host, 'figure', 'ib-legend');
    this.element.setAttribute('role', 'img');
    this.element.setAttribute('aria-label', options.label);
    const title = document.createElement('figcaption');
    title.className = 'ib-legend-title';
    appendRichText(title, options.title);
    const bar = document.createElement('div');
    bar.className = 'ib-legend-bar';
    const [a, b, c] = options.colors;
    bar.style.background = `linear-gradient(to right, ${a}, ${b}, ${c})`;
    const ticks = document.createElement('div');
    ticks.className = 'ib-legend-ticks';
    this.low = document.createElement('span');
    const zero = document.createElement('span');
    zero.textContent = '0';
    this.high = document.createElement('span');
    ticks.append(this.low, zero, this.high);
    this.element.append(title, bar, ticks);
  }

  /** The scale runs from −max to +max. */
  setRange(max: number): void {
    if (max === this.max) return;
    this.max = max;
    const digits = this.options.digits ?? 2;
    this.low.textContent = formatNumber(-max, digits, '');
    this.high.textContent = formatNumber(max, digits, '');
  }
}
