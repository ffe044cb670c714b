/**
 * The slide-deck message protocol of an embedded widget (`index.html?embed=<id>` in an iframe).
 *
 * Inbound (from the parent window, `postMessage` with a plain object):
 *   { type: 'inbetween:next' } · { type: 'inbetween:prev' } · { type: 'inbetween:reset' }
 *   { type: 'inbetween:undo' } · { type: 'inbetween:redo' }   (the widget's undo history, as Ctrl+Z / Ctrl+Shift+Z)
 *   { type: 'inbetween:goto', step: n }   (also `frame: n` or `value: x`: a StepPlayer's step, a frame, a t)
 *   { type: 'inbetween:setState', state: { field: value, … } }   (validated by the widget's schema)
 *   { type: 'inbetween:getState', requestId?: string | number }  → replies { type: 'inbetween:state', … }
 *   { type: 'inbetween:getTasks', requestId? }   → replies { type: 'inbetween:tasks', id, requestId, tasks: [{ id, title }] }
 *                                            (the widget's practice tasks, in the page's language; in every mode)
 *   { type: 'inbetween:check', requestId?, task? }  → replies { type: 'inbetween:score', id, requestId, task, score,
 *                                            solved, hint, shown } for the open task (task mode) or the named one;
 *                                            task mode also posts it, without requestId, after every check the student makes
 *                                            (the replies are built in task-protocol.ts, loaded with task mode)
 *   { type: 'inbetween:scale', scale: s }   (the deck's CSS scale of the slide, reveal.js's getScale(): a number
 *                                            in [MIN_DECK_SCALE, MAX_DECK_SCALE]; hit targets grow by hitScaleFor(s))
 * and reveal.js's string messages 'slide:start' / 'slide:stop' (sent to iframes on the shown / hidden slide).
 * Anything else — unknown types, wrong field types, arrays, strings that are not those two — is ignored
 * without error. Outbound: the `inbetween:state` reply, `{ type: 'inbetween:ready', id }` once the widget is
 * mounted (a deck sends its commands after it: before, there is nothing to drive), and reveal.js's own
 * postMessage API (`JSON.stringify({ method: 'next' })`) for a clicker's PageDown/PageUp pressed inside the widget.
 * Pure: parsing only, no DOM (unit-tested in tests/unit/protocol.test.ts).
 */
export type InboundMessage =
  | { readonly kind: 'next' | 'prev' | 'reset' | 'undo' | 'redo' | 'slideStart' | 'slideStop' }
  | { readonly kind: 'goto'; readonly target: number }
  | { readonly kind: 'setState'; readonly state: Readonly<Record<string, unknown>> }
  | { readonly kind: 'getState'; readonly requestId: string | number | null }
  | { readonly kind: 'getTasks'; readonly requestId: string | number | null }
  | { readonly kind: 'check'; readonly requestId: string | number | null; readonly task: string | null }
  | { readonly kind: 'scale'; readonly scale: number };

/**
 * The deck scales accepted by `inbetween:scale`: reveal.js keeps its scale in [minScale, maxScale], by
 * default [0.2, 2]; a scale outside this wider range is a broken or hostile message, not a slide.
 */
export const MIN_DECK_SCALE = 0.1;
export const MAX_DECK_SCALE = 10;

/**
 * How much larger than usual the widget draws its hit targets (and focus rings) inside a slide the deck
 * scales by `scale`, so that they keep at least their usual size on screen: 1/scale when scaled down, 1 when
 * scaled up (never smaller than usual). The widget cannot see its parent's transform, so the deck tells it.
 */
export function hitScaleFor(scale: number): number {
  return scale < 1 ? 1 / scale : 1;
}

function isPlainObject(x: unknown): x is Record<string, unknown> {
  if (x === null || typeof x !== 'object' || Array.isArray(x)) return false;
  const proto = Object.getPrototypeOf(x);
  return proto === Object.prototype || proto === null;
}

const own = (o: object, k: string) => Object.prototype.hasOwnProperty.call(o, k);

/** A reply's requestId: a string or a finite number, else null. */
function requestIdOf(data: Record<string, unknown>): string | number | null {
  const id = own(data, 'requestId') ? data.requestId : null;
  return typeof id === 'string' || (typeof id === 'number' && Number.isFinite(id)) ? id : null;
}

/** A message the widget understands, or null for anything else (never throws). */
export function parseMessage(data: unknown): InboundMessage | null {
  if (data === 'slide:start') return { kind: 'slideStart' };
  if (data === 'slide:stop') return { kind: 'slideStop' };
  if (!isPlainObject(data) || !own(data, 'type') || typeof data.type !== 'string') return null;
  switch (data.type) {
    case 'inbetween:next':
      return { kind: 'next' };
    case 'inbetween:prev':
      return { kind: 'prev' };
    case 'inbetween:reset':
      return { kind: 'reset' };
    case 'inbetween:undo':
      return { kind: 'undo' };
    case 'inbetween:redo':
      return { kind: 'redo' };
    case 'inbetween:goto': {
      for (const key of ['step', 'frame', 'value']) {
        if (own(data, key)) {
          const v = data[key];
          return typeof v === 'number' && Number.isFinite(v) ? { kind: 'goto', target: v } : null;
        }
      }
      return null;
    }
    case 'inbetween:setState': {
      if (!own(data, 'state') || !isPlainObject(data.state)) return null;
      // Copy own enumerable keys only, into an object without a prototype: "__proto__" stays a plain key.
      const state: Record<string, unknown> = Object.create(null);
      for (const k of Object.keys(data.state)) state[k] = data.state[k];
      return { kind: 'setState', state };
    }
    case 'inbetween:getState':
      return { kind: 'getState', requestId: requestIdOf(data) };
    case 'inbetween:getTasks':
      return { kind: 'getTasks', requestId: requestIdOf(data) };
    case 'inbetween:check': {
      const task = own(data, 'task') ? data.task : null;
      return { kind: 'check', requestId: requestIdOf(data), task: typeof task === 'string' ? task.slice(0, 60) : null };
    }
    case 'inbetween:scale': {
      const scale = own(data, 'scale') ? data.scale : null;
      // typeof refuses numeric strings and boxed numbers; the range refuses NaN, ±Infinity, 0 and negatives.
      return typeof scale === 'number' && scale >= MIN_DECK_SCALE && scale <= MAX_DECK_SCALE ? { kind: 'scale', scale } : null;
    }
    default:
      return null;
  }
}

/**
 * A setState message's values as URL parameter text, so the widget's schema codec validates them exactly
 * as it validates a link: numbers and booleans as text, vectors as "x,y", point lists as "x,y;x,y". Values
 * of other shapes are passed as text the codec will refuse (and name in its notice).
 */
export function stateToParams(state: Readonly<Record<string, unknown>>): Map<string, string> {
  const out = new Map<string, string>();
  const text = (v: unknown): string => {
    if (typeof v === 'number' || typeof v === 'string') return String(v);
    if (typeof v === 'boolean') return v ? '1' : '0';
    if (Array.isArray(v)) return v.every((x) => Array.isArray(x)) ? v.map((p) => (p as unknown[]).map(String).join(',')).join(';') : v.map(String).join(',');
    return '\u0000'; // never valid
  };
  for (const k of Object.keys(state)) out.set(k, text(state[k]));
  return out;
}

/** Whether a message from `origin` may drive the widget: any, unless `?origin=` names the one allowed. */
export function originAllowed(allowed: string | null, origin: string): boolean {
  return allowed === null || allowed === '' || allowed === origin;
}

/** reveal.js's postMessage API call for the deck's next/previous fragment or slide. */
export function revealCommand(direction: 'next' | 'prev'): string {
  return JSON.stringify({ method: direction, args: [] });
}

/** Sent to the parent once the embedded widget is mounted and listening (examples/inbetween-plugin.js waits for it). */
export function readyMessage(id: string): { readonly type: 'inbetween:ready'; readonly id: string } {
  return { type: 'inbetween:ready', id };
}

