import { bandScore, conditionNumber, naturalCubic, vec, type NaturalCubic } from '../../core';
import type { StateOf } from '../schema';
import { round, verdict } from '../task-kit';
import { defineTasks } from '../tasks';
import { schema } from './schema';

type State = StateOf<typeof schema>;
const tsOf = (st: State) => [st.t1, st.t2, st.t3, st.t4];
/** The cubic through the points at the tᵢ, or null where T is singular (equal tᵢ). */
function cubicOf(st: State): NaturalCubic | null {
  try {
    return naturalCubic(st.points, tsOf(st));
  } catch {
    return null;
  }
}
/** κ∞(T) of the state's tᵢ (Infinity where T is singular). */
const kappa = (st: State) => {
  const c = cubicOf(st);
  return c ? conditionNumber(c.matrix as number[][]) : Infinity;
};
const GOOD = 200;
/** The largest distance of the points P2, P3 from the line P1P4, relative to |P4 − P1|. */
function offLine(points: readonly (readonly number[])[]): number {
  const d = vec.sub([0, 0], points[3], points[0]);
  const L = vec.length(d);
  if (!(L > 0)) return Infinity;
  return Math.max(...[1, 2].map((k) => Math.abs(d[0] * (points[k][1] - points[0][1]) - d[1] * (points[k][0] - points[0][0])) / (L * L)));
}

export default defineTasks(schema, (task) => [
  task({
    id: 'condition-below-200',
    text: {
      en: {
        title: 'Make T well conditioned: κ∞(T) below 200',
        prompt:
          'The cubic through four points is $[t^3\\ t^2\\ t\\ 1] \\cdot T^{-1} \\cdot G$, and $T^{-1}$ amplifies errors of the data by up to $\\kappa_\\infty(T)$. Now $t_2$ and $t_3$ are bunched at the start. Move the $t_i$ (keeping them in $[0, 1]$) so that $\\kappa_\\infty(T) < 200$.',
        hints: {
          singular: 'The $t_i$ nearly coincide: two rows of $T$ are almost equal, so $\\kappa_\\infty(T)$ is over $10^4$ and the cubic is not even drawn. Spread them out.',
          bunched: 'Two of the $t_i$ are still close together, so their rows of $T$ are nearly the same and $\\kappa_\\infty(T)$ stays in the hundreds or thousands. Spread $t_2$ and $t_3$ over the interval.',
          even: 'Close: evenly spaced $t_i = 0, \\tfrac13, \\tfrac23, 1$ give $\\kappa_\\infty(T) = 216$. Move $t_2$ and $t_3$ a little towards the ends.',
        },
      },
      pl: {
        title: 'Spraw, by T było dobrze uwarunkowane: κ∞(T) poniżej 200',
        prompt:
          'Krzywa sześcienna przez cztery punkty to $[t^3\\ t^2\\ t\\ 1] \\cdot T^{-1} \\cdot G$, a $T^{-1}$ wzmacnia błędy danych nawet $\\kappa_\\infty(T)$ razy. Teraz $t_2$ i $t_3$ są stłoczone na początku. Przesuń $t_i$ (w przedziale $[0, 1]$) tak, by $\\kappa_\\infty(T) < 200$.',
        hints: {
          singular: '$t_i$ prawie się pokrywają: dwa wiersze $T$ są niemal równe, więc $\\kappa_\\infty(T)$ przekracza $10^4$ i krzywa nie jest nawet rysowana. Rozsuń je.',
          bunched: 'Dwa z $t_i$ są nadal blisko siebie, więc ich wiersze w $T$ są prawie takie same, a $\\kappa_\\infty(T)$ pozostaje w setkach lub tysiącach. Rozłóż $t_2$ i $t_3$ na przedziale.',
          even: 'Blisko: równo rozłożone $t_i = 0, \\tfrac13, \\tfrac23, 1$ dają $\\kappa_\\infty(T) = 216$. Przesuń $t_2$ i $t_3$ nieco w stronę końców.',
        },
      },
    },
    start: { t1: 0, t2: 0.05, t3: 0.1, t4: 1 },
    check(st) {
      const k = kappa(st);
      if (k < GOOD) return verdict(true, 1);
      const score = bandScore(Math.log10(k / GOOD), 0, 2);
      return verdict(false, score, k > 1e4 ? 'singular' : k <= 250 ? 'even' : 'bunched');
    },
    answer: () => ({ t1: 0, t2: 0.25, t3: 0.75, t4: 1 }),
    mistakes: { singular: { t2: 0.002, t3: 0.004 }, bunched: {}, even: { t2: 0.3333, t3: 0.6667 } },
  }),
  task({
    id: 'straight-line',
    text: {
      en: {
        title: 'Make the cubic a straight line at constant speed',
        prompt:
          'Place the four points $\\mathbf{Q}(t_1) \\ldots \\mathbf{Q}(t_4)$ so that the cubic is a straight line traced at constant speed: $\\mathbf{a} = \\mathbf{b} = \\mathbf{0}$, so $\\mathbf{Q}(t) = \\mathbf{c}t + \\mathbf{d}$.',
        hints: {
          'uneven-spacing': 'The points are on one line, so the curve is straight — but they are not spaced like the $t_i$: $\\mathbf{Q}$ speeds up and slows down along the line, so $\\mathbf{a}$ and $\\mathbf{b}$ are not zero. Space them in proportion to the gaps between the $t_i$.',
          'off-line': 'A point is off the line through the others: the cubic has to bend to pass through it.',
        },
      },
      pl: {
        title: 'Spraw, by krzywa była odcinkiem przebieganym ze stałą prędkością',
        prompt:
          'Ustaw cztery punkty $\\mathbf{Q}(t_1) \\ldots \\mathbf{Q}(t_4)$ tak, by krzywa była prostą przebieganą ze stałą prędkością: $\\mathbf{a} = \\mathbf{b} = \\mathbf{0}$, czyli $\\mathbf{Q}(t) = \\mathbf{c}t + \\mathbf{d}$.',
        hints: {
          'uneven-spacing': 'Punkty leżą na jednej prostej, więc krzywa jest prosta — ale nie są rozłożone tak jak $t_i$: $\\mathbf{Q}$ przyspiesza i zwalnia na prostej, więc $\\mathbf{a}$ i $\\mathbf{b}$ nie są zerowe. Rozłóż je proporcjonalnie do odstępów między $t_i$.',
          'off-line': 'Jeden z punktów nie leży na prostej przez pozostałe: krzywa musi się wygiąć, by przez niego przejść.',
        },
      },
    },
    check(st) {
      const c = cubicOf(st);
      if (!c) return verdict(false, 0);
      const scale = Math.max(1, vec.length(c.coefficients[2]));
      const ab = Math.max(vec.length(c.coefficients[0]), vec.length(c.coefficients[1])) / scale;
      if (ab <= 0.01) return verdict(true, 1);
      return verdict(false, bandScore(ab, 0.01, 3), offLine(st.points) <= 0.005 ? 'uneven-spacing' : 'off-line');
    },
    answer(st) {
      const [p1, , , p4] = st.points;
      const ts = tsOf(st);
      const at = (t: number) => vec.lerp([0, 0], p1, p4, (t - ts[0]) / (ts[3] - ts[0])).map((x) => round(x, 3));
      return { points: [p1, at(ts[1]), at(ts[2]), p4].map((p) => [...p]) };
    },
    mistakes: { 'uneven-spacing': { points: [[-5, -1.5], [0, 0], [2.5, 0.75], [5, 1.5]] }, 'off-line': {} },
  }),
]);
