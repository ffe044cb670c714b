import { BEZIER, B_SPLINE, boundingSphereInto, c1SeamNets, gridIsoLinesInto, netPolylinesInto, patchDerivative, patchGridInto, patchIsoCurveInto, patchNormal, patchPoint, patchSeam, samePoints, vec, type Matrix4 } from '../../core';
import type { Scope } from '../../render/scope';
import { GroundGrid } from '../../render/ground';
import { addStudioLights } from '../../render/parts';
import { Arrow, ArrowSet } from '../../render/marks';
import { SurfaceMesh } from '../../render/surface-mesh';
import { ThickLine } from '../../render/thick-line';
import { View } from '../../render/view';
import { boundCheckbox, boundChoice, boundSlider, boundVisible } from '../../ui/bound-controls';
import { button, setHidden, setRichText } from '../../ui/controls';
import { Formula, alignedFormula } from '../../ui/formula';
import { GestureThrottle } from '../../ui/gesture-throttle';
import { HandleLayer, type Handle, type KeyStep } from '../../ui/handles';
import { fill } from '../../ui/i18n';
import { Label } from '../../ui/labels';
import { caption, viewHost, widgetFrame } from '../../ui/layout';
import { texCell, texMatrix } from '../../ui/tex';
import type { StateOf } from '../schema';
import { defineWidget } from '../types';
import { say, spokenNumber, spokenPoint } from '../../ui/spoken';
import { schema } from './schema';
import { STRINGS } from './strings';
import './style.css';

/** Grid of the shaded surface: 33 × 33 vertices, iso-lines every 8 (u, v = 0, ¼, ½, ¾, 1). */
const GRID = 33;
const ISO_EVERY = 8;
const ISO_COUNT = (GRID - 1) / ISO_EVERY + 1;
/** Tangent arrows at a third of ∂Q/∂u, ∂Q/∂v: at a Bezier corner they reach the next control point. */
const TANGENT_SCALE = 1 / 3;
const NORMAL_LENGTH = 1.4;
/** How far the camera pans along x to frame both patches (the second one lies at x = 3…9). */
const FRAME_SHIFT = 3;
/** … and how much further back it steps. */
const FRAME_ZOOM = 1.45;
const KEY_STEPS: Readonly<Record<KeyStep, number>> = { normal: 0.01, coarse: 0.1, fine: 0.001 };

type SurfaceState = StateOf<typeof schema>;

/** The second patch's full net: the shared row (row 3 of the first), then its rows 4…6. */
function secondNet(st: Pick<SurfaceState, 'net' | 'net2'>): number[][] {
  return [...st.net.slice(12, 16), ...st.net2];
}

export default defineWidget({
  schema,
  describe(st, lang) {
    const s = STRINGS[lang];
    const q = patchPoint(st.basis === 'bezier' ? BEZIER : B_SPLINE, st.net, st.u, st.v);
    return say(STRINGS, lang, st.second ? 'stateSecond' : 'state', { basis: st.basis === 'bezier' ? s.bezier : s.bspline, u: spokenNumber(st.u), v: spokenNumber(st.v), q: spokenPoint(q), c1: st.c1 ? 'C¹' : 'C⁰' });
  },
  /** With both patches and C¹ on, the nets keep the seam C¹ (a link may carry nets that break it). */
  normalize(st, prev) {
    if (!st.c1 || !st.second) return st;
    const { net, net2 } = c1SeamNets(st.net, st.net2, st !== prev && prev.c1 && prev.second ? prev : null);
    return { ...st, net, net2 };
  },
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'surface', STRINGS, ['controls', 'main', 'side', 'caption']);
    // ∂/∂u in v0's colour, ∂/∂v in v1's, the seam in the cursor's.
    const { v0: uColor, v1: vColor } = theme.symbol;
    const seamColor = theme.cursor;

    // ---- 3D view ------------------------------------------------------------------------------------
    const view = new View(scope, ctx.stage, viewHost(areas.main, s.viewTitle), {
      kind: '3d',
      label: s.viewLabel,
      position: store.state.second ? [FRAME_SHIFT + 4.9 * FRAME_ZOOM, 0.8 + 11.3 * FRAME_ZOOM, 5 * FRAME_ZOOM] : [4.9, 12.1, 5],
      target: [FRAME_SHIFT * Number(store.state.second), 0.8, 0],
      wheelZoom: ctx.embed,
      background: theme.background,
    });
    addStudioLights(view);
    new GroundGrid(view, theme, 20, 1);
    // The opening camera frames the nets shown (the patches lie in their hulls) at every size.
    view.frameFigure((out) => boundingSphereInto(out, store.state.second ? [...store.state.net, ...store.state.net2] : store.state.net));

    /**
     * One patch: its shaded mesh, and where its polylines sit in the shared line buffers. The iso-lines along u
     * of both patches are one line object, along v another, both nets a third: three draw calls for the
     * lines whether one patch is shown or two (each polyline set has the same points per polyline).
     */
    interface PatchParts {
      mesh: SurfaceMesh;
      /** First number of this patch's iso-lines in isoUBuffer / isoVBuffer, of its net in netBuffer. */
      isoAt: number;
      netAt: number;
      /** Its net polylines: rows + 4 columns of 4 points. */
      netPolylines: number;
    }
    const isoWidth = theme.auxWidth - 0.5;
    const ISO_NUMBERS = 3 * GRID * ISO_COUNT;
    const makePatch = (color: string, rows: number, index: number): PatchParts => ({
      mesh: new SurfaceMesh(view, { nu: GRID, nv: GRID, color }),
      isoAt: index * ISO_NUMBERS,
      netAt: index * 3 * 4 * 8,
      netPolylines: rows + 4,
    });
    const patchA = makePatch(theme.surfaces[0], 4, 0);
    const patchB = makePatch(theme.surfaces[1], 3, 1);
    // Curves along u (v fixed) in u's colour, along v (u fixed) in v's.
    const isoU = new ThickLine(view, 2 * ISO_COUNT * (GRID - 1) + 1, { color: uColor, width: isoWidth, opacity: 0.85, renderOrder: 3 });
    const isoV = new ThickLine(view, 2 * ISO_COUNT * (GRID - 1) + 1, { color: vColor, width: isoWidth, opacity: 0.85, renderOrder: 3 });
    const netLines = new ThickLine(view, 15 * 3 + 1, { color: theme.symbol.control, width: 1.5, opacity: 0.9, renderOrder: 4 });
    const seamLine = new ThickLine(view, GRID, { color: seamColor, width: theme.curveWidth, renderOrder: 6 });
    const isoCursorU = new ThickLine(view, GRID, { color: uColor, width: theme.curveWidth - 0.5, renderOrder: 5 });
    const isoCursorV = new ThickLine(view, GRID, { color: vColor, width: theme.curveWidth - 0.5, renderOrder: 5 });
    // ∂Q/∂u, ∂Q/∂v and the normal at the cursor: one set, two draw calls (three Arrows were six, each move).
    const cursorArrows = new ArrowSet(view, 3, [uColor, vColor, theme.symbol.N], theme.auxWidth + 1);
    // The one-sided derivatives across the seam may point into the other patch: drawn over it.
    const seamArrowA = new Arrow(view, uColor, theme.auxWidth + 1, 13, { onTop: true });
    const seamArrowB = new Arrow(view, seamColor, theme.auxWidth + 1, 13, { onTop: true });
    const labelU = new Label(view, '\\tfrac13 \\partial\\mathbf{Q}/\\partial u', { color: uColor, offset: [10, -12] });
    const labelV = new Label(view, '\\tfrac13 \\partial\\mathbf{Q}/\\partial v', { color: vColor, offset: [10, -12] });
    const labelN = new Label(view, '\\mathbf{n}', { color: theme.symbol.N, offset: [10, -10] });
    const labelQ = new Label(view, '\\mathbf{Q}(u, v)', { color: theme.symbol.q, offset: [-16, 20], className: 'ib-label-end' });

    // ---- Buffers and scratch (allocated once) ---------------------------------------------------------
    const isoUBuffer = new Float32Array(2 * 3 * GRID * ISO_COUNT);
    const isoVBuffer = new Float32Array(2 * 3 * GRID * ISO_COUNT);
    const isoBuffer = new Float32Array(3 * GRID);
    const netBuffer = new Float32Array(3 * 4 * (8 + 7));
    const q = [0, 0, 0];
    const du = [0, 0, 0];
    const dv = [0, 0, 0];
    const n = [0, 0, 1];
    const tip = [0, 0, 0];
    const seamA = [0, 0, 0];
    const seamB = [0, 0, 0];
    const seamDA = [0, 0, 0];
    const seamDB = [0, 0, 0];
    const cursor = [0, 0];
    /** The formula's live vectors by cell prefix (built once: update runs per drag move). */
    const liveVectors = [['q', q], ['du', du], ['dv', dv], ['n', n]] as const;
    let seamReport = { position: 0, derivative: 0 };
    /** Vertices without a tangent plane of their own, per patch (each patch is redrawn only when its net changes). */
    let degenerateA = 0;
    let degenerateB = 0;
    let degenerate = 0;

    // ---- Controls -----------------------------------------------------------------------------------
    boundChoice(ctx, areas.controls, 'basis', { legend: s.basisLegend, values: ['bezier', 'bspline'], labels: s });
    boundSlider(ctx, areas.controls, 'u', { tex: 'u', label: s.uLabel, min: 0, max: 1, step: 0.001, digits: 3 });
    boundSlider(ctx, areas.controls, 'v', { tex: 'v', label: s.vLabel, min: 0, max: 1, step: 0.001, digits: 3 });
    boundCheckbox(ctx, areas.controls, 'controlNet', s.controlNet);
    boundCheckbox(ctx, areas.controls, 'second', s.second);
    const c1Toggle = boundCheckbox(ctx, areas.controls, 'c1', s.c1);
    button(scope, areas.controls, s.reset, ctx.reset, s.resetLabel);
    const { warning } = caption(areas.caption, s.caption);

    // ---- Handles: P00…P33, then P40…P63, then the cursor --------------------------------------------
    const handles = new HandleLayer(view, theme);
    const netHandles: Handle[] = [];
    /** Move point k of the joined net (0…15 the first patch, 16…27 rows 4…6); normalize keeps C¹ when it is on. */
    const movePoint = (k: number, p: number[]) =>
      store.set(k < 16 ? { net: store.state.net.map((x, i) => (i === k ? p : x)) } : { net2: store.state.net2.map((x, i) => (i === k - 16 ? p : x)) });
    for (let k = 0; k < 28; k++) {
      const i = Math.floor(k / 4), j = k % 4;
      netHandles.push(
        handles.add({
          name: `P${i}${j}`,
          label: fill(s.point, { i, j }),
          color: theme.controlPoints[i % theme.controlPoints.length],
          get: () => (k < 16 ? store.state.net[k] : store.state.net2[k - 16]),
          set: (p) => movePoint(k, p),
        }),
      );
    }
    const nudgeCursor = (dx: number, dy: number, step: KeyStep) => {
      const d = KEY_STEPS[step];
      const clamp = (x: number) => Math.min(1, Math.max(0, Number(x.toFixed(3))));
      store.set({ u: clamp(store.state.u + dx * d), v: clamp(store.state.v + dy * d) });
    };
    handles.add({
      name: 'uv',
      label: s.cursor,
      color: theme.symbol.q,
      layer: 3,
      get: () => q,
      // The dragged point lies on the ray from the camera through the pointer: the surface under it gives (u, v).
      set: (p) => {
        if (patchA.mesh.pick(p, cursor)) store.set({ u: Number(cursor[0].toFixed(4)), v: Number(cursor[1].toFixed(4)) });
      },
      nudge: nudgeCursor,
    });

    // ---- Side panel: the formula with live numbers ------------------------------------------------------
    let formulaScope: Scope = scope.child();
    let formula!: Formula;
    const formulaHost = scope.element(areas.side, 'div', 'ib-surface-formula');
    const seamHost = scope.element(areas.side, 'div', 'ib-surface-seam');
    const texVec = (name: string) => `\\begin{bmatrix} ${texCell(`${name}x`)} & ${texCell(`${name}y`)} & ${texCell(`${name}z`)} \\end{bmatrix}`;
    const CELLS = ['u', 'v', ...['q', 'du', 'dv', 'n'].flatMap((c) => [`${c}x`, `${c}y`, `${c}z`])];
    function buildFormula(basis: string): void {
      formulaScope.dispose();
      formulaScope = scope.child();
      const M = basis === 'bezier' ? BEZIER : B_SPLINE;
      const name = basis === 'bezier' ? 'M_B' : 'M_{BS}';
      formula = alignedFormula(formulaScope, formulaHost, CELLS, { label: s.formulaLabel }, [
        `\\mathbf{Q}(u, v) &= U \\cdot ${name} \\cdot G \\cdot ${name}^T \\cdot V^T, \\quad G = [P_{ij}]_{i, j = 0}^{3} \\\\[2pt]`,
        `U &= \\begin{bmatrix} u^3 & u^2 & u & 1 \\end{bmatrix}, \\quad V = \\begin{bmatrix} v^3 & v^2 & v & 1 \\end{bmatrix} \\\\[2pt]`,
        `${name} &= ${texMatrix(M)} \\\\[4pt]`,
        `u &= ${texCell('u', 0, 3)}, \\quad v = ${texCell('v', 0, 3)} \\\\[2pt]`,
        `\\mathbf{Q}(u, v) &= ${texVec('q')} \\\\[2pt]`,
        `\\partial\\mathbf{Q}/\\partial u &= \\tfrac{dU}{du} \\cdot ${name} \\cdot G \\cdot ${name}^T \\cdot V^T = ${texVec('du')} \\\\[2pt]`,
        `\\partial\\mathbf{Q}/\\partial v &= U \\cdot ${name} \\cdot G \\cdot ${name}^T \\cdot \\tfrac{dV^T}{dv} = ${texVec('dv')} \\\\[2pt]`,
        `\\mathbf{n} &= \\frac{\\partial\\mathbf{Q}/\\partial u \\times \\partial\\mathbf{Q}/\\partial v}{\\left|\\partial\\mathbf{Q}/\\partial u \\times \\partial\\mathbf{Q}/\\partial v\\right|} = ${texVec('n')}`,
      ]);
    }
    const seamFormula = new Formula(
      scope,
      seamHost,
      `\\begin{aligned} \\max_v \\left|\\mathbf{Q}_1(1, v) - \\mathbf{Q}_2(0, v)\\right| &= ${texCell('gap', 0, 3)} \\\\ \\max_v \\left|\\tfrac{\\partial\\mathbf{Q}_1}{\\partial u}(1, v) - \\tfrac{\\partial\\mathbf{Q}_2}{\\partial u}(0, v)\\right| &= ${texCell('kink', 0, 3)} \\end{aligned}`,
      ['gap', 'kink'],
      { label: s.seamLabel },
    );

    // ---- Drawing ------------------------------------------------------------------------------------
    /** The patch's mesh, and its iso-lines and net into the shared line buffers (uploaded by drawLines). */
    function drawPatch(parts: PatchParts, M: Matrix4, net: readonly (readonly number[])[], firstRow: number): number {
      const bad = patchGridInto(parts.mesh.positions, parts.mesh.normals, M, net, GRID, GRID);
      parts.mesh.update();
      gridIsoLinesInto(isoUBuffer, isoVBuffer, parts.mesh.positions, GRID, ISO_EVERY, parts.isoAt);
      // The control net: its rows, then its columns (the second patch's row 0 is drawn with the first patch).
      netPolylinesInto(netBuffer, net, firstRow === 0 ? 0 : 1, parts.netAt);
      return bad;
    }

    let hasNormal = true;
    // The formula's numbers (Q, its derivatives and normal at the cursor) are text: under a drag every third
    // move and its end; the view follows every move. liveVectors hold the values of the last update.
    const numbers = new GestureThrottle(() => {
      const st = store.state;
      formula.set('u', st.u, 3);
      formula.set('v', st.v, 3);
      for (const [name, value] of liveVectors) {
        formula.set(`${name}x`, value[0]);
        formula.set(`${name}y`, value[1]);
        formula.set(`${name}z`, value[2]);
      }
      if (!hasNormal) for (const c of ['nx', 'ny', 'nz']) formula.setText(c, '—');
    });
    /** The second patch's joined net (rebuilt with the patches, read by the cursor's seam arrows). */
    let net2: number[][] = [];
    const PATCHES = ['net', 'net2', 'second', 'basis'] as const;
    store.watch(['basis'], (st) => buildFormula(st.basis));
    store.watch(['second'], (st, prev) => {
      const orbit = view.orbit;
      // Framed again for what is shown while the camera is the opening one; else pan and step back, keeping the orbit angle.
      if (st !== prev && orbit && !view.refitFigure()) {
        const cam = view.camera.position;
        const k = st.second ? FRAME_ZOOM : 1 / FRAME_ZOOM;
        const dx = st.second ? FRAME_SHIFT : -FRAME_SHIFT;
        cam.set(orbit.target.x + dx + (cam.x - orbit.target.x) * k, orbit.target.y + (cam.y - orbit.target.y) * k, orbit.target.z + (cam.z - orbit.target.z) * k);
        orbit.target.x += dx;
        orbit.update();
      }
      patchB.mesh.visible = st.second;
      for (let k = 16; k < 28; k++) netHandles[k].visible = st.second;
      seamLine.visible = st.second;
      seamArrowA.visible = st.second;
      seamArrowB.visible = st.second;
      setHidden(seamHost, !st.second);
      c1Toggle.input.disabled = !st.second;
    });
    store.watch(['net', 'basis'], (st) => {
      degenerateA = drawPatch(patchA, st.basis === 'bezier' ? BEZIER : B_SPLINE, st.net, 0);
    });
    // The second patch is drawn again only when what it is made of changed: its own fields, or row 3 of the
    // first net, the one row they share (a moved point of rows 0…2 leaves it as it is). These run first.
    let net2Stale = true;
    store.watch(['basis', 'second', 'net2'], () => (net2Stale = true));
    store.watch(['net'], (st, prev) => {
      if (st === prev || !samePoints(prev.net, st.net, 12, 16)) net2Stale = true;
    });
    store.watch(PATCHES, (st) => {
      const M = st.basis === 'bezier' ? BEZIER : B_SPLINE;
      const net2Changed = net2Stale;
      net2Stale = false;
      if (st.second) {
        net2 = secondNet(st);
        if (net2Changed) degenerateB = drawPatch(patchB, M, net2, 4);
        // The seam (the first patch's edge u = 1, the last run of grid vertices) depends on both patches.
        seamLine.setPoints(patchA.mesh.positions.subarray(3 * (GRID - 1) * GRID), GRID, 3);
        seamReport = patchSeam(M, st.net, net2);
        seamFormula.set('gap', seamReport.position, 3);
        seamFormula.set('kink', seamReport.derivative, 3);
      }
      degenerate = degenerateA + (st.second ? degenerateB : 0);
      // Upload the shared line buffers: the first patch's polylines, and the second's when it is shown.
      isoU.setPolylines(isoUBuffer, (st.second ? 2 : 1) * ISO_COUNT, GRID, 3);
      isoV.setPolylines(isoVBuffer, (st.second ? 2 : 1) * ISO_COUNT, GRID, 3);
      netLines.setPolylines(netBuffer, patchA.netPolylines + (st.second ? patchB.netPolylines : 0), 4, 3);
    });
    boundVisible(ctx, view, 'controlNet', [netLines]);
    store.watch([...PATCHES, 'u', 'v'], (st) => {
      // The cursor: Q(u, v), its tangents and normal, and the two iso-curves through it.
      const M = st.basis === 'bezier' ? BEZIER : B_SPLINE;
      patchPoint(M, st.net, st.u, st.v, q);
      patchDerivative(M, st.net, st.u, st.v, 'u', du);
      patchDerivative(M, st.net, st.u, st.v, 'v', dv);
      hasNormal = patchNormal(M, st.net, st.u, st.v, n) !== null;
      cursorArrows.set(0, q, vec.scaleAndAdd(tip, q, du, TANGENT_SCALE));
      labelU.setPosition(tip);
      cursorArrows.set(1, q, vec.scaleAndAdd(tip, q, dv, TANGENT_SCALE));
      labelV.setPosition(tip);
      cursorArrows.set(2, q, vec.scaleAndAdd(tip, q, n, NORMAL_LENGTH));
      cursorArrows.setCount(hasNormal ? 3 : 2);
      labelN.visible = hasNormal;
      labelN.setPosition(tip);
      labelQ.setPosition(q);
      isoCursorU.setPoints(patchIsoCurveInto(isoBuffer, M, st.net, 'u', st.v, GRID), GRID, 3);
      isoCursorV.setPoints(patchIsoCurveInto(isoBuffer, M, st.net, 'v', st.u, GRID), GRID, 3);
      // Across the seam at the cursor's v: both one-sided derivatives ∂Q/∂u (equal when C¹).
      if (st.second) {
        patchPoint(M, st.net, 1, st.v, seamA);
        patchPoint(M, net2, 0, st.v, seamB);
        patchDerivative(M, st.net, 1, st.v, 'u', seamDA);
        patchDerivative(M, net2, 0, st.v, 'u', seamDB);
        seamArrowA.set(seamA, vec.scaleAndAdd(tip, seamA, seamDA, TANGENT_SCALE));
        seamArrowB.set(seamB, vec.scaleAndAdd(tip, seamB, seamDB, TANGENT_SCALE));
      }
      numbers.request();
      view.invalidate();
    });
    store.watch([...PATCHES, 'u', 'v', 'c1'], (st) => {
      const notes = [
        !hasNormal ? s.noNormal : degenerate > 0 ? s.degenerate : '',
        st.second && st.basis === 'bspline' ? s.bsplineSeam : st.second ? (st.c1 ? s.seamC1 : s.seamC0) : st.basis === 'bspline' ? s.bsplineSingle : '',
      ];
      setRichText(warning, notes.filter(Boolean).join(' '));
    });

    return {
      probe: () => {
        // Test mode: the surface on a 9 × 9 grid of (u, v), as the core evaluates it, and what is drawn.
        const st = store.state;
        const M = st.basis === 'bezier' ? BEZIER : B_SPLINE;
        const sample = (net: readonly (readonly number[])[]) => {
          const out: number[][] = [];
          for (let a = 0; a <= 8; a++) for (let b = 0; b <= 8; b++) out.push(patchPoint(M, net, a / 8, b / 8));
          return out;
        };
        const mesh = patchA.mesh.positions;
        return {
          camera: view.camera.position.toArray(),
          surface: sample(st.net),
          surface2: st.second ? sample(secondNet(st)) : null,
          // Corner vertices of the drawn mesh (from its position buffer).
          meshCorners: [0, GRID - 1, (GRID - 1) * GRID, GRID * GRID - 1].map((k) => Array.from(mesh.subarray(3 * k, 3 * k + 3))),
          cursor: { u: st.u, v: st.v, point: [...q], du: [...du], dv: [...dv], normal: [...n] },
          seam: st.second ? seamReport : null,
          seamDerivatives: st.second ? { first: [...seamDA], second: [...seamDB] } : null,
          degenerate,
        };
      },
    };
  },
});
