import { formatNumber, formatTick, niceRange, niceStep } from '../core/format';
import { snapAngleInto, snapToStep } from '../core/key-handles';
import type { Scope } from '../render/scope';
import { announceFrom } from './announce';
import { handleRole, keyStepOf, type KeyStep } from './handles';
import { defineStrings, fill, pick, type Lang } from './i18n';
import { editAs, endEdit } from './history';
import { gestureEnded, gestureStarted } from './interaction';
import { addHelpRows, type Shortcut } from './shortcuts';
import { renderTex } from './tex';
import './graph-editor.css';

/**
 * A graph editor (shared: any widget that animates by key frames): one lane per channel, each with its
 * value over the frames as a curve, the keys as draggable points (frame and value) and, where the widget
 * gives them, tangent handles. Keys and handles are focusable SVG elements (`data-handle`, role button):
 * Tab reaches them, ← → move a key by a frame (Shift 10), ↑ ↓ by the channel's value step (Shift coarse,
 * Alt fine), Delete removes a key. The widget owns the keys: the editor reports moves in (frame, value) and
 * shows what `setChannel` gives it. While a drag is on, each lane's value range stays put (the point stays
 * under the pointer); it is fitted again afterwards.
 * Selection: a click selects a key, Shift+click adds or removes one, a drag on empty space draws a box across
 * the lanes; a drag of a selected key moves the whole selection (`onSelectionMove`), and the widget's
 * commands (`onCommand`: handle type, interpolation, easing, delete, copy, paste) get the selection.
 * Snapping while dragging: keys and handles on whole frames (Alt: a handle moves freely), Ctrl/⌘: a key's
 * value on the channel's step, a handle's angle on 15°.
 * View: the frames shown are shared by the lanes, each lane has its own value range; Ctrl/⌘ + wheel (or a
 * trackpad pinch) zooms time, Ctrl/⌘ + Shift + wheel a lane's values, Shift + wheel pans time, Alt + wheel a
 * lane's values, two fingers pinch and pan; Home frames all, Shift+Home the selection. Ticks stay nice
 * (core's niceStep), ranges follow core's niceRange.
 * Pointer targets: the nearest key or handle within reach wins (a key on a tie), 28 px across for a mouse, a
 * 44 × 44 px square for a coarse pointer (touch), while the marks stay the size they are.
 * SVG, like Plot: crisp on a projector, no GL context; sizes from a ResizeObserver, never read per move.
 */
const SVG = 'http://www.w3.org/2000/svg';
const MARGIN = { left: 44, right: 12, top: 8, bottom: 8 };
const AXIS = 20;
const HIT = 14;
/** Half the side of a coarse pointer's target square (44 × 44 CSS px). */
const HIT_COARSE = 22;
/** A press that moves less than this (px) is a click. */
const CLICK_SLOP = 4;

const STRINGS = defineStrings({
  en: {
    key: '{channel} key at frame {frame}, {value}',
    handleIn: '{channel} in tangent of the key at frame {frame}',
    handleOut: '{channel} out tangent of the key at frame {frame}',
    keyHelp: 'Arrow keys: ← → one frame (Shift 10), ↑ ↓ the value (Shift further, Alt finer), the whole selection when the key is in it; Delete removes the key or the selection; Enter selects, Shift+Enter adds to the selection, Escape clears it; V handle type, T interpolation, E easing (Shift: back); Ctrl+C, Ctrl+V copy and paste at the current frame; Home frames all, Shift+Home the selection; + and − zoom time, [ and ] pan it (Alt: the values).',
    handleHelp: 'Arrow keys turn and stretch the tangent.',
    frame: 'frame',
    selected: 'selected',
    movedSelection: 'The {count} selected keys moved; {key}',
  },
  pl: {
    key: '{channel}: klucz w klatce {frame}, {value}',
    handleIn: '{channel}: styczna wejściowa klucza w klatce {frame}',
    handleOut: '{channel}: styczna wyjściowa klucza w klatce {frame}',
    keyHelp: 'Strzałki: ← → o klatkę (Shift o 10), ↑ ↓ wartość (Shift dalej, Alt dokładniej), całe zaznaczenie, gdy klucz do niego należy; Delete usuwa klucz lub zaznaczenie; Enter zaznacza, Shift+Enter dodaje do zaznaczenia, Escape je czyści; V typ uchwytów, T interpolacja, E wygładzanie (Shift: wstecz); Ctrl+C, Ctrl+V kopiuje i wkleja w bieżącej klatce; Home pokazuje wszystko, Shift+Home zaznaczenie; + i − powiększają czas, [ i ] go przesuwają (Alt: wartości).',
    handleHelp: 'Strzałki obracają i wydłużają styczną.',
    frame: 'klatka',
    selected: 'zaznaczony',
    movedSelection: 'Przesunięto zaznaczone klucze ({count}); {key}',
  },
});

/** The editor's keys and modifiers in the `?` help (added when an editor is first built: src/ui/shortcuts.ts addHelpRows). */
const HELP_ROWS: readonly Shortcut[] = [
  { keys: [], display: 'Graph editor: click / Shift+click / drag', action: null, description: { en: 'Select a key / add or remove one / draw a box across the lanes; a drag of a selected key moves the selection; Enter, Shift+Enter and Escape on a focused key select, add, clear', pl: 'Zaznacz klucz / dodaj lub usuń jeden / narysuj ramkę przez pasy; przeciągnięcie zaznaczonego klucza przesuwa zaznaczenie; Enter, Shift+Enter i Escape na kluczu zaznaczają, dodają, czyszczą' } },
  { keys: [], display: 'Graph editor: Alt / Ctrl/⌘ while dragging', action: null, description: { en: 'Keys and handles snap to whole frames; Alt moves a handle freely; Ctrl/⌘ puts a key’s value on the channel’s step and a handle’s angle on 15°', pl: 'Klucze i uchwyty przyciągają się do pełnych klatek; Alt przesuwa uchwyt swobodnie; Ctrl/⌘ ustawia wartość klucza na kroku kanału, a kąt uchwytu co 15°' } },
  { keys: [], display: 'Graph editor: V / T / E (Shift: back)', action: null, description: { en: 'On a focused key: next handle type (Free, Aligned, Vector, Auto, Auto Clamped), next interpolation, next easing preset — for the selection when the key is in it', pl: 'Na kluczu: następny typ uchwytów (swobodne, wyrównane, wektorowe, automatyczne, automatyczne ograniczone), następna interpolacja, następne wygładzanie — dla zaznaczenia, gdy klucz do niego należy' } },
  { keys: [], display: 'Graph editor: Ctrl/⌘ + C / V / A, Delete', action: null, description: { en: 'Copy the selected keys / paste them at the current frame / select all; Delete removes the selection', pl: 'Kopiuj zaznaczone klucze / wklej je w bieżącej klatce / zaznacz wszystko; Delete usuwa zaznaczenie' } },
  { keys: [], display: 'Graph editor: Home / Shift+Home, + / −, [ / ]', action: null, description: { en: 'Frame all / frame the selection; zoom time in and out around the focused key, pan it back and forth (Alt: its lane’s values)', pl: 'Pokaż wszystko / pokaż zaznaczenie; powiększ lub pomniejsz czas wokół klucza, przesuń go wstecz i naprzód (Alt: wartości jego pasa)' } },
  { keys: [], display: 'Graph editor: Ctrl/⌘ + wheel, pinch', action: null, description: { en: 'Zoom time (Ctrl/⌘ + Shift: the lane’s values); Shift + wheel pans time, Alt + wheel the lane’s values; two fingers pinch and pan; drag the frame numbers to scrub', pl: 'Powiększ czas (Ctrl/⌘ + Shift: wartości pasa); Shift + kółko przesuwa czas, Alt + kółko wartości pasa; dwa palce powiększają i przesuwają; przeciągnij numery klatek, by przewijać' } },
];

export interface GraphChannel {
  /** Stable id (in `data-handle` names: `<id>-key<k>`, `<id>-in<k>`, `<id>-out<k>`). */
  readonly id: string;
  /** TeX name of the lane, e.g. "S_x" or "\\alpha". */
  readonly tex: string;
  /** Plain name for assistive technology, e.g. "S x", "alpha". */
  readonly label: string;
  readonly color: string;
  /** Unit appended to values in labels, e.g. "°". */
  readonly unit?: string;
  readonly digits: number;
  /** Arrow-key value steps. */
  readonly steps: Readonly<Record<KeyStep, number>>;
  /** The smallest value range a lane shows (a flat channel still gets a readable axis). */
  readonly minSpan: number;
}

/** A key as the editor shows it; handles are offsets (frames, value) from the key, or absent. */
export interface GraphKey {
  readonly frame: number;
  readonly value: number;
  readonly handleIn?: readonly [number, number];
  readonly handleOut?: readonly [number, number];
}

export interface GraphEditorOptions {
  readonly lang: Lang;
  readonly label: string;
  readonly channels: readonly GraphChannel[];
  /** Frames 0 … frames − 1 on the time axis. */
  readonly frames: number;
  readonly onKeyMove: (channel: number, key: number, frame: number, value: number) => void;
  /**
   * A drag (or an arrow key) of a selection of several keys: 'start' with the keys (the widget notes the
   * tracks), then 'move' with the offset from the start in frames and in each lane's value units.
   */
  readonly onSelectionMove?: (keys: readonly KeyRef[], frames: number, values: ArrayLike<number>, phase: 'start' | 'move') => void;
  /** A command on the selection (or the focused key): dir 1 forwards, −1 back (cycling commands). */
  readonly onCommand?: (command: GraphCommand, keys: readonly KeyRef[], dir: 1 | -1) => void;
  /** The frames shown changed (zoom, pan, frame all): a widget may sample its curves there. */
  readonly onView?: (from: number, to: number) => void;
  readonly onHandleMove: (channel: number, key: number, side: 'in' | 'out', frames: number, value: number) => void;
  readonly onKeyDelete?: (channel: number, key: number) => void;
  readonly onKeyFocus?: (channel: number, key: number) => void;
  readonly onScrub?: (frame: number) => void;
  /** The time axis's name (default "frame"), e.g. "s/L, %" when the axis is arc length. */
  readonly axisName?: string;
  /** A key's accessible name, with {channel}, {frame} and {value} (default "{channel} key at frame {frame}, {value}"). */
  readonly keyText?: string;
  /** The keyboard help read with every key (default: the frame-based help). */
  readonly help?: string;
}

/** A key of a lane. */
export interface KeyRef {
  readonly channel: number;
  readonly key: number;
}

export type GraphCommand = 'handleType' | 'interpolation' | 'ease' | 'delete' | 'copy' | 'paste';

function el<K extends keyof SVGElementTagNameMap>(name: K, attrs: Record<string, string | number> = {}): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  return e;
}


/**
 * A lane's value range: core's niceRange (the plots' rule) of the data, widened first to at least minSpan
 * around its middle (a flat channel still gets a readable axis).
 */
export function laneRange(min: number, max: number, minSpan: number): [number, number] {
  if (!Number.isFinite(min) || !Number.isFinite(max)) return niceRange(-minSpan / 2, minSpan / 2);
  if (max - min < minSpan) {
    const mid = (min + max) / 2;
    min = mid - minSpan / 2;
    max = mid + minSpan / 2;
  }
  return niceRange(min, max);
}

/**
 * The nearest of `count` targets (pixel positions xs, ys) to (px, py), or −1: within `reach` px (a circle), or
 * within a square of half-side `reach` for a coarse pointer; `prefer[j]` (a key) wins a tie.
 */
export function pickNearest(xs: ArrayLike<number>, ys: ArrayLike<number>, count: number, px: number, py: number, reach: number, square: boolean, prefer?: ArrayLike<number>): number {
  let best = -1;
  let bestD = Infinity;
  for (let j = 0; j < count; j++) {
    const dx = xs[j] - px;
    const dy = ys[j] - py;
    if (square ? Math.abs(dx) > reach || Math.abs(dy) > reach : dx * dx + dy * dy > reach * reach) continue;
    const d = dx * dx + dy * dy - (prefer && prefer[j] ? 1e-6 : 0);
    if (d < bestD) {
      bestD = d;
      best = j;
    }
  }
  return best;
}

/** Pixel ↔ (frame, value) of one lane (pure, so tests can check the mapping). */
export class LaneScale {
  width = 0;
  height = 0;
  frames = 1;
  /** The frames shown: t0 … t1 (NaN: 0 … frames − 1). */
  t0 = NaN;
  t1 = NaN;
  lo = -1;
  hi = 1;

  get from(): number {
    return Number.isNaN(this.t0) ? 0 : this.t0;
  }

  get to(): number {
    return Number.isNaN(this.t1) ? Math.max(this.frames - 1, 1) : this.t1;
  }

  x(frame: number): number {
    const from = this.from;
    return MARGIN.left + ((frame - from) / (this.to - from || 1)) * Math.max(this.width - MARGIN.left - MARGIN.right, 1);
  }

  y(value: number): number {
    const v = Math.min(Math.max(value, this.lo - (this.hi - this.lo)), this.hi + (this.hi - this.lo));
    return MARGIN.top + ((this.hi - v) / (this.hi - this.lo || 1)) * Math.max(this.height - MARGIN.top - MARGIN.bottom, 1);
  }

  frameAt(px: number): number {
    const from = this.from;
    return from + ((px - MARGIN.left) / Math.max(this.width - MARGIN.left - MARGIN.right, 1)) * (this.to - from);
  }

  valueAt(py: number): number {
    return this.hi - ((py - MARGIN.top) / Math.max(this.height - MARGIN.top - MARGIN.bottom, 1)) * (this.hi - this.lo);
  }

  /** Value units per pixel (vertical). */
  get valuePerPx(): number {
    return (this.hi - this.lo) / Math.max(this.height - MARGIN.top - MARGIN.bottom, 1);
  }

  /** Frames per pixel (horizontal). */
  get framePerPx(): number {
    return (this.to - this.from) / Math.max(this.width - MARGIN.left - MARGIN.right, 1);
  }
}

interface Point {
  readonly group: SVGGElement;
  readonly dot: SVGCircleElement;
  readonly hit: SVGCircleElement;
  readonly line?: SVGLineElement;
  readonly target: Target;
  shown: string;
  /** The key's frame and value its accessible name describes (NaN: not named yet; rewritten when the key rests,
   * not per drag move). Numbers, so that looking costs no string per key and frame. */
  labelledFrame: number;
  labelledValue: number;
  /** Where it is drawn (px in the lane), for picking. */
  px: number;
  py: number;
}

interface Lane {
  readonly channel: GraphChannel;
  readonly root: HTMLElement;
  readonly svg: SVGSVGElement;
  readonly axes: SVGGElement;
  readonly curve: SVGPolylineElement;
  readonly cursor: SVGLineElement;
  readonly pointLayer: SVGGElement;
  readonly scale: LaneScale;
  keys: GraphKey[];
  polyline: Float64Array;
  count: number;
  points: Point[];
  handles: Point[];
  /** Selected keys of this lane (1 = selected), by key index. */
  selected: Uint8Array;
  /** The data's value range (keys, handles, curve). */
  dataMin: number;
  dataMax: number;
  /** The value range was zoomed or panned: it no longer follows the data. */
  manual: boolean;
  axesKey: string;
  curveKey: number;
  /** Picking scratch: the targets' pixel positions and whether each is a key. */
  pickX: Float64Array;
  pickY: Float64Array;
  pickKey: Uint8Array;
}

type Target = { readonly lane: number; readonly key: number; readonly kind: 'key' | 'in' | 'out' };

/** A press on empty space: a click (pending) or, once it moves, a box selection. */
type BoxPress = { readonly mode: 'pending' | 'box'; readonly lane: number; readonly x: number; readonly y: number; readonly additive: boolean };
type Press = { readonly mode: 'point'; readonly target: Target; readonly group: boolean } | BoxPress | { readonly mode: 'pinch'; readonly lane: number };

export class GraphEditor {
  readonly element: HTMLElement;
  private readonly lanes: Lane[] = [];
  private readonly strings: (typeof STRINGS)['en'];
  private readonly ro: ResizeObserver;
  private readonly timeAxis: SVGSVGElement;
  private readonly timeScale = new LaneScale();
  private readonly box: HTMLElement;
  private frames: number;
  private cursorFrame = 0;
  /** The frames shown (NaN: all). */
  private t0 = NaN;
  private t1 = NaN;
  private dragging: Target | null = null;
  private dragId: number | null = null;
  private press: Press | null = null;
  private originX = 0;
  private originY = 0;
  /** Offset between the pointer and the dragged point at the grab, (frames, value): no jump when grabbed off-centre. */
  private grabFrame = 0;
  private grabValue = 0;
  /** A selection drag: where it began (frame, px) and the keys. */
  private groupKeys: KeyRef[] = [];
  private groupStartFrame = 0;
  private groupStartY = 0;
  private readonly groupValues: Float64Array;
  /** Box selection: the lanes' boxes relative to the editor, read when the box starts. */
  private laneTops: Float64Array;
  private laneLefts: Float64Array;
  private editorLeft = 0;
  private editorTop = 0;
  /** Touch points on the lanes' background (two: a pinch). */
  private readonly touches = new Map<number, { x: number; y: number }>();
  private pinchStart: { dx: number; dy: number; mx: number; my: number; t0: number; t1: number; lo: number; hi: number } | null = null;
  private focused: Target | null = null;
  private helpId: string;
  private readonly coarse: boolean;
  private readonly snapScratch = new Float64Array(2);
  /** Where the pressed key was at the press ("frame,value"): its release is said only when it moved. */
  private pressedAt = '';

  constructor(
    scope: Scope,
    host: HTMLElement,
    private readonly options: GraphEditorOptions,
  ) {
    this.strings = pick(options.lang, STRINGS);
    addHelpRows(HELP_ROWS);
    this.frames = Math.max(options.frames, 2);
    this.coarse = typeof matchMedia === 'function' && matchMedia('(pointer: coarse)').matches;
    this.element = scope.element(host, 'div', 'ib-graph');
    this.element.setAttribute('role', 'group');
    this.element.setAttribute('aria-label', options.label);
    const help = document.createElement('p');
    help.className = 'ib-visually-hidden';
    this.helpId = `ib-graph-help-${GRAPH_IDS++}`;
    help.id = this.helpId;
    help.textContent = options.help ?? `${this.strings.keyHelp} ${this.strings.handleHelp}`;
    this.element.appendChild(help);
    options.channels.forEach((channel, i) => this.lanes.push(this.makeLane(channel, i)));
    this.groupValues = new Float64Array(this.lanes.length);
    this.laneTops = new Float64Array(this.lanes.length);
    this.laneLefts = new Float64Array(this.lanes.length);
    const axisRow = document.createElement('div');
    axisRow.className = 'ib-graph-lane ib-graph-axis-row';
    axisRow.appendChild(document.createElement('span'));
    this.timeAxis = el('svg', { class: 'ib-graph-time', 'aria-hidden': 'true' });
    axisRow.appendChild(this.timeAxis);
    this.element.appendChild(axisRow);
    this.enableTimeScrub();
    this.box = document.createElement('div');
    this.box.className = 'ib-graph-box';
    this.box.hidden = true;
    this.element.appendChild(this.box);
    this.element.addEventListener('keydown', (e) => this.onEditorKey(e));
    this.ro = new ResizeObserver((entries) => {
      for (const e of entries) {
        const lane = this.lanes.find((l) => l.svg === e.target);
        const box = e.contentRect;
        if (lane) {
          if (lane.scale.width === box.width && lane.scale.height === box.height) continue;
          lane.scale.width = box.width;
          lane.scale.height = box.height;
          lane.svg.setAttribute('viewBox', `0 0 ${box.width} ${box.height}`);
          this.redrawLane(lane, true);
        } else if (e.target === this.timeAxis) {
          this.timeScale.width = box.width;
          this.timeScale.height = box.height;
          this.timeAxis.setAttribute('viewBox', `0 0 ${box.width} ${box.height}`);
          this.drawTimeAxis();
        }
      }
    });
    for (const l of this.lanes) this.ro.observe(l.svg);
    this.ro.observe(this.timeAxis);
    scope.add(this);
  }

  private makeLane(channel: GraphChannel, index: number): Lane {
    const root = document.createElement('div');
    root.className = 'ib-graph-lane';
    root.style.setProperty('--ib-series', channel.color);
    const name = document.createElement('span');
    name.className = 'ib-graph-name';
    renderTex(name, channel.tex);
    const svg = el('svg', { class: 'ib-graph-svg', role: 'group', 'aria-label': channel.label });
    const axes = el('g', { class: 'ib-graph-axes' });
    const curve = el('polyline', { class: 'ib-graph-curve', fill: 'none', stroke: channel.color });
    const cursor = el('line', { class: 'ib-graph-cursor' });
    const pointLayer = el('g');
    svg.append(axes, curve, cursor, pointLayer);
    root.append(name, svg);
    this.element.appendChild(root);
    const scale = new LaneScale();
    scale.frames = this.frames;
    const lane: Lane = {
      channel,
      root,
      svg,
      axes,
      curve,
      cursor,
      pointLayer,
      scale,
      keys: [],
      polyline: new Float64Array(0),
      count: 0,
      points: [],
      handles: [],
      selected: new Uint8Array(0),
      dataMin: NaN,
      dataMax: NaN,
      manual: false,
      axesKey: '',
      curveKey: -1,
      pickX: new Float64Array(0),
      pickY: new Float64Array(0),
      pickKey: new Uint8Array(0),
    };
    svg.addEventListener('pointerdown', (e) => this.onDown(e, index));
    svg.addEventListener('pointermove', (e) => this.onMove(e));
    svg.addEventListener('pointerup', (e) => this.onUp(e, svg));
    svg.addEventListener('pointercancel', (e) => this.onUp(e, svg));
    svg.addEventListener('lostpointercapture', (e) => this.onUp(e, svg));
    svg.addEventListener('wheel', (e) => this.onWheel(e, index), { passive: false });
    return lane;
  }

  /** The number of frames on the time axis. */
  setFrames(frames: number): void {
    const f = Math.max(frames, 2);
    if (f === this.frames) return;
    this.frames = f;
    this.timeScale.frames = f;
    if (this.t1 > f - 1) this.setTime(NaN, NaN);
    for (const l of this.lanes) {
      l.scale.frames = f;
      this.redrawLane(l, true);
    }
    this.drawTimeAxis();
  }

  /**
   * A channel's keys and its curve (count (frame, value) pairs, copied). Rebuilds the key elements only
   * when the number of keys changed (the lane's selection is cleared then); otherwise moves them.
   */
  setChannel(i: number, keys: readonly GraphKey[], polyline: ArrayLike<number>, count: number): void {
    const lane = this.lanes[i];
    if (lane.polyline.length < 2 * count) lane.polyline = new Float64Array(2 * count);
    let lo = Infinity;
    let hi = -Infinity;
    for (let k = 0; k < 2 * count; k++) {
      lane.polyline[k] = polyline[k];
      if (k % 2 === 1) {
        lo = Math.min(lo, polyline[k]);
        hi = Math.max(hi, polyline[k]);
      }
    }
    lane.count = count;
    const rebuild = keys.length !== lane.keys.length || keys.some((k, j) => !!k.handleIn !== !!lane.keys[j].handleIn || !!k.handleOut !== !!lane.keys[j].handleOut);
    const recount = keys.length !== lane.keys.length;
    lane.keys = keys.slice();
    for (const k of keys) {
      lo = Math.min(lo, k.value, k.handleIn ? k.value + k.handleIn[1] : k.value, k.handleOut ? k.value + k.handleOut[1] : k.value);
      hi = Math.max(hi, k.value, k.handleIn ? k.value + k.handleIn[1] : k.value, k.handleOut ? k.value + k.handleOut[1] : k.value);
    }
    lane.dataMin = lo;
    lane.dataMax = hi;
    if (recount) lane.selected = new Uint8Array(keys.length);
    if (rebuild) this.buildPoints(lane, i);
    lane.curveKey++;
    this.redrawLane(lane, false);
  }

  /** Move the time cursor (a few attributes per lane). */
  setCursor(frame: number): void {
    this.cursorFrame = frame;
    for (const l of this.lanes) this.drawCursor(l);
  }

  /** Give the keyboard focus to a key (after a widget added one). */
  focusKey(channel: number, key: number): void {
    this.lanes[channel]?.points[key]?.hit.focus({ preventScroll: true });
  }

  /** The key that has the keyboard focus, or null. */
  get focusedKey(): { channel: number; key: number } | null {
    return this.focused && this.focused.kind === 'key' ? { channel: this.focused.lane, key: this.focused.key } : null;
  }

  /** Where a key is drawn, in CSS px relative to its lane's SVG (tests and probes). */
  keyPosition(channel: number, key: number): [number, number] | null {
    const l = this.lanes[channel];
    const k = l?.keys[key];
    return k ? [l.scale.x(k.frame), l.scale.y(k.value)] : null;
  }

  /** Where a key's handle is drawn, in CSS px relative to its lane's SVG (tests). */
  handlePosition(channel: number, key: number, side: 'in' | 'out'): [number, number] | null {
    const l = this.lanes[channel];
    const k = l?.keys[key];
    const h = k && (side === 'in' ? k.handleIn : k.handleOut);
    return h ? [l.scale.x(k.frame + h[0]), l.scale.y(k.value + h[1])] : null;
  }

  /** A lane's value range as drawn. */
  valueRange(channel: number): [number, number] {
    const s = this.lanes[channel].scale;
    return [s.lo, s.hi];
  }

  /** The frames shown. */
  timeRange(): [number, number] {
    return [this.timeScale.from, this.timeScale.to];
  }

  /** The selected keys, lane by lane in key order. */
  get selection(): KeyRef[] {
    const out: KeyRef[] = [];
    this.lanes.forEach((l, channel) => l.selected.forEach((on, key) => on && out.push({ channel, key })));
    return out;
  }

  /** Select exactly these keys (a widget after a paste). */
  select(keys: readonly KeyRef[]): void {
    for (const l of this.lanes) l.selected.fill(0);
    for (const r of keys) if (this.lanes[r.channel] && r.key < this.lanes[r.channel].selected.length) this.lanes[r.channel].selected[r.key] = 1;
    this.drawSelection();
  }

  // ---- View ----------------------------------------------------------------------------------------

  /** Every frame and every lane's data (Home). */
  frameAll(): void {
    for (const l of this.lanes) l.manual = false;
    this.setTime(NaN, NaN);
  }

  /** The selected keys (or the focused one) fill the view (Shift+Home). */
  frameSelected(): void {
    let refs = this.selection;
    if (refs.length === 0 && this.focused) refs = [{ channel: this.focused.lane, key: this.focused.key }];
    if (refs.length === 0) return this.frameAll();
    let f0 = Infinity;
    let f1 = -Infinity;
    const lo = new Float64Array(this.lanes.length).fill(Infinity);
    const hi = new Float64Array(this.lanes.length).fill(-Infinity);
    for (const r of refs) {
      const k = this.lanes[r.channel].keys[r.key];
      if (!k) continue;
      f0 = Math.min(f0, k.frame);
      f1 = Math.max(f1, k.frame);
      lo[r.channel] = Math.min(lo[r.channel], k.value);
      hi[r.channel] = Math.max(hi[r.channel], k.value);
    }
    const pad = Math.max((f1 - f0) * 0.1, 10);
    this.lanes.forEach((l, i) => {
      if (!(hi[i] >= lo[i])) return;
      [l.scale.lo, l.scale.hi] = laneRange(lo[i], hi[i], l.channel.minSpan / 4);
      l.manual = true;
    });
    this.setTime(Math.max(0, f0 - pad), Math.min(this.frames - 1, f1 + pad));
  }

  /** Zoom time by `factor` (> 1: closer) about `frame`. */
  zoomTime(factor: number, frame: number): void {
    const s = this.timeScale;
    const from = s.from;
    const to = s.to;
    const span = Math.min(Math.max((to - from) / factor, 4), this.frames - 1);
    const u = (frame - from) / (to - from || 1);
    let a = frame - u * span;
    a = Math.min(Math.max(a, 0), this.frames - 1 - span);
    this.setTime(a, a + span);
  }

  /** Pan time by `frames`. */
  panTime(frames: number): void {
    const s = this.timeScale;
    const span = s.to - s.from;
    const a = Math.min(Math.max(s.from + frames, 0), this.frames - 1 - span);
    this.setTime(a, a + span);
  }

  /** Zoom lane i's values by `factor` (> 1: closer) about `value`. */
  zoomValues(i: number, factor: number, value: number): void {
    const l = this.lanes[i];
    const s = l.scale;
    const span = Math.max((s.hi - s.lo) / factor, 1e-6);
    const u = (value - s.lo) / (s.hi - s.lo || 1);
    s.lo = value - u * span;
    s.hi = s.lo + span;
    l.manual = true;
    this.redrawLane(l, false);
  }

  /** Pan lane i's values by `dv`. */
  panValues(i: number, dv: number): void {
    const l = this.lanes[i];
    l.scale.lo += dv;
    l.scale.hi += dv;
    l.manual = true;
    this.redrawLane(l, false);
  }

  private setTime(t0: number, t1: number): void {
    const all = Number.isNaN(t0) || (t0 <= 0 && t1 >= this.frames - 1);
    this.t0 = all ? NaN : t0;
    this.t1 = all ? NaN : t1;
    this.timeScale.t0 = this.t0;
    this.timeScale.t1 = this.t1;
    for (const l of this.lanes) {
      l.scale.t0 = this.t0;
      l.scale.t1 = this.t1;
      this.redrawLane(l, true);
    }
    this.drawTimeAxis();
    this.options.onView?.(this.timeScale.from, this.timeScale.to);
  }

  private onWheel(e: WheelEvent, i: number): void {
    const chord = e.ctrlKey || e.metaKey;
    if (!chord && !e.shiftKey && !e.altKey) return; // the page scrolls
    e.preventDefault();
    const lane = this.lanes[i];
    const r = lane.svg.getBoundingClientRect();
    const s = lane.scale;
    const delta = e.deltaY !== 0 ? e.deltaY : e.deltaX;
    const factor = Math.exp(-delta * 0.002);
    if (chord && e.shiftKey) this.zoomValues(i, factor, s.valueAt(e.clientY - r.top));
    else if (chord) this.zoomTime(factor, s.frameAt(e.clientX - r.left));
    else if (e.shiftKey) this.panTime(delta * s.framePerPx);
    else this.panValues(i, -delta * s.valuePerPx);
  }

  // ---- Points ---------------------------------------------------------------------------------------

  private buildPoints(lane: Lane, laneIndex: number): void {
    const wasFocused = this.focused && this.focused.lane === laneIndex ? this.focused : null;
    lane.pointLayer.replaceChildren();
    lane.points = [];
    lane.handles = [];
    const id = lane.channel.id;
    // Drawn: tangent handles under the keys. Focused (the hit circles, in a layer of their own on top, picked by
    // nearness not by the DOM): in reading order, left to right — key j's in-handle, key j, its out-handle.
    const hits: SVGElement[] = [];
    lane.keys.forEach((k, j) => {
      const key = this.makePoint(lane, laneIndex, { lane: laneIndex, key: j, kind: 'key' }, `${id}-key${j}`, false);
      lane.points.push(key);
      for (const side of ['in', 'out'] as const) {
        if (!(side === 'in' ? k.handleIn : k.handleOut)) {
          if (side === 'in') hits.push(key.hit);
          continue;
        }
        const p = this.makePoint(lane, laneIndex, { lane: laneIndex, key: j, kind: side }, `${id}-${side}${j}`, true);
        lane.handles.push(p);
        if (side === 'in') hits.push(p.hit, key.hit);
        else hits.push(p.hit);
      }
    });
    lane.pointLayer.append(el('g', { class: 'ib-graph-hits' }));
    lane.pointLayer.lastElementChild!.append(...hits);
    const n = lane.points.length + lane.handles.length;
    lane.pickX = new Float64Array(n);
    lane.pickY = new Float64Array(n);
    lane.pickKey = new Uint8Array(n).fill(1, 0, lane.points.length);
    this.labelPoints(lane);
    this.drawSelection();
    if (wasFocused && wasFocused.kind === 'key') {
      // A deleted key hands the focus to its neighbour (the keyboard user keeps their place).
      const j = Math.min(wasFocused.key, lane.points.length - 1);
      if (j >= 0) queueMicrotask(() => lane.points[j]?.hit.focus({ preventScroll: true }));
    }
  }

  private makePoint(lane: Lane, laneIndex: number, target: Target, name: string, hollow: boolean): Point {
    const group = el('g', { class: hollow ? 'ib-graph-handle' : 'ib-graph-key' });
    const line = hollow ? el('line', { class: 'ib-graph-tangent', stroke: lane.channel.color }) : undefined;
    const dot = el('circle', { r: hollow ? 5 : 6.5, class: 'ib-graph-dot', fill: hollow ? '#fff' : lane.channel.color, stroke: hollow ? lane.channel.color : '#fff' });
    const hit = el('circle', { r: HIT, class: 'ib-graph-hit', tabindex: 0, role: 'button', 'data-handle': name, 'aria-describedby': this.helpId });
    hit.setAttribute('aria-roledescription', handleRole(this.options.lang));
    if (line) group.appendChild(line);
    group.append(dot); // the hit circle goes into the lane's hit layer (buildPoints)
    // Tangent handles below the keys (drawn under them).
    if (hollow) lane.pointLayer.insertBefore(group, lane.pointLayer.firstChild);
    else lane.pointLayer.appendChild(group);
    hit.addEventListener('keydown', (e) => this.onKey(e, target));
    hit.addEventListener('focus', () => {
      this.focused = target;
      group.classList.add('ib-graph-focus');
      hit.classList.add('ib-graph-focus');
      if (target.kind === 'key') this.options.onKeyFocus?.(laneIndex, target.key);
    });
    hit.addEventListener('blur', () => {
      endEdit(); // the next arrow-key run on this point is a new undo step
      if (this.focused === target) this.focused = null;
      group.classList.remove('ib-graph-focus');
      hit.classList.remove('ib-graph-focus');
    });
    return { group, dot, hit, line, target, shown: '', labelledFrame: NaN, labelledValue: NaN, px: NaN, py: NaN };
  }

  /** The key or handle nearest to (x, y) in lane i, within reach, or null. */
  private pick(i: number, x: number, y: number, coarse: boolean): Target | null {
    const lane = this.lanes[i];
    const n = lane.points.length;
    for (let j = 0; j < n; j++) {
      lane.pickX[j] = lane.points[j].px;
      lane.pickY[j] = lane.points[j].py;
    }
    for (let j = 0; j < lane.handles.length; j++) {
      lane.pickX[n + j] = lane.handles[j].px;
      lane.pickY[n + j] = lane.handles[j].py;
    }
    const j = pickNearest(lane.pickX, lane.pickY, n + lane.handles.length, x, y, coarse ? HIT_COARSE : HIT, coarse, lane.pickKey);
    if (j < 0) return null;
    return j < n ? lane.points[j].target : lane.handles[j - n].target;
  }

  private onDown(e: PointerEvent, i: number): void {
    const lane = this.lanes[i];
    if (e.pointerType === 'touch') this.touches.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (this.touches.size === 2 && this.press && this.press.mode !== 'point') return this.startPinch(i);
    if (e.button !== 0 || this.dragId !== null) return;
    const r = lane.svg.getBoundingClientRect();
    // The SVG's coordinates start inside its border (read once per press, not per move).
    this.originX = r.left + lane.svg.clientLeft;
    this.originY = r.top + lane.svg.clientTop;
    const x = e.clientX - this.originX;
    const y = e.clientY - this.originY;
    const coarse = this.coarse || e.pointerType === 'touch';
    const target = this.pick(i, x, y, coarse);
    e.preventDefault();
    this.dragId = e.pointerId;
    lane.svg.setPointerCapture(e.pointerId);
    if (!target) {
      this.press = { mode: 'pending', lane: i, x: e.clientX, y: e.clientY, additive: e.shiftKey };
      return;
    }
    e.stopPropagation();
    let group = false;
    if (target.kind === 'key') {
      const on = lane.selected[target.key] === 1;
      if (e.shiftKey) {
        lane.selected[target.key] = on ? 0 : 1;
      } else if (!on) {
        for (const l of this.lanes) l.selected.fill(0);
        lane.selected[target.key] = 1;
      }
      this.drawSelection();
      group = lane.selected[target.key] === 1 && this.selectionSize() > 1 && !!this.options.onSelectionMove;
    }
    const k = lane.keys[target.key];
    const h = target.kind === 'key' ? null : target.kind === 'in' ? k.handleIn : k.handleOut;
    const pf = lane.scale.frameAt(x);
    const pv = lane.scale.valueAt(y);
    this.grabFrame = k.frame + (h ? h[0] : 0) - pf;
    this.grabValue = k.value + (h ? h[1] : 0) - pv;
    this.dragging = target;
    this.press = { mode: 'point', target, group };
    this.pressedAt = `${k.frame},${k.value}`;
    // The gesture first: the selection a focus makes belongs to the drag's undo step.
    gestureStarted();
    const point = target.kind === 'key' ? lane.points[target.key] : lane.handles.find((p) => p.target.key === target.key && p.target.kind === target.kind);
    point?.hit.focus({ preventScroll: true });
    this.element.classList.add('ib-graph-dragging');
    if (group) {
      this.groupKeys = this.selection;
      this.groupStartFrame = pf;
      this.groupStartY = y;
      this.groupValues.fill(0);
      this.options.onSelectionMove!(this.groupKeys, 0, this.groupValues, 'start');
    }
  }

  private selectionSize(): number {
    let n = 0;
    for (const l of this.lanes) for (let j = 0; j < l.selected.length; j++) n += l.selected[j];
    return n;
  }

  private onMove(e: PointerEvent): void {
    if (e.pointerType === 'touch' && this.touches.has(e.pointerId)) {
      this.touches.set(e.pointerId, { x: e.clientX, y: e.clientY });
      if (this.press?.mode === 'pinch') return this.movePinch();
    }
    if (e.pointerId !== this.dragId || !this.press) return;
    const p = this.press;
    if (p.mode === 'pending' || p.mode === 'box') {
      if (p.mode === 'pending' && Math.hypot(e.clientX - p.x, e.clientY - p.y) < CLICK_SLOP) return;
      if (p.mode === 'pending') this.startBox(p);
      this.moveBox(e.clientX, e.clientY);
      return;
    }
    if (p.mode !== 'point') return;
    const t = p.target;
    const lane = this.lanes[t.lane];
    const x = e.clientX - this.originX;
    const y = e.clientY - this.originY;
    const step = e.ctrlKey || e.metaKey;
    if (p.group) {
      // The selection: whole frames, each lane's value offset from the same pixels (on its step with Ctrl).
      const df = Math.round(lane.scale.frameAt(x) - this.groupStartFrame);
      const dy = y - this.groupStartY;
      for (let i = 0; i < this.lanes.length; i++) {
        const l = this.lanes[i];
        const dv = -dy * l.scale.valuePerPx;
        this.groupValues[i] = step ? snapToStep(dv, l.channel.steps.normal) : dv;
      }
      this.options.onSelectionMove!(this.groupKeys, df, this.groupValues, 'move');
      return;
    }
    const frame = lane.scale.frameAt(x) + this.grabFrame;
    const value = lane.scale.valueAt(y) + this.grabValue;
    if (t.kind === 'key') {
      this.options.onKeyMove(t.lane, t.key, Math.round(frame), step ? snapToStep(value, lane.channel.steps.normal) : value);
      return;
    }
    const k = lane.keys[t.key];
    let df = frame - k.frame;
    let dv = value - k.value;
    if (step) {
      // The handle's direction on the screen, on 15°; its length kept.
      const s = lane.scale;
      snapAngleInto(this.snapScratch, df / s.framePerPx, dv / s.valuePerPx, 15);
      df = this.snapScratch[0] * s.framePerPx;
      dv = this.snapScratch[1] * s.valuePerPx;
    } else if (!e.altKey) df = Math.round(df);
    this.options.onHandleMove(t.lane, t.key, t.kind, df, dv);
  }

  private onUp(e: PointerEvent, svg: SVGSVGElement): void {
    this.touches.delete(e.pointerId);
    if (this.press?.mode === 'pinch') {
      if (this.touches.size === 0) {
        this.press = null;
        this.pinchStart = null;
        this.dragId = null;
      }
      return;
    }
    if (e.pointerId !== this.dragId) return;
    const p = this.press;
    this.dragId = null;
    this.press = null;
    if (svg.hasPointerCapture(e.pointerId)) svg.releasePointerCapture(e.pointerId);
    if (!p) return;
    if (p.mode === 'pending') {
      // A click on empty space: the frame there, and the selection cleared (kept with Shift).
      const lane = this.lanes[p.lane];
      if (!p.additive) this.select([]);
      const f = lane.scale.frameAt(e.clientX - this.originX);
      if (this.options.onScrub) editAs('graph:scrub', () => this.options.onScrub!(Math.min(Math.max(Math.round(f), 0), this.frames - 1)));
      endEdit();
      return;
    }
    if (p.mode === 'box') {
      this.box.hidden = true;
      return;
    }
    if (p.mode !== 'point') return;
    const lane = this.lanes[p.target.lane];
    this.dragging = null;
    this.element.classList.remove('ib-graph-dragging');
    gestureEnded();
    // The value range follows the data again now that nothing is held.
    this.redrawLane(lane, false);
    const k = lane.keys[p.target.key];
    if (p.target.kind === 'key' && k && `${k.frame},${k.value}` !== this.pressedAt) this.announceKey(p.target.lane, p.target.key, p.group ? this.groupKeys.length : 1);
  }

  private startBox(p: BoxPress): void {
    this.press = { ...p, mode: 'box' };
    const r = this.element.getBoundingClientRect();
    this.editorLeft = r.left;
    this.editorTop = r.top;
    this.lanes.forEach((l, i) => {
      const lr = l.svg.getBoundingClientRect();
      this.laneLefts[i] = lr.left + l.svg.clientLeft;
      this.laneTops[i] = lr.top + l.svg.clientTop;
    });
    if (!p.additive) this.select([]);
    this.box.hidden = false;
  }

  /** The box from the press to (cx, cy): every key inside it is selected (with Shift: added). */
  private moveBox(cx: number, cy: number): void {
    const p = this.press;
    if (!p || p.mode !== 'box') return;
    const x0 = Math.min(p.x, cx);
    const x1 = Math.max(p.x, cx);
    const y0 = Math.min(p.y, cy);
    const y1 = Math.max(p.y, cy);
    const b = this.box.style;
    b.left = `${x0 - this.editorLeft}px`;
    b.top = `${y0 - this.editorTop}px`;
    b.width = `${x1 - x0}px`;
    b.height = `${y1 - y0}px`;
    this.lanes.forEach((l, i) => {
      for (let j = 0; j < l.points.length; j++) {
        const px = l.points[j].px + this.laneLefts[i];
        const py = l.points[j].py + this.laneTops[i];
        const inside = px >= x0 && px <= x1 && py >= y0 && py <= y1 && px >= this.laneLefts[i] && px <= this.laneLefts[i] + l.scale.width;
        if (inside) l.selected[j] = 1;
        else if (!p.additive) l.selected[j] = 0;
      }
    });
    this.drawSelection();
  }

  private startPinch(i: number): void {
    const [a, b] = [...this.touches.values()];
    const l = this.lanes[i];
    this.box.hidden = true;
    this.press = { mode: 'pinch', lane: i };
    this.pinchStart = { dx: Math.abs(a.x - b.x), dy: Math.abs(a.y - b.y), mx: (a.x + b.x) / 2, my: (a.y + b.y) / 2, t0: this.timeScale.from, t1: this.timeScale.to, lo: l.scale.lo, hi: l.scale.hi };
  }

  /** Two fingers: their horizontal spread zooms time, the vertical one the lane's values; their middle pans. */
  private movePinch(): void {
    const p0 = this.pinchStart;
    const p = this.press;
    if (!p0 || !p || p.mode !== 'pinch' || this.touches.size < 2) return;
    const [a, b] = [...this.touches.values()];
    const l = this.lanes[p.lane];
    const s = l.scale;
    const w = Math.max(s.width - MARGIN.left - MARGIN.right, 1);
    const h = Math.max(s.height - MARGIN.top - MARGIN.bottom, 1);
    const fx = p0.dx > 30 ? Math.max(Math.abs(a.x - b.x), 1) / p0.dx : 1;
    const fy = p0.dy > 30 ? Math.max(Math.abs(a.y - b.y), 1) / p0.dy : 1;
    const span = Math.min(Math.max((p0.t1 - p0.t0) / fx, 4), this.frames - 1);
    const mx = (a.x + b.x) / 2;
    const my = (a.y + b.y) / 2;
    const t0 = Math.min(Math.max(p0.t0 + ((p0.t1 - p0.t0) - span) / 2 - ((mx - p0.mx) / w) * span, 0), this.frames - 1 - span);
    const vspan = (p0.hi - p0.lo) / fy;
    const lo = p0.lo + ((p0.hi - p0.lo) - vspan) / 2 + ((my - p0.my) / h) * vspan;
    s.lo = lo;
    s.hi = lo + vspan;
    l.manual = true;
    this.setTime(t0, t0 + span);
  }

  private drawSelection(): void {
    for (const l of this.lanes) {
      l.points.forEach((p, j) => {
        const on = l.selected[j] === 1;
        if (p.group.classList.contains('ib-graph-selected') !== on) {
          p.group.classList.toggle('ib-graph-selected', on);
          p.hit.setAttribute('aria-pressed', String(on));
        } else if (!p.hit.hasAttribute('aria-pressed')) p.hit.setAttribute('aria-pressed', 'false');
      });
    }
  }

  /** The keys a command applies to: the selection when the focused key is in it (or nothing is focused), else the focused key. */
  private commandKeys(target: Target | null): KeyRef[] {
    const sel = this.selection;
    if (!target) return sel;
    const inSel = this.lanes[target.lane].selected[target.key] === 1;
    return inSel && sel.length > 0 ? sel : [{ channel: target.lane, key: target.key }];
  }

  /** Keys for the whole editor (from a key or handle that has the focus): view, selection, commands. */
  private onEditorKey(e: KeyboardEvent): void {
    const t = this.focused;
    const chord = e.ctrlKey || e.metaKey;
    const key = e.key;
    const run = (fn: () => void) => {
      e.preventDefault();
      e.stopPropagation();
      fn();
    };
    if (key === 'Home') return run(() => (e.shiftKey ? this.frameSelected() : this.frameAll()));
    if (!t) return;
    const lane = this.lanes[t.lane];
    if (e.code === 'Equal' || key === '+' || e.code === 'NumpadAdd' || e.code === 'Minus' || key === '-' || e.code === 'NumpadSubtract') {
      if (chord) return; // the browser's zoom
      const factor = e.code === 'Equal' || key === '+' || e.code === 'NumpadAdd' ? 1.5 : 1 / 1.5;
      const k = lane.keys[t.key];
      return run(() => (e.altKey ? this.zoomValues(t.lane, factor, k?.value ?? (lane.scale.lo + lane.scale.hi) / 2) : this.zoomTime(factor, k?.frame ?? this.cursorFrame)));
    }
    if ((e.code === 'BracketLeft' || e.code === 'BracketRight') && !chord) {
      // Pan by a quarter of the view: time, or (Alt) the lane's values.
      const sign = e.code === 'BracketRight' ? 1 : -1;
      const s = lane.scale;
      return run(() => (e.altKey ? this.panValues(t.lane, (sign * (s.hi - s.lo)) / 4) : this.panTime((sign * (s.to - s.from)) / 4)));
    }
    if (t.kind !== 'key') return;
    const cmd = this.options.onCommand;
    if (chord && !e.altKey && (key === 'c' || key === 'C') && cmd) return run(() => cmd('copy', this.commandKeys(t), 1));
    if (chord && !e.altKey && (key === 'v' || key === 'V') && cmd) return run(() => cmd('paste', this.commandKeys(t), 1));
    if (chord && (key === 'a' || key === 'A')) return run(() => this.select(this.lanes.flatMap((l, channel) => l.keys.map((_, k) => ({ channel, key: k })))));
    if (chord || e.altKey) return;
    if (key === 'Enter') {
      return run(() => {
        if (e.shiftKey) {
          lane.selected[t.key] = lane.selected[t.key] ? 0 : 1;
          this.drawSelection();
        } else this.select([{ channel: t.lane, key: t.key }]);
      });
    }
    if (key === 'Escape' && this.selectionSize() > 0) return run(() => this.select([]));
    const dir = e.shiftKey ? -1 : 1;
    if (cmd && (key === 'v' || key === 'V')) return run(() => cmd('handleType', this.commandKeys(t), dir));
    if (cmd && (key === 't' || key === 'T')) return run(() => cmd('interpolation', this.commandKeys(t), dir));
    if (cmd && (key === 'e' || key === 'E')) return run(() => cmd('ease', this.commandKeys(t), dir));
  }

  private onKey(e: KeyboardEvent, target: Target): void {
    const lane = this.lanes[target.lane];
    const k = lane.keys[target.key];
    if (!k) return;
    const inSelection = target.kind === 'key' && lane.selected[target.key] === 1 && this.selectionSize() > 1;
    if ((e.key === 'Delete' || e.key === 'Backspace') && target.kind === 'key') {
      if (inSelection && this.options.onCommand) {
        e.preventDefault();
        e.stopPropagation();
        this.options.onCommand('delete', this.selection, 1);
        return;
      }
      if (!this.options.onKeyDelete) return;
      e.preventDefault();
      e.stopPropagation();
      this.options.onKeyDelete(target.lane, target.key);
      return;
    }
    let dx = 0;
    let dy = 0;
    if (e.key === 'ArrowLeft') dx = -1;
    else if (e.key === 'ArrowRight') dx = 1;
    else if (e.key === 'ArrowUp') dy = 1;
    else if (e.key === 'ArrowDown') dy = -1;
    else return;
    if (e.ctrlKey || e.metaKey) return;
    e.preventDefault(); // the arrows belong to the focused key, not to the slide deck
    e.stopPropagation();
    const step = keyStepOf(e);
    const frameStep = step === 'coarse' ? 10 : 1;
    if (inSelection && this.options.onSelectionMove) {
      // The selection moves together: one undo step per run of arrows.
      const keys = this.selection;
      this.lanes.forEach((l, i) => (this.groupValues[i] = dy * l.channel.steps[step]));
      editAs('graph:selection', () => {
        this.options.onSelectionMove!(keys, 0, this.groupValues, 'start');
        this.options.onSelectionMove!(keys, dx * frameStep, this.groupValues, 'move');
      });
      this.announceKey(target.lane, target.key, keys.length);
      return;
    }
    const valueStep = lane.channel.steps[step];
    // A run of arrow keys on one point is one undo step (as on a HandleLayer's handles).
    editAs(`graph:${lane.channel.id}-${target.kind}${target.key}`, () => {
      if (target.kind === 'key') {
        this.options.onKeyMove(target.lane, target.key, k.frame + dx * frameStep, k.value + dy * valueStep);
        this.announceKey(target.lane, target.key, 1);
      } else {
        const h = (target.kind === 'in' ? k.handleIn : k.handleOut) ?? [0, 0];
        this.options.onHandleMove(target.lane, target.key, target.kind, h[0] + dx * frameStep, h[1] + dy * valueStep);
      }
    });
  }

  /** Dragging along the time axis scrubs the frame (one undo step per scrub). */
  private enableTimeScrub(): void {
    const svg = this.timeAxis;
    let id: number | null = null;
    let left = 0;
    const scrub = (e: PointerEvent) => editAs('graph:scrub', () => this.options.onScrub?.(Math.min(Math.max(Math.round(this.timeScale.frameAt(e.clientX - left)), 0), this.frames - 1)));
    svg.addEventListener('pointerdown', (e) => {
      if (e.button !== 0 || !this.options.onScrub) return;
      id = e.pointerId;
      svg.setPointerCapture(e.pointerId);
      left = svg.getBoundingClientRect().left;
      scrub(e);
    });
    svg.addEventListener('pointermove', (e) => {
      if (e.pointerId === id) scrub(e);
    });
    const end = (e: PointerEvent) => {
      if (e.pointerId !== id) return;
      id = null;
      endEdit();
    };
    svg.addEventListener('pointerup', end);
    svg.addEventListener('pointercancel', end);
  }

  private redrawLane(lane: Lane, force: boolean): void {
    if (lane.scale.width === 0) return;
    const s = lane.scale;
    // Hold the range while dragging so the point stays under the pointer; a zoomed lane keeps its own.
    if ((!this.dragging || force) && !lane.manual) {
      const [lo, hi] = laneRange(lane.dataMin, lane.dataMax, lane.channel.minSpan);
      if (lo !== s.lo || hi !== s.hi) {
        s.lo = lo;
        s.hi = hi;
        force = true;
      }
    }
    const axesKey = `${s.width}x${s.height}:${s.lo}:${s.hi}:${s.from}:${s.to}`;
    if (force || axesKey !== lane.axesKey) {
      lane.axesKey = axesKey;
      this.drawAxes(lane);
      lane.curveKey = -2;
    }
    this.drawCurve(lane);
    this.drawPoints(lane);
    this.drawCursor(lane);
  }

  private drawAxes(lane: Lane): void {
    const s = lane.scale;
    lane.axes.replaceChildren();
    const step = niceStep((s.hi - s.lo) / 3);
    const digits = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
    for (let y = Math.ceil(s.lo / step - 1e-9) * step; y <= s.hi + 1e-9; y += step) {
      const py = s.y(y);
      lane.axes.appendChild(el('line', { x1: MARGIN.left, x2: s.width - MARGIN.right, y1: py, y2: py, class: Math.abs(y) < step * 1e-6 ? 'ib-plot-zero' : 'ib-plot-grid' }));
      const t = el('text', { x: MARGIN.left - 5, y: py + 4, 'text-anchor': 'end' });
      t.textContent = formatTick(Math.abs(y) < step * 1e-6 ? 0 : y, digits);
      lane.axes.appendChild(t);
    }
    const xStep = niceStep((s.to - s.from) / 8);
    for (let f = Math.ceil(s.from / xStep) * xStep; f <= s.to + 1e-9; f += xStep) {
      const px = s.x(f);
      lane.axes.appendChild(el('line', { x1: px, x2: px, y1: MARGIN.top, y2: s.height - MARGIN.bottom, class: 'ib-plot-grid' }));
    }
  }

  private drawTimeAxis(): void {
    const s = this.timeScale;
    s.frames = this.frames;
    this.timeAxis.replaceChildren();
    if (s.width === 0) return;
    const xStep = niceStep((s.to - s.from) / 8);
    const digits = Math.max(0, -Math.floor(Math.log10(xStep) + 1e-9));
    for (let f = Math.ceil(s.from / xStep) * xStep; f <= s.to + 1e-9; f += xStep) {
      const t = el('text', { x: s.x(f), y: 13, 'text-anchor': 'middle' });
      t.textContent = formatTick(f, digits);
      this.timeAxis.appendChild(t);
    }
    const name = el('text', { x: s.width - MARGIN.right, y: 13, 'text-anchor': 'end', class: 'ib-plot-axis-name' });
    name.textContent = this.options.axisName ?? this.strings.frame;
    this.timeAxis.appendChild(name);
  }

  private drawCurve(lane: Lane): void {
    if (lane.curveKey === -1) return;
    const s = lane.scale;
    let points = '';
    for (let k = 0; k < lane.count; k++) points += `${s.x(lane.polyline[2 * k]).toFixed(1)},${s.y(lane.polyline[2 * k + 1]).toFixed(1)} `;
    lane.curve.setAttribute('points', points);
  }

  private place(p: Point, x: number, y: number, x0?: number, y0?: number): void {
    p.px = x;
    p.py = y;
    const key = `${x.toFixed(1)},${y.toFixed(1)}`;
    if (key === p.shown) return;
    p.shown = key;
    const cx = key.slice(0, key.indexOf(','));
    const cy = key.slice(key.indexOf(',') + 1);
    p.dot.setAttribute('cx', cx);
    p.dot.setAttribute('cy', cy);
    p.hit.setAttribute('cx', cx);
    p.hit.setAttribute('cy', cy);
    if (p.line && x0 !== undefined && y0 !== undefined) {
      p.line.setAttribute('x1', x0.toFixed(1));
      p.line.setAttribute('y1', y0.toFixed(1));
      p.line.setAttribute('x2', cx);
      p.line.setAttribute('y2', cy);
    }
  }

  private drawPoints(lane: Lane): void {
    const s = lane.scale;
    let h = 0;
    lane.keys.forEach((k, j) => {
      const x0 = s.x(k.frame);
      const y0 = s.y(k.value);
      const p = lane.points[j];
      if (p) this.place(p, x0, y0);
      for (const side of ['in', 'out'] as const) {
        const off = side === 'in' ? k.handleIn : k.handleOut;
        if (!off) continue;
        const hp = lane.handles[h++];
        if (!hp) continue;
        // Keep the point-key line correct when only the key moved (the handle's own key changes too).
        hp.shown = '';
        this.place(hp, s.x(k.frame + off[0]), s.y(k.value + off[1]), x0, y0);
      }
    });
    this.labelPoints(lane);
  }

  /**
   * Each key's and handle's accessible name. Apart from the drawing: a lane not laid out yet (hidden, or in a
   * subtree not rendered) has no size to draw at, and its points still need their names.
   */
  private labelPoints(lane: Lane): void {
    const ch = lane.channel;
    let h = 0;
    lane.keys.forEach((k, j) => {
      const p = lane.points[j];
      if (p) {
        const stale = p.labelledFrame !== k.frame || p.labelledValue !== k.value;
        if (stale && (!this.dragging || Number.isNaN(p.labelledFrame))) {
          p.labelledFrame = k.frame;
          p.labelledValue = k.value;
          p.hit.setAttribute('aria-label', this.keyText(ch, k));
        }
      }
      for (const side of ['in', 'out'] as const) {
        if (!(side === 'in' ? k.handleIn : k.handleOut)) continue;
        const hp = lane.handles[h++];
        if (hp && !hp.hit.hasAttribute('aria-label')) hp.hit.setAttribute('aria-label', fill(side === 'in' ? this.strings.handleIn : this.strings.handleOut, { channel: ch.label, frame: k.frame }));
      }
    });
  }

  private drawCursor(lane: Lane): void {
    const s = lane.scale;
    if (s.width === 0) return;
    const px = s.x(this.cursorFrame).toFixed(1);
    if (lane.cursor.getAttribute('x1') === px && lane.cursor.getAttribute('y2') === String(s.height)) return;
    lane.cursor.setAttribute('x1', px);
    lane.cursor.setAttribute('x2', px);
    lane.cursor.setAttribute('y1', '0');
    lane.cursor.setAttribute('y2', String(s.height));
  }

  /** A key as its label says it: "alpha key at frame 360, 110.0°" (the widget's `keyText` when given). */
  private keyText(ch: GraphChannel, k: GraphKey): string {
    return fill(this.options.keyText ?? this.strings.key, { channel: ch.label, frame: k.frame, value: `${formatNumber(k.value, ch.digits, '')}${ch.unit ?? ''}` });
  }

  /**
   * The end of a key's move (a run of arrow keys, a drag's release): the widget's live region says where the key
   * is now, politely and once a run is over (announceFrom debounces: a held arrow key is said once, at the end);
   * `count` keys of a selection moved with it.
   */
  private announceKey(lane: number, key: number, count: number): void {
    const l = this.lanes[lane];
    const k = l?.keys[key];
    if (!k) return;
    const text = this.keyText(l.channel, k);
    announceFrom(this.element, count > 1 ? fill(this.strings.movedSelection, { count, key: text }) : text, 'move');
  }

  dispose(): void {
    this.ro.disconnect();
    if (this.dragId !== null && this.press?.mode === 'point') gestureEnded();
    this.dragId = null;
    this.element.remove();
  }
}

let GRAPH_IDS = 0;

/** Exposed for tests: the lanes' margins (px) and the pointer reach (px). */
export const GRAPH_MARGIN = MARGIN;
export const GRAPH_AXIS_HEIGHT = AXIS;
export const GRAPH_REACH = { fine: HIT, coarse: HIT_COARSE } as const;
