import { describe, expect, it } from 'vitest';
import { splitAlpha, writeFan } from '../../src/render/fill';
import { writeSegmentPairs } from '../../src/render/thick-line';
import { writeSegmentsSkippingGaps } from '../../src/render/thick-line';

describe('ConvexFill helpers', () => {
  it('splitAlpha separates the alpha of rgba() and leaves other colours alone', () => {
    expect(splitAlpha('rgba(37, 99, 235, 0.10)')).toEqual(['rgb(37, 99, 235)', 0.1]);
    expect(splitAlpha('rgba(0,51,204,0.14)')).toEqual(['rgb(0, 51, 204)', 0.14]);
    expect(splitAlpha('#1d4ed8')).toEqual(['#1d4ed8', 1]);
    expect(splitAlpha('rgba(1, 2, 3, 7)')).toEqual(['rgb(1, 2, 3)', 1]);
  });

  it('writeFan triangulates a convex polygon from vertex 0 and covers its area exactly', () => {
    // A regular hexagon of circumradius 2: area (3√3/2)·r².
    const hex = Array.from({ length: 6 }, (_, i) => [2 * Math.cos((i * Math.PI) / 3), 2 * Math.sin((i * Math.PI) / 3)]).flat();
    const out = new Float32Array(3 * 3 * 4);
    expect(writeFan(out, hex, 6, 2)).toBe(12);
    let area = 0;
    for (let k = 0; k < 4; k++) {
      const o = 9 * k;
      expect([out[o], out[o + 1], out[o + 2]]).toBeVec([2, 0, 0], 1e-6);
      area += ((out[o + 3] - out[o]) * (out[o + 7] - out[o + 1]) - (out[o + 6] - out[o]) * (out[o + 4] - out[o + 1])) / 2;
    }
    expect(area).toBeVec((3 * Math.sqrt(3) / 2) * 4, 1e-6);
  });

  it('writeFan writes nothing for fewer than three vertices and keeps z of 3D input', () => {
    const out = new Float32Array(9).fill(5);
    expect(writeFan(out, [0, 0, 1, 1], 2, 2)).toBe(0);
    expect(Array.from(out)).toEqual([5, 5, 5, 5, 5, 5, 5, 5, 5]);
    expect(writeFan(out, [0, 0, 1, 1, 0, 2, 0, 1, 3], 3, 3)).toBe(3);
    expect(Array.from(out)).toEqual([0, 0, 1, 1, 0, 2, 0, 1, 3]);
  });
});

describe('nonFiniteAttributes (the robustness tests read every view with it)', () => {
  it('names plain and interleaved attributes holding NaN or Infinity, and nothing in finite buffers', async () => {
    const { BufferAttribute, BufferGeometry, Group, InstancedInterleavedBuffer, InterleavedBufferAttribute, Mesh } = await import('three');
    const { nonFiniteAttributes } = await import('../../src/render/finite-check');
    const root = new Group();
    const clean = new BufferGeometry();
    clean.setAttribute('position', new BufferAttribute(new Float32Array([0, 1, 2, 3, 4, 5]), 3));
    root.add(new Mesh(clean));
    expect(nonFiniteAttributes(root)).toEqual([]);

    const plain = new BufferGeometry();
    plain.setAttribute('position', new BufferAttribute(new Float32Array([0, 0, 0, 1, Number.NaN, 0]), 3));
    const bad = new Mesh(plain);
    bad.name = 'curve';
    root.add(bad);
    const interleaved = new BufferGeometry();
    const buffer = new InstancedInterleavedBuffer(new Float32Array([0, 0, 0, 1, 1, Number.POSITIVE_INFINITY]), 6, 1);
    interleaved.setAttribute('instanceStart', new InterleavedBufferAttribute(buffer, 3, 0));
    interleaved.setAttribute('instanceEnd', new InterleavedBufferAttribute(buffer, 3, 3));
    root.add(new Mesh(interleaved));
    // The shared interleaved array is reported once, under the first attribute that views it.
    expect(nonFiniteAttributes(root)).toEqual(['curve.position[4]', 'Mesh.instanceStart[5]']);
  });
});

describe('ThickLine segment pairs', () => {
  it('writeSegmentPairs turns interleaved point pairs into disjoint Line2 segments (2D gets z = 0)', () => {
    const out = new Float32Array(12).fill(9);
    // Two teeth of a comb: (0,0)→(1,2) and (3,4)→(5,6).
    writeSegmentPairs(out, [0, 0, 1, 2, 3, 4, 5, 6], 2, 2);
    expect(Array.from(out)).toEqual([0, 0, 0, 1, 2, 0, 3, 4, 0, 5, 6, 0]);
    writeSegmentPairs(out, [1, 2, 3, 4, 5, 6], 1, 3);
    expect(Array.from(out.subarray(0, 6))).toEqual([1, 2, 3, 4, 5, 6]);
    // Only `count` segments are written: the rest of the buffer is untouched.
    expect(Array.from(out.subarray(6))).toEqual([3, 4, 0, 5, 6, 0]);
  });
});

describe('ThickLine gaps', () => {
  it('writeSegmentsSkippingGaps leaves out every segment touching NaN, ±Infinity or a huge coordinate', () => {
    const src = [0, 0, 1, 0, NaN, 5, 2, 0, 3, 1, Infinity, 0, 4, 4, 5, 5, 6, 1e31, 7, 7];
    const out = new Float32Array(6 * 10).fill(-9);
    // Points 0–1 drawn, 2 is NaN, 3–4 drawn, 5 is infinite, 6–7 drawn, 8 is huge, 9 alone.
    expect(writeSegmentsSkippingGaps(out, src, 10, 2)).toBe(3);
    expect(Array.from(out.subarray(0, 18))).toEqual([0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 1, 0, 4, 4, 0, 5, 5, 0]);
    expect(out[18]).toBe(-9);
    expect(Array.from(out.subarray(0, 18)).every(Number.isFinite)).toBe(true);
  });

  it('keeps z of 3D input and writes a whole polyline when every point is finite', () => {
    const out = new Float32Array(12);
    expect(writeSegmentsSkippingGaps(out, [0, 0, 1, 1, 1, 2, 2, 2, 3], 3, 3)).toBe(2);
    expect(Array.from(out)).toEqual([0, 0, 1, 1, 1, 2, 1, 1, 2, 2, 2, 3]);
  });
});
