import type { BufferGeometry, Material, Object3D, Texture } from 'three';

/** Anything that releases what it holds. */
export interface Disposable {
  dispose(): void;
}

/** userData key of an object whose geometry and material its owning part frees (see Scope.object). */
export const DISPOSED_BY_OWNER = 'ibDisposedByOwner';

/**
 * The owner of everything one widget (or one view) creates: three.js geometries, materials and textures,
 * DOM nodes, event listeners and child parts. Whatever is created is registered here at creation, so
 * disposing the scope cannot forget one (a hand-written dispose list can). Disposal runs last-in first-out,
 * like a stack of `finally` blocks: parts go before the view they draw in, the view before its DOM host.
 * Disposing twice is harmless; registering into a disposed scope disposes the newcomer at once.
 */
export class Scope implements Disposable {
  private readonly cleanups: Array<() => void> = [];
  private disposed = false;

  /** Register a part with a `dispose()`; returns it. */
  add<T extends Disposable>(part: T): T {
    this.onDispose(() => part.dispose());
    return part;
  }

  /** Run `fn` at disposal. */
  onDispose(fn: () => void): void {
    if (this.disposed) {
      fn();
      return;
    }
    this.cleanups.push(fn);
  }

  /** Remove a DOM node at disposal; returns it. */
  node<T extends ChildNode>(node: T): T {
    this.onDispose(() => node.remove());
    return node;
  }

  /** Create an element (optionally with a class), append it to `parent`, and remove it at disposal. */
  element<K extends keyof HTMLElementTagNameMap>(parent: Node, tag: K, className?: string): HTMLElementTagNameMap[K] {
    const el = parent.ownerDocument!.createElement(tag) as HTMLElementTagNameMap[K];
    if (className) el.className = className;
    parent.appendChild(el);
    return this.node(el);
  }

  /** addEventListener now, removeEventListener at disposal. */
  listen<K extends keyof WindowEventMap>(target: Window, type: K, fn: (e: WindowEventMap[K]) => void, options?: AddEventListenerOptions): void;
  listen<K extends keyof DocumentEventMap>(target: Document, type: K, fn: (e: DocumentEventMap[K]) => void, options?: AddEventListenerOptions): void;
  listen<K extends keyof HTMLElementEventMap>(target: HTMLElement, type: K, fn: (e: HTMLElementEventMap[K]) => void, options?: AddEventListenerOptions): void;
  listen(target: EventTarget, type: string, fn: (e: Event) => void, options?: AddEventListenerOptions): void;
  listen(target: EventTarget, type: string, fn: (e: Event) => void, options?: AddEventListenerOptions): void {
    target.addEventListener(type, fn, options);
    this.onDispose(() => target.removeEventListener(type, fn, options));
  }

  /** A geometry, material or texture freed on the GPU at disposal; returns it. */
  gpu<T extends BufferGeometry | Material | Texture>(resource: T): T {
    this.onDispose(() => resource.dispose());
    return resource;
  }

  /**
   * A three.js object: removed from its parent at disposal, and the geometries and materials of it and
   * its descendants freed (each once, even when shared inside the subtree), except those of descendants
   * marked `userData[DISPOSED_BY_OWNER]`, whose part frees them.
   */
  object<T extends Object3D>(object: T): T {
    this.onDispose(() => {
      object.removeFromParent();
      const seen = new Set<{ dispose(): void }>();
      object.traverse((o) => {
        // A part's own object inside the subtree (a ThickLine's line) is freed by that part's dispose.
        if (o.userData[DISPOSED_BY_OWNER]) return;
        const m = o as Object3D & { geometry?: BufferGeometry; material?: Material | Material[] };
        if (m.geometry) seen.add(m.geometry);
        if (Array.isArray(m.material)) for (const x of m.material) seen.add(x);
        else if (m.material) seen.add(m.material);
      });
      for (const r of seen) r.dispose();
    });
    return object;
  }

  /** A child scope, disposed with this one (or earlier, on its own). */
  child(): Scope {
    const c = new Scope();
    this.add(c);
    return c;
  }

  get isDisposed(): boolean {
    return this.disposed;
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    // Every cleanup runs even if one throws; the first error is rethrown afterwards.
    let first: unknown = null;
    for (let fn = this.cleanups.pop(); fn; fn = this.cleanups.pop()) {
      try {
        fn();
      } catch (err) {
        first ??= err;
      }
    }
    if (first !== null) throw first;
  }
}
