import { Vector3, type BufferGeometry, type Object3D } from 'three';
import { boundingSphereInto, type Sphere } from '../core/camera-fit';

/**
 * The bounding sphere (core's boundingSphereInto, over their vertices in world space) of the shown meshes
 * and lines under `roots`, for View.frameFigure: a figure built of parts (the robot, the transformed objects).
 * Hidden objects (and all under them) do not count; null when nothing is shown. Runs at a fit, not per frame.
 */
export function shownSphereInto(out: Sphere, roots: readonly Object3D[]): Sphere | null {
  const points: number[][] = [];
  for (const root of roots) {
    let shown = true;
    for (let o: Object3D | null = root; o; o = o.parent) shown &&= o.visible;
    if (!shown) continue;
    root.updateWorldMatrix(true, true);
    root.traverseVisible((o) => {
      const position = (o as { geometry?: BufferGeometry }).geometry?.getAttribute?.('position');
      if (!position || position.itemSize !== 3) return;
      for (let i = 0; i < position.count; i++) {
        V.fromBufferAttribute(position, i).applyMatrix4(o.matrixWorld);
        points.push([V.x, V.y, V.z]);
      }
    });
  }
  return points.length ? boundingSphereInto(out, points) : null;
}

const V = new Vector3();
