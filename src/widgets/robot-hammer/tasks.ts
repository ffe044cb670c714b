import { ROBOT_HAMMER_PARTS, bandScore, jointTranslationInto, partsPose, partsPoseInto, robotHammer, type RelativeTo, type RobotHammerPart } from '../../core';
import { defaults, type StateOf } from '../schema';
import { gap, verdict } from '../task-kit';
import { defineTasks } from '../tasks';
import { schema } from './schema';

type State = StateOf<typeof schema>;
const GRAPH = robotHammer();
const POSE = partsPose();
const ZERO_T = [0, 0, 0];
const ZERO_A = [0, 0];

type Moves = Record<RobotHammerPart, { t: readonly number[]; angles: readonly number[] }>;
const movesOf = (st: State): Moves => ({
  base: { t: st.baseT, angles: st.baseA },
  lowerArm: { t: st.lowerArmT, angles: st.lowerArmA },
  upperArm: { t: st.upperArmT, angles: st.upperArmA },
  hammer: { t: st.hammerT, angles: st.hammerA },
});
/** Each part's joint in world space (its world matrix's last column) and the parts out of place, under the state's moves. */
function jointsOf(st: State): { joints: Record<RobotHammerPart, number[]>; outOfPlace: string[] } {
  partsPoseInto(POSE, GRAPH, movesOf(st), st.rel as RelativeTo);
  const joints = Object.fromEntries(ROBOT_HAMMER_PARTS.map((p) => [p, [0, 1, 2].map((r) => POSE.worlds.get(p)![r][3])])) as Record<RobotHammerPart, number[]>;
  return { joints, outOfPlace: [...POSE.outOfPlace] };
}
/** The largest entry difference of every part's world matrix against the model pose translated by (dx, 0, 0). */
function offPose(st: State, dx: number): number {
  partsPoseInto(POSE, GRAPH, movesOf(st), st.rel as RelativeTo);
  const worlds = ROBOT_HAMMER_PARTS.map((p) => POSE.worlds.get(p)!.map((row) => [...row]));
  partsPoseInto(POSE, GRAPH, { base: { t: [dx, 0, 0], angles: ZERO_A }, lowerArm: { t: ZERO_T, angles: ZERO_A }, upperArm: { t: ZERO_T, angles: ZERO_A }, hammer: { t: ZERO_T, angles: ZERO_A } }, 'parent');
  let worst = 0;
  ROBOT_HAMMER_PARTS.forEach((p, i) => {
    const W = POSE.worlds.get(p)!;
    for (let r = 0; r < 3; r++) for (let c = 0; c < 4; c++) worst = Math.max(worst, Math.abs(worlds[i][r][c] - W[r][c]));
  });
  return worst;
}

const STILL = { baseA: [0, 0], lowerArmA: [0, 0], upperArmA: [0, 0], hammerA: [0, 0] };
/** The mark for the hammer: where its joint is with the lower arm bent 25° and the upper arm 40° further, base at (5, 0, 0). */
const BENT: State = {
  ...defaults(schema),
  rel: 'parent',
  lowerArmA: [0, 25],
  upperArmA: [0, 40],
};
const MARK = jointsOf(BENT).joints.hammer.map((x) => Number(x.toFixed(2)));
const markText = MARK.join(',\\ ');
/** The hammer's own translation that puts its joint on the mark, the other parts at their model pose (relative to the parent). */
const DETACHED = (() => {
  partsPoseInto(POSE, GRAPH, movesOf({ ...BENT, lowerArmA: [0, 0], upperArmA: [0, 0] }), 'parent');
  return jointTranslationInto([0, 0, 0], POSE, 'hammer', 'parent', MARK);
})();

export default defineTasks(schema, (task) => [
  task({
    id: 'translate-whole-robot',
    text: {
      en: {
        title: 'Translate the whole robot hammer by (5, 0, 0)',
        prompt:
          '“Translate base by $(5,0,0)$” moved only the base. Move the whole robot hammer — base, lower arm, upper arm and hammer — by $(5,0,0)$, every part keeping its model pose: either each part on its own relative to the origin, or every part relative to its parent.',
        hints: {
          'only-base': 'Relative to the origin each part is transformed independently: the lower arm, upper arm and hammer stayed behind. Translate each of them by $(5,0,0)$ too — or transform relative to the parent.',
          twice: 'Relative to its parent a part’s translation adds to its parent’s: translating the descendants by $(5,0,0)$ as well moves them twice (or more). Only the base needs the translation.',
        },
      },
      pl: {
        title: 'Przesuń całego robota z młotkiem o (5, 0, 0)',
        prompt:
          '„Przesuń podstawę o $(5,0,0)$” przesunęło tylko podstawę. Przesuń całego robota — podstawę, dolne ramię, górne ramię i młotek — o $(5,0,0)$, tak by każda część zachowała pozę modelu: albo każdą część osobno względem początku układu, albo każdą względem jej rodzica.',
        hints: {
          'only-base': 'Względem początku układu każda część jest przekształcana niezależnie: dolne ramię, górne ramię i młotek zostały na miejscu. Przesuń także każdą z nich o $(5,0,0)$ — albo przekształcaj względem rodzica.',
          twice: 'Względem rodzica przesunięcie części dodaje się do przesunięcia rodzica: przesunięcie potomków także o $(5,0,0)$ przesuwa je dwa razy (lub więcej). Przesunięcia potrzebuje tylko podstawa.',
        },
      },
    },
    start: { rel: 'origin', baseT: [5, 0, 0], lowerArmT: [0, 0, 0], upperArmT: [0, 0, 0], hammerT: [0, 0, 0], ...STILL },
    check(st) {
      const error = offPose(st, 5);
      if (error <= 0.01) return verdict(true, 1);
      const { joints } = jointsOf(st);
      const t = (p: RobotHammerPart) => st[`${p}T`];
      const baseMoved = gap(joints.base, [5, 0, 0]) <= 0.01;
      const stayed = ROBOT_HAMMER_PARTS.slice(1).some((p) => gap(t(p), ZERO_T) <= 0.01);
      const mistake = st.rel === 'origin' && baseMoved && stayed ? 'only-base' : st.rel === 'parent' && baseMoved && ROBOT_HAMMER_PARTS.slice(1).some((p) => t(p)[0] > 1) ? 'twice' : undefined;
      return verdict(false, bandScore(error, 0.01, 10), mistake);
    },
    answer: () => ({ rel: 'parent', baseT: [5, 0, 0], lowerArmT: [0, 0, 0], upperArmT: [0, 0, 0], hammerT: [0, 0, 0], ...STILL }),
    mistakes: {
      'only-base': {},
      twice: { rel: 'parent', lowerArmT: [5, 0, 0], upperArmT: [5, 0, 0], hammerT: [5, 0, 0] },
    },
  }),
  task({
    id: 'hammer-on-mark',
    text: {
      en: {
        title: 'Bring the hammer to a marked point',
        prompt: `Relative to its parent, turn the joints so that the hammer’s joint — the last column of $W_{\\rm hammer}$ — is at $(${markText})$, within $0.1$, with every part still attached to its parent (bend the arms, do not pull the hammer off).`,
        hints: {
          detached: 'The hammer’s joint is on the mark, but the hammer has been translated off the end of the upper arm: it is out of place relative to its parent. Reach the mark with the joint angles alone.',
          origin: 'Relative to the origin, turning the lower arm leaves its descendants behind. Switch to “relative to its parent”, so that bending a joint carries the parts after it.',
        },
      },
      pl: {
        title: 'Doprowadź młotek do zaznaczonego punktu',
        prompt: `Względem rodzica obróć przeguby tak, by przegub młotka — ostatnia kolumna $W_{\\rm hammer}$ — znalazł się w $(${markText})$, z dokładnością do $0.1$, a każda część pozostała przyłączona do rodzica (zginaj ramiona, nie odrywaj młotka).`,
        hints: {
          detached: 'Przegub młotka jest w punkcie, ale młotek przesunięto poza koniec górnego ramienia: nie jest na swoim miejscu względem rodzica. Dojdź do punktu samymi kątami przegubów.',
          origin: 'Względem początku układu obrót dolnego ramienia zostawia jego potomków na miejscu. Przełącz na „względem rodzica”, aby zgięcie przegubu niosło kolejne części.',
        },
      },
    },
    start: { rel: 'parent', baseT: [5, 0, 0], lowerArmT: [0, 0, 0], upperArmT: [0, 0, 0], hammerT: [0, 0, 0], ...STILL },
    check(st) {
      const { joints, outOfPlace } = jointsOf(st);
      const error = gap(joints.hammer, MARK);
      const attached = outOfPlace.length === 0;
      if (error <= 0.1 && attached) return verdict(true, 1);
      const score = bandScore(error, 0.1, 6) * (attached ? 1 : 0.5);
      return verdict(false, score, st.rel === 'origin' ? 'origin' : error <= 0.1 ? 'detached' : undefined);
    },
    answer: () => ({ rel: 'parent', lowerArmA: [0, 25], upperArmA: [0, 40], hammerA: [0, 0], baseA: [0, 0], lowerArmT: [0, 0, 0], upperArmT: [0, 0, 0], hammerT: [0, 0, 0] }),
    mistakes: {
      detached: { hammerT: DETACHED },
      origin: { rel: 'origin', lowerArmA: [0, 25] },
    },
  }),
]);
