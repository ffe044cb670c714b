import { formatNumber, renderTex } from './tex';

/**
 * A KaTeX formula typeset once, whose number cells (marked with `texCell(name)`) are then updated in place:
 * dragging a handle rewrites a few text nodes, not the whole formula.
 */
export class Formula {
  readonly element: HTMLElement;
  private readonly cells = new Map<string, HTMLElement>();
  private readonly last = new Map<string, string>();

  constructor(host: HTMLElement, tex: string, options: { label?: string; display?: boolean } = {}) {
    this.element = document.createElement('div');
    this.element.className = 'ib-formula';
    if (options.label) {
      this.element.setAttribute('role', 'math');
      this.element.setAttribute('aria-label', options.label);
    }
    renderTex(this.element, tex, options.display ?? true);
    for (const el of this.element.querySelectorAll<HTMLElement>('[data-cell]')) {
      this.cells.set(el.dataset.cell ?? '', el);
    }
    host.appendChild(this.element);
  }

  /** Names of the live cells found in the typeset formula. */
  get cellNames(): string[] {
    return [...this.cells.keys()];
  }

  set(name: string, value: number, digits = 2): void {
    const el = this.cells.get(name);
    if (!el) throw new RangeError(`Formula has no cell named "${name}"`);
    const text = formatNumber(value, digits);
    if (this.last.get(name) === text) return;
    this.last.set(name, text);
    el.textContent = text;
  }

  dispose(): void {
    this.element.remove();
    this.cells.clear();
  }
}
