import { bezierPoint, type ReadonlyVec } from '../../core';
import { defineTasks } from '../tasks';
import { schema } from './schema';


/** Points within this distance (widget units) of where they belong count as there. */
const TOLERANCE = 0.1;
/** as-hermite: the Hermite tangents the prompt gives. */
export const V0: ReadonlyVec = [6, 0];
export const V1: ReadonlyVec = [0, 6];
/** through-point: the point Q(½) must reach, and the ends that must stay where they are. */
export const TARGET: ReadonlyVec = [0, 0];
const ENDS: readonly ReadonlyVec[] = [
  [-4.5, -2],
  [4.5, -1.6],
];

const dist = (p: ReadonlyVec, x: number, y: number) => Math.hypot(p[0] - x, p[1] - y);
const credit = (error: number, zero: number) => (error <= TOLERANCE ? 1 : Math.max(0, 1 - error / zero));

/** as-hermite: how far P1 is from P0 + v0/3 and P2 from P3 − v1/3 (a cubic's four points). */
export function hermiteMisses(points: readonly ReadonlyVec[]): [number, number] {
  const [p0, p1, p2, p3] = points;
  return [dist(p1, p0[0] + V0[0] / 3, p0[1] + V0[1] / 3), dist(p2, p3[0] - V1[0] / 3, p3[1] - V1[1] / 3)];
}

export default defineTasks(schema, (task) => [
  task({
    id: 'as-hermite',
    text: {
      en: {
        title: 'The Bezier form of a Hermite curve',
        prompt:
          'Place $P_1$ and $P_2$ so that this cubic Bezier curve is the Hermite curve from $P_0$ to $P_3$ with $\\mathbf{v}_0 = (6, 0)$ and $\\mathbf{v}_1 = (0, 6)$, each within 0.1. Where does the 3 come from? Differentiating the Bernstein form gives $\\mathbf{Q}\'(0) = 3(P_1 - P_0)$ and $\\mathbf{Q}\'(1) = 3(P_3 - P_2)$: the degree, 3, is the slide’s $\\alpha$. So $P_1 = P_0 + \\tfrac13\\mathbf{v}_0$ and $P_2 = P_3 - \\tfrac13\\mathbf{v}_1$.',
        hints: {
          'not-cubic': 'The curve must stay a cubic: four control points $P_0 \\dots P_3$ (only the cubic is also a Hermite curve).',
          'no-third': 'The third is missing: $\\mathbf{Q}\'(0) = 3(P_1 - P_0)$, so $P_1$ lies at $\\tfrac13\\mathbf{v}_0$ from $P_0$, not at $\\mathbf{v}_0$ (and $P_2$ at $\\tfrac13\\mathbf{v}_1$ before $P_3$).',
          'wrong-side': 'A point is on the wrong side: $\\mathbf{Q}\'(1) = 3(P_3 - P_2)$, so $P_2 = P_3 - \\tfrac13\\mathbf{v}_1$ lies before $P_3$, against $\\mathbf{v}_1$ (and $P_1$ after $P_0$, along $\\mathbf{v}_0$).',
          'p1-off': '$P_1$ is not yet at $P_0 + \\tfrac13\\mathbf{v}_0$, that is 2 units to the right of $P_0$.',
          'p2-off': '$P_2$ is not yet at $P_3 - \\tfrac13\\mathbf{v}_1$, that is 2 units below $P_3$.',
        },
      },
      pl: {
        title: 'Postać Béziera krzywej Hermite’a',
        prompt:
          'Umieść $P_1$ i $P_2$ tak, by ta sześcienna krzywa Béziera była krzywą Hermite’a od $P_0$ do $P_3$ z $\\mathbf{v}_0 = (6, 0)$ i $\\mathbf{v}_1 = (0, 6)$, każdy punkt z dokładnością do 0,1. Skąd bierze się 3? Pochodna postaci Bernsteina daje $\\mathbf{Q}\'(0) = 3(P_1 - P_0)$ i $\\mathbf{Q}\'(1) = 3(P_3 - P_2)$: stopień, 3, to $\\alpha$ ze slajdu. Zatem $P_1 = P_0 + \\tfrac13\\mathbf{v}_0$ i $P_2 = P_3 - \\tfrac13\\mathbf{v}_1$.',
        hints: {
          'not-cubic': 'Krzywa musi pozostać sześcienna: cztery punkty kontrolne $P_0 \\dots P_3$ (tylko krzywa sześcienna jest też krzywą Hermite’a).',
          'no-third': 'Brakuje trzeciej części: $\\mathbf{Q}\'(0) = 3(P_1 - P_0)$, więc $P_1$ leży o $\\tfrac13\\mathbf{v}_0$ od $P_0$, a nie o $\\mathbf{v}_0$ (a $P_2$ o $\\tfrac13\\mathbf{v}_1$ przed $P_3$).',
          'wrong-side': 'Punkt leży po złej stronie: $\\mathbf{Q}\'(1) = 3(P_3 - P_2)$, więc $P_2 = P_3 - \\tfrac13\\mathbf{v}_1$ leży przed $P_3$, przeciwnie do $\\mathbf{v}_1$ (a $P_1$ za $P_0$, zgodnie z $\\mathbf{v}_0$).',
          'p1-off': '$P_1$ nie leży jeszcze w $P_0 + \\tfrac13\\mathbf{v}_0$, czyli 2 jednostki na prawo od $P_0$.',
          'p2-off': '$P_2$ nie leży jeszcze w $P_3 - \\tfrac13\\mathbf{v}_1$, czyli 2 jednostki pod $P_3$.',
        },
      },
    },
    start: {
      points: [
        [-4, -1],
        [-1.5, 2.5],
        [1.5, 2.5],
        [4, 1],
      ],
      hermite: true,
    },
    check(st) {
      if (st.points.length !== 4) return { score: 0, solved: false, mistake: 'not-cubic' };
      const [e1, e2] = hermiteMisses(st.points);
      if (e1 <= TOLERANCE && e2 <= TOLERANCE) return { score: 1, solved: true };
      const score = 0.5 * credit(e1, 6) + 0.5 * credit(e2, 6);
      const [p0, p1, p2, p3] = st.points;
      const near = (p: ReadonlyVec, x: number, y: number) => dist(p, x, y) <= TOLERANCE;
      if (near(p1, p0[0] + V0[0], p0[1] + V0[1]) || near(p2, p3[0] - V1[0], p3[1] - V1[1])) return { score, solved: false, mistake: 'no-third' };
      if (near(p1, p0[0] - V0[0] / 3, p0[1] - V0[1] / 3) || near(p2, p3[0] + V1[0] / 3, p3[1] + V1[1] / 3)) return { score, solved: false, mistake: 'wrong-side' };
      return { score, solved: false, mistake: e1 > TOLERANCE ? 'p1-off' : 'p2-off' };
    },
    answer(st) {
      const p0 = st.points[0];
      const p3 = st.points[st.points.length - 1];
      return {
        points: [
          [p0[0], p0[1]],
          [p0[0] + V0[0] / 3, p0[1] + V0[1] / 3],
          [p3[0] - V1[0] / 3, p3[1] - V1[1] / 3],
          [p3[0], p3[1]],
        ],
      };
    },
    mistakes: {
      'not-cubic': { points: [[-4, -1], [-1.5, 2.5], [0, 3], [1.5, 2.5], [4, 1]] },
      'no-third': { points: [[-4, -1], [2, -1], [4, -1], [4, 1]] },
      'wrong-side': { points: [[-4, -1], [-2, -1], [4, 3], [4, 1]] },
      'p1-off': { points: [[-4, -1], [-1.5, 2.5], [4, -1], [4, 1]] },
      'p2-off': { points: [[-4, -1], [-2, -1], [1.5, 2.5], [4, 1]] },
    },
  }),
  task({
    id: 'through-point',
    text: {
      en: {
        title: 'Through the origin at t = ½',
        prompt:
          'Keep $P_0$ and the last point where they are and move the inner control points so that the curve passes through the origin at $t = \\tfrac12$: $\\mathbf{Q}(\\tfrac12) = (0, 0)$, within 0.1. For the cubic, $\\mathbf{Q}(\\tfrac12) = \\tfrac18(P_0 + 3P_1 + 3P_2 + P_3)$.',
        hints: {
          'ends-moved': 'An end point moved: $P_0$ must stay at $(-4.5, -2)$ and the last point at $(4.5, -1.6)$. Move the inner points only.',
          'wrong-t': '$\\mathbf{Q}(t)$ is at the origin, but for $t \\ne \\tfrac12$: the task asks for the point of the curve at $t = \\tfrac12$.',
          off: '$\\mathbf{Q}(\\tfrac12)$ is not at the origin yet. Moving $P_1$ and $P_2$ together by $\\mathbf{d}$ moves $\\mathbf{Q}(\\tfrac12)$ by $\\tfrac34\\mathbf{d}$.',
        },
      },
      pl: {
        title: 'Przez początek układu w t = ½',
        prompt:
          'Zostaw $P_0$ i ostatni punkt na miejscu i przesuń wewnętrzne punkty kontrolne tak, by krzywa przechodziła przez początek układu w $t = \\tfrac12$: $\\mathbf{Q}(\\tfrac12) = (0, 0)$, z dokładnością do 0,1. Dla krzywej sześciennej $\\mathbf{Q}(\\tfrac12) = \\tfrac18(P_0 + 3P_1 + 3P_2 + P_3)$.',
        hints: {
          'ends-moved': 'Punkt końcowy się przesunął: $P_0$ ma zostać w $(-4{,}5; -2)$, a ostatni punkt w $(4{,}5; -1{,}6)$. Przesuwaj tylko punkty wewnętrzne.',
          'wrong-t': '$\\mathbf{Q}(t)$ jest w początku układu, ale dla $t \\ne \\tfrac12$: zadanie dotyczy punktu krzywej dla $t = \\tfrac12$.',
          off: '$\\mathbf{Q}(\\tfrac12)$ nie jest jeszcze w początku układu. Przesunięcie $P_1$ i $P_2$ razem o $\\mathbf{d}$ przesuwa $\\mathbf{Q}(\\tfrac12)$ o $\\tfrac34\\mathbf{d}$.',
        },
      },
    },
    start: { t: 0.5 },
    check(st) {
      const pts = st.points;
      const q = bezierPoint(pts, 0.5);
      const miss = dist(q, TARGET[0], TARGET[1]);
      const endsMoved = dist(pts[0], ENDS[0][0], ENDS[0][1]) > TOLERANCE || dist(pts[pts.length - 1], ENDS[1][0], ENDS[1][1]) > TOLERANCE;
      const score = credit(miss, 4) * (endsMoved ? 0.5 : 1);
      if (miss <= TOLERANCE && !endsMoved) return { score: 1, solved: true };
      if (endsMoved) return { score, solved: false, mistake: 'ends-moved' };
      const atT = bezierPoint(pts, st.t);
      if (dist(atT, TARGET[0], TARGET[1]) <= TOLERANCE) return { score, solved: false, mistake: 'wrong-t' };
      return { score, solved: false, mistake: 'off' };
    },
    // The ends put back; every inner point moved by the same d: Q(½) moves by (1 − 2^(1−n))·d.
    answer(st) {
      const pts = st.points.map((p) => [p[0], p[1]]);
      const n = pts.length - 1;
      pts[0] = [ENDS[0][0], ENDS[0][1]];
      pts[n] = [ENDS[1][0], ENDS[1][1]];
      if (n < 2) pts.splice(1, 0, [0, 0]);
      const q = bezierPoint(pts, 0.5);
      const w = 1 - 2 ** (1 - (pts.length - 1));
      const d = [(TARGET[0] - q[0]) / w, (TARGET[1] - q[1]) / w];
      for (let i = 1; i + 1 < pts.length; i++) pts[i] = [pts[i][0] + d[0], pts[i][1] + d[1]];
      return { points: pts };
    },
    mistakes: {
      'ends-moved': { points: [[-4, -2], [-2.5, 2.6], [2.8, 3], [4.5, -1.6]] },
      // At t = 0.4 the default curve passes through the origin when P1 and P2 sit here (Q(0.4) = 0).
      'wrong-t': { points: [[-4.5, -2], [-0.55, 1.1037], [3.2, 0.2], [4.5, -1.6]], t: 0.4 },
      off: {},
    },
  }),
]);
