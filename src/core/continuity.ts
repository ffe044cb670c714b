import { EPSILON } from './epsilon';
import type { Spline } from './spline';
import type { ReadonlyVec } from './types';
import { assertFinite, assertInteger, assertPoints } from './validate';

/** What `continuity` measured at one joint (all with respect to the spline parameter u). */
export interface ContinuityReport {
  /** Positions meet. */
  readonly c0: boolean;
  /** Positions and first derivatives meet. */
  readonly c1: boolean;
  /** Positions, first and second derivatives meet. */
  readonly c2: boolean;
  /** Positions meet and both (non-vanishing) tangents point the same way; lengths may differ. */
  readonly g1: boolean;
  readonly jumps: {
    /** |Q₋ − Q₊| at the joint. */
    readonly position: number;
    /** |Q'₋ − Q'₊|. */
    readonly velocity: number;
    /** |Q''₋ − Q''₊|. */
    readonly acceleration: number;
    /** Angle between Q'₋ and Q'₊ in radians [0, π]; null when either vanishes (no direction). */
    readonly tangentAngle: number | null;
  };
}

/**
 * Continuity at joint j, where segment j − 1 (at t = 1) meets segment j (at t = 0); for a closed
 * spline joint 0 joins the last segment to the first. Open: 1 ≤ j ≤ segmentCount − 1; closed:
 * 0 ≤ j ≤ segmentCount − 1. A jump counts as zero when ≤ tolerance · max(1, |left|, |right|)
 * (relative, like the tests' toBeVec). G¹ asks the tangents to point the same way, with the sideways
 * component sin θ · min(|Q'₋|, |Q'₊|) a zero jump by that same test. A vanishing velocity
 * (|Q'| ≤ tolerance · max(1, |Q|)) has no direction, so g1 is false there even when c1 holds.
 */
export function continuity(spline: Spline, joint: number, tolerance: number = EPSILON): ContinuityReport {
  const n = spline.segmentCount;
  if (spline.closed) assertInteger('joint', joint, 0, n - 1);
  else if (n < 2) throw new RangeError(`joint: an open spline with ${n} segment has no joints`);
  else assertInteger('joint', joint, 1, n - 1);
  assertFinite('tolerance', tolerance);
  if (tolerance < 0) throw new RangeError(`tolerance must be ≥ 0, got ${tolerance}`);

  const [a, b, c, d] = spline.segmentCoefficients((joint - 1 + n) % n);
  const [, b1, c1, d1] = spline.segmentCoefficients(joint);
  const dim = spline.dimension;
  // Left side at t = 1: Q = a + b + c + d, Q' = 3a + 2b + c, Q'' = 6a + 2b. Right side at t = 0: d, c, 2b.
  let dq = 0, dv = 0, da = 0, q0 = 0, q1 = 0, v0 = 0, v1 = 0, a0 = 0, a1 = 0;
  for (let j = 0; j < dim; j++) {
    const ql = a[j] + b[j] + c[j] + d[j], vl = 3 * a[j] + 2 * b[j] + c[j], al = 6 * a[j] + 2 * b[j];
    const qr = d1[j], vr = c1[j], ar = 2 * b1[j];
    dq += (ql - qr) ** 2; dv += (vl - vr) ** 2; da += (al - ar) ** 2;
    q0 += ql * ql; q1 += qr * qr; v0 += vl * vl; v1 += vr * vr; a0 += al * al; a1 += ar * ar;
  }
  const position = Math.sqrt(dq), velocity = Math.sqrt(dv), acceleration = Math.sqrt(da);
  const scale = (x: number, y: number) => Math.max(1, Math.sqrt(x), Math.sqrt(y));
  const c0ok = position <= tolerance * scale(q0, q1);
  const c1ok = c0ok && velocity <= tolerance * scale(v0, v1);
  const c2ok = c1ok && acceleration <= tolerance * scale(a0, a1);

  // Angle between the velocities by Kahan's formula 2·atan2(|û − v̂|, |û + v̂|): accurate for tiny angles.
  const lv = Math.sqrt(v0), rv = Math.sqrt(v1);
  const still = tolerance * scale(q0, q1);
  let tangentAngle: number | null = null;
  if (lv > still && rv > still) {
    let diff = 0, sum = 0;
    for (let j = 0; j < dim; j++) {
      const u = (3 * a[j] + 2 * b[j] + c[j]) / lv, v = c1[j] / rv;
      diff += (u - v) ** 2; sum += (u + v) ** 2;
    }
    tangentAngle = 2 * Math.atan2(Math.sqrt(diff), Math.sqrt(sum));
  }
  // G¹: same direction (θ < 90°), and the sideways part sin θ · min(|Q'₋|, |Q'₊|) is a zero jump by the
  // same relative test as c1 — so rounding noise in a short tangent does not break G¹.
  const g1 =
    c0ok &&
    tangentAngle !== null &&
    tangentAngle < Math.PI / 2 &&
    Math.sin(tangentAngle) * Math.min(lv, rv) <= tolerance * scale(v0, v1);
  return { c0: c0ok, c1: c1ok, c2: c2ok, g1, jumps: { position, velocity, acceleration, tangentAngle } };
}

/** The strongest continuity a joint has, in the lecture's order C² ⊃ C¹ ⊃ (G¹) ⊃ C⁰. */
export type ContinuityClass = 'C2' | 'C1' | 'G1' | 'C0' | 'none';

/**
 * The class of a continuity report: C² if position, velocity and acceleration meet; else C¹; else G¹ (same
 * tangent direction, different length); else C⁰; else 'none' (the pieces do not even meet).
 */
export function continuityClass(report: ContinuityReport): ContinuityClass {
  return report.c2 ? 'C2' : report.c1 ? 'C1' : report.g1 ? 'G1' : report.c0 ? 'C0' : 'none';
}

/** The conditions `imposeContinuity` can impose at a joint of two cubic Bezier segments. */
export type ContinuityLevel = 'C0' | 'G1' | 'C1' | 'C2';

/**
 * The second of two cubic Bezier segments (P0…P3, then P4…P7), changed as little as the condition
 * allows so that the joint P3 | P4 becomes `level`, with respect to the common parameter (both segments
 * on unit intervals, as in bezierSegments):
 * - C0: P4 = P3 (only P4 moves);
 * - C1: also Q'₊(0) = 3(P5 − P4) = Q'₋(1) = 3(P3 − P2), so P5 = 2P3 − P2;
 * - G1: P4 = P3 and P5 on the ray from P3 along P3 − P2: the point of the ray nearest to the old P5
 *   (the old handle's direction is corrected, its component along the ray kept). Where that point would
 *   be P3 itself (the old P5 lies behind the joint), P5 keeps its distance from P3 (the handle is turned
 *   onto the ray); a zero handle gets the length |P3 − P2|. Throws when P3 = P2 (no tangent direction);
 * - C2: C1, and Q''₊(0) = 6(P4 − 2P5 + P6) = Q''₋(1) = 6(P1 − 2P2 + P3), so P6 = P1 + 4(P3 − P2).
 * P7 never moves. Returns the 4 new points (fresh arrays, or written into out, which may be second).
 */
export function imposeContinuity(first: readonly ReadonlyVec[], second: readonly ReadonlyVec[], level: ContinuityLevel, out?: number[][]): number[][] {
  const dim = assertPoints('first', first, 4, 4);
  assertPoints('second', second, 4, 4, dim);
  if (level !== 'C0' && level !== 'G1' && level !== 'C1' && level !== 'C2') {
    throw new RangeError(`level must be 'C0', 'G1', 'C1' or 'C2', got ${String(level)}`);
  }
  const [p1, p2, p3] = [first[1], first[2], first[3]];
  const p4 = Array.from(second[0]), p5 = Array.from(second[1]), p6 = Array.from(second[2]), p7 = Array.from(second[3]);
  for (let j = 0; j < dim; j++) p4[j] = p3[j];
  if (level === 'C1' || level === 'C2') {
    for (let j = 0; j < dim; j++) p5[j] = 2 * p3[j] - p2[j];
  }
  if (level === 'C2') {
    for (let j = 0; j < dim; j++) p6[j] = p1[j] + 4 * (p3[j] - p2[j]);
  }
  if (level === 'G1') {
    let dd = 0, q = 0, along = 0, ww = 0;
    for (let j = 0; j < dim; j++) {
      dd += (p3[j] - p2[j]) ** 2;
      q += p3[j] * p3[j];
    }
    const dl = Math.sqrt(dd);
    // The relative zero test of continuity(): a handle shorter than this has no direction.
    if (dl <= EPSILON * Math.max(1, Math.sqrt(q))) {
      throw new RangeError('first: P3 = P2, so the first segment has no tangent direction at the joint for G1 to follow');
    }
    for (let j = 0; j < dim; j++) {
      const w = p5[j] - p3[j];
      along += (w * (p3[j] - p2[j])) / dl;
      ww += w * w;
    }
    const tiny = EPSILON * Math.max(1, dl);
    const length = along > tiny ? along : Math.sqrt(ww) > tiny ? Math.sqrt(ww) : dl;
    for (let j = 0; j < dim; j++) p5[j] = p3[j] + (length * (p3[j] - p2[j])) / dl;
  }
  const result = out ?? [new Array<number>(dim), new Array<number>(dim), new Array<number>(dim), new Array<number>(dim)];
  [p4, p5, p6, p7].forEach((p, i) => {
    for (let j = 0; j < dim; j++) result[i][j] = p[j];
  });
  return result;
}
