import type { TypesetTable } from '../ui/typeset-table';

/**
 * A widget's formulas as KaTeX typeset them at build time, a chunk of their own (see `typesetAtBuild` in
 * vite.config.ts, which replaces this module in every Vite build, dev server and unit test run with a loader
 * per widget recorded in src/widgets/typeset-keys.json). Outside Vite (a script run by tsx) there are none,
 * and KaTeX typesets every formula in the page.
 */
export function loadTypeset(id: string): Promise<TypesetTable | undefined> {
  void id;
  return Promise.resolve(undefined);
}
