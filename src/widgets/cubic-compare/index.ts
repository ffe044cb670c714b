import {
  EPSILON,
  bSpline,
  bezierSpline,
  catmullRom,
  catmullRomTangents,
  continuity,
  continuityClass,
  convexHull,
  hermiteSpline,
  insideConvex,
  naturalSpline,
  pointsOnCurve,
  segmentsMovedBy,
  type ContinuityClass,
  type ReadonlyVec,
  type Spline,
} from '../../core';
import { ConvexFill } from '../../render/fill';
import { Grid2D } from '../../render/grid';
import { ArrowSet, Disc } from '../../render/marks';
import { ThickLine } from '../../render/thick-line';
import { View } from '../../render/view';
import { button, checkbox, setRichText, type Checkbox } from '../../ui/controls';
import { HandleLayer } from '../../ui/handles';
import { fill, pick } from '../../ui/i18n';
import { caption, viewHost, widgetLayout } from '../../ui/layout';
import { PointList } from '../../ui/point-list';
import { Store } from '../../ui/store';
import { Table } from '../../ui/table';
import { bool, int, points2, type StateOf } from '../schema';
import { defineWidget } from '../types';
import { STRINGS } from './strings';
import './style.css';

const MIN_POINTS = 4; // one cubic Bezier, one B-spline and one slide-style Catmull-Rom segment need 4
const MAX_POINTS = 13; // four complete Bezier segments

/**
 * Seven points, so the Bezier reading P0…P3, P3…P6 is complete (two segments, joint at P3); a wave whose
 * turns make the differences visible: the natural spline swings out of the hull, Bezier has a corner at P3,
 * the B-spline stays inside and cuts the corners.
 */
const DEFAULT_POINTS = [
  [-6.5, -2.1],
  [-5, 2.8],
  [-2.5, 3.1],
  [-1, -2.5],
  [1.5, -3.1],
  [3.5, 2.8],
  [6, 0.7],
];

const CURVES = ['natural', 'hermite', 'bezier', 'catmull', 'bspline'] as const;
type Curve = (typeof CURVES)[number];
const COLUMNS = ['through', 'joints', 'hull', 'local'] as const;
const ROW_HEADER = { natural: 'rowNatural', hermite: 'rowHermite', bezier: 'rowBezier', catmull: 'rowCatmull', bspline: 'rowBspline' } as const;
type Column = (typeof COLUMNS)[number];

const schema = {
  points: points2(DEFAULT_POINTS, { minCount: MIN_POINTS, maxCount: MAX_POINTS, min: -50, max: 50 }),
  natural: bool(true),
  hermite: bool(true),
  bezier: bool(true),
  catmull: bool(true),
  bspline: bool(true),
  hull: bool(true),
  /** The point the last column is about (focused or dragged last). */
  focus: int(3, 0, MAX_POINTS - 1),
};

type CompareState = StateOf<typeof schema>;

/** Points a piecewise cubic Bezier can use: 3k + 1, the complete segments P0…P3, P3…P6, … */
function bezierCount(n: number): number {
  return 3 * Math.floor((n - 1) / 3) + 1;
}

/** Each curve from the polygon: the one place the constructions are chosen (table, drawing, local control). */
const BUILD: Record<Curve, (points: readonly ReadonlyVec[]) => Spline> = {
  natural: (p) => naturalSpline(p),
  hermite: (p) => hermiteSpline(p, catmullRomTangents(p)),
  bezier: (p) => bezierSpline(p.slice(0, bezierCount(p.length))),
  catmull: (p) => catmullRom(p, { ends: 'none' }),
  bspline: (p) => bSpline(p),
};

const SAMPLES_PER_SEGMENT = 40;
const MAX_SAMPLES = (MAX_POINTS - 1) * SAMPLES_PER_SEGMENT + 1;
const SUB = '₀₁₂₃₄₅₆₇₈₉';
const pointText = (i: number) => `P${String(i).replace(/\d/g, (d) => SUB[Number(d)])}`;
const CLASS_TEXT: Record<ContinuityClass, string> = { C2: 'C²', C1: 'C¹', G1: 'G¹', C0: 'C⁰', none: '—' };
const CLASS_ORDER: readonly ContinuityClass[] = ['C2', 'C1', 'G1', 'C0', 'none'];

/** "P₀–P₆", "P₀, P₃, P₆": indices as ranges of consecutive runs (of three or more). */
function listText(indices: readonly number[]): string {
  const parts: string[] = [];
  for (let a = 0; a < indices.length; ) {
    let b = a;
    while (b + 1 < indices.length && indices[b + 1] === indices[b] + 1) b++;
    if (b - a >= 2) parts.push(`${pointText(indices[a])}–${pointText(indices[b])}`);
    else for (let k = a; k <= b; k++) parts.push(pointText(indices[k]));
    a = b + 1;
  }
  return parts.join(', ');
}

/** What the table says about one curve, measured on the current points. */
export interface CurveFacts {
  readonly through: number[];
  readonly joints: ContinuityClass[];
  readonly inside: boolean;
  readonly moved: number[];
  readonly segments: number;
}

export default defineWidget({
  id: 'cubic-compare',
  schema,
  mount(host, ctx) {
    const { theme, scope } = ctx;
    const s = pick(ctx.lang, STRINGS);
    const normalised = (st: CompareState): CompareState => (st.focus < st.points.length ? st : { ...st, focus: st.points.length - 1 });
    const store = new Store<CompareState>(normalised(ctx.initial));
    const apply = (patch: Partial<CompareState>) => store.set(normalised({ ...store.state, ...patch }));
    const areas = widgetLayout(scope, host, 'cubic-compare', ['controls', 'main', 'side', 'caption']);
    const color: Record<Curve, string> = {
      natural: theme.symbol.B,
      hermite: theme.symbol.v1,
      bezier: theme.symbol.T,
      catmull: theme.symbol.N,
      bspline: theme.symbol.a,
    };
    const swatch = (c: string) => `$\\textcolor{${c}}{\\rule{1em}{0.3em}}$`;

    // ---- The view: polygon, hull, the five curves, the Hermite tangents --------------------------------
    const view = new View(scope, ctx.stage, viewHost(areas.main, s.viewTitle), {
      kind: '2d',
      label: s.viewLabel,
      bounds: { xmin: -7.5, xmax: 7.5, ymin: -3.5, ymax: 3.5 },
      panZoom: true,
      wheelZoom: ctx.embed,
      background: theme.background,
    });
    new Grid2D(view, theme);
    const polygon = new ThickLine(view, MAX_POINTS, { color: theme.symbol.control, width: 1.5, opacity: 0.55 });
    const hullFill = new ConvexFill(view, MAX_POINTS, theme.shade);
    const flat = new Float64Array(2 * (MAX_POINTS + 1));
    // Hermite is drawn wide and pale beneath Catmull-Rom: where they coincide both stay visible.
    const lines: Record<Curve, ThickLine> = {
      natural: new ThickLine(view, MAX_SAMPLES, { color: color.natural, width: theme.curveWidth * 0.8, renderOrder: 3 }),
      hermite: new ThickLine(view, MAX_SAMPLES, { color: color.hermite, width: theme.curveWidth * 2.4, opacity: 0.45, renderOrder: 1 }),
      bezier: new ThickLine(view, MAX_SAMPLES, { color: color.bezier, width: theme.curveWidth * 0.8, renderOrder: 3 }),
      catmull: new ThickLine(view, MAX_SAMPLES, { color: color.catmull, width: theme.curveWidth * 0.8, renderOrder: 4 }),
      bspline: new ThickLine(view, MAX_SAMPLES, { color: color.bspline, width: theme.curveWidth * 0.8, renderOrder: 3 }),
    };
    const samples = new Float64Array(2 * MAX_SAMPLES);
    // Hermite's tangent at each point: one set, two draw calls (thirteen Arrows were up to 26, drawn every move of a drag).
    const tangentArrows = new ArrowSet(view, MAX_POINTS, color.hermite, theme.auxWidth - 1, 9);
    const tangentTip = [0, 0];
    const chosenRing = new Disc(view, theme.focus, theme.handleRadius * 1.9, { hollow: true });

    // ---- Controls: one toggle per curve (with its colour), the hull, reset, add point ---------------------
    const toggles = {} as Record<Curve | 'hull', Checkbox>;
    for (const c of CURVES) toggles[c] = checkbox(scope, areas.controls, `${swatch(color[c])} ${s[c]}`, store.state[c], (v) => apply({ [c]: v }));
    toggles.hull = checkbox(scope, areas.controls, s.hull, store.state.hull, (v) => apply({ hull: v }));
    const initial = store.state;
    button(scope, areas.controls, s.reset, () => apply(initial), s.resetLabel);
    const layer = new HandleLayer(view, theme);
    const list = new PointList(view, layer, {
      name: 'P',
      label: (i) => fill(s.point, { i }),
      color: () => theme.symbol.control,
      tex: (i) => `P_{${i}}`,
      labelColor: theme.text,
      minCount: MIN_POINTS,
      maxCount: MAX_POINTS,
      get: () => store.state.points,
      set: (points) => apply({ points }),
      onDrag: (i) => {
        if (i !== null) apply({ focus: i });
      },
      onFocus: (i) => apply({ focus: i }),
      buttonHost: areas.controls,
      lang: ctx.lang,
    });

    // ---- The table, measured on the current shape --------------------------------------------------------
    const table = new Table<Curve, Column>(scope, areas.side, {
      caption: s.tableCaption,
      rows: CURVES.map((c) => ({ name: c, header: s[ROW_HEADER[c]], color: color[c] })),
      columns: [
        { name: 'through', header: s.colThrough },
        { name: 'joints', header: s.colJoints },
        { name: 'hull', header: s.colHull },
        { name: 'local', header: s.colLocal },
      ],
    });
    const chosen = document.createElement('p');
    chosen.className = 'ib-compare-note';
    const leftover = document.createElement('p');
    leftover.className = 'ib-compare-note';
    areas.side.append(chosen, leftover);
    scope.node(chosen);
    scope.node(leftover);
    caption(areas.caption, s.caption);

    const facts = {} as Record<Curve, CurveFacts>;
    const probePoint = [0, 0];

    /** Measure one curve: sampled for drawing and for the hull test, then the core's answers. */
    function measure(c: Curve, points: readonly ReadonlyVec[], hull: readonly number[][], focus: number): CurveFacts {
      const spline = BUILD[c](points);
      const count = spline.segmentCount * SAMPLES_PER_SEGMENT + 1;
      spline.sampleInto(samples, count);
      lines[c].setPoints(samples, count, 2);
      let inside = true;
      for (let k = 0; k < count && inside; k++) {
        probePoint[0] = samples[2 * k];
        probePoint[1] = samples[2 * k + 1];
        inside = insideConvex(hull, probePoint, 1e3 * EPSILON * Math.max(1, Math.abs(probePoint[0]), Math.abs(probePoint[1])));
      }
      const joints: ContinuityClass[] = [];
      for (let j = 1; j < spline.segmentCount; j++) joints.push(continuityClass(continuity(spline, j)));
      return { through: pointsOnCurve(spline, points), joints, inside, moved: segmentsMovedBy(BUILD[c], points, focus), segments: spline.segmentCount };
    }

    function jointsText(joints: readonly ContinuityClass[]): string {
      if (joints.length === 0) return s.noJoint;
      const counts = CLASS_ORDER.map((k) => [k, joints.filter((j) => j === k).length] as const).filter(([, n]) => n > 0);
      if (counts.length === 1) return fill(joints.length === 1 ? s.jointsOne : s.jointsAll, { c: CLASS_TEXT[counts[0][0]], n: joints.length });
      return counts.map(([k, n]) => fill(s.jointsPart, { c: CLASS_TEXT[k], k: n })).join(', ');
    }

    function update(st: CompareState, prev?: CompareState): void {
      const n = st.points.length;
      const geometry = !prev || prev.points !== st.points;
      if (geometry || prev.focus !== st.focus) {
        const hull = convexHull(st.points);
        for (const c of CURVES) {
          const f = measure(c, st.points, hull, st.focus);
          facts[c] = f;
          table.set(c, 'through', f.through.length === n ? fill(s.all, { n }) : f.through.length ? listText(f.through) : s.none);
          table.set(c, 'joints', jointsText(f.joints));
          table.set(c, 'hull', f.inside ? s.yes : s.no);
          table.set(c, 'local', fill(s.of, { k: f.moved.length, n: f.segments }));
        }
        hull.forEach((p, i) => flat.set(p, 2 * i));
        hullFill.setPolygon(flat, hull.length, 2);
        for (let i = 0; i < n; i++) flat.set(st.points[i], 2 * i);
        polygon.setPoints(flat, n, 2);
        const tangents = catmullRomTangents(st.points);
        for (let i = 0; i < n; i++) {
          tangentTip[0] = st.points[i][0] + tangents[i][0];
          tangentTip[1] = st.points[i][1] + tangents[i][1];
          tangentArrows.set(i, st.points[i], tangentTip);
        }
        tangentArrows.setCount(n);
        chosenRing.setPosition(st.points[st.focus]);
        setRichText(chosen, fill(s.chosen, { k: st.focus }));
        const used = bezierCount(n);
        setRichText(leftover, used < n ? fill(s.leftover, { list: Array.from({ length: n - used }, (_, k) => `$P_{${used + k}}$`).join(', ') }) : '');
        if (geometry) list.sync();
      }
      for (const c of CURVES) {
        lines[c].visible = st[c];
        table.setRowDimmed(c, !st[c]);
        toggles[c].set(st[c]);
      }
      tangentArrows.visible = st.hermite;
      hullFill.visible = st.hull;
      toggles.hull.set(st.hull);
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
      setState: (patch) => apply(patch),
      actions: {
        resetView: () => view.resetView(),
        resetState: () => apply(initial),
      },
      probe: () => ({
        facts: Object.fromEntries(CURVES.map((c) => [c, facts[c]])),
        shown: Object.fromEntries(CURVES.map((c) => [c, store.state[c]])),
        handles: list.count,
      }),
    };
  },
});
