/**
 * The formulas the build typeset (vite.config.ts, typesetAtBuild), as each widget's chunk of them hands them
 * over: plain data, no DOM and no CSS, so the registry (which scripts import too) can add them and src/ui/tex.ts
 * can take them.
 */

/**
 * KaTeX's HTML for a formula's shape (its TeX with each cell's digits as 0, src/ui/tex-cells.ts), and, for a
 * shape with cells, which text nodes of its MathML carry which cell's digits: pairs [text node index, cell
 * ordinal] in one flat list.
 */
export type TypesetFormula = string | readonly [html: string, mathDigits: readonly number[]];
/** The build's formulas of one widget, by shape key ('D' or 'I' for display or inline mode, then the TeX). */
export type TypesetTable = Readonly<Record<string, TypesetFormula>>;

const built = new Map<string, TypesetFormula>();
/** Tables on their way: a formula not found meanwhile waits for them before KaTeX is loaded for it. */
const arriving = new Set<Promise<void>>();

/** Add formulas typeset by the build (a widget's chunk of them, or the lecture page's). */
export function addTypeset(table: TypesetTable | undefined): void {
  if (table) for (const key in table) built.set(key, table[key]);
}

/** Add a table once it has loaded; until then `typesetArriving` waits for it. */
export function expectTypeset(table: Promise<TypesetTable | undefined>): Promise<void> {
  const done = table.then(addTypeset, () => undefined).finally(() => arriving.delete(done));
  arriving.add(done);
  return done;
}

/** A promise for every table still loading, or null when none is. */
export function typesetArriving(): Promise<unknown> | null {
  return arriving.size ? Promise.all(arriving) : null;
}

/** The build's typesetting of a shape, handed over once (the caller keeps what it parses of it). */
export function takeTypeset(shapeKey: string): TypesetFormula | undefined {
  const entry = built.get(shapeKey);
  if (entry !== undefined) built.delete(shapeKey);
  return entry;
}
