/**
 * The widget's state fields (its URL), apart from its mount code so that its tasks (tasks.ts) load without it.
 */
import { formatTrack, parseTrack, type Interpolation, type Keyframe, type Track, type TrackProblem } from '../../core';
import { fill, pick, type Lang } from '../../ui/i18n';
import { TIMELINE_SPEEDS } from '../../ui/timeline-speeds';
import { bool, choice, coded, int, num } from '../schema';
import { STRINGS } from './strings';

export const MAX_SECONDS = 120;
export const MAX_FPS = 60;
export const MAX_FRAMES = MAX_SECONDS * MAX_FPS;
export const MAX_KEYS = 40;
export type ChannelId = 'sx' | 'sy' | 'alpha' | 'beta';
export const CHANNELS: readonly ChannelId[] = ['sx', 'sy', 'alpha', 'beta'];

/** The slide's six keys over 1800 frames: rest, raise, strike, raise, strike, rest — the arm as a hammer. */
export const KEY_FRAMES = [0, 360, 720, 1080, 1440, 1799];
export const MODES: readonly Interpolation[] = ['linear', 'catmull-rom', 'bezier', 'hermite', 'tcb', 'catmull-rom'];
export const POSES: Readonly<Record<ChannelId, readonly number[]>> = {
  sx: [-3.5, -3.8, -3.1, -3.8, -3.1, -3.5],
  sy: [0.2, 0.4, 0, 0.4, 0, 0.2],
  alpha: [40, 110, 5, 115, 0, 40],
  beta: [0, -45, 30, -50, 35, 0],
};

export function defaultTrack(id: ChannelId): Track<number> {
  const keys = KEY_FRAMES.map((frame, i): Keyframe<number> => {
    const k: Keyframe<number> = { frame, value: POSES[id][i], interpolation: MODES[i] };
    return MODES[i] === 'tcb' ? { ...k, tension: 0.5, continuity: 0, bias: 0 } : k;
  });
  return id === 'alpha' || id === 'beta' ? { keys, period: 360 } : { keys };
}

export function trackField(id: ChannelId) {
  const angle = id === 'alpha' || id === 'beta';
  const limits = angle ? { period: 360, maxKeys: MAX_KEYS, maxFrame: MAX_FRAMES - 1, min: -180, max: 180 } : { maxKeys: MAX_KEYS, maxFrame: MAX_FRAMES - 1, min: -20, max: 20 };
  return coded<Track<number>>(defaultTrack(id), {
    parse: (raw, lang) => {
      const r = parseTrack(raw, limits);
      return 'track' in r ? { value: r.track } : { problem: r.why ? problemText(r.why, lang ?? 'en') : r.problem };
    },
    format: (t) => formatTrack(t),
    fallback: { en: STRINGS.en.fallback, pl: STRINGS.pl.fallback },
  });
}

/** A refused track in the page's language. */
function problemText(why: TrackProblem, lang: Lang): string {
  const s = pick(lang, STRINGS);
  const values: Record<string, string | number> = {};
  for (const [k, v] of Object.entries(why)) if (k !== 'reason') values[k] = v as number;
  if (why.reason === 'same') values.before = why.key - 1;
  return fill(s[`problem.${why.reason}`], values);
}

export const schema = {
  sx: trackField('sx'),
  sy: trackField('sy'),
  alpha: trackField('alpha'),
  beta: trackField('beta'),
  frame: int(437, 0, MAX_FRAMES - 1),
  seconds: num(60, { min: 1, max: MAX_SECONDS, digits: 1 }),
  fps: int(30, 1, MAX_FPS),
  loop: bool(true),
  speed: choice(TIMELINE_SPEEDS, '1'),
  onion: bool(false),
  /** The selected key: its channel and index. */
  ch: choice(CHANNELS, 'alpha'),
  key: int(1, 0, MAX_KEYS - 1),
};
