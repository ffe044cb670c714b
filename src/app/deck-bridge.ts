import type { Stage } from '../render/stage';
import { resumeAll, suspendAll } from '../ui/playback';
import './deck-scale.css';
import { hitScaleFor, originAllowed, parseMessage, readyMessage, revealCommand, stateToParams } from './protocol';
import type { WidgetHost } from './widget-host';

/**
 * Connects an embedded widget to the slide deck around it (see protocol.ts for the messages):
 * commands from the parent drive the widget, reveal.js's slide:start/stop resume and suspend drawing
 * and playback, and a presenter's clicker (PageDown/PageUp) pressed while the widget has focus is passed
 * on to the deck instead of being swallowed by the iframe. A deck that scales its slides (reveal.js's CSS
 * transform) sends its scale: hit targets, focus rings, buttons and sliders grow inside the iframe by the
 * inverse, so they keep their usual size on screen (`--ib-hit-scale` on the root, read by handles.ts and
 * deck-scale.css). `allowedOrigin` (from `?origin=`) restricts who may drive the widget and where replies
 * and key forwards go.
 */
export function connectDeck(host: WidgetHost, stage: Stage, allowedOrigin: string | null, win: Window = window): () => void {
  const embedded = win.parent !== win;
  const onMessage = (e: MessageEvent) => {
    if (!originAllowed(allowedOrigin, e.origin)) return;
    const m = parseMessage(e.data);
    if (!m) return;
    switch (m.kind) {
      case 'next':
      case 'prev':
      case 'reset':
      case 'undo':
      case 'redo':
        host.action(m.kind);
        break;
      case 'goto':
        host.goto(m.target);
        break;
      case 'setState':
        host.applyParams(stateToParams(m.state));
        break;
      case 'getTasks':
      case 'check': {
        // Task mode's code and the widget's declarations load only when a page asks for them.
        const target = e.source as Window | null;
        void import('./task-mode').then((tm) => tm.answer(host, m, (reply) => target?.postMessage(reply, { targetOrigin: e.origin && e.origin !== 'null' ? e.origin : '*' })));
        break;
      }
      case 'getState': {
        const reply = { type: 'inbetween:state', id: host.entry.id, requestId: m.requestId, state: host.getState() };
        const target = e.source as Window | null;
        // A file:// deck has the origin "null", which postMessage cannot address except by '*'.
        target?.postMessage(reply, { targetOrigin: e.origin && e.origin !== 'null' ? e.origin : '*' });
        break;
      }
      case 'scale': {
        const root = win.document.documentElement;
        const factor = hitScaleFor(m.scale);
        if (factor > 1) {
          root.style.setProperty('--ib-hit-scale', String(factor));
          root.dataset.deckScaled = '';
        } else {
          root.style.removeProperty('--ib-hit-scale');
          delete root.dataset.deckScaled;
        }
        break;
      }
      case 'slideStart':
        stage.setPaused(false);
        resumeAll();
        break;
      case 'slideStop':
        suspendAll();
        stage.setPaused(true);
        break;
    }
  };
  const onKey = (e: KeyboardEvent) => {
    if (!embedded || e.ctrlKey || e.metaKey || e.altKey) return;
    const direction = e.key === 'PageDown' ? 'next' : e.key === 'PageUp' ? 'prev' : null;
    if (!direction) return;
    e.preventDefault();
    win.parent.postMessage(revealCommand(direction), allowedOrigin || '*');
  };
  win.addEventListener('message', onMessage);
  win.addEventListener('keydown', onKey);
  // Tell the deck when there is something to drive (load() is shared: this does not load twice).
  if (embedded) void host.load().then(() => host.mounted && win.parent.postMessage(readyMessage(host.entry.id), allowedOrigin || '*'));
  return () => {
    win.removeEventListener('message', onMessage);
    win.removeEventListener('keydown', onKey);
  };
}
