import { bandScore, formatPins, parsePins, powerCubicInto, solvePins, type Pin } from '../../core';
import type { StateOf } from '../schema';
import { verdict } from '../task-kit';
import { defineTasks } from '../tasks';
import { LIMITS, schema } from './schema';

type State = StateOf<typeof schema>;
const coefficientsOf = (st: State) => [st.a, st.b, st.c, st.d];
/** The pins of the state and how many independent constraints they are (the rank of their system). */
function pinRank(st: State): { pins: Pin[]; rank: number } | null {
  const pins = parsePins(st.pins, LIMITS);
  if (!pins) return null;
  const r = solvePins(pins, coefficientsOf(st), LIMITS);
  return r.ok ? { pins, rank: r.factor?.rank ?? 0 } : null;
}
const r4 = (v: readonly number[]) => [Number(v[0].toFixed(4)), Number(v[1].toFixed(4))] as [number, number];
/** Q_x at a few t against the slide's second example 1 − t + 3t² − t³ (its largest difference). */
const TS = [0, 0.25, 0.5, 0.75, 1];
const qx = (st: State, t: number) => powerCubicInto([0, 0], coefficientsOf(st), t)[0];
const offBy = (st: State, f: (t: number) => number) => Math.max(...TS.map((t) => Math.abs(qx(st, t) - f(t))));
const SECOND = (t: number) => 1 - t + 3 * t * t - t ** 3;

export default defineTasks(schema, (task) => [
  task({
    id: 'pin-exactly-enough',
    text: {
      en: {
        title: 'Pin exactly enough constraints to determine the cubic',
        prompt:
          'How many constraints do we need to determine a cubic curve $\\mathbf{Q}(t) = \\mathbf{a}t^3 + \\mathbf{b}t^2 + \\mathbf{c}t + \\mathbf{d}$? Two points are pinned now. Add pins — points $\\mathbf{Q}(t_k)$ or tangents $\\mathbf{Q}\'(t_k)$ — until the cubic is determined: no unknown left free, and no pin that only repeats the others.',
        hints: {
          'too-few': 'Not yet determined: each pin is one row of the system for $\\mathbf{a}, \\mathbf{b}, \\mathbf{c}, \\mathbf{d}$, and four unknown vectors need four independent rows. Some coefficients are still free — the curve can still change without moving a pin.',
          redundant: 'One of your pins repeats what the others already say (e.g. the same point at the same $t$): its row depends on the others, so it adds no constraint. Pin something new instead — another $t$, or a tangent.',
        },
      },
      pl: {
        title: 'Przypnij dokładnie tyle więzów, ile wyznacza krzywą',
        prompt:
          'Ile więzów potrzeba, by wyznaczyć krzywą sześcienną $\\mathbf{Q}(t) = \\mathbf{a}t^3 + \\mathbf{b}t^2 + \\mathbf{c}t + \\mathbf{d}$? Teraz przypięte są dwa punkty. Dodawaj więzy — punkty $\\mathbf{Q}(t_k)$ lub styczne $\\mathbf{Q}\'(t_k)$ — aż krzywa będzie wyznaczona: żadna niewiadoma nie zostaje wolna i żaden więz nie powtarza pozostałych.',
        hints: {
          'too-few': 'Jeszcze nie jest wyznaczona: każdy więz to jeden wiersz układu dla $\\mathbf{a}, \\mathbf{b}, \\mathbf{c}, \\mathbf{d}$, a cztery niewiadome wektory wymagają czterech niezależnych wierszy. Część współczynników jest nadal wolna — krzywa może się zmieniać bez ruszania więzów.',
          redundant: 'Jeden z więzów powtarza to, co mówią inne (np. ten sam punkt dla tego samego $t$): jego wiersz zależy od pozostałych, więc nie dodaje więzu. Przypnij coś nowego — inne $t$ albo styczną.',
        },
      },
    },
    start: { pins: 'p,0,1,0;p,1,0,1' },
    check(st) {
      const r = pinRank(st);
      if (!r) return verdict(false, 0);
      if (r.rank === 4) return verdict(true, 1);
      return verdict(false, (0.9 * r.rank) / 4, r.rank < r.pins.length ? 'redundant' : 'too-few');
    },
    // Pin the tangents at both ends where the curve has them now: the curve stays as it is, now determined.
    answer(st) {
      const pins: Pin[] = [
        { kind: 'point', t: 0, value: r4(powerCubicInto([0, 0], coefficientsOf(st), 0)) },
        { kind: 'point', t: 1, value: r4(powerCubicInto([0, 0], coefficientsOf(st), 1)) },
        { kind: 'tangent', t: 0, value: r4(powerCubicInto([0, 0], coefficientsOf(st), 0, true)) },
        { kind: 'tangent', t: 1, value: r4(powerCubicInto([0, 0], coefficientsOf(st), 1, true)) },
      ];
      const r = solvePins(pins, coefficientsOf(st), LIMITS);
      const [a, b, c, d] = r.ok ? r.coefficients.map((v) => v.map((x) => Number(x.toFixed(4)))) : coefficientsOf(st);
      return { pins: formatPins(pins), a, b, c, d };
    },
    mistakes: { 'too-few': { pins: 'p,0,1,0;p,1,0,1;v,0,-1,2' }, redundant: { pins: 'p,0,1,0;p,1,0,1;p,0,1,0;v,0,-1,2' } },
  }),
  task({
    id: 'second-example',
    text: {
      en: {
        title: 'Controlling the shape: the slide’s second cubic',
        prompt:
          'Now $Q_x(t) = 1 - t + t^2 - t^3$, the slide’s first example (nothing is pinned). Type the coefficients that make it the second example, $Q_x(t) = 1 - t + 3t^2 - t^3$, and watch how the shape changes. ($Q_y$ may be anything.)',
        hints: {
          'wrong-power': 'You changed the coefficient of $t^3$: in $\\mathbf{a}t^3 + \\mathbf{b}t^2 + \\mathbf{c}t + \\mathbf{d}$ the $t^2$ term is $\\mathbf{b}$. Only $b_x$ changes, from 1 to 3.',
          sign: 'The $t^2$ coefficient has the wrong sign: the second example has $+3t^2$.',
        },
      },
      pl: {
        title: 'Sterowanie kształtem: druga krzywa ze slajdu',
        prompt:
          'Teraz $Q_x(t) = 1 - t + t^2 - t^3$, pierwszy przykład ze slajdu (nic nie jest przypięte). Wpisz współczynniki, które dadzą drugi przykład, $Q_x(t) = 1 - t + 3t^2 - t^3$, i zobacz, jak zmienia się kształt. ($Q_y$ może być dowolne.)',
        hints: {
          'wrong-power': 'Zmieniłeś współczynnik przy $t^3$: w $\\mathbf{a}t^3 + \\mathbf{b}t^2 + \\mathbf{c}t + \\mathbf{d}$ wyraz z $t^2$ to $\\mathbf{b}$. Zmienia się tylko $b_x$, z 1 na 3.',
          sign: 'Współczynnik przy $t^2$ ma zły znak: drugi przykład ma $+3t^2$.',
        },
      },
    },
    start: { pins: '', a: [-1, 2], b: [1, -3], c: [-1, 2], d: [1, 0] },
    check(st) {
      const error = offBy(st, SECOND);
      if (error <= 1e-3) return verdict(true, 1);
      const mistake = offBy(st, (t) => 1 - t + t * t + 3 * t ** 3) <= 1e-3 ? 'wrong-power' : offBy(st, (t) => 1 - t - 3 * t * t - t ** 3) <= 1e-3 ? 'sign' : undefined;
      return verdict(false, bandScore(error, 1e-3, 2), mistake);
    },
    answer: (st) => ({ pins: '', a: [-1, st.a[1]], b: [3, st.b[1]], c: [-1, st.c[1]], d: [1, st.d[1]] }),
    mistakes: { 'wrong-power': { a: [3, 2] }, sign: { b: [-3, -3] } },
  }),
]);
