import { BufferGeometry, Color, InstancedMesh, LineSegments, Line, Matrix4, Mesh, Object3D, SRGBColorSpace, Vector2, Vector3, WebGLRenderTarget, type Material, type WebGLRenderer } from 'three';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import type { View } from './view';

/**
 * Handout exports of one view (src/app/export.ts puts them in the widget bar):
 * - `renderViewPixels`: the view drawn again into an offscreen target `scale` times its CSS size (thick
 *   lines keep their look: their width is relative to the CSS-px resolution), as RGBA rows top to bottom.
 * - `viewToSvg`: a 2D view's scene as vector paths — thick lines and line segments as strokes, meshes
 *   (discs, arrow heads, shaded hulls, pieces) as filled triangles — in the view's CSS px.
 * Only for exports (allocations are fine here: this runs once per click).
 */
export function renderViewPixels(renderer: WebGLRenderer, view: View, scale: number): { width: number; height: number; data: Uint8ClampedArray<ArrayBuffer> } {
  const width = Math.max(1, Math.round(view.size.x * scale));
  const height = Math.max(1, Math.round(view.size.y * scale));
  const target = new WebGLRenderTarget(width, height, { samples: 4 });
  target.texture.colorSpace = SRGBColorSpace;
  const previous = renderer.getRenderTarget();
  const clear = renderer.getClearColor(new Color());
  const clearAlpha = renderer.getClearAlpha();
  const scissor = renderer.getScissorTest();
  try {
    view.beforeRender();
    renderer.setRenderTarget(target);
    renderer.setScissorTest(false);
    renderer.setClearColor(view.background, 1);
    renderer.clear(true, true, true);
    renderer.render(view.scene, view.camera);
    const raw = new Uint8Array(width * height * 4);
    renderer.readRenderTargetPixels(target, 0, 0, width, height, raw);
    // WebGL rows run bottom to top; images top to bottom.
    const data = new Uint8ClampedArray(raw.length);
    const row = width * 4;
    for (let y = 0; y < height; y++) data.set(raw.subarray((height - 1 - y) * row, (height - y) * row), y * row);
    return { width, height, data };
  } finally {
    renderer.setRenderTarget(previous);
    renderer.setClearColor(clear, clearAlpha);
    renderer.setScissorTest(scissor);
    target.dispose();
  }
}

function visibleInScene(o: Object3D): boolean {
  for (let p: Object3D | null = o; p; p = p.parent) if (!p.visible) return false;
  return true;
}

function materialColor(material: Material | Material[]): { color: string; opacity: number; base: Color } | null {
  const m = (Array.isArray(material) ? material[0] : material) as Material & { color?: Color; opacity: number };
  if (!m || !m.visible || !m.color) return null;
  return { color: `#${m.color.getHexString()}`, opacity: m.transparent ? m.opacity : 1, base: m.color };
}

const fmt = (x: number) => (Math.round(x * 100) / 100).toString();

/** The SVG text (a standalone document) of a 2D view's scene, plus `extra` markup (labels) on top. */
export function viewToSvg(view: View, extra = ''): string {
  const w = view.size.x;
  const h = view.size.y;
  view.beforeRender();
  view.scene.updateMatrixWorld();
  const out: string[] = [];
  const p = new Vector3();
  const q = new Vector2();
  const world = new Matrix4();
  const instance = new Matrix4();
  const tint = new Color();
  const local = (x: number, y: number, z: number, m: Matrix4) => {
    p.set(x, y, z).applyMatrix4(m);
    view.worldToLocal(q, p);
    return `${fmt(q.x)} ${fmt(q.y)}`;
  };
  // Draw order as WebGL draws these (no depth test in 2D): renderOrder, then scene order.
  const objects: Object3D[] = [];
  view.scene.traverse((o) => {
    if (visibleInScene(o)) objects.push(o);
  });
  objects.sort((a, b) => a.renderOrder - b.renderOrder);
  for (const o of objects) {
    const geometry = (o as Mesh).geometry as BufferGeometry | undefined;
    if (!geometry) continue;
    if (o instanceof LineSegments2) {
      // Line2 / LineSegments2: instanced segments, `instanceCount` of them in use.
      const start = geometry.getAttribute('instanceStart');
      const end = geometry.getAttribute('instanceEnd');
      const style = materialColor(o.material);
      if (!start || !end || !style) continue;
      const count = Math.min(start.count, (geometry as BufferGeometry & { instanceCount?: number }).instanceCount ?? start.count);
      if (!Number.isFinite(count) || count <= 0) continue;
      const m = o.matrixWorld;
      let d = '';
      let last = '';
      for (let i = 0; i < count; i++) {
        const a = local(start.getX(i), start.getY(i), start.getZ(i), m);
        const b = local(end.getX(i), end.getY(i), end.getZ(i), m);
        d += a === last ? ` L${b}` : ` M${a} L${b}`;
        last = b;
      }
      const width = (o.material as unknown as { linewidth: number }).linewidth;
      out.push(`<path class="ib-svg-line" d="${d.trim()}" fill="none" stroke="${style.color}" stroke-opacity="${fmt(style.opacity)}" stroke-width="${fmt(width)}" stroke-linecap="round" stroke-linejoin="round"/>`);
    } else if (o instanceof LineSegments || o instanceof Line) {
      const pos = geometry.getAttribute('position');
      const style = materialColor(o.material);
      if (!pos || !style) continue;
      const n = Math.min(pos.count, geometry.drawRange.start + geometry.drawRange.count);
      const step = o instanceof LineSegments ? 2 : 1;
      let d = '';
      for (let i = geometry.drawRange.start; i + (step - 1) < n; i += step) {
        if (step === 2) d += ` M${local(pos.getX(i), pos.getY(i), pos.getZ(i), o.matrixWorld)} L${local(pos.getX(i + 1), pos.getY(i + 1), pos.getZ(i + 1), o.matrixWorld)}`;
        else d += `${i === geometry.drawRange.start ? ' M' : ' L'}${local(pos.getX(i), pos.getY(i), pos.getZ(i), o.matrixWorld)}`;
      }
      if (d) out.push(`<path d="${d.trim()}" fill="none" stroke="${style.color}" stroke-opacity="${fmt(style.opacity)}" stroke-width="1"/>`);
    } else if (o instanceof Mesh) {
      const pos = geometry.getAttribute('position');
      const style = materialColor(o.material);
      if (!pos || !style) continue;
      const index = geometry.getIndex();
      const total = index ? index.count : pos.count;
      const first = geometry.drawRange.start;
      const last = Math.min(total, first + geometry.drawRange.count);
      const copies = o instanceof InstancedMesh ? o.count : 1;
      // Instances with colours of their own (Dots, handle discs): the material's colour times the instance's,
      // one path per run of instances of one colour.
      const tinted = o instanceof InstancedMesh && o.instanceColor !== null ? o : null;
      let color = style.color;
      let d = '';
      const fill = () => {
        // A hairline stroke in the fill's colour closes the seams between triangles.
        if (d) out.push(`<path d="${d.trim()}" fill="${color}" fill-opacity="${fmt(style.opacity)}" stroke="${color}" stroke-opacity="${fmt(style.opacity)}" stroke-width="0.3"/>`);
        d = '';
      };
      for (let k = 0; k < copies; k++) {
        if (tinted) {
          const c = `#${tinted.getColorAt(k, tint).multiply(style.base).getHexString()}`;
          if (c !== color) {
            fill();
            color = c;
          }
        }
        if (o instanceof InstancedMesh) {
          o.getMatrixAt(k, instance);
          world.multiplyMatrices(o.matrixWorld, instance);
        } else world.copy(o.matrixWorld);
        for (let i = first; i + 2 < last; i += 3) {
          const v = (j: number) => (index ? index.getX(j) : j);
          const a = v(i), b = v(i + 1), c = v(i + 2);
          d += ` M${local(pos.getX(a), pos.getY(a), pos.getZ(a), world)} L${local(pos.getX(b), pos.getY(b), pos.getZ(b), world)} L${local(pos.getX(c), pos.getY(c), pos.getZ(c), world)}Z`;
        }
      }
      fill();
    }
  }
  const bg = `#${view.background.getHexString()}`;
  return (
    `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}">` +
    `<rect width="${w}" height="${h}" fill="${bg}"/><g>${out.join('')}</g>${extra}</svg>`
  );
}
