import { checkTrack, type Interpolation, type Keyframe, type Track } from './keyframes';

/**
 * A number track as compact text (for a URL): keys separated by ';', a key's fields by ',':
 * `frame,value,mode[,…]` with the mode as one letter — s step, l linear, c Catmull-Rom, k Kochanek–Bartels
 * (then tension, continuity, bias), h Hermite (then the in and out slopes), b Bezier (then the in handle's
 * frames and value, the out handle's frames and value). Absent tangents/handles are written as empty fields.
 * Example: `0,25,c;360,-40,h,0.1,0.2;720,60,b,-60,0,100,3`.
 */
const LETTER: Readonly<Record<Interpolation, string>> = { step: 's', linear: 'l', 'catmull-rom': 'c', tcb: 'k', hermite: 'h', bezier: 'b' };
const MODE: Readonly<Record<string, Interpolation>> = { s: 'step', l: 'linear', c: 'catmull-rom', k: 'tcb', h: 'hermite', b: 'bezier' };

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

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/** A track from its text form, or the reason it is refused (never throws). */
export function parseTrack(text: string, limits: TrackTextLimits): { readonly track: Track<number> } | { readonly problem: string } {
  const entries = text.split(';');
  if (text.trim() === '' || entries.length > limits.maxKeys) return { problem: `not a list of 1 to ${limits.maxKeys} keys (frame,value,mode; …)` };
  const keys: Keyframe<number>[] = [];
  for (let i = 0; i < entries.length; i++) {
    const f = entries[i].split(',');
    const read = (j: number): number | undefined | null => {
      const t = (f[j] ?? '').trim();
      if (t === '') return undefined;
      return NUMBER.test(t) && Number.isFinite(Number(t)) ? Number(t) : null;
    };
    const frame = read(0);
    const value = read(1);
    const mode = MODE[(f[2] ?? '').trim()];
    if (frame == null || value == null || !mode) return { problem: `key ${i + 1} is not frame,value,mode (mode one of s l c k h b)` };
    if (!Number.isInteger(frame) || frame < 0 || frame > limits.maxFrame) return { problem: `key ${i + 1}: the frame must be a whole number from 0 to ${limits.maxFrame}` };
    if (value < limits.min || value > limits.max) return { problem: `key ${i + 1}: the value must be between ${limits.min} and ${limits.max}` };
    const extra = f.length - 3;
    const want = mode === 'tcb' ? 3 : mode === 'hermite' ? 2 : mode === 'bezier' ? 4 : 0;
    if (extra > want) return { problem: `key ${i + 1} has ${extra} numbers after its mode, at most ${want}` };
    const opts: (number | undefined)[] = [];
    for (let j = 3; j < 3 + want; j++) {
      const x = read(j);
      if (x === null || (x !== undefined && Math.abs(x) > 1e6)) return { problem: `key ${i + 1}: field ${j + 1} is not a number` };
      opts.push(x);
    }
    let key: Keyframe<number> = { frame, value, interpolation: mode };
    if (mode === 'tcb') key = { ...key, tension: opts[0] ?? 0, continuity: opts[1] ?? 0, bias: opts[2] ?? 0 };
    else if (mode === 'hermite') {
      if (opts[0] !== undefined) key = { ...key, tangentIn: opts[0] };
      if (opts[1] !== undefined) key = { ...key, tangentOut: opts[1] };
    } else if (mode === 'bezier') {
      if ((opts[0] === undefined) !== (opts[1] === undefined) || (opts[2] === undefined) !== (opts[3] === undefined)) return { problem: `key ${i + 1}: a Bezier handle needs both its frames and its value` };
      if (opts[0] !== undefined) key = { ...key, handleIn: { frames: opts[0], value: opts[1]! } };
      if (opts[2] !== undefined) key = { ...key, handleOut: { frames: opts[2], value: opts[3]! } };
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
