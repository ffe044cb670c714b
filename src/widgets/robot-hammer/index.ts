import {
  ROBOT_HAMMER_PARTS,
  applyToPointInto,
  findNode,
  identity,
  invertInto,
  movedWorldsInto,
  multiplyInto,
  robotHammer,
  worldTransforms,
  type Matrix,
  type PartMove,
  type RelativeTo,
  type RobotHammerPart,
} from '../../core';
import { GroundGrid } from '../../render/ground';
import { PartMeshes, addStudioLights } from '../../render/parts';
import { View } from '../../render/view';
import { button, choice, numberField, setRichText } from '../../ui/controls';
import { Formula } from '../../ui/formula';
import { GestureThrottle } from '../../ui/gesture-throttle';
import { HandleLayer } from '../../ui/handles';
import { fill, pick } from '../../ui/i18n';
import { viewHost, viewTitle, widgetLayout } from '../../ui/layout';
import { Slider } from '../../ui/slider';
import { Store } from '../../ui/store';
import { texCell } from '../../ui/tex';
import { choice as choiceField, vec2, vec3, type StateOf } from '../schema';
import { defineWidget } from '../types';
import { STRINGS } from './strings';
import './style.css';

/**
 * Model → world with the robot hammer (src/core/model-world.ts does the math): every part has a
 * translation t and two joint angles (about its own y and z axes), applied either to each part on its own,
 * relative to the origin (W = T·W⁰·R), or relative to its parent (W = W_parent·T·L⁰·R). Faint outlines show
 * where the parts belong — the base where it was put, every other part on its joint with its angles — when
 * any part is elsewhere: relative to the origin, the breakage is the lesson.
 */
type Part = RobotHammerPart;
const PARTS = ROBOT_HAMMER_PARTS;
const RAD = Math.PI / 180;
const T_RANGE = { min: -10, max: 10, digits: 2 };
const A_RANGE = { min: -180, max: 180, digits: 1 };

/** The lecture's opening move: "translate base by (5, 0, 0)", relative to the origin — only the base moves. */
const schema = {
  rel: choiceField(['origin', 'parent'], 'origin'),
  part: choiceField(PARTS, 'lowerArm'),
  baseT: vec3(5, 0, 0, T_RANGE),
  lowerArmT: vec3(0, 0, 0, T_RANGE),
  upperArmT: vec3(0, 0, 0, T_RANGE),
  hammerT: vec3(0, 0, 0, T_RANGE),
  /** Joint angles in degrees: [about local y, about local z]. */
  baseA: vec2(0, 0, A_RANGE),
  lowerArmA: vec2(0, 0, A_RANGE),
  upperArmA: vec2(0, 0, A_RANGE),
  hammerA: vec2(0, 0, A_RANGE),
};

type HammerState = StateOf<typeof schema>;
const tKey = (p: Part) => `${p}T` as const;
const aKey = (p: Part) => `${p}A` as const;
const PARENT: Readonly<Record<Part, Part | null>> = { base: null, lowerArm: 'base', upperArm: 'lowerArm', hammer: 'upperArm' };
const MATRIX_CELLS = (p: Part, m: 'L' | 'W') => [0, 1, 2].flatMap((r) => [0, 1, 2, 3].map((c) => `${p}${m}${r}${c}`));
/** Entries that differ by more than this put a part "out of place" (far above rounding, far below a visible gap). */
const OUT_OF_PLACE = 1e-9;

export default defineWidget({
  id: 'robot-hammer',
  schema,
  mount(host, ctx) {
    const { theme, scope } = ctx;
    const s = pick(ctx.lang, STRINGS);
    const store = new Store<HammerState>(ctx.initial);
    const initial = ctx.initial;
    const areas = widgetLayout(scope, host, 'robot-hammer', ['controls', 'main', 'side', 'formula', 'caption']);
    const partName = (p: Part) => s[`part.${p}`];

    // ---- The graph, its rest pose and the moved poses (allocation-free per update) -------------------
    const graph = robotHammer();
    const rest = worldTransforms(graph);
    const worlds = new Map<string, Matrix>();
    const attached = new Map<string, Matrix>();
    const locals = new Map<Part, Matrix>(PARTS.map((p) => [p, identity(4)]));
    const inverse = identity(4);
    const moves: Record<Part, { translate: number[]; rotate: number[] }> = {
      base: { translate: [0, 0, 0], rotate: [0, 0, 0] },
      lowerArm: { translate: [0, 0, 0], rotate: [0, 0, 0] },
      upperArm: { translate: [0, 0, 0], rotate: [0, 0, 0] },
      hammer: { translate: [0, 0, 0], rotate: [0, 0, 0] },
    };
    const attachedMoves: Record<Part, { translate: readonly number[]; rotate: readonly number[] }> = {
      base: { translate: moves.base.translate, rotate: moves.base.rotate },
      lowerArm: { translate: [0, 0, 0], rotate: moves.lowerArm.rotate },
      upperArm: { translate: [0, 0, 0], rotate: moves.upperArm.rotate },
      hammer: { translate: [0, 0, 0], rotate: moves.hammer.rotate },
    };
    const outOfPlace: Part[] = [];
    const restLocals = new Map(PARTS.map((p) => [p, findNode(graph, p)!.local]));
    // The handles read the worlds when they are created.
    movedWorldsInto(worlds, graph, {}, 'parent');

    // ---- 3D view -------------------------------------------------------------------------------------
    const view = new View(scope, ctx.stage, viewHost(areas.main, s.viewTitle), {
      kind: '3d',
      label: s.viewLabel,
      position: [3.2, 6.4, 13.5],
      target: [2.6, 2, 0],
      wheelZoom: ctx.embed,
      background: theme.background,
    });
    new GroundGrid(view, theme, 20, 1);
    addStudioLights(view);
    const ghosts = new PartMeshes(view, graph, { colors: theme.hammerParts, ghost: true });
    const solids = new PartMeshes(view, graph, { colors: theme.hammerParts });
    const handles = new HandleLayer(view, theme);
    const joint = [0, 0, 0];
    const target = [0, 0, 0];
    for (const p of PARTS) {
      handles.add({
        name: p,
        label: fill(s.handle, { part: partName(p) }),
        color: theme.hammerParts[p],
        get: () => {
          const W = worlds.get(p)!;
          joint[0] = W[0][3];
          joint[1] = W[1][3];
          joint[2] = W[2][3];
          return joint;
        },
        set: (q) => store.set({ [tKey(p)]: translationFor(p, q), part: p } as Partial<HammerState>),
        onDragChange: (dragging) => {
          if (dragging && store.state.part !== p) store.set({ part: p });
        },
      });
    }

    /** The translation that puts the part's joint at world point q (the inverse of how it is placed). */
    function translationFor(p: Part, q: readonly number[]): number[] {
      const parent = PARENT[p];
      const L0 = restLocals.get(p)!;
      if (store.state.rel === 'origin' || !parent) {
        // W = T(t)·W⁰·R: the joint is W⁰'s origin moved by t.
        const R0 = rest.get(p)!;
        return [q[0] - R0[0][3], q[1] - R0[1][3], q[2] - R0[2][3]].map(round);
      }
      // W = W_parent·T(t)·L⁰·R: the joint is W_parent·(t + L⁰'s origin).
      applyToPointInto(target, invertInto(inverse, worlds.get(parent)!), q);
      return [target[0] - L0[0][3], target[1] - L0[1][3], target[2] - L0[2][3]].map(round);
    }

    // ---- Controls ------------------------------------------------------------------------------------
    const relChoice = choice<RelativeTo>(scope, areas.controls, s.relLegend, [
      { value: 'origin', label: s['rel.origin'] },
      { value: 'parent', label: s['rel.parent'] },
    ], store.state.rel as RelativeTo, (rel) => store.set({ rel }));
    const partChoice = choice<Part>(scope, areas.controls, s.partLegend, PARTS.map((p) => ({ value: p, label: partName(p) })), store.state.part as Part, (part) => store.set({ part }));
    const fields = scope.element(areas.controls, 'div', 'ib-rh-fields');
    const tFields = (['x', 'y', 'z'] as const).map((axis, j) =>
      numberField(scope, fields, {
        tex: `t_${axis}`,
        label: s[`t.${axis}`],
        min: T_RANGE.min,
        max: T_RANGE.max,
        step: 0.1,
        value: store.state[tKey(store.state.part as Part)][j],
        onChange: (v) => {
          const p = store.state.part as Part;
          const t = store.state[tKey(p)].slice();
          t[j] = v;
          store.set({ [tKey(p)]: t } as Partial<HammerState>);
        },
      }),
    );
    const actions = scope.element(areas.controls, 'div', 'ib-rh-actions');
    const translateButton = button(scope, actions, '', () => translateSelected(), s.translateLabel);
    const rotateButton = button(scope, actions, '', () => rotateLowerArm(), s.rotateLabel);
    button(scope, actions, s.reset, () => store.set({ ...initial, ...zeroPose(), rel: store.state.rel }), s.resetLabel);

    function translateSelected(): void {
      const p = store.state.part as Part;
      const t = store.state[tKey(p)];
      store.set({ [tKey(p)]: [clampT(t[0] + 5), t[1], t[2]] } as Partial<HammerState>);
    }
    function rotateLowerArm(): void {
      const a = store.state.lowerArmA;
      store.set({ lowerArmA: [wrapDeg(a[0] - 90), a[1]], part: 'lowerArm' });
    }

    // ---- Side: joint sliders and the out-of-place line --------------------------------------------
    viewTitle(areas.side, s.jointsTitle);
    const joints = scope.element(areas.side, 'div', 'ib-rh-joints');
    const sliders = PARTS.flatMap((p) =>
      (['y', 'z'] as const).map((axis, j) => ({
        p,
        j,
        slider: new Slider(scope, joints, {
          tex: `${axis === 'y' ? '\\theta' : '\\varphi'}_{\\text{${s[`sub.${p}`]}}}`,
          label: fill(s[`joint.${axis}`], { part: partName(p) }),
          min: -180,
          max: 180,
          step: 1,
          digits: 0,
          value: store.state[aKey(p)][j],
          onInput: (v) => {
            const a = store.state[aKey(p)].slice();
            a[j] = v;
            store.set({ [aKey(p)]: a, part: p } as Partial<HammerState>);
          },
        }),
      })),
    );
    const status = scope.element(areas.side, 'p', 'ib-rh-status');
    status.setAttribute('role', 'status');
    scope.element(areas.side, 'p', 'ib-rh-legend').textContent = s.ghostLegend;

    // ---- Formula: every part's L and W ---------------------------------------------------------------
    viewTitle(areas.formula, s.matricesTitle);
    const grid = scope.element(areas.formula, 'div', 'ib-rh-matrices');
    const cellMatrix = (p: Part, m: 'L' | 'W') =>
      `\\begin{bmatrix} ${[0, 1, 2].map((r) => [0, 1, 2, 3].map((c) => texCell(`${p}${m}${r}${c}`)).join(' & ')).join(' \\\\ ')} \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}`;
    const formulas = new Map<Part, Formula>();
    const partBoxes = new Map<Part, HTMLElement>();
    for (const p of PARTS) {
      const box = scope.element(grid, 'div', 'ib-rh-part');
      box.dataset.part = p;
      box.style.setProperty('--ib-rh-color', theme.hammerParts[p]);
      partBoxes.set(p, box);
      const sub = `\\text{${s[`sub.${p}`]}}`;
      const tex = `L_{${sub}} = ${cellMatrix(p, 'L')} \\quad W_{${sub}} = ${cellMatrix(p, 'W')}`;
      formulas.set(p, new Formula(scope, box, tex, [...MATRIX_CELLS(p, 'L'), ...MATRIX_CELLS(p, 'W')], { label: fill(s.matricesLabel, { part: partName(p) }), widest: '−00.00' }));
    }
    const captionText = scope.element(areas.caption, 'p');

    // ---- Linking -------------------------------------------------------------------------------------
    // Every part's L and W and the fields (style, layout and paint of 96 cells) follow a drag every sixth
    // move (10 a second at 60 fps: a table of 96 numbers is not read faster) and at its end; the 3D view
    // follows every move.
    const numbers = new GestureThrottle(() => {
      for (const p of PARTS) {
        const W = worlds.get(p)!;
        const L = locals.get(p)!;
        const f = formulas.get(p)!;
        for (let r = 0; r < 3; r++) {
          for (let c = 0; c < 4; c++) {
            f.set(`${p}L${r}${c}`, L[r][c]);
            f.set(`${p}W${r}${c}`, W[r][c]);
          }
        }
      }
      const t = store.state[tKey(store.state.part as Part)];
      tFields.forEach((f, j) => f.set(t[j]));
    }, 6);

    function update(st: HammerState, prev?: HammerState): void {
      const rel = st.rel as RelativeTo;
      for (const p of PARTS) {
        const t = st[tKey(p)], a = st[aKey(p)];
        const m = moves[p];
        m.translate[0] = t[0];
        m.translate[1] = t[1];
        m.translate[2] = t[2];
        m.rotate[1] = a[0] * RAD;
        m.rotate[2] = a[1] * RAD;
      }
      movedWorldsInto(worlds, graph, moves as Record<string, PartMove>, rel);
      // Where the parts belong: the base where it was put, every other part on its joint with its angles
      // (attachedMoves shares the vectors of moves, without the other parts' translations).
      movedWorldsInto(attached, graph, attachedMoves as Record<string, PartMove>, 'parent');
      outOfPlace.length = 0;
      for (const p of PARTS) {
        const W = worlds.get(p)!;
        solids.setWorld(p, W);
        ghosts.setWorld(p, attached.get(p)!);
        // L = W_parent⁻¹·W: what the part is relative to its parent, however it was placed.
        const parent = PARENT[p];
        const L = locals.get(p)!;
        if (parent) multiplyInto(L, invertInto(inverse, worlds.get(parent)!), W);
        else for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) L[r][c] = W[r][c];
        if (differs(W, attached.get(p)!)) outOfPlace.push(p);
      }
      ghosts.visible = outOfPlace.length > 0;
      const statusText = outOfPlace.length ? fill(s.detached, { parts: outOfPlace.map(partName).join(', ') }) : s.detachedNone;
      if (status.textContent !== statusText) status.textContent = statusText;
      status.classList.toggle('ib-warning', outOfPlace.length > 0);
      for (const [p, box] of partBoxes) box.classList.toggle('ib-rh-out', outOfPlace.includes(p));

      const part = st.part as Part;
      if (!prev || prev.rel !== st.rel || prev.part !== st.part) {
        setRichText(translateButton, fill(rel === 'origin' ? s.translateOrigin : s.translateParent, { part: partName(part) }));
        setRichText(rotateButton, rel === 'origin' ? s.rotateOrigin : s.rotateParent);
        setRichText(captionText, rel === 'origin' ? s.captionOrigin : s.captionParent);
        for (const [p, box] of partBoxes) box.classList.toggle('ib-rh-selected', p === part);
      }
      relChoice.set(st.rel as RelativeTo);
      partChoice.set(part);
      for (const { p, j, slider } of sliders) slider.set(st[aKey(p)][j]);
      numbers.request();
      view.invalidate();
    }
    update(store.state);
    scope.onDispose(
      store.subscribe((st, prev) => {
        update(st, prev);
        ctx.changed();
      }),
    );

    return {
      getState: () => store.state,
      setState: (patch) => store.set(patch),
      actions: {
        resetState: () => store.set(initial),
        resetView: () => view.resetView(),
      },
      probe: () => ({
        rel: store.state.rel,
        solid: Object.fromEntries(PARTS.map((p) => [p, solids.drawnMatrix(p)])),
        ghost: Object.fromEntries(PARTS.map((p) => [p, ghosts.drawnMatrix(p)])),
        ghostVisible: ghosts.root.visible,
        local: Object.fromEntries(PARTS.map((p) => [p, locals.get(p)!.map((row) => row.slice())])),
        outOfPlace: outOfPlace.slice(),
        camera: view.camera.position.toArray(),
      }),
    };
  },
});

function zeroPose(): Partial<HammerState> {
  const out: Record<string, number[]> = {};
  for (const p of PARTS) {
    out[tKey(p)] = [0, 0, 0];
    out[aKey(p)] = [0, 0];
  }
  return out as Partial<HammerState>;
}

function differs(A: Matrix, B: Matrix): boolean {
  for (let r = 0; r < 3; r++) for (let c = 0; c < 4; c++) if (Math.abs(A[r][c] - B[r][c]) > OUT_OF_PLACE) return true;
  return false;
}

const round = (x: number) => Math.round(x * 100) / 100;
const clampT = (x: number) => Math.min(T_RANGE.max, Math.max(T_RANGE.min, x));
/** Degrees wrapped to [−180, 180]. */
const wrapDeg = (d: number) => ((((d + 180) % 360) + 360) % 360) - 180;
