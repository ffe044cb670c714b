import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { WIDGETS } from '../../src/widgets/registry';
import type { StringTable } from '../../src/ui/i18n';

/**
 * Every handle of every widget is named from its strings table, in both languages and in the lecture's notation
 * (issue 28). The handles are enumerated from the source: every call that creates a handle or renames one
 * (`HandleLayer.add` / `.addVector`, `boundPointList`, `curveParameterHandle`, `Handle.setLabel`) and the
 * strings keys its `label` expression reads — directly (`s.p0`, `fill(s.point, …)`, `s[key]` over a literal
 * list) or through the helper that passes a label on (hermite's `tangent(…, s.v0Tip)`, a `const label = …`).
 * The 3D curve editor's points (frenet, parallel-transport, ribbon) are named by its own table, checked the same way.
 */

const CALL = /\.add\(|\.addVector\(|boundPointList\(|curveParameterHandle\(|\.setLabel\(/g;

/** The text of the call starting at `open` (the index of its '('), up to its balanced ')'. */
function callText(src: string, open: number): string {
  let depth = 0;
  for (let i = open; i < src.length; i++) {
    if (src[i] === '(') depth++;
    else if (src[i] === ')' && --depth === 0) return src.slice(open + 1, i);
  }
  throw new Error('unbalanced call');
}

/** The expression of `label:` (or the shorthand `label`) at the top level of a call's argument text. */
function labelExpression(args: string): string | null {
  const m = /\blabel\s*:\s*/.exec(args);
  if (m) {
    let depth = 0;
    const start = m.index + m[0].length;
    for (let i = start; i < args.length; i++) {
      const c = args[i];
      if ('([{'.includes(c)) depth++;
      else if (')]}'.includes(c)) {
        if (depth === 0) return args.slice(start, i).trim();
        depth--;
      } else if (c === ',' && depth === 0) return args.slice(start, i).trim();
    }
    return args.slice(start).trim();
  }
  return /[{,]\s*label\s*[,}]/.test(args) ? 'label' : null;
}

/** The strings keys an expression reads: `s.key`, `s['key']`, `s[name]` with `name` over a literal list. */
function keysOf(expr: string, src: string): string[] {
  const keys = [...expr.matchAll(/\bs\.(\w+)/g), ...expr.matchAll(/\bs\[['"]([^'"]+)['"]\]/g)].map((m) => m[1]);
  for (const m of expr.matchAll(/\bs\[(\w+)\]/g)) {
    const list = new RegExp(`\\(\\[([^\\]]*)\\] as const\\)\\.(?:map|forEach)\\(\\(${m[1]}\\)`).exec(src);
    if (list) keys.push(...[...list[1].matchAll(/'([^']+)'/g)].map((k) => k[1]));
  }
  return keys;
}

/**
 * A bare identifier passed on: the keys in the `const` that defines it, or at the call sites of the helper
 * (the nearest `const f = (…, label, …) =>` before the handle's call) that passes it on.
 */
function keysOfIdentifier(name: string, src: string, at: number): string[] {
  const keys: string[] = [];
  const local = new RegExp(`const ${name} = ([^;]+);`).exec(src);
  if (local) keys.push(...keysOf(local[1], src));
  const helpers = [...src.matchAll(new RegExp(`const (\\w+) = \\([^)]*\\b${name}\\b[^)]*\\) =>`, 'g'))].filter((h) => h.index < at);
  for (const helper of helpers.slice(-1)) {
    for (const call of src.matchAll(new RegExp(`\\b${helper[1]}\\(`, 'g'))) keys.push(...keysOf(callText(src, call.index + call[0].length - 1), src));
  }
  return keys;
}

/** The handles' strings keys of one widget, with the call each came from. */
export function handleLabelKeys(src: string): { keys: string[]; unnamed: string[] } {
  const keys = new Set<string>();
  const unnamed: string[] = [];
  for (const m of src.matchAll(CALL)) {
    const args = callText(src, m.index + m[0].length - 1);
    const isSetLabel = m[0] === '.setLabel(';
    // A spread spec (`{ ...objectHandle, curve }`): its label is in the object it spreads.
    const spread = /\.\.\.(\w+)/.exec(args);
    const spreadArgs = spread ? (new RegExp(`const ${spread[1]} = \\{([^;]*)\\};`).exec(src)?.[1] ?? '') : '';
    const expr = isSetLabel ? args : (labelExpression(args) ?? labelExpression(`{${spreadArgs}}`));
    if (expr === null) continue; // not a handle (a Set's add, a class list's add)
    if (expr === "''" && !isSetLabel) continue; // named right away by setLabel (transforms), checked there
    const found = /^\w+$/.test(expr) && !/^s$/.test(expr) ? keysOfIdentifier(expr, src, m.index) : keysOf(expr, src);
    if (found.length === 0) unnamed.push(`${m[0]}${args.slice(0, 60)}`);
    for (const k of found) keys.add(k);
  }
  return { keys: [...keys], unnamed };
}

/** Placeholders of a template, sorted. */
const placeholders = (t: string) => [...t.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();
/** Only notation (no word of three or more letters): the same in every language, e.g. 'P{i}', 'p0', 'Q(t{i})'. */
const notationOnly = (t: string) => !/\p{L}{3,}/u.test(t.replace(/\{\w+\}/g, ''));
/** Generic names the issue forbids: "Point 1", "Handle 2", "Punkt 3". */
const GENERIC = /^(point|handle|punkt|uchwyt)\s*\{?\w*\}?\s*\d*$/i;

async function stringsOf(id: string): Promise<StringTable<string>> {
  const mod = (await import(`../../src/widgets/${id}/strings.ts`)) as { STRINGS: StringTable<string> };
  return mod.STRINGS;
}

function checkKeys(table: StringTable<string>, keys: readonly string[]): void {
  for (const key of keys) {
    const en = table.en[key];
    const pl = table.pl[key];
    expect(en, `en.${key}`).toBeTruthy();
    expect(pl, `pl.${key}`).toBeTruthy();
    expect(placeholders(pl), `pl.${key} has the placeholders of en.${key}`).toEqual(placeholders(en));
    expect(en, `en.${key} is a generic name`).not.toMatch(GENERIC);
    expect(pl, `pl.${key} is a generic name`).not.toMatch(GENERIC);
    // Words are translated; pure notation is the same in both languages.
    if (!notationOnly(en)) expect(pl, `pl.${key} is English`).not.toBe(en);
  }
}

describe('handle names', () => {
  const withHandles = new Set<string>();
  for (const w of WIDGETS) {
    const src = readFileSync(`src/widgets/${w.id}/index.ts`, 'utf8');
    const { keys, unnamed } = handleLabelKeys(src);
    if (keys.length || unnamed.length) withHandles.add(w.id);
    it(`${w.id}: every handle is named from the strings table, in English and Polish`, async () => {
      expect(unnamed, 'handle calls whose label reads no strings key').toEqual([]);
      checkKeys(await stringsOf(w.id), keys);
    });
  }

  it('the enumeration finds the handles the widgets have (and the 3D curve editor names its points)', async () => {
    // Every widget with a draggable point but three: scene-graph has none, keyframes' keys are the graph
    // editor's, and the three curve-framing widgets' control points are the 3D curve editor's.
    const viaSharedParts = ['scene-graph', 'keyframes', 'frenet', 'ribbon'];
    expect(WIDGETS.map((w) => w.id).filter((id) => !withHandles.has(id) && !viaSharedParts.includes(id))).toEqual([]);
    expect(handleLabelKeys(readFileSync('src/widgets/hermite/index.ts', 'utf8')).keys.sort()).toEqual(['p0', 'p1', 'q', 'v0Tip', 'v1Tip']);
    expect(handleLabelKeys(readFileSync('src/widgets/arm/index.ts', 'utf8')).keys.sort()).toEqual(['S', 'a', 'alphaHandle', 'b', 'betaHandle', 'c']);
    expect(handleLabelKeys(readFileSync('src/widgets/continuity/index.ts', 'utf8')).keys.sort()).toEqual(['jointPoint', 'object', 'point']);
    const editor = readFileSync('src/ui/curve-editor-3d.ts', 'utf8');
    expect(editor).toMatch(/label: \(i\) => s\.point\.replace/);
    const { STRINGS } = await import('../../src/ui/curve-editor-3d');
    checkKeys(STRINGS, ['point']);
  });

  it('a label that reads no strings is caught', () => {
    expect(handleLabelKeys("layer.add({ name: 'p', label: 'Point 1', get, set })").unnamed).toHaveLength(1);
    expect(handleLabelKeys("layer.add({ name: 'p', label: s.p, get, set })")).toEqual({ keys: ['p'], unnamed: [] });
  });
});
