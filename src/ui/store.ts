/**
 * The state of one widget: an immutable object replaced on every change, with synchronous subscribers.
 * Every view of a widget subscribes to the same store, which is what links them (drag here, update there).
 */
export class Store<S extends object> {
  private current: S;
  private readonly subscribers = new Set<(state: S, previous: S) => void>();

  constructor(initial: S) {
    this.current = initial;
  }

  get state(): S {
    return this.current;
  }

  /** Merge a patch; subscribers run only if some value actually changed. */
  set(patch: Partial<S>): void {
    const prev = this.current;
    let changed = false;
    for (const key of Object.keys(patch) as Array<keyof S>) {
      if (!sameValue(prev[key], patch[key] as S[keyof S])) {
        changed = true;
        break;
      }
    }
    if (!changed) return;
    this.current = { ...prev, ...patch };
    for (const fn of this.subscribers) fn(this.current, prev);
  }

  subscribe(fn: (state: S, previous: S) => void): () => void {
    this.subscribers.add(fn);
    return () => this.subscribers.delete(fn);
  }

  clear(): void {
    this.subscribers.clear();
  }
}

function sameValue(a: unknown, b: unknown): boolean {
  if (a === b) return true;
  if (Array.isArray(a) && Array.isArray(b)) {
    return a.length === b.length && a.every((x, i) => sameValue(x, b[i]));
  }
  return false;
}
