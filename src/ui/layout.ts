import type { Scope } from '../render/scope';
import { sayChanges } from './announce';
import { appendRichText } from './controls';
import { CONTENT_WIDTH_CHANGED, keyboardScroll } from './scroll-focus';
import { defineStrings, langOf, pick, type Lang, type StringTable } from './i18n';

const LAYOUT_STRINGS = defineStrings({
  en: { controls: 'Controls' },
  pl: { controls: 'Sterowanie' },
});

let toggles = 0;

/**
 * The common widget layout: a main view, a side panel (plots), a formula strip, a control bar and a
 * caption, as CSS grid areas. Widgets ask for the areas they use; a widget with two main views asks for
 * 'main' and 'side' and puts a view in each. On small screens (src/app/style.css, "Small screens") the
 * figure comes first: one column of main, controls, side, formula, caption on phones in portrait and portrait
 * tablets, the figure beside a scrolling column on phones in landscape; the controls then open and close by a
 * toggle button (`.ib-controls-toggle`, aria-expanded; hidden on larger screens, its state only in the page).
 */
export type Area = 'main' | 'side' | 'formula' | 'controls' | 'caption';

/**
 * `id` is the widget's id (its folder's name): the class `ib-w-<id>` scopes its style.css. The host's frame
 * names the registered id (`data-widget`), and that one is used: an `id` that differs (a typo that would drop
 * the widget's style without a word) is reported on the console, which fails the widget's e2e test, and
 * tests/unit/widget-ids.test.ts checks every call's id against its folder.
 */
export function widgetLayout<A extends Area>(scope: Scope, host: HTMLElement, id: string, areas: readonly A[]): Record<A, HTMLElement> & { root: HTMLElement } {
  const registered = host.closest<HTMLElement>('[data-widget]')?.dataset.widget;
  if (registered !== undefined && registered !== id) console.error(`widgetLayout: “${id}” is not this widget’s id “${registered}”; using “${registered}”.`);
  // Without a side panel the main view takes the full width.
  const root = scope.element(host, 'div', `ib-layout ib-w-${registered ?? id}${areas.includes('side' as A) ? '' : ' ib-layout-wide'}`);
  const out: Record<string, HTMLElement> = { root };
  for (const a of areas) {
    const e = document.createElement('div');
    e.className = `ib-area ib-area-${a}`;
    root.appendChild(e);
    out[a] = e;
    if (a === 'controls') {
      e.id = `ib-controls-${++toggles}`;
      root.insertBefore(controlsToggle(root, e), e);
    }
  }
  fitFormulas(scope, root);
  return out as Record<A, HTMLElement> & { root: HTMLElement };
}

/** A widget's opening: its strings in the page's language (`s`) and its layout (`areas`, by widgetLayout). */
export function widgetFrame<K extends string, A extends Area>(
  ctx: { readonly scope: Scope; readonly lang: Lang },
  host: HTMLElement,
  id: string,
  strings: StringTable<K>,
  areas: readonly A[],
): { s: Readonly<Record<K, string>>; areas: Record<A, HTMLElement> & { root: HTMLElement } } {
  return { s: pick(ctx.lang, strings), areas: widgetLayout(ctx.scope, host, id, areas) };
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

let readouts = 0;

/**
 * A paragraph that says what changed: text on the page, and each change said through the widget's one live
 * region (src/ui/announce.ts, sayChanges) once it settles, so a drag is not read out frame by frame.
 */
export function statusLine(scope: Scope, host: HTMLElement, className: string): HTMLElement {
  const p = scope.element(host, 'p', className);
  scope.onDispose(sayChanges(p, `readout ${++readouts}`));
  return p;
}

/** A caption paragraph in the caption area (rich text), with a span for warnings (said when they change). */
export function caption(area: HTMLElement, text: string): { paragraph: HTMLElement; warning: HTMLElement } {
  const paragraph = document.createElement('p');
  appendRichText(paragraph, text);
  const warning = document.createElement('span');
  warning.className = 'ib-warning';
  // The widget's scope is not at hand here: the observer ends with the span (it is the only thing observed).
  sayChanges(warning, `warning ${++readouts}`);
  paragraph.append(' ', warning);
  area.appendChild(paragraph);
  return { paragraph, warning };
}

/** The small screens' toggle of the controls area: one tap or Enter opens and closes it (`ib-controls-closed`). */
function controlsToggle(root: HTMLElement, controls: HTMLElement): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = 'ib-button ib-controls-toggle';
  b.textContent = pick(langOf(root.parentElement ?? root), LAYOUT_STRINGS).controls;
  b.setAttribute('aria-expanded', 'true');
  b.setAttribute('aria-controls', controls.id);
  b.addEventListener('click', () => {
    const open = root.classList.toggle('ib-controls-closed');
    b.setAttribute('aria-expanded', String(!open));
  });
  return b;
}

/** The smallest a wide formula is scaled to before it scrolls sideways instead (a readable minimum). */
export const FORMULA_MIN_SCALE = 0.72;

/**
 * The width of a formula's typeset part, without its live numbers: those are placed over their slots in px
 * (src/ui/formula.ts), so until they are placed again after a new scale they still stand where the old one
 * put them, and measured with them the scale depended on which came first.
 */
function typesetWidth(formula: HTMLElement): number {
  let width = 0;
  for (const child of formula.children) if (!child.classList.contains('ib-formula-cells')) width = Math.max(width, child.scrollWidth);
  return width;
}

/**
 * No formula is cut off: a typeset formula (`.ib-formula`) wider than its box on a small screen is scaled down
 * to at least FORMULA_MIN_SCALE (`--ib-fit`), and what is still too wide scrolls sideways inside its own box
 * (`ib-scrolls`: a shadow at the edge that hides more; keyboard-reachable and named by src/ui/scroll-focus.ts); so does an
 * area (or an area's child) that scrolls sideways, a wide table on a phone in landscape. Checked
 * when the layout's size changes (a rotation), when fonts arrive, when a formula is typeset or placed again; never
 * on a drag (a number written into a cell adds no typeset element).
 */
function fitFormulas(scope: Scope, root: HTMLElement): void {
  let pending = 0;
  const check = () => {
    pending = 0;
    if (scope.isDisposed || !root.isConnected) return;
    // Typeset formulas are scaled; they and the areas (a wide table, a row of matrices) may scroll sideways.
    const boxes = root.querySelectorAll<HTMLElement>('.ib-formula, .ib-area, .ib-area > *');
    // All reads first, then all writes.
    const fits: { el: HTMLElement; clips: boolean; clipsY: boolean; scale: number }[] = [];
    for (const el of boxes) {
      const style = getComputedStyle(el);
      const clips = style.overflowX === 'auto' || style.overflowX === 'scroll';
      const clipsY = style.overflowY === 'auto' || style.overflowY === 'scroll';
      const formula = el.classList.contains('ib-formula');
      if (!clips || !formula) {
        fits.push({ el, clips, clipsY, scale: 1 });
        continue;
      }
      const natural = typesetWidth(el) / Number(el.dataset.fit ?? 1);
      const room = el.clientWidth;
      fits.push({ el, clips, clipsY, scale: room > 0 && natural > room + 1 ? Math.max(FORMULA_MIN_SCALE, Math.floor((room / natural) * 50) / 50) : 1 });
    }
    for (const f of fits) {
      if (String(f.scale) === (f.el.dataset.fit ?? '1')) continue;
      if (f.scale === 1) {
        delete f.el.dataset.fit;
        f.el.style.removeProperty('--ib-fit');
      } else {
        f.el.dataset.fit = String(f.scale);
        f.el.style.setProperty('--ib-fit', String(f.scale));
      }
    }
    // Vertical scrolling (a side column on a phone in landscape) needs the keyboard too, but no sideways shadow.
    const scrolling = fits.map(({ el, clips, clipsY }) => [clips && el.scrollWidth > el.clientWidth + 1, clipsY && el.scrollHeight > el.clientHeight + 1]);
    fits.forEach(({ el }, i) => {
      const [sideways, down] = scrolling[i];
      if (sideways !== el.classList.contains('ib-scrolls')) el.classList.toggle('ib-scrolls', sideways);
      keyboardScroll(el, sideways || down);
    });
  };
  const schedule = () => {
    if (!pending) pending = requestAnimationFrame(check);
  };
  const resize = new ResizeObserver(schedule);
  resize.observe(root);
  const typeset = new MutationObserver((records) => {
    for (const r of records) for (const n of r.addedNodes) if (n instanceof Element && (n.classList.contains('ib-formula') || n.querySelector('.ib-formula'))) return schedule();
  });
  typeset.observe(root, { childList: true, subtree: true });
  void document.fonts?.ready.then(schedule);
  // A formula placed again (its slots sized for its numbers, or for a new scale) may have grown or shrunk
  // inside a box of unchanged size.
  root.addEventListener(CONTENT_WIDTH_CHANGED, schedule);
  scope.onDispose(() => {
    root.removeEventListener(CONTENT_WIDTH_CHANGED, schedule);
    resize.disconnect();
    typeset.disconnect();
    if (pending) cancelAnimationFrame(pending);
  });
}
