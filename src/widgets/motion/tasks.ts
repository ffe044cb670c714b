import { EASINGS, arcLength, bezierPath, catmullRom, pathTiming, type EasingName, type PathTiming, type TimingKind } from '../../core';
import type { StateOf } from '../schema';
import { verdict } from '../task-kit';
import { defineTasks } from '../tasks';
import { schema, type TimingId } from './schema';

type State = StateOf<typeof schema>;
const KIND: Record<TimingId, TimingKind> = { t: 'parameter', arc: 'arc-length', ease: 'eased' };
/** The state's timing of its path, as the widget builds it (core's pathTiming). */
function timingOf(st: State): PathTiming | null {
  try {
    const spline = st.curve === 'bezier' ? bezierPath(st.points) : catmullRom(st.points);
    return pathTiming(spline, KIND[st.timing as TimingId], { arcLength: arcLength(spline), easing: EASINGS[st.ease as EasingName] });
  } catch {
    return null; // a path of coincident points: nothing moves
  }
}
/** The speed ds/dτ at 41 instants of the animation. */
const speeds = (timing: PathTiming) => Array.from({ length: 41 }, (_, k) => timing.speedAt(k / 40));

export default defineTasks(schema, (task) => [
  task({
    id: 'constant-speed',
    text: {
      en: {
        title: 'Make the object move at constant speed',
        prompt:
          'With $t$ as time the object speeds up where the control points lie far apart and slows down where they bunch up: $|\\mathbf{Q}\'(t)|$ varies. Make it move along the same path at constant speed, from start to end (the speed plot flat, within 2 %).',
        hints: {
          parameter: 'With $t$ as time, equal steps of $t$ are unequal steps along the path. Time the motion by the distance travelled, the arc length $s$, instead.',
          eased: 'Ease in–out starts and stops at rest, so its speed is not constant: it is the arc length timing with a profile $e(\\tau)$ on top. Take the profile away.',
        },
      },
      pl: {
        title: 'Spraw, by obiekt poruszał się ze stałą prędkością',
        prompt:
          'Gdy $t$ jest czasem, obiekt przyspiesza tam, gdzie punkty kontrolne są daleko od siebie, i zwalnia tam, gdzie się skupiają: $|\\mathbf{Q}\'(t)|$ się zmienia. Spraw, by poruszał się po tym samym torze ze stałą prędkością, od początku do końca (wykres prędkości płaski, z dokładnością do 2 %).',
        hints: {
          parameter: 'Gdy $t$ jest czasem, równe kroki $t$ to nierówne kroki wzdłuż toru. Odmierzaj ruch przebytą drogą, długością łuku $s$.',
          eased: 'Wejście i wyjście łagodne zaczyna i kończy w spoczynku, więc prędkość nie jest stała: to odmierzanie długością łuku z nałożonym profilem $e(\\tau)$. Usuń profil.',
        },
      },
    },
    start: { timing: 't', curve: 'catmull-rom' },
    check(st) {
      const timing = timingOf(st);
      if (!timing) return verdict(false, 0);
      const v = speeds(timing);
      const max = Math.max(...v), min = Math.min(...v);
      const spread = max > 0 ? (max - min) / max : 1;
      if (spread <= 0.02) return verdict(true, 1);
      return verdict(false, Math.max(0, 0.9 * (1 - spread)), st.timing === 'ease' ? 'eased' : st.timing === 't' ? 'parameter' : undefined);
    },
    answer: () => ({ timing: 'arc' }),
    mistakes: { parameter: {}, eased: { timing: 'ease' } },
  }),
  task({
    id: 'start-and-stop-at-rest',
    text: {
      en: {
        title: 'Start and stop at rest',
        prompt:
          'A real object does not start at full speed: make the object start from rest at time 0 and come to rest at 4 s (speed 0 at both ends), moving along the whole path.',
        hints: {
          constant: 'By arc length the speed is constant — the same at the ends as in the middle, not zero. An ease-in/ease-out profile $e(\\tau)$ makes it start and stop at rest.',
          parameter: 'With $t$ as time the object leaves $\\mathbf{Q}(0)$ at speed $|\\mathbf{Q}\'(0)|$, not at rest. Use an ease-in/ease-out timing.',
        },
      },
      pl: {
        title: 'Ruszaj i zatrzymuj się ze spoczynku',
        prompt:
          'Prawdziwy obiekt nie rusza od razu z pełną prędkością: spraw, by obiekt ruszał ze spoczynku w chwili 0 i zatrzymywał się w 4 s (prędkość 0 na obu końcach), przebywając cały tor.',
        hints: {
          constant: 'Przy odmierzaniu długością łuku prędkość jest stała — na końcach taka sama jak w środku, a nie zerowa. Profil łagodnego wejścia i wyjścia $e(\\tau)$ sprawia, że obiekt rusza i staje w spoczynku.',
          parameter: 'Gdy $t$ jest czasem, obiekt opuszcza $\\mathbf{Q}(0)$ z prędkością $|\\mathbf{Q}\'(0)|$, a nie ze spoczynku. Użyj łagodnego wejścia i wyjścia.',
        },
      },
    },
    start: { timing: 't', curve: 'catmull-rom' },
    check(st) {
      const timing = timingOf(st);
      if (!timing) return verdict(false, 0);
      const v = speeds(timing);
      const top = Math.max(...v);
      const ends = top > 0 ? Math.max(timing.speedAt(0), timing.speedAt(1)) / top : 1;
      if (ends <= 1e-6) return verdict(true, 1);
      return verdict(false, Math.max(0, 0.9 * (1 - ends)), st.timing === 'arc' ? 'constant' : st.timing === 't' ? 'parameter' : undefined);
    },
    answer: () => ({ timing: 'ease' }),
    mistakes: { constant: { timing: 'arc' }, parameter: {} },
  }),
]);
