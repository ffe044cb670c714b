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
  | { readonly kind: 'choice'; readonly values: readonly string[]; readonly default: string };

export type Schema = Readonly<Record<string, Field>>;

type FieldValue<F extends Field> = F extends { kind: 'vec' }
  ? number[]
  : F extends { kind: 'points' }
    ? number[][]
    : F extends { kind: 'number' }
    ? number
    : F extends { kind: 'bool' }
      ? boolean
      : string;

export type StateOf<S extends Schema> = { [K in keyof S]: FieldValue<S[K]> };

export type VecField = Extract<Field, { kind: 'vec' }>;
export type NumberField = Extract<Field, { kind: 'number' }>;
export type BoolField = Extract<Field, { kind: 'bool' }>;
export type ChoiceField = Extract<Field, { kind: 'choice' }>;
export type PointsField = Extract<Field, { kind: 'points' }>;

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
export const choice = (values: readonly string[], value: string): ChoiceField => ({ kind: 'choice', values, default: value });

export function defaults<S extends Schema>(schema: S): StateOf<S> {
  const out: Record<string, unknown> = {};
  for (const [key, f] of Object.entries(schema)) {
    out[key] = f.kind === 'vec' ? [...f.default] : f.kind === 'points' ? f.default.map((p) => [...p]) : f.default;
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

/** Read a widget's state; `get(key)` returns the raw parameter (null when absent). */
export function parseState<S extends Schema>(schema: S, get: (key: string) => string | null): ParseResult<S> {
  const state = defaults(schema) as Record<string, unknown>;
  const problems: string[] = [];
  for (const [key, f] of Object.entries(schema)) {
    const raw = get(key);
    if (raw === null) continue;
    const shown = raw.length > 24 ? `${raw.slice(0, 24)}…` : raw;
    switch (f.kind) {
      case 'vec': {
        const parts = raw.split(',');
        const values = parts.map(parseNumber);
        if (parts.length !== f.dim || values.some((x) => x === null || !inRange(x, f))) {
          problems.push(`“${key}=${shown}” is not ${f.dim} numbers${rangeText(f)} separated by commas; using ${f.default.join(',')}.`);
        } else state[key] = values as number[];
        break;
      }
      case 'number': {
        const v = parseNumber(raw);
        if (v === null || !inRange(v, f) || (f.integer && !Number.isInteger(v))) {
          problems.push(`“${key}=${shown}” is not ${f.integer ? 'a whole number' : 'a number'}${rangeText(f)}; using ${f.default}.`);
        } else state[key] = v;
        break;
      }
      case 'points': {
        const entries = raw.split(';');
        const list = entries.map((e) => e.split(',').map(parseNumber));
        const ok =
          entries.length >= f.minCount &&
          entries.length <= f.maxCount &&
          list.every((p) => p.length === f.dim && p.every((x) => x !== null && inRange(x, f)));
        if (!ok) {
          problems.push(
            `“${key}=${shown}” is not a list of ${f.minCount} to ${f.maxCount} points (${f.dim} numbers${rangeText(f)} each, separated by commas; points by semicolons); using the default ${f.default.length} points.`,
          );
        } else state[key] = list as number[][];
        break;
      }
      case 'bool': {
        if (raw === '1' || raw === 'true') state[key] = true;
        else if (raw === '0' || raw === 'false') state[key] = false;
        else problems.push(`“${key}=${shown}” should be 1 or 0; using ${f.default ? 1 : 0}.`);
        break;
      }
      case 'choice': {
        if (f.values.includes(raw)) state[key] = raw;
        else problems.push(`“${key}=${shown}” should be one of ${f.values.join(', ')}; using ${f.default}.`);
        break;
      }
    }
  }
  return { state: state as StateOf<S>, problems };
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
        out.push([key, String(v)]);
        break;
    }
  }
  return out;
}
