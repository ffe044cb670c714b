import './print.css';
import { renderViewPixels } from '../render/snapshot';
import type { Stage } from '../render/stage';
import type { Theme } from '../render/theme';
import type { View } from '../render/view';
import type { Lang } from '../ui/i18n';
import type { WidgetHost } from './widget-host';

/**
 * Printed handouts of the lecture page (loaded on first use through src/app/print-hooks.ts). On paper the
 * shared WebGL canvas is useless, so every view of every widget gets a still: its scene drawn again offscreen
 * at PRINT_SCALE × its CSS size (src/render/snapshot.ts, as Export PNG does) and shown as an <img> in the
 * view's host, under the view's DOM overlay (labels, ticks), which prints as it is, as do plots and formulas.
 * The figure (a widget's first view) has the widget's description as its alternative text, every other view
 * its own label. `:root.ib-print` switches to the handout layout (src/app/print.css) on screen as on paper,
 * so the views have the same size when their stills are drawn as when they are printed.
 */
export const PRINT_SCALE = 2;
/** The class on <html> that shows the handout layout. */
export const PRINT_CLASS = 'ib-print';

export interface PrintContext {
  readonly stage: Stage;
  readonly hosts: () => readonly WidgetHost[];
  readonly lang: Lang;
  /** The theme widgets are mounted with now, and its light twin (the same object when already light). */
  readonly theme: () => Theme;
  readonly lightTheme: () => Theme;
}

const root = () => document.documentElement;

/** A view drawn offscreen at PRINT_SCALE as PNG data (synchronous: beforeprint allows nothing later). */
function stillUrl(stage: Stage, view: View): string | null {
  const renderer = stage.renderer;
  if (!renderer) return null;
  const { width, height, data } = renderViewPixels(renderer, view, PRINT_SCALE);
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  canvas.getContext('2d')!.putImageData(new ImageData(data, width, height), 0, 0);
  return canvas.toDataURL('image/png');
}

/**
 * Draw a still of every view of every mounted widget now, at the views' current (handout layout) size.
 * Widgets not mounted get their description in words instead. Returns the number of stills.
 */
export function renderStills(ctx: PrintContext): number {
  let count = 0;
  for (const host of ctx.hosts()) {
    host.frame.querySelector('.ib-print-missing')?.remove();
    const description = host.entry.strings[ctx.lang].description;
    if (!host.mounted) {
      const p = document.createElement('p');
      p.className = 'ib-print-missing';
      p.textContent = description;
      host.body.before(p);
      continue;
    }
    fitFormulas(host.body);
    ctx.stage.viewsWithin(host.body).forEach((view, i) => {
      const rect = view.element.getBoundingClientRect();
      if (rect.width < 1 || rect.height < 1) return; // a view its widget hides: nothing to print
      // Views off screen have not been laid out at this size yet (the stage lays out what it draws).
      view.layout(rect);
      const url = stillUrl(ctx.stage, view);
      if (!url) return;
      let img = view.element.querySelector<HTMLImageElement>(':scope > img.ib-print-still');
      if (!img) {
        img = document.createElement('img');
        img.className = 'ib-print-still';
        view.element.prepend(img);
      }
      img.alt = i === 0 ? description : (view.element.getAttribute('aria-label') ?? description);
      img.dataset.figure = String(i === 0);
      // The stage draws a view over its element's border box; the still covers the same pixels.
      img.style.left = `${-view.element.clientLeft}px`;
      img.style.top = `${-view.element.clientTop}px`;
      img.style.width = `${rect.width}px`;
      img.style.height = `${rect.height}px`;
      img.src = url;
      count++;
    });
  }
  return count;
}

function removeStills(): void {
  for (const el of document.querySelectorAll('img.ib-print-still, .ib-print-missing')) el.remove();
  for (const el of document.querySelectorAll<HTMLElement>('.ib-print-fitted')) unfit(el);
}

function unfit(el: HTMLElement): void {
  el.classList.remove('ib-print-fitted');
  el.style.removeProperty('transform');
  el.style.removeProperty('transform-origin');
  el.style.removeProperty('margin-bottom');
}

/**
 * A formula wider than its column (on screen it scrolls) is scaled down to fit the paper: a live formula
 * (src/ui/formula.ts) with its number cells, else the KaTeX display itself. A transform, not `zoom`: it
 * changes no layout size, so the live cells keep their measured places and scale with the formula; a negative
 * margin takes back the height it no longer needs.
 */
function fitFormulas(body: HTMLElement): void {
  const targets = new Set<HTMLElement>();
  for (const display of body.querySelectorAll<HTMLElement>('.katex-display')) targets.add(display.closest<HTMLElement>('.ib-formula') ?? display);
  for (const target of targets) {
    unfit(target);
    // Room up to the right edge of its container (a formula may be as wide as its content, or as its column).
    const parent = target.parentElement ?? body;
    const left = target.getBoundingClientRect().left;
    const available = Math.min(target.clientWidth || Infinity, parent.getBoundingClientRect().left + parent.clientLeft + parent.clientWidth - left);
    const needed = Math.max(target.scrollWidth, target.getBoundingClientRect().width);
    if (available < 1 || needed <= available + 1) continue;
    const scale = available / needed;
    target.classList.add('ib-print-fitted');
    target.style.transformOrigin = '0 0';
    target.style.transform = `scale(${scale.toFixed(4)})`;
    target.style.marginBottom = `${(-(1 - scale) * target.offsetHeight).toFixed(1)}px`;
  }
}


/** Widgets are remounted in the light theme for paper (the dark scheme prints light), and back afterwards. */
function remountAll(ctx: PrintContext, theme: Theme): void {
  for (const h of ctx.hosts()) if (h.mounted) h.remount({ theme });
}

/**
 * The handout on the normal lecture page, for one print: switch to the handout layout (light), draw the
 * stills, and undo it all afterwards. `enter` is synchronous (beforeprint); `prepare` first mounts every
 * widget (Ctrl+P, which waits for it before opening the print dialog).
 */
export class PagePrint {
  private active = false;
  private dark = false;
  private scrollY = 0;

  constructor(private readonly ctx: PrintContext) {}

  /** Mount every widget and wait until they are laid out, typeset and drawn; then enter. */
  async prepare(): Promise<void> {
    // Mounted first, so that the switch to light remounts every widget (a host mounts with the theme it was given).
    await mountAll(this.ctx);
    this.switchLayout();
    await frames();
    this.enter();
  }

  /** Synchronously: handout layout, light theme, stills of everything mounted. Idempotent per print. */
  enter(): void {
    if (this.active) return;
    this.switchLayout();
    this.active = true;
    renderStills(this.ctx);
  }

  private switchLayout(): void {
    if (root().classList.contains(PRINT_CLASS)) return;
    this.scrollY = window.scrollY;
    root().classList.add(PRINT_CLASS);
    this.dark = root().dataset.scheme === 'dark';
    if (this.dark) {
      root().dataset.scheme = 'light';
      remountAll(this.ctx, this.ctx.lightTheme());
    }
  }

  /** After printing: the screen layout, the scheme and the scroll position as they were. */
  leave(): void {
    if (!root().classList.contains(PRINT_CLASS)) return;
    this.active = false;
    removeStills();
    root().classList.remove(PRINT_CLASS);
    if (this.dark) {
      root().dataset.scheme = 'dark';
      remountAll(this.ctx, this.ctx.theme());
    }
    this.ctx.stage.invalidateLayout();
    window.scrollTo(0, this.scrollY);
  }
}

/** Load and mount every widget of the page, then wait for fonts and two frames. */
async function mountAll(ctx: PrintContext): Promise<void> {
  await Promise.all(ctx.hosts().map((h) => h.load()));
  await document.fonts.ready;
  await frames();
}

/** Two animation frames: layout, resize observers (formula cells) and a first draw have run. */
const frames = () => new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve())));

/**
 * `?print`: the handout on screen. Every widget mounts in the handout layout, then gets its stills;
 * `data-print-ready` on <html> says when (the count of stills). Nothing on it can change what the widgets
 * show (their controls are hidden, the canvas too), so the stills stay as drawn.
 */
export async function showHandout(ctx: PrintContext): Promise<void> {
  root().classList.add(PRINT_CLASS);
  await mountAll(ctx);
  const count = renderStills(ctx);
  // The canvas is hidden here: the stills are the picture.
  ctx.stage.setPaused(true);
  root().dataset.printReady = String(count);
}
