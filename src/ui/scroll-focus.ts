import { defineStrings, langOf, pick } from './i18n';

/**
 * Scrolling parts a keyboard can scroll (WCAG 2.1.1): a part of a widget that scrolls (overflow auto or
 * scroll: a formula wider than its box on a phone or in the projector theme, a code listing, a side column)
 * and whose content overflows, with nothing focusable inside, takes the focus (tabindex 0) so that the arrow
 * keys scroll it, and a name that says it scrolls; once its content fits again it leaves the tab order.
 * Chromium does the focus part by itself since version 130, other browsers do not (and axe's
 * scrollable-region-focusable asks for it).
 *
 * `keyboardScroll` is the one owner of those attributes. Two callers decide when: the layout's fitting of
 * formulas and areas (src/ui/layout.ts, which re-measures them on every resize and re-typeset), and
 * `keyboardScrollers` for the other scrolling parts of a widget (one ResizeObserver per widget; nothing runs
 * per pointer move).
 */
const STRINGS = defineStrings({
  en: { formula: 'Formula (scrolls sideways)', part: 'Panel (scrolls)' },
  pl: { formula: 'Wzór (przewija się w bok)', part: 'Panel (przewija się)' },
});
const FOCUSABLE = 'a[href], button, input, select, textarea, [tabindex]:not([data-ib-scroll-focus])';
const SCROLLS = /^(auto|scroll)$/;
/** What the layout fits and so decides itself (src/ui/layout.ts, fitFormulas). */
export const FITTED_PARTS = '.ib-formula, .ib-area, .ib-area > *';
// The attribute records what was added (tab, label, role), so that exactly that is taken away again.
const MARK = 'data-ib-scroll-focus';

/** Give `el` a tab stop and a name while it `scrolls` with nothing focusable inside; take them back after. */
export function keyboardScroll(el: HTMLElement, scrolls: boolean): void {
  const own = el.getAttribute(MARK);
  const wanted = scrolls && (own !== null || !el.hasAttribute('tabindex')) && el.querySelector(FOCUSABLE) === null;
  if (wanted === (own !== null)) return;
  if (wanted) {
    const added = ['tab'];
    el.tabIndex = 0;
    if (!el.hasAttribute('aria-label') && !el.hasAttribute('aria-labelledby')) {
      const s = pick(langOf(el), STRINGS);
      el.setAttribute('aria-label', el.classList.contains('ib-formula') ? s.formula : s.part);
      added.push('label');
      // A name needs a role that may be named (a plain div's may not).
      if (!el.hasAttribute('role')) {
        el.setAttribute('role', 'group');
        added.push('role');
      }
    }
    el.setAttribute(MARK, added.join(' '));
  } else {
    const added = (own ?? '').split(' ');
    el.removeAttribute('tabindex');
    if (added.includes('label')) el.removeAttribute('aria-label');
    if (added.includes('role')) el.removeAttribute('role');
    el.removeAttribute(MARK);
  }
}

function scrollsNow(el: HTMLElement): boolean {
  const style = getComputedStyle(el);
  const x = SCROLLS.test(style.overflowX) && el.scrollWidth > el.clientWidth + 1;
  const y = SCROLLS.test(style.overflowY) && el.scrollHeight > el.clientHeight + 1;
  return x || y;
}

/**
 * Dispatched (bubbling) by a part whose content changed width without any box around it changing size (a
 * formula whose slots were widened, or narrowed again once it was scaled to fit): the scrollers around it look
 * again whether they scroll now.
 */
export const CONTENT_WIDTH_CHANGED = 'ib-content-width-changed';

/** The scrolling parts of a widget outside what its layout fits: watched, and keyboard-reachable while they scroll. */
export function keyboardScrollers(root: HTMLElement): () => void {
  if (typeof ResizeObserver === 'undefined') return () => {};
  const scrollers: HTMLElement[] = [];
  // The widget's own parts carry ib- classes; KaTeX's thousands of spans are not looked at.
  for (const el of root.querySelectorAll<HTMLElement>('[class*="ib-"]')) {
    if (el.matches(FITTED_PARTS) && el.closest('.ib-layout')) continue;
    const style = getComputedStyle(el);
    if (SCROLLS.test(style.overflowX) || SCROLLS.test(style.overflowY)) scrollers.push(el);
  }
  if (scrollers.length === 0) return () => {};
  const decide = () => {
    for (const el of scrollers) keyboardScroll(el, scrollsNow(el));
  };
  const observer = new ResizeObserver(decide);
  for (const el of scrollers) {
    observer.observe(el);
    for (const child of el.children) observer.observe(child);
  }
  let frame = 0;
  const changed = () => {
    frame ||= requestAnimationFrame(() => {
      frame = 0;
      decide();
    });
  };
  root.addEventListener(CONTENT_WIDTH_CHANGED, changed);
  return () => {
    observer.disconnect();
    root.removeEventListener(CONTENT_WIDTH_CHANGED, changed);
    if (frame) cancelAnimationFrame(frame);
  };
}
