// The author test of the practice tasks (issue 30): every task of every widget, found from the declarations
// (src/widgets/*/tasks.ts), so that a new task file brings its tests with it.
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
  it('finds the task files', () => {
    expect(widgets.length).toBeGreaterThanOrEqual(16);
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
