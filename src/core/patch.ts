import { parameterRow } from './basis';
import { EPSILON } from './epsilon';
import type { Matrix4, ReadonlyVec } from './types';
import { assertBuffer, assertFinite, assertInteger, assertMatrix4, assertPoints, clamp01, zeros } from './validate';

/**
 * Bicubic patches (tensor products of the lecture's cubic bases):
 *
 *   Q(u, v) = Σᵢ Σⱼ wᵢ(u) wⱼ(v) Pᵢⱼ = [u³ u² u 1] · M · G · Mᵀ · [v³ v² v 1]ᵀ,   u, v ∈ [0, 1] (clamped),
 *
 * with w(t) = [t³ t² t 1] · M the blending functions of the basis M (BEZIER: the Bernstein polynomials,
 * the patch interpolates its 4 corners; B_SPLINE: the uniform cubic B-spline, it approximates) and G the
 * 4×4 control net. A net is 16 points, row-major: net[4i + j] = Pᵢⱼ, i = 0…3 along u (the rows), j = 0…3
 * along v (the columns). So row i is the v-curve's control polygon at "u-index" i, column j the u-curve's.
 * Point functions are dimension-generic; normals and grids need 3D points.
 */

/** Number of points of a bicubic control net. */
export const NET_SIZE = 16;

const ROW = new Float64Array(4);
/** Blending weights and their derivatives in u and v (scratch: the evaluators allocate nothing). */
const WU = new Float64Array(4);
const DU = new Float64Array(4);
const WV = new Float64Array(4);
const DV = new Float64Array(4);
/**
 * Basis tables of evenly spaced parameters: for t = k/(count − 1), [w₀…w₃ w₀'…w₃'] at 8k. The grid's
 * parameters never change, so neither do these weights: patchGridInto and patchIsoCurveInto look them up
 * (a drag is then a small matrix product per vertex). A few (M, count) pairs are kept (u and v grids,
 * two bases); built once each, so a drag allocates nothing.
 */
const basisTables: { M: Matrix4; count: number; table: Float64Array }[] = [];
const MAX_TABLES = 8;
function basisTable(M: Matrix4, count: number): Float64Array {
  for (const t of basisTables) if (t.M === M && t.count === count) return t.table;
  const table = new Float64Array(8 * count);
  for (let k = 0; k < count; k++) {
    blend(M, k / (count - 1), 0, WV);
    blend(M, k / (count - 1), 1, DV);
    for (let c = 0; c < 4; c++) {
      table[8 * k + c] = WV[c];
      table[8 * k + 4 + c] = DV[c];
    }
  }
  // M is compared by identity: a caller that builds a fresh matrix per call must not grow this without end.
  if (basisTables.length >= MAX_TABLES) basisTables.shift();
  basisTables.push({ M, count, table });
  return table;
}

/** w = [t³ t² t 1]⁽ᵒʳᵈᵉʳ⁾ · M, written into w[0..3]. */
function blend(M: Matrix4, t: number, order: number, w: Float64Array): void {
  parameterRow(t, order, ROW);
  const r0 = ROW[0], r1 = ROW[1], r2 = ROW[2], r3 = ROW[3];
  for (let k = 0; k < 4; k++) w[k] = r0 * M[0][k] + r1 * M[1][k] + r2 * M[2][k] + r3 * M[3][k];
}

/** Σᵢ Σⱼ a[i] b[j] P_ij, component-wise into o (o may alias a net point: all reads of a component come first). */
function combine(net: readonly ReadonlyVec[], a: Float64Array, b: Float64Array, dim: number, o: number[]): number[] {
  for (let c = 0; c < dim; c++) {
    let s = 0;
    for (let i = 0; i < 4; i++) {
      const ai = a[i];
      if (ai === 0) continue;
      const base = 4 * i;
      s += ai * (b[0] * net[base][c] + b[1] * net[base + 1][c] + b[2] * net[base + 2][c] + b[3] * net[base + 3][c]);
    }
    o[c] = s;
  }
  return o;
}

function checkNet(name: string, net: unknown, dimension?: number): number {
  return assertPoints(name, net, NET_SIZE, NET_SIZE, dimension);
}

/** Q(u, v) for u, v ∈ [0, 1] (clamped). out may alias a net point. */
export function patchPoint(M: Matrix4, net: readonly ReadonlyVec[], u: number, v: number, out?: number[]): number[] {
  assertMatrix4('M', M);
  const dim = checkNet('net', net);
  assertFinite('u', u);
  assertFinite('v', v);
  blend(M, clamp01(u), 0, WU);
  blend(M, clamp01(v), 0, WV);
  return combine(net, WU, WV, dim, out ?? zeros(dim));
}

/**
 * The partial derivative ∂Q/∂u (direction 'u') or ∂Q/∂v ('v') at u, v ∈ [0, 1] (clamped): the tangent of
 * the iso-curve through the point, e.g. ∂Q/∂u = [3u² 2u 1 0] · M · G · Mᵀ · [v³ v² v 1]ᵀ. out may alias a
 * net point.
 */
export function patchDerivative(M: Matrix4, net: readonly ReadonlyVec[], u: number, v: number, direction: 'u' | 'v', out?: number[]): number[] {
  assertMatrix4('M', M);
  const dim = checkNet('net', net);
  assertFinite('u', u);
  assertFinite('v', v);
  if (direction !== 'u' && direction !== 'v') throw new RangeError(`direction must be 'u' or 'v', got ${String(direction)}`);
  blend(M, clamp01(u), direction === 'u' ? 1 : 0, WU);
  blend(M, clamp01(v), direction === 'v' ? 1 : 0, WV);
  return combine(net, WU, WV, dim, out ?? zeros(dim));
}

/** Size of the net: the diagonal of its bounding box (sets the scale of "is this cross product zero?"). */
function netExtent(net: readonly ReadonlyVec[]): number {
  let s = 0;
  for (let c = 0; c < 3; c++) {
    let lo = Infinity, hi = -Infinity;
    for (let k = 0; k < NET_SIZE; k++) {
      const x = net[k][c];
      if (x < lo) lo = x;
      if (x > hi) hi = x;
    }
    s += (hi - lo) * (hi - lo);
  }
  return Math.sqrt(s);
}

/**
 * The largest |∂Q/∂u × ∂Q/∂v| that counts as zero: EPSILON · size². A net of one point has no tangent plane
 * anywhere (its cross products are rounding noise), hence Infinity.
 */
function zeroCross(net: readonly ReadonlyVec[]): number {
  const size = netExtent(net);
  return size > 0 ? EPSILON * size * size : Infinity;
}

/** How far towards the centre a degenerate point is moved to find its limit normal (in u and v). */
const NUDGE = 1e-4;

/**
 * The unnormalised normal ∂Q/∂u × ∂Q/∂v at (u, v) into n[0..2]; where it vanishes (a collapsed edge, a
 * corner whose two edges of the net are parallel) the normal a little inside the patch, which tends to the
 * limit normal there. Returns false if that vanishes too (the tangent plane is undefined).
 */
function normalAt(M: Matrix4, net: readonly ReadonlyVec[], u: number, v: number, zero: number, n: number[], du: number[], dv: number[]): boolean {
  for (let attempt = 0; attempt < 2; attempt++) {
    const uu = attempt === 0 ? u : u + NUDGE * Math.sign(0.5 - u);
    const vv = attempt === 0 ? v : v + NUDGE * Math.sign(0.5 - v);
    blend(M, uu, 1, DU);
    blend(M, vv, 0, WV);
    combine(net, DU, WV, 3, du);
    blend(M, uu, 0, WU);
    blend(M, vv, 1, DV);
    combine(net, WU, DV, 3, dv);
    n[0] = du[1] * dv[2] - du[2] * dv[1];
    n[1] = du[2] * dv[0] - du[0] * dv[2];
    n[2] = du[0] * dv[1] - du[1] * dv[0];
    if (Math.hypot(n[0], n[1], n[2]) > zero) return true;
  }
  return false;
}

const N = [0, 0, 0];
const TU = [0, 0, 0];
const TV = [0, 0, 0];

/**
 * The unit normal n = (∂Q/∂u × ∂Q/∂v) / |∂Q/∂u × ∂Q/∂v| of a 3D patch at u, v ∈ [0, 1] (clamped), oriented
 * by the right-hand rule from u to v. Where the cross product vanishes (|·| ≤ EPSILON · size², size = the
 * diagonal of the net's bounding box) the limit normal from just inside the patch is returned; null when
 * there is none (e.g. every point on one line). out may alias a net point.
 */
export function patchNormal(M: Matrix4, net: readonly ReadonlyVec[], u: number, v: number, out?: number[]): number[] | null {
  assertMatrix4('M', M);
  checkNet('net', net, 3);
  assertFinite('u', u);
  assertFinite('v', v);
  if (!normalAt(M, net, clamp01(u), clamp01(v), zeroCross(net), N, TU, TV)) return null;
  const len = Math.hypot(N[0], N[1], N[2]);
  const o = out ?? zeros(3);
  o[0] = N[0] / len;
  o[1] = N[1] / len;
  o[2] = N[2] / len;
  return o;
}

/**
 * The normal of the net's corner quadrilateral P00 → P30 → P33 → P03 (Newell's method), normalised, into n;
 * (0, 0, 1) if even that vanishes. The fallback where a patch has no tangent plane: deterministic, never NaN.
 */
function fallbackNormal(net: readonly ReadonlyVec[], n: number[]): void {
  const quad = [net[0], net[12], net[15], net[3]];
  let x = 0, y = 0, z = 0;
  for (let k = 0; k < 4; k++) {
    const a = quad[k], b = quad[(k + 1) % 4];
    x += (a[1] - b[1]) * (a[2] + b[2]);
    y += (a[2] - b[2]) * (a[0] + b[0]);
    z += (a[0] - b[0]) * (a[1] + b[1]);
  }
  const len = Math.hypot(x, y, z);
  if (!(len > 0)) {
    n[0] = 0; n[1] = 0; n[2] = 1;
    return;
  }
  n[0] = x / len; n[1] = y / len; n[2] = z / len;
}

const CU = new Float64Array(12); // C_j(u) = Σᵢ wᵢ(u) P_ij, j = 0…3 (the v-curve's control points at u)
const CD = new Float64Array(12); // D_j(u) = Σᵢ wᵢ'(u) P_ij
const P = [0, 0, 0];

/**
 * The patch sampled on an nu × nv grid (nu, nv ≥ 2) of evenly spaced (u, v), u = a/(nu − 1), v = b/(nv − 1):
 * vertex k = a·nv + b (u-major, so each run of nv vertices is the iso-curve u = const) gets its position at
 * positions[3k … 3k + 2] and its unit normal at normals[3k … 3k + 2]. Allocates nothing — the per-drag
 * surface update (the v-curves' control points are formed once per u, then each vertex costs 3 dot products).
 * Where the tangent plane is undefined the limit normal from just inside is written, and where there is
 * none either, the normal of the net's corner quadrilateral: never NaN. Returns the number of vertices with
 * no tangent plane of their own (0 for a regular patch).
 */
export function patchGridInto(positions: Float32Array, normals: Float32Array, M: Matrix4, net: readonly ReadonlyVec[], nu: number, nv: number): number {
  assertMatrix4('M', M);
  checkNet('net', net, 3);
  assertInteger('nu', nu, 2, 4096);
  assertInteger('nv', nv, 2, 4096);
  assertBuffer('positions', positions, 3 * nu * nv);
  assertBuffer('normals', normals, 3 * nu * nv);
  const zero = zeroCross(net);
  let degenerate = 0;
  // The weights of every grid u and v are constant (tables built once per basis and grid size).
  const UW = basisTable(M, nu);
  const CW = basisTable(M, nv);
  for (let a = 0; a < nu; a++) {
    const u = a / (nu - 1);
    const t = 8 * a;
    const u0 = UW[t], u1 = UW[t + 1], u2 = UW[t + 2], u3 = UW[t + 3];
    const e0 = UW[t + 4], e1 = UW[t + 5], e2 = UW[t + 6], e3 = UW[t + 7];
    for (let j = 0; j < 4; j++) {
      const p0 = net[j], p1 = net[4 + j], p2 = net[8 + j], p3 = net[12 + j];
      for (let c = 0; c < 3; c++) {
        CU[3 * j + c] = u0 * p0[c] + u1 * p1[c] + u2 * p2[c] + u3 * p3[c];
        CD[3 * j + c] = e0 * p0[c] + e1 * p1[c] + e2 * p2[c] + e3 * p3[c];
      }
    }
    for (let b = 0; b < nv; b++) {
      const w = 8 * b;
      const w0 = CW[w], w1 = CW[w + 1], w2 = CW[w + 2], w3 = CW[w + 3];
      const d0 = CW[w + 4], d1 = CW[w + 5], d2 = CW[w + 6], d3 = CW[w + 7];
      const k = 3 * (a * nv + b);
      for (let c = 0; c < 3; c++) {
        P[c] = w0 * CU[c] + w1 * CU[3 + c] + w2 * CU[6 + c] + w3 * CU[9 + c];
        TU[c] = w0 * CD[c] + w1 * CD[3 + c] + w2 * CD[6 + c] + w3 * CD[9 + c];
        TV[c] = d0 * CU[c] + d1 * CU[3 + c] + d2 * CU[6 + c] + d3 * CU[9 + c];
        positions[k + c] = P[c];
      }
      N[0] = TU[1] * TV[2] - TU[2] * TV[1];
      N[1] = TU[2] * TV[0] - TU[0] * TV[2];
      N[2] = TU[0] * TV[1] - TU[1] * TV[0];
      // sqrt of the sum, not Math.hypot: this runs per vertex per drag move, and hypot is several times slower.
      let len = Math.sqrt(N[0] * N[0] + N[1] * N[1] + N[2] * N[2]);
      if (!(len > zero)) {
        degenerate++;
        // normalAt overwrites the weight scratch: harmless, the tables and CU, CD are not scratch.
        if (!normalAt(M, net, u, b / (nv - 1), zero, N, TU, TV)) fallbackNormal(net, N);
        len = Math.sqrt(N[0] * N[0] + N[1] * N[1] + N[2] * N[2]);
      }
      normals[k] = N[0] / len;
      normals[k + 1] = N[1] / len;
      normals[k + 2] = N[2] / len;
    }
  }
  return degenerate;
}

/**
 * The iso-curve of a 3D patch through the parameter `at` ∈ [0, 1] (clamped), sampled at `count` ≥ 2 evenly
 * spaced values of the other parameter: direction 'u' is the curve along u (v = at fixed), Q(k/(count − 1),
 * at); 'v' the curve along v (u = at), Q(at, k/(count − 1)). Point k is written at out[3k … 3k + 2]; returns
 * out. Allocates nothing (the cursor's iso-curves, per drag move): the fixed parameter's 4 weights collapse
 * the net to the curve's 4 control points once, then each sample is one table row. out is a number buffer
 * and the net an array of points, so they cannot alias.
 */
export function patchIsoCurveInto<T extends Float32Array | Float64Array>(out: T, M: Matrix4, net: readonly ReadonlyVec[], direction: 'u' | 'v', at: number, count: number): T {
  assertMatrix4('M', M);
  checkNet('net', net, 3);
  if (direction !== 'u' && direction !== 'v') throw new RangeError(`direction must be 'u' or 'v', got ${String(direction)}`);
  assertFinite('at', at);
  assertInteger('count', count, 2, 1 << 20);
  assertBuffer('out', out, 3 * count);
  blend(M, clamp01(at), 0, WU);
  const w0 = WU[0], w1 = WU[1], w2 = WU[2], w3 = WU[3];
  // The curve's control points C_k: along u (v fixed) C_i = Σⱼ wⱼ(v) P_ij; along v C_j = Σᵢ wᵢ(u) P_ij.
  for (let k = 0; k < 4; k++) {
    const p0 = direction === 'u' ? net[4 * k] : net[k];
    const p1 = direction === 'u' ? net[4 * k + 1] : net[4 + k];
    const p2 = direction === 'u' ? net[4 * k + 2] : net[8 + k];
    const p3 = direction === 'u' ? net[4 * k + 3] : net[12 + k];
    for (let c = 0; c < 3; c++) CU[3 * k + c] = w0 * p0[c] + w1 * p1[c] + w2 * p2[c] + w3 * p3[c];
  }
  const T = basisTable(M, count);
  for (let k = 0; k < count; k++) {
    const t = 8 * k;
    const a0 = T[t], a1 = T[t + 1], a2 = T[t + 2], a3 = T[t + 3];
    for (let c = 0; c < 3; c++) out[3 * k + c] = a0 * CU[c] + a1 * CU[3 + c] + a2 * CU[6 + c] + a3 * CU[9 + c];
  }
  return out;
}

/**
 * Triangle indices of an nu × nv vertex grid laid out as by patchGridInto (vertex a·nv + b): two triangles
 * per cell, counter-clockwise seen from the side the normal ∂Q/∂u × ∂Q/∂v points to. Built once per grid
 * size (the surface's index buffer never changes when the control points move).
 */
export function gridIndices(nu: number, nv: number): Uint32Array {
  assertInteger('nu', nu, 2, 4096);
  assertInteger('nv', nv, 2, 4096);
  const out = new Uint32Array(6 * (nu - 1) * (nv - 1));
  let o = 0;
  for (let a = 0; a + 1 < nu; a++) {
    for (let b = 0; b + 1 < nv; b++) {
      const k00 = a * nv + b, k10 = k00 + nv, k01 = k00 + 1, k11 = k10 + 1;
      // Vertex a·nv + b → (a + 1)·nv + b steps in u, → a·nv + b + 1 in v: (k00, k10, k01) turns from u to v.
      out[o++] = k00; out[o++] = k10; out[o++] = k01;
      out[o++] = k01; out[o++] = k10; out[o++] = k11;
    }
  }
  return out;
}

/**
 * C¹ across a shared edge of two Bezier patches. Patch A's last row (i = 3) is patch B's first row (i = 0),
 * so they share the edge Q_A(1, v) = Q_B(0, v) (C⁰). Their cross-boundary derivatives are 3(A₃ⱼ − A₂ⱼ) and
 * 3(B₁ⱼ − B₀ⱼ): they agree for every v exactly when B₁ⱼ = 2A₃ⱼ − A₂ⱼ, i.e. A₂ⱼ, A₃ⱼ = B₀ⱼ, B₁ⱼ are
 * collinear and equally spaced. Writes that row B₁ (4 points) into out and returns it; out may alias the
 * inputs' points.
 */
export function c1SeamRow(beforeSeam: readonly ReadonlyVec[], seam: readonly ReadonlyVec[], out?: number[][]): number[][] {
  const dim = assertPoints('beforeSeam', beforeSeam, 4, 4);
  assertPoints('seam', seam, 4, 4, dim);
  const o = out ?? [zeros(dim), zeros(dim), zeros(dim), zeros(dim)];
  for (let j = 0; j < 4; j++) for (let c = 0; c < dim; c++) o[j][c] = 2 * seam[j][c] - beforeSeam[j][c];
  return o;
}

/** How far two patches are from joining along A's edge u = 1 and B's edge u = 0. */
export interface SeamReport {
  /** max over v of |Q_A(1, v) − Q_B(0, v)| (0: they meet, C⁰). */
  readonly position: number;
  /** max over v of |∂Q_A/∂u(1, v) − ∂Q_B/∂u(0, v)| (0 with the position: C¹ across the seam). */
  readonly derivative: number;
}

const SA = [0, 0, 0];
const SB = [0, 0, 0];

/**
 * The jumps of position and cross-seam derivative along the edge u = 1 of patch A against u = 0 of patch B,
 * sampled at `samples` ≥ 2 evenly spaced v (both are cubics in v: 4 samples would already decide equality;
 * the maximum of the gap needs more). Same basis M for both.
 */
export function patchSeam(M: Matrix4, netA: readonly ReadonlyVec[], netB: readonly ReadonlyVec[], samples = 33): SeamReport {
  assertMatrix4('M', M);
  const dim = checkNet('netA', netA);
  checkNet('netB', netB, dim);
  assertInteger('samples', samples, 2, 100000);
  let position = 0, derivative = 0;
  const a = SA.length === dim ? SA : zeros(dim);
  const b = SB.length === dim ? SB : zeros(dim);
  for (let k = 0; k < samples; k++) {
    const v = k / (samples - 1);
    blend(M, 1, 0, WU);
    blend(M, v, 0, WV);
    combine(netA, WU, WV, dim, a);
    blend(M, 0, 0, WU);
    combine(netB, WU, WV, dim, b);
    position = Math.max(position, distanceOf(a, b, dim));
    blend(M, 1, 1, DU);
    combine(netA, DU, WV, dim, a);
    blend(M, 0, 1, DU);
    combine(netB, DU, WV, dim, b);
    derivative = Math.max(derivative, distanceOf(a, b, dim));
  }
  return { position, derivative };
}

function distanceOf(a: readonly number[], b: readonly number[], dim: number): number {
  let s = 0;
  for (let c = 0; c < dim; c++) s += (a[c] - b[c]) ** 2;
  return Math.sqrt(s);
}
