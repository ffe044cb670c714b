import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { texLinearSystem } from '../../src/ui/tex-system';

describe('texLinearSystem', () => {
  const system = texLinearSystem({
    rows: 2,
    unknowns: ['\\mathbf{a}', '\\mathbf{b}', '\\mathbf{c}', '\\mathbf{d}'],
    rhsColumns: 2,
    rhsNames: ['Q(t_1)', "Q'(t_2)"],
    // Row 0 is a point row [t³ t² t 1], row 1 a tangent row [3t² 2t 1 0].
    fixed: (r, c) => (c === 3 ? (r === 0 ? '1' : '0') : r === 1 && c === 2 ? '1' : null),
  });

  it('declares a cell for every entry that is not fixed, A first, then B', () => {
    expect(system.cells).toEqual(['A00', 'A01', 'A02', 'A10', 'A11', 'B00', 'B01', 'B10', 'B11']);
    expect(system.aCell(0, 3)).toBeNull();
    expect(system.aCell(1, 1)).toBe('A11');
    expect(system.bCell(1, 0)).toBe('B10');
  });

  it('is valid KaTeX with exactly those cells, and the fixed entries and names in place', () => {
    const html = katex.renderToString(system.tex, { throwOnError: true, strict: 'ignore', trust: (ctx) => ctx.command === '\\htmlData' });
    const cells = [...html.matchAll(/data-cell="([^"]+)"/g)].map((m) => m[1]);
    expect(cells.sort()).toEqual([...system.cells].sort());
    expect(system.tex).toContain("\\begin{bmatrix} Q(t_1) \\\\ Q'(t_2) \\end{bmatrix}");
    expect(system.tex).toContain('& 1 \\\\');
    expect(system.tex).toMatch(/& 1 & 0 \\end\{bmatrix\}/);
  });
});
