import { WebGLRenderer, Color, ShaderMaterial, Vector2, type Material, type Object3D } from 'three';
import type { View } from './view';

/**
 * The DOM event (bubbling, `detail` = the error) by which a failing part tells its widget's frame: the
 * stage sends it from a view whose drawing threw, the app from an event handler inside a widget.
 */
export const WIDGET_ERROR_EVENT = 'ib-widget-error';

/**
 * The one WebGL2 context of a page. Every view of every widget is a rectangle of this single canvas
 * (scissor + viewport), so twenty widgets on the lecture page cost one context, not twenty (browsers cap
 * contexts at ~16 and drop the oldest).
 *
 * The canvas is fixed over the window with `pointer-events: none`; each view follows its DOM element's
 * box, and DOM overlays (handle proxies, labels) sit above it. Rendering is on demand: `requestRender()`
 * schedules one frame; a frame draws only the views whose element is on screen.
 *
 * Layout is read only when it may have changed — after a scroll, a resize of the window, of the page's
 * content or of a view (`invalidateLayout`) — never per frame: reading element boxes in a frame after a
 * drag changed some text forces a synchronous layout (measured at 4–6 ms per move in Hermite).
 */
/** The no-WebGL2 message (render does not import src/ui/i18n, so the two languages are written here). */
export const NO_WEBGL2 = {
  en:
    'This view needs WebGL2, which this browser or device does not provide (or has switched off). ' +
    'The controls and formulas still work; try a current Chrome, Firefox, Edge or Safari with hardware acceleration on.',
  pl:
    'Ten widok potrzebuje WebGL2, którego ta przeglądarka lub to urządzenie nie zapewnia (albo ma wyłączone). ' +
    'Przyciski i wzory nadal działają; spróbuj aktualnej wersji Chrome, Firefoksa, Edge lub Safari z włączonym przyspieszaniem sprzętowym.',
} as const;

/** How often `gpuCaughtUp` looks at its fence. */
const GPU_POLL_MS = 30;

export class Stage {
  readonly canvas: HTMLCanvasElement | null;
  readonly renderer: WebGLRenderer | null;
  /** Why there is no renderer, in words for the user in each interface language (null when WebGL2 works). */
  readonly unavailableReason: Readonly<Record<'en' | 'pl', string>> | null;
  private readonly views = new Set<View>();
  private frameRequested = false;
  /** The view whose beforeRender is running: what it invalidates is drawn in this same frame. */
  private preparing: View | null = null;
  private contextLost = false;
  private frameCount = 0;
  private viewDrawCount = 0;
  /** Shader programs held for the page's lifetime (see keepPrograms). */
  private readonly keptPrograms = new WeakSet<object>();
  private keptProgramCount = 0;
  /** One compiled material per custom shader source, never disposed (see releaseMaterial). */
  private readonly keptShaderMaterials = new Map<string, Material>();
  private readonly listeners: Array<() => void> = [];
  /** Whether the cached viewport size and view rectangles are current. */
  private layoutValid = false;
  private viewportWidth = 0;
  private viewportHeight = 0;
  private readonly rects = new Map<View, ViewRect>();
  private readonly resizeObserver: ResizeObserver | null = null;
  private paused = false;
  /** Views to redraw in the next frame; everything when `fullFrame` (layout, size or the view set changed). */
  private readonly dirty = new Set<View>();
  /** Views whose whole scene has been compiled (at their first draw or hidden draw, `compileScene`). */
  private readonly sceneCompiled = new WeakSet<View>();
  private fullFrame = true;

  constructor(doc: Document = document) {
    const canvas = doc.createElement('canvas');
    canvas.className = 'ib-stage-canvas';
    canvas.setAttribute('aria-hidden', 'true');
    // Created at the viewport's size (CSS px; draw() sets the pixel ratio): a drawing buffer resized from the
    // default 300 × 150 is allocated twice, and the first frame waits for both.
    const win0 = doc.defaultView;
    if (win0 && win0.innerWidth > 0 && win0.innerHeight > 0) {
      canvas.width = win0.innerWidth;
      canvas.height = win0.innerHeight;
    }
    // preserveDrawingBuffer: a frame redraws only the views that changed; the others keep their pixels.
    const gl = canvas.getContext('webgl2', { antialias: true, alpha: true, premultipliedAlpha: true, preserveDrawingBuffer: true });
    if (!gl) {
      this.canvas = null;
      this.renderer = null;
      this.unavailableReason = NO_WEBGL2;
      return;
    }
    this.canvas = canvas;
    this.unavailableReason = null;
    this.renderer = new WebGLRenderer({ canvas, context: gl, antialias: true, alpha: true });
    this.renderer.autoClear = false;
    // three asks for the program's and both shaders' info logs and the link status at a program's first use:
    // four more round trips to the GPU process per program, each waiting behind whatever it is doing (under
    // SwiftShader, reading back the page's frames: 30-50 ms each while the lecture page scrolls). They only
    // report errors, so they run in development (`npm run dev`), as three's docs advise, not in the build.
    this.renderer.debug.checkShaderErrors = import.meta.env.DEV;
    doc.body.appendChild(canvas);

    const win = doc.defaultView ?? window;
    const onChange = () => this.invalidateLayout();
    this.on(win, 'resize', onChange);
    this.on(win, 'scroll', onChange, { passive: true, capture: true });
    // Content growing or shrinking (a widget mounting above, a notice) moves the views below it.
    this.resizeObserver = new ResizeObserver(onChange);
    this.resizeObserver.observe(doc.body);
    this.resizeObserver.observe(canvas);
    this.listeners.push(() => this.resizeObserver?.disconnect());
    this.on(canvas, 'webglcontextlost', (e: Event) => {
      // preventDefault tells the browser we will handle restoration; three re-initialises its state.
      e.preventDefault();
      this.contextLost = true;
    });
    this.on(canvas, 'webglcontextrestored', () => {
      this.contextLost = false;
      this.fullFrame = true;
      this.requestRender();
    });
    this.watchPixelRatio(win);
  }

  private on(target: EventTarget, type: string, fn: (e: Event) => void, opts?: AddEventListenerOptions): void {
    target.addEventListener(type, fn, opts);
    this.listeners.push(() => target.removeEventListener(type, fn, opts));
  }

  /** Re-render when the window moves to a screen with another device pixel ratio (or the user zooms). */
  private watchPixelRatio(win: Window): void {
    let mql: MediaQueryList | null = null;
    const listen = () => {
      mql?.removeEventListener('change', listen);
      mql = win.matchMedia(`(resolution: ${win.devicePixelRatio}dppx)`);
      mql.addEventListener('change', listen);
      this.requestRender();
    };
    listen();
    this.listeners.push(() => mql?.removeEventListener('change', listen));
  }

  get available(): boolean {
    return this.renderer !== null;
  }

  /** Number of frames drawn so far (tests use it to check on-demand rendering). */
  get frames(): number {
    return this.frameCount;
  }

  /**
   * Number of views drawn so far, over every frame: a frame may draw none (the stage's first, cleared
   * before any widget has mounted), so "the first widget drawn" is this turning non-zero (bench:page).
   */
  get viewsDrawn(): number {
    return this.viewDrawCount;
  }

  /** Every view on the page (tests read their scenes' buffers). */
  eachView(fn: (view: View) => void): void {
    for (const view of this.views) fn(view);
  }

  addView(view: View): () => void {
    this.views.add(view);
    this.resizeObserver?.observe(view.element);
    this.invalidateLayout();
    return () => {
      this.views.delete(view);
      this.rects.delete(view);
      this.dirty.delete(view);
      this.resizeObserver?.unobserve(view.element);
      // Its rectangle must be cleared.
      this.fullFrame = true;
      this.requestRender();
    };
  }

  /** The views drawn inside `root` (a widget's body), in document order (handout exports). */
  viewsWithin(root: Node): View[] {
    return [...this.views].filter((v) => root.contains(v.element)).sort((a, b) => (a.element.compareDocumentPosition(b.element) & Node.DOCUMENT_POSITION_FOLLOWING ? -1 : 1));
  }

  /** Element boxes may have moved: read them again before the next frame (and draw one). */
  invalidateLayout(): void {
    this.layoutValid = false;
    this.fullFrame = true;
    this.requestRender();
  }

  /** Read the viewport size and every view's box, once per layout change. */
  private measure(doc: Document): void {
    // The layout viewport without scrollbars: the box the fixed canvas covers and rects are measured in.
    this.viewportWidth = doc.documentElement.clientWidth;
    this.viewportHeight = doc.documentElement.clientHeight;
    // The canvas covers exactly that box: a phone widens its layout viewport over a page wider than the screen
    // (innerWidth 407 for clientWidth 390), and a canvas at 100 % of it stretched the drawing off the handles.
    const canvas = this.canvas;
    if (canvas) {
      const w = `${this.viewportWidth}px`;
      const h = `${this.viewportHeight}px`;
      if (canvas.style.width !== w) canvas.style.width = w;
      if (canvas.style.height !== h) canvas.style.height = h;
    }
    for (const view of this.views) {
      const r = view.element.getBoundingClientRect();
      let cached = this.rects.get(view);
      if (!cached) this.rects.set(view, (cached = { left: 0, top: 0, width: 0, height: 0 }));
      cached.left = r.left;
      cached.top = r.top;
      cached.width = r.width;
      cached.height = r.height;
    }
    this.layoutValid = true;
  }

  /**
   * Stop drawing (a slide deck hid this widget's slide): requests are remembered and one frame is drawn
   * on resume, so a hidden iframe costs nothing.
   */
  setPaused(paused: boolean): void {
    if (paused === this.paused) return;
    this.paused = paused;
    if (!paused) this.invalidateLayout();
  }

  get isPaused(): boolean {
    return this.paused;
  }

  /**
   * Schedule a frame that redraws `view` (a view's content changed), or every view (no argument). A
   * drag in one view of a widget with four then draws one, not four.
   */
  requestRender(view?: View): void {
    // A part laying itself out for the frame being drawn (an arrow head sized to the zoom) needs no next frame.
    if (view && view === this.preparing) return;
    if (view) this.dirty.add(view);
    else this.fullFrame = true;
    if (this.paused || this.frameRequested || !this.renderer) return;
    this.frameRequested = true;
    requestAnimationFrame(() => {
      this.frameRequested = false;
      // Paused since it was asked for (a slide hidden meanwhile): drawn on resume, which asks for a frame.
      if (this.paused) return;
      this.draw();
    });
  }

  /** Draw every on-screen view now (synchronously). */
  renderNow(): void {
    this.fullFrame = true;
    this.draw();
  }

  /** Draw the changed views (every on-screen view after a layout, size or view-set change). */
  private draw(): void {
    const renderer = this.renderer;
    const canvas = this.canvas;
    if (!renderer || !canvas || this.contextLost) return;
    const win = canvas.ownerDocument.defaultView ?? window;
    if (!this.layoutValid) this.measure(canvas.ownerDocument);
    const width = this.viewportWidth;
    const height = this.viewportHeight;
    const dpr = win.devicePixelRatio || 1;
    if (renderer.getPixelRatio() !== dpr) {
      renderer.setPixelRatio(dpr);
      this.fullFrame = true;
    }
    const size = renderer.getSize(SIZE);
    // A new drawing-buffer size (or pixel ratio) starts from an empty buffer.
    if (size.x !== width || size.y !== height) {
      renderer.setSize(width, height, false);
      this.fullFrame = true;
    }
    const full = this.fullFrame;
    this.fullFrame = false;
    if (full) {
      renderer.setScissorTest(false);
      renderer.setClearColor(TRANSPARENT, 0); // outside the views the page shows through
      renderer.clear(true, true, true);
    }
    renderer.setScissorTest(true);
    for (const view of full ? this.views : this.dirty) {
      const rect = this.rects.get(view);
      if (!rect) continue;
      if (rect.width < 1 || rect.height < 1) continue;
      const bottom = rect.top + rect.height;
      if (bottom < 0 || rect.top > height || rect.left + rect.width < 0 || rect.left > width) continue;
      try {
        this.preparing = view;
        view.layout(rect);
        view.beforeRender();
        this.preparing = null;
        // three's viewport/scissor take CSS px with a bottom-left origin and apply the pixel ratio themselves.
        const x = rect.left;
        const y = height - bottom;
        renderer.setViewport(x, y, rect.width, rect.height);
        renderer.setScissor(x, y, rect.width, rect.height);
        renderer.setClearColor(view.background, view.backgroundAlpha);
        renderer.clear(true, true, false);
        this.compileScene(renderer, view);
        renderer.render(view.scene, view.camera);
        this.viewDrawCount++;
      } catch (err) {
        this.preparing = null;
        // One widget's failure must not stop the others: this view is no longer drawn, and its widget's
        // frame is told (the app shows the failure there; see WIDGET_ERROR_EVENT).
        this.views.delete(view);
        this.rects.delete(view);
        view.element.dispatchEvent(new CustomEvent(WIDGET_ERROR_EVENT, { bubbles: true, detail: err }));
      }
    }
    this.dirty.clear();
    renderer.setScissorTest(false);
    this.keepPrograms(renderer);
    this.frameCount++;
  }

  /**
   * The shader programs `view` needs, as steps to be run in tasks of their own before the view is first on
   * screen: per material not compiled yet, one step that compiles its program (with the view's lights) and,
   * to be run a while later, one that reads its link. Under SwiftShader a program takes up to a hundred
   * milliseconds or more to link, in the GPU process; a query about it waits for that (there is no
   * KHR_parallel_shader_compile to ask without waiting), so a query made at once held the main thread
   * for the whole link, and a widget's first draw with all its programs at once was a task of several
   * hundred. Asked once the link is done, the query is immediate.
   */
  warmSteps(view: View): { compile: Array<() => void>; link: Array<() => void> } {
    const renderer = this.renderer;
    const compile: Array<() => void> = [];
    const link: Array<() => void> = [];
    if (!renderer) return { compile, link };
    const seen = new Set<Material>();
    const program = (m: Material) => (renderer.properties.get(m) as { currentProgram?: { getUniforms(): unknown } }).currentProgram;
    const usable = () => !this.contextLost && this.views.has(view);
    view.scene.traverse((object) => {
      const o = object as Object3D & { isMesh?: boolean; isLine?: boolean; isPoints?: boolean; isSprite?: boolean; material?: Material | Material[] };
      if (!o.material || !(o.isMesh || o.isLine || o.isPoints || o.isSprite)) return;
      for (const m of Array.isArray(o.material) ? o.material : [o.material]) {
        if (seen.has(m) || program(m)) continue;
        seen.add(m);
        compile.push(() => {
          if (!usable() || program(m)) return;
          try {
            renderer.compile(o, view.camera, view.scene);
          } catch {
            // The view's first draw meets the same problem and reports it to its widget.
          }
        });
        link.push(() => {
          if (!usable()) return;
          try {
            program(m)?.getUniforms();
          } catch {
            // As above: the first draw reports it.
          }
        });
      }
    });
    return { compile, link };
  }

  /**
   * Resolves once the GPU process has carried out every command sent so far (compiles and links included),
   * found without waiting: a fence is polled between tasks (WebGL updates a fence's status only between
   * tasks, and asking does not block), at most `limitMs` long. A query about a program linked before then
   * is answered at once; asked while its link runs, it waits for the link (under SwiftShader, at a loaded
   * GPU process, up to a hundred milliseconds and more).
   */
  gpuCaughtUp(limitMs = 2000): Promise<void> {
    const gl = this.renderer?.getContext() as WebGL2RenderingContext | undefined;
    if (!gl || this.contextLost) return Promise.resolve();
    const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    if (!sync) return Promise.resolve();
    gl.flush();
    const start = performance.now();
    return new Promise((resolve) => {
      const poll = () => {
        if (this.contextLost || gl.getSyncParameter(sync, gl.SYNC_STATUS) === gl.SIGNALED || performance.now() - start > limitMs) {
          gl.deleteSync(sync);
          resolve();
        } else setTimeout(poll, GPU_POLL_MS);
      };
      setTimeout(poll, GPU_POLL_MS);
    });
  }

  /**
   * Draw `view` once into an empty scissor box, off screen or not (the canvas is unchanged): its programs
   * are linked and its buffers uploaded now, in a task of their own, rather than in the frame in which the
   * view scrolls into sight. The lecture page calls it for each view of a widget mounted ahead of the scroll.
   */
  prerender(view: View): void {
    const renderer = this.renderer;
    const canvas = this.canvas;
    if (!renderer || !canvas || this.contextLost || !this.views.has(view)) return;
    if (!this.layoutValid) this.measure(canvas.ownerDocument);
    const rect = this.rects.get(view);
    if (!rect || rect.width < 1 || rect.height < 1) return;
    try {
      this.preparing = view;
      view.layout(rect);
      view.beforeRender();
      this.preparing = null;
      renderer.setScissorTest(true);
      renderer.setViewport(0, 0, rect.width, rect.height);
      renderer.setScissor(0, 0, 0, 0);
      this.compileScene(renderer, view);
      renderer.render(view.scene, view.camera);
      renderer.setScissorTest(false);
      this.keepPrograms(renderer);
    } catch {
      this.preparing = null;
      renderer.setScissorTest(false);
      // Its real first draw meets the same problem and reports it to its widget.
    }
  }

  /**
   * Compile the programs of `view`'s whole scene, once, before its first draw (on screen or hidden): parts
   * hidden then (a handle's hover ring, a step's later pieces) link while the view is shown, not in the
   * frame that first shows them, which would wait for them.
   */
  private compileScene(renderer: WebGLRenderer, view: View): void {
    if (this.sceneCompiled.has(view)) return;
    this.sceneCompiled.add(view);
    renderer.compile(view.scene, view.camera);
  }

  /**
   * Dispose of a material a part no longer needs. three.js numbers a custom shader's source anew once no
   * material uses it (and the number is part of the program's cache key), so the first compiled material
   * of each custom shader (three's LineMaterial, for every thick line) is kept instead: the held programs
   * of keepPrograms then match on every later mount.
   */
  releaseMaterial(material: Material): void {
    const renderer = this.renderer;
    if (renderer && material instanceof ShaderMaterial) {
      const key = material.vertexShader + material.fragmentShader;
      if (!this.keptShaderMaterials.has(key) && (renderer.properties.get(material) as { currentProgram?: unknown }).currentProgram !== undefined) {
        this.keptShaderMaterials.set(key, material);
        return;
      }
    }
    material.dispose();
  }

  /**
   * three.js deletes a shader program when the last material using it is disposed, so a widget mounted
   * again (Restart, a deck resetting it, a test's mount/dispose cycles) compiled all its shaders again:
   * 80–350 ms per mount under SwiftShader. The page has a few dozen distinct programs in all, so each is
   * held once from its first use (one extra use count) and three reuses it on every later mount.
   */
  private keepPrograms(renderer: WebGLRenderer): void {
    const programs = renderer.info.programs;
    if (!programs || programs.length === this.keptProgramCount) return;
    for (let i = 0; i < programs.length; i++) {
      const program = programs[i];
      if (this.keptPrograms.has(program)) continue;
      this.keptPrograms.add(program);
      program.usedTimes++;
    }
    this.keptProgramCount = programs.length;
  }

  dispose(): void {
    for (const off of this.listeners.splice(0)) off();
    this.renderer?.dispose();
    this.canvas?.remove();
  }
}

/** A view's box in CSS px relative to the viewport (what getBoundingClientRect gave at the last measure). */
interface ViewRect {
  left: number;
  top: number;
  width: number;
  height: number;
}

const SIZE = new Vector2();
const TRANSPARENT = new Color(0x000000);

let shared: Stage | null = null;

/** The page's stage, created on first use. */
export function sharedStage(): Stage {
  shared ??= new Stage();
  return shared;
}
