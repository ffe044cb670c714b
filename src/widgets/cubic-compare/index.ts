import {
  bSpline,
  bezierPointCount,
  bezierSpline,
  catmullRom,
  catmullRomTangents,
  convexHull,
  curveFacts,
  hermiteSpline,
  indexRuns,
  naturalSpline,
  vec,
  type ContinuityClass,
  type CurveFacts,
  type ReadonlyVec,
  type Spline,
} from '../../core';
import { ConvexFill } from '../../render/fill';
import { ArrowSet, Disc } from '../../render/marks';
import { ThickLine } from '../../render/thick-line';
import { boundCheckbox, boundPointList } from '../../ui/bound-controls';
import { button, setRichText } from '../../ui/controls';
import { GestureThrottle } from '../../ui/gesture-throttle';
import { fill } from '../../ui/i18n';
import { caption, widgetFrame } from '../../ui/layout';
import { planeView } from '../../ui/figure-view';
import { Table } from '../../ui/table';
import { defineWidget } from '../types';
import { plainText } from '../../ui/announce';
import { say, spokenPoints } from '../../ui/spoken';
import { MAX_POINTS, schema } from './schema';
import { STRINGS } from './strings';
import './style.css';

const CURVES = ['natural', 'hermite', 'bezier', 'catmull', 'bspline'] as const;
type Curve = (typeof CURVES)[number];
const COLUMNS = ['through', 'joints', 'hull', 'local'] as const;
const ROW_HEADER = { natural: 'rowNatural', hermite: 'rowHermite', bezier: 'rowBezier', catmull: 'rowCatmull', bspline: 'rowBspline' } as const;
const COLUMN_HEADER = { through: 'colThrough', joints: 'colJoints', hull: 'colHull', local: 'colLocal' } as const;
type Column = (typeof COLUMNS)[number];

/** Each curve from the polygon: the one place the constructions are chosen (table, drawing, local control). */
const BUILD: Record<Curve, (points: readonly ReadonlyVec[]) => Spline> = {
  natural: (p) => naturalSpline(p),
  hermite: (p) => hermiteSpline(p, catmullRomTangents(p)),
  bezier: (p) => bezierSpline(p.slice(0, bezierPointCount(p.length))),
  catmull: (p) => catmullRom(p, { ends: 'none' }),
  bspline: (p) => bSpline(p),
};

const SAMPLES_PER_SEGMENT = 40;
const MAX_SAMPLES = (MAX_POINTS - 1) * SAMPLES_PER_SEGMENT + 1;
const SUB = '₀₁₂₃₄₅₆₇₈₉';
const pointText = (i: number) => `P${String(i).replace(/\d/g, (d) => SUB[Number(d)])}`;
const CLASS_TEXT: Record<ContinuityClass, string> = { C2: 'C²', C1: 'C¹', G1: 'G¹', C0: 'C⁰', none: '—' };
const CLASS_ORDER: readonly ContinuityClass[] = ['C2', 'C1', 'G1', 'C0', 'none'];

/** "P₀–P₆", "P₀, P₃, P₆": runs of three or more consecutive points as ranges. */
const listText = (indices: readonly number[]) =>
  indexRuns(indices)
    .flatMap(([a, b]) => (b - a >= 2 ? [`${pointText(a)}–${pointText(b)}`] : Array.from({ length: b - a + 1 }, (_, k) => pointText(a + k))))
    .join(', ');

export default defineWidget({
  schema,
  describe(st, lang) {
    const s = STRINGS[lang];
    const rows = { natural: s.rowNatural, hermite: s.rowHermite, bezier: s.rowBezier, catmull: s.rowCatmull, bspline: s.rowBspline };
    const shown = (Object.keys(rows) as (keyof typeof rows)[]).filter((k) => st[k]).map((k) => rows[k]);
    return plainText(say(STRINGS, lang, 'state', { n: st.points.length, points: spokenPoints(st.points, (i) => `P${i}`), shown: shown.length ? shown.join(', ') : '—' }));
  },
  // The chosen point is one of the polygon's.
  normalize: (st) => (st.focus < st.points.length ? st : { ...st, focus: st.points.length - 1 }),
  mount(host, ctx) {
    const { theme, scope, store } = ctx;
    const { s, areas } = widgetFrame(ctx, host, 'cubic-compare', STRINGS, ['controls', 'main', 'side', 'caption']);
    const color: Record<Curve, string> = { natural: theme.symbol.B, hermite: theme.symbol.v1, bezier: theme.symbol.T, catmull: theme.symbol.N, bspline: theme.symbol.a };

    // ---- The view: polygon, hull, the five curves, the Hermite tangents --------------------------------
    const view = planeView(ctx, areas.main, s.viewTitle, s.viewLabel, { xmin: -7.5, xmax: 7.5, ymin: -3.5, ymax: 3.5 });
    const polygon = new ThickLine(view, MAX_POINTS, { color: theme.symbol.control, width: 1.5, opacity: 0.55 });
    const hullFill = new ConvexFill(view, MAX_POINTS, theme.shade);
    const flat = new Float64Array(2 * (MAX_POINTS + 1));
    // Hermite is drawn wide and pale beneath Catmull-Rom: where they coincide both stay visible.
    const line = (c: Curve) => (c === 'hermite' ? { width: 2.4, renderOrder: 1, opacity: 0.45 } : { width: 0.8, renderOrder: c === 'catmull' ? 4 : 3 });
    const lines = Object.fromEntries(CURVES.map((c) => [c, new ThickLine(view, MAX_SAMPLES, { ...line(c), color: color[c], width: theme.curveWidth * line(c).width })])) as Record<Curve, ThickLine>;
    const samples = new Float64Array(2 * MAX_SAMPLES);
    // Hermite's tangent at each point: one set, two draw calls (thirteen Arrows were up to 26, drawn every move of a drag).
    const tangentArrows = new ArrowSet(view, MAX_POINTS, color.hermite, theme.auxWidth - 1, 9);
    const tangentTip = [0, 0];
    const chosenRing = new Disc(view, theme.focus, theme.handleRadius * 1.9, { hollow: true });

    // ---- Controls: one toggle per curve (with its colour), the hull, reset, add point ---------------------
    for (const c of CURVES) boundCheckbox(ctx, areas.controls, c, `$\\textcolor{${color[c]}}{\\rule{1em}{0.3em}}$ ${s[c]}`);
    boundCheckbox(ctx, areas.controls, 'hull', s.hull);
    button(scope, areas.controls, s.reset, ctx.reset, s.resetLabel);
    const list = boundPointList(ctx, view, 'points', {
      counts: schema.points,
      label: (i) => fill(s.point, { i }),
      color: () => theme.symbol.control,
      tex: (i) => `P_{${i}}`,
      labelColor: theme.text,
      focusField: 'focus',
      buttonHost: areas.controls,
    });

    // ---- The table, measured on the current shape --------------------------------------------------------
    const table = new Table<Curve, Column>(scope, areas.side, {
      caption: s.tableCaption,
      rows: CURVES.map((c) => ({ name: c, header: s[ROW_HEADER[c]], color: color[c] })),
      columns: COLUMNS.map((c) => ({ name: c, header: s[COLUMN_HEADER[c]] })),
    });
    const chosen = scope.element(areas.side, 'p', 'ib-compare-note');
    const leftover = scope.element(areas.side, 'p', 'ib-compare-note');
    caption(areas.caption, s.caption);

    const facts = {} as Record<Curve, CurveFacts>;
    function jointsText(joints: readonly ContinuityClass[]): string {
      if (joints.length === 0) return s.noJoint;
      const counts = CLASS_ORDER.map((k) => [k, joints.filter((j) => j === k).length] as const).filter(([, n]) => n > 0);
      if (counts.length === 1) return fill(joints.length === 1 ? s.jointsOne : s.jointsAll, { c: CLASS_TEXT[counts[0][0]], n: joints.length });
      return counts.map(([k, n]) => fill(s.jointsPart, { c: CLASS_TEXT[k], k: n })).join(', ');
    }

    // The table and the notes (text: style, layout and paint) follow a drag every third move and at its end.
    const panel = new GestureThrottle(() => {
      const { points, focus } = store.state;
      const n = points.length;
      for (const c of CURVES) {
        const f = facts[c];
        table.set(c, 'through', f.through.length === n ? fill(s.all, { n }) : f.through.length ? listText(f.through) : s.none);
        table.set(c, 'joints', jointsText(f.joints));
        table.set(c, 'hull', f.inside ? s.yes : s.no);
        table.set(c, 'local', fill(s.of, { k: f.moved.length, n: f.segments }));
      }
      setRichText(chosen, fill(s.chosen, { k: focus }));
      const used = bezierPointCount(n);
      setRichText(leftover, used < n ? fill(s.leftover, { list: Array.from({ length: n - used }, (_, k) => `$P_{${used + k}}$`).join(', ') }) : '');
    });

    // ---- Linking: the curves and the facts follow the polygon and the chosen point; each toggle its parts -----
    store.watch(['points', 'focus'], ({ points, focus }) => {
      const n = points.length;
      const hull = convexHull(points);
      for (const c of CURVES) {
        const spline = BUILD[c](points);
        const count = spline.segmentCount * SAMPLES_PER_SEGMENT + 1;
        spline.sampleInto(samples, count);
        lines[c].setPoints(samples, count, 2);
        facts[c] = curveFacts(BUILD[c], spline, points, hull, focus, samples, count);
      }
      hull.forEach((p, i) => flat.set(p, 2 * i));
      hullFill.setPolygon(flat, hull.length, 2);
      for (let i = 0; i < n; i++) flat.set(points[i], 2 * i);
      polygon.setPoints(flat, n, 2);
      const tangents = catmullRomTangents(points);
      for (let i = 0; i < n; i++) tangentArrows.set(i, points[i], vec.add(tangentTip, points[i], tangents[i]));
      tangentArrows.setCount(n);
      chosenRing.setPosition(points[focus]);
      panel.request();
      view.invalidate();
    });
    for (const c of CURVES) {
      store.watch([c], (st) => {
        lines[c].visible = st[c];
        table.setRowDimmed(c, !st[c]);
        view.invalidate();
      });
    }
    store.watch(['hermite', 'hull'], (st) => {
      tangentArrows.visible = st.hermite;
      hullFill.visible = st.hull;
      view.invalidate();
    });

    return {
      actions: { resetView: () => view.resetView() },
      probe: () => ({
        facts: Object.fromEntries(CURVES.map((c) => [c, facts[c]])),
        shown: Object.fromEntries(CURVES.map((c) => [c, store.state[c]])),
        handles: list.count,
      }),
    };
  },
});
