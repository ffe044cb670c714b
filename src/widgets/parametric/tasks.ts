import { bandScore, ellipseTrace, readPlaneCurve, type PlaneCurve } from '../../core';
import type { StateOf } from '../schema';
import { gap, verdict } from '../task-kit';
import { defineTasks } from '../tasks';
import { MAX_END, MAX_SPAN, schema } from './schema';

type State = StateOf<typeof schema>;
const curveOf = (st: State): PlaneCurve | null => readPlaneCurve(st, { maxEnd: MAX_END, maxSpan: MAX_SPAN }).curve ?? null;
/** The typed curve measured against the ellipse with semi-axes a (x) and b (y), by sampling. */
const trace = (c: PlaneCurve, a: number, b: number) => ellipseTrace(c.fx, c.fy, c.from, c.to, a, b);
const ON = 2e-3;

export default defineTasks(schema, (task) => [
  task({
    id: 'type-an-ellipse',
    text: {
      en: {
        title: 'Type the parametric form of an ellipse',
        prompt:
          'The unit circle is $x = \\cos(t)$, $y = \\sin(t)$. Type $x(t)$ and $y(t)$ (and the interval of $t$) of the ellipse $x^2 + \\left(\\frac{y}{1.5}\\right)^2 = 1$ — semi-axes 1 along $x$ and 1.5 along $y$ — traced exactly once.',
        hints: {
          swapped: 'Your curve is an ellipse, but stretched the wrong way: 1.5 along $x$ and 1 along $y$. The factor 1.5 belongs to $y(t)$.',
          'not-once': 'Your points lie on the ellipse, but $t$ does not go round it exactly once: for $\\cos(t)$, $\\sin(t)$ the interval must be one full turn, e.g. $0 \\le t \\le 2\\pi$.',
        },
      },
      pl: {
        title: 'Wpisz postać parametryczną elipsy',
        prompt:
          'Okrąg jednostkowy to $x = \\cos(t)$, $y = \\sin(t)$. Wpisz $x(t)$ i $y(t)$ (oraz przedział $t$) elipsy $x^2 + \\left(\\frac{y}{1.5}\\right)^2 = 1$ — półosie 1 wzdłuż $x$ i 1.5 wzdłuż $y$ — obieganej dokładnie raz.',
        hints: {
          swapped: 'Twoja krzywa jest elipsą, ale rozciągniętą w złą stronę: 1.5 wzdłuż $x$ i 1 wzdłuż $y$. Czynnik 1.5 należy do $y(t)$.',
          'not-once': 'Twoje punkty leżą na elipsie, ale $t$ nie obiega jej dokładnie raz: dla $\\cos(t)$, $\\sin(t)$ przedział musi być jednym pełnym obrotem, np. $0 \\le t \\le 2\\pi$.',
        },
      },
    },
    start: { x: 'cos(t)', y: 'sin(t)', from: '0', to: '2pi' },
    check(st) {
      const c = curveOf(st);
      if (!c) return verdict(false, 0);
      const { residual, turns } = trace(c, 1, 1.5);
      const once = Math.abs(Math.abs(turns) - 1) <= 0.01;
      if (residual <= ON && once) return verdict(true, 1);
      if (residual <= ON) return verdict(false, 0.5, 'not-once');
      const score = 0.5 * bandScore(residual, ON, 1);
      return verdict(false, score, trace(c, 1.5, 1).residual <= ON ? 'swapped' : undefined);
    },
    answer: () => ({ x: 'cos(t)', y: '1.5sin(t)', from: '0', to: '2pi' }),
    mistakes: { swapped: { x: '1.5cos(t)', y: 'sin(t)' }, 'not-once': { y: '1.5sin(t)', to: 'pi' } },
  }),
  task({
    id: 'clockwise-circle',
    text: {
      en: {
        title: 'Run round the circle the other way',
        prompt:
          '$x = \\cos(t)$, $y = \\sin(t)$ runs round the unit circle anticlockwise, from $(1, 0)$. Type a parametric form of the same circle that runs round it clockwise, exactly once, starting at $(1, 0)$.',
        hints: {
          anticlockwise: 'The curve is the unit circle, traced once, but still anticlockwise: as $t$ grows, $y$ must first go down. Change the sign of one coordinate.',
          twice: 'Clockwise, but more than once round: one turn is an interval of $2\\pi$.',
          'wrong-start': 'Clockwise and once round, but it does not start at $(1, 0)$: at the first $t$ of the interval, $x$ must be 1 and $y$ 0.',
        },
      },
      pl: {
        title: 'Obiegnij okrąg w drugą stronę',
        prompt:
          '$x = \\cos(t)$, $y = \\sin(t)$ obiega okrąg jednostkowy przeciwnie do ruchu wskazówek zegara, zaczynając w $(1, 0)$. Wpisz postać parametryczną tego samego okręgu, która obiega go zgodnie z ruchem wskazówek zegara, dokładnie raz, zaczynając w $(1, 0)$.',
        hints: {
          anticlockwise: 'Krzywa to okrąg jednostkowy obiegany raz, ale nadal przeciwnie do ruchu wskazówek: gdy $t$ rośnie, $y$ musi najpierw maleć. Zmień znak jednej współrzędnej.',
          twice: 'Zgodnie z ruchem wskazówek, ale więcej niż raz: jeden obrót to przedział długości $2\\pi$.',
          'wrong-start': 'Zgodnie z ruchem wskazówek i raz, ale nie od $(1, 0)$: dla pierwszego $t$ przedziału $x$ musi wynosić 1, a $y$ 0.',
        },
      },
    },
    start: { x: 'cos(t)', y: 'sin(t)', from: '0', to: '2pi' },
    check(st) {
      const c = curveOf(st);
      if (!c) return verdict(false, 0);
      const { residual, turns } = trace(c, 1, 1);
      if (residual > ON) return verdict(false, 0.2 * bandScore(residual, ON, 1));
      const startsRight = gap([c.fx(c.from), c.fy(c.from)], [1, 0]) <= 1e-3;
      const once = Math.abs(turns + 1) <= 0.01;
      if (once && startsRight) return verdict(true, 1);
      if (turns > 0) return verdict(false, 0.3, 'anticlockwise');
      if (!once) return verdict(false, 0.6, 'twice');
      return verdict(false, 0.8, 'wrong-start');
    },
    answer: () => ({ x: 'cos(t)', y: '-sin(t)', from: '0', to: '2pi' }),
    mistakes: { anticlockwise: {}, twice: { y: '-sin(t)', to: '4pi' }, 'wrong-start': { x: 'sin(t)', y: 'cos(t)' } },
  }),
]);
