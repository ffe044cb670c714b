import { AxesHelper, type LineBasicMaterial } from 'three';
import {
  ROBOT_HAMMER_PARTS,
  findNode,
  identity,
  nodesOf,
  poseText,
  robotHammer,
  setNodePose,
  translationInto,
  traversalStep,
  worldTransformsInto,
  type ComposeOrder,
  type Matrix,
  type RobotHammerPart,
  type SceneNode,
} from '../../core';
import { toThreeMatrix4 } from '../../render/matrix';
import { shownSphereInto } from '../../render/figure-bounds';
import { PartMeshes } from '../../render/parts';
import { boundCheckbox, boundSlider } from '../../ui/bound-controls';
import { CodeListing } from '../../ui/code-listing';
import { button, setRichText } from '../../ui/controls';
import { studioView } from '../../ui/figure-view';
import { fill } from '../../ui/i18n';
import { Label } from '../../ui/labels';
import { viewTitle, widgetFrame } from '../../ui/layout';
import { StepPlayer } from '../../ui/step-player';
import { FormulaSlot, affineCells, setAffine, texAffine } from '../../ui/live-formula';
import { defineWidget } from '../types';
import { say, spokenNumber } from '../../ui/spoken';
import { EVENTS, STEP_COUNT, schema } from './schema';
import { STRINGS } from './strings';
import './style.css';

/**
 * The robot hammer's scene graph drawn the way the slide's `renderMesh` does it: a traversal stepper over
 * the core's events (push, draw, pop; src/core/scene-graph.ts), the matrix stack, the code line, the tree,
 * and the 3D view where each part lights up when it is drawn. The slide's order (local · parent) is a
 * toggle: its parts are drawn where that order puts them, over faint ghosts of where they belong.
 */

/** The slide's code, exactly as in the lecture notes (line 9 lacks the index, line 11 has the row-vector order). */
const SLIDE_CODE = [
  'void renderMesh(Matrix transform, Mesh mesh)',
  '{',
  '    // here call glDrawElements/glDrawArrays and send transform matrix to MVP uniform',
  '    mesh->draw(transform);',
  '',
  '    // now render all the sub-meshes, then will be transformed relative to current mesh',
  '    for (int i=0; i<mesh->subMeshCount(); i++)',
  '    {',
  '        Matrix subMeshTransform = mesh->getSubMeshTransform(i);',
  '        Mesh subMesh = mesh->getSubMesh();',
  '',
  '        renderMesh(subMeshTransform * transform, subMesh);',
  '    }',
  '}',
] as const;
const FIXED_CODE = SLIDE_CODE.map((line, i) =>
  i === 9 ? '        Mesh subMesh = mesh->getSubMesh(i);' : i === 11 ? '        renderMesh(transform * subMeshTransform, subMesh);' : line,
);
const CHANGED = new Set([9, 11]);
const LINE = { enter: 0, draw: 3, call: 11, exit: 13 } as const;

export default defineWidget({
  schema,
  describe(st, lang) {
    return say(STRINGS, lang, st.slide ? 'stateSlide' : 'state', { i: st.step + 1, n: STEP_COUNT, x: spokenNumber(st.baseX) });
  },
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'scene-graph', STRINGS, ['controls', 'main', 'side', 'formula', 'caption']);
    const partName = (n: string) => s[`part.${n as RobotHammerPart}`];
    const sub = (n: string) => `L_{\\text{${s[`sub.${n as RobotHammerPart}`]}}}`;

    // ---- The graph and its world matrices (both orders, allocation-free per update) -------------
    const root: SceneNode = robotHammer();
    const base = findNode(root, 'base')!;
    const correct = new Map<string, Matrix>();
    const slideWorlds = new Map<string, Matrix>();
    const translate = [0, 0, 0];
    // Filled now, then kept by the baseX watcher: a step set between a paced mount and its start makes the step
    // player draw at the start, before that watcher has run (a soak found it: correct.get() was undefined).
    worldTransformsInto(correct, root);
    worldTransformsInto(slideWorlds, root, { order: 'local-parent' });

    // ---- 3D view -------------------------------------------------------------------------------
    const view = studioView(ctx, areas.main, s.viewTitle, s.viewLabel, [6.5, 5.2, 8.6], [2, 2.3, 0], 14);
    const ghosts = new PartMeshes(view, root, { colors: theme.hammerParts, ghost: true });
    const solids = new PartMeshes(view, root, { colors: theme.hammerParts, highlight: theme.highlight });
    view.frameFigure((out) => shownSphereInto(out, [solids.root, ghosts.root])); // the opening camera frames the parts
    const axes = view.scope.object(new AxesHelper(1.2));
    // The frame on top of the stack shows through the parts (it sits inside them).
    (axes.material as LineBasicMaterial).depthTest = false;
    axes.matrixAutoUpdate = false;
    axes.renderOrder = 8;
    view.scene.add(axes);
    const partLabel = new Label(view, '', { color: theme.text, offset: [12, -12] });
    const labelAt = [0, 0, 0];

    // ---- Side: the tree and the code ---------------------------------------------------------------
    viewTitle(areas.side, s.treeTitle);
    const tree = scope.element(areas.side, 'ul', 'ib-sg-tree');
    tree.setAttribute('aria-label', s.treeLabel);
    const treeRows = new Map<string, { li: HTMLLIElement; status: HTMLElement; local: HTMLElement }>();
    let parentList: HTMLElement = tree;
    for (const node of nodesOf(root)) {
      const li = scope.element(parentList, 'li', 'ib-sg-node');
      li.dataset.node = node.name;
      const row = scope.element(li, 'div', 'ib-sg-row');
      scope.element(row, 'span', 'ib-sg-swatch').style.background = theme.hammerParts[node.name as RobotHammerPart];
      scope.element(row, 'span', 'ib-sg-name').textContent = partName(node.name);
      treeRows.set(node.name, { li, local: scope.element(row, 'span', 'ib-sg-local'), status: scope.element(row, 'span', 'ib-sg-status') });
      if (node.children.length) parentList = scope.element(li, 'ul');
    }
    const code = new CodeListing(scope, areas.side, { title: s.codeTitleFixed, label: s.codeLabel, lines: FIXED_CODE });

    // ---- Formula area: the matrix stack ------------------------------------------------------------
    viewTitle(areas.formula, s.stackTitle);
    const stackHost = scope.element(areas.formula, 'div', 'ib-sg-stack');
    stackHost.setAttribute('aria-label', s.stackLabel);
    stackHost.setAttribute('role', 'group'); // one formula, not a list of items
    const stackFormula = new FormulaSlot(scope, stackHost, { label: s.stackLabel, widest: '−0.00' });
    /** TeX of the product a frame holds: L_base L_lower … (or reversed in the slide's order). */
    const productOf = (names: readonly string[], order: ComposeOrder) => (order === 'parent-local' ? names : [...names].reverse()).map(sub).join('\\,');
    const stackTex = (names: readonly string[], order: ComposeOrder) => {
      const frames = names.map((_, i) => `\\begin{array}{c} ${productOf(names.slice(0, i + 1), order)}${i === names.length - 1 ? `\\ (\\text{${s.top}})` : ''} \\\\ ${texAffine(`m${i}`, 4)} \\end{array}`);
      return { tex: [`\\begin{array}{c} \\text{${s.world}} \\\\ I \\end{array}`, ...frames].join('\\;\\Big|\\;'), cells: names.flatMap((_, i) => affineCells(`m${i}`, 4)) };
    };

    // ---- Controls: the steps are the start and the traversal's events ------------------------------
    const captions = (slide: boolean) =>
      [s['step.start']].concat(EVENTS.map((e) => fill(s[`step.${e.kind}`], { part: partName(e.node), product: productOf(e.stack.map((f) => f.node), slide ? 'local-parent' : 'parent-local') })));
    const steps = new StepPlayer(scope, areas.controls, {
      ...ctx, // its store, testMode, reducedMotion and lang
      steps: captions(store.state.slide).map((caption, i) => ({ id: i === 0 ? 'start' : `${EVENTS[i - 1].kind}-${EVENTS[i - 1].node}`, caption })),
      label: s.stepsLabel,
      field: 'step',
      onPosition: draw,
    });
    const row = scope.element(areas.controls, 'div', 'ib-sg-controls');
    boundCheckbox(ctx, row, 'slide', s.slideOrder);
    boundSlider(ctx, row, 'baseX', { tex: 'x_{\\text{base}}', label: s.baseX, min: -4, max: 6, step: 0.1, digits: 1 });
    button(scope, row, s.reset, ctx.reset, s.resetLabel);
    // The caption, or (in the slide's order) what goes wrong: one paragraph, so the layout keeps its size.
    const captionText = scope.element(areas.caption, 'p');

    // ---- Drawing the current step --------------------------------------------------------------
    const startMatrix = identity(4);
    let at = traversalStep(EVENTS, store.state.step);

    function draw(): void {
      at = traversalStep(EVENTS, steps.displayed);
      const { event, stack, drawn, lit } = at;
      const order: ComposeOrder = store.state.slide ? 'local-parent' : 'parent-local';
      const worlds = store.state.slide ? slideWorlds : correct;
      for (const name of ROBOT_HAMMER_PARTS) {
        solids.setVisible(name, drawn.includes(name));
        solids.setWorld(name, worlds.get(name)!);
        ghosts.setWorld(name, correct.get(name)!);
      }
      solids.setHighlight(lit);
      // The frame on top of the stack, as axes.
      toThreeMatrix4(axes.matrix, stack.length ? worlds.get(stack[stack.length - 1])! : startMatrix);
      axes.matrixWorldNeedsUpdate = true;
      const labelled = lit ?? (event?.kind === 'push' ? event.node : null);
      partLabel.visible = labelled !== null;
      if (labelled) {
        partLabel.setPosition(translationInto(labelAt, worlds.get(labelled)!));
        partLabel.element.textContent = partName(labelled);
      }
      // The stack: rebuilt when its frames change, numbers set in place.
      const formula = stackFormula.show(`${order}|${stack.join(',')}`, () => stackTex(stack, order));
      stack.forEach((n, k) => setAffine(formula, `m${k}`, worlds.get(n)!));
      // The tree: current node, nodes on the stack, drawn nodes.
      for (const [name, r] of treeRows) {
        r.li.classList.toggle('ib-sg-current', event?.node === name);
        r.li.classList.toggle('ib-sg-onstack', stack.includes(name));
        r.li.classList.toggle('ib-sg-drawn', drawn.includes(name));
        const status = stack.includes(name) ? s.onStack : drawn.includes(name) ? s.drawn : '';
        if (r.status.textContent !== status) r.status.textContent = status;
      }
      // The code line: entering renderMesh (the root's call or a sub-mesh's), drawing, returning.
      code.highlight(!event ? -1 : event.kind === 'draw' ? LINE.draw : event.kind === 'pop' ? LINE.exit : event.node === root.name ? LINE.enter : LINE.call);
      view.invalidate();
    }

    // ---- Linking -------------------------------------------------------------------------------
    store.watch(['baseX'], (st) => {
      translate[0] = st.baseX;
      setNodePose(base, { translate });
      worldTransformsInto(correct, root);
      worldTransformsInto(slideWorlds, root, { order: 'local-parent' });
      for (const node of nodesOf(root)) treeRows.get(node.name)!.local.textContent = `L = ${poseText(node)}`;
    });
    store.watch(['slide'], (st) => {
      // The push captions name the product in the order chosen.
      steps.setCaptions(captions(st.slide));
      code.setTitle(st.slide ? s.codeTitleSlide : s.codeTitleFixed);
      code.setLines(st.slide ? SLIDE_CODE : FIXED_CODE, st.slide ? new Set() : CHANGED, s.changedMark);
      // The code panel needs its height for the code: its note goes into the caption line.
      setRichText(captionText, st.slide ? `${s.wrong} ${s.codeNoteSlide}` : `${s.caption} ${s.codeNoteFixed}`);
      captionText.classList.toggle('ib-warning', st.slide);
    });
    store.watch(['baseX', 'slide'], draw);

    return {
      actions: steps.actions,
      probe: () => ({
        step: Math.min(Math.max(Math.round(steps.displayed), 0), STEP_COUNT - 1),
        kind: at.event?.kind ?? 'start',
        node: at.event?.node ?? null,
        depth: at.event?.depth ?? 0,
        stack: at.stack,
        lit: at.lit,
        drawn: at.drawn,
        codeLine: code.highlighted[0] ?? -1,
        solid: Object.fromEntries(ROBOT_HAMMER_PARTS.map((n) => [n, solids.drawnMatrix(n)])),
        ghost: Object.fromEntries(ROBOT_HAMMER_PARTS.map((n) => [n, ghosts.drawnMatrix(n)])),
        camera: view.camera.position.toArray(),
      }),
    };
  },
});
