import type { PrintContext } from './print';

type PrintModule = typeof import('./print');

/**
 * What the lecture page needs at start for printed handouts; the rest (src/app/print.ts, with the
 * offscreen renderer) loads on first use, so it costs nothing until someone prints.
 * - `?print`: the handout layout on screen with every widget as a still (a lecturer checks it, then prints).
 * - Ctrl/⌘+P: every widget is mounted and drawn as a still first, then the print dialog opens.
 * - The browser's own Print menu (only `beforeprint`, which must finish synchronously): the module is
 *   preloaded once the page is idle, and stills are drawn of the widgets mounted by then.
 */
export function installPrint(ctx: PrintContext, handout: boolean): void {
  let loaded: PrintModule | null = null;
  const load = async () => (loaded ??= await import('./print'));
  if (handout) {
    // The layout class first, so widgets mount at the size they are printed at.
    document.documentElement.classList.add('ib-print');
    void load().then((m) => m.showHandout(ctx));
    return;
  }
  let page: InstanceType<PrintModule['PagePrint']> | null = null;
  const session = (m: PrintModule) => (page ??= new m.PagePrint(ctx));
  let busy = false;
  document.addEventListener('keydown', (e) => {
    if (!(e.ctrlKey || e.metaKey) || e.altKey || e.shiftKey || e.key.toLowerCase() !== 'p') return;
    e.preventDefault();
    if (busy) return;
    busy = true;
    void load()
      .then(async (m) => {
        const p = session(m);
        await p.prepare();
        // afterprint undoes the handout layout (window.print blocks in some browsers, not in others).
        window.print();
      })
      .finally(() => {
        busy = false;
      });
  });
  const enter = () => {
    if (loaded) session(loaded).enter();
  };
  const leave = () => page?.leave();
  window.addEventListener('beforeprint', enter);
  window.addEventListener('afterprint', leave);
  // Browsers without the print events still switch the print media query.
  window.matchMedia?.('print').addEventListener?.('change', (e) => (e.matches ? enter() : leave()));
  const idle = (fn: () => void) => ('requestIdleCallback' in window ? window.requestIdleCallback(fn, { timeout: 10_000 }) : setTimeout(fn, 5000));
  // The app starts after the document's load event (src/app/main.ts): the module is fetched in idle time now.
  if (document.readyState === 'complete') idle(() => void load());
  else window.addEventListener('load', () => idle(() => void load()), { once: true });
}
