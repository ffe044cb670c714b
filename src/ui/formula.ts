import { formatNumber } from '../core/format';
import type { Scope } from '../render/scope';
import { CONTENT_WIDTH_CHANGED } from './scroll-focus';
import { renderTex, whenTypeset } from './tex';

/** Every live formula's placement, run together (see placeAll). */
interface Placeable {
  readonly element: HTMLElement;
  /** Write the slots' widest text; then read; write; read; write (each phase over every formula at once). */
  placeSteps(): PlaceSteps | null;
  /** Whether its last placement changed its content's width (then read and cleared). */
  takeWidthChanged(): boolean;
  /** How many numbers it places (a measure of what placing it costs). */
  readonly cellCount: number;
  /** Whether its element's border box (CSS px) is, within a pixel, the size its last placement left it. */
  placedAt(width: number, height: number): boolean;
}
type PlaceSteps = { read1(): void; write2(): void; read2(): void; write3(): void };

const live = new Set<Placeable>();
const pending = new Set<Placeable>();
const byElement = new WeakMap<Element, Placeable>();
let listeningForFonts = false;
let resizes: ResizeObserver | null = null;

/**
 * Place the given formulas' numbers: every formula's writes, then every formula's reads, twice: two forced
 * layouts however many formulas there are. One at a time, each formula laid the page out twice, and a font
 * arriving placed every formula of the lecture page (a forced layout of the whole page each): a second and
 * more of one task while the page was scrolled.
 */
function placeAll(formulas: Iterable<Placeable>): void {
  const steps: PlaceSteps[] = [];
  for (const f of formulas) {
    const s = f.placeSteps();
    if (s) steps.push(s);
  }
  for (const s of steps) s.read1();
  for (const s of steps) s.write2();
  for (const s of steps) s.read2();
  for (const s of steps) s.write3();
}

let placeTask: ReturnType<typeof setTimeout> | 0 = 0;
/**
 * Place `f` in a task of its own (with any others due then). Not in the frame that found it due (a
 * ResizeObserver's first report, a font arriving, a number with more digits): placing is two forced layouts
 * of the formulas and hundreds of style writes, and added to a frame of the lecture page's scroll, which
 * already lays out, pre-paints and paints a widget just mounted, it made that frame the longest task. Until
 * then a formula never placed shows its numbers in its slots; one placed before keeps its last places.
 */
function placeSoon(f: Placeable): void {
  pending.add(f);
  schedulePlacing();
}

function schedulePlacing(): void {
  placeTask ||= setTimeout(() => {
    placeTask = 0;
    flush();
  });
}

/**
 * How many numbers one task places at most (at least one formula): a font arriving makes every formula of
 * the lecture page due (500 numbers), and placed at once they were one task of several hundred ms.
 */
const CELLS_PER_TASK = 48;

/**
 * Place the formulas due, the first CELLS_PER_TASK numbers' worth now and the rest in tasks after. A formula
 * whose placement changed its width (its first, a number with more digits, numbers placed again after it
 * was scaled to fit) may have grown or shrunk inside a box of unchanged size, so it says so to the scrollers
 * around it (src/ui/scroll-focus.ts), which look again whether they scroll; one re-placed as it was (a font
 * arriving, a resize) says nothing.
 */
function flush(): void {
  const list: Placeable[] = [];
  let cells = 0;
  for (const f of pending) {
    if (list.length > 0 && cells + f.cellCount > CELLS_PER_TASK) break;
    list.push(f);
    pending.delete(f);
    cells += f.cellCount;
  }
  if (pending.size > 0) schedulePlacing();
  placeAll(list);
  for (const f of list) if (f.takeWidthChanged()) f.element.dispatchEvent(new Event(CONTENT_WIDTH_CHANGED, { bubbles: true }));
}

/**
 * A live formula, placed once it is laid out, again when the document's web fonts finish loading (a new
 * formula's glyphs may start a load of a KaTeX face) and when its size changes; returns the unsubscribe. One
 * `loadingdone` listener and one ResizeObserver for all formulas, not `document.fonts.ready` per formula:
 * reading `ready` lays the whole page out (Chromium updates style and layout to find new loads), which was a
 * forced layout per formula on every mount.
 */
function track(f: Placeable): () => void {
  if (!listeningForFonts && typeof document.fonts?.addEventListener === 'function') {
    listeningForFonts = true;
    document.fonts.addEventListener('loadingdone', () => {
      for (const x of live) placeSoon(x);
    });
  }
  resizes ??= new ResizeObserver((entries) => {
    for (const e of entries) {
      const x = byElement.get(e.target);
      const box = e.borderBoxSize?.[0];
      // Its own placement resizes it (each slot as wide as its widest number): not a reason to place it again.
      if (x && live.has(x) && !(box && x.placedAt(box.inlineSize, box.blockSize))) placeSoon(x);
    }
  });
  live.add(f);
  byElement.set(f.element, f);
  // Its first size (reported once it is laid out) places it, in a task after that frame (placeSoon); a
  // formula not shown yet (size 0) is placed when it appears.
  resizes.observe(f.element);
  return () => {
    live.delete(f);
    pending.delete(f);
    resizes?.unobserve(f.element);
  };
}

/**
 * A KaTeX formula typeset once, whose number cells (marked with `texCell(name)`) are then updated in place:
 * dragging a handle rewrites a few text nodes, not the whole formula.
 *
 * The cell names are declared (`cells`), so `set` is checked by the compiler, and the constructor checks
 * that the typeset TeX has exactly those cells (a typo in either place fails at once, not silently).
 *
 * The live numbers are not part of KaTeX's inline layout: once the formula is laid out (and again when
 * its fonts arrive or its size changes), each cell's place in the formula is filled with an invisible
 * placeholder as wide as its widest expected number (its first text with every digit a 0, one digit more
 * and a sign), and the number itself is an absolutely positioned, fully contained box over it, on the same
 * baseline. Changing a number then re-lays out and repaints only that small box — changing text inside
 * KaTeX's nested inline boxes re-laid out the whole document (measured: ~3.5 ms per move of a Hermite
 * drag) — and a matrix's columns no longer jitter as signs and digits change.
 */
export class Formula<Cell extends string = string> {
  readonly element: HTMLElement;
  /** The placeholders in the typeset formula, by cell name. */
  private readonly slots = new Map<string, HTMLElement>();
  /** The visible numbers, by cell name (absolutely positioned over their slots). */
  private readonly cells = new Map<string, HTMLElement>();
  private readonly last = new Map<string, string>();
  /** How many characters each slot was last sized for (its widest expected number). */
  private readonly sizedFor = new Map<string, number>();
  /** Its content's width at the last placement, and whether that placement changed it. */
  private placedWidth = 0;
  private widthChanged = false;
  /** Its border box (offsetWidth × offsetHeight) when last placed; -1 before the first placement. */
  private placedBox = { width: -1, height: -1 };
  private readonly widest: string | null;
  private readonly declared: readonly string[];

  constructor(
    scope: Scope,
    host: HTMLElement,
    tex: string,
    cells: readonly Cell[],
    options: { label?: string; display?: boolean; /** Widest number a cell shows, for its fixed width. */ widest?: string } = {},
  ) {
    this.element = scope.element(host, 'div', 'ib-formula');
    if (options.label) {
      this.element.setAttribute('role', 'math');
      this.element.setAttribute('aria-label', options.label);
    }
    renderTex(this.element, tex, options.display ?? true);
    host.appendChild(this.element);
    this.declared = cells;
    this.widest = options.widest ?? null;
    // A formula the build did not typeset is bound once KaTeX has typeset it (its numbers wait meanwhile).
    whenTypeset(this.element, () => this.bind(scope));
  }

  /** Find the typeset cells, check them against the declared ones, and lay the numbers over them. */
  private bind(scope: Scope): void {
    for (const el of this.element.querySelectorAll<HTMLElement>('[data-cell]')) this.slots.set(el.dataset.cell ?? '', el);
    const declared = new Set<string>(this.declared);
    const missing = this.declared.filter((c) => !this.slots.has(c));
    const extra = [...this.slots.keys()].filter((c) => !declared.has(c));
    if (missing.length || extra.length) {
      throw new RangeError(`Formula cells do not match the TeX: ${missing.length ? `declared but not typeset: ${missing.join(', ')}` : ''}${missing.length && extra.length ? '; ' : ''}${extra.length ? `typeset but not declared: ${extra.join(', ')}` : ''}`);
    }
    const layer = document.createElement('div');
    layer.className = 'ib-formula-cells';
    layer.setAttribute('aria-hidden', 'true');
    for (const [name, slot] of this.slots) {
      slot.classList.add('ib-cell-slot');
      const cell = document.createElement('span');
      cell.className = 'ib-cell';
      cell.dataset.cell = name;
      // A number set before the formula was typeset (only when KaTeX had to be loaded for it) shows at once.
      const early = this.last.get(name);
      if (early !== undefined) slot.textContent = early;
      cell.textContent = slot.textContent;
      cell.hidden = true; // until placed; the slot shows the first number meanwhile
      delete slot.dataset.cell;
      this.cells.set(name, cell);
      layer.appendChild(cell);
    }
    this.element.appendChild(layer);
    // Place the numbers once laid out, again when web fonts change the glyphs and when the formula resizes.
    scope.onDispose(track(this));
  }

  /** Names of the live cells found in the typeset formula. */
  get cellNames(): string[] {
    return this.cells.size ? [...this.cells.keys()] : [...this.declared];
  }

  /**
   * Size every slot for its widest number and put each number's box over its slot, on its baseline:
   * all writes, then all reads, twice (placeAll runs each step over every formula due). Reading a box
   * between the writes for each cell laid the whole page out twice per cell — most of transforms' time to
   * its first frame.
   */
  placeSteps(): PlaceSteps | null {
    if (!this.element.isConnected) return null;
    const probes = new Map<string, HTMLElement>();
    const probeIn = (name: string, parent: HTMLElement) => {
      let probe = probes.get(name);
      if (!probe) {
        probe = document.createElement('span');
        probe.className = 'ib-cell-probe';
        probes.set(name, probe);
      }
      parent.appendChild(probe);
    };
    // 1. Write: the slots' widest text (it changes the formula's layout), a baseline probe in each.
    for (const [name, slot] of this.slots) {
      const widest = this.widest ?? widestLike(this.cells.get(name)!.textContent ?? '');
      slot.textContent = widest;
      this.sizedFor.set(name, widest.length);
      slot.classList.add('ib-cell-slot-placed');
      probeIn(name, slot);
    }
    let origin: DOMRect;
    const boxes = new Map<string, { left: number; top: number; width: number; height: number; baseline: number; fontSize: string }>();
    const offsets = new Map<string, number>();
    return {
      // 2. Read: every slot's box and baseline.
      read1: () => {
        origin = this.element.getBoundingClientRect();
        const scrollLeft = this.element.scrollLeft;
        for (const [name, slot] of this.slots) {
          const box = slot.getBoundingClientRect();
          // The number's size is its slot's, that of KaTeX's digits there (read here, with the layout, rather
          // than at construction, where it recomputed the page's style once per formula on every mount).
          const fontSize = getComputedStyle(slot).fontSize;
          boxes.set(name, { left: box.left - origin.left + scrollLeft, top: box.top, width: box.width, height: box.height, baseline: probes.get(name)!.getBoundingClientRect().top - origin.top, fontSize });
        }
      },
      // 3. Write: each number's box over its slot, a probe in each number.
      write2: () => {
        for (const [name, cell] of this.cells) {
          const box = boxes.get(name)!;
          const style = cell.style;
          style.left = `${box.left.toFixed(2)}px`;
          style.width = `${box.width.toFixed(2)}px`;
          style.top = `${(box.top - origin.top).toFixed(2)}px`;
          style.height = style.lineHeight = `${box.height.toFixed(2)}px`;
          style.fontSize = box.fontSize;
          cell.hidden = box.width <= 0;
          if (cell.hidden) probes.get(name)!.remove();
          else probeIn(name, cell);
        }
      },
      // 4. Read: each number's baseline.
      read2: () => {
        for (const [name, cell] of this.cells) if (!cell.hidden) offsets.set(name, boxes.get(name)!.baseline - (probes.get(name)!.getBoundingClientRect().top - origin.top));
        const width = this.element.scrollWidth;
        if (width !== this.placedWidth) this.widthChanged = true;
        this.placedWidth = width;
        this.placedBox.width = this.element.offsetWidth;
        this.placedBox.height = this.element.offsetHeight;
      },
      // 5. Write: move it onto its slot's (fonts differ in ascent and descent).
      write3: () => {
        for (const probe of probes.values()) probe.remove();
        for (const [name, off] of offsets) {
          const box = boxes.get(name)!;
          this.cells.get(name)!.style.top = `${(box.top - origin.top + off).toFixed(2)}px`;
        }
      },
    };
  }

  get cellCount(): number {
    return this.cells.size;
  }

  placedAt(width: number, height: number): boolean {
    return Math.abs(width - this.placedBox.width) < 1 && Math.abs(height - this.placedBox.height) < 1;
  }

  takeWidthChanged(): boolean {
    const changed = this.widthChanged;
    this.widthChanged = false;
    return changed;
  }

  set(name: Cell, value: number, digits = 2): void {
    this.setText(name, formatNumber(value, digits));
  }

  /** A vector's components into `cells` (one each), or '—' in each where there is none. */
  setVector(cells: readonly Cell[], v: ArrayLike<number> | null, digits = 2): void {
    for (let j = 0; j < cells.length; j++) {
      if (v) this.set(cells[j], v[j], digits);
      else this.setText(cells[j], '—');
    }
  }

  /** A cell that shows text rather than a number (e.g. "undefined"). */
  setText(name: Cell, text: string): void {
    const el = this.cells.get(name);
    if (!el && (this.cells.size || !this.declared.includes(name))) throw new RangeError(`Formula has no cell named "${name}"`);
    if (this.last.get(name) === text) return;
    this.last.set(name, text);
    if (!el) return; // not typeset yet: bind shows it
    el.textContent = text;
    // Before the first placement the slot itself shows the number.
    const slot = this.slots.get(name)!;
    if (!slot.classList.contains('ib-cell-slot-placed')) slot.textContent = text;
    // Placed before its first number (a paced mount lets a frame in between), a slot was sized for the
    // typeset placeholder: one with more digits than it is placed again, once (not on every drag).
    // (widestLike adds at most two characters: most texts are ruled out by their length, without a string.)
    else if (this.widest === null) {
      const sized = this.sizedFor.get(name) ?? 0;
      if (text.length + 2 > sized && widestLike(text).length > sized) placeSoon(this);
    }
  }

  /** The text a cell shows now. */
  get(name: Cell): string {
    return this.cells.get(name)?.textContent ?? this.last.get(name) ?? '';
  }
}

/** The widest text a cell showing `text` will need: each digit a 0, one digit more, and a minus sign. */
function widestLike(text: string): string {
  const body = text.replace(/^[\u2212\u2007+\-\s]+/, '').replace(/\d/g, '0');
  return `\u2212${/\d/.test(body) ? '0' : ''}${body}`;
}

/** A Formula of `\begin{aligned} … \end{aligned}` around `lines` (joined by spaces): the rows of a widget's derivation. */
export function alignedFormula<Cell extends string>(
  scope: Scope,
  host: HTMLElement,
  cells: readonly Cell[],
  options: ConstructorParameters<typeof Formula<Cell>>[4],
  lines: readonly string[],
): Formula<Cell> {
  return new Formula(scope, host, ['\\begin{aligned}', ...lines, '\\end{aligned}'].join(' '), cells, options);
}
