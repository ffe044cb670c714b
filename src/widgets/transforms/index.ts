import {
  applyToPointInto,
  awayFromZero,
  centreTranslationInto,
  consistentObjects,
  cornerScaleInto,
  identity,
  placeInto,
  replaced,
  robotHammerObjects,
  roundTo,
  sceneNode,
  translationInto,
  type TransformOrder,
} from '../../core';
import { shownSphereInto } from '../../render/figure-bounds';
import { PartMeshes } from '../../render/parts';
import type { Scope } from '../../render/scope';
import { boundChoice } from '../../ui/bound-controls';
import { button, choice, setRichText } from '../../ui/controls';
import { Formula } from '../../ui/formula';
import { GestureThrottle } from '../../ui/gesture-throttle';
import { HandleLayer } from '../../ui/handles';
import { studioView } from '../../ui/figure-view';
import { fill } from '../../ui/i18n';
import { viewTitle, widgetFrame } from '../../ui/layout';
import { FormulaSlot, affineCells, setAffine, texAffine } from '../../ui/live-formula';
import { texCell } from '../../ui/tex';
import { vectorFields } from '../../ui/vector-fields';
import { defineWidget } from '../types';
import { say, spokenPoint } from '../../ui/spoken';
import { KINDS, MAX_OBJECTS, MIN_SCALE, START, schema, type Kind } from './schema';
import { STRINGS } from './strings';
import './style.css';

/**
 * Modeling with transformations: a list of elementary objects (unit box, cylinder and sphere, centred
 * at their origin), each placed by M = T·R·S or, with the order swapped, R·T·S (src/core/model-world.ts).
 * State: the objects' kinds and, in parallel lists, their translations, rotations (degrees, Euler x, y, z
 * with R = Rx·Ry·Rz) and scales; the order; the selected object.
 */

const AXES = ['x', 'y', 'z'] as const;

const HALF = [0.5, 0.5, 0.5];
const ONES = [1, 1, 1];
const ZERO = [0, 0, 0];
/** A dragged coordinate as kept in the state: 3 decimals, within ±20. */
const kept = (x: number) => Math.min(20, Math.max(-20, roundTo(x, 3)));

export default defineWidget({
  schema,
  describe(st, lang) {
    const s = STRINGS[lang];
    const objects = st.kinds.map((k, i) => say(STRINGS, lang, 'stateObject', { kind: s[`kind.${k}`], i: i + 1, t: spokenPoint(st.t[i]), r: spokenPoint(st.r[i], 1), s: spokenPoint(st.s[i]) })).join('; ');
    return say(STRINGS, lang, 'state', { n: st.kinds.length, objects, order: st.order, sel: st.sel + 1 });
  },
  normalize: (st) => consistentObjects(st, MIN_SCALE),
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'transforms', STRINGS, ['controls', 'main', 'side', 'formula', 'caption']);
    const kindName = (k: string) => s[`kind.${k as Kind}`];
    const colorOf = (i: number) => theme.controlPoints[i % theme.controlPoints.length];

    // ---- Matrices (allocation-free per update) -----------------------------------------------------
    const matrices = Array.from({ length: MAX_OBJECTS }, () => identity(4));
    const others = Array.from({ length: MAX_OBJECTS }, () => identity(4));
    const rotation = identity(4);
    const point = [0, 0, 0];
    const scratch = [0, 0, 0];

    // ---- 3D view: every slot holds one mesh of each kind, the object's kind is the visible one ---------
    const view = studioView(ctx, areas.main, s.viewTitle, s.viewLabel, [1.8, 5.2, 10], [0.5, 1.9, 0], 16);
    const slotName = (i: number, k: Kind) => `${i}:${k}`;
    const graph = sceneNode({
      name: 'model',
      children: Array.from({ length: MAX_OBJECTS }, (_, i) => KINDS.map((k) => sceneNode({ name: slotName(i, k), shapes: [{ kind: k, size: [1, 1, 1], center: [0, 0, 0] }] }))).flat(),
    });
    const colors = Object.fromEntries(Array.from({ length: MAX_OBJECTS }, (_, i) => KINDS.map((k) => [slotName(i, k), colorOf(i)])).flat());
    const ghosts = new PartMeshes(view, graph, { colors, ghost: true });
    const solids = new PartMeshes(view, graph, { colors });
    view.frameFigure((out) => shownSphereInto(out, [solids.root, ghosts.root])); // the opening camera frames the parts

    const handles = new HandleLayer(view, theme);
    const centres = Array.from({ length: MAX_OBJECTS }, (_, i) => {
      const at = [0, 0, 0];
      return handles.add({
        name: `object-${i}`,
        label: '',
        color: colorOf(i),
        get: () => translationInto(at, matrices[i]),
        set: (q) => store.set({ t: replaced(store.state.t, i, centreTranslationInto(scratch, store.state.order as TransformOrder, store.state.r[i], q).map(kept)), sel: i }),
        onDragChange: (dragging) => {
          if (dragging && store.state.sel !== i) store.set({ sel: i });
        },
      });
    });
    // The corner (½, ½, ½) of the selected unit object: dragging it sets the scale.
    const corner = handles.add({
      name: 'scale',
      label: '',
      color: theme.text,
      hollow: true,
      layer: 2,
      get: () => applyToPointInto(point, matrices[store.state.sel], HALF),
      set: (q) => {
        const { s: scales, t, r, order, sel } = store.state;
        store.set({ s: replaced(scales, sel, cornerScaleInto(scratch, order as TransformOrder, t[sel], r[sel], q).map((x) => awayFromZero(kept(x), MIN_SCALE))) });
      },
    });

    // ---- Controls -------------------------------------------------------------------------------------
    boundChoice(ctx, areas.controls, 'order', { legend: s.orderLegend, values: ['TRS', 'RTS'], labels: { TRS: s['order.TRS'], RTS: s['order.RTS'] } });
    const kindChoice = choice<Kind>(scope, areas.controls, s.kindLegend, KINDS.map((k) => ({ value: k, label: kindName(k) })), store.state.kinds[store.state.sel] as Kind, (k) =>
      store.set({ kinds: replaced(store.state.kinds, store.state.sel, k) }),
    );
    const edit = scope.element(areas.controls, 'div', 'ib-tf-fields');
    const fieldGroup = (key: 't' | 'r' | 's', tex: string, range: [number, number], step: number) =>
      vectorFields(scope, edit, {
        tex,
        labels: AXES.map((axis) => s[`${key}.${axis}`]),
        min: range[0],
        max: range[1],
        step,
        value: store.state[key][store.state.sel],
        onChange: (j, v) => {
          const i = store.state.sel;
          if (key === 's' && v !== awayFromZero(v, MIN_SCALE)) ctx.notify([fill(s.tooSmall, { min: MIN_SCALE })]);
          store.set({ [key]: replaced(store.state[key], i, replaced(store.state[key][i], j, key === 's' ? awayFromZero(v, MIN_SCALE) : v)) });
        },
      });
    const fields = { t: fieldGroup('t', 't', [-20, 20], 0.1), r: fieldGroup('r', '\\theta', [-360, 360], 5), s: fieldGroup('s', 's', [-20, 20], 0.1) };
    const buttons = scope.element(areas.controls, 'div', 'ib-tf-buttons');
    for (const k of KINDS) button(scope, buttons, fill(s.add, { kind: kindName(k) }), () => addObject(k), fill(s.addLabel, { kind: kindName(k) }));
    button(scope, buttons, s.remove, () => removeSelected(), s.removeLabel);
    // A preset is a new figure: the opening camera (if the user has not moved it) frames it (View.frameFigure).
    button(scope, buttons, s.presetHammer, () => (store.set({ ...robotHammerObjects(), sel: 0 }), view.refitFigure()), s.presetHammerLabel);
    button(scope, buttons, s.presetStart, () => (store.set({ ...START, kinds: START.kinds.slice(), sel: 0 }), view.refitFigure()), s.presetStartLabel);

    function addObject(k: Kind): void {
      const st = store.state;
      if (st.kinds.length >= MAX_OBJECTS) return ctx.notify([fill(s.full, { n: MAX_OBJECTS })]);
      ctx.notify([]);
      store.set({ kinds: [...st.kinds, k], t: [...st.t, [0, 0.5, 1.5]], r: [...st.r, [0, 0, 0]], s: [...st.s, [1, 1, 1]], sel: st.kinds.length });
    }
    function removeSelected(): void {
      const st = store.state;
      if (st.kinds.length <= 1) return ctx.notify([s.last]);
      ctx.notify([]);
      const drop = <T>(list: readonly T[]) => list.filter((_, j) => j !== st.sel);
      store.set({ kinds: drop(st.kinds), t: drop(st.t), r: drop(st.r), s: drop(st.s), sel: Math.max(0, Math.min(st.sel, st.kinds.length - 2)) });
    }

    // ---- Side: the objects and their matrices (rebuilt only when the list of kinds changes) -------------
    viewTitle(areas.side, s.listTitle);
    const list = scope.element(areas.side, 'div', 'ib-tf-list');
    list.setAttribute('role', 'group');
    list.setAttribute('aria-label', s.listLabel);
    let listScope: Scope | null = null;
    let rows: { row: HTMLButtonElement; formula: Formula }[] = [];

    // ---- Formula: the selected object's factors ------------------------------------------------------
    viewTitle(areas.formula, s.factorsTitle);
    const factors = new FormulaSlot(scope, scope.element(areas.formula, 'div', 'ib-tf-factors'), { label: s.factorsLabel, widest: '−00.00' });
    const FACTOR_CELLS = ['t0', 't1', 't2', ...[0, 1, 2].flatMap((r) => [0, 1, 2].map((c) => `r${r}${c}`)), 's0', 's1', 's2', ...affineCells('m', 4)];
    const factorsTex = (st: { sel: number; order: string }) => {
      const T = `\\underbrace{\\begin{bmatrix} 1 & 0 & 0 & ${texCell('t0')} \\\\ 0 & 1 & 0 & ${texCell('t1')} \\\\ 0 & 0 & 1 & ${texCell('t2')} \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}}_{T}`;
      const R = `\\underbrace{\\begin{bmatrix} ${[0, 1, 2].map((r) => [0, 1, 2].map((c) => texCell(`r${r}${c}`)).join(' & ') + ' & 0').join(' \\\\ ')} \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}}_{R}`;
      const S = `\\underbrace{\\begin{bmatrix} ${texCell('s0')} & 0 & 0 & 0 \\\\ 0 & ${texCell('s1')} & 0 & 0 \\\\ 0 & 0 & ${texCell('s2')} & 0 \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}}_{S}`;
      const product = st.order === 'TRS' ? `${T}${R}${S}` : `${R}${T}${S}`;
      const tex = `M_{${st.sel + 1}} = ${st.order === 'TRS' ? 'T\\,R\\,S' : 'R\\,T\\,S'} = ${product} = ${texAffine('m', 4)}`;
      return { tex, cells: FACTOR_CELLS };
    };
    const captionText = scope.element(areas.caption, 'p');

    // ---- Linking --------------------------------------------------------------------------------------
    // The matrices' numbers and the fields (style, layout and paint of many cells) follow a drag every
    // third move and at its end; the 3D view follows every move.
    const numbers = new GestureThrottle(() => {
      const st = store.state;
      const sel = st.sel;
      for (let i = 0; i < st.kinds.length; i++) setAffine(rows[i].formula, `o${i}`, matrices[i]);
      // The factors of the selected object (typeset again when the selection or the order changes).
      const f = factors.show(`${sel}|${st.order}`, () => factorsTex(st));
      placeInto(rotation, 'TRS', ZERO, st.r[sel], ONES);
      for (let j = 0; j < 3; j++) {
        f.set(`t${j}`, st.t[sel][j]);
        f.set(`s${j}`, st.s[sel][j]);
        for (let c = 0; c < 3; c++) f.set(`r${j}${c}`, rotation[j][c]);
      }
      setAffine(f, 'm', matrices[sel]);
      for (const key of ['t', 'r', 's'] as const) fields[key].set(st[key][sel]);
    });

    store.watch(['kinds'], (st) => {
      listScope?.dispose();
      const scoped = (listScope = scope.child());
      rows = st.kinds.map((k, i) => {
        const row = scoped.element(list, 'button', 'ib-tf-row');
        row.type = 'button';
        row.dataset.object = String(i);
        row.style.setProperty('--ib-tf-color', colorOf(i));
        scoped.listen(row, 'click', () => store.set({ sel: i }));
        // Named by its content (WCAG 2.5.3), whose formula says which object it is.
        const formula = new Formula(scoped, row, `\\text{${kindName(k)}}\\ M_{${i + 1}} = ${texAffine(`o${i}`, 4)}`, affineCells(`o${i}`, 4), { widest: '−00.00', label: fill(s.rowLabel, { i: i + 1, kind: kindName(k) }) });
        return { row, formula };
      });
      st.kinds.forEach((k, i) => centres[i].setLabel(fill(s.center, { kind: kindName(k), i: i + 1 })));
    });
    store.watch(['sel', 'kinds'], (st) => corner.setLabel(fill(s.corner, { kind: kindName(st.kinds[st.sel]), i: st.sel + 1 })));
    store.watch(['order'], (st) => {
      setRichText(captionText, st.order === 'TRS' ? s.captionTRS : s.captionRTS);
    });
    store.watch(null, (st) => {
      const n = st.kinds.length;
      for (let i = 0; i < MAX_OBJECTS; i++) {
        for (const k of KINDS) {
          const name = slotName(i, k);
          const shown = i < n && st.kinds[i] === k;
          solids.setVisible(name, shown);
          ghosts.setVisible(name, shown);
          if (!shown) continue;
          solids.setWorld(name, placeInto(matrices[i], st.order as TransformOrder, st.t[i], st.r[i], st.s[i]));
          ghosts.setWorld(name, placeInto(others[i], st.order === 'TRS' ? 'RTS' : 'TRS', st.t[i], st.r[i], st.s[i]));
        }
        centres[i].visible = i < n;
        if (i >= n) continue;
        const pressed = String(i === st.sel);
        // Attribute writes, even of the same value, invalidate style: only on a change of selection.
        if (rows[i].row.getAttribute('aria-pressed') !== pressed) {
          rows[i].row.classList.toggle('ib-tf-selected', i === st.sel);
          rows[i].row.setAttribute('aria-pressed', pressed);
        }
      }
      kindChoice.set(st.kinds[st.sel] as Kind);
      numbers.request();
      view.invalidate();
    });

    return {
      actions: { resetView: () => view.resetView() },
      probe: () => {
        const st = store.state;
        return {
          order: st.order,
          selected: st.sel,
          objects: st.kinds.map((k, i) => ({
            kind: k,
            drawn: solids.drawnMatrix(slotName(i, k as Kind)),
            other: ghosts.drawnMatrix(slotName(i, k as Kind)),
            visible: solids.group(slotName(i, k as Kind))!.visible,
          })),
          visibleMeshes: [...solids.root.children].filter((g) => g.name !== 'model' && g.visible).length,
          corner: applyToPointInto([0, 0, 0], matrices[st.sel], HALF),
          camera: view.camera.position.toArray(),
        };
      },
    };
  },
});
