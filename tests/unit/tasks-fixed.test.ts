import fc from 'fast-check';
import { readdirSync, readFileSync, existsSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { mergeRecord } from '../../src/app/task-scores';
import { resultsFile } from '../../src/app/task-sheet';
import { defaults, type Schema } from '../../src/widgets/schema';
import type { TaskDeclaration, TaskModule } from '../../src/widgets/tasks';
import arm from '../../src/widgets/arm/tasks';
import bezier from '../../src/widgets/bezier/tasks';
import continuity from '../../src/widgets/continuity/tasks';
import hermite from '../../src/widgets/hermite/tasks';
import { prop } from './property';

/**
 * The tricky conditions of the five tasks issue 30 fixes, against states built here from the conditions
 * themselves (a rotation by a known angle, a tangent scaled by a known factor, a point moved by a known
 * offset). The author test (tests/unit/tasks.test.ts) runs every declaration's answer, start and mistakes.
 */

type State = Record<string, unknown>;
function taskOf(module: TaskModule, id: string): { task: TaskDeclaration<State>; base: State } {
  const task = module.tasks.find((t) => t.id === id) as TaskDeclaration<State> | undefined;
  if (!task) throw new Error(`no task ${id}`);
  return { task, base: { ...defaults(module.schema as Schema), ...(task.start ?? {}) } };
}
const verdict = (module: TaskModule, id: string, patch: State) => {
  const { task, base } = taskOf(module, id);
  return task.check({ ...base, ...patch });
};

const deg = Math.PI / 180;
const dir = (angle: number, length: number) => [length * Math.cos(angle * deg), length * Math.sin(angle * deg)];

describe('continuity: c1 and g1-not-c1', () => {
  // The joint P3 = P4 with P2 and P5 on a line through it: P5 = P3 + k·(P3 − P2) makes the second tangent
  // 3(P5 − P4) = k times the first, 3(P3 − P2): same direction for k > 0, C¹ exactly at k = 1.
  const joint = (p2: number[], p3: number[], k: number, turn = 0) => {
    const d = [p3[0] - p2[0], p3[1] - p2[1]];
    const c = Math.cos(turn * deg), s = Math.sin(turn * deg);
    const p5 = [p3[0] + k * (c * d[0] - s * d[1]), p3[1] + k * (s * d[0] + c * d[1])];
    return [[-6, -1], [-5, 2], p2, p3, [...p3], p5, [3.5, 2.6], [6, 0.6]];
  };
  const point = fc.tuple(fc.double({ min: -8, max: 8, noNaN: true }), fc.double({ min: -8, max: 8, noNaN: true }));
  const apart = (a: number[], b: number[]) => Math.hypot(a[0] - b[0], a[1] - b[1]) > 0.5;

  prop([point, point])('c1: P5 = 2P3 − P2 is solved wherever the joint is', (p2, p3) => {
    fc.pre(apart(p2, p3));
    expect(verdict(continuity, 'c1', { points: joint(p2, p3, 1) })).toEqual({ score: 1, solved: true });
  });
  prop([point, point, fc.oneof(fc.double({ min: 0.2, max: 0.9, noNaN: true }), fc.double({ min: 1.1, max: 3, noNaN: true }))])(
    'c1: a G¹ joint whose tangents differ in length is not solved, and its hint says G¹, not C¹',
    (p2, p3, k) => {
      fc.pre(apart(p2, p3));
      const v = verdict(continuity, 'c1', { points: joint(p2, p3, k) });
      expect(v.solved).toBe(false);
      expect(v.score).toBeLessThan(1);
      expect(v.mistake).toBe('g1-lengths');
    },
  );
  it('c1: a corner (the tangent turned 10°) and an open joint are their own mistakes', () => {
    expect(verdict(continuity, 'c1', { points: joint([-2.2, 2.4], [-0.5, 0], 1, 10) }).mistake).toBe('corner');
    const open = joint([-2.2, 2.4], [-0.5, 0], 1);
    open[4] = [0, 0];
    expect(verdict(continuity, 'c1', { points: open }).mistake).toBe('apart');
  });
  it('g1-not-c1: the 5 % rule, relative to the longer tangent, on both sides of equal', () => {
    const p2 = [-2.2, 2.4], p3 = [-0.5, 0];
    // |1 − k| / max(1, k): 4.8 % and 4.94 % are within the rule, 5.12 % and 6 % are not.
    for (const k of [1, 0.952, 1.052]) expect(verdict(continuity, 'g1-not-c1', { points: joint(p2, p3, k) }), `k = ${k}`).toMatchObject({ solved: false, mistake: 'equal-lengths' });
    for (const k of [0.94, 1.054, 0.5, 2]) expect(verdict(continuity, 'g1-not-c1', { points: joint(p2, p3, k) }), `k = ${k}`).toEqual({ score: 1, solved: true });
    // Same lengths ratio but the direction turned: a corner, not G¹.
    expect(verdict(continuity, 'g1-not-c1', { points: joint(p2, p3, 0.5, 8) }).mistake).toBe('corner');
    // Pointing back (a cusp): not the same direction either.
    expect(verdict(continuity, 'g1-not-c1', { points: joint(p2, p3, -0.5) }).solved).toBe(false);
  });
});

describe('hermite: level-then-up (each direction within 2°, angles mod 360)', () => {
  const lengths = fc.double({ min: 0.3, max: 200, noNaN: true });
  prop([fc.double({ min: -1.99, max: 1.99, noNaN: true }), fc.double({ min: -1.99, max: 1.99, noNaN: true }), lengths, lengths])(
    'v0 within 2° of +x and v1 within 2° of +y, at any length: solved (−1.9° is 358.1°)',
    (e0, e1, l0, l1) => {
      expect(verdict(hermite, 'level-then-up', { v0: dir(e0, l0), v1: dir(90 + e1, l1) })).toEqual({ score: 1, solved: true });
      // The same directions a whole turn round.
      expect(verdict(hermite, 'level-then-up', { v0: dir(e0 + 360, l0), v1: dir(e1 - 270, l1) }).solved).toBe(true);
    },
  );
  prop([fc.double({ min: 2.05, max: 178, noNaN: true }), fc.boolean(), lengths])('a tangent more than 2° off, either way round, is not solved', (e, clockwise, l) => {
    const off = clockwise ? -e : e;
    expect(verdict(hermite, 'level-then-up', { v0: dir(off, l), v1: dir(90, l) }).solved).toBe(false);
    expect(verdict(hermite, 'level-then-up', { v0: dir(0, l), v1: dir(90 + off, l) }).solved).toBe(false);
  });
  it('names the mistakes: swapped, reversed, zero', () => {
    expect(verdict(hermite, 'level-then-up', { v0: [0, 5], v1: [5, 0] }).mistake).toBe('swapped');
    expect(verdict(hermite, 'level-then-up', { v0: [5, 0], v1: [0, -5] }).mistake).toBe('reversed');
    expect(verdict(hermite, 'level-then-up', { v0: [0, 0], v1: [0, 5] }).mistake).toBe('v0-zero');
  });
});

describe('bezier: as-hermite (P1 = P0 + v0/3, P2 = P3 − v1/3 within 0.1, wherever P0 and P3 are)', () => {
  const coord = fc.double({ min: -40, max: 40, noNaN: true });
  // An offset of known length r in a known direction.
  const offset = (r: number, a: number) => dir(a, r);
  prop([coord, coord, coord, coord, fc.double({ min: 0, max: 0.099, noNaN: true }), fc.double({ min: 0, max: 360, noNaN: true })])(
    'solved within 0.1 of P0 + (2, 0) and P3 − (0, 2)',
    (x0, y0, x3, y3, r, a) => {
      const [dx, dy] = offset(r, a);
      const points = [[x0, y0], [x0 + 2 + dx, y0 + dy], [x3 - dy, y3 - 2 + dx], [x3, y3]];
      expect(verdict(bezier, 'as-hermite', { points })).toEqual({ score: 1, solved: true });
    },
  );
  prop([coord, coord, coord, coord, fc.double({ min: 0.101, max: 5, noNaN: true }), fc.double({ min: 0, max: 360, noNaN: true }), fc.boolean()])(
    'not solved when either point is more than 0.1 away',
    (x0, y0, x3, y3, r, a, first) => {
      const [dx, dy] = offset(r, a);
      const p1 = first ? [x0 + 2 + dx, y0 + dy] : [x0 + 2, y0];
      const p2 = first ? [x3, y3 - 2] : [x3 + dx, y3 - 2 + dy];
      const v = verdict(bezier, 'as-hermite', { points: [[x0, y0], p1, p2, [x3, y3]] });
      expect(v.solved).toBe(false);
      expect(v.score).toBeLessThan(1);
    },
  );
  it('recognises the forgotten third, the wrong side and a curve that is no longer a cubic', () => {
    expect(verdict(bezier, 'as-hermite', { points: [[1, 1], [7, 1], [5, 3], [5, 5]] }).mistake).toBe('no-third');
    expect(verdict(bezier, 'as-hermite', { points: [[1, 1], [3, 1], [5, 7], [5, 5]] }).mistake).toBe('wrong-side');
    expect(verdict(bezier, 'as-hermite', { points: [[1, 1], [3, 1], [4, 2], [5, 3], [5, 5]] })).toMatchObject({ solved: false, mistake: 'not-cubic' });
  });
});

describe('arm: upright (β ≡ 0 and α − β ≡ 90 mod 360, each within 2°, whatever S is)', () => {
  const small = fc.double({ min: -1.99, max: 1.99, noNaN: true });
  const turns = fc.integer({ min: -3, max: 3 });
  const S = fc.tuple(fc.double({ min: -20, max: 20, noNaN: true }), fc.double({ min: -20, max: 20, noNaN: true }));
  prop([small, small, turns, turns, S])('solved for β = e + 360m and α = β + 90 + f + 360n', (e, f, m, n, s) => {
    const beta = e + 360 * m;
    const alpha = beta + 90 + f + 360 * n;
    expect(verdict(arm, 'upright', { alpha, beta, S: [...s] })).toEqual({ score: 1, solved: true });
  });
  prop([fc.double({ min: 2.05, max: 178, noNaN: true }), fc.boolean(), turns])('not solved when either angle is more than 2° off (mod 360)', (e, negative, m) => {
    const off = (negative ? -e : e) + 360 * m;
    expect(verdict(arm, 'upright', { alpha: 90 + off, beta: off }).solved).toBe(false);
    expect(verdict(arm, 'upright', { alpha: 90 + off, beta: 0 }).solved).toBe(false);
  });
  it('names the mistake of an absolute α and of a forearm pointing down', () => {
    expect(verdict(arm, 'upright', { alpha: 90, beta: 30 }).mistake).toBe('alpha-absolute');
    expect(verdict(arm, 'upright', { alpha: -90, beta: 0 }).mistake).toBe('down');
    expect(verdict(arm, 'upright', { alpha: 270, beta: 360 }).mistake).toBe('down');
  });
});

describe('task results', () => {
  it('keeps the best score and its link; a check after Show solution raises neither', () => {
    const a = mergeRecord(undefined, { score: 0.3, solved: false, shown: false, link: 'L1' }, 't1');
    expect(a).toEqual({ best: 0.3, solved: false, shown: false, link: 'L1', at: 't1' });
    const b = mergeRecord(a, { score: 1, solved: true, shown: true, link: 'L2' }, 't2');
    expect(b).toEqual({ best: 0.3, solved: false, shown: true, link: 'L1', at: 't2' });
    const c = mergeRecord(b, { score: 1, solved: true, shown: false, link: 'L3' }, 't3');
    expect(c).toEqual({ best: 1, solved: true, shown: true, link: 'L3', at: 't3' });
    expect(mergeRecord(c, { score: 0.5, solved: false, shown: false, link: 'L4' }, 't4')).toMatchObject({ best: 1, solved: true, link: 'L3' });
  });
  it('writes every task to the results file, tried or not', () => {
    const rec = mergeRecord(undefined, { score: 0.6, solved: false, shown: false, link: 'https://x/?embed=continuity&task=c1' }, '2026-12-24T00:00:00.000Z');
    const file = resultsFile([{ widget: 'continuity', task: 'c1', title: 'C1' }, { widget: 'arm', task: 'upright', title: 'U' }], new Map([['continuity/c1', rec]]), 'en', new Date(0));
    expect(file.results).toEqual([
      { widget: 'continuity', task: 'c1', title: 'C1', best: 0.6, solved: false, shown: false, answer: 'https://x/?embed=continuity&task=c1', checked: '2026-12-24T00:00:00.000Z' },
      { widget: 'arm', task: 'upright', title: 'U', best: null, solved: false, shown: false, answer: null, checked: null },
    ]);
    expect(file.generated).toBe('1970-01-01T00:00:00.000Z');
  });
});

describe('task loaders', () => {
  it('every src/widgets/<id>/tasks.ts has its line in task-loaders.ts, and every line its file', () => {
    const dir = resolve(__dirname, '../../src/widgets');
    const files = readdirSync(dir, { withFileTypes: true })
      .filter((d) => d.isDirectory() && existsSync(join(dir, d.name, 'tasks.ts')))
      .map((d) => d.name)
      .sort();
    const loaders = readFileSync(join(dir, 'task-loaders.ts'), 'utf8');
    const lines = [...loaders.matchAll(/'?([a-z0-9-]+)'?: \(\) => import\('\.\/([a-z0-9-]+)\/tasks'\)/g)];
    for (const [, key, folder] of lines) expect(folder, `the loader '${key}' imports ./${folder}/tasks`).toBe(key);
    expect(lines.map((m) => m[1]).sort()).toEqual(files);
    expect(files).toEqual(expect.arrayContaining(['arm', 'bezier', 'continuity', 'hermite']));
  });
});
