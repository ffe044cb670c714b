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

describe('layOutArrow (Arrow and ArrowSet draw with it)', () => {
  it('puts the head at the tip, sized min(size, 0.6·length), and stops the shaft inside it (2D)', async () => {
    const { Vector3 } = await import('three');
    const { layOutArrow } = await import('../../src/render/marks');
    const head = new Float32Array(18).fill(7);
    const shaft = new Float32Array(12).fill(7);
    // A 3-4-5 arrow from (1, 1): unit direction (0.6, 0.8); head 0.5 long (size), half-width 0.45·0.5.
    expect(layOutArrow(new Vector3(0, 0, 1), new Vector3(1, 1, 0), new Vector3(4, 5, 0), 0.5, head, 9, shaft, 6)).toBe(true);
    expect(Array.from(head.subarray(0, 9))).toEqual(Array(9).fill(7)); // writes at the offsets only
    const base = [4 - 0.6 * 0.5, 5 - 0.8 * 0.5];
    const side = [-0.8 * 0.225, 0.6 * 0.225]; // facing × axis = z × (0.6, 0.8)
    expect([head[9], head[10], head[11]]).toBeVec([4, 5, 0], 1e-6);
    expect([head[12], head[13], head[14]]).toBeVec([base[0] + side[0], base[1] + side[1], 0], 1e-6);
    expect([head[15], head[16], head[17]]).toBeVec([base[0] - side[0], base[1] - side[1], 0], 1e-6);
    expect(Array.from(shaft.subarray(6))).toBeVec([1, 1, 0, 4 - 0.6 * 0.4, 5 - 0.8 * 0.4, 0], 1e-6);
    // A short arrow: the head is 60 % of it.
    layOutArrow(new Vector3(0, 0, 1), new Vector3(0, 0, 0), new Vector3(0.5, 0, 0), 10, head, 0, shaft, 0);
    expect([head[3], head[6]]).toBeVec([0.2, 0.2], 1e-6);
  });

  it('projects onto the plane facing the viewer and refuses an arrow pointing at it', async () => {
    const { Vector3 } = await import('three');
    const { layOutArrow } = await import('../../src/render/marks');
    const head = new Float32Array(9);
    const shaft = new Float32Array(6);
    // Seen along −z: the z part of (0, 2, 5) is dropped, the head lies in z = tip.z's plane (side ẑ × ŷ = −x̂).
    expect(layOutArrow(new Vector3(0, 0, 1), new Vector3(0, 0, 0), new Vector3(0, 2, 5), 0.4, head, 0, shaft, 0)).toBe(true);
    expect([head[3], head[4], head[5]]).toBeVec([-0.18, 1.6, 5], 1e-6);
    shaft.fill(3);
    expect(layOutArrow(new Vector3(0, 0, 1), new Vector3(0, 0, 0), new Vector3(0, 0, 3), 0.4, head, 0, shaft, 0)).toBe(false);
    expect(Array.from(shaft)).toEqual([3, 3, 3, 3, 3, 3]);
  });
});

describe('materials in src/', () => {
  it('a transparent double-sided material is drawn in one pass (forceSinglePass), not re-programmed twice per frame', async () => {
    const { readdirSync, readFileSync } = await import('node:fs');
    const { join } = await import('node:path');
    const files = (readdirSync('src', { recursive: true }) as string[]).filter((f) => f.endsWith('.ts')).map((f) => join('src', f));
    const offenders: string[] = [];
    let seen = 0;
    for (const file of files) {
      const text = readFileSync(file, 'utf8');
      for (const m of text.matchAll(/new Mesh\w*Material\(\{[^}]*\}/g)) {
        const literal = m[0];
        if (!/side: DoubleSide/.test(literal) || !/transparent/.test(literal)) continue;
        seen++;
        if (!/forceSinglePass: true/.test(literal)) offenders.push(`${file}: ${literal}`);
      }
    }
    expect(seen).toBeGreaterThanOrEqual(4); // fill, piece2d, glyph ×2: the scan still finds them
    expect(offenders).toEqual([]);
  });
});
