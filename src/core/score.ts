/**
 * Partial credit for a practice task's check (issue 30): an error within `tolerance` scores 1, an error of `zero`
 * or more scores 0, in between the score falls linearly — and stays below 1, since only a solved task scores 1.
 */
export function bandScore(error: number, tolerance: number, zero: number): number {
  if (!(tolerance >= 0) || !(zero > tolerance)) throw new RangeError(`need 0 ≤ tolerance < zero, got ${tolerance}, ${zero}`);
  if (!(error >= 0)) return Number.isNaN(error) ? 0 : 1;
  if (error <= tolerance) return 1;
  if (error >= zero) return 0;
  return Math.min(0.99, 1 - (error - tolerance) / (zero - tolerance));
}
