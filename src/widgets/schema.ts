/**
 * Declarative description of a widget's state, so that one codec reads it from and writes it to URL
 * parameters for every widget. Malformed values fall back to the field's default with a message; parsing
 * never throws. Pure (no DOM): unit-tested in tests/unit/state-schema.test.ts.
 */
import { defineStrings, fill, pick, type Lang } from '../ui/i18n';

export type Field =
  | { readonly kind: 'vec'; readonly dim: 2 | 3; readonly default: readonly number[]; readonly min?: number; readonly max?: number; readonly digits?: number }
  | { readonly kind: 'number'; readonly default: number; readonly min?: number; readonly max?: number; readonly digits?: number; readonly integer?: boolean }
  | {
      /** A variable-length list of points, in the URL as `x,y;x,y;…` (or `x,y,z;…`). */
      readonly kind: 'points';
      readonly dim: 2 | 3;
      readonly default: readonly (readonly number[])[];
      readonly minCount: number;
      readonly maxCount: number;
      /** Range of every coordinate. */
      readonly min?: number;
      readonly max?: number;
      readonly digits?: number;
    }
  | { readonly kind: 'bool'; readonly default: boolean }
  | ChoiceField<string>
  | ChoicesField<string>
  /**
   * Free text of at most maxLength characters (no control characters), e.g. a typed formula. The codec
   * checks only length and characters; what the text means (does it parse?) is the widget's to check.
   */
  | { readonly kind: 'text'; readonly default: string; readonly maxLength: number }
  | CodedField<any>;

/**
 * A structured value with its own compact text form (a keyframe track: keys, interpolations, tangents):
 * the widget gives the codec; the URL codec calls it and, on a refusal, uses the default and says so.
 */
export interface CodedField<T> {
  readonly kind: 'coded';
  readonly default: T;
  /** The value from its text, or a short reason why the text is refused (in `lang`, the page's language). */
  parse(raw: string, lang?: Lang): { readonly value: T } | { readonly problem: string };
  format(value: T): string;
  /** What the notice says is used instead, e.g. "the default animation" (one text, or one per language). */
  readonly fallback: string | Readonly<Record<Lang, string>>;
}

export type Schema = Readonly<Record<string, Field>>;

type FieldValue<F extends Field> = F extends CodedField<infer T>
  ? T
  : F extends { kind: 'vec' }
  ? number[]
  : F extends { kind: 'points' }
    ? number[][]
    : F extends { kind: 'number' }
    ? number
    : F extends { kind: 'bool' }
      ? boolean
      : F extends ChoicesField<infer V>
        ? V[]
        : F extends ChoiceField<infer V>
          ? V
          : string;

export type StateOf<S extends Schema> = { [K in keyof S]: FieldValue<S[K]> };

export type VecField = Extract<Field, { kind: 'vec' }>;
export type NumberField = Extract<Field, { kind: 'number' }>;
export type BoolField = Extract<Field, { kind: 'bool' }>;
/** One of `values`; `V` is their union when the list is written in place (`choice(['a', 'b'], 'a')`). */
export interface ChoiceField<V extends string = string> {
  readonly kind: 'choice';
  readonly values: readonly V[];
  readonly default: V;
}
/** A variable-length list of choices (the kinds of a list of objects), in the URL as `a,b,…`. */
export interface ChoicesField<V extends string = string> {
  readonly kind: 'choices';
  readonly values: readonly V[];
  readonly default: readonly V[];
  readonly minCount: number;
  readonly maxCount: number;
}
export type PointsField = Extract<Field, { kind: 'points' }>;
export type TextField = Extract<Field, { kind: 'text' }>;

export const vec2 = (x: number, y: number, range?: { min?: number; max?: number; digits?: number }): VecField => ({ kind: 'vec', dim: 2, default: [x, y], ...range });
export const vec3 = (x: number, y: number, z: number, range?: { min?: number; max?: number; digits?: number }): VecField => ({ kind: 'vec', dim: 3, default: [x, y, z], ...range });
export const num = (value: number, range?: { min?: number; max?: number; digits?: number }): NumberField => ({ kind: 'number', default: value, ...range });
/** A whole number in [min, max] (a step index, a degree, a sample count). */
export const int = (value: number, min: number, max: number): NumberField => ({ kind: 'number', default: value, min, max, digits: 0, integer: true });
type PointsOptions = { readonly minCount: number; readonly maxCount: number; readonly min?: number; readonly max?: number; readonly digits?: number };
/** A list of 2D points (minCount…maxCount of them). */
export const points2 = (list: readonly (readonly number[])[], options: PointsOptions): PointsField => ({ kind: 'points', dim: 2, default: list, ...options });
/** A list of 3D points (minCount…maxCount of them). */
export const points3 = (list: readonly (readonly number[])[], options: PointsOptions): PointsField => ({ kind: 'points', dim: 3, default: list, ...options });
export const bool = (value: boolean): BoolField => ({ kind: 'bool', default: value });
/** A value with its own text codec (see CodedField). */
export const coded = <T>(value: T, codec: Omit<CodedField<T>, 'kind' | 'default'>): CodedField<T> => ({ kind: 'coded', default: value, ...codec });
/** One of `values`: the state's type is their union (`'a' | 'b'`), or `string` for a list typed `string[]`. */
export const choice = <const V extends string>(values: readonly V[], value: NoInfer<V>): ChoiceField<V> => ({ kind: 'choice', values, default: value });
/** A list of minCount…maxCount values, each one of `values` (typed as their union, as for `choice`). */
export const choices = <const V extends string>(
  values: readonly V[],
  list: readonly NoInfer<V>[],
  options: { readonly minCount: number; readonly maxCount: number },
): ChoicesField<V> => ({
  kind: 'choices',
  values,
  default: list,
  ...options,
});
/** Free text (a formula, a label) of at most maxLength characters. */
export const text = (value: string, maxLength: number): TextField => ({ kind: 'text', default: value, maxLength });

/** Control characters (C0, DEL, C1): never part of a text field. */
const CONTROL = /[\u0000-\u001f\u007f-\u009f]/;

export function defaults<S extends Schema>(schema: S): StateOf<S> {
  const out: Record<string, unknown> = {};
  for (const [key, f] of Object.entries(schema)) {
    out[key] = f.kind === 'vec' || f.kind === 'choices' ? [...f.default] : f.kind === 'points' ? f.default.map((p) => [...p]) : f.default;
  }
  return out as StateOf<S>;
}

export interface ParseResult<S extends Schema> {
  readonly state: StateOf<S>;
  /** One short sentence per rejected parameter, for a visible notice. */
  readonly problems: string[];
}

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

function parseNumber(text: string): number | null {
  const t = text.trim().replace('\u2212', '-');
  if (!NUMBER.test(t)) return null;
  const v = Number(t);
  return Number.isFinite(v) ? v : null;
}

function inRange(v: number, f: { min?: number; max?: number }): boolean {
  return (f.min === undefined || v >= f.min) && (f.max === undefined || v <= f.max);
}

/**
 * The notices for refused parameters, in the page's language. `{param}` is the refused `key=value` (cut to
 * 24 characters), `{range}` the range sentence part (empty without both bounds), `{def}` what is used instead.
 */
const NOTICES = defineStrings({
  en: {
    range: ' between {min} and {max}',
    vec: '“{param}” is not {dim} numbers{range} separated by commas; using {def}.',
    number: '“{param}” is not a number{range}; using {def}.',
    integer: '“{param}” is not a whole number{range}; using {def}.',
    points: '“{param}” is not a list of {minCount} to {maxCount} points ({dim} numbers{range} each, separated by commas; points by semicolons); using the default {count} points.',
    bool: '“{param}” should be 1 or 0; using {def}.',
    choice: '“{param}” should be one of {values}; using {def}.',
    choices: '“{param}” is not a list of {minCount} to {maxCount} of {values} separated by commas; using {def}.',
    coded: '“{param}”: {problem}; using {def}.',
    tooLong: '“{param}” is longer than {maxLength} characters; using “{def}”.',
    control: '“{param}” contains control characters; using “{def}”.',
    unknown: '“{key}” is not a setting of this widget; ignored.',
  },
  pl: {
    range: ' od {min} do {max}',
    vec: '„{param}” to nie {dim} liczby{range} rozdzielone przecinkami; używam {def}.',
    number: '„{param}” nie jest liczbą{range}; używam {def}.',
    integer: '„{param}” nie jest liczbą całkowitą{range}; używam {def}.',
    points:
      '„{param}” nie jest listą od {minCount} do {maxCount} punktów (po {dim} liczby{range}, rozdzielone przecinkami; punkty średnikami); używam domyślnych punktów (jest ich {count}).',
    bool: '„{param}” powinno być 1 lub 0; używam {def}.',
    choice: '„{param}” powinno być jedną z wartości: {values}; używam {def}.',
    choices: '„{param}” nie jest listą od {minCount} do {maxCount} wartości spośród: {values}, rozdzielonych przecinkami; używam {def}.',
    coded: '„{param}”: {problem}; używam: {def}.',
    tooLong: '„{param}” ma więcej niż {maxLength} znaków; używam „{def}”.',
    control: '„{param}” zawiera znaki sterujące; używam „{def}”.',
    unknown: '„{key}” nie jest ustawieniem tego widżetu; pominięto.',
  },
});

type Notices = (typeof NOTICES)['en'];

function rangeText(t: Notices, f: { min?: number; max?: number }): string {
  return f.min !== undefined && f.max !== undefined ? fill(t.range, { min: f.min, max: f.max }) : '';
}

type FieldParse = { readonly ok: true; readonly value: unknown } | { readonly ok: false; readonly problem: string };

/** One field from its raw text: the value, or a sentence saying what was wrong and what is used instead. */
function parseField(key: string, f: Field, raw: string, t: Notices, lang: Lang = 'en'): FieldParse {
  const shown = raw.length > 24 ? `${raw.slice(0, 24)}…` : raw;
  const param = `${key}=${shown}`;
  const bad = (template: string, values: Readonly<Record<string, string | number>>): FieldParse => ({ ok: false, problem: fill(template, { param, ...values }) });
  switch (f.kind) {
    case 'vec': {
      const parts = raw.split(',');
      const values = parts.map(parseNumber);
      if (parts.length !== f.dim || values.some((x) => x === null || !inRange(x, f))) {
        return bad(t.vec, { dim: f.dim, range: rangeText(t, f), def: f.default.join(',') });
      }
      return { ok: true, value: values as number[] };
    }
    case 'number': {
      const v = parseNumber(raw);
      if (v === null || !inRange(v, f) || (f.integer && !Number.isInteger(v))) {
        return bad(f.integer ? t.integer : t.number, { range: rangeText(t, f), def: f.default });
      }
      return { ok: true, value: v };
    }
    case 'points': {
      const entries = raw.split(';');
      const list = entries.map((e) => e.split(',').map(parseNumber));
      const ok = entries.length >= f.minCount && entries.length <= f.maxCount && list.every((p) => p.length === f.dim && p.every((x) => x !== null && inRange(x, f)));
      if (!ok) return bad(t.points, { minCount: f.minCount, maxCount: f.maxCount, dim: f.dim, range: rangeText(t, f), count: f.default.length });
      return { ok: true, value: list as number[][] };
    }
    case 'bool':
      if (raw === '1' || raw === 'true') return { ok: true, value: true };
      if (raw === '0' || raw === 'false') return { ok: true, value: false };
      return bad(t.bool, { def: f.default ? 1 : 0 });
    case 'choice':
      if (f.values.includes(raw)) return { ok: true, value: raw };
      return bad(t.choice, { values: f.values.join(', '), def: f.default });
    case 'choices': {
      const list = raw.split(',');
      if (list.length >= f.minCount && list.length <= f.maxCount && list.every((v) => f.values.includes(v))) return { ok: true, value: list };
      return bad(t.choices, { minCount: f.minCount, maxCount: f.maxCount, values: f.values.join(', '), def: f.default.join(',') });
    }
    case 'coded': {
      let r: { readonly value: unknown } | { readonly problem: string };
      try {
        r = f.parse(raw, lang);
      } catch (e) {
        r = { problem: e instanceof Error ? e.message : String(e) };
      }
      if ('value' in r) return { ok: true, value: r.value };
      return bad(t.coded, { problem: r.problem, def: typeof f.fallback === 'string' ? f.fallback : f.fallback[lang] });
    }
    case 'text':
      if (raw.length > f.maxLength) return bad(t.tooLong, { maxLength: f.maxLength, def: f.default });
      if (CONTROL.test(raw)) return bad(t.control, { param: param.replace(/[\u0000-\u001f\u007f-\u009f]/g, '\uFFFD'), def: f.default });
      return { ok: true, value: raw };
  }
}

/**
 * Read a widget's state; `get(key)` returns the raw parameter (null when absent). The notices are in `lang`
 * (the page's language; English by default).
 */
export function parseState<S extends Schema>(schema: S, get: (key: string) => string | null, lang: Lang = 'en'): ParseResult<S> {
  const t = pick(lang, NOTICES);
  const state = defaults(schema) as Record<string, unknown>;
  const problems: string[] = [];
  for (const [key, f] of Object.entries(schema)) {
    const raw = get(key);
    if (raw === null) continue;
    const r = parseField(key, f, raw, t, lang);
    if (r.ok) state[key] = r.value;
    else problems.push(r.problem);
  }
  return { state: state as StateOf<S>, problems };
}

/**
 * Some fields from raw text (a slide deck's setState): the valid ones as a patch, a sentence (in `lang`) for
 * each refused one, and for each name the schema does not have.
 */
export function parsePatch<S extends Schema>(schema: S, raw: ReadonlyMap<string, string>, lang: Lang = 'en'): { patch: Partial<StateOf<S>>; problems: string[] } {
  const t = pick(lang, NOTICES);
  const patch: Record<string, unknown> = {};
  const problems: string[] = [];
  for (const [key, text] of raw) {
    const f = Object.prototype.hasOwnProperty.call(schema, key) ? schema[key] : undefined;
    if (!f) {
      problems.push(fill(t.unknown, { key: key.slice(0, 24) }));
      continue;
    }
    const r = parseField(key, f, text, t, lang);
    if (r.ok) patch[key] = r.value;
    else problems.push(r.problem);
  }
  return { patch: patch as Partial<StateOf<S>>, problems };
}

function formatParamNumber(x: number, digits: number): string {
  // Shortest text that round-trips at the given precision ("1.5", not "1.500").
  const r = Number(x.toFixed(digits));
  return String(Object.is(r, -0) ? 0 : r);
}

/** Write a widget's state as parameter pairs (every field, so a copied link does not depend on defaults). */
export function serializeState<S extends Schema>(schema: S, state: StateOf<S>): Array<[string, string]> {
  const out: Array<[string, string]> = [];
  for (const [key, f] of Object.entries(schema)) {
    const v = (state as Record<string, unknown>)[key];
    switch (f.kind) {
      case 'vec':
        out.push([key, (v as number[]).map((x) => formatParamNumber(x, f.digits ?? 3)).join(',')]);
        break;
      case 'number':
        out.push([key, formatParamNumber(v as number, f.digits ?? 3)]);
        break;
      case 'points':
        out.push([key, (v as number[][]).map((p) => p.map((x) => formatParamNumber(x, f.digits ?? 3)).join(',')).join(';')]);
        break;
      case 'bool':
        out.push([key, v ? '1' : '0']);
        break;
      case 'choice':
      case 'text':
        out.push([key, String(v)]);
        break;
      case 'choices':
        out.push([key, (v as string[]).join(',')]);
        break;
      case 'coded':
        out.push([key, f.format(v)]);
        break;
    }
  }
  return out;
}
