import fc from 'fast-check';
import { it } from 'vitest';

/**
 * Property test in the shape of @fast-check/vitest's `test.prop(arbs)(name, check)`, on fast-check
 * directly (importing @fast-check/vitest costs ~2 s per test file). Runs 100 cases; a failure reports
 * the seed and the shrunk counterexample.
 */
export function prop<Ts extends [unknown, ...unknown[]]>(arbitraries: { [K in keyof Ts]: fc.Arbitrary<Ts[K]> }) {
  return (name: string, check: (...args: Ts) => void): void => {
    it(name, () => {
      fc.assert(fc.property(...arbitraries, check));
    });
  };
}
