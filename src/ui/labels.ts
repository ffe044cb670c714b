import { Vector2, Vector3 } from 'three';
import type { View } from '../render/view';
import { renderTex } from './tex';

/**
 * A text label in lecture notation (TeX, typeset by KaTeX) pinned to a world point of a view, offset by
 * a few CSS px. It is a DOM element in the view's overlay, so it stays crisp at any zoom and DPR.
 */
export class Label {
  readonly element: HTMLElement;
  private readonly anchor = new Vector3();
  private readonly screen = new Vector2();
  private readonly offRender: () => void;
  private shown = true;
  /** Rendered width in CSS px, measured once on first show (the text never changes). */
  private width = 0;
  private placedX = NaN;
  private placedY = NaN;

  constructor(
    private readonly view: View,
    tex: string,
    options: { color?: string; offset?: readonly [number, number]; className?: string } = {},
  ) {
    this.element = document.createElement('span');
    this.element.className = `ib-label ${options.className ?? ''}`.trim();
    this.element.setAttribute('aria-hidden', 'true');
    if (options.color) this.element.style.color = options.color;
    renderTex(this.element, tex);
    const [ox, oy] = options.offset ?? [10, -10];
    const endAnchored = this.element.classList.contains('ib-label-end');
    view.overlay.appendChild(this.element);
    this.offRender = view.onBeforeRender((v) => {
      v.worldToLocal(this.screen, this.anchor);
      const inside = this.screen.x >= 0 && this.screen.y >= 0 && this.screen.x <= v.size.x && this.screen.y <= v.size.y;
      const hidden = !this.shown || !inside;
      // Writes only on change: an unchanged attribute or transform written per frame still costs style work.
      if (hidden !== this.element.hidden) this.element.hidden = hidden;
      if (hidden) return;
      // Near the right (or, for end-anchored labels, the left) edge the label flips to the other side
      // of its point instead of being cut off.
      this.width ||= this.element.offsetWidth;
      let x = this.screen.x + ox;
      if (!endAnchored && x + this.width > v.size.x - 2) x = this.screen.x - Math.abs(ox) - this.width;
      if (endAnchored && x - this.width < 2) x = this.screen.x + Math.abs(ox) + this.width;
      const px = Math.round(x * 10) / 10;
      const py = Math.round((this.screen.y + oy) * 10) / 10;
      if (px === this.placedX && py === this.placedY) return;
      this.placedX = px;
      this.placedY = py;
      this.element.style.transform = `translate(${px}px, ${py}px) translate(0, -50%)`;
    });
    view.scope.add(this);
    view.invalidate();
  }

  setPosition(p: ArrayLike<number>): void {
    const z = p.length > 2 ? p[2] : 0;
    if (p[0] === this.anchor.x && p[1] === this.anchor.y && z === this.anchor.z) return;
    this.anchor.set(p[0], p[1], z);
    // Placed while its view draws: a moved label needs that view drawn.
    this.view.invalidate();
  }

  set visible(v: boolean) {
    if (v !== this.shown) this.view.invalidate();
    this.shown = v;
    if (this.element.hidden !== !v) this.element.hidden = !v;
  }

  dispose(): void {
    this.offRender();
    this.element.remove();
  }
}
