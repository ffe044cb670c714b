import { bezierSegments, continuity, imposeContinuity, type ContinuityReport, type ReadonlyVec } from '../../core';
import { defineTasks } from '../tasks';
import { schema } from './schema';

const DEFAULT_POINTS = schema.points.default.map((p) => [p[0], p[1]]);

/**
 * A hand can place a point only so exactly: continuity() is asked with a relative tolerance of 1 % (the
 * prompt says so) rather than its default 1e-9, so a joint built with the arrow keys or a careful drag counts.
 */
const TOLERANCE = 0.01;
/** g1-not-c1: the two tangents' lengths must differ by more than this fraction of the longer one. */
const LENGTH_RULE = 0.05;

type Points = readonly ReadonlyVec[];

const report = (points: Points): ContinuityReport => continuity(bezierSegments(points), 1, TOLERANCE);

/** The lengths of the tangents into and out of the joint, |Q₁′(1)| = 3|P3 − P2| and |Q₂′(0)| = 3|P5 − P4|. */
export function tangentLengths(points: Points): [number, number] {
  return [3 * Math.hypot(points[3][0] - points[2][0], points[3][1] - points[2][1]), 3 * Math.hypot(points[5][0] - points[4][0], points[5][1] - points[4][1])];
}

/** Whether two lengths differ by more than 5 % of the longer. */
export function lengthsDiffer(a: number, b: number): boolean {
  return Math.abs(a - b) > LENGTH_RULE * Math.max(a, b);
}

/** The points with the joint closed (P4 = P3) and P5 = P3 + k·(P3 − P2): G¹ for k > 0, C¹ for k = 1. */
function withHandle(points: Points, k: number): number[][] {
  const out = points.map((p) => [p[0], p[1]]);
  const [p2, p3] = [points[2], points[3]];
  out[4] = [p3[0], p3[1]];
  out[5] = [p3[0] + k * (p3[0] - p2[0]), p3[1] + k * (p3[1] - p2[1])];
  return out;
}

/** The joint opened: P4 a little away from P3. */
const APART = DEFAULT_POINTS.map((p, i) => (i === 4 ? [p[0] + 0.8, p[1] - 0.6] : [p[0], p[1]]));

export default defineTasks(schema, (task) => [
  task({
    id: 'c1',
    text: {
      en: {
        title: 'Make the joint $C^1$',
        prompt:
          'Move the points of the second segment so that the joint is $C^1$: $P_4 = P_3$ and $\\mathbf{Q}_1\'(1) = \\mathbf{Q}_2\'(0)$, that is $3(P_3 - P_2) = 3(P_5 - P_4)$ — the object crosses the joint without a jump in direction or speed (to within 1 %).',
        hints: {
          apart: 'The segments do not meet: $P_4 \\ne P_3$, so the joint is not even $C^0$. Put $P_4$ on $P_3$ first.',
          corner: 'The segments meet ($C^0$) but the tangents point different ways: a corner. $P_5$ must lie on the line from $P_2$ through $P_3$.',
          'g1-lengths': 'The tangents point the same way but differ in length: that is $G^1$, not $C^1$. Make $P_5 - P_4$ as long as $P_3 - P_2$.',
        },
      },
      pl: {
        title: 'Spraw, by połączenie było klasy $C^1$',
        prompt:
          'Przesuń punkty drugiego odcinka tak, by połączenie było klasy $C^1$: $P_4 = P_3$ oraz $\\mathbf{Q}_1\'(1) = \\mathbf{Q}_2\'(0)$, czyli $3(P_3 - P_2) = 3(P_5 - P_4)$ — obiekt mija połączenie bez skoku kierunku ani szybkości (z dokładnością do 1 %).',
        hints: {
          apart: 'Odcinki się nie spotykają: $P_4 \\ne P_3$, więc połączenie nie jest nawet klasy $C^0$. Najpierw połóż $P_4$ na $P_3$.',
          corner: 'Odcinki się spotykają ($C^0$), ale styczne mają różne kierunki: to narożnik. $P_5$ musi leżeć na prostej z $P_2$ przez $P_3$.',
          'g1-lengths': 'Styczne mają ten sam kierunek, ale różne długości: to $G^1$, a nie $C^1$. Niech $P_5 - P_4$ będzie tak długie jak $P_3 - P_2$.',
        },
      },
    },
    check(st) {
      const r = report(st.points);
      if (r.c1) return { score: 1, solved: true };
      if (r.g1) return { score: 0.6, solved: false, mistake: 'g1-lengths' };
      if (r.c0) return { score: 0.3, solved: false, mistake: 'corner' };
      return { score: 0, solved: false, mistake: 'apart' };
    },
    // The core's construction: P4 = P3, P5 = 2P3 − P2 (P6, P7 stay).
    answer: (st) => ({ points: [...st.points.slice(0, 4).map((p) => [p[0], p[1]]), ...imposeContinuity(st.points.slice(0, 4), st.points.slice(4, 8), 'C1')] }),
    mistakes: {
      apart: { points: APART },
      corner: { points: DEFAULT_POINTS },
      'g1-lengths': { points: withHandle(DEFAULT_POINTS, 0.5) },
    },
  }),
  task({
    id: 'g1-not-c1',
    text: {
      en: {
        title: 'Make the joint $G^1$ but not $C^1$',
        prompt:
          'Make the tangents at the joint point the same way, with lengths that differ by more than 5 %: the object keeps its direction across the joint, but its speed jumps. Where does $P_5$ have to lie?',
        hints: {
          apart: 'The segments do not meet: $P_4 \\ne P_3$. $G^1$ needs the joint closed first ($C^0$).',
          corner: 'The tangents point different ways: a corner, not $G^1$. Put $P_5$ on the ray from $P_2$ through $P_3$, beyond $P_3$.',
          'equal-lengths': 'The tangents point the same way and are (nearly) equally long: that is $C^1$, more than asked. Make $P_5 - P_4$ clearly longer or shorter than $P_3 - P_2$ (by more than 5 %).',
        },
      },
      pl: {
        title: 'Spraw, by połączenie było klasy $G^1$, ale nie $C^1$',
        prompt:
          'Spraw, by styczne w połączeniu miały ten sam kierunek, a ich długości różniły się o więcej niż 5 %: obiekt zachowuje kierunek ruchu w połączeniu, ale jego szybkość skacze. Gdzie musi leżeć $P_5$?',
        hints: {
          apart: 'Odcinki się nie spotykają: $P_4 \\ne P_3$. $G^1$ wymaga najpierw zamkniętego połączenia ($C^0$).',
          corner: 'Styczne mają różne kierunki: to narożnik, a nie $G^1$. Połóż $P_5$ na półprostej z $P_2$ przez $P_3$, za $P_3$.',
          'equal-lengths': 'Styczne mają ten sam kierunek i (prawie) tę samą długość: to $C^1$, więcej, niż trzeba. Niech $P_5 - P_4$ będzie wyraźnie dłuższe lub krótsze niż $P_3 - P_2$ (o więcej niż 5 %).',
        },
      },
    },
    check(st) {
      const r = report(st.points);
      if (!r.c0) return { score: 0, solved: false, mistake: 'apart' };
      if (!r.g1) return { score: 0.3, solved: false, mistake: 'corner' };
      const [into, out] = tangentLengths(st.points);
      if (!lengthsDiffer(into, out)) return { score: 0.6, solved: false, mistake: 'equal-lengths' };
      return { score: 1, solved: true };
    },
    // P5 on the ray, at half the length of P3 − P2 (inside the figure wherever the first segment is).
    answer: (st) => ({ points: withHandle(st.points, 0.5) }),
    mistakes: {
      apart: { points: APART },
      corner: { points: DEFAULT_POINTS },
      'equal-lengths': { points: withHandle(DEFAULT_POINTS, 1.03) },
    },
  }),
]);
