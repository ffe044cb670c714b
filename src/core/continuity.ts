import { EPSILON } from './epsilon';
import type { Spline } from './spline';
import { assertFinite, assertInteger } from './validate';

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
