import { bSpline, firstNormalInto, frenetFrame, rotateAboutAxis, vec } from '../../core';
import type { StateOf } from '../schema';
import { verdict } from '../task-kit';
import { defineTasks } from '../tasks';
import { schema } from './schema';

type State = StateOf<typeof schema>;
/** The replay's step that shows part `part` of loop iteration i: 0 is the input, then cross, angle, rotate for i = 0, 1, … */
const stepOf = (i: number, part: 'cross' | 'angle' | 'rotate') => 3 * i + 1 + ['cross', 'angle', 'rotate'].indexOf(part);
const ROTATE_2 = stepOf(2, 'rotate');

/** V⃗₀ of the state (φ₀ about T̂₀ from the Frenet normal, as the widget sets it) and the Frenet frame at the start. */
function startFrame(st: State) {
  const spline = bSpline(st.points, { closed: st.closed });
  const d1 = spline.derivative(0, 1), d2 = spline.derivative(0, 2), d3 = spline.derivative(0, 3);
  const T = vec.normalize([0, 0, 0], d1) ?? [1, 0, 0];
  const f = frenetFrame(d1, d2, d3);
  const N = firstNormalInto([0, 0, 0], f && f.N, T);
  const B = vec.cross([0, 0, 0], T, N);
  return { V: rotateAboutAxis(N, T, (st.phi * Math.PI) / 180), N, B };
}
const angleBetween = (a: readonly number[], b: readonly number[]) =>
  (Math.acos(Math.min(1, Math.max(-1, vec.dot(a, b) / (vec.length(a) * vec.length(b))))) * 180) / Math.PI;

export default defineTasks(schema, (task) => [
  task({
    id: 'step-to-v3',
    text: {
      en: {
        title: 'Step to the rotation that gives V⃗₃',
        prompt:
          'Step through the algorithm to the moment it computes $\\vec{\\mathbf{V}}_3 \\leftarrow \\mathbf{R}(\\hat{\\mathbf{B}}, \\theta) * \\vec{\\mathbf{V}}_2$. Which $\\hat{\\mathbf{T}}$s gave that $\\hat{\\mathbf{B}}$ and that $\\theta$?',
        hints: {
          cross: 'This is the cross product $\\vec{\\mathbf{B}} \\leftarrow \\hat{\\mathbf{T}}_2 \\times \\hat{\\mathbf{T}}_3$ of the same iteration: the rotation comes two lines later.',
          angle: 'This is the angle $\\theta \\leftarrow \\arccos(\\hat{\\mathbf{T}}_2 \\cdot \\hat{\\mathbf{T}}_3)$: the rotation is the next line.',
          'off-by-one': 'This rotation makes another $\\vec{\\mathbf{V}}$: iteration $i$ computes $\\vec{\\mathbf{V}}_{i+1}$ from $\\vec{\\mathbf{V}}_i$, so $\\vec{\\mathbf{V}}_3$ comes from iteration $i = 2$.',
        },
      },
      pl: {
        title: 'Przejdź do obrotu, który daje V⃗₃',
        prompt:
          'Przejdź krok po kroku przez algorytm do chwili, w której oblicza $\\vec{\\mathbf{V}}_3 \\leftarrow \\mathbf{R}(\\hat{\\mathbf{B}}, \\theta) * \\vec{\\mathbf{V}}_2$. Z których $\\hat{\\mathbf{T}}$ powstały to $\\hat{\\mathbf{B}}$ i ten kąt $\\theta$?',
        hints: {
          cross: 'To iloczyn wektorowy $\\vec{\\mathbf{B}} \\leftarrow \\hat{\\mathbf{T}}_2 \\times \\hat{\\mathbf{T}}_3$ tej samej iteracji: obrót jest dwa wiersze dalej.',
          angle: 'To kąt $\\theta \\leftarrow \\arccos(\\hat{\\mathbf{T}}_2 \\cdot \\hat{\\mathbf{T}}_3)$: obrót jest w następnym wierszu.',
          'off-by-one': 'Ten obrót daje inny $\\vec{\\mathbf{V}}$: iteracja $i$ oblicza $\\vec{\\mathbf{V}}_{i+1}$ z $\\vec{\\mathbf{V}}_i$, więc $\\vec{\\mathbf{V}}_3$ pochodzi z iteracji $i = 2$.',
        },
      },
    },
    start: { step: 0, n: 12 },
    check(st) {
      if (st.n < 3) return verdict(false, 0);
      if (st.step === ROTATE_2) return verdict(true, 1);
      const mistake = st.step === stepOf(2, 'cross') ? 'cross' : st.step === stepOf(2, 'angle') ? 'angle' : (st.step - 1) % 3 === 2 ? 'off-by-one' : undefined;
      return verdict(false, Math.max(0, 0.8 - 0.1 * Math.abs(st.step - ROTATE_2)), mistake);
    },
    answer: () => ({ step: ROTATE_2 }),
    mistakes: { cross: { step: stepOf(2, 'cross') }, angle: { step: stepOf(2, 'angle') }, 'off-by-one': { step: stepOf(3, 'rotate') } },
  }),
  task({
    id: 'v0-along-binormal',
    text: {
      en: {
        title: 'Start the transport with V⃗₀ along the binormal',
        prompt:
          'The initial normal $\\vec{\\mathbf{V}}_0 \\perp \\hat{\\mathbf{T}}_0$ is free: any direction about $\\hat{\\mathbf{T}}_0$ will do. Turn it ($\\varphi_0$, or drag its tip) so that it points along the Frenet binormal $\\hat{\\mathbf{B}}_0 = \\hat{\\mathbf{T}}_0 \\times \\hat{\\mathbf{N}}_0$ (within 2°).',
        hints: {
          'minus-b': '$\\vec{\\mathbf{V}}_0$ points along $-\\hat{\\mathbf{B}}_0$: turned the wrong way round $\\hat{\\mathbf{T}}_0$. $\\hat{\\mathbf{B}}_0 = \\hat{\\mathbf{T}}_0 \\times \\hat{\\mathbf{N}}_0$ is $\\hat{\\mathbf{N}}_0$ turned by $+90°$ about $\\hat{\\mathbf{T}}_0$.',
          normal: '$\\vec{\\mathbf{V}}_0$ is along the Frenet normal $\\hat{\\mathbf{N}}_0$ ($\\varphi_0 = 0$). The binormal is a quarter turn further about $\\hat{\\mathbf{T}}_0$.',
        },
      },
      pl: {
        title: 'Zacznij transport z V⃗₀ wzdłuż binormalnej',
        prompt:
          'Początkowa normalna $\\vec{\\mathbf{V}}_0 \\perp \\hat{\\mathbf{T}}_0$ jest dowolna: każdy kierunek wokół $\\hat{\\mathbf{T}}_0$ jest dobry. Obróć ją ($\\varphi_0$ albo przeciągając jej koniec) tak, by wskazywała binormalną Freneta $\\hat{\\mathbf{B}}_0 = \\hat{\\mathbf{T}}_0 \\times \\hat{\\mathbf{N}}_0$ (z dokładnością do 2°).',
        hints: {
          'minus-b': '$\\vec{\\mathbf{V}}_0$ wskazuje $-\\hat{\\mathbf{B}}_0$: obrócona w złą stronę wokół $\\hat{\\mathbf{T}}_0$. $\\hat{\\mathbf{B}}_0 = \\hat{\\mathbf{T}}_0 \\times \\hat{\\mathbf{N}}_0$ to $\\hat{\\mathbf{N}}_0$ obrócone o $+90°$ wokół $\\hat{\\mathbf{T}}_0$.',
          normal: '$\\vec{\\mathbf{V}}_0$ leży wzdłuż normalnej Freneta $\\hat{\\mathbf{N}}_0$ ($\\varphi_0 = 0$). Binormalna jest o ćwierć obrotu dalej wokół $\\hat{\\mathbf{T}}_0$.',
        },
      },
    },
    start: { phi: 0 },
    check(st) {
      const { V, N, B } = startFrame(st);
      const off = angleBetween(V, B);
      if (off <= 2) return verdict(true, 1);
      const mistake = off >= 178 ? 'minus-b' : angleBetween(V, N) <= 2 ? 'normal' : undefined;
      return verdict(false, 0.9 * (1 - off / 180), mistake);
    },
    answer: () => ({ phi: 90 }),
    mistakes: { 'minus-b': { phi: -90 }, normal: {} },
  }),
]);
