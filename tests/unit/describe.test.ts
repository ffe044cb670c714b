import { beforeAll, describe, expect, it } from 'vitest';
import { WIDGETS } from '../../src/widgets/registry';
import { parseState } from '../../src/widgets/schema';
import type { WidgetModule } from '../../src/widgets/types';

/**
 * Every widget describes its figure's current state (issue 28): in both languages, changed when the state
 * changes, with the values of the state — the ones computed here independently of the core (closed forms of
 * Hermite, Bezier, Catmull-Rom, the power form, linear interpolation, the bicubic patch's corner).
 */

type State = Record<string, any>;
type Vec = number[];

/** The expected number as the descriptions write it: two decimals, a true minus sign, no "−0.00". */
function f(x: number, digits = 2): string {
  const s = Math.abs(x).toFixed(digits);
  return (x < 0 && Number(s) !== 0 ? '\u2212' : '') + s;
}
const p = (v: Vec, digits = 2) => `(${v.map((x) => f(x, digits)).join(', ')})`;
const comb = (ws: number[], ps: Vec[]) => ps[0].map((_, j) => ws.reduce((acc, w, i) => acc + w * ps[i][j], 0));

/** One widget's case: a change to its state and what the description of the changed state must contain. */
interface Case {
  readonly patch: (st: State) => State;
  readonly contains: (st: State) => { en: string[]; pl: string[] };
}

const both = (xs: string[]) => ({ en: xs, pl: xs });

const CASES: Record<string, Case> = {
  hermite: {
    patch: () => ({ t: 0.5, p1: [2, -1] }),
    contains: (st) => {
      const t = st.t;
      // The Hermite basis in closed form.
      const h = [2 * t ** 3 - 3 * t ** 2 + 1, -2 * t ** 3 + 3 * t ** 2, t ** 3 - 2 * t ** 2 + t, t ** 3 - t ** 2];
      const q = comb(h, [st.p0, st.p1, st.v0, st.v1]);
      return both([`p1 (2.00, \u22121.00)`, `Q(0.50) = ${p(q)}`]);
    },
  },
  bezier: {
    patch: () => ({ t: 0.25 }),
    contains: (st) => {
      const t = st.t;
      const q = comb([(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t ** 2 * (1 - t), t ** 3], st.points);
      return both([`Q(0.25) = ${p(q)}`, `P3 ${p(st.points[3])}`]);
    },
  },
  bspline: {
    patch: (st) => ({ points: st.points.map((q: Vec, i: number) => (i === 5 ? [0.5, 1.25] : q)), closed: true }),
    contains: () => ({ en: ['P5 (0.50, 1.25)', 'Closed'], pl: ['P5 (0.50, 1.25)', 'Zamknięty'] }),
  },
  'catmull-rom': {
    patch: () => ({ u: 2.5 }),
    contains: (st) => {
      // Uniform Catmull-Rom, ends 'none': segment k runs from P(k+1) to P(k+2), t = u − k.
      const t = 0.5;
      const w = [(-t + 2 * t ** 2 - t ** 3) / 2, (2 - 5 * t ** 2 + 3 * t ** 3) / 2, (t + 4 * t ** 2 - 3 * t ** 3) / 2, (-(t ** 2) + t ** 3) / 2];
      return both([`u = 2.50`, p(comb(w, st.points.slice(2, 6)))]);
    },
  },
  continuity: {
    patch: (st) => ({ points: st.points.map((q: Vec, i: number) => (i === 4 ? [q[0] + 1, q[1] + 1] : q)) }),
    contains: (st) => ({ en: [`P4 ${p(st.points[4])}`, 'do not meet'], pl: [`P4 ${p(st.points[4])}`, 'nie spotykają'] }),
  },
  linear: {
    patch: () => ({ time: 2.5 }),
    contains: (st) => both(['2.50 s', p(comb([0.5, 0.5], [st.keys[2], st.keys[3]]))]),
  },
  cubic: {
    // (normalize keeps a, b, c, d solving the pins: the coefficients are read from the changed state)
    patch: () => ({ t: 0.5 }),
    contains: (st) => both([`d = ${p(st.d)}`, `Q(0.50) = ${p(comb([1 / 8, 1 / 4, 1 / 2, 1], [st.a, st.b, st.c, st.d]))}`]),
  },
  'natural-cubic': {
    patch: () => ({ t2: 0.25 }),
    contains: (st) => both([`Q(0.250) = ${p(st.points[1])}`]),
  },
  arm: {
    patch: () => ({ alpha: 35, step: 3 }),
    contains: () => ({ en: ['α = 35.0°', 'step 4 of 7'], pl: ['α = 35.0°', 'kroku budowy 4 z 7'] }),
  },
  'scene-graph': {
    patch: () => ({ baseX: 2.25, step: 0 }),
    contains: () => ({ en: ['x = 2.25', 'step 1 of'], pl: ['x = 2.25', 'krok 1 z'] }),
  },
  transforms: {
    patch: (st) => ({ t: st.t.map((q: Vec, i: number) => (i === 0 ? [1, 2, 3] : q)) }),
    contains: () => both(['T = (1.00, 2.00, 3.00)']),
  },
  'robot-hammer': {
    patch: () => ({ hammerA: [30, -15], rel: 'parent' }),
    contains: () => ({ en: ['(30.0, \u221215.0)°', 'relative to its parent'], pl: ['(30.0, \u221215.0)°', 'względem jej rodzica'] }),
  },
  keyframes: {
    patch: () => ({ frame: 0 }),
    // At a key's frame the channels have the keys' values.
    contains: (st) => ({ en: [`Sx = ${f(st.sx.keys[0].value)}`, `α = ${f(st.alpha.keys[0].value)}°`, `β = ${f(st.beta.keys[0].value)}°`, 'frame 0 (0.00 s)'], pl: [`Sx = ${f(st.sx.keys[0].value)}`, 'klatce 0 (0.00 s)'] }),
  },
  parametric: {
    patch: () => ({ t: Math.PI / 2 }),
    contains: () => both(['t = 1.571', '(0.00, 1.00)']),
  },
  motion: {
    patch: () => ({ time: 3.25, timing: 'arc' }),
    contains: () => ({ en: ['3.25 s', 'arc length'], pl: ['3.25 s'] }),
  },
  surface: {
    patch: () => ({ u: 0, v: 0 }),
    // A Bezier patch passes through its corner P00.
    contains: (st) => both([p(st.net[0])]),
  },
  frenet: {
    patch: () => ({ t: 0.6 }),
    contains: () => both(['t = 0.60', 'κ = ', 'τ = ']),
  },
  'parallel-transport': {
    patch: () => ({ phi: 45 }),
    contains: () => both(['φ = 45.0°']),
  },
  ribbon: {
    patch: () => ({ clones: 20, shape: 'tube' }),
    contains: () => ({ en: ['20 planes', 'Tube'], pl: ['20 płaszczyzn'] }),
  },
  'cubic-compare': {
    patch: () => ({ bezier: false }),
    contains: () => ({ en: ['Natural, Hermite, Catmull-Rom, B-spline'], pl: ['Naturalny, Hermite, Catmull-Rom, B-splajn'] }),
  },
};

describe('figure descriptions', () => {
  // The widget modules (three.js, KaTeX and all): loaded once, before the cases (the first load transforms a lot).
  const modules = new Map<string, WidgetModule>();
  beforeAll(async () => {
    for (const w of WIDGETS) modules.set(w.id, await w.load());
  }, 120_000);

  it('every widget has a describe hook and a case here', () => {
    expect(WIDGETS.map((w) => w.id).filter((id) => !CASES[id])).toEqual([]);
  });

  for (const w of WIDGETS) {
    it(`${w.id}: describes its state in English and Polish, and follows a change`, () => {
      const module = modules.get(w.id)!;
      expect(module.describe, 'describe hook').toBeTypeOf('function');
      const describeState = (st: State, lang: 'en' | 'pl') => module.describe!(st as never, lang);
      const start = parseState(module.schema, () => null).state as State;
      const patched = { ...start, ...CASES[w.id].patch(start) };
      const changed = module.normalize ? (module.normalize(patched as never, start as never) as State) : patched;
      const expected = CASES[w.id].contains(changed);
      for (const lang of ['en', 'pl'] as const) {
        const before = describeState(start, lang);
        const after = describeState(changed, lang);
        expect(before.length).toBeGreaterThan(20);
        expect(after).not.toBe(before);
        expect(after).not.toMatch(/undefined|NaN|\{\w+\}|\$/);
        for (const part of expected[lang]) expect(after, `${lang}: ${after}`).toContain(part);
      }
      expect(describeState(start, 'pl')).not.toBe(describeState(start, 'en'));
    });
  }
});
