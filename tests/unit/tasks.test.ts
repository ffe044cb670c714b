// The author test of the practice tasks (issue 30): every task of every widget, found from the declarations
// (src/widgets/*/tasks.ts), so that a new task file brings its tests with it.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve, sep } from 'node:path';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { defaults, parsePatch, serializeState, type Field, type Schema } from '../../src/widgets/schema';
import type { TaskDeclaration, TaskModule, TaskVerdict } from '../../src/widgets/tasks';
import { propertySeed } from './property';

const modules = import.meta.glob<{ default: TaskModule }>('../../src/widgets/*/tasks.ts', { eager: true });
const widgets = Object.entries(modules).map(([path, m]) => ({ id: path.split('/').slice(-2)[0], module: m.default }));
const SEED = propertySeed();
const KEBAB = /^[a-z0-9]+(-[a-z0-9]+)*$/;

type State = Record<string, unknown>;
/** A deep copy (a check must not see, nor change, another test's arrays). */
const clone = <T>(x: T): T => structuredClone(x);
/** The state a task opens with: the schema's defaults, then its start patch. */
const startOf = (schema: Schema, task: TaskDeclaration<State>): State => ({ ...clone(defaults(schema)), ...clone(task.start ?? {}) });
const apply = (state: State, patch: Partial<State>): State => ({ ...clone(state), ...clone(patch) });
/** The state as a link carries it: written to URL parameters and read back (what Copy link does). */
const throughLink = (schema: Schema, state: State): State => {
  const { patch, problems } = parsePatch(schema, new Map(serializeState(schema, state as never)));
  expect(problems).toEqual([]);
  return { ...state, ...patch };
};

function expectVerdict(v: TaskVerdict<string>): void {
  expect(v.score).toBeGreaterThanOrEqual(0);
  expect(v.score).toBeLessThanOrEqual(1);
  expect(v.score === 1).toBe(v.solved);
  if (v.solved) expect(v.mistake).toBeUndefined();
}

/** Every field a patch names is the schema's, and its value passes the schema's own limits (the URL codec). */
function expectWithinSchema(schema: Schema, state: State, patch: Partial<State>): void {
  for (const key of Object.keys(patch)) expect(Object.keys(schema)).toContain(key);
  const written = serializeState(schema, state as never).filter(([k]) => k in patch);
  expect(parsePatch(schema, new Map(written)).problems).toEqual([]);
}

/** A state like `base` (same list lengths) with every number, flag and choice drawn at random within the schema. */
function stateArbitrary(schema: Schema, base: State): fc.Arbitrary<State> {
  const num = (f: { min?: number; max?: number; integer?: boolean }) =>
    f.integer ? fc.integer({ min: f.min ?? -50, max: f.max ?? 50 }) : fc.double({ min: f.min ?? -50, max: f.max ?? 50, noNaN: true, noDefaultInfinity: true });
  const field = (f: Field, value: unknown): fc.Arbitrary<unknown> => {
    switch (f.kind) {
      case 'vec':
        return fc.tuple(...(value as number[]).map(() => num(f)));
      case 'number':
        return num(f);
      case 'points':
        return fc.tuple(...(value as number[][]).map((p) => fc.tuple(...p.map(() => num(f)))));
      case 'bool':
        return fc.boolean();
      case 'choice':
        return fc.constantFrom(...f.values);
      case 'choices':
        return fc.tuple(...(value as string[]).map(() => fc.constantFrom(...f.values)));
      default:
        return fc.constant(value);
    }
  };
  return fc.record(Object.fromEntries(Object.entries(schema).map(([k, f]) => [k, field(f, base[k])]))) as fc.Arbitrary<State>;
}

describe('practice tasks: every widget declares at least two', () => {
  it('finds a task file in every widget folder (the test fixtures aside)', () => {
    const dir = resolve(__dirname, '../../src/widgets');
    const folders = readdirSync(dir).filter((name) => !name.startsWith('fixture-') && existsSync(join(dir, name, 'index.ts')));
    const missing = folders.filter((id) => !widgets.some((w) => w.id === id));
    expect(missing).toEqual([]);
    expect(widgets.length).toBeGreaterThanOrEqual(20);
  });
  for (const { id, module } of widgets) {
    it(`${id}: at least two tasks, ids kebab-case and unique`, () => {
      expect(module.tasks.length).toBeGreaterThanOrEqual(2);
      const ids = module.tasks.map((t) => t.id);
      for (const tid of ids) expect(tid).toMatch(KEBAB);
      expect(new Set(ids).size).toBe(ids.length);
    });
  }
});

for (const { id, module } of widgets) {
  const schema = module.schema;
  describe(`tasks of ${id}`, () => {
    for (const raw of module.tasks) {
      const task = raw as TaskDeclaration<State>;
      const mistakes = Object.keys(task.mistakes);
      describe(task.id, () => {
        it('has its words in English and Polish, the same hints in both, one per declared mistake', () => {
          for (const lang of ['en', 'pl'] as const) {
            const t = task.text[lang];
            expect(t.title.trim()).not.toBe('');
            expect(t.prompt.trim()).not.toBe('');
            expect(Object.keys(t.hints).sort()).toEqual([...mistakes].sort());
            for (const h of Object.values<string>(t.hints)) expect(h.trim()).not.toBe('');
          }
          expect(task.text.pl.title).not.toBe(task.text.en.title);
          expect(task.text.pl.prompt).not.toBe(task.text.en.prompt);
          expect(mistakes.length).toBeGreaterThanOrEqual(1);
        });

        it('opens unsolved, from a start patch within the schema', () => {
          const start = startOf(schema, task);
          expectWithinSchema(schema, start, task.start ?? {});
          const v = task.check(start);
          expectVerdict(v);
          expect(v.solved).toBe(false);
        });

        it('is solved by its model answer (score 1), also through a copied link', () => {
          const start = startOf(schema, task);
          const patch = task.answer(clone(start));
          const answered = apply(start, patch);
          expectWithinSchema(schema, answered, patch);
          const v = task.check(answered);
          expectVerdict(v);
          expect(v).toEqual({ score: 1, solved: true });
          expect(task.check(throughLink(schema, answered)).solved).toBe(true);
        });

        for (const key of mistakes) {
          it(`recognises the mistake “${key}” and gives its hint`, () => {
            const start = startOf(schema, task);
            const patch = task.mistakes[key as never] as Partial<State>;
            const wrong = apply(start, patch);
            expectWithinSchema(schema, wrong, patch);
            const v = task.check(wrong);
            expectVerdict(v);
            expect(v.solved).toBe(false);
            expect(v.mistake).toBe(key);
            expect(task.text.en.hints[key as never]).toBeTruthy();
          });
        }

        it('is solved by its model answer from every declared mistake too (Show solution starts from where the student is)', () => {
          const start = startOf(schema, task);
          for (const key of mistakes) {
            const wrong = apply(start, task.mistakes[key as never] as Partial<State>);
            const patch = task.answer(clone(wrong));
            const fixed = apply(wrong, patch);
            expectWithinSchema(schema, fixed, patch);
            expect(task.check(fixed), `from the mistake “${key}”`).toEqual({ score: 1, solved: true });
          }
        });

        it('scores any state of the schema in [0, 1], 1 exactly when solved, naming only declared mistakes', () => {
          const start = startOf(schema, task);
          fc.assert(
            fc.property(stateArbitrary(schema, start), (st) => {
              const v = task.check(st);
              expectVerdict(v);
              if (v.mistake !== undefined) expect(mistakes).toContain(v.mistake);
            }),
            { numRuns: 40, ...(SEED === undefined ? {} : { seed: SEED }) },
          );
        });
      });
    }
  });
}

// ---- Properties of particular tasks: a check is invariant to what its prompt says it ignores ---------------------

const byId = (widget: string, task: string) => {
  const m = widgets.find((w) => w.id === widget)!.module;
  const t = m.tasks.find((x) => x.id === task)! as TaskDeclaration<State>;
  return { schema: m.schema, task: t, start: startOf(m.schema, t) };
};
const runs = { numRuns: 30, ...(SEED === undefined ? {} : { seed: SEED }) };

describe('task properties', () => {
  it('scene-graph / slide-order-first-wrong: the upper arm is the first misplaced part whatever x of the base (translations commute)', () => {
    const { task, start } = byId('scene-graph', 'slide-order-first-wrong');
    const answer = apply(start, task.answer(start));
    fc.assert(
      fc.property(fc.double({ min: -4, max: 6, noNaN: true }), (x) => {
        const st = { ...answer, baseX: x };
        expect(task.check(st).solved).toBe(true);
        expect(task.answer(st)).toEqual(task.answer(answer));
      }),
      runs,
    );
  });
  it('motion / constant-speed: timing by arc length solves it whatever the path (distinct points)', () => {
    const { task, start } = byId('motion', 'constant-speed');
    const pts = fc.array(fc.tuple(fc.integer({ min: -50, max: 50 }), fc.integer({ min: -30, max: 30 })), { minLength: 2, maxLength: 12 });
    fc.assert(
      fc.property(pts, fc.constantFrom('catmull-rom', 'bezier'), (list, curve) => {
        fc.pre(list.every((p, i) => i === 0 || p[0] !== list[i - 1][0] || p[1] !== list[i - 1][1]));
        const st = { ...start, points: list.map(([x, y]) => [x / 10, y / 10]), curve, timing: 'arc' };
        expect(task.check(st).solved).toBe(true);
      }),
      runs,
    );
  });
  it('bspline / only-the-last-two: moving P9 by any vector solves it; moving any other single point does not', () => {
    const { task, start } = byId('bspline', 'only-the-last-two');
    const P = start.points as number[][];
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 10 }), fc.integer({ min: 1, max: 30 }), fc.integer({ min: -30, max: 30 }), (i, dx, dy) => {
        const points = P.map((p, k) => (k === i ? [p[0] + dx / 10, p[1] + dy / 10] : [...p]));
        expect(task.check({ ...start, points }).solved).toBe(i === 9);
      }),
      runs,
    );
  });
  it('parametric / type-an-ellipse: any phase of the ellipse over one full turn is solved; the same over half a turn is not', () => {
    const { task, start } = byId('parametric', 'type-an-ellipse');
    fc.assert(
      fc.property(fc.integer({ min: -300, max: 300 }), (c) => {
        const phase = (c / 100).toString();
        const st = { ...start, x: `cos(t + ${phase})`, y: `1.5sin(t + ${phase})`, from: '0', to: '2pi' };
        expect(task.check(st).solved).toBe(true);
        expect(task.check({ ...st, to: 'pi' })).toMatchObject({ solved: false, mistake: 'not-once' });
      }),
      runs,
    );
  });
  it('parallel-transport / v0-along-binormal: φ₀ = 90° puts V⃗₀ on B̂₀ whatever the curve (random control points)', () => {
    const { task, start } = byId('parallel-transport', 'v0-along-binormal');
    const pt = fc.tuple(fc.integer({ min: -40, max: 40 }), fc.integer({ min: -40, max: 40 }), fc.integer({ min: -40, max: 40 }));
    fc.assert(
      fc.property(fc.array(pt, { minLength: 4, maxLength: 8 }), (list) => {
        const points = list.map((p) => p.map((x) => x / 10));
        fc.pre(points.every((p, i) => i === 0 || Math.hypot(p[0] - points[i - 1][0], p[1] - points[i - 1][1], p[2] - points[i - 1][2]) > 0.5));
        const st = { ...start, points, phi: 90 };
        expect(task.check(st).solved).toBe(true);
        expect(task.check({ ...st, phi: -90 }).mistake).toBe('minus-b');
      }),
      runs,
    );
  });
});

// ---- A task file loads without its widget's mount code: its imports reach no widget index, no render, no DOM part ----
describe('task files load without mount code', () => {
  const src = resolve(__dirname, '../../src');
  /** The parts of src/ui a task chunk may load: the string tables, the curve presets, the timeline's speeds (all DOM-free); a widget's own strings table may be read by its schema (refusal messages). */
  const ALLOWED_UI = new Set(['ui/i18n.ts', 'ui/curve-presets.ts', 'ui/timeline-speeds.ts']);
  const resolveSpec = (from: string, spec: string) => {
    const base = resolve(dirname(from), spec);
    for (const candidate of [`${base}.ts`, join(base, 'index.ts'), base]) if (existsSync(candidate) && candidate.endsWith('.ts')) return candidate;
    return null;
  };
  function reach(file: string, seen = new Set<string>()): Set<string> {
    if (seen.has(file)) return seen;
    seen.add(file);
    const code = readFileSync(file, 'utf8').replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');
    for (const m of code.matchAll(/^(?:import|export)\s+(?!type\b)[^'"]*?from\s*['"](\.[^'"]+)['"]|^import\s*['"](\.[^'"]+)['"]/gm)) {
      const spec = m[1] ?? m[2];
      if (spec.endsWith('.css')) {
        seen.add(resolve(dirname(file), spec));
        continue;
      }
      const target = resolveSpec(file, spec);
      if (target) reach(target, seen);
    }
    return seen;
  }
  for (const path of Object.keys(modules)) {
    const file = resolve(__dirname, path);
    it(`${relative(src, file)} reaches only core, widget schemas and DOM-free tables`, () => {
      for (const f of reach(file)) {
        const rel = relative(src, f).split(sep).join('/');
        const ok = rel.startsWith('core/') || ALLOWED_UI.has(rel) || /^widgets\/([^/]+\/)?(schema|tasks|task-kit|strings)\.ts$/.test(rel);
        expect(ok, `${relative(src, file)} loads ${rel}`).toBe(true);
      }
    });
  }
});
