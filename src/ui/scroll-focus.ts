/**
 * Scrolling parts a keyboard can scroll (WCAG 2.1.1): a part of a widget that scrolls (overflow auto or
 * scroll: a formula wider than its area in the projector theme, a code listing, a side column) and whose
 * content overflows, with nothing focusable inside, takes the focus (tabindex 0) so that the arrow keys
 * scroll it; once its content fits again it leaves the tab order. Chromium does this by itself since
 * version 130, other browsers do not (and axe's scrollable-region-focusable asks for it).
 *
 * One ResizeObserver per widget watches the scrolling parts and their children, so a re-typeset formula or
 * a theme's larger font re-decides; nothing runs per pointer move.
 */
const FOCUSABLE = 'a[href], button, input, select, textarea, [tabindex]:not([data-ib-scroll-focus])';
const SCROLLS = /^(auto|scroll)$/;

export function keyboardScrollers(root: HTMLElement): () => void {
  if (typeof ResizeObserver === 'undefined') return () => {};
  const scrollers: HTMLElement[] = [];
  // The widget's own parts carry ib- classes; KaTeX's thousands of spans are not looked at.
  for (const el of root.querySelectorAll<HTMLElement>('[class*="ib-"]')) {
    const style = getComputedStyle(el);
    if (SCROLLS.test(style.overflowX) || SCROLLS.test(style.overflowY)) scrollers.push(el);
  }
  if (scrollers.length === 0) return () => {};
  const decide = () => {
    for (const el of scrollers) {
      const overflows = el.scrollWidth > el.clientWidth + 1 || el.scrollHeight > el.clientHeight + 1;
      const own = el.hasAttribute('data-ib-scroll-focus');
      const wanted = overflows && (own || !el.hasAttribute('tabindex')) && el.querySelector(FOCUSABLE) === null;
      if (wanted && !own) {
        el.tabIndex = 0;
        el.setAttribute('data-ib-scroll-focus', '');
      } else if (!wanted && own) {
        el.removeAttribute('tabindex');
        el.removeAttribute('data-ib-scroll-focus');
      }
    }
  };
  const observer = new ResizeObserver(decide);
  for (const el of scrollers) {
    observer.observe(el);
    for (const child of el.children) observer.observe(child);
  }
  return () => observer.disconnect();
}
