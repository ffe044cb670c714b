import { bSpline, bandScore, segmentsMovedBy, type ReadonlyVec } from '../../core';
import { defaults, type StateOf } from '../schema';
import { gap, verdict } from '../task-kit';
import { defineTasks } from '../tasks';
import { schema } from './schema';

type State = StateOf<typeof schema>;
const START = defaults(schema).points;
const open = (p: readonly ReadonlyVec[]) => bSpline(p);
/** The points that differ from the starting polygon. */
const movedPoints = (st: State) => st.points.map((p, i) => (gap(p, START[i]) > 1e-9 ? i : -1)).filter((i) => i >= 0);
const SEGMENTS = START.length - 3;
/** The closest the open B-spline comes to a point (sampled finely, 64 samples per segment). */
function distanceTo(st: State, p: readonly number[]): number {
  const spline = bSpline(st.points, { closed: st.closed });
  let best = Infinity;
  const q = [0, 0];
  for (let k = 0, n = 64 * spline.segmentCount; k <= n; k++) best = Math.min(best, gap(spline.point((k / n) * spline.segmentCount, q), p));
  return best;
}

export default defineTasks(schema, (task) => [
  task({
    id: 'only-the-last-two',
    text: {
      en: {
        title: 'Local control: change only the last two segments',
        prompt: `The open B-spline through these 11 points has ${SEGMENTS} segments, and each point moves at most four of them. Move one point — one only — so that exactly the last two segments of the B-spline change (the Bezier curve of degree 10 changes everywhere).`,
        hints: {
          'last-one': 'That point moves only the very last segment: it is the end of the polygon, and the last segment is the only one that uses it. Take its neighbour.',
          'too-many': 'That point moves more than the last two segments: segment $i$ uses $P_i \\ldots P_{i+3}$, so a point is shared by up to four segments. Take a point nearer the end.',
          'several-points': 'More than one point has moved: move one point only (Reset, then drag a single point).',
          closed: 'The loop is closed: a closed B-spline has no last segment. Keep the curve open.',
        },
      },
      pl: {
        title: 'Sterowanie lokalne: zmień tylko dwa ostatnie segmenty',
        prompt: `Otwarta B-spline dla tych 11 punktów ma ${SEGMENTS} segmentów, a każdy punkt porusza co najwyżej cztery z nich. Przesuń jeden punkt — tylko jeden — tak, by zmieniły się dokładnie dwa ostatnie segmenty B-spline (krzywa Béziera stopnia 10 zmienia się wszędzie).`,
        hints: {
          'last-one': 'Ten punkt porusza tylko ostatni segment: to koniec łamanej, a korzysta z niego jedynie ostatni segment. Weź jego sąsiada.',
          'too-many': 'Ten punkt porusza więcej niż dwa ostatnie segmenty: segment $i$ korzysta z $P_i \\ldots P_{i+3}$, więc punkt jest wspólny dla nawet czterech segmentów. Weź punkt bliżej końca.',
          'several-points': 'Przesunięto więcej niż jeden punkt: przesuń tylko jeden (Reset, a potem przeciągnij jeden punkt).',
          closed: 'Pętla jest zamknięta: zamknięta B-spline nie ma ostatniego segmentu. Zostaw krzywą otwartą.',
        },
      },
    },
    start: { points: START.map((p) => [...p]), closed: false },
    check(st) {
      if (st.closed) return verdict(false, 0, 'closed');
      const moved = movedPoints(st);
      if (moved.length === 0) return verdict(false, 0);
      if (moved.length > 1) return verdict(false, 0.2, 'several-points');
      const segments = segmentsMovedBy(open, st.points, moved[0]);
      if (segments.length === 2 && segments[0] === SEGMENTS - 2 && segments[1] === SEGMENTS - 1) return verdict(true, 1);
      const last = segments.includes(SEGMENTS - 1);
      return verdict(false, last ? 0.6 : 0.3, last && segments.length < 2 ? 'last-one' : 'too-many');
    },
    // P9 moves segments 6 and 7 only (segment i uses P_i … P_i+3).
    answer: () => ({ closed: false, points: START.map((p, i) => (i === START.length - 2 ? [p[0], p[1] + 1] : [...p])) }),
    mistakes: {
      'last-one': { points: START.map((p, i) => (i === 10 ? [p[0], p[1] + 1] : [...p])) },
      'too-many': { points: START.map((p, i) => (i === 8 ? [p[0], p[1] + 1] : [...p])) },
      'several-points': { points: START.map((p, i) => (i >= 9 ? [p[0], p[1] + 1] : [...p])) },
      closed: { closed: true, points: START.map((p, i) => (i === 9 ? [p[0], p[1] + 1] : [...p])) },
    },
  }),
  task({
    id: 'through-p5',
    text: {
      en: {
        title: 'Make the B-spline pass through P₅',
        prompt:
          'The B-spline approximates its points: at the knot nearest $P_5$ it is at $\\tfrac16(P_4 + 4P_5 + P_6)$, not at $P_5$. Without moving $P_5$, move its neighbours so that the B-spline passes through $P_5$ (within 0.02).',
        hints: {
          'moved-p5': '$P_5$ has moved: the task is to bring the curve to $P_5$ where it is — move $P_4$ and $P_6$ instead.',
          'not-midpoint': 'Nearly: the curve passes through $P_5$ when $\\tfrac16(P_4 + 4P_5 + P_6) = P_5$, that is, when $P_5$ is the midpoint of $P_4$ and $P_6$.',
        },
      },
      pl: {
        title: 'Spraw, by B-spline przechodziła przez P₅',
        prompt:
          'B-spline aproksymuje swoje punkty: w węźle najbliższym $P_5$ jest w $\\tfrac16(P_4 + 4P_5 + P_6)$, a nie w $P_5$. Nie ruszając $P_5$, przesuń jego sąsiadów tak, by B-spline przechodziła przez $P_5$ (z dokładnością do 0.02).',
        hints: {
          'moved-p5': '$P_5$ się przesunął: zadanie polega na doprowadzeniu krzywej do $P_5$ tam, gdzie jest — przesuwaj raczej $P_4$ i $P_6$.',
          'not-midpoint': 'Prawie: krzywa przechodzi przez $P_5$, gdy $\\tfrac16(P_4 + 4P_5 + P_6) = P_5$, czyli gdy $P_5$ jest środkiem odcinka $P_4 P_6$.',
        },
      },
    },
    start: { points: START.map((p) => [...p]), closed: false, selected: 5 },
    check(st) {
      const p5 = START[5];
      if (gap(st.points[5], p5) > 1e-6) return verdict(false, 0, 'moved-p5');
      const d = distanceTo(st, p5);
      if (d <= 0.02) return verdict(true, 1);
      return verdict(false, bandScore(d, 0.02, 0.5), d <= 0.3 ? 'not-midpoint' : undefined);
    },
    // P4 and P6 moved by the same amount, so that P5 is their midpoint.
    answer(st) {
      const [p4, p5, p6] = [st.points[4], START[5], st.points[6]];
      const shift = [p5[0] - (p4[0] + p6[0]) / 2, p5[1] - (p4[1] + p6[1]) / 2];
      return { points: st.points.map((p, i) => (i === 4 || i === 6 ? [p[0] + shift[0], p[1] + shift[1]] : i === 5 ? [...p5] : [...p])) };
    },
    mistakes: {
      'moved-p5': { points: START.map((p, i) => (i === 5 ? [0, 0] : [...p])) },
      'not-midpoint': { points: START.map((p, i) => (i === 4 ? [-1, -2.7] : [...p])) },
    },
  }),
]);
