import type { BufferAttribute, InterleavedBufferAttribute, Object3D } from 'three';

/**
 * Where a scene holds a non-finite number in a vertex buffer: "<object name or type>.<attribute>" for each
 * attribute with a NaN or ±Infinity anywhere in its array. The robustness tests read every view's buffers
 * with it after degenerate input (coincident points, zero tangents, straight curves): a NaN that reaches
 * the GPU draws nothing, or garbage, without any error.
 */
export function nonFiniteAttributes(root: Object3D): string[] {
  const found: string[] = [];
  const seen = new Set<ArrayLike<number>>();
  root.traverse((object) => {
    const geometry = (object as { geometry?: { attributes?: Record<string, BufferAttribute | InterleavedBufferAttribute> } }).geometry;
    if (!geometry?.attributes) return;
    for (const [name, attribute] of Object.entries(geometry.attributes)) {
      const array: ArrayLike<number> = 'isInterleavedBufferAttribute' in attribute && attribute.isInterleavedBufferAttribute ? attribute.data.array : attribute.array;
      if (seen.has(array)) continue;
      seen.add(array);
      for (let i = 0; i < array.length; i++) {
        if (!Number.isFinite(array[i])) {
          found.push(`${object.name || object.type}.${name}[${i}]`);
          break;
        }
      }
    }
  });
  return found;
}
