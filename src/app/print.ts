import './print.css';
import { renderViewPixels } from '../render/snapshot';
import type { Stage } from '../render/stage';
import type { Theme } from '../render/theme';
import type { View } from '../render/view';
import type { Lang } from '../ui/i18n';
import type { WidgetHost } from './widget-host';

/**
 * Printed handouts of the lecture page (loaded on first use through src/app/print-hooks.ts). On paper the
 * shared WebGL canvas is useless, so every widget gets ONE still picture: each of its views drawn again
 * offscreen at PRINT_SCALE × its CSS size (src/render/snapshot.ts, as Export PNG does) and composed onto one
 * canvas at the views' places within the widget, shown as one <img> with the widget's description and the
 * description of its current state (the module's `describe`, WidgetHost.figureDescription) as its alternative
 * text. The DOM of the widget (view titles, labels and ticks over the views, plots, formulas,
 * caption) prints as it is, over and around the picture. `:root.ib-print` switches to the handout layout
 * (src/app/print.css) on screen as on paper, so the views have the same size when their stills are drawn as
 * when they are printed.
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

/** The nearest element that contains all of `elements` (the element itself when there is one). */
function commonAncestor(elements: readonly HTMLElement[]): HTMLElement {
  let anchor = elements[0];
  while (anchor.parentElement && !elements.every((e) => anchor.contains(e))) anchor = anchor.parentElement;
  return anchor;
}

/**
 * One widget's views drawn offscreen at PRINT_SCALE and composed into one PNG (synchronous: beforeprint
 * allows nothing later), with the box it covers in viewport CSS px (the union of the views' border boxes).
 *
 * Why the views keep their places rather than being laid out side by side: the labels, ticks and view titles
 * are DOM that prints over each view (and must stay where the widget put them: on `p0`, on the axis), and on
 * paper the picture then reads like the screen the students saw, each view under its own title. Between the
 * views the picture is transparent, so whatever the widget shows there (a legend, a title) prints through.
 * null without WebGL2 or when no view could be drawn.
 */
function composeStill(stage: Stage, views: readonly View[], rects: readonly DOMRect[]): { url: string; box: DOMRect } | null {
  const renderer = stage.renderer;
  if (!renderer || views.length === 0) return null;
  const left = Math.min(...rects.map((r) => r.left));
  const top = Math.min(...rects.map((r) => r.top));
  const box = new DOMRect(left, top, Math.max(...rects.map((r) => r.right)) - left, Math.max(...rects.map((r) => r.bottom)) - top);
  const stills = views.map((view, i) => ({
    ...renderViewPixels(renderer, view, PRINT_SCALE),
    x: Math.round((rects[i].left - left) * PRINT_SCALE),
    y: Math.round((rects[i].top - top) * PRINT_SCALE),
    // The view host's rounded corners, which clip the canvas on screen.
    radius: Number.parseFloat(getComputedStyle(view.element).borderTopLeftRadius) || 0,
  }));
  const canvas = document.createElement('canvas');
  canvas.width = Math.max(...stills.map((s) => s.x + s.width));
  canvas.height = Math.max(...stills.map((s) => s.y + s.height));
  const c = canvas.getContext('2d');
  if (!c) return null;
  if (stills.length === 1) {
    // One view: its pixels as they are (its host clips the corners, as it clips the canvas).
    c.putImageData(new ImageData(stills[0].data, stills[0].width, stills[0].height), 0, 0);
  } else {
    const piece = document.createElement('canvas');
    const p = piece.getContext('2d');
    if (!p) return null;
    for (const s of stills) {
      piece.width = s.width;
      piece.height = s.height;
      p.putImageData(new ImageData(s.data, s.width, s.height), 0, 0);
      c.save();
      c.beginPath();
      c.roundRect(s.x, s.y, s.width, s.height, s.radius * PRINT_SCALE);
      c.clip();
      c.drawImage(piece, s.x, s.y);
      c.restore();
    }
  }
  return { url: canvas.toDataURL('image/png'), box };
}

/** What the picture is (the static lead-in), then what it shows now (the module's `describe`). */
function altText(host: WidgetHost, description: string): string {
  const current = host.figureDescription();
  return current === description ? description : `${description} ${current}`;
}

/** The description in words, where a widget has no picture (not mounted yet, or no WebGL2). */
function describe(host: WidgetHost, description: string): void {
  const p = document.createElement('p');
  p.className = 'ib-print-missing';
  p.textContent = description;
  host.body.before(p);
}

/**
 * Draw one still of every mounted widget now, at its views' current (handout layout) size. Widgets not
 * mounted, or without a picture (no WebGL2), get their description in words instead. Returns the number of
 * stills (pictures).
 */
export function renderStills(ctx: PrintContext): number {
  let count = 0;
  for (const host of ctx.hosts()) {
    for (const old of host.frame.querySelectorAll('img.ib-print-still, .ib-print-missing')) old.remove();
    const description = host.entry.strings[ctx.lang].description;
    if (!host.mounted) {
      describe(host, description);
      continue;
    }
    fitFormulas(host.body);
    const views: View[] = [];
    const rects: DOMRect[] = [];
    for (const view of ctx.stage.viewsWithin(host.body)) {
      const rect = view.element.getBoundingClientRect();
      if (rect.width < 1 || rect.height < 1) continue; // a view its widget hides: nothing to print
      // Views off screen have not been laid out at this size yet (the stage lays out what it draws).
      view.layout(rect);
      views.push(view);
      rects.push(rect);
    }
    let still: ReturnType<typeof composeStill> = null;
    try {
      still = composeStill(ctx.stage, views, rects);
    } catch (e) {
      // A lost context or a failed draw costs this widget its picture, not the handout (its text still prints).
      console.warn(`Print: no picture of ${host.entry.id}:`, e);
    }
    if (!still) {
      describe(host, altText(host, description));
      continue;
    }
    // One view: the still sits in the view's host, as the canvas did. Several: in the element holding them
    // all (the widget's layout grid), under the views' hosts and their labels.
    const anchor = commonAncestor(views.map((v) => v.element));
    if (views.length > 1 && getComputedStyle(anchor).position === 'static') anchor.classList.add('ib-print-anchor');
    const origin = anchor.getBoundingClientRect();
    const img = document.createElement('img');
    img.className = 'ib-print-still';
    img.alt = altText(host, description);
    img.dataset.views = String(views.length);
    // The stage draws a view over its element's border box; the still covers the same pixels.
    img.style.left = `${still.box.left - origin.left - anchor.clientLeft + anchor.scrollLeft}px`;
    img.style.top = `${still.box.top - origin.top - anchor.clientTop + anchor.scrollTop}px`;
    img.style.width = `${still.box.width}px`;
    img.style.height = `${still.box.height}px`;
    img.src = still.url;
    anchor.prepend(img);
    count++;
  }
  return count;
}

function removeStills(): void {
  for (const el of document.querySelectorAll('img.ib-print-still, .ib-print-missing')) el.remove();
  for (const el of document.querySelectorAll('.ib-print-anchor')) el.classList.remove('ib-print-anchor');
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
