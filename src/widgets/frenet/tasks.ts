import { bSpline, bandScore, binormalFlips, frenetFrame, type Spline } from '../../core';
import { CURVE_PRESETS } from '../../ui/curve-presets';
import type { StateOf } from '../schema';
import { verdict } from '../task-kit';
import { defineTasks } from '../tasks';
import { schema } from './schema';

type State = StateOf<typeof schema>;
const curveOf = (st: State): Spline => bSpline(st.points, { closed: st.closed });
/** The curve parameters t ∈ [0, 1] (the widget's: u = t · segments) where the Frenet frame flips. */
function flips(st: State): number[] {
  const spline = curveOf(st);
  return binormalFlips(spline).map((u) => u / spline.segmentCount);
}
/** The Frenet frame at t, or null where it is undefined (Q′ × Q″ = 0). */
function frameAt(st: State, t: number) {
  const spline = curveOf(st);
  const u = t * spline.segmentCount;
  return frenetFrame(spline.derivative(u, 1), spline.derivative(u, 2), spline.derivative(u, 3));
}
const copy = (points: readonly (readonly number[])[]) => points.map((p) => [...p]);
const S_CURVE = CURVE_PRESETS['s-curve'];
const STRAIGHT = CURVE_PRESETS.straight;

export default defineTasks(schema, (task) => [
  task({
    id: 'find-the-inflection',
    text: {
      en: {
        title: 'Find the inflection where the Frenet frame flips',
        prompt:
          'This S-curve turns left, then right. Move $\\mathbf{Q}(t)$ to the point where the Frenet frame flips — $\\hat{\\mathbf{N}}$ and $\\hat{\\mathbf{B}}$ turn over — (within 0.01 in $t$). What are $\\kappa$ and the osculating circle there?',
        hints: {
          near: 'Close: the flip is where $\\kappa = 0$ exactly — the osculating circle grows into a straight line and $\\hat{\\mathbf{N}}$ is undefined for an instant.',
          far: 'Here $\\kappa > 0$: the frame is well defined and $\\hat{\\mathbf{N}}$ points to the centre of the osculating circle. Follow $t$ to where the curve changes from turning left to turning right.',
          'no-inflection': 'This curve has no inflection: it bends one way all along, so the Frenet frame never flips. Load the S-curve again.',
        },
      },
      pl: {
        title: 'Znajdź punkt przegięcia, w którym przewraca się trójścian Freneta',
        prompt:
          'Ta krzywa w kształcie S skręca najpierw w lewo, potem w prawo. Przesuń $\\mathbf{Q}(t)$ do punktu, w którym trójścian Freneta się przewraca — $\\hat{\\mathbf{N}}$ i $\\hat{\\mathbf{B}}$ obracają się na drugą stronę — (z dokładnością do 0.01 w $t$). Ile wynoszą tam $\\kappa$ i okrąg ściśle styczny?',
        hints: {
          near: 'Blisko: przewrót następuje tam, gdzie dokładnie $\\kappa = 0$ — okrąg ściśle styczny rozrasta się w prostą, a $\\hat{\\mathbf{N}}$ przez chwilę nie jest określone.',
          far: 'Tu $\\kappa > 0$: trójścian jest dobrze określony, a $\\hat{\\mathbf{N}}$ wskazuje środek okręgu ściśle stycznego. Przesuwaj $t$ tam, gdzie krzywa przestaje skręcać w lewo, a zaczyna w prawo.',
          'no-inflection': 'Ta krzywa nie ma punktu przegięcia: wygina się cały czas w jedną stronę, więc trójścian Freneta nigdy się nie przewraca. Wczytaj ponownie krzywą S.',
        },
      },
    },
    start: { points: copy(S_CURVE.points), closed: false, t: 0.2 },
    check(st) {
      const at = flips(st);
      if (at.length === 0) return verdict(false, 0, 'no-inflection');
      const error = Math.min(...at.map((t) => Math.abs(t - st.t)));
      if (error <= 0.01) return verdict(true, 1);
      return verdict(false, bandScore(error, 0.01, 0.5), error <= 0.05 ? 'near' : 'far');
    },
    // The nearest flip; on a curve without one, the S-curve again and its flip.
    answer: (st) => {
      const at = flips(st);
      if (at.length) return { t: Number(at.reduce((a, b) => (Math.abs(b - st.t) < Math.abs(a - st.t) ? b : a)).toFixed(3)) };
      const back = { ...st, points: copy(S_CURVE.points), closed: false };
      return { points: back.points, closed: false, t: Number(flips(back)[0].toFixed(3)) };
    },
    mistakes: { near: { t: 0.53 }, far: {}, 'no-inflection': { points: copy(CURVE_PRESETS.helix.points) } },
  }),
  task({
    id: 'where-there-is-no-frame',
    text: {
      en: {
        title: 'Put Q(t) where the Frenet frame does not exist',
        prompt:
          'The Frenet frame needs $\\mathbf{Q}\' \\times \\mathbf{Q}\'\' \\ne \\mathbf{0}$. On this curve four control points lie evenly on a line. Move $\\mathbf{Q}(t)$ to a point where the frame is undefined, and say why only $\\hat{\\mathbf{T}}$ is left there.',
        hints: {
          framed: 'Here the curve bends ($\\kappa > 0$), so $\\hat{\\mathbf{N}}$ and $\\hat{\\mathbf{B}}$ exist. Look for the piece where the curve is straight: $\\mathbf{Q}\'\' = \\mathbf{0}$ there.',
        },
      },
      pl: {
        title: 'Umieść Q(t) tam, gdzie trójścian Freneta nie istnieje',
        prompt:
          'Trójścian Freneta wymaga $\\mathbf{Q}\' \\times \\mathbf{Q}\'\' \\ne \\mathbf{0}$. Na tej krzywej cztery punkty kontrolne leżą równo na prostej. Przesuń $\\mathbf{Q}(t)$ do punktu, w którym trójścian nie jest określony, i powiedz, dlaczego zostaje tam tylko $\\hat{\\mathbf{T}}$.',
        hints: {
          framed: 'Tu krzywa się wygina ($\\kappa > 0$), więc $\\hat{\\mathbf{N}}$ i $\\hat{\\mathbf{B}}$ istnieją. Szukaj kawałka, na którym krzywa jest prosta: tam $\\mathbf{Q}\'\' = \\mathbf{0}$.',
        },
      },
    },
    start: { points: copy(STRAIGHT.points), closed: false, t: 0.2 },
    check(st) {
      if (frameAt(st, st.t) === null) return verdict(true, 1);
      return verdict(false, 0, 'framed');
    },
    // The straight piece: segment 2 of the B-spline (P2 … P5 on a line), the middle of the curve.
    answer: () => ({ t: 0.5 }),
    mistakes: { framed: {} },
  }),
]);
