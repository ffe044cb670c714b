import { arcLength, type ArcLength } from './arclength';
import { EASINGS, type Easing } from './easing';
import type { Spline } from './spline';
import { assertFinite, assertOptions, clamp01 } from './validate';

/**
 * How an animation runs along a path Q(u), u ∈ [0, n] (n segments), as normalised time τ ∈ [0, 1] passes:
 * - 'parameter': the curve parameter is the time, u = nτ ("use parameter t of a curve Q(t) to represent
 *   time"); the speed |dQ/dτ| = n·|Q'(u)| follows the spacing of the control points.
 * - 'arc-length': u = s⁻¹(Lτ), with s(u) the distance travelled and L the length: constant speed L.
 * - 'eased': u = s⁻¹(L·e(τ)) for an ease-in/ease-out e: starts and stops at rest, speed L·e'(τ).
 */
export type TimingKind = 'parameter' | 'arc-length' | 'eased';

export interface PathTiming {
  readonly kind: TimingKind;
  /** The path's length L. */
  readonly length: number;
  /** The curve parameter u ∈ [0, n] reached at τ ∈ [0, 1] (clamped). */
  parameterAt(tau: number): number;
  /** The distance travelled along the path by τ (clamped): s(u(τ)). */
  distanceAt(tau: number): number;
  /** The speed ds/dτ at τ ∈ [0, 1] (clamped): per unit of normalised time (divide by the duration for per second). */
  speedAt(tau: number): number;
}

export interface PathTimingOptions {
  /** The path's arc length, if already built (it is the costly part); built here otherwise. */
  readonly arcLength?: ArcLength;
  /** The profile of 'eased' timing (default smoothstep). */
  readonly easing?: Easing;
}

const D = [0, 0, 0];

/** A timing of `spline` (see TimingKind). Queries allocate nothing. Closed splines are timed over one lap. */
export function pathTiming(spline: Spline, kind: TimingKind, options: PathTimingOptions = {}): PathTiming {
  assertOptions(options);
  if (kind !== 'parameter' && kind !== 'arc-length' && kind !== 'eased') {
    throw new RangeError(`kind must be 'parameter', 'arc-length' or 'eased', got ${String(kind)}`);
  }
  const arc = options.arcLength ?? arcLength(spline);
  const ease = options.easing ?? EASINGS.smoothstep;
  if (typeof ease?.value !== 'function' || typeof ease.derivative !== 'function') {
    throw new RangeError('options.easing must be an Easing (value and derivative functions)');
  }
  const n = spline.segmentCount;
  const L = arc.length;
  const d = spline.dimension <= 3 ? D : new Array<number>(spline.dimension).fill(0);
  const fraction = (s: number) => (kind === 'eased' ? ease.value(s) : s);
  // At the end the inverse returns n exactly (uAt(L) = n), so the last frame sits on the last point.
  const toU = (s: number) => (s >= 1 ? n : s <= 0 ? 0 : arc.uAt(L * fraction(s)));
  return {
    kind,
    length: L,
    parameterAt(tau: number): number {
      assertFinite('tau', tau);
      const s = clamp01(tau);
      return kind === 'parameter' ? n * s : toU(s);
    },
    distanceAt(tau: number): number {
      assertFinite('tau', tau);
      const s = clamp01(tau);
      return kind === 'parameter' ? arc.distanceAt(n * s) : L * fraction(s);
    },
    speedAt(tau: number): number {
      assertFinite('tau', tau);
      const s = clamp01(tau);
      if (kind === 'arc-length') return L;
      if (kind === 'eased') return L * ease.derivative(s);
      spline.derivative(n * s, 1, d);
      let sum = 0;
      for (let j = 0; j < spline.dimension; j++) sum += d[j] * d[j];
      return n * Math.sqrt(sum);
    },
  };
}
