import { describe, expect, it } from 'vitest';

describe('toBeVec', () => {
  it('accepts values within the tolerance, relative for large values', () => {
    expect([1, 2, 3]).toBeVec([1 + 1e-12, 2, 3 - 1e-12]);
    expect([1e6]).toBeVec([1e6 + 1e-4], 1e-9);
    expect(0.5).toBeVec(0.5);
  });
  it('rejects values outside the tolerance, NaN and wrong lengths', () => {
    expect([1, 2]).not.toBeVec([1, 2.001]);
    expect([NaN]).not.toBeVec([0]);
    expect([1, 2]).not.toBeVec([1, 2, 3]);
  });
});
