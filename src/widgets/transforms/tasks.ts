import { applyToPointInto, bandScore, centreTranslationInto, identity, placeInto, replaced, type TransformOrder } from '../../core';
import { gap, round, verdict } from '../task-kit';
import { defineTasks } from '../tasks';
import { START, schema } from './schema';
import type { StateOf } from '../schema';

type State = StateOf<typeof schema>;
const M = identity(4);
/** Where object i's model point p lands: M_i·p with M_i = T·R·S or R·T·S. */
const placed = (st: State, i: number, p: readonly number[]) => applyToPointInto([0, 0, 0], placeInto(M, st.order as TransformOrder, st.t[i], st.r[i], st.s[i]), p);
const CENTRE = [0, 0, 0];
/** The unit cylinder's top face centre, in its model coordinates. */
const TOP = [0, 0.5, 0];
/** Where T·R·S puts the box of the three objects: its translation. */
const BOX_AT = START.t[0];

export default defineTasks(schema, (task) => [
  task({
    id: 'rts-box-back',
    text: {
      en: {
        title: 'Put the box back in place under R·T·S',
        prompt:
          'The order is now $R\\,T\\,S$: the rotation acts after the translation, so the box (object 0, rotated $30°$ about $z$) has left its place. Keep $R\\,T\\,S$ and change the box’s translation $t$ so that its centre is back at $(-2.6,\\ 0.9,\\ 0)$, where $T\\,R\\,S$ put it.',
        hints: {
          order: 'You switched back to $T\\,R\\,S$. Keep $R\\,T\\,S$: the task is to find the $t$ that $R$ turns into place.',
          rotated: 'The translation is $(-2.6,\\ 0.9,\\ 0)$, but under $R\\,T\\,S$ the centre is $R\\,t$: the rotation turns the translation too. You need $t = R^{-1}(-2.6,\\ 0.9,\\ 0)$ — or drag the box’s centre point onto its old place.',
        },
      },
      pl: {
        title: 'Odstaw prostopadłościan na miejsce przy R·T·S',
        prompt:
          'Kolejność to teraz $R\\,T\\,S$: obrót działa po przesunięciu, więc prostopadłościan (obiekt 0, obrócony o $30°$ wokół $z$) opuścił swoje miejsce. Zostaw $R\\,T\\,S$ i zmień przesunięcie $t$ prostopadłościanu tak, by jego środek wrócił do $(-2.6,\\ 0.9,\\ 0)$, gdzie umieściło go $T\\,R\\,S$.',
        hints: {
          order: 'Wróciłeś do $T\\,R\\,S$. Zostaw $R\\,T\\,S$: zadanie polega na znalezieniu $t$, które $R$ obróci na miejsce.',
          rotated: 'Przesunięcie to $(-2.6,\\ 0.9,\\ 0)$, ale przy $R\\,T\\,S$ środek jest w $R\\,t$: obrót obraca także przesunięcie. Potrzebne jest $t = R^{-1}(-2.6,\\ 0.9,\\ 0)$ — albo przeciągnij środek prostopadłościanu na dawne miejsce.',
        },
      },
    },
    start: { ...START, kinds: [...START.kinds], order: 'RTS', sel: 0 },
    check(st) {
      if (st.kinds[0] !== 'box') return verdict(false, 0);
      const error = gap(placed(st, 0, CENTRE), BOX_AT);
      const score = bandScore(error, 0.05, 4);
      if (st.order !== 'RTS') return verdict(false, score * 0.5, 'order');
      if (error <= 0.05) return verdict(true, 1);
      return verdict(false, score, gap(st.t[0], BOX_AT) <= 0.05 ? 'rotated' : undefined);
    },
    answer: (st) => ({ order: 'RTS', t: replaced(st.t, 0, centreTranslationInto([0, 0, 0], 'RTS', st.r[0], BOX_AT).map((x) => round(x))) }),
    mistakes: { order: { order: 'TRS' }, rotated: {} },
  }),
  task({
    id: 'sphere-on-cylinder',
    text: {
      en: {
        title: 'Put the sphere on top of the tilted cylinder',
        prompt:
          'The cylinder (object 1) is a unit cylinder scaled by $S = (0.7,\\ 2,\\ 0.7)$, rotated by $-20°$ about $z$ and translated to $(0,\\ 1,\\ 0)$. Move the sphere (object 2) so that its centre sits on the centre of the cylinder’s top face, $M_1\\,(0,\\ \\tfrac12,\\ 0)$.',
        hints: {
          upright: 'The sphere is straight above the cylinder’s centre, but the cylinder is tilted: its top face centre is $t + R\\,S\\,(0,\\ \\tfrac12,\\ 0)$, turned $20°$ away from the vertical.',
          unscaled: 'You forgot the scale: the unit cylinder is 1 high, this one is $s_y = 2$ high, so its top is $R\\,S\\,(0,\\ \\tfrac12,\\ 0) = R\\,(0,\\ 1,\\ 0)$ from the centre, not $R\\,(0,\\ \\tfrac12,\\ 0)$.',
        },
      },
      pl: {
        title: 'Połóż kulę na przechylonym walcu',
        prompt:
          'Walec (obiekt 1) to walec jednostkowy przeskalowany przez $S = (0.7,\\ 2,\\ 0.7)$, obrócony o $-20°$ wokół $z$ i przesunięty do $(0,\\ 1,\\ 0)$. Przesuń kulę (obiekt 2) tak, by jej środek znalazł się w środku górnej podstawy walca, $M_1\\,(0,\\ \\tfrac12,\\ 0)$.',
        hints: {
          upright: 'Kula jest dokładnie nad środkiem walca, ale walec jest przechylony: środek jego górnej podstawy to $t + R\\,S\\,(0,\\ \\tfrac12,\\ 0)$, odchylony o $20°$ od pionu.',
          unscaled: 'Pominąłeś skalowanie: walec jednostkowy ma wysokość 1, ten ma $s_y = 2$, więc jego górna podstawa jest $R\\,S\\,(0,\\ \\tfrac12,\\ 0) = R\\,(0,\\ 1,\\ 0)$ od środka, a nie $R\\,(0,\\ \\tfrac12,\\ 0)$.',
        },
      },
    },
    start: { ...START, kinds: [...START.kinds], order: 'TRS', sel: 2 },
    check(st) {
      if (st.kinds[1] !== 'cylinder' || st.kinds[2] !== 'sphere') return verdict(false, 0);
      const at = placed(st, 2, CENTRE);
      const error = gap(at, placed(st, 1, TOP));
      if (error <= 0.05) return verdict(true, 1);
      const upright = gap(at, [st.t[1][0], st.t[1][1] + st.s[1][1] / 2, st.t[1][2]]) <= 0.05;
      const unscaled = gap(at, applyToPointInto([0, 0, 0], placeInto(M, st.order as TransformOrder, st.t[1], st.r[1], [1, 1, 1]), TOP)) <= 0.05;
      return verdict(false, bandScore(error, 0.05, 3), upright ? 'upright' : unscaled ? 'unscaled' : undefined);
    },
    answer: (st) => ({ t: replaced(st.t, 2, centreTranslationInto([0, 0, 0], st.order as TransformOrder, st.r[2], placed(st, 1, TOP)).map((x) => round(x))) }),
    mistakes: {
      upright: { t: [START.t[0], START.t[1], [0, 2, 0]] },
      unscaled: { t: [START.t[0], START.t[1], [round(0.5 * Math.sin((20 * Math.PI) / 180)), round(1 + 0.5 * Math.cos((20 * Math.PI) / 180)), 0]] },
    },
  }),
]);
