import { bandScore, frameCount, inbetweenCount, keyFrames, sampleTrack, trackEdit, wrapDegrees, type Track } from '../../core';
import { defaults, type StateOf } from '../schema';
import { verdict } from '../task-kit';
import { defineTasks } from '../tasks';
import { CHANNELS, MAX_KEYS, schema, type ChannelId } from './schema';

type State = StateOf<typeof schema>;
const DEFAULTS = defaults(schema);
const ANGLE: Readonly<Record<ChannelId, boolean>> = { sx: false, sy: false, alpha: true, beta: true };

/** The strike the hand holds at: the default animation's third key, 24 s at 30 frames per second. */
const HOLD_FROM = 720;
const HOLD_TO = 840;
/** How far channel c strays over frames HOLD_FROM … HOLD_TO from its value at HOLD_FROM (sampled every frame, through the core's evaluation). */
function drift(track: Track<number>, angle: boolean): number {
  const v0 = sampleTrack(track, HOLD_FROM);
  let worst = 0;
  for (let f = HOLD_FROM + 1; f <= HOLD_TO; f++) {
    const d = sampleTrack(track, f) - v0;
    worst = Math.max(worst, Math.abs(angle ? wrapDegrees(d) : d));
  }
  return worst;
}
/** A channel holds when it strays less than 0.001 units (S) or 0.01° (α, β). */
const holds = (st: State, c: ChannelId) => drift(st[c], ANGLE[c]) <= (ANGLE[c] ? 0.01 : 0.001);
const stepAt = (track: Track<number>) => trackEdit.setInterpolation(track, HOLD_FROM, 'step') ?? track;

const framesOf = (st: State) => frameCount(st.seconds, st.fps);
const keyCount = (st: State) => keyFrames(CHANNELS.map((c) => st[c])).length;
const rescaled = (st: State, to: number) => Object.fromEntries(CHANNELS.map((c) => [c, trackEdit.rescaleTrack(st[c], lastFrames(st), to) ?? st[c]])) as Pick<State, ChannelId>;
/** The frames the state's keys were placed in (a link may carry keys past its length: the keys win, as in the widget). */
const lastFrames = (st: State) => Math.max(framesOf(st), ...CHANNELS.map((c) => st[c].keys[st[c].keys.length - 1].frame + 1));
const TARGET = 3594;

export default defineTasks(schema, (task) => [
  task({
    id: 'hold-the-strike',
    text: {
      en: {
        title: 'Make the hand stop at the strike',
        prompt:
          'At frame 720 (24 s) the arm strikes. Make the hand hold still from frame 720 to frame 840 (24 s to 28 s): the pose $S$, $\\alpha$, $\\beta$ must not change in between. (Which interpolation holds a key’s value until the next key?)',
        hints: {
          'part-of-pose': 'Some channels now hold still, but not all: the hand is placed by $S$, $\\alpha$ and $\\beta$ together, so it still moves. Change the interpolation for the whole pose, or hold every channel.',
          'smooth-through': 'The curves pass smoothly through the strike, so the hand only slows down there. Between two keys it stands still only if the values do not change: hold the key’s value (step), or add a key at 840 with the same pose and join them by a straight line.',
        },
      },
      pl: {
        title: 'Zatrzymaj dłoń w chwili uderzenia',
        prompt:
          'W klatce 720 (24 s) ramię uderza. Spraw, by dłoń stała w miejscu od klatki 720 do klatki 840 (od 24 s do 28 s): poza $S$, $\\alpha$, $\\beta$ nie może się w tym czasie zmieniać. (Która interpolacja zatrzymuje wartość klucza aż do następnego klucza?)',
        hints: {
          'part-of-pose': 'Niektóre kanały stoją już w miejscu, ale nie wszystkie: dłoń ustawiają razem $S$, $\\alpha$ i $\\beta$, więc nadal się porusza. Zmień interpolację dla całej pozy albo zatrzymaj każdy kanał.',
          'smooth-through': 'Krzywe przechodzą gładko przez uderzenie, więc dłoń tylko tam zwalnia. Między dwoma kluczami stoi w miejscu tylko wtedy, gdy wartości się nie zmieniają: zatrzymaj wartość klucza (step) albo dodaj klucz w klatce 840 z tą samą pozą i połącz je odcinkiem.',
        },
      },
    },
    start: { frame: 700, ch: 'alpha', key: 2 },
    check(st) {
      const held = CHANNELS.filter((c) => holds(st, c)).length;
      if (held === CHANNELS.length) return verdict(true, 1);
      return verdict(false, (0.9 * held) / CHANNELS.length, held > 0 ? 'part-of-pose' : 'smooth-through');
    },
    answer: (st) => Object.fromEntries(CHANNELS.map((c) => [c, stepAt(st[c])])) as Partial<State>,
    mistakes: { 'part-of-pose': { alpha: stepAt(DEFAULTS.alpha) }, 'smooth-through': {} },
  }),
  task({
    id: 'inbetweens-at-60',
    text: {
      en: {
        title: 'A keyframe system that must generate 3594 frames',
        prompt:
          'A 60 s animation at 30 frames per second is 1800 frames; with 6 key frames the keyframe system must generate 1794. Keep the 60 seconds and the six keys, and change the animation so that the system must generate exactly 3594 frames.',
        hints: {
          longer: 'That gives 3600 frames, but the animation is no longer 60 s long: keep the length and raise the frame rate instead.',
          'more-keys': 'A key frame is drawn by the animator, not generated: with more than six keys the system generates fewer frames. Keep the six keys.',
        },
      },
      pl: {
        title: 'System klatek kluczowych, który musi wygenerować 3594 klatki',
        prompt:
          'Animacja 60 s przy 30 klatkach na sekundę to 1800 klatek; przy 6 klatkach kluczowych system musi wygenerować 1794. Zostaw 60 sekund i sześć kluczy i zmień animację tak, by system musiał wygenerować dokładnie 3594 klatki.',
        hints: {
          longer: 'To daje 3600 klatek, ale animacja nie trwa już 60 s: zostaw długość, a podnieś liczbę klatek na sekundę.',
          'more-keys': 'Klatkę kluczową rysuje animator, system jej nie generuje: przy więcej niż sześciu kluczach system generuje mniej klatek. Zostaw sześć kluczy.',
        },
      },
    },
    start: { seconds: 60, fps: 30 },
    check(st) {
      const keys = keyCount(st);
      const count = inbetweenCount(framesOf(st), Math.min(keys, framesOf(st)));
      if (count === TARGET && st.seconds === 60 && keys === 6) return verdict(true, 1);
      const score = 0.9 * bandScore(Math.abs(count - TARGET), 0, TARGET);
      return verdict(false, score, st.seconds !== 60 && framesOf(st) >= 3600 ? 'longer' : keys > 6 ? 'more-keys' : undefined);
    },
    // The frame rate doubled, the keys where they were in time (on the six keys of the default animation if keys were added).
    answer: (st) => ({ seconds: 60, fps: 60, frame: Math.min(st.frame * 2, 3599), ...rescaled(keyCount(st) === 6 ? st : DEFAULTS, 3600) }),
    mistakes: {
      longer: { seconds: 120, ...rescaled(DEFAULTS, 3600) },
      'more-keys': { fps: 60, ...rescaled(DEFAULTS, 3600), alpha: trackEdit.insertKey(rescaled(DEFAULTS, 3600).alpha, 100, MAX_KEYS)! },
    },
  }),
]);
