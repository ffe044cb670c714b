import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { WIDGETS, widgets } from '../../src/widgets/registry';
import { parseState, serializeState, type Field, type Schema } from '../../src/widgets/schema';

/**
 * Every registered widget's URL codec against random and hostile parameters (the registry decides which
 * widgets: a new widget is covered by being registered). Parsing never throws, always yields a state that
 * satisfies the schema (it round-trips with no problem), names each refused parameter, and never lets a
 * value reach the prototype chain.
 */
const HOSTILE = [
  '<img src=x onerror=alert(1)>',
  'javascript:alert(1)',
  '{"__proto__":{"polluted":1}}',
  '__proto__',
  'constructor',
  'NaN',
  'Infinity',
  '-Infinity',
  '1e400',
  '',
  ' ',
  ',,,',
  ';;;',
  '0x1f',
  '1,2,3,4,5,6,7,8,9,10,11,12',
  '１,２',
  '\u0000',
  '%00',
  'a'.repeat(5000),
  Array.from({ length: 400 }, (_, i) => `${i},${i}`).join(';'),
];

function satisfies(f: Field, v: unknown): boolean {
  const inRange = (x: number) => Number.isFinite(x) && (f.kind === 'bool' || f.kind === 'choice' || f.kind === 'choices' || f.kind === 'coded' || f.kind === 'text' || ((f.min === undefined || x >= f.min) && (f.max === undefined || x <= f.max)));
  switch (f.kind) {
    case 'vec':
      return Array.isArray(v) && v.length === f.dim && v.every((x) => typeof x === 'number' && inRange(x));
    case 'number':
      return typeof v === 'number' && inRange(v) && (!f.integer || Number.isInteger(v));
    case 'points':
      return Array.isArray(v) && v.length >= f.minCount && v.length <= f.maxCount && v.every((p) => Array.isArray(p) && p.length === f.dim && p.every((x) => typeof x === 'number' && inRange(x)));
    case 'bool':
      return typeof v === 'boolean';
    case 'choice':
      return typeof v === 'string' && f.values.includes(v);
    case 'choices':
      return Array.isArray(v) && v.length >= f.minCount && v.length <= f.maxCount && v.every((x) => typeof x === 'string' && f.values.includes(x));
    case 'coded': {
      // A structured value is valid when its own text form is accepted again and reads back the same.
      const again = f.parse(f.format(v));
      return 'value' in again && f.format(again.value) === f.format(v);
    }
    case 'text':
      // At most maxLength characters, none of them a control character (C0, DEL, C1).
      return typeof v === 'string' && v.length <= f.maxLength && ![...v].some((c) => c.charCodeAt(0) < 0x20 || (c.charCodeAt(0) >= 0x7f && c.charCodeAt(0) <= 0x9f));
  }
}

describe('URL state of every widget under hostile input', async () => {
  const entries = widgets(true);
  const modules = await Promise.all(entries.map(async (w) => [w.id, (await w.load()).schema] as const));

  it('covers every registered widget', () => {
    expect(modules.map(([id]) => id)).toEqual(entries.map((w) => w.id));
    expect(WIDGETS.length).toBeGreaterThan(0);
  });

  it.each(modules)('%s: defaults satisfy the schema and round-trip', (_, schema: Schema) => {
    const { state, problems } = parseState(schema, () => null);
    expect(problems).toEqual([]);
    for (const [k, f] of Object.entries(schema)) expect(satisfies(f, (state as Record<string, unknown>)[k]), k).toBe(true);
    const pairs = new Map(serializeState(schema, state));
    expect(parseState(schema, (k) => pairs.get(k) ?? null).problems).toEqual([]);
  });

  it.each(modules)('%s: random and hostile parameters never throw, give a valid state and name each refusal', (_, schema: Schema) => {
    const keys = Object.keys(schema);
    const value = fc.oneof(fc.constantFrom(...HOSTILE), fc.string({ maxLength: 40 }), fc.double().map(String), fc.array(fc.double({ min: -1e3, max: 1e3 }), { maxLength: 5 }).map((a) => a.join(',')));
    fc.assert(
      fc.property(fc.dictionary(fc.constantFrom(...keys, '__proto__', 'constructor', 'toString'), value, { maxKeys: keys.length + 3 }), (params) => {
        const get = (k: string) => (Object.prototype.hasOwnProperty.call(params, k) ? params[k] : null);
        const { state, problems } = parseState(schema, get);
        for (const [k, f] of Object.entries(schema)) expect(satisfies(f, (state as Record<string, unknown>)[k]), k).toBe(true);
        // Every problem names a parameter that was given.
        for (const p of problems) expect(keys.some((k) => p.includes(`“${k}=`))).toBe(true);
        // Each given schema parameter is either taken as written (it round-trips) or named in a problem.
        for (const k of keys) {
          if (!Object.prototype.hasOwnProperty.call(params, k)) continue;
          const refused = problems.some((p) => p.startsWith(`“${k}=`));
          if (refused) continue;
          const alone = parseState(schema, (q) => (q === k ? params[k] : null));
          expect(alone.problems, k).toEqual([]);
        }
        expect(({} as Record<string, unknown>).polluted).toBeUndefined();
      }),
      { numRuns: 60 },
    );
  });
});
