import { formatNumber, formatTick, niceStep } from '../core/format';
import { renderTex } from './tex';

const SVG = 'http://www.w3.org/2000/svg';

export interface PlotSeries {
  /** TeX name shown in the legend, e.g. "H_0(t)". */
  readonly tex: string;
  /** Plain-text name for assistive technology, e.g. "H0 of t". */
  readonly label: string;
  readonly color: string;
}

export interface PlotOptions {
  readonly label: string;
  readonly xTex: string;
  readonly xDomain: readonly [number, number];
  readonly yDomain: readonly [number, number];
  readonly series: readonly PlotSeries[];
  /** Dragging (or clicking) in the plot moves the cursor: the linked parameter. */
  readonly onScrub?: (x: number) => void;
  readonly samples?: number;
  /** Stroke width of the series, CSS px (the theme's auxiliary line width). */
  readonly lineWidth?: number;
}

const MARGIN = { left: 38, right: 12, top: 10, bottom: 26 };

function el<K extends keyof SVGElementTagNameMap>(name: K, attrs: Record<string, string | number> = {}): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  return e;
}

/**
 * A function plot over a parameter (t or time) in SVG: axes with ticks, one polyline per series, a cursor
 * at the linked parameter with a dot on each series, and a legend with the live values. Dragging in the
 * plot scrubs the parameter. SVG, not WebGL: text stays crisp and it costs no GL context.
 */
export class Plot {
  readonly element: HTMLElement;
  private readonly svg: SVGSVGElement;
  private readonly axes: SVGGElement;
  private readonly lines: SVGPolylineElement[] = [];
  private readonly dots: SVGCircleElement[] = [];
  private readonly cursor: SVGLineElement;
  private readonly values: HTMLElement[] = [];
  private readonly data: Float64Array[];
  private readonly samples: number;
  private width = 0;
  private height = 0;
  private cursorX = 0;
  private cursorValues: number[] = [];
  private readonly ro: ResizeObserver;

  constructor(
    host: HTMLElement,
    private readonly options: PlotOptions,
  ) {
    this.samples = options.samples ?? 161;
    this.data = options.series.map(() => new Float64Array(this.samples));
    this.element = document.createElement('figure');
    this.element.className = 'ib-plot';
    this.svg = el('svg', { role: 'img', 'aria-label': options.label });
    this.svg.classList.add('ib-plot-svg');
    this.axes = el('g', { class: 'ib-plot-axes' });
    this.svg.appendChild(this.axes);
    for (const s of options.series) {
      const line = el('polyline', { fill: 'none', stroke: s.color, 'stroke-width': options.lineWidth ?? 2.5, 'stroke-linejoin': 'round' });
      this.lines.push(line);
      this.svg.appendChild(line);
    }
    this.cursor = el('line', { class: 'ib-plot-cursor' });
    this.svg.appendChild(this.cursor);
    for (const s of options.series) {
      const dot = el('circle', { r: 4.5, fill: s.color, stroke: '#fff', 'stroke-width': 1.5 });
      this.dots.push(dot);
      this.svg.appendChild(dot);
    }
    const legend = document.createElement('figcaption');
    legend.className = 'ib-plot-legend';
    for (const s of options.series) {
      const item = document.createElement('span');
      item.className = 'ib-plot-legend-item';
      item.style.setProperty('--ib-series', s.color);
      const name = document.createElement('span');
      renderTex(name, `${s.tex} =`);
      const value = document.createElement('span');
      value.className = 'ib-num';
      value.dataset.series = s.label;
      this.values.push(value);
      item.append(name, value);
      legend.appendChild(item);
    }
    this.element.append(this.svg, legend);
    host.appendChild(this.element);
    if (options.onScrub) this.enableScrub(options.onScrub);
    this.ro = new ResizeObserver(() => this.layout());
    this.ro.observe(this.svg);
  }

  /** Sample series i from a function of x over the x domain. */
  setSeriesFunction(i: number, f: (x: number) => number): void {
    const [x0, x1] = this.options.xDomain;
    const ys = this.data[i];
    for (let k = 0; k < this.samples; k++) ys[k] = f(x0 + ((x1 - x0) * k) / (this.samples - 1));
    this.drawSeries(i);
  }

  setCursor(x: number, values: readonly number[]): void {
    this.cursorX = x;
    this.cursorValues = [...values];
    for (let i = 0; i < this.values.length; i++) {
      const text = formatNumber(values[i] ?? NaN, 3);
      if (this.values[i].textContent !== text) this.values[i].textContent = text;
    }
    this.drawCursor();
  }

  private sx(x: number): number {
    const [x0, x1] = this.options.xDomain;
    return MARGIN.left + ((x - x0) / (x1 - x0)) * (this.width - MARGIN.left - MARGIN.right);
  }

  private sy(y: number): number {
    const [y0, y1] = this.options.yDomain;
    return MARGIN.top + ((y1 - y) / (y1 - y0)) * (this.height - MARGIN.top - MARGIN.bottom);
  }

  private layout(): void {
    const r = this.svg.getBoundingClientRect();
    if (r.width === this.width && r.height === this.height) return;
    this.width = r.width;
    this.height = r.height;
    this.svg.setAttribute('viewBox', `0 0 ${r.width} ${r.height}`);
    this.drawAxes();
    for (let i = 0; i < this.lines.length; i++) this.drawSeries(i);
    this.drawCursor();
  }

  private drawAxes(): void {
    this.axes.replaceChildren();
    if (this.width === 0) return;
    const [x0, x1] = this.options.xDomain;
    const [y0, y1] = this.options.yDomain;
    const xStep = niceStep((x1 - x0) / 5);
    const yStep = niceStep((y1 - y0) / 4);
    const digits = (step: number) => Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
    for (let y = Math.ceil(y0 / yStep) * yStep; y <= y1 + 1e-9; y += yStep) {
      const py = this.sy(y);
      this.axes.appendChild(el('line', { x1: MARGIN.left, x2: this.width - MARGIN.right, y1: py, y2: py, class: Math.abs(y) < 1e-9 ? 'ib-plot-zero' : 'ib-plot-grid' }));
      const t = el('text', { x: MARGIN.left - 6, y: py + 4, 'text-anchor': 'end' });
      t.textContent = formatTick(y, digits(yStep));
      this.axes.appendChild(t);
    }
    for (let x = Math.ceil(x0 / xStep) * xStep; x <= x1 + 1e-9; x += xStep) {
      const px = this.sx(x);
      this.axes.appendChild(el('line', { x1: px, x2: px, y1: MARGIN.top, y2: this.height - MARGIN.bottom, class: 'ib-plot-grid' }));
      const t = el('text', { x: px, y: this.height - MARGIN.bottom + 16, 'text-anchor': 'middle' });
      t.textContent = formatTick(x, digits(xStep));
      this.axes.appendChild(t);
    }
    const name = el('text', { x: this.width - MARGIN.right, y: this.height - MARGIN.bottom - 6, 'text-anchor': 'end', class: 'ib-plot-axis-name' });
    name.textContent = this.options.xTex;
    this.axes.appendChild(name);
  }

  private drawSeries(i: number): void {
    if (this.width === 0) return;
    const [x0, x1] = this.options.xDomain;
    const ys = this.data[i];
    const parts: string[] = [];
    for (let k = 0; k < this.samples; k++) {
      const x = x0 + ((x1 - x0) * k) / (this.samples - 1);
      parts.push(`${this.sx(x).toFixed(1)},${this.sy(ys[k]).toFixed(1)}`);
    }
    this.lines[i].setAttribute('points', parts.join(' '));
  }

  private drawCursor(): void {
    if (this.width === 0) return;
    const px = this.sx(this.cursorX).toFixed(1);
    this.cursor.setAttribute('x1', px);
    this.cursor.setAttribute('x2', px);
    this.cursor.setAttribute('y1', String(MARGIN.top));
    this.cursor.setAttribute('y2', String(this.height - MARGIN.bottom));
    for (let i = 0; i < this.dots.length; i++) {
      this.dots[i].setAttribute('cx', px);
      this.dots[i].setAttribute('cy', this.sy(this.cursorValues[i] ?? 0).toFixed(1));
    }
  }

  private enableScrub(onScrub: (x: number) => void): void {
    const svg = this.svg;
    svg.classList.add('ib-plot-scrub');
    let id: number | null = null;
    const toX = (e: PointerEvent) => {
      const r = svg.getBoundingClientRect();
      const [x0, x1] = this.options.xDomain;
      const f = (e.clientX - r.left - MARGIN.left) / Math.max(r.width - MARGIN.left - MARGIN.right, 1);
      return x0 + Math.min(Math.max(f, 0), 1) * (x1 - x0);
    };
    svg.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      id = e.pointerId;
      svg.setPointerCapture(e.pointerId);
      onScrub(toX(e));
    });
    svg.addEventListener('pointermove', (e) => {
      if (e.pointerId === id) onScrub(toX(e));
    });
    const end = (e: PointerEvent) => {
      if (e.pointerId === id) id = null;
    };
    svg.addEventListener('pointerup', end);
    svg.addEventListener('pointercancel', end);
  }

  dispose(): void {
    this.ro.disconnect();
    this.element.remove();
  }
}
