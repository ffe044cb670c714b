import { WIDGET_ERROR_EVENT } from '../render/stage';

/** The events through which a user drives a widget; a handler of one of them may throw. */
const INPUT_EVENTS = ['pointerdown', 'pointermove', 'pointerup', 'pointercancel', 'keydown', 'keyup', 'input', 'change', 'click', 'dblclick', 'wheel', 'focusin'] as const;

/**
 * Errors thrown by event handlers reach `window`'s error event without saying whose handler threw. While
 * an input event is being dispatched, this remembers the widget frame it is inside of (a capturing
 * listener on the document runs first, a bubbling one on the window last) and sends an error reported
 * in between to that frame as WIDGET_ERROR_EVENT: that widget stops and says so, the others go on.
 * Errors outside any widget's input (or with the frame gone) are left to the browser as before.
 */
export function attributeInputErrors(doc: Document = document): () => void {
  const win = doc.defaultView ?? window;
  let frame: Element | null = null;
  const enter = (e: Event) => {
    const target = e.target as Element | null;
    frame = typeof target?.closest === 'function' ? target.closest('.ib-widget') : null;
  };
  const leave = () => {
    frame = null;
  };
  const onError = (e: ErrorEvent) => {
    if (!frame || !frame.isConnected) return;
    const owner = frame;
    frame = null;
    owner.dispatchEvent(new CustomEvent(WIDGET_ERROR_EVENT, { bubbles: false, detail: e.error ?? new Error(e.message) }));
  };
  const opts = { capture: true, passive: true };
  for (const type of INPUT_EVENTS) {
    doc.addEventListener(type, enter, opts);
    win.addEventListener(type, leave, { passive: true });
  }
  win.addEventListener('error', onError);
  return () => {
    for (const type of INPUT_EVENTS) {
      doc.removeEventListener(type, enter, opts);
      win.removeEventListener(type, leave);
    }
    win.removeEventListener('error', onError);
  };
}
