// @ts-check
/**
 * A reveal.js plugin that lets a deck drive the Inbetween widgets embedded in its slides, through the
 * widgets' postMessage protocol (src/app/protocol.ts). Plain JavaScript with no dependencies: copy this file
 * next to your deck.
 *
 *   import Reveal from 'reveal.js';
 *   import Inbetween from './inbetween-plugin.js';
 *   Reveal.initialize({ plugins: [Inbetween] });
 *
 * Mark the widget's iframe with `data-inbetween` (its `data-inbetween-step` is the step shown before any
 * fragment, default 0), and give fragments of the same slide a `data-inbetween-step="n"`: when a fragment
 * appears the widget goes to that step, when it is hidden again (going back) to the step of the last
 * fragment still shown. With several widgets on one slide, `data-inbetween-target="#iframe-id"` picks one.
 * The plugin syncs on every slide and fragment change and whenever a widget reports `inbetween:ready`
 * (after it loaded), so the picture always matches the fragments, whichever way the deck was moved.
 *
 * reveal.js scales the slides with a CSS transform to fit the window. A widget cannot see its parent's
 * transform (pointer input still lands right: the browser maps it into the iframe), so the plugin tells every
 * widget the deck's scale (`{ type: 'inbetween:scale', scale: deck.getScale() }`) when the deck is ready, when
 * it is resized, on every slide change and whenever a widget reports ready; a widget in a slide scaled down
 * enlarges its hit targets, focus rings, buttons and sliders by 1 / scale, so they keep their size on screen.
 *
 * `deck.getPlugin('inbetween').request(iframe, message)` sends any protocol message and, for
 * `inbetween:getState`, resolves with the widget's `inbetween:state` reply.
 */

/** @typedef {{ type: string, [key: string]: unknown }} InbetweenMessage */

/** Where to post to an iframe: its own origin, or '*' for file:// pages (origin "null"). */
function originOf(/** @type {HTMLIFrameElement} */ iframe) {
  try {
    const origin = new URL(iframe.src, window.location.href).origin;
    return origin && origin !== 'null' ? origin : '*';
  } catch {
    return '*';
  }
}

/** @returns {{ id: string, init(deck: any): void, request(iframe: HTMLIFrameElement, message: InbetweenMessage): Promise<unknown>, stepOf(iframe: HTMLIFrameElement): number }} */
export default function InbetweenPlugin() {
  let nextRequest = 1;
  /** @type {Map<number, (data: unknown) => void>} */
  const pending = new Map();

  /** @param {HTMLIFrameElement} iframe @param {InbetweenMessage} message */
  const post = (iframe, message) => iframe.contentWindow?.postMessage(message, originOf(iframe));

  /** The step the fragments of the iframe's slide ask for: the last one shown, else the iframe's own. */
  const stepOf = (/** @type {HTMLIFrameElement} */ iframe) => {
    const slide = iframe.closest('section');
    let step = Number(iframe.dataset.inbetweenStep ?? 0);
    if (!slide) return step;
    /** @type {HTMLElement[]} */
    const fragments = [...slide.querySelectorAll('.fragment[data-inbetween-step]')].filter((f) => {
      const target = f.getAttribute('data-inbetween-target');
      const frame = target ? slide.querySelector(target) : slide.querySelector('iframe[data-inbetween]');
      return frame === iframe;
    });
    // reveal.js numbers fragments (data-fragment-index) in the order it shows them.
    fragments.sort((a, b) => Number(a.dataset.fragmentIndex ?? 0) - Number(b.dataset.fragmentIndex ?? 0));
    for (const f of fragments) if (f.classList.contains('visible')) step = Number(f.dataset.inbetweenStep);
    return step;
  };

  const syncSlide = (/** @type {Element | null | undefined} */ slide) => {
    if (!slide) return;
    for (const iframe of slide.querySelectorAll('iframe[data-inbetween]')) {
      if (iframe instanceof HTMLIFrameElement) post(iframe, { type: 'inbetween:goto', step: stepOf(iframe) });
    }
  };

  /** @param {any} deck @param {Iterable<Element>} iframes */
  const sendScale = (deck, iframes) => {
    const scale = deck.getScale();
    if (typeof scale !== 'number' || !Number.isFinite(scale)) return;
    for (const iframe of iframes) if (iframe instanceof HTMLIFrameElement) post(iframe, { type: 'inbetween:scale', scale });
  };

  return {
    id: 'inbetween',
    init(deck) {
      const syncCurrent = () => syncSlide(deck.getCurrentSlide());
      for (const type of ['ready', 'slidechanged', 'fragmentshown', 'fragmenthidden']) deck.on(type, syncCurrent);
      // One scale for the whole deck: every widget, on every slide, hears it.
      const scaleAll = () => sendScale(deck, deck.getRevealElement().querySelectorAll('iframe[data-inbetween]'));
      for (const type of ['ready', 'resize', 'slidechanged']) deck.on(type, scaleAll);
      window.addEventListener('message', (e) => {
        const data = e.data;
        if (!data || typeof data !== 'object' || typeof data.type !== 'string') return;
        const iframe = [...document.querySelectorAll('iframe[data-inbetween]')].find((f) => f instanceof HTMLIFrameElement && f.contentWindow === e.source);
        if (!(iframe instanceof HTMLIFrameElement)) return;
        if (data.type === 'inbetween:ready') {
          // A widget that loads after the deck's ready missed its scale.
          sendScale(deck, [iframe]);
          syncSlide(iframe.closest('section'));
        } else if (data.type === 'inbetween:state' && pending.has(data.requestId)) {
          pending.get(data.requestId)?.(data);
          pending.delete(data.requestId);
        }
      });
    },
    request(iframe, message) {
      if (message.type !== 'inbetween:getState') {
        post(iframe, message);
        return Promise.resolve(undefined);
      }
      const requestId = nextRequest++;
      return new Promise((resolve) => {
        pending.set(requestId, resolve);
        post(iframe, { ...message, requestId });
      });
    },
    stepOf,
  };
}
