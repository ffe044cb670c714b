import { HANDLE_TYPES, type HandleType } from './key-handles';
import { checkTrack, type BezierHandle, type Interpolation, type Keyframe, type Track } from './keyframes';

/**
 * A number track as compact text (for a URL): keys separated by ';', a key's fields by ',':
 * `frame,value,mode[,…]` with the mode as one letter — s step, l linear, c Catmull-Rom, k Kochanek–Bartels
 * (then tension, continuity, bias), h Hermite (then the in and out slopes), b Bezier (then the in handle's
 * frames and value, the out handle's frames and value). Absent tangents/handles are written as empty fields.
 * After the mode's numbers, tagged fields (a capital letter first; links without them parse as before):
 * `H<t>` the handle type (f Free, a Aligned, v Vector, u Auto, c Auto Clamped), and for a key that is not
 * Bezier but has Bezier handles (the in handle of a key after a Bezier key) `I<frames>:<value>`,
 * `O<frames>:<value>`.
 * Example: `0,25,c;360,-40,h,0.1,0.2;720,60,b,-60,0,100,3,Ha;1080,5,l,I-40:2;1440,0,b,Hc`.
 */
const LETTER: Readonly<Record<Interpolation, string>> = { step: 's', linear: 'l', 'catmull-rom': 'c', tcb: 'k', hermite: 'h', bezier: 'b' };
const MODE: Readonly<Record<string, Interpolation>> = { s: 'step', l: 'linear', c: 'catmull-rom', k: 'tcb', h: 'hermite', b: 'bezier' };
const TYPE_LETTER: Readonly<Record<HandleType, string>> = { free: 'f', aligned: 'a', vector: 'v', auto: 'u', 'auto-clamped': 'c' };
const TYPE: Readonly<Record<string, HandleType>> = Object.fromEntries(HANDLE_TYPES.map((t) => [TYPE_LETTER[t], t]));

function num(x: number, digits: number): string {
  const r = Number(x.toFixed(digits));
  return String(Object.is(r, -0) ? 0 : r);
}

/** The track's text form; values and tangents rounded to `digits` decimals (default 4). */
export function formatTrack(track: Track<number>, digits = 4): string {
  checkTrack(track);
  return track.keys
    .map((k) => {
      const f = [String(k.frame), num(k.value, digits), LETTER[k.interpolation]];
      const opt = (x: number | undefined) => (x === undefined ? '' : num(x, digits));
      if (k.interpolation === 'tcb') f.push(opt(k.tension ?? 0), opt(k.continuity ?? 0), opt(k.bias ?? 0));
      else if (k.interpolation === 'hermite') f.push(opt(k.tangentIn), opt(k.tangentOut));
      else if (k.interpolation === 'bezier') f.push(opt(k.handleIn?.frames), opt(k.handleIn?.value), opt(k.handleOut?.frames), opt(k.handleOut?.value));
      while (f.length > 3 && f[f.length - 1] === '') f.pop();
      if (k.handleType !== undefined) f.push(`H${TYPE_LETTER[k.handleType]}`);
      const tag = (letter: string, h: BezierHandle<number> | undefined) => h && f.push(`${letter}${num(h.frames, digits)}:${num(h.value, digits)}`);
      if (k.interpolation !== 'bezier') {
        tag('I', k.handleIn);
        tag('O', k.handleOut);
      }
      return f.join(',');
    })
    .join(';');
}

export interface TrackTextLimits {
  /** Angles: the period (the values must lie in (−period/2, period/2]). */
  readonly period?: number;
  readonly maxKeys: number;
  /** Keys beyond this frame are refused. */
  readonly maxFrame: number;
  /** Range of the values. */
  readonly min: number;
  readonly max: number;
}

/**
 * Why a text is refused, as a reason and its numbers, so that a widget can say it in the page's language
 * (`problem` is the English sentence). `key` and `field` count from 1.
 */
export type TrackProblem =
  | { readonly reason: 'list'; readonly max: number }
  | { readonly reason: 'key'; readonly key: number }
  | { readonly reason: 'frame'; readonly key: number; readonly max: number }
  | { readonly reason: 'value'; readonly key: number; readonly min: number; readonly max: number }
  | { readonly reason: 'extra'; readonly key: number; readonly count: number; readonly max: number }
  | { readonly reason: 'field'; readonly key: number; readonly field: number }
  | { readonly reason: 'handle'; readonly key: number }
  | { readonly reason: 'tag'; readonly key: number; readonly field: number }
  | { readonly reason: 'unit'; readonly key: number; readonly field: number }
  | { readonly reason: 'order'; readonly key: number; readonly frame: number; readonly previous: number }
  | { readonly reason: 'same'; readonly key: number; readonly frame: number }
  | { readonly reason: 'angle'; readonly key: number; readonly half: number };

/** The English sentence of a refusal (the widgets translate the reason themselves). */
export function trackProblemText(p: TrackProblem): string {
  switch (p.reason) {
    case 'list':
      return `not a list of 1 to ${p.max} keys (frame,value,mode; …)`;
    case 'key':
      return `key ${p.key} is not frame,value,mode (mode one of s l c k h b)`;
    case 'frame':
      return `key ${p.key}: the frame must be a whole number from 0 to ${p.max}`;
    case 'value':
      return `key ${p.key}: the value must be between ${p.min} and ${p.max}`;
    case 'extra':
      return `key ${p.key} has ${p.count} numbers after its mode, at most ${p.max}`;
    case 'field':
      return `key ${p.key}: field ${p.field} is not a number`;
    case 'handle':
      return `key ${p.key}: a Bezier handle needs both its frames and its value`;
    case 'tag':
      return `key ${p.key}: field ${p.field} is not a handle type (Hf Ha Hv Hu Hc) or a handle (I…:…, O…:…)`;
    case 'unit':
      return `key ${p.key}: field ${p.field} (tension, continuity or bias) must be in [−1, 1]`;
    case 'order':
      return `key ${p.key}: frame ${p.frame} must come after the previous key's frame ${p.previous}: keys are in time order`;
    case 'same':
      return `keys ${p.key - 1} and ${p.key}: two keys on frame ${p.frame}; a frame holds one key`;
    case 'angle':
      return `key ${p.key}: the value must be an angle in (−${p.half}, ${p.half}]`;
  }
}

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/** A track from its text form, or the reason it is refused (never throws). */
export function parseTrack(text: string, limits: TrackTextLimits): { readonly track: Track<number> } | { readonly problem: string; readonly why?: TrackProblem } {
  const refuse = (why: TrackProblem) => ({ problem: trackProblemText(why), why });
  const entries = text.split(';');
  if (text.trim() === '' || entries.length > limits.maxKeys) return refuse({ reason: 'list', max: limits.maxKeys });
  const keys: Keyframe<number>[] = [];
  const readNumber = (t: string): number | null => (NUMBER.test(t) && Number.isFinite(Number(t)) && Math.abs(Number(t)) <= 1e6 ? Number(t) : null);
  for (let i = 0; i < entries.length; i++) {
    const f = entries[i].split(',');
    const key1 = i + 1;
    const read = (j: number): number | undefined | null => {
      const t = (f[j] ?? '').trim();
      if (t === '') return undefined;
      return NUMBER.test(t) && Number.isFinite(Number(t)) ? Number(t) : null;
    };
    const frame = read(0);
    const value = read(1);
    const mode = MODE[(f[2] ?? '').trim()];
    if (frame == null || value == null || !mode) return refuse({ reason: 'key', key: key1 });
    if (!Number.isInteger(frame) || frame < 0 || frame > limits.maxFrame) return refuse({ reason: 'frame', key: key1, max: limits.maxFrame });
    if (value < limits.min || value > limits.max) return refuse({ reason: 'value', key: key1, min: limits.min, max: limits.max });
    if (limits.period !== undefined && !(value > -limits.period / 2 && value <= limits.period / 2)) return refuse({ reason: 'angle', key: key1, half: limits.period / 2 });
    // The mode's numbers, then the tagged fields.
    let tagAt = f.length;
    for (let j = 3; j < f.length; j++) {
      if (/^[A-Z]/.test(f[j].trim())) {
        tagAt = j;
        break;
      }
    }
    const extra = tagAt - 3;
    const want = mode === 'tcb' ? 3 : mode === 'hermite' ? 2 : mode === 'bezier' ? 4 : 0;
    if (extra > want) return refuse({ reason: 'extra', key: key1, count: extra, max: want });
    const opts: (number | undefined)[] = [];
    for (let j = 3; j < 3 + want; j++) {
      const x = j < tagAt ? read(j) : undefined;
      if (x === null || (x !== undefined && Math.abs(x) > 1e6)) return refuse({ reason: 'field', key: key1, field: j + 1 });
      opts.push(x);
    }
    let key: Keyframe<number> = { frame, value, interpolation: mode };
    if (mode === 'tcb') {
      for (let j = 0; j < 3; j++) if (opts[j] !== undefined && Math.abs(opts[j]!) > 1) return refuse({ reason: 'unit', key: key1, field: j + 4 });
      key = { ...key, tension: opts[0] ?? 0, continuity: opts[1] ?? 0, bias: opts[2] ?? 0 };
    } else if (mode === 'hermite') {
      if (opts[0] !== undefined) key = { ...key, tangentIn: opts[0] };
      if (opts[1] !== undefined) key = { ...key, tangentOut: opts[1] };
    } else if (mode === 'bezier') {
      if ((opts[0] === undefined) !== (opts[1] === undefined) || (opts[2] === undefined) !== (opts[3] === undefined)) return refuse({ reason: 'handle', key: key1 });
      if (opts[0] !== undefined) key = { ...key, handleIn: { frames: opts[0], value: opts[1]! } };
      if (opts[2] !== undefined) key = { ...key, handleOut: { frames: opts[2], value: opts[3]! } };
    }
    for (let j = tagAt; j < f.length; j++) {
      const t = f[j].trim();
      const bad = refuse({ reason: 'tag', key: key1, field: j + 1 });
      if (t[0] === 'H' && t.length === 2 && TYPE[t[1]] && key.handleType === undefined) key = { ...key, handleType: TYPE[t[1]] };
      else if ((t[0] === 'I' || t[0] === 'O') && mode !== 'bezier') {
        const pair = t.slice(1).split(':');
        const hf = pair.length === 2 ? readNumber(pair[0]) : null;
        const hv = pair.length === 2 ? readNumber(pair[1]) : null;
        const side = t[0] === 'I' ? 'handleIn' : 'handleOut';
        if (hf === null || hv === null || key[side] !== undefined) return bad;
        key = { ...key, [side]: { frames: hf, value: hv } };
      } else return bad;
    }
    if (i > 0) {
      const prev = keys[i - 1].frame;
      if (frame === prev) return refuse({ reason: 'same', key: key1, frame });
      if (frame < prev) return refuse({ reason: 'order', key: key1, frame, previous: prev });
    }
    keys.push(key);
  }
  const track: Track<number> = limits.period === undefined ? { keys } : { keys, period: limits.period };
  try {
    checkTrack(track);
  } catch (e) {
    // The core's message names the key (e.g. two keys on one frame).
    return { problem: (e as Error).message.replace(/^track\./, '') };
  }
  return { track };
}
