/**
 * The yardstick of `npm run bench:interaction`: the least a widget drag must do. One full-window WebGL2
 * canvas set up like the app's stage, one three.js Line2 of 256 points rewritten in place per pointer
 * move (a quadratic Bezier bending towards the handle), one DOM handle following the pointer with pointer
 * capture, and one render in requestAnimationFrame after a move. Nothing else: every widget is compared
 * with this page, so it must stay minimal — but it must really draw every move, like a widget does.
 */
import { Color, InstancedInterleavedBuffer, InterleavedBufferAttribute, OrthographicCamera, Scene, WebGLRenderer } from 'three';
import { Line2 } from 'three/examples/jsm/lines/Line2.js';
import { LineGeometry } from 'three/examples/jsm/lines/LineGeometry.js';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';

declare global {
  interface Window {
    /** Frames drawn so far: the bench checks that every move was rendered. */
    __reference?: { frames(): number };
  }
}

const POINTS = 256;
const HIT_RADIUS = 24;

// The same context attributes and renderer set-up as src/render/stage.ts.
const canvas = document.createElement('canvas');
const gl = canvas.getContext('webgl2', { antialias: true, alpha: true, premultipliedAlpha: true });
if (!gl) throw new Error('the interaction bench reference needs WebGL2');
const renderer = new WebGLRenderer({ canvas, context: gl, antialias: true, alpha: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.setClearColor(new Color('#ffffff'), 1);
document.body.appendChild(canvas);

const width = document.documentElement.clientWidth;
const height = document.documentElement.clientHeight;
renderer.setSize(width, height, false);
// World units are CSS px, y up, origin at the bottom-left corner.
const camera = new OrthographicCamera(0, width, height, 0, -1, 1);
const scene = new Scene();

// The buffers as src/render/thick-line.ts builds them, so a move rewrites them in place
// (LineGeometry.setPositions would allocate new ones per move).
const segments = new Float32Array((POINTS - 1) * 6);
const buffer = new InstancedInterleavedBuffer(segments, 6, 1);
const geometry = new LineGeometry();
geometry.setAttribute('instanceStart', new InterleavedBufferAttribute(buffer, 3, 0));
geometry.setAttribute('instanceEnd', new InterleavedBufferAttribute(buffer, 3, 3));
geometry.instanceCount = POINTS - 1;
const material = new LineMaterial({ color: 0x1d2430, linewidth: 3.5 });
material.resolution.set(width, height);
const line = new Line2(geometry, material);
line.frustumCulled = false;
scene.add(line);

const handle = document.querySelector<HTMLElement>('[data-handle="ref"]')!;
// Handle position in CSS px from the top-left corner (the pointer's coordinates).
let hx = width / 2;
let hy = height / 3;
let grabX = 0;
let grabY = 0;
let dragId: number | null = null;
let frameRequested = false;
let frames = 0;

/** A quadratic Bezier from the left to the right third of the window whose control point is the handle. */
function writeCurve(): void {
  const ax = width * 0.2, ay = height * 0.5, bx = width * 0.8, by = height * 0.5;
  const cx = hx, cy = height - hy;
  let px = ax, py = ay;
  for (let i = 1; i < POINTS; i++) {
    const t = i / (POINTS - 1), s = 1 - t;
    const x = s * s * ax + 2 * s * t * cx + t * t * bx;
    const y = s * s * ay + 2 * s * t * cy + t * t * by;
    const o = (i - 1) * 6;
    segments[o] = px;
    segments[o + 1] = py;
    segments[o + 2] = 0;
    segments[o + 3] = x;
    segments[o + 4] = y;
    segments[o + 5] = 0;
    px = x;
    py = y;
  }
  buffer.needsUpdate = true;
}

function frame(): void {
  frameRequested = false;
  writeCurve();
  handle.style.transform = `translate(${hx.toFixed(1)}px, ${hy.toFixed(1)}px)`;
  renderer.render(scene, camera);
  frames++;
}

function requestFrame(): void {
  if (frameRequested) return;
  frameRequested = true;
  requestAnimationFrame(frame);
}

handle.addEventListener('pointerdown', (e) => {
  if (e.button !== 0 || dragId !== null) return;
  e.preventDefault();
  handle.setPointerCapture(e.pointerId);
  dragId = e.pointerId;
  grabX = hx - e.clientX;
  grabY = hy - e.clientY;
});
handle.addEventListener('pointermove', (e) => {
  if (e.pointerId !== dragId) return;
  // Kept HIT_RADIUS inside the window, as the app keeps its points inside their view.
  hx = Math.min(width - HIT_RADIUS, Math.max(HIT_RADIUS, e.clientX + grabX));
  hy = Math.min(height - HIT_RADIUS, Math.max(HIT_RADIUS, e.clientY + grabY));
  requestFrame();
});
const release = (e: PointerEvent) => {
  if (e.pointerId !== dragId) return;
  dragId = null;
  if (handle.hasPointerCapture(e.pointerId)) handle.releasePointerCapture(e.pointerId);
};
handle.addEventListener('pointerup', release);
handle.addEventListener('pointercancel', release);

window.__reference = { frames: () => frames };
requestFrame();
