import {
  ROBOT_HAMMER_PARTS,
  jointTranslationInto,
  partsPose,
  partsPoseInto,
  replaced,
  robotHammer,
  translationInto,
  wrapDegrees,
  type RelativeTo,
  type RobotHammerPart,
} from '../../core';
import { shownSphereInto } from '../../render/figure-bounds';
import { PartMeshes } from '../../render/parts';
import { boundChoice } from '../../ui/bound-controls';
import { button, choice, setRichText } from '../../ui/controls';
import { Formula } from '../../ui/formula';
import { GestureThrottle } from '../../ui/gesture-throttle';
import { HandleLayer } from '../../ui/handles';
import { studioView } from '../../ui/figure-view';
import { fill } from '../../ui/i18n';
import { statusLine, viewTitle, widgetFrame } from '../../ui/layout';
import { affineCells, setAffine, texAffine } from '../../ui/live-formula';
import { Slider } from '../../ui/slider';
import { vectorFields } from '../../ui/vector-fields';
import type { StateOf } from '../schema';
import { defineWidget } from '../types';
import { say, spokenPoint } from '../../ui/spoken';
import { T_RANGE, schema } from './schema';
import { STRINGS } from './strings';
import './style.css';

/**
 * Model → world with the robot hammer (src/core/model-world.ts and placing.ts do the math): every part has a
 * translation t and two joint angles (about its own y and z axes), applied either to each part on its own,
 * relative to the origin (W = T·W⁰·R), or relative to its parent (W = W_parent·T·L⁰·R). Faint outlines show
 * where the parts belong — the base where it was put, every other part on its joint with its angles — when
 * any part is elsewhere: relative to the origin, the breakage is the lesson.
 */
type Part = RobotHammerPart;
const PARTS = ROBOT_HAMMER_PARTS;

type HammerState = StateOf<typeof schema>;
const tKey = (p: Part) => `${p}T` as const;
const aKey = (p: Part) => `${p}A` as const;
const POSE_FIELDS = PARTS.flatMap((p) => [tKey(p), aKey(p)]);
/** Every part at its model pose (the Reset button keeps the choice of origin or parent). */
const ZERO_POSE = Object.fromEntries(POSE_FIELDS.map((k) => [k, k.endsWith('T') ? [0, 0, 0] : [0, 0]])) as Partial<HammerState>;

export default defineWidget({
  schema,
  describe(st, lang) {
    const s = STRINGS[lang];
    const parts = PARTS.map((p) => say(STRINGS, lang, 'statePart', { part: s[`part.${p}`], t: spokenPoint(st[tKey(p)]), a: spokenPoint(st[aKey(p)], 1) })).join('; ');
    return say(STRINGS, lang, 'state', { rel: s[`rel.${st.rel as 'origin' | 'parent'}`], parts, part: s[`part.${st.part as Part}`] });
  },
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'robot-hammer', STRINGS, ['controls', 'main', 'side', 'formula', 'caption']);
    const partName = (p: Part) => s[`part.${p}`];
    const part = () => store.state.part as Part;

    // ---- The graph, its rest pose and the moved poses (allocation-free per update) -------------------
    const graph = robotHammer();
    const pose = partsPose();
    const moves: Record<string, { t: readonly number[]; angles: readonly number[] }> = Object.fromEntries(PARTS.map((p) => [p, { t: [0, 0, 0], angles: [0, 0] }]));
    // The handles read the worlds when they are created.
    partsPoseInto(pose, graph, moves, 'parent');

    // ---- 3D view -------------------------------------------------------------------------------------
    const view = studioView(ctx, areas.main, s.viewTitle, s.viewLabel, [3.2, 6.4, 13.5], [2.6, 2, 0], 20);
    const ghosts = new PartMeshes(view, graph, { colors: theme.hammerParts, ghost: true });
    const solids = new PartMeshes(view, graph, { colors: theme.hammerParts });
    view.frameFigure((out) => shownSphereInto(out, [solids.root, ghosts.root])); // the opening camera frames the parts
    const handles = new HandleLayer(view, theme);
    const joint = [0, 0, 0];
    for (const p of PARTS) {
      handles.add({
        name: p,
        label: fill(s.handle, { part: partName(p) }),
        color: theme.hammerParts[p],
        get: () => translationInto(joint, pose.worlds.get(p)!),
        // The translation that puts the part's joint at q (the inverse of how it is placed).
        set: (q) => store.set({ [tKey(p)]: jointTranslationInto([0, 0, 0], pose, p, store.state.rel as RelativeTo, q), part: p }),
        onDragChange: (dragging) => {
          if (dragging && part() !== p) store.set({ part: p });
        },
      });
    }

    // ---- Controls ------------------------------------------------------------------------------------
    boundChoice(ctx, areas.controls, 'rel', { legend: s.relLegend, values: ['origin', 'parent'], labels: { origin: s['rel.origin'], parent: s['rel.parent'] } });
    const partChoice = choice<Part>(scope, areas.controls, s.partLegend, PARTS.map((p) => ({ value: p, label: partName(p) })), part(), (p) => store.set({ part: p }));
    const fields = scope.element(areas.controls, 'div', 'ib-rh-fields');
    const tFields = vectorFields(scope, fields, {
      tex: 't',
      labels: [s['t.x'], s['t.y'], s['t.z']],
      ...T_RANGE,
      step: 0.1,
      value: store.state[tKey(part())],
      onChange: (j, v) => store.set({ [tKey(part())]: replaced(store.state[tKey(part())], j, v) }),
    });
    const actions = scope.element(areas.controls, 'div', 'ib-rh-actions');
    const translateButton = button(scope, actions, '', () => {
      const t = store.state[tKey(part())];
      store.set({ [tKey(part())]: [Math.min(t[0] + 5, T_RANGE.max), t[1], t[2]] });
    }, s.translateLabel);
    const rotateButton = button(scope, actions, '', () => store.set({ lowerArmA: replaced(store.state.lowerArmA, 0, wrapDegrees(store.state.lowerArmA[0] - 90)), part: 'lowerArm' }), s.rotateLabel);
    button(scope, actions, s.reset, () => store.set(ZERO_POSE), s.resetLabel);

    // ---- Side: joint sliders and the out-of-place line --------------------------------------------
    viewTitle(areas.side, s.jointsTitle);
    const joints = scope.element(areas.side, 'div', 'ib-rh-joints');
    const sliders = PARTS.flatMap((p) =>
      (['y', 'z'] as const).map((axis, j) =>
        new Slider(scope, joints, {
          tex: `${axis === 'y' ? '\\theta' : '\\varphi'}_{\\text{${s[`sub.${p}`]}}}`,
          label: fill(s[`joint.${axis}`], { part: partName(p) }),
          min: -180,
          max: 180,
          step: 1,
          digits: 0,
          value: store.state[aKey(p)][j],
          onInput: (v) => store.set({ [aKey(p)]: replaced(store.state[aKey(p)], j, v), part: p }),
        }),
      ),
    );
    const status = statusLine(scope, areas.side, 'ib-rh-status');
    scope.element(areas.side, 'p', 'ib-rh-legend').textContent = s.ghostLegend;

    // ---- Formula: every part's L and W ---------------------------------------------------------------
    viewTitle(areas.formula, s.matricesTitle);
    const grid = scope.element(areas.formula, 'div', 'ib-rh-matrices');
    const boxes = PARTS.map((p) => {
      const box = scope.element(grid, 'div', 'ib-rh-part');
      box.dataset.part = p;
      box.style.setProperty('--ib-rh-color', theme.hammerParts[p]);
      const sub = `\\text{${s[`sub.${p}`]}}`;
      const tex = `L_{${sub}} = ${texAffine(`${p}L`, 4)} \\quad W_{${sub}} = ${texAffine(`${p}W`, 4)}`;
      return { box, formula: new Formula(scope, box, tex, [...affineCells(`${p}L`, 4), ...affineCells(`${p}W`, 4)], { label: fill(s.matricesLabel, { part: partName(p) }), widest: '−00.00' }) };
    });
    const captionText = scope.element(areas.caption, 'p');

    // ---- Linking -------------------------------------------------------------------------------------
    // Every part's L and W and the fields (style, layout and paint of 96 cells) follow a drag every sixth
    // move (10 a second at 60 fps: a table of 96 numbers is not read faster) and at its end; the 3D view
    // follows every move.
    const numbers = new GestureThrottle(() => {
      PARTS.forEach((p, i) => {
        setAffine(boxes[i].formula, `${p}L`, pose.locals.get(p)!);
        setAffine(boxes[i].formula, `${p}W`, pose.worlds.get(p)!);
      });
      tFields.set(store.state[tKey(part())]);
    }, 6);

    store.watch(['rel', ...POSE_FIELDS], (st) => {
      for (const p of PARTS) {
        moves[p].t = st[tKey(p)];
        moves[p].angles = st[aKey(p)];
      }
      partsPoseInto(pose, graph, moves, st.rel as RelativeTo);
      for (const p of PARTS) {
        solids.setWorld(p, pose.worlds.get(p)!);
        ghosts.setWorld(p, pose.attached.get(p)!);
      }
      const out = pose.outOfPlace;
      ghosts.visible = out.length > 0;
      const statusText = out.length ? fill(s.detached, { parts: out.map((p) => partName(p as Part)).join(', ') }) : s.detachedNone;
      if (status.textContent !== statusText) status.textContent = statusText;
      status.classList.toggle('ib-warning', out.length > 0);
      PARTS.forEach((p, i) => boxes[i].box.classList.toggle('ib-rh-out', out.includes(p)));
      sliders.forEach((slider, k) => slider.set(st[aKey(PARTS[k >> 1])][k & 1]));
      view.invalidate();
    });
    store.watch(['rel', 'part'], (st) => {
      const origin = st.rel === 'origin';
      setRichText(translateButton, fill(origin ? s.translateOrigin : s.translateParent, { part: partName(part()) }));
      setRichText(rotateButton, origin ? s.rotateOrigin : s.rotateParent);
      setRichText(captionText, origin ? s.captionOrigin : s.captionParent);
      PARTS.forEach((p, i) => boxes[i].box.classList.toggle('ib-rh-selected', p === st.part));
      partChoice.set(part());
    });
    store.watch(null, () => numbers.request());

    return {
      actions: { resetView: () => view.resetView() },
      probe: () => ({
        rel: store.state.rel,
        solid: Object.fromEntries(PARTS.map((p) => [p, solids.drawnMatrix(p)])),
        ghost: Object.fromEntries(PARTS.map((p) => [p, ghosts.drawnMatrix(p)])),
        ghostVisible: ghosts.root.visible,
        local: Object.fromEntries(PARTS.map((p) => [p, pose.locals.get(p)!.map((row) => row.slice())])),
        outOfPlace: pose.outOfPlace.slice(),
        camera: view.camera.position.toArray(),
      }),
    };
  },
});
