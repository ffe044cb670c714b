import { rollAngle, withRollKeyAt, wrapDegrees } from '../../core';
import { CURVE_PRESETS } from '../../ui/curve-presets';
import type { StateOf } from '../schema';
import { verdict } from '../task-kit';
import { defineTasks } from '../tasks';
import { schema } from './schema';

type State = StateOf<typeof schema>;
const TREFOIL = CURVE_PRESETS.trefoil;
/** The roll φ (degrees) the keys give at s/L (the core's banking; a loop's keys wrap round). */
const rollAt = (st: State, s: number) => rollAngle(st.roll.map((k) => ({ s: k[0], angle: k[1] })), s, st.closed ? 1 : 0);
/** The keys with one at 50 % set to φ (the roll editor adds a key at the roll there, then it is dragged). */
const withHalfAt = (st: State, phi: number) => withRollKeyAt(st.roll.filter((k) => k[0] !== 0.5), 50, st.closed).map((k) => (k[0] === 0.5 ? [0.5, phi] : k));

export default defineTasks(schema, (task) => [
  task({
    id: 'close-the-seam',
    text: {
      en: {
        title: 'Close the seam of the transported ribbon',
        prompt:
          'Parallel transport round the closed trefoil does not come back to where it started: the last $\\vec{\\mathbf{V}}$ is turned against the first by the holonomy angle, and the ribbon has a seam. Keep the transported frame and close the seam.',
        hints: {
          open: 'The curve is not closed, so there is no seam to close: keep the loop closed.',
          frenet: 'The Frenet frame does close on a loop, but it is not the transported frame: it twists with the curve’s torsion (and flips where $\\kappa = 0$). Keep parallel transport (or the rotation-minimising frame) and spread its holonomy over the loop.',
        },
      },
      pl: {
        title: 'Zamknij szew wstęgi z transportu równoległego',
        prompt:
          'Transport równoległy wokół zamkniętego węzła koniczyny nie wraca do stanu początkowego: ostatni $\\vec{\\mathbf{V}}$ jest obrócony względem pierwszego o kąt holonomii, a wstęga ma szew. Zostaw trójścian z transportu i zamknij szew.',
        hints: {
          open: 'Krzywa nie jest zamknięta, więc nie ma szwu do zamknięcia: zostaw pętlę zamkniętą.',
          frenet: 'Trójścian Freneta zamyka się na pętli, ale to nie jest trójścian z transportu: skręca się wraz ze skręceniem krzywej (i przewraca tam, gdzie $\\kappa = 0$). Zostaw transport równoległy (albo trójścian o minimalnym obrocie) i rozłóż jego holonomię na całą pętlę.',
        },
      },
    },
    start: { points: TREFOIL.points.map((p) => [...p]), closed: true, frame: 'transport', seam: false },
    check(st) {
      const transported = st.frame === 'transport' || st.frame === 'rmf';
      if (st.closed && transported && st.seam) return verdict(true, 1);
      if (!st.closed) return verdict(false, 0, 'open');
      if (!transported) return verdict(false, 0.3, st.frame === 'frenet' ? 'frenet' : undefined);
      return verdict(false, 0.5);
    },
    answer: () => ({ closed: true, frame: 'transport', seam: true }),
    mistakes: { open: { closed: false, seam: true }, frenet: { frame: 'frenet', seam: true } },
  }),
  task({
    id: 'bank-at-the-middle',
    text: {
      en: {
        title: 'Bank the ribbon on its side halfway round',
        prompt:
          'Turn banking on and set the roll keys so that halfway round the loop, at $s/L = 0.5$, the ribbon (and the riding camera) is rolled by $\\varphi = 90°$ about $\\hat{\\mathbf{T}}$ (within 1°).',
        hints: {
          'bank-off': 'The roll is right, but banking is off, so the keys do nothing: the frame is not turned at all. Turn banking on.',
          sign: 'Rolled by $-90°$: the right amount, the wrong way round $\\hat{\\mathbf{T}}$.',
          'not-at-half': 'The keys give another roll at $s/L = 0.5$: between keys the roll is interpolated, so put a key at 50 %, or move the neighbouring ones.',
        },
      },
      pl: {
        title: 'Przechyl wstęgę na bok w połowie pętli',
        prompt:
          'Włącz przechylanie i ustaw klucze obrotu tak, by w połowie pętli, przy $s/L = 0.5$, wstęga (i jadąca kamera) była obrócona o $\\varphi = 90°$ wokół $\\hat{\\mathbf{T}}$ (z dokładnością do 1°).',
        hints: {
          'bank-off': 'Obrót jest dobry, ale przechylanie jest wyłączone, więc klucze nic nie robią: trójścian wcale się nie obraca. Włącz przechylanie.',
          sign: 'Obrót o $-90°$: dobra wartość, ale w złą stronę wokół $\\hat{\\mathbf{T}}$.',
          'not-at-half': 'Klucze dają przy $s/L = 0.5$ inny obrót: między kluczami obrót jest interpolowany, więc postaw klucz na 50 % albo przesuń sąsiednie.',
        },
      },
    },
    start: { points: TREFOIL.points.map((p) => [...p]), closed: true, bank: false },
    check(st) {
      const phi = rollAt(st, 0.5);
      const error = Math.abs(wrapDegrees(phi - 90));
      if (error <= 1 && st.bank) return verdict(true, 1);
      if (error <= 1) return verdict(false, 0.5, 'bank-off');
      if (Math.abs(wrapDegrees(phi + 90)) <= 1) return verdict(false, 0.3, 'sign');
      return verdict(false, Math.max(0, 0.9 * (1 - error / 180)), 'not-at-half');
    },
    answer: (st) => ({ bank: true, roll: withHalfAt(st, 90) }),
    mistakes: {
      'bank-off': { roll: [[0.1, 0], [0.3, 60], [0.5, 90], [0.8, 30]] },
      sign: { bank: true, roll: [[0.1, 0], [0.3, 60], [0.5, -90], [0.8, 30]] },
      'not-at-half': { bank: true },
    },
  }),
]);
