/**
 * Small helpers for the practice tasks' checks (src/widgets/<id>/tasks.ts, issue 30): a verdict whose score is
 * 1 exactly when solved, and the distance of two points. The math of a check is the core's.
 */
import type { TaskVerdict } from './tasks';

/** The verdict: solved scores 1; otherwise the partial score, kept in [0, 0.99], and the mistake (if recognised). */
export function verdict<M extends string>(solved: boolean, score: number, mistake?: M): TaskVerdict<M> {
  if (solved) return { score: 1, solved: true };
  const s = Number.isFinite(score) ? Math.min(Math.max(score, 0), 0.99) : 0;
  return mistake === undefined ? { score: s, solved: false } : { score: s, solved: false, mistake };
}

/** |a − b| over the components both have. */
export function gap(a: readonly number[], b: readonly number[]): number {
  let s = 0;
  for (let j = 0; j < Math.min(a.length, b.length); j++) s += (a[j] - b[j]) ** 2;
  return Math.sqrt(s);
}

/** Rounded to `digits` decimals (answers kept as a link would keep them). */
export const round = (x: number, digits = 3): number => Number(x.toFixed(digits));
