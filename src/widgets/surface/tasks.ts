import { BEZIER, bandScore, c1SeamRow, patchDerivative, patchSeam, vec } from '../../core';
import { defaults, type StateOf } from '../schema';
import { gap, round, verdict } from '../task-kit';
import { defineTasks } from '../tasks';
import { schema } from './schema';

type State = StateOf<typeof schema>;
const D = defaults(schema);
/** The second patch's full net: the shared row (row 3 of the first), then its own rows. */
const secondNet = (st: State) => [...st.net.slice(12, 16), ...st.net2];
/** Row B₁ of the second patch that makes the seam C¹: B₁ⱼ = 2A₃ⱼ − A₂ⱼ (the core's c1SeamRow). */
const c1Row = (st: State) => c1SeamRow(st.net.slice(8, 12), st.net.slice(12, 16)).map((p) => p.map((x) => round(x)));
/** Whether every column's step across the seam, B₁ⱼ − A₃ⱼ, points along A₃ⱼ − A₂ⱼ (the tangent planes meet: G¹). */
function sameDirections(st: State): boolean {
  return [0, 1, 2, 3].every((j) => {
    const before = vec.sub([0, 0, 0], st.net[12 + j], st.net[8 + j]);
    const after = vec.sub([0, 0, 0], st.net2[j], st.net[12 + j]);
    const la = vec.length(before), lb = vec.length(after);
    return la > 0 && lb > 0 && vec.length(vec.cross([0, 0, 0], before, after)) <= 0.01 * la * lb && vec.dot(before, after) > 0;
  });
}
const TARGET = [6, 0, 0];

export default defineTasks(schema, (task) => [
  task({
    id: 'c1-across-the-seam',
    text: {
      en: {
        title: 'Make the two patches C¹ across the seam',
        prompt:
          'The second patch shares the first one’s last row ($B_{0j} = A_{3j}$), so the surface is $C^0$ across the seam — but it has a crease there. Drag the points of the second patch’s row next to the seam, $B_{1j}$, so that $\\partial\\mathbf{Q}/\\partial u$ is the same on both sides of the whole seam (without the $C^1$ switch).',
        hints: {
          switch: 'The $C^1$ switch did it for you: turn it off and place the four points $B_{1j}$ yourself — they must continue the rows of the first patch.',
          g1: 'The tangent planes meet (each $B_{1j} - A_{3j}$ points along $A_{3j} - A_{2j}$), so the crease is gone: that is $G^1$. For $C^1$ the steps must also be equally long: $B_{1j} = 2A_{3j} - A_{2j}$.',
          crease: 'Across the seam the rows still bend: $\\partial\\mathbf{Q}/\\partial u$ is $3(A_{3j} - A_{2j})$ on one side and $3(B_{1j} - B_{0j})$ on the other. Put each $B_{1j}$ on the line through $A_{2j}$ and $A_{3j}$, as far beyond $A_{3j}$ as $A_{2j}$ is before it.',
          basis: 'With the B-spline basis the patches do not share a row as Bezier patches do: choose the Bezier basis.',
        },
      },
      pl: {
        title: 'Spraw, by dwa płaty były C¹ na szwie',
        prompt:
          'Drugi płat dzieli ostatni wiersz pierwszego ($B_{0j} = A_{3j}$), więc powierzchnia jest $C^0$ na szwie — ale ma tam załamanie. Przeciągnij punkty drugiego płata z wiersza przy szwie, $B_{1j}$, tak, by $\\partial\\mathbf{Q}/\\partial u$ było takie samo po obu stronach całego szwu (bez przełącznika $C^1$).',
        hints: {
          switch: 'Zrobił to za ciebie przełącznik $C^1$: wyłącz go i ustaw cztery punkty $B_{1j}$ samodzielnie — muszą przedłużać wiersze pierwszego płata.',
          g1: 'Płaszczyzny styczne się spotykają (każde $B_{1j} - A_{3j}$ ma kierunek $A_{3j} - A_{2j}$), więc załamania nie ma: to $G^1$. Dla $C^1$ kroki muszą też być równej długości: $B_{1j} = 2A_{3j} - A_{2j}$.',
          crease: 'Na szwie wiersze nadal się załamują: $\\partial\\mathbf{Q}/\\partial u$ to $3(A_{3j} - A_{2j})$ z jednej strony i $3(B_{1j} - B_{0j})$ z drugiej. Umieść każde $B_{1j}$ na prostej przez $A_{2j}$ i $A_{3j}$, tak daleko za $A_{3j}$, jak $A_{2j}$ jest przed nim.',
          basis: 'W bazie B-spline płaty nie dzielą wiersza tak jak płaty Béziera: wybierz bazę Béziera.',
        },
      },
    },
    start: { second: true, c1: false, basis: 'bezier' },
    check(st) {
      if (st.basis !== 'bezier') return verdict(false, 0, 'basis');
      const { position, derivative } = patchSeam(BEZIER, st.net, secondNet(st));
      const c1 = position <= 1e-9 && derivative <= 0.05;
      if (c1 && !st.c1 && st.second) return verdict(true, 1);
      if (st.c1) return verdict(false, 0.5, 'switch');
      const score = bandScore(derivative, 0.05, 10) * (st.second ? 1 : 0.5);
      return verdict(false, score, sameDirections(st) ? 'g1' : 'crease');
    },
    answer: (st) => ({ basis: 'bezier', second: true, c1: false, net2: [...c1Row(st), ...st.net2.slice(4).map((p) => [...p])] }),
    mistakes: {
      switch: { c1: true, net2: [...c1Row(D), ...D.net2.slice(4)] },
      g1: { net2: [...c1SeamRow(D.net.slice(8, 12), D.net.slice(12, 16)).map((p, j) => vec.lerp([0, 0, 0], D.net[12 + j], p, 2).map((x) => round(x))), ...D.net2.slice(4)] },
      crease: {},
      basis: { basis: 'bspline' },
    },
  }),
  task({
    id: 'corner-tangent',
    text: {
      en: {
        title: 'Set the tangent at the corner: ∂Q/∂u(0, 0) = (6, 0, 0)',
        prompt:
          'At the corner $\\mathbf{Q}(0, 0) = P_{00}$ of a Bezier patch the tangent along $u$ is $\\partial\\mathbf{Q}/\\partial u = 3(P_{10} - P_{00})$, as for a Bezier curve. Move $P_{10}$ so that $\\partial\\mathbf{Q}/\\partial u(0, 0) = (6,\\ 0,\\ 0)$ (within 0.1). The arrow drawn is a third of it.',
        hints: {
          'no-three': 'You made $P_{10} - P_{00} = (6,\\ 0,\\ 0)$, so $\\partial\\mathbf{Q}/\\partial u = 3(P_{10} - P_{00}) = (18,\\ 0,\\ 0)$: the step from $P_{00}$ to $P_{10}$ is a third of the tangent.',
          tilted: 'The tangent still climbs (or dips): $P_{10}$ must be at the same height $y$ and depth $z$ as $P_{00}$.',
          basis: 'With the B-spline basis the patch does not start at $P_{00}$ and its corner tangent is not $3(P_{10} - P_{00})$: choose the Bezier basis.',
        },
      },
      pl: {
        title: 'Ustaw styczną w narożniku: ∂Q/∂u(0, 0) = (6, 0, 0)',
        prompt:
          'W narożniku $\\mathbf{Q}(0, 0) = P_{00}$ płata Béziera styczna wzdłuż $u$ to $\\partial\\mathbf{Q}/\\partial u = 3(P_{10} - P_{00})$, jak dla krzywej Béziera. Przesuń $P_{10}$ tak, by $\\partial\\mathbf{Q}/\\partial u(0, 0) = (6,\\ 0,\\ 0)$ (z dokładnością do 0.1). Narysowana strzałka to jej trzecia część.',
        hints: {
          'no-three': 'Ustawiłeś $P_{10} - P_{00} = (6,\\ 0,\\ 0)$, więc $\\partial\\mathbf{Q}/\\partial u = 3(P_{10} - P_{00}) = (18,\\ 0,\\ 0)$: krok od $P_{00}$ do $P_{10}$ to jedna trzecia stycznej.',
          tilted: 'Styczna nadal się wznosi (lub opada): $P_{10}$ musi być na tej samej wysokości $y$ i głębokości $z$ co $P_{00}$.',
          basis: 'W bazie B-spline płat nie zaczyna się w $P_{00}$, a jego styczna w narożniku to nie $3(P_{10} - P_{00})$: wybierz bazę Béziera.',
        },
      },
    },
    start: { basis: 'bezier', second: false, c1: false },
    check(st) {
      if (st.basis !== 'bezier') return verdict(false, 0, 'basis');
      const du = patchDerivative(BEZIER, st.net, 0, 0, 'u');
      const error = gap(du, TARGET);
      if (error <= 0.1) return verdict(true, 1);
      const mistake = gap(du, [18, 0, 0]) <= 0.3 ? 'no-three' : Math.abs(du[0] - 6) <= 0.3 ? 'tilted' : undefined;
      return verdict(false, bandScore(error, 0.1, 4), mistake);
    },
    answer: (st) => ({ basis: 'bezier', net: st.net.map((p, i) => (i === 4 ? [st.net[0][0] + 2, st.net[0][1], st.net[0][2]] : [...p])) }),
    mistakes: {
      'no-three': { net: D.net.map((p, i) => (i === 4 ? [D.net[0][0] + 6, D.net[0][1], D.net[0][2]] : [...p])) },
      tilted: {},
      basis: { basis: 'bspline' },
    },
  }),
]);
