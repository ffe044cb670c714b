import { bandScore, bezierPointCount, bezierSpline, continuity, vec } from '../../core';
import type { StateOf } from '../schema';
import { round, verdict } from '../task-kit';
import { defineTasks } from '../tasks';
import { schema } from './schema';

type State = StateOf<typeof schema>;
/** The piecewise Bezier curve the widget draws: P0…P3, P3…P6, … (points past the last complete segment unused). */
const bezierOf = (st: State) => bezierSpline(st.points.slice(0, bezierPointCount(st.points.length)));

export default defineTasks(schema, (task) => [
  task({
    id: 'bezier-c1-at-p3',
    text: {
      en: {
        title: 'Make the Bezier joint at P₃ C¹',
        prompt:
          'The piecewise Bezier curve reads the polygon as $P_0 \\ldots P_3$ and $P_3 \\ldots P_6$: it is only $C^0$ at the joint $P_3$ (a corner). Move $P_2$ or $P_4$ so that the curve is $C^1$ at $P_3$: the same tangent, direction and length, on both sides.',
        hints: {
          'g1-only': 'The tangents at $P_3$ point the same way but differ in length: that is $G^1$, not $C^1$. The left tangent is $3(P_3 - P_2)$, the right one $3(P_4 - P_3)$: $P_3$ must be the midpoint of $P_2$ and $P_4$.',
          corner: 'The curve still turns a corner at $P_3$: $P_2$, $P_3$ and $P_4$ must be on one line, with $P_3$ in the middle.',
        },
      },
      pl: {
        title: 'Spraw, by złącze Béziera w P₃ było C¹',
        prompt:
          'Krzywa Béziera złożona z kawałków czyta łamaną jako $P_0 \\ldots P_3$ i $P_3 \\ldots P_6$: w złączu $P_3$ jest tylko $C^0$ (narożnik). Przesuń $P_2$ lub $P_4$ tak, by krzywa była $C^1$ w $P_3$: ta sama styczna, kierunek i długość, po obu stronach.',
        hints: {
          'g1-only': 'Styczne w $P_3$ mają ten sam kierunek, ale różne długości: to $G^1$, a nie $C^1$. Lewa styczna to $3(P_3 - P_2)$, prawa $3(P_4 - P_3)$: $P_3$ musi być środkiem odcinka $P_2 P_4$.',
          corner: 'Krzywa nadal ma narożnik w $P_3$: $P_2$, $P_3$ i $P_4$ muszą leżeć na jednej prostej, z $P_3$ pośrodku.',
        },
      },
    },
    check(st) {
      if (bezierPointCount(st.points.length) < 7) return verdict(false, 0);
      const joint = continuity(bezierOf(st), 1, 0.01);
      if (joint.c1) return verdict(true, 1);
      if (joint.g1) return verdict(false, 0.6, 'g1-only');
      const angle = joint.jumps.tangentAngle ?? Math.PI;
      return verdict(false, 0.5 * bandScore(angle, 0, Math.PI), 'corner');
    },
    answer: (st) => ({ points: st.points.map((p, i) => (i === 4 ? vec.sub([0, 0], vec.scale([0, 0], st.points[3], 2), st.points[2]).map((x) => round(x)) : [...p])) }),
    mistakes: {
      'g1-only': { points: [[-6.5, -2.1], [-5, 2.8], [-2.5, 3.1], [-1, -2.5], [2, -13.7], [3.5, 2.8], [6, 0.7]] },
      corner: {},
    },
  }),
  task({
    id: 'three-bezier-segments',
    text: {
      en: {
        title: 'A complete piecewise Bezier curve of three segments',
        prompt:
          'A cubic Bezier segment takes four points, and consecutive segments share their end point: $P_0 \\ldots P_3$, $P_3 \\ldots P_6$, … Add (or remove) points so that the Bezier reading uses every point and has exactly three segments.',
        hints: {
          unused: 'Some points at the end are not used by the Bezier curve: a piecewise cubic Bezier curve needs $3k + 1$ points for $k$ segments.',
          'wrong-count': 'Every point is used, but the curve does not have three segments: $k$ segments take $3k + 1$ points.',
        },
      },
      pl: {
        title: 'Pełna krzywa Béziera z trzech segmentów',
        prompt:
          'Segment sześciennej krzywej Béziera bierze cztery punkty, a kolejne segmenty dzielą punkt końcowy: $P_0 \\ldots P_3$, $P_3 \\ldots P_6$, … Dodaj (lub usuń) punkty tak, by krzywa Béziera korzystała z każdego punktu i miała dokładnie trzy segmenty.',
        hints: {
          unused: 'Ostatnie punkty nie są używane przez krzywą Béziera: złożona sześcienna krzywa Béziera potrzebuje $3k + 1$ punktów dla $k$ segmentów.',
          'wrong-count': 'Każdy punkt jest używany, ale krzywa nie ma trzech segmentów: $k$ segmentów bierze $3k + 1$ punktów.',
        },
      },
    },
    check(st) {
      const n = st.points.length;
      const used = bezierPointCount(n);
      if (used === n && n === 10) return verdict(true, 1);
      return verdict(false, used === n ? 0.5 : 0.3, used === n ? 'wrong-count' : 'unused');
    },
    answer: (st) => {
      const extra = [[6.5, -1.5], [5, -2.8], [3, -2.9], [1, -2], [-1, -1]];
      const points = st.points.slice(0, 10).map((p) => [...p]);
      while (points.length < 10) points.push(extra[points.length % extra.length]);
      return { points };
    },
    mistakes: {
      unused: { points: [[-6.5, -2.1], [-5, 2.8], [-2.5, 3.1], [-1, -2.5], [1.5, -3.1], [3.5, 2.8], [6, 0.7], [6.5, -1.5], [5, -2.8]] },
      'wrong-count': {},
    },
  }),
]);
