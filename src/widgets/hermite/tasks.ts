import { hermiteSpline, wrapDegrees, type ReadonlyVec } from '../../core';
import { defineTasks } from '../tasks';
import { schema } from './schema';


/** level-then-up: each tangent's direction within this many degrees. */
const ANGLE_TOLERANCE = 2;
/** straight-line: each tangent within this distance of p1 − p0 (and the curve's midpoint off the chord by less). */
const VECTOR_TOLERANCE = 0.1;

/** The direction of v in degrees, (−180, 180]; null for a zero vector (no direction). */
export function directionDegrees(v: ReadonlyVec): number | null {
  return Math.hypot(v[0], v[1]) < 1e-9 ? null : (Math.atan2(v[1], v[0]) * 180) / Math.PI;
}

/** How far the direction of v is from `target` degrees, the short way round; 180 when v has no direction. */
export function angleOff(v: ReadonlyVec, target: number): number {
  const d = directionDegrees(v);
  return d === null ? 180 : Math.abs(wrapDegrees(d - target));
}

/** Partial credit of one condition: 1 inside its band, falling to 0 at `zero`. */
const credit = (error: number, band: number, zero: number) => (error <= band ? 1 : Math.max(0, 1 - error / zero));

export default defineTasks(schema, (task) => [
  task({
    id: 'level-then-up',
    text: {
      en: {
        title: 'Leave to the right, arrive going up',
        prompt:
          'Make the curve leave $\\mathbf{p}_0$ moving to the right and arrive at $\\mathbf{p}_1$ moving straight up: $\\mathbf{v}_0$ along $+x$ and $\\mathbf{v}_1$ along $+y$, each within 2°. Only the directions count, not the lengths.',
        hints: {
          'v0-zero': '$\\mathbf{v}_0 = 0$: the curve leaves $\\mathbf{p}_0$ at rest, with no direction. Pull the tip of $\\tfrac13\\mathbf{v}_0$ out to the right.',
          'v1-zero': '$\\mathbf{v}_1 = 0$: the curve arrives at $\\mathbf{p}_1$ at rest, with no direction. Pull the tip of $\\tfrac13\\mathbf{v}_1$ out upwards.',
          swapped: 'The two directions are swapped: $\\mathbf{v}_0$ is the velocity at the start ($t = 0$), $\\mathbf{v}_1$ the one at the end ($t = 1$).',
          reversed: 'A tangent points the opposite way: $\\mathbf{v}_1$ is the velocity at which the curve arrives, so for “moving up” its arrow points up from $\\mathbf{p}_1$, away from the curve.',
          'v0-direction': '$\\mathbf{v}_0$ does not point along $+x$ yet: its tip must be level with $\\mathbf{p}_0$, to the right.',
          'v1-direction': '$\\mathbf{v}_1$ does not point along $+y$ yet: its tip must be straight above $\\mathbf{p}_1$.',
        },
      },
      pl: {
        title: 'Wyjdź w prawo, dojdź w górę',
        prompt:
          'Spraw, by krzywa opuszczała $\\mathbf{p}_0$, poruszając się w prawo, i dochodziła do $\\mathbf{p}_1$, poruszając się pionowo w górę: $\\mathbf{v}_0$ wzdłuż $+x$, a $\\mathbf{v}_1$ wzdłuż $+y$, każdy z dokładnością do 2°. Liczą się tylko kierunki, nie długości.',
        hints: {
          'v0-zero': '$\\mathbf{v}_0 = 0$: krzywa opuszcza $\\mathbf{p}_0$ w spoczynku, bez kierunku. Wyciągnij koniec $\\tfrac13\\mathbf{v}_0$ w prawo.',
          'v1-zero': '$\\mathbf{v}_1 = 0$: krzywa dochodzi do $\\mathbf{p}_1$ w spoczynku, bez kierunku. Wyciągnij koniec $\\tfrac13\\mathbf{v}_1$ w górę.',
          swapped: 'Kierunki są zamienione: $\\mathbf{v}_0$ to prędkość na początku ($t = 0$), $\\mathbf{v}_1$ — na końcu ($t = 1$).',
          reversed: 'Jedna ze stycznych ma przeciwny zwrot: $\\mathbf{v}_1$ to prędkość, z jaką krzywa dochodzi do końca, więc dla „ruchu w górę” jej strzałka wskazuje z $\\mathbf{p}_1$ w górę, od krzywej.',
          'v0-direction': '$\\mathbf{v}_0$ nie wskazuje jeszcze wzdłuż $+x$: jego koniec musi leżeć na wysokości $\\mathbf{p}_0$, po prawej.',
          'v1-direction': '$\\mathbf{v}_1$ nie wskazuje jeszcze wzdłuż $+y$: jego koniec musi leżeć dokładnie nad $\\mathbf{p}_1$.',
        },
      },
    },
    check(st) {
      const off0 = angleOff(st.v0, 0);
      const off1 = angleOff(st.v1, 90);
      if (off0 <= ANGLE_TOLERANCE && off1 <= ANGLE_TOLERANCE) return { score: 1, solved: true };
      const score = 0.5 * credit(off0, ANGLE_TOLERANCE, 90) + 0.5 * credit(off1, ANGLE_TOLERANCE, 90);
      const verdict = (mistake: 'v0-zero' | 'v1-zero' | 'swapped' | 'reversed' | 'v0-direction' | 'v1-direction') => ({ score, solved: false, mistake });
      if (directionDegrees(st.v0) === null) return verdict('v0-zero');
      if (directionDegrees(st.v1) === null) return verdict('v1-zero');
      if (angleOff(st.v0, 90) <= ANGLE_TOLERANCE && angleOff(st.v1, 0) <= ANGLE_TOLERANCE) return verdict('swapped');
      if (angleOff(st.v0, 180) <= ANGLE_TOLERANCE || angleOff(st.v1, -90) <= ANGLE_TOLERANCE) return verdict('reversed');
      return verdict(off0 > ANGLE_TOLERANCE ? 'v0-direction' : 'v1-direction');
    },
    // The lengths kept (a zero tangent gets the distance |p1 − p0|): only the directions change.
    answer: (st) => {
      const len = (v: ReadonlyVec) => Math.hypot(v[0], v[1]) || Math.hypot(st.p1[0] - st.p0[0], st.p1[1] - st.p0[1]) || 3;
      return { v0: [len(st.v0), 0], v1: [0, len(st.v1)] };
    },
    mistakes: {
      'v0-zero': { v0: [0, 0], v1: [0, 6] },
      'v1-zero': { v0: [6, 0], v1: [0, 0] },
      swapped: { v0: [0, 6], v1: [6, 0] },
      reversed: { v0: [6, 0], v1: [0, -6] },
      'v0-direction': { v0: [6, 1.5], v1: [0, 6] },
      'v1-direction': { v0: [6, 0], v1: [1.5, 6] },
    },
  }),
  task({
    id: 'straight-line',
    text: {
      en: {
        title: 'A straight line at constant speed',
        prompt:
          'Choose $\\mathbf{v}_0$ and $\\mathbf{v}_1$ so that $\\mathbf{Q}(t)$ runs along the straight segment from $\\mathbf{p}_0$ to $\\mathbf{p}_1$ at constant speed, $\\mathbf{Q}(t) = \\mathbf{p}_0 + t(\\mathbf{p}_1 - \\mathbf{p}_0)$ (each tangent within 0.1).',
        hints: {
          bent: 'A tangent does not point along $\\mathbf{p}_1 - \\mathbf{p}_0$, so the curve bends away from the chord. Both must point from $\\mathbf{p}_0$ towards $\\mathbf{p}_1$.',
          speed: 'The curve is straight, but its speed is not constant: the velocity of $\\mathbf{p}_0 + t(\\mathbf{p}_1 - \\mathbf{p}_0)$ is $\\mathbf{p}_1 - \\mathbf{p}_0$ at every $t$, so both tangents must have exactly that length.',
        },
      },
      pl: {
        title: 'Prosta ze stałą szybkością',
        prompt:
          'Dobierz $\\mathbf{v}_0$ i $\\mathbf{v}_1$ tak, by $\\mathbf{Q}(t)$ biegło po odcinku prostej od $\\mathbf{p}_0$ do $\\mathbf{p}_1$ ze stałą szybkością, $\\mathbf{Q}(t) = \\mathbf{p}_0 + t(\\mathbf{p}_1 - \\mathbf{p}_0)$ (każda styczna z dokładnością do 0,1).',
        hints: {
          bent: 'Jedna ze stycznych nie wskazuje wzdłuż $\\mathbf{p}_1 - \\mathbf{p}_0$, więc krzywa odgina się od cięciwy. Obie muszą wskazywać od $\\mathbf{p}_0$ ku $\\mathbf{p}_1$.',
          speed: 'Krzywa jest prosta, ale jej szybkość nie jest stała: prędkość $\\mathbf{p}_0 + t(\\mathbf{p}_1 - \\mathbf{p}_0)$ wynosi $\\mathbf{p}_1 - \\mathbf{p}_0$ dla każdego $t$, więc obie styczne muszą mieć dokładnie tę długość.',
        },
      },
    },
    check(st) {
      const chord = [st.p1[0] - st.p0[0], st.p1[1] - st.p0[1]];
      const miss = (v: ReadonlyVec) => Math.hypot(v[0] - chord[0], v[1] - chord[1]);
      const m0 = miss(st.v0);
      const m1 = miss(st.v1);
      if (m0 <= VECTOR_TOLERANCE && m1 <= VECTOR_TOLERANCE) return { score: 1, solved: true };
      const size = Math.max(1, Math.hypot(chord[0], chord[1]));
      const score = 0.5 * credit(m0, VECTOR_TOLERANCE, 2 * size) + 0.5 * credit(m1, VECTOR_TOLERANCE, 2 * size);
      // Straight: the curve's farthest sample from the chord's line within the tolerance (the core's Hermite curve).
      const spline = hermiteSpline([st.p0, st.p1], [st.v0, st.v1]);
      const q = [0, 0];
      let off = 0;
      for (let i = 1; i < 16; i++) {
        spline.point(i / 16, q);
        off = Math.max(off, Math.abs((q[0] - st.p0[0]) * chord[1] - (q[1] - st.p0[1]) * chord[0]) / size);
      }
      return { score, solved: false, mistake: off <= VECTOR_TOLERANCE / 4 ? 'speed' : 'bent' };
    },
    answer: (st) => ({ v0: [st.p1[0] - st.p0[0], st.p1[1] - st.p0[1]], v1: [st.p1[0] - st.p0[0], st.p1[1] - st.p0[1]] }),
    mistakes: {
      bent: {},
      speed: { v0: [14, 5], v1: [3.5, 1.25] },
    },
  }),
]);
