import { bandScore, catmullRom, catmullRomTangents, minimumSpeed, selfIntersections, vec, type CatmullRomEnds } from '../../core';
import type { StateOf } from '../schema';
import { gap, round, verdict } from '../task-kit';
import { defineTasks } from '../tasks';
import { ALPHA, PRESET_POINTS, schema, type Param } from './schema';

type State = StateOf<typeof schema>;
const splineOf = (st: State) => catmullRom(st.points, { alpha: ALPHA[st.param as Param], closed: st.closed, ends: st.ends as CatmullRomEnds });
/** The polygon's size, the scale of "the curve stops" (a speed that small is a cusp). */
const sizeOf = (points: readonly (readonly number[])[]) => Math.max(...points.map((p) => gap(p, points[0])), 1);
const TARGET = [3, 0];

export default defineTasks(schema, (task) => [
  task({
    id: 'closed-loop-no-cusp',
    text: {
      en: {
        title: 'A closed loop without a cusp or a kink',
        prompt:
          'These five points make a hairpin. Make the Catmull-Rom spline a closed loop through all of them in which no segment has a cusp (the curve stopping and turning back, $\\mathbf{Q}\' = \\mathbf{0}$) or crosses itself. You may move the points, or choose how the knots are spaced.',
        hints: {
          open: 'The curve is still open: close the loop (the last point joins the first; a closed curve has a segment per point).',
          cusp: 'The loop stops dead somewhere: a tangent $\\tfrac12(\\mathbf{p}_{i+1} - \\mathbf{p}_{i-1})$ is zero because two points either side of $\\mathbf{p}_i$ coincide, and the curve turns back in a cusp. Move one of them.',
          crossing: 'A segment crosses itself (ringed): with uniform knots the long chords either side of a short one give tangents over three times its length, and the segment overshoots into a loop. Try centripetal knots, or move the points apart.',
        },
      },
      pl: {
        title: 'Zamknięta pętla bez ostrza i supełka',
        prompt:
          'Te pięć punktów tworzy spinkę. Spraw, by krzywa Catmulla-Roma była zamkniętą pętlą przez wszystkie punkty, w której żaden segment nie ma ostrza (krzywa staje i zawraca, $\\mathbf{Q}\' = \\mathbf{0}$) ani nie przecina samego siebie. Możesz przesuwać punkty albo wybrać rozstaw węzłów.',
        hints: {
          open: 'Krzywa jest nadal otwarta: zamknij pętlę (ostatni punkt łączy się z pierwszym; krzywa zamknięta ma po segmencie na punkt).',
          cusp: 'Pętla gdzieś staje w miejscu: styczna $\\tfrac12(\\mathbf{p}_{i+1} - \\mathbf{p}_{i-1})$ jest zerowa, bo dwa punkty po obu stronach $\\mathbf{p}_i$ się pokrywają, i krzywa zawraca w ostrzu. Przesuń jeden z nich.',
          crossing: 'Segment przecina sam siebie (zaznaczony kółkiem): przy węzłach równomiernych długie cięciwy po obu stronach krótkiej dają styczne ponad trzy razy dłuższe od niej i segment przestrzeliwuje w pętelkę. Spróbuj węzłów dośrodkowych albo rozsuń punkty.',
        },
      },
    },
    start: { points: PRESET_POINTS.map((p) => [...p]), param: 'uniform', ends: 'none', closed: false },
    check(st) {
      if (!st.closed) return verdict(false, 0.2, 'open');
      const spline = splineOf(st);
      if (minimumSpeed(spline).speed <= 1e-3 * sizeOf(st.points)) return verdict(false, 0.4, 'cusp');
      const crossings = selfIntersections(spline).length;
      if (crossings === 0) return verdict(true, 1);
      return verdict(false, 0.6, 'crossing');
    },
    answer: () => ({ closed: true, param: 'centripetal', points: PRESET_POINTS.map((p) => [...p]) }),
    mistakes: {
      open: { param: 'centripetal' },
      cusp: { closed: true, points: [[-4, -2], [4, -2], [-4, -2], [0, 2.5]] },
      crossing: { closed: true },
    },
  }),
  task({
    id: 'tangent-at-p2',
    text: {
      en: {
        title: 'The tangent rule: make p′₂ = (3, 0)',
        prompt:
          'In the (uniform) Catmull-Rom spline the tangent at $\\mathbf{p}_i$ is half of the vector connecting $\\mathbf{p}_{i-1}$ to $\\mathbf{p}_{i+1}$: $\\mathbf{p}\'_i = \\frac{\\mathbf{p}_{i+1} - \\mathbf{p}_{i-1}}{2}$. Move the points so that the tangent at $\\mathbf{p}_2$ is $(3,\\ 0)$ (within 0.1).',
        hints: {
          'whole-chord': 'The chord $\\mathbf{p}_3 - \\mathbf{p}_1$ is $(3,\\ 0)$, so the tangent is half of it, $(1.5,\\ 0)$: the chord must be twice as long.',
          'not-horizontal': 'The tangent has the right length but is not horizontal: $\\mathbf{p}_1$ and $\\mathbf{p}_3$ must be at the same height.',
          'not-uniform': 'The rule $\\tfrac12(\\mathbf{p}_{i+1} - \\mathbf{p}_{i-1})$ is the uniform spline’s; with centripetal or chordal knots the tangents are scaled differently. Choose uniform knots.',
        },
      },
      pl: {
        title: 'Reguła stycznej: spraw, by p′₂ = (3, 0)',
        prompt:
          'W (równomiernej) krzywej Catmulla-Roma styczna w $\\mathbf{p}_i$ to połowa wektora łączącego $\\mathbf{p}_{i-1}$ z $\\mathbf{p}_{i+1}$: $\\mathbf{p}\'_i = \\frac{\\mathbf{p}_{i+1} - \\mathbf{p}_{i-1}}{2}$. Przesuń punkty tak, by styczna w $\\mathbf{p}_2$ była równa $(3,\\ 0)$ (z dokładnością do 0.1).',
        hints: {
          'whole-chord': 'Cięciwa $\\mathbf{p}_3 - \\mathbf{p}_1$ to $(3,\\ 0)$, więc styczna jest jej połową, $(1.5,\\ 0)$: cięciwa musi być dwa razy dłuższa.',
          'not-horizontal': 'Styczna ma dobrą długość, ale nie jest pozioma: $\\mathbf{p}_1$ i $\\mathbf{p}_3$ muszą być na tej samej wysokości.',
          'not-uniform': 'Reguła $\\tfrac12(\\mathbf{p}_{i+1} - \\mathbf{p}_{i-1})$ dotyczy krzywej równomiernej; przy węzłach dośrodkowych lub cięciwowych styczne są skalowane inaczej. Wybierz węzły równomierne.',
        },
      },
    },
    start: { points: [[-7, -2], [-4.5, 1.5], [-1.5, -1.2], [-1, 2.8], [4.5, -1.5], [7, 1]], param: 'uniform', ends: 'none', closed: false, focus: 2 },
    check(st) {
      if (st.points.length < 4) return verdict(false, 0);
      const tangent = catmullRomTangents(st.points, { closed: st.closed, ends: st.ends as CatmullRomEnds })[2];
      if (!tangent) return verdict(false, 0);
      const error = gap(tangent, TARGET);
      const uniform = st.param === 'uniform';
      if (error <= 0.1 && uniform) return verdict(true, 1);
      const score = bandScore(error, 0.1, 3) * (uniform ? 1 : 0.5);
      if (!uniform) return verdict(false, score, error <= 0.1 ? 'not-uniform' : undefined);
      const mistake = gap(tangent, [1.5, 0]) <= 0.1 ? 'whole-chord' : Math.abs(vec.length(tangent) - 3) <= 0.1 ? 'not-horizontal' : undefined;
      return verdict(false, score, mistake);
    },
    answer: (st) => ({ param: 'uniform', points: st.points.map((p, i) => (i === 3 ? [round(st.points[1][0] + 6), st.points[1][1]] : [...p])) }),
    mistakes: {
      'whole-chord': { points: [[-7, -2], [-4.5, 1.5], [-1.5, -1.2], [-1.5, 1.5], [4.5, -1.5], [7, 1]] },
      'not-horizontal': { points: [[-7, -2], [-4.5, 1.5], [-1.5, -1.2], [-4.5, 7.5], [4.5, -1.5], [7, 1]] },
      'not-uniform': { param: 'centripetal', points: [[-7, -2], [-4.5, 1.5], [-1.5, -1.2], [1.5, 1.5], [4.5, -1.5], [7, 1]] },
    },
  }),
]);
