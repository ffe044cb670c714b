import { sayChanges } from './announce';
import { Vector3 } from 'three';
import type { View } from '../render/view';
import type { Constraint } from './constraints';
import { appendRichText } from './controls';
import type { Handle, HandleLayer } from './handles';
import { defineStrings, fill, pick, type Lang } from './i18n';
import { Label } from './labels';

export interface PointListOptions {
  /** Handle names are `${name}${i}` (data-handle="P0", "P1", …). */
  readonly name: string;
  /** Accessible name of point i of n, in lecture notation ("P0"). */
  readonly label: (i: number, n: number) => string;
  readonly color: (i: number) => string;
  readonly minCount: number;
  readonly maxCount: number;
  /** The list from the widget's state, and how to replace it. */
  get(): readonly (readonly number[])[];
  set(points: number[][]): void;
  /**
   * Where a new point goes: 'end' appends (a control polygon grows at its end); 'nearest' inserts it into
   * the polygon segment nearest to it (points a curve passes through). Default 'end'.
   */
  readonly insert?: 'end' | 'nearest';
  /** A closed polygon: 'nearest' also considers the segment from the last point back to the first. */
  readonly closed?: () => boolean;
  readonly constrain?: Constraint;
  readonly hollow?: boolean;
  /** Drag start (the index) and end (null): a widget highlights what the point influences. */
  readonly onDrag?: (index: number | null) => void;
  /** A point's handle got the keyboard focus (Tab, click, a new point): a widget shows what belongs to it. */
  readonly onFocus?: (index: number) => void;
  /** A TeX label beside each point, e.g. `(i) => \`P_{${i}}\``, kept at its point by `sync` (omit for none). */
  readonly tex?: (i: number) => string;
  /** Colour of those labels (default: the point's colour). */
  readonly labelColor?: string;
  /** Where the "Add point" button goes (omit for none; double-click and the keyboard still work). */
  readonly buttonHost?: HTMLElement;
  readonly lang: Lang;
}

const STRINGS = defineStrings({
  en: { add: '+ Add point', addLabel: 'Add a control point after the focused one', atMost: 'At most {n} points.', atLeast: 'At least {n} points are needed.' },
  pl: { add: '+ Dodaj punkt', addLabel: 'Dodaj punkt kontrolny po zaznaczonym', atMost: 'Najwyżej {n} punktów.', atLeast: 'Potrzeba co najmniej {n} punktów.' },
});

/**
 * A variable-length list of draggable points bound to a `points` field of the widget's state: one handle
 * per point (named and labelled by index, renumbered when the list changes), "Add point" (a button, and a
 * double-click on empty space of the view), and Delete/Backspace on the focused point — all by keyboard
 * too. The counts stay within [minCount, maxCount]; a refused add or delete says why in a status line.
 */
export class PointList {
  private readonly handles: Handle[] = [];
  private readonly labels: Label[] = [];
  private readonly status: HTMLElement | null;
  private readonly button: HTMLButtonElement | null;
  private readonly s: (typeof STRINGS)['en'];
  private lastFocused = -1;
  private readonly dim: number;

  constructor(
    private readonly view: View,
    private readonly layer: HandleLayer,
    private readonly options: PointListOptions,
  ) {
    this.s = pick(options.lang, STRINGS);
    this.dim = options.get()[0]?.length ?? 2;
    if (options.buttonHost) {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'ib-button';
      appendRichText(b, this.s.add);
      b.title = this.s.addLabel; // named by its text (WCAG 2.5.3), described by the sentence
      b.addEventListener('click', () => this.add());
      const status = document.createElement('span');
      status.className = 'ib-warning ib-points-status';
      // Said through the widget's one live region when it changes (not a live region of its own).
      view.scope.onDispose(sayChanges(status, 'points'));
      options.buttonHost.append(b, status);
      view.scope.node(b);
      view.scope.node(status);
      this.button = b;
      this.status = status;
    } else {
      this.button = null;
      this.status = null;
    }
    view.onEmptyDoubleClick((x, y) => {
      const at = view.localToWorld(TMP, x, y, view.kind === '3d' ? view.orbit?.target : undefined);
      if (at) this.add(this.dim > 2 ? [at.x, at.y, at.z] : [at.x, at.y]);
    });
    view.scope.onDispose(() => view.onEmptyDoubleClick(null));
    this.sync();
  }

  /** Handle i (undefined past the end). */
  handle(i: number): Handle | undefined {
    return this.handles[i];
  }

  get count(): number {
    return this.handles.length;
  }

  /** The index of the focused point, or null. */
  focused(): number | null {
    const i = this.handles.findIndex((h) => h.proxy === document.activeElement);
    return i >= 0 ? i : null;
  }

  /** Match the handles (and labels) to the state's list (call from the store subscriber when it changed). */
  sync(): void {
    const list = this.options.get();
    const n = list.length;
    while (this.handles.length < n) this.handles.push(this.makeHandle(this.handles.length));
    while (this.handles.length > n) this.layer.remove(this.handles.pop()!);
    for (let i = 0; i < n; i++) this.handles[i].setLabel(this.options.label(i, n));
    const tex = this.options.tex;
    if (tex) {
      while (this.labels.length < n) {
        const i = this.labels.length;
        this.labels.push(new Label(this.view, tex(i), { color: this.options.labelColor ?? this.options.color(i), offset: [12, -14] }));
      }
      while (this.labels.length > n) this.labels.pop()!.dispose();
      for (let i = 0; i < n; i++) this.labels[i].setPosition(list[i]);
    }
    if (this.button) this.button.disabled = n >= this.options.maxCount;
  }

  private makeHandle(i: number): Handle {
    const o = this.options;
    const handle = this.layer.add({
      name: `${o.name}${i}`,
      label: o.label(i, o.get().length),
      color: o.color(i),
      hollow: o.hollow,
      constrain: o.constrain,
      get: () => o.get()[i] ?? ZERO,
      set: (p) => {
        const next = o.get().map((q) => [...q]);
        if (i >= next.length) return;
        next[i] = p;
        o.set(next);
        this.lastFocused = i;
      },
      onDelete: () => this.remove(i),
      onDragChange: (dragging) => {
        this.lastFocused = i;
        o.onDrag?.(dragging ? i : null);
      },
    });
    // The button takes the focus when clicked: remember which point had it.
    handle.proxy.addEventListener('focus', () => {
      this.lastFocused = i;
      o.onFocus?.(i);
    });
    return handle;
  }

  private say(text: string): void {
    if (this.status) this.status.textContent = text;
  }

  /**
   * Add a point: at `at` (world), or — from the button — after the focused (or last touched) point,
   * halfway to the next one or, at the end, one step further along the polygon.
   */
  add(at?: readonly number[]): void {
    const o = this.options;
    const list = o.get().map((q) => [...q]);
    if (list.length >= o.maxCount) {
      this.say(fill(this.s.atMost, { n: o.maxCount }));
      return;
    }
    this.say('');
    let index: number;
    let point: number[];
    if (at) {
      point = [...at];
      index = o.insert === 'nearest' ? nearestSegmentInsert(list, point, o.closed?.() ?? false) : list.length;
    } else {
      const k = this.focused() ?? (this.lastFocused >= 0 && this.lastFocused < list.length ? this.lastFocused : list.length - 1);
      const a = list[k];
      const b = list[k + 1];
      if (b) point = a.map((x, j) => (x + b[j]) / 2);
      else if (k > 0) point = a.map((x, j) => x + (x - list[k - 1][j]) * 0.5);
      else point = a.map((x, j) => x + (j === 0 ? 1 : 0));
      index = k + 1;
    }
    if (o.constrain) point = o.constrain(point);
    if (this.view.kind === '2d') this.view.clampToVisible(point, 12);
    list.splice(index, 0, point);
    o.set(list);
    this.sync();
    this.lastFocused = index;
    this.handles[index]?.proxy.focus({ preventScroll: true });
  }

  /** Remove point i (refused below minCount); focus moves to its neighbour. */
  remove(i: number): void {
    const o = this.options;
    const list = o.get().map((q) => [...q]);
    if (list.length <= o.minCount) {
      this.say(fill(this.s.atLeast, { n: o.minCount }));
      return;
    }
    this.say('');
    list.splice(i, 1);
    o.set(list);
    this.sync();
    const next = Math.min(i, list.length - 1);
    this.lastFocused = next;
    this.handles[next]?.proxy.focus({ preventScroll: true });
  }
}

const ZERO: readonly number[] = [0, 0, 0];
const TMP = new Vector3();

/** The index at which p joins the polygon: after the start of the segment nearest to it (ends count too). */
export function nearestSegmentInsert(list: readonly (readonly number[])[], p: readonly number[], closed: boolean): number {
  if (list.length < 2) return list.length;
  let best = list.length;
  let bestD = Infinity;
  const segs = closed ? list.length : list.length - 1;
  for (let i = 0; i < segs; i++) {
    const a = list[i];
    const b = list[(i + 1) % list.length];
    let ab2 = 0, ap = 0;
    for (let j = 0; j < p.length; j++) {
      ab2 += (b[j] - a[j]) ** 2;
      ap += (p[j] - a[j]) * (b[j] - a[j]);
    }
    const s = ab2 > 0 ? Math.min(Math.max(ap / ab2, 0), 1) : 0;
    let d = 0;
    for (let j = 0; j < p.length; j++) d += (a[j] + s * (b[j] - a[j]) - p[j]) ** 2;
    // Beyond an end of an open polygon the point extends it rather than joining the end segment.
    const idx = !closed && i === 0 && s === 0 ? 0 : !closed && i === segs - 1 && s === 1 ? list.length : i + 1;
    if (d < bestD - 1e-12) {
      bestD = d;
      best = idx;
    }
  }
  return best;
}
