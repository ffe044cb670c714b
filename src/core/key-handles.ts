/**
 * The handle rules of a graph editor, with the names animators meet in Blender: a key's Bezier handles are
 *
 *   'free'          two independent handles, where the animator put them
 *   'aligned'       two handles kept on one line through the key (dragging one turns the other)
 *   'vector'        each handle points at its neighbouring key, a third of the way (two vector keys in a row
 *                   make a straight segment)
 *   'auto'          smooth, from the neighbours: the lecture's Catmull-Rom slope (pᵢ₊₁ − pᵢ₋₁)/(tᵢ₊₁ − tᵢ₋₁),
 *                   each handle a third of its segment long (what a Bezier key without handles has always had)
 *   'auto-clamped'  Auto, but a key that is a local extremum (and an end key) gets flat handles, and the slope
 *                   is limited so that no handle reaches past the value of the next key: the segment's four
 *                   control values lie between its two keys, so the curve never overshoots them
 *
 * Vector, Auto and Auto Clamped handles are derived from the keys whenever the curve is evaluated (they follow
 * every move of a neighbour); Free and Aligned handles are stored with the key. Also here: the
 * Kochanek–Bartels tangents (the formula the TCB sliders show), snapping, and the easing presets.
 * Pure functions on numbers; outputs into caller-given arrays.
 */
export type HandleType = 'free' | 'aligned' | 'vector' | 'auto' | 'auto-clamped';

/** Every handle type, in the order a menu lists them (Blender's). */
export const HANDLE_TYPES: readonly HandleType[] = ['free', 'aligned', 'vector', 'auto', 'auto-clamped'];

/** The types whose handles are derived from the neighbouring keys (not stored). */
export function isDerivedHandle(type: HandleType): boolean {
  return type === 'vector' || type === 'auto' || type === 'auto-clamped';
}

/** A key's handle type: its own, else Free when it carries handles, else Auto (the default handles). */
export function handleTypeOf(key: { readonly handleType?: HandleType; readonly handleIn?: unknown; readonly handleOut?: unknown }): HandleType {
  return key.handleType ?? (key.handleIn !== undefined || key.handleOut !== undefined ? 'free' : 'auto');
}

/**
 * The Auto slope (value per frame) at a key of value b between a (the key before, NaN at the start) and c (the
 * key after, NaN at the end), dtPrev and dtNext frames away: (c − a)/(dtPrev + dtNext); at an end the missing
 * neighbour is the key itself at the same spacing (Catmull-Rom's duplicated ends). Clamped: 0 at an end and
 * at a local extremum, else limited to 3·min(|b − a|/dtPrev, |c − b|/dtNext) so that a third-long handle
 * stays within the neighbouring keys' values.
 */
export function autoSlope(a: number, b: number, c: number, dtPrev: number, dtNext: number, clamped: boolean): number {
  const hasA = !Number.isNaN(a);
  const hasC = !Number.isNaN(c);
  if (!hasA && !hasC) return 0;
  if (clamped) {
    if (!hasA || !hasC) return 0;
    const dPrev = b - a;
    const dNext = c - b;
    if (dPrev * dNext <= 0) return 0;
    const raw = (c - a) / (dtPrev + dtNext);
    const limit = 3 * Math.min(Math.abs(dPrev) / dtPrev, Math.abs(dNext) / dtNext);
    return Math.sign(raw) * Math.min(Math.abs(raw), limit);
  }
  if (!hasA) return (c - b) / (2 * dtNext);
  if (!hasC) return (b - a) / (2 * dtPrev);
  return (c - a) / (dtPrev + dtNext);
}

/**
 * A derived (Vector, Auto, Auto Clamped) handle of a key, as an offset (frames, value) from it, into out:
 * side 'out' towards the next key (dtNext frames on, value c), 'in' towards the previous (dtPrev frames back,
 * value a). Free and Aligned are treated as Auto (their stored handles are used instead when they exist).
 */
export function derivedHandleInto(out: Float64Array | number[], type: HandleType, side: 'in' | 'out', a: number, b: number, c: number, dtPrev: number, dtNext: number): Float64Array | number[] {
  const dt = side === 'out' ? dtNext : dtPrev;
  const sign = side === 'out' ? 1 : -1;
  out[0] = (sign * dt) / 3;
  if (type === 'vector') {
    const other = side === 'out' ? c : a;
    out[1] = Number.isNaN(other) ? 0 : (other - b) / 3;
  } else {
    out[1] = (sign * autoSlope(a, b, c, dtPrev, dtNext, type === 'auto-clamped') * dt) / 3;
  }
  return out;
}

/**
 * Kochanek & Bartels (1984) tangents at a key with tension T, continuity C and bias B, from the chords
 * dPrev = pₖ − pₖ₋₁ and dNext = pₖ₊₁ − pₖ, in uniform parameter units:
 *   leaving  (source of the next segment):    (1−T)(1+B)(1+C)/2 · dPrev + (1−T)(1−B)(1−C)/2 · dNext
 *   arriving (end of the previous segment):   (1−T)(1+B)(1−C)/2 · dPrev + (1−T)(1−B)(1+C)/2 · dNext
 * out = [arriving, leaving, the four weights: out-prev, out-next, in-prev, in-next].
 * (Checked against VTK's vtkKochanekSpline, whose `dd`/`ds` are these two.)
 */
export function tcbTangentsInto(out: Float64Array | number[], T: number, C: number, B: number, dPrev: number, dNext: number): Float64Array | number[] {
  const oPrev = ((1 - T) * (1 + B) * (1 + C)) / 2;
  const oNext = ((1 - T) * (1 - B) * (1 - C)) / 2;
  const iPrev = ((1 - T) * (1 + B) * (1 - C)) / 2;
  const iNext = ((1 - T) * (1 - B) * (1 + C)) / 2;
  out[0] = iPrev * dPrev + iNext * dNext;
  out[1] = oPrev * dPrev + oNext * dNext;
  out[2] = oPrev;
  out[3] = oNext;
  out[4] = iPrev;
  out[5] = iNext;
  return out;
}

// ---- Snapping --------------------------------------------------------------------------------------

/** x on the nearest multiple of step (step ≤ 0: x). */
export function snapToStep(x: number, step: number): number {
  if (!(step > 0)) return x;
  const r = Math.round(x / step) * step;
  // 0.1 × 3 is 0.30000000000000004: keep the digits of the step.
  const digits = Math.max(0, -Math.floor(Math.log10(step) + 1e-9) + 1);
  return Number(r.toFixed(Math.min(digits + 2, 12)));
}

/**
 * The vector (dx, dy) turned to the nearest multiple of `stepDegrees` (15° for a handle), its length kept,
 * into out. A zero vector stays zero.
 */
export function snapAngleInto(out: Float64Array | number[], dx: number, dy: number, stepDegrees: number): Float64Array | number[] {
  const len = Math.hypot(dx, dy);
  if (len === 0 || !(stepDegrees > 0)) {
    out[0] = dx;
    out[1] = dy;
    return out;
  }
  const step = (stepDegrees * Math.PI) / 180;
  const a = Math.round(Math.atan2(dy, dx) / step) * step;
  out[0] = len * Math.cos(a);
  out[1] = len * Math.sin(a);
  // cos(90°) is 6e-17: exact zeros on the axes.
  if (Math.abs(out[0]) < len * 1e-12) out[0] = 0;
  if (Math.abs(out[1]) < len * 1e-12) out[1] = 0;
  return out;
}

// ---- Easing presets ----------------------------------------------------------------------------------

/**
 * Easing presets for a segment's timing, as the control points (x₁, y₁, x₂, y₂) of a unit cubic Bezier
 * (CSS's `cubic-bezier`, the same numbers as CSS's keywords): the out handle of the first key is (x₁, y₁) of
 * the segment's (frames, value change), the in handle of the second is (x₂ − 1, y₂ − 1). 'linear' is not a
 * Bezier at all: it is the linear interpolation, exactly.
 */
export type EasePreset = 'linear' | 'ease-in' | 'ease-out' | 'ease-in-out';
export const EASE_PRESETS: readonly EasePreset[] = ['linear', 'ease-in', 'ease-out', 'ease-in-out'];
export const EASE_BEZIER: Readonly<Record<Exclude<EasePreset, 'linear'>, readonly [number, number, number, number]>> = {
  'ease-in': [0.42, 0, 1, 1],
  'ease-out': [0, 0, 0.58, 1],
  'ease-in-out': [0.42, 0, 0.58, 1],
};
