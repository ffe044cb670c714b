import { robotHammer, setNodePose, findNode, traversal, traversalStep, worldTransformsInto, type Matrix } from '../../core';
import type { StateOf } from '../schema';
import { verdict } from '../task-kit';
import { defineTasks } from '../tasks';
import { EVENTS, schema } from './schema';

type State = StateOf<typeof schema>;
/** The step after event k (step 0 is the start). */
const stepOf = (kind: 'push' | 'draw' | 'pop', node: string) => EVENTS.findIndex((e) => e.kind === kind && e.node === node) + 1;
const eventAt = (st: State) => traversalStep(EVENTS, st.step).event;

/** The parts the slide's order (local · parent) draws where the correct order (parent · local) does not, for a base at x. */
function misplaced(baseX: number): string[] {
  const root = robotHammer();
  setNodePose(findNode(root, 'base')!, { translate: [baseX, 0, 0] });
  const right = worldTransformsInto(new Map<string, Matrix>(), root);
  const slide = worldTransformsInto(new Map<string, Matrix>(), root, { order: 'local-parent' });
  return traversal(root)
    .filter((e) => e.kind === 'draw')
    .map((e) => e.node)
    .filter((n) => {
      const A = right.get(n)!, B = slide.get(n)!;
      return A.some((row, r) => row.some((x, c) => Math.abs(x - B[r][c]) > 1e-9));
    });
}

export default defineTasks(schema, (task) => [
  task({
    id: 'hammer-drawn',
    text: {
      en: {
        title: 'Step to the moment the hammer is drawn',
        prompt:
          'Step through $\\texttt{renderMesh}$ to the moment $\\texttt{mesh->draw(transform)}$ draws the hammer. Which matrix is on top of the stack then, and which locals is it the product of?',
        hints: {
          'push-only': 'This is the push: the hammer’s matrix has just been put on top of the stack, but the draw is the next line of $\\texttt{renderMesh}$. One step further.',
          'other-part': 'A part is being drawn, but not the hammer: the hammer is the deepest node, drawn after its ancestors with all four locals on the stack.',
          'popped': 'The hammer has been drawn already and its matrix popped: up the graph is a pop. Step back.',
        },
      },
      pl: {
        title: 'Przejdź do chwili, gdy rysowany jest młotek',
        prompt:
          'Przejdź krok po kroku przez $\\texttt{renderMesh}$ do chwili, gdy $\\texttt{mesh->draw(transform)}$ rysuje młotek. Jaka macierz jest wtedy na szczycie stosu i iloczynem których macierzy lokalnych jest?',
        hints: {
          'push-only': 'To jest push: macierz młotka właśnie trafiła na szczyt stosu, ale rysowanie to następny wiersz $\\texttt{renderMesh}$. Jeszcze jeden krok.',
          'other-part': 'Rysowana jest część, ale nie młotek: młotek to najgłębszy węzeł, rysowany po swoich przodkach, gdy na stosie są wszystkie cztery macierze lokalne.',
          'popped': 'Młotek jest już narysowany, a jego macierz zdjęta ze stosu: w górę grafu to pop. Cofnij się.',
        },
      },
    },
    start: { step: 0, slide: false },
    check(st) {
      const e = eventAt(st);
      if (e && e.kind === 'draw' && e.node === 'hammer') return verdict(true, 1);
      const drawn = traversalStep(EVENTS, st.step).drawn.includes('hammer');
      const mistake = e?.kind === 'push' && e.node === 'hammer' ? 'push-only' : drawn ? 'popped' : e?.kind === 'draw' ? 'other-part' : undefined;
      return verdict(false, e ? Math.max(0, 0.9 - Math.abs(st.step - stepOf('draw', 'hammer')) * 0.15) : 0, mistake);
    },
    answer: () => ({ step: stepOf('draw', 'hammer') }),
    mistakes: { 'push-only': { step: stepOf('push', 'hammer') }, 'other-part': { step: stepOf('draw', 'upperArm') }, popped: { step: stepOf('pop', 'hammer') } },
  }),
  task({
    id: 'slide-order-first-wrong',
    text: {
      en: {
        title: 'Find the first part the slide’s order draws in the wrong place',
        prompt:
          'Turn on the slide’s order, $\\texttt{subMeshTransform * transform}$ ($L \\cdot M$), and step to the draw of the first part that it puts in the wrong place (solid where it is drawn, faint where it belongs). Why are the parts before it right?',
        hints: {
          'order-off': 'The slide’s order is off: with $M \\cdot L$ every part is drawn where it belongs. Turn on the slide’s order first.',
          'lower-arm': 'The lower arm is drawn where it belongs: its local is a translation, and two translations commute, $L_{\\rm lower}\\,L_{\\rm base} = L_{\\rm base}\\,L_{\\rm lower}$. Look further down the graph.',
          'too-late': 'This part is wrong, but an earlier one is wrong already. Step back to the first draw that differs.',
        },
      },
      pl: {
        title: 'Znajdź pierwszą część, którą kolejność ze slajdu rysuje w złym miejscu',
        prompt:
          'Włącz kolejność ze slajdu, $\\texttt{subMeshTransform * transform}$ ($L \\cdot M$), i przejdź do rysowania pierwszej części, którą ta kolejność umieszcza w złym miejscu (pełna tam, gdzie narysowana, blada tam, gdzie powinna być). Dlaczego części przed nią są na miejscu?',
        hints: {
          'order-off': 'Kolejność ze slajdu jest wyłączona: przy $M \\cdot L$ każda część jest tam, gdzie powinna. Najpierw włącz kolejność ze slajdu.',
          'lower-arm': 'Dolne ramię jest tam, gdzie powinno: jego macierz lokalna to przesunięcie, a dwa przesunięcia są przemienne, $L_{\\rm lower}\\,L_{\\rm base} = L_{\\rm base}\\,L_{\\rm lower}$. Szukaj głębiej w grafie.',
          'too-late': 'Ta część jest w złym miejscu, ale wcześniejsza już też. Cofnij się do pierwszego rysowania, które się różni.',
        },
      },
    },
    start: { step: 0, slide: false },
    check(st) {
      const e = eventAt(st);
      const wrong = misplaced(st.baseX);
      const first = wrong[0];
      if (st.slide && e?.kind === 'draw' && e.node === first) return verdict(true, 1);
      const mistake = !st.slide ? 'order-off' : e?.kind === 'draw' && e.node === 'lowerArm' ? 'lower-arm' : e?.kind === 'draw' && wrong.includes(e.node) ? 'too-late' : undefined;
      return verdict(false, st.slide ? 0.3 : 0, mistake);
    },
    answer: (st) => ({ slide: true, step: stepOf('draw', misplaced(st.baseX)[0]) }),
    mistakes: { 'order-off': { step: stepOf('draw', 'upperArm') }, 'lower-arm': { slide: true, step: stepOf('draw', 'lowerArm') }, 'too-late': { slide: true, step: stepOf('draw', 'hammer') } },
  }),
]);
