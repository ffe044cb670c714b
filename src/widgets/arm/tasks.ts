import { ARM_STEP_COUNT, wrapDegrees } from '../../core';
import { defineTasks } from '../tasks';
import { schema } from './schema';


/** Each angle within this many degrees (mod 360). */
const ANGLE_TOLERANCE = 2;
/** The last step: the whole arm posed, A = T(S)·R(−β)·T(−b)·T(c)·R(α)·T(−a). */
const POSED = ARM_STEP_COUNT - 1;

/** How far `angle` is from `target` (degrees, mod 360), the short way round: in [0, 180]. */
export function offBy(angle: number, target: number): number {
  return Math.abs(wrapDegrees(angle - target));
}

const within = (angle: number, target: number) => offBy(angle, target) <= ANGLE_TOLERANCE;
const credit = (error: number) => (error <= ANGLE_TOLERANCE ? 1 : Math.max(0, 1 - error / 90));

export default defineTasks(schema, (task) => [
  task({
    id: 'upright',
    text: {
      en: {
        title: 'Upper arm right, forearm up',
        prompt:
          'Pose the arm so that the upper arm B points right, along $+x$, and the forearm A points straight up, each within 2°, wherever $S$ is. B is turned by $R(-\\beta)$, A by $R(-\\beta) \\cdot R(\\alpha)$: which $\\alpha$ and $\\beta$ does that take?',
        hints: {
          'alpha-absolute': '$\\alpha = 90°$, but $\\alpha$ is the elbow angle, measured from B: A points at $\\alpha - \\beta$. Turn B right first ($\\beta = 0$), then set $\\alpha$.',
          'upper-arm': 'The upper arm B does not point right: B is turned by $R(-\\beta)$, so it points along $+x$ when $\\beta = 0$.',
          down: 'The forearm points straight down: $\\alpha$ turns A counter-clockwise, so “up” from a level B is $\\alpha = +90°$.',
          forearm: 'B points right; now the forearm: A points at $\\alpha - \\beta$, so straight up takes $\\alpha - \\beta = 90°$.',
        },
      },
      pl: {
        title: 'Ramię w prawo, przedramię w górę',
        prompt:
          'Ustaw ramię tak, by ramię B wskazywało w prawo, wzdłuż $+x$, a przedramię A pionowo w górę, każde z dokładnością do 2°, gdziekolwiek jest $S$. B jest obracane przez $R(-\\beta)$, A przez $R(-\\beta) \\cdot R(\\alpha)$: jakie $\\alpha$ i $\\beta$ są do tego potrzebne?',
        hints: {
          'alpha-absolute': '$\\alpha = 90°$, ale $\\alpha$ to kąt łokcia, mierzony od B: A wskazuje kierunek $\\alpha - \\beta$. Najpierw obróć B w prawo ($\\beta = 0$), potem ustaw $\\alpha$.',
          'upper-arm': 'Ramię B nie wskazuje w prawo: B jest obracane przez $R(-\\beta)$, więc wskazuje wzdłuż $+x$, gdy $\\beta = 0$.',
          down: 'Przedramię wskazuje pionowo w dół: $\\alpha$ obraca A przeciwnie do ruchu wskazówek zegara, więc „w górę” od poziomego B to $\\alpha = +90°$.',
          forearm: 'B wskazuje w prawo; teraz przedramię: A wskazuje kierunek $\\alpha - \\beta$, więc pionowo w górę wymaga $\\alpha - \\beta = 90°$.',
        },
      },
    },
    start: { step: POSED, edit: false },
    check(st) {
      const offB = offBy(st.beta, 0);
      const offA = offBy(st.alpha - st.beta, 90);
      if (offB <= ANGLE_TOLERANCE && offA <= ANGLE_TOLERANCE) return { score: 1, solved: true };
      const score = 0.5 * credit(offB) + 0.5 * credit(offA);
      if (offB <= ANGLE_TOLERANCE) return { score, solved: false, mistake: within(st.alpha - st.beta, -90) ? 'down' : 'forearm' };
      return { score, solved: false, mistake: within(st.alpha, 90) ? 'alpha-absolute' : 'upper-arm' };
    },
    answer: () => ({ alpha: 90, beta: 0 }),
    mistakes: {
      'alpha-absolute': { alpha: 90, beta: 30 },
      'upper-arm': { alpha: 120, beta: 30 },
      down: { alpha: -90, beta: 0 },
      forearm: { alpha: 45, beta: 0 },
    },
  }),
  task({
    id: 'straight-45',
    text: {
      en: {
        title: 'Stretched out at 45°',
        prompt:
          'Stretch the arm out straight, rising at 45° above $+x$: B pointing at 45° and A continuing it in a straight line, each within 2°. Mind the sign: B is turned by $R(-\\beta)$.',
        hints: {
          'beta-sign': 'B points 45° below the horizontal: B is turned by $R(-\\beta)$, so a positive $\\beta$ turns it clockwise. Rising at 45° takes $\\beta = -45°$.',
          'upper-arm': 'The upper arm B does not rise at 45° yet: it points at $-\\beta$.',
          bent: 'B is right; the arm is still bent at the elbow: A continues B in a straight line when the elbow angle $\\alpha$ is 0.',
        },
      },
      pl: {
        title: 'Wyprostowane pod kątem 45°',
        prompt:
          'Wyprostuj ramię, wznoszące się pod kątem 45° nad $+x$: B wskazuje kierunek 45°, a A przedłuża je w linii prostej, każde z dokładnością do 2°. Uwaga na znak: B jest obracane przez $R(-\\beta)$.',
        hints: {
          'beta-sign': 'B wskazuje 45° poniżej poziomu: B jest obracane przez $R(-\\beta)$, więc dodatnie $\\beta$ obraca je zgodnie z ruchem wskazówek zegara. Wzniesienie o 45° wymaga $\\beta = -45°$.',
          'upper-arm': 'Ramię B nie wznosi się jeszcze pod kątem 45°: wskazuje kierunek $-\\beta$.',
          bent: 'B jest ustawione dobrze; ramię jest jeszcze zgięte w łokciu: A przedłuża B w linii prostej, gdy kąt łokcia $\\alpha$ wynosi 0.',
        },
      },
    },
    start: { step: POSED, edit: false },
    check(st) {
      const offB = offBy(-st.beta, 45);
      const offA = offBy(st.alpha, 0);
      if (offB <= ANGLE_TOLERANCE && offA <= ANGLE_TOLERANCE) return { score: 1, solved: true };
      const score = 0.5 * credit(offB) + 0.5 * credit(offA);
      if (offB <= ANGLE_TOLERANCE) return { score, solved: false, mistake: 'bent' };
      return { score, solved: false, mistake: within(st.beta, 45) ? 'beta-sign' : 'upper-arm' };
    },
    answer: () => ({ alpha: 0, beta: -45 }),
    mistakes: {
      'beta-sign': { alpha: 0, beta: 45 },
      'upper-arm': { alpha: 0, beta: 10 },
      bent: { alpha: 30, beta: -45 },
    },
  }),
]);
