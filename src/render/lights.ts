import { DirectionalLight, HemisphereLight } from 'three';
import type { View } from './view';

/**
 * Light for the lit surfaces of a 3D view (swept ribbons and tubes, clones): a sky/ground hemisphere so
 * no face is black, and a key light from above and in front, so a surface's twist reads as shading.
 */
export function addLights(view: View): void {
  const sky = new HemisphereLight('#ffffff', '#8a8f99', 1.6);
  const key = new DirectionalLight('#ffffff', 1.4);
  key.position.set(4, 9, 6);
  view.scene.add(view.scope.object(sky), view.scope.object(key));
}
