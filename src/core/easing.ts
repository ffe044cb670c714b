import { assertFinite, clamp01 } from './validate';

/**
 * Ease-in/ease-out profiles e(τ) for timing an animation: e maps normalised time τ ∈ [0, 1] onto the
 * fraction of the way travelled, with e(0) = 0, e(1) = 1, e increasing, and e'(0) = e'(1) = 0 for the
 * eased ones (the object starts and stops at rest). τ outside [0, 1] is clamped (derivative 0 there).
 */
export type EasingName = 'linear' | 'smoothstep' | 'cubic' | 'sine';

export interface Easing {
  readonly name: EasingName;
  /** e(τ), τ ∈ [0, 1] (clamped). */
  value(tau: number): number;
  /** e'(τ) = de/dτ, τ ∈ [0, 1] (clamped); 0 outside. */
  derivative(tau: number): number;
}

const inside = (tau: number) => tau >= 0 && tau <= 1;

function define(name: EasingName, f: (s: number) => number, df: (s: number) => number): Easing {
  return Object.freeze({
    name,
    value(tau: number): number {
      assertFinite('tau', tau);
      return f(clamp01(tau));
    },
    derivative(tau: number): number {
      assertFinite('tau', tau);
      return inside(tau) ? df(tau) : 0;
    },
  });
}

/** The easing profiles by name (frozen). */
export const EASINGS: Readonly<Record<EasingName, Easing>> = Object.freeze({
  /** No easing: constant speed, e(τ) = τ. */
  linear: define('linear', (s) => s, () => 1),
  /**
   * smoothstep e(τ) = 3τ² − 2τ³: the Hermite blending function H₁ (from 0 to 1 with zero end velocities),
   * peak speed 1.5 at τ = ½.
   */
  smoothstep: define('smoothstep', (s) => s * s * (3 - 2 * s), (s) => 6 * s * (1 - s)),
  /**
   * Cubic ease-in-out: 4τ³ for τ < ½, 1 − 4(1 − τ)³ after — accelerates with constant jerk, then brakes
   * symmetrically; peak speed 3 at τ = ½ (C¹ there; the acceleration jumps from +12 to −12).
   */
  cubic: define(
    'cubic',
    (s) => (s < 0.5 ? 4 * s * s * s : 1 - 4 * (1 - s) * (1 - s) * (1 - s)),
    (s) => (s < 0.5 ? 12 * s * s : 12 * (1 - s) * (1 - s)),
  ),
  /** Sine ease-in-out e(τ) = (1 − cos πτ)/2: half a cosine wave; peak speed π/2 at τ = ½. */
  sine: define('sine', (s) => (1 - Math.cos(Math.PI * s)) / 2, (s) => (Math.PI / 2) * Math.sin(Math.PI * s)),
});

/** The easing called `name`; a RangeError naming the argument for anything else. */
export function easing(name: string): Easing {
  if (!Object.prototype.hasOwnProperty.call(EASINGS, name)) {
    throw new RangeError(`name must be one of ${Object.keys(EASINGS).join(', ')}, got ${String(name)}`);
  }
  return EASINGS[name as EasingName];
}
