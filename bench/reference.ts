/**
 * Independent high-accuracy arc length for the bench: the Catmull-Rom derivative written out from the
 * Hermite form (not the library's power coefficients) and integrated by Romberg's method (trapezoid
 * rule + Richardson extrapolation), a different algorithm from the library's Gauss–Legendre.
 */

type P = readonly number[];

/** |Q'(t)| of the Catmull-Rom segment P1 → P2 with neighbours P0, P3 and knot exponent alpha. */
function segmentSpeed(p0: P, p1: P, p2: P, p3: P, alpha: number): (t: number) => number {
  const dist = (a: P, b: P) => Math.hypot(...a.map((x, j) => x - b[j]));
  let m1: number[], m2: number[];
  if (alpha === 0) {
    m1 = p2.map((x, j) => (x - p0[j]) / 2);
    m2 = p3.map((x, j) => (x - p1[j]) / 2);
  } else {
    const d0 = dist(p0, p1) ** alpha, d1 = dist(p1, p2) ** alpha, d2 = dist(p2, p3) ** alpha;
    m1 = p1.map((_, j) => ((p1[j] - p0[j]) / d0 - (p2[j] - p0[j]) / (d0 + d1) + (p2[j] - p1[j]) / d1) * d1);
    m2 = p1.map((_, j) => ((p2[j] - p1[j]) / d1 - (p3[j] - p1[j]) / (d1 + d2) + (p3[j] - p2[j]) / d2) * d1);
  }
  return (t: number) => {
    // Derivatives of the Hermite blending functions 2t³−3t²+1, −2t³+3t², t³−2t²+t, t³−t².
    const a = 6 * t * t - 6 * t, b = -6 * t * t + 6 * t, c = 3 * t * t - 4 * t + 1, d = 3 * t * t - 2 * t;
    let s = 0;
    for (let j = 0; j < p1.length; j++) {
      const v = a * p1[j] + b * p2[j] + c * m1[j] + d * m2[j];
      s += v * v;
    }
    return Math.sqrt(s);
  };
}

/** Romberg integration of f on [0, 1] to ~1e-15 relative. */
function romberg(f: (t: number) => number): number {
  let prev = [0.5 * (f(0) + f(1))];
  for (let k = 1; k <= 24; k++) {
    const n = 2 ** k;
    let mid = 0;
    for (let i = 1; i < n; i += 2) mid += f(i / n);
    const row = [0.5 * prev[0] + mid / n];
    for (let m = 1; m <= k; m++) row[m] = row[m - 1] + (row[m - 1] - prev[m - 1]) / (4 ** m - 1);
    if (k >= 6 && Math.abs(row[k] - prev[k - 1]) <= 1e-15 * Math.abs(row[k])) return row[k];
    prev = row;
  }
  return prev[prev.length - 1];
}

/** Length of the open Catmull-Rom curve through points with three.js's reflected end points. */
export function referenceCatmullRomLength(points: readonly P[], alpha: number): number {
  const n = points.length;
  const first = points[0].map((x, j) => 2 * x - points[1][j]);
  const last = points[n - 1].map((x, j) => 2 * x - points[n - 2][j]);
  const ext = [first, ...points, last];
  let total = 0;
  for (let s = 0; s + 3 < ext.length; s++) total += romberg(segmentSpeed(ext[s], ext[s + 1], ext[s + 2], ext[s + 3], alpha));
  return total;
}
