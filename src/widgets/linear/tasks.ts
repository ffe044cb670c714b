import { bandScore, linearSpline, vec } from '../../core';
import { defaults, type StateOf } from '../schema';
import { round, verdict } from '../task-kit';
import { defineTasks } from '../tasks';
import { schema } from './schema';

type State = StateOf<typeof schema>;
/** The speed on each key interval (keys 1 s apart): |Q′| of each segment of the linear spline, |p_{i+1} − p_i|. */
function speeds(keys: readonly (readonly number[])[]): number[] {
  const spline = linearSpline(keys);
  return Array.from({ length: spline.segmentCount }, (_, i) => vec.length(spline.derivative(i + 0.5, 1)));
}
const inbetweens = (st: State) => ((st.keys.length - 1) * st.fps + 1) - st.keys.length;

export default defineTasks(schema, (task) => [
  task({
    id: 'constant-speed',
    text: {
      en: {
        title: 'Make the speed constant',
        prompt:
          'The keys are one second apart, so on each interval the object moves at speed $|\\mathbf{p}_{i+1} - \\mathbf{p}_i|$ per second, and the speed jumps at every key. Drag the keys so that the speed is the same on every interval (within 5 %): the plot of $|Q\'|$ becomes one flat line.',
        hints: {
          uneven: 'The speed still jumps from one interval to the next: with keys one second apart, consecutive keys must be equally far apart (the path may still turn at a key).',
          stopped: 'Two consecutive keys are on top of each other: the object stands still for a second there, speed 0. Pull them apart.',
        },
      },
      pl: {
        title: 'Spraw, by prędkość była stała',
        prompt:
          'Klucze są oddalone o sekundę, więc w każdym przedziale obiekt porusza się z prędkością $|\\mathbf{p}_{i+1} - \\mathbf{p}_i|$ na sekundę, a prędkość skacze przy każdym kluczu. Przeciągnij klucze tak, by prędkość była w każdym przedziale taka sama (z dokładnością do 5 %): wykres $|Q\'|$ staje się jedną poziomą linią.',
        hints: {
          uneven: 'Prędkość nadal skacze między przedziałami: przy kluczach co sekundę kolejne klucze muszą być od siebie jednakowo odległe (tor może przy kluczu skręcać).',
          stopped: 'Dwa kolejne klucze leżą jeden na drugim: obiekt stoi tam przez sekundę, prędkość 0. Rozsuń je.',
        },
      },
    },
    check(st) {
      const v = speeds(st.keys);
      const max = Math.max(...v), min = Math.min(...v);
      if (!(max > 0)) return verdict(false, 0, 'stopped');
      const spread = (max - min) / max;
      if (spread <= 0.05) return verdict(true, 1);
      return verdict(false, bandScore(spread, 0.05, 1), min <= 1e-9 * Math.max(1, max) ? 'stopped' : 'uneven');
    },
    // The same path direction from key to key, every step as long as the mean step.
    answer(st) {
      const v = speeds(st.keys);
      const step = v.reduce((a, b) => a + b, 0) / v.length;
      const keys = [st.keys[0].map((x) => round(x, 2))];
      for (let i = 1; i < st.keys.length; i++) {
        const d = vec.sub([0, 0], st.keys[i], st.keys[i - 1]);
        const u = vec.normalize([0, 0], d) ?? [1, 0];
        keys.push(vec.scaleAndAdd([0, 0], keys[i - 1], u, step).map((x) => round(x, 2)));
      }
      return { keys };
    },
    mistakes: {
      // A near miss: equal steps of 2 but the last of 2.2 (10 % longer).
      uneven: { keys: [[-5, 0], [-3, 0], [-1, 0], [1, 0], [3, 0], [5.2, 0]] },
      stopped: { keys: [[-4.6, -2.4], [-3, 1.3], [-3, 1.3], [-0.2, 2.7], [2, 1.3], [4.6, -2.4]] },
    },
  }),
  task({
    id: 'forty-five-inbetweens',
    text: {
      en: {
        title: 'Choose the frame rate for 45 inbetweens',
        prompt:
          'Six keys one second apart span 5 s. Every frame that is not a key is an inbetween the system has to generate. Choose the frames per second so that there are exactly 45 inbetweens — keep the six keys.',
        hints: {
          'per-interval': 'At this rate each interval gets $f - 1$ inbetweens, not $f$: a second of animation has $f$ frames, and one of them is the key. 45 over 5 intervals is 9 inbetweens each.',
          'keys-changed': 'The task counts the inbetweens of these six keys: with another number of keys the count changes. Keep six keys.',
        },
      },
      pl: {
        title: 'Dobierz liczbę klatek na sekundę dla 45 klatek pośrednich',
        prompt:
          'Sześć kluczy co sekundę obejmuje 5 s. Każda klatka, która nie jest kluczem, to klatka pośrednia, którą system musi wygenerować. Dobierz liczbę klatek na sekundę tak, by klatek pośrednich było dokładnie 45 — zostaw sześć kluczy.',
        hints: {
          'per-interval': 'Przy tej liczbie każdy przedział dostaje $f - 1$ klatek pośrednich, a nie $f$: sekunda animacji ma $f$ klatek, a jedna z nich to klucz. 45 na 5 przedziałów to po 9 klatek pośrednich.',
          'keys-changed': 'Zadanie liczy klatki pośrednie tych sześciu kluczy: przy innej liczbie kluczy liczba się zmienia. Zostaw sześć kluczy.',
        },
      },
    },
    start: { fps: 6 },
    check(st) {
      if (st.keys.length !== 6) return verdict(false, 0, 'keys-changed');
      const n = inbetweens(st);
      if (n === 45) return verdict(true, 1);
      return verdict(false, bandScore(Math.abs(n - 45), 0, 45), (st.keys.length - 1) * st.fps === 45 ? 'per-interval' : undefined);
    },
    answer: (st) => (st.keys.length === 6 ? { fps: 10 } : { fps: 10, keys: defaults(schema).keys.map((p) => [...p]) }),
    mistakes: {
      'per-interval': { fps: 9 },
      'keys-changed': { fps: 10, keys: [[-4.6, -2.4], [-3, 1.3], [-1.2, 2.6], [-0.2, 2.7], [2, 1.3], [3.3, -0.5], [4.6, -2.4]] },
    },
  }),
]);
