import { assertMatrix } from './validate';

/** Which matrix norm a condition number is measured in: 1 (largest column sum) or 'inf' (largest row sum). */
export type MatrixNorm = 1 | 'inf';

/** ‖A‖₁ (largest absolute column sum) or ‖A‖∞ (largest absolute row sum); A row-major. */
function norm(A: readonly (readonly number[])[], which: MatrixNorm): number {
  const n = A.length;
  let best = 0;
  for (let i = 0; i < n; i++) {
    let s = 0;
    for (let k = 0; k < n; k++) s += Math.abs(which === 'inf' ? A[i][k] : A[k][i]);
    if (s > best) best = s;
  }
  return best;
}

/** Relative size below which a pivot counts as zero: a few units in the last place of double precision. */
const SINGULAR = 2 ** -52;

/**
 * The condition number κ(A) = ‖A‖·‖A⁻¹‖ of a square matrix (row-major, 1 to 16 rows), in the 1- or ∞-norm
 * (default ∞, the largest absolute row sum). κ ≥ 1; it bounds how much a relative change of A or of the
 * right-hand side can be amplified in the solution of A·x = b: ‖δx‖/‖x‖ ≲ κ·‖δA‖/‖A‖. A⁻¹ comes from
 * Gauss–Jordan elimination with partial pivoting; a matrix that is singular to double precision (a pivot
 * ≤ n·2⁻⁵²·max|Aᵢₖ|, e.g. two equal rows) gives Infinity. Allocates one n × 2n work array.
 */
export function conditionNumber(A: readonly (readonly number[])[], which: MatrixNorm = 'inf'): number {
  const n = assertMatrix('A', A);
  if (which !== 1 && which !== 'inf') throw new RangeError(`norm must be 1 or 'inf', got ${String(which)}`);
  let scale = 0;
  for (const row of A) for (const x of row) scale = Math.max(scale, Math.abs(x));
  if (scale === 0) return Infinity;
  // [A | I] → [I | A⁻¹].
  const m = A.map((row, r) => {
    const out = new Array<number>(2 * n).fill(0);
    for (let c = 0; c < n; c++) out[c] = row[c];
    out[n + r] = 1;
    return out;
  });
  for (let col = 0; col < n; col++) {
    let pivot = col;
    for (let r = col + 1; r < n; r++) if (Math.abs(m[r][col]) > Math.abs(m[pivot][col])) pivot = r;
    if (Math.abs(m[pivot][col]) <= n * SINGULAR * scale) return Infinity;
    [m[col], m[pivot]] = [m[pivot], m[col]];
    const p = m[col][col];
    for (let c = 0; c < 2 * n; c++) m[col][c] /= p;
    for (let r = 0; r < n; r++) {
      if (r === col) continue;
      const f = m[r][col];
      if (f !== 0) for (let c = 0; c < 2 * n; c++) m[r][c] -= f * m[col][c];
    }
  }
  const inverse = m.map((row) => row.slice(n));
  return norm(A, which) * norm(inverse, which);
}
