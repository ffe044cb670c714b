import { appendRichText } from './controls';

/**
 * The common widget layout: a main view, a side panel (plots), a formula strip and a control bar, as
 * CSS grid areas that stack on narrow screens. Widgets ask for the areas they use.
 */
export type Area = 'main' | 'side' | 'formula' | 'controls' | 'caption';

export function widgetLayout<A extends Area>(host: HTMLElement, id: string, areas: readonly A[]): Record<A, HTMLElement> & { root: HTMLElement } {
  const root = document.createElement('div');
  root.className = `ib-layout ib-w-${id}`;
  const out: Record<string, HTMLElement> = { root };
  for (const a of areas) {
    const e = document.createElement('div');
    e.className = `ib-area ib-area-${a}`;
    root.appendChild(e);
    out[a] = e;
  }
  host.appendChild(root);
  return out as Record<A, HTMLElement> & { root: HTMLElement };
}

/** A heading for a view or panel; `$…$` in the title is TeX. */
export function viewTitle(area: HTMLElement, title: string): HTMLElement {
  const h = document.createElement('h3');
  h.className = 'ib-view-title';
  appendRichText(h, title);
  area.appendChild(h);
  return h;
}

/** A view host element with a heading, inside an area. */
export function viewHost(area: HTMLElement, title: string): HTMLElement {
  viewTitle(area, title);
  const v = document.createElement('div');
  v.className = 'ib-view-host';
  area.appendChild(v);
  return v;
}
