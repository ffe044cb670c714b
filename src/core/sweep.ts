import type { SampleBuffer } from './types';
import { assertBuffer, assertFinite, assertInteger } from './validate';

/**
 * Surfaces swept along a framed curve, written into caller-given vertex buffers (the GPU's own
 * Float32Arrays, so a drag re-sweeps in place). Inputs are `count` samples, interleaved xyz: the
 * points, the tangents (any non-zero length) and the frame's normals V⃗ᵢ (unit, ⊥ tangent). A zero
 * normal (an undefined Frenet frame) pinches the surface to the curve there, with a zero vertex
 * normal: never NaN.
 */

function count3(points: SampleBuffer, count: number | undefined): number {
  const n = count ?? Math.floor(points.length / 3);
  assertInteger('count', n, 2);
  assertBuffer('points', points, 3 * n);
  return n;
}

/**
 * A ribbon: 2 vertices per sample, xᵢ − w V⃗ᵢ then xᵢ + w V⃗ᵢ (w = halfWidth), both with the unit surface
 * normal T̂ᵢ × V̂ᵢ. Use with `ribbonIndices(count)`. Allocates nothing.
 */
export function ribbonInto(
  positions: SampleBuffer,
  normals: SampleBuffer,
  points: SampleBuffer,
  tangents: SampleBuffer,
  frameNormals: SampleBuffer,
  halfWidth: number,
  count?: number,
): void {
  const n = count3(points, count);
  assertBuffer('tangents', tangents, 3 * n);
  assertBuffer('frameNormals', frameNormals, 3 * n);
  assertBuffer('positions', positions, 6 * n);
  assertBuffer('normals', normals, 6 * n);
  assertFinite('halfWidth', halfWidth);
  for (let i = 0; i < n; i++) {
    const o = 3 * i, v = 6 * i;
    const px = points[o], py = points[o + 1], pz = points[o + 2];
    const nx = frameNormals[o], ny = frameNormals[o + 1], nz = frameNormals[o + 2];
    const wx = halfWidth * nx, wy = halfWidth * ny, wz = halfWidth * nz;
    positions[v] = px - wx; positions[v + 1] = py - wy; positions[v + 2] = pz - wz;
    positions[v + 3] = px + wx; positions[v + 4] = py + wy; positions[v + 5] = pz + wz;
    const tx = tangents[o], ty = tangents[o + 1], tz = tangents[o + 2];
    let sx = ty * nz - tz * ny, sy = tz * nx - tx * nz, sz = tx * ny - ty * nx;
    const len = Math.sqrt(sx * sx + sy * sy + sz * sz);
    const k = len > 0 ? 1 / len : 0;
    sx *= k; sy *= k; sz *= k;
    normals[v] = normals[v + 3] = sx;
    normals[v + 1] = normals[v + 4] = sy;
    normals[v + 2] = normals[v + 5] = sz;
  }
}

/** Cosines and sines of 2πj/sides, recomputed only when `sides` changes (no allocation per call). */
const RING = new Float64Array(2 * 256);
let ringSides = 0;

/** Most radial vertices a tube may have per sample. */
export const MAX_TUBE_SIDES = 256;

/**
 * A tube of the given radius: `sides` vertices per sample on the circle around xᵢ, vertex j in the
 * direction cos(2πj/sides) V̂ᵢ + sin(2πj/sides) (T̂ᵢ × V̂ᵢ), which is also its unit normal. Use with
 * `tubeIndices(count, sides)`. Allocates nothing.
 */
export function tubeInto(
  positions: SampleBuffer,
  normals: SampleBuffer,
  points: SampleBuffer,
  tangents: SampleBuffer,
  frameNormals: SampleBuffer,
  radius: number,
  sides: number,
  count?: number,
): void {
  const n = count3(points, count);
  assertInteger('sides', sides, 3, MAX_TUBE_SIDES);
  assertBuffer('tangents', tangents, 3 * n);
  assertBuffer('frameNormals', frameNormals, 3 * n);
  assertBuffer('positions', positions, 3 * sides * n);
  assertBuffer('normals', normals, 3 * sides * n);
  assertFinite('radius', radius);
  if (ringSides !== sides) {
    for (let j = 0; j < sides; j++) {
      RING[2 * j] = Math.cos((2 * Math.PI * j) / sides);
      RING[2 * j + 1] = Math.sin((2 * Math.PI * j) / sides);
    }
    ringSides = sides;
  }
  for (let i = 0; i < n; i++) {
    const o = 3 * i;
    const px = points[o], py = points[o + 1], pz = points[o + 2];
    let vx = frameNormals[o], vy = frameNormals[o + 1], vz = frameNormals[o + 2];
    let tx = tangents[o], ty = tangents[o + 1], tz = tangents[o + 2];
    const tl = Math.sqrt(tx * tx + ty * ty + tz * tz);
    const vl = Math.sqrt(vx * vx + vy * vy + vz * vz);
    const kt = tl > 0 ? 1 / tl : 0, kv = vl > 0 ? 1 / vl : 0;
    tx *= kt; ty *= kt; tz *= kt;
    vx *= kv; vy *= kv; vz *= kv;
    const ux = ty * vz - tz * vy, uy = tz * vx - tx * vz, uz = tx * vy - ty * vx;
    let w = 3 * sides * i;
    for (let j = 0; j < sides; j++, w += 3) {
      const c = RING[2 * j], s = RING[2 * j + 1];
      const nx = c * vx + s * ux, ny = c * vy + s * uy, nz = c * vz + s * uz;
      normals[w] = nx; normals[w + 1] = ny; normals[w + 2] = nz;
      positions[w] = px + radius * nx; positions[w + 1] = py + radius * ny; positions[w + 2] = pz + radius * nz;
    }
  }
}

function indexArray(size: number, vertices: number): Uint16Array | Uint32Array {
  return vertices <= 65536 ? new Uint16Array(size) : new Uint32Array(size);
}

/**
 * Triangles of a ribbon of `count` samples (2 vertices each, as ribbonInto writes them), counter-
 * clockwise seen from the side T̂ × V̂ points to. Built once per sample count, not per drag.
 */
export function ribbonIndices(count: number): Uint16Array | Uint32Array {
  assertInteger('count', count, 2);
  const idx = indexArray(6 * (count - 1), 2 * count);
  for (let i = 0, w = 0; i + 1 < count; i++, w += 6) {
    const a = 2 * i, b = a + 1, c = a + 2, d = a + 3;
    idx[w] = a; idx[w + 1] = c; idx[w + 2] = b;
    idx[w + 3] = b; idx[w + 4] = c; idx[w + 5] = d;
  }
  return idx;
}

/** Triangles of a tube of `count` samples × `sides` (as tubeInto writes them), counter-clockwise seen from outside. */
export function tubeIndices(count: number, sides: number): Uint16Array | Uint32Array {
  assertInteger('count', count, 2);
  assertInteger('sides', sides, 3, MAX_TUBE_SIDES);
  const idx = indexArray(6 * sides * (count - 1), sides * count);
  let w = 0;
  for (let i = 0; i + 1 < count; i++) {
    for (let j = 0; j < sides; j++) {
      const a = i * sides + j, b = i * sides + ((j + 1) % sides);
      const c = a + sides, d = b + sides;
      idx[w++] = a; idx[w++] = b; idx[w++] = c;
      idx[w++] = b; idx[w++] = d; idx[w++] = c;
    }
  }
  return idx;
}
