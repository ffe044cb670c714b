import { readdirSync, existsSync } from 'node:fs';
import { join } from 'node:path';
import { BoxGeometry, Group, Mesh, MeshBasicMaterial } from 'three';
import { describe, expect, it } from 'vitest';
import { APP_STRINGS } from '../../src/app/strings';
import { clampToRectInto } from '../../src/core/rect';
import { DISPOSED_BY_OWNER, Scope } from '../../src/render/scope';
import { fill, LANGS, type StringTable } from '../../src/ui/i18n';
import { nearestSegmentInsert } from '../../src/ui/point-list';
import { int, parseState, points2, points3, serializeState } from '../../src/widgets/schema';

describe('Scope (automatic disposal)', () => {
  it('disposes last-in first-out, once, and child scopes with their parent', () => {
    const order: string[] = [];
    const scope = new Scope();
    scope.onDispose(() => order.push('first'));
    const child = scope.child();
    child.onDispose(() => order.push('child'));
    scope.add({ dispose: () => order.push('part') });
    scope.dispose();
    scope.dispose();
    expect(order).toEqual(['part', 'child', 'first']);
    expect(child.isDisposed).toBe(true);
  });
  it('runs every cleanup even when one throws, then rethrows the first error', () => {
    const order: string[] = [];
    const scope = new Scope();
    scope.onDispose(() => order.push('a'));
    scope.onDispose(() => {
      throw new Error('boom');
    });
    scope.onDispose(() => order.push('c'));
    expect(() => scope.dispose()).toThrow('boom');
    expect(order).toEqual(['c', 'a']);
  });
  it('disposes a newcomer at once when already disposed', () => {
    const scope = new Scope();
    scope.dispose();
    let done = false;
    scope.onDispose(() => (done = true));
    expect(done).toBe(true);
  });
  it('frees every geometry and material of a three.js subtree once, and removes it from its parent', () => {
    const scope = new Scope();
    const parent = new Group();
    const shared = new BoxGeometry();
    const material = new MeshBasicMaterial();
    const root = new Group();
    root.add(new Mesh(shared, material), new Mesh(shared, new MeshBasicMaterial()));
    parent.add(scope.object(root));
    const disposed: string[] = [];
    shared.addEventListener('dispose', () => disposed.push('geometry'));
    material.addEventListener('dispose', () => disposed.push('material'));
    scope.dispose();
    expect(root.parent).toBeNull();
    expect(disposed.sort()).toEqual(['geometry', 'material']);
  });
  it('leaves an object its part frees (DISPOSED_BY_OWNER) to that part', () => {
    const scope = new Scope();
    const root = new Group();
    const owned = new Mesh(new BoxGeometry(), new MeshBasicMaterial());
    owned.userData[DISPOSED_BY_OWNER] = true;
    const plain = new Mesh(new BoxGeometry(), new MeshBasicMaterial());
    root.add(owned, plain);
    scope.object(root);
    const disposed: string[] = [];
    owned.material.addEventListener('dispose', () => disposed.push('owned'));
    plain.material.addEventListener('dispose', () => disposed.push('plain'));
    scope.dispose();
    expect(disposed).toEqual(['plain']);
  });
});

describe('point lists in the URL', () => {
  const schema = {
    P: points2([[0, 0], [1, 1], [2, 0]], { minCount: 2, maxCount: 4, min: -10, max: 10 }),
    Q: points3([[0, 0, 0], [1, 2, 3]], { minCount: 2, maxCount: 3 }),
    n: int(3, 1, 10),
  };
  const from = (params: Record<string, string>) => (k: string) => (k in params ? params[k] : null);
  it('reads x,y;x,y lists and writes them back', () => {
    const { state, problems } = parseState(schema, from({ P: '1,2;-3.5,4', Q: '1,2,3;4,5,6;7,8,9', n: '7' }));
    expect(problems).toEqual([]);
    expect(state.P).toEqual([[1, 2], [-3.5, 4]]);
    expect(state.Q).toEqual([[1, 2, 3], [4, 5, 6], [7, 8, 9]]);
    expect(state.n).toBe(7);
    const pairs = Object.fromEntries(serializeState(schema, state));
    expect(pairs.P).toBe('1,2;-3.5,4');
    expect(pairs.Q).toBe('1,2,3;4,5,6;7,8,9');
  });
  it('falls back to the default list with a message for bad entries, counts and ranges', () => {
    for (const bad of ['1,2', '1,2;3', '1,2;a,b', '1,2;3,4;5,6;7,8;9,9', '1,2;11,0', '1,2;;3,4', '1,2,3;4,5']) {
      const { state, problems } = parseState(schema, from({ P: bad }));
      expect(problems, bad).toHaveLength(1);
      expect(problems[0]).toContain('2 to 4 points');
      expect(state.P).toEqual([[0, 0], [1, 1], [2, 0]]);
    }
    expect(parseState(schema, from({ n: '2.5' })).problems[0]).toContain('whole number');
  });
  it('gives each parse its own copy of the default list', () => {
    const a = parseState(schema, from({})).state;
    a.P[0][0] = 99;
    expect(parseState(schema, from({})).state.P[0][0]).toBe(0);
  });
});

describe('where a new point joins a polygon', () => {
  const square = [[0, 0], [4, 0], [4, 4], [0, 4]];
  it('inserts into the nearest segment, or extends an open polygon beyond its ends', () => {
    expect(nearestSegmentInsert(square, [2, -0.5], false)).toBe(1);
    expect(nearestSegmentInsert(square, [4.5, 2], false)).toBe(2);
    expect(nearestSegmentInsert(square, [-0.5, 3], false)).toBe(4); // near the (absent) closing side: after the last point
    expect(nearestSegmentInsert(square, [-0.5, 2], true)).toBe(4); // the closing side itself
    expect(nearestSegmentInsert(square, [-1, -1], false)).toBe(0); // before the first point
    expect(nearestSegmentInsert([[0, 0]], [1, 1], false)).toBe(1);
  });
});

describe('clampToRectInto', () => {
  it('clamps x and y, copies the rest, may alias, and centres in an empty rectangle', () => {
    const p = [5, -5, 7];
    expect(clampToRectInto(p, p, -1, 1, -2, 2)).toBe(p);
    expect(p).toEqual([1, -2, 7]);
    expect(clampToRectInto([0, 0], [3, 3], 2, 1, 0, 1)).toEqual([1.5, 1]);
  });
});

describe('string tables', () => {
  // Every table: the app's and each widget's src/widgets/<id>/strings.ts.
  const widgetsDir = join(__dirname, '../../src/widgets');
  const ids = readdirSync(widgetsDir).filter((d) => existsSync(join(widgetsDir, d, 'strings.ts')));
  const tables: Array<[string, () => Promise<StringTable<string>>]> = [
    ['app', async () => APP_STRINGS],
    ...ids.map((id): [string, () => Promise<StringTable<string>>] => [id, async () => (await import(`../../src/widgets/${id}/strings.ts`)).STRINGS]),
    // Loaded with the ribbon's lazy parts, apart from its strings.ts (the embed's JavaScript budget).
    ['ribbon banking', async () => (await import('../../src/widgets/ribbon/lazy-strings')).BANKING_STRINGS],
    ['ribbon three.js option', async () => (await import('../../src/widgets/ribbon/lazy-strings')).THREE_STRINGS],
    ['keyframes key panel', async () => (await import('../../src/widgets/keyframes/lazy-strings')).PANEL_STRINGS],
  ];
  it('covers the widgets that have strings', () => {
    expect(ids).toContain('hermite');
  });
  it.each(tables)('%s: every language has the same keys, none empty, placeholders alike', async (_, load) => {
    const table = await load();
    const keys = Object.keys(table.en).sort();
    for (const lang of LANGS) {
      expect(Object.keys(table[lang]).sort()).toEqual(keys);
      for (const k of keys) {
        expect(table[lang][k].trim().length, `${lang}.${k}`).toBeGreaterThan(0);
        const holes = (s: string) => [...s.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();
        expect(holes(table[lang][k]), `${lang}.${k}`).toEqual(holes(table.en[k]));
        // TeX spans pair up ($…$) in every language.
        expect((table[lang][k].match(/\$/g) ?? []).length % 2, `${lang}.${k}`).toBe(0);
      }
    }
  });
  it('fill replaces known placeholders only', () => {
    expect(fill('{n} of {m} ({x})', { n: 2, m: 'three' })).toBe('2 of three ({x})');
    expect(fill('{constructor}', {})).toBe('{constructor}');
  });
});
