import { describe, expect, it } from 'vitest';
import { EASINGS, HERMITE, basisWeights, easing } from '../../../src/core';
import type { EasingName } from '../../../src/core';
import { prop, uniform, unit } from './helpers';

const NAMES = Object.keys(EASINGS) as EasingName[];
const EASED = NAMES.filter((n) => n !== 'linear');

// Independent closed forms, written differently from the library.
const REFERENCE: Record<EasingName, (t: number) => number> = {
  linear: (t) => t,
  // smoothstep is the Hermite blending function H₁ = −2t³ + 3t² (p0 = 0, p1 = 1, v0 = v1 = 0).
  smoothstep: (t) => basisWeights(HERMITE, t)[1],
  // easeInOutCubic as published on easings.net.
  cubic: (t) => (t < 0.5 ? 4 * t * t * t : 1 - Math.pow(-2 * t + 2, 3) / 2),
  // (1 − cos πt)/2 = sin²(πt/2).
  sine: (t) => Math.sin((Math.PI * t) / 2) ** 2,
};

describe('easing functions', () => {
  it.each(NAMES)('%s hits both ends exactly: e(0) = 0, e(1) = 1, clamped outside', (name) => {
    const e = EASINGS[name];
    expect(e.value(0)).toBe(0);
    expect(e.value(1)).toBe(1);
    expect(e.value(-0.5)).toBe(0);
    expect(e.value(3)).toBe(1);
    expect(e.derivative(-0.5)).toBe(0);
    expect(e.derivative(1.5)).toBe(0);
  });

  it.each(NAMES)('%s equals its published closed form', (name) => {
    for (let k = 0; k <= 40; k++) expect(EASINGS[name].value(k / 40)).toBeVec(REFERENCE[name](k / 40), 1e-14);
  });

  it.each(EASED)('%s starts and stops at rest: e′(0) = e′(1) = 0', (name) => {
    expect(EASINGS[name].derivative(0)).toBeVec(0, 1e-15);
    expect(EASINGS[name].derivative(1)).toBeVec(0, 1e-15);
  });

  it('peak speeds at τ = ½: smoothstep 3/2, cubic 3, sine π/2', () => {
    expect(EASINGS.smoothstep.derivative(0.5)).toBeVec(1.5, 1e-15);
    expect(EASINGS.cubic.derivative(0.5)).toBeVec(3, 1e-15);
    expect(EASINGS.sine.derivative(0.5)).toBeVec(Math.PI / 2, 1e-15);
  });

  for (const name of NAMES) {
    prop([unit, unit])(`${name} is monotone (τ₁ ≤ τ₂ ⇒ e(τ₁) ≤ e(τ₂)) and stays in [0, 1]`, (a, b) => {
      const [lo, hi] = a <= b ? [a, b] : [b, a];
      const e = EASINGS[name];
      expect(e.value(lo)).toBeLessThanOrEqual(e.value(hi));
      expect(e.value(lo)).toBeGreaterThanOrEqual(0);
      expect(e.value(hi)).toBeLessThanOrEqual(1);
      expect(e.derivative(lo)).toBeGreaterThanOrEqual(0);
    });

    prop([uniform(1e-3, 1 - 1e-3)])(`${name}′ matches a central finite difference of the reference`, (t) => {
      const h = 1e-6;
      const fd = (REFERENCE[name](t + h) - REFERENCE[name](t - h)) / (2 * h);
      expect(EASINGS[name].derivative(t)).toBeVec(fd, 1e-7);
    });

    prop([unit])(`${name} is symmetric: e(1 − τ) = 1 − e(τ)`, (t) => {
      expect(EASINGS[name].value(1 - t)).toBeVec(1 - EASINGS[name].value(t), 1e-12);
    });
  }

  it('easing(name) looks them up and refuses other names, naming the argument', () => {
    expect(easing('sine')).toBe(EASINGS.sine);
    expect(() => easing('bounce')).toThrow(/^name must be one of linear, smoothstep, cubic, sine/);
    expect(() => easing('toString')).toThrow(RangeError);
    expect(() => EASINGS.cubic.value(NaN)).toThrow(/^tau/);
    expect(() => EASINGS.cubic.derivative(Infinity)).toThrow(/^tau/);
  });

  it('the table is frozen (shared constants)', () => {
    expect(Object.isFrozen(EASINGS)).toBe(true);
    expect(Object.isFrozen(EASINGS.sine)).toBe(true);
  });
});
