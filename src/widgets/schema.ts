/**
 * Declarative description of a widget's state, so that one codec reads it from and writes it to URL
 * parameters for every widget. Malformed values fall back to the field's default with a message; parsing
 * never throws. Pure (no DOM): unit-tested in tests/unit/state-schema.test.ts.
 */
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
  | { readonly kind: 'choice'; readonly values: readonly string[]; readonly default: string }
  | {
      /** A variable-length list of choices (the kinds of a list of objects), in the URL as `a,b,…`. */
      readonly kind: 'choices';
      readonly values: readonly string[];
      readonly default: readonly string[];
      readonly minCount: number;
      readonly maxCount: number;
    }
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
  /** The value from its text, or a short reason why the text is refused. */
  parse(raw: string): { readonly value: T } | { readonly problem: string };
  format(value: T): string;
  /** What the notice says is used instead, e.g. "the default animation". */
  readonly fallback: string;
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
      : F extends { kind: 'choices' }
        ? string[]
        : string;

export type StateOf<S extends Schema> = { [K in keyof S]: FieldValue<S[K]> };

export type VecField = Extract<Field, { kind: 'vec' }>;
export type NumberField = Extract<Field, { kind: 'number' }>;
export type BoolField = Extract<Field, { kind: 'bool' }>;
export type ChoiceField = Extract<Field, { kind: 'choice' }>;
export type PointsField = Extract<Field, { kind: 'points' }>;
export type ChoicesField = Extract<Field, { kind: 'choices' }>;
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
export const choice = (values: readonly string[], value: string): ChoiceField => ({ kind: 'choice', values, default: value });
/** A list of minCount…maxCount values, each one of `values`. */
export const choices = (values: readonly string[], list: readonly string[], options: { readonly minCount: number; readonly maxCount: number }): ChoicesField => ({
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

function rangeText(f: { min?: number; max?: number }): string {
  return f.min !== undefined && f.max !== undefined ? ` between ${f.min} and ${f.max}` : '';
}

type FieldParse = { readonly ok: true; readonly value: unknown } | { readonly ok: false; readonly problem: string };

/** One field from its raw text: the value, or a sentence saying what was wrong and what is used instead. */
function parseField(key: string, f: Field, raw: string): FieldParse {
  const shown = raw.length > 24 ? `${raw.slice(0, 24)}…` : raw;
  const bad = (problem: string): FieldParse => ({ ok: false, problem });
  switch (f.kind) {
    case 'vec': {
      const parts = raw.split(',');
      const values = parts.map(parseNumber);
      if (parts.length !== f.dim || values.some((x) => x === null || !inRange(x, f))) {
        return bad(`“${key}=${shown}” is not ${f.dim} numbers${rangeText(f)} separated by commas; using ${f.default.join(',')}.`);
      }
      return { ok: true, value: values as number[] };
    }
    case 'number': {
      const v = parseNumber(raw);
      if (v === null || !inRange(v, f) || (f.integer && !Number.isInteger(v))) {
        return bad(`“${key}=${shown}” is not ${f.integer ? 'a whole number' : 'a number'}${rangeText(f)}; using ${f.default}.`);
      }
      return { ok: true, value: v };
    }
    case 'points': {
      const entries = raw.split(';');
      const list = entries.map((e) => e.split(',').map(parseNumber));
      const ok = entries.length >= f.minCount && entries.length <= f.maxCount && list.every((p) => p.length === f.dim && p.every((x) => x !== null && inRange(x, f)));
      if (!ok) {
        return bad(
          `“${key}=${shown}” is not a list of ${f.minCount} to ${f.maxCount} points (${f.dim} numbers${rangeText(f)} each, separated by commas; points by semicolons); using the default ${f.default.length} points.`,
        );
      }
      return { ok: true, value: list as number[][] };
    }
    case 'bool':
      if (raw === '1' || raw === 'true') return { ok: true, value: true };
      if (raw === '0' || raw === 'false') return { ok: true, value: false };
      return bad(`“${key}=${shown}” should be 1 or 0; using ${f.default ? 1 : 0}.`);
    case 'choice':
      if (f.values.includes(raw)) return { ok: true, value: raw };
      return bad(`“${key}=${shown}” should be one of ${f.values.join(', ')}; using ${f.default}.`);
    case 'choices': {
      const list = raw.split(',');
      if (list.length >= f.minCount && list.length <= f.maxCount && list.every((v) => f.values.includes(v))) return { ok: true, value: list };
      return bad(`“${key}=${shown}” is not a list of ${f.minCount} to ${f.maxCount} of ${f.values.join(', ')} separated by commas; using ${f.default.join(',')}.`);
    }
    case 'coded': {
      let r: { readonly value: unknown } | { readonly problem: string };
      try {
        r = f.parse(raw);
      } catch (e) {
        r = { problem: e instanceof Error ? e.message : String(e) };
      }
      if ('value' in r) return { ok: true, value: r.value };
      return bad(`“${key}=${shown}”: ${r.problem}; using ${f.fallback}.`);
    }
    case 'text':
      if (raw.length > f.maxLength) return bad(`“${key}=${shown}” is longer than ${f.maxLength} characters; using “${f.default}”.`);
      if (CONTROL.test(raw)) return bad(`“${key}=${shown.replace(/[\u0000-\u001f\u007f-\u009f]/g, '\uFFFD')}” contains control characters; using “${f.default}”.`);
      return { ok: true, value: raw };
  }
}

/** Read a widget's state; `get(key)` returns the raw parameter (null when absent). */
export function parseState<S extends Schema>(schema: S, get: (key: string) => string | null): ParseResult<S> {
  const state = defaults(schema) as Record<string, unknown>;
  const problems: string[] = [];
  for (const [key, f] of Object.entries(schema)) {
    const raw = get(key);
    if (raw === null) continue;
    const r = parseField(key, f, raw);
    if (r.ok) state[key] = r.value;
    else problems.push(r.problem);
  }
  return { state: state as StateOf<S>, problems };
}

/**
 * Some fields from raw text (a slide deck's setState): the valid ones as a patch, a sentence for each
 * refused one, and for each name the schema does not have.
 */
export function parsePatch<S extends Schema>(schema: S, raw: ReadonlyMap<string, string>): { patch: Partial<StateOf<S>>; problems: string[] } {
  const patch: Record<string, unknown> = {};
  const problems: string[] = [];
  for (const [key, text] of raw) {
    const f = Object.prototype.hasOwnProperty.call(schema, key) ? schema[key] : undefined;
    if (!f) {
      problems.push(`“${key.slice(0, 24)}” is not a setting of this widget; ignored.`);
      continue;
    }
    const r = parseField(key, f, text);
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
