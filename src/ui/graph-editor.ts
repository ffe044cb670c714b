import { formatNumber, formatTick, niceStep } from '../core/format';
import type { Scope } from '../render/scope';
import { handleRole, keyStepOf, type KeyStep } from './handles';
import { defineStrings, fill, pick, type Lang } from './i18n';
import { editAs, endEdit } from './history';
import { gestureEnded, gestureStarted } from './interaction';
import { renderTex } from './tex';
import './graph-editor.css';

/**
 * A graph editor (shared: any widget that animates by key frames): one lane per channel, each with its
 * value over the frames as a curve, the keys as draggable points (frame and value) and, where the widget
 * gives them, tangent handles. Keys and handles are focusable SVG elements (`data-handle`, role button):
 * Tab reaches them, ← → move a key by a frame (Shift 10), ↑ ↓ by the channel's value step (Shift coarse,
 * Alt fine), Delete removes a key. Dragging the lane's background scrubs the frame. The widget owns the
 * keys: the editor reports moves in (frame, value) and shows what `setChannel` gives it. While a drag is on,
 * each lane's value range stays put (the point stays under the pointer); it is fitted again afterwards.
 * SVG, like Plot: crisp on a projector, no GL context; sizes from a ResizeObserver, never read per move.
 */
const SVG = 'http://www.w3.org/2000/svg';
const MARGIN = { left: 44, right: 12, top: 8, bottom: 8 };
const AXIS = 20;
const HIT = 14;

const STRINGS = defineStrings({
  en: {
    key: '{channel} key at frame {frame}, {value}',
    handleIn: '{channel} in tangent of the key at frame {frame}',
    handleOut: '{channel} out tangent of the key at frame {frame}',
    keyHelp: 'Arrow keys: ← → one frame (Shift 10), ↑ ↓ the value (Shift further, Alt finer); Delete removes the key.',
    handleHelp: 'Arrow keys turn and stretch the tangent.',
    frame: 'frame',
  },
  pl: {
    key: '{channel}: klucz w klatce {frame}, {value}',
    handleIn: '{channel}: styczna wejściowa klucza w klatce {frame}',
    handleOut: '{channel}: styczna wyjściowa klucza w klatce {frame}',
    keyHelp: 'Strzałki: ← → o klatkę (Shift o 10), ↑ ↓ wartość (Shift dalej, Alt dokładniej); Delete usuwa klucz.',
    handleHelp: 'Strzałki obracają i wydłużają styczną.',
    frame: 'klatka',
  },
});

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

function el<K extends keyof SVGElementTagNameMap>(name: K, attrs: Record<string, string | number> = {}): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  return e;
}

/** A lane's value range: the data's range padded by 12 %, at least minSpan wide, ends on the tick step. */
export function fitRange(min: number, max: number, minSpan: number): [number, number] {
  if (!Number.isFinite(min) || !Number.isFinite(max)) return [-minSpan / 2, minSpan / 2];
  let lo = min;
  let hi = max;
  const pad = Math.max((hi - lo) * 0.12, 0);
  lo -= pad;
  hi += pad;
  if (hi - lo < minSpan) {
    const mid = (lo + hi) / 2;
    lo = mid - minSpan / 2;
    hi = mid + minSpan / 2;
  }
  const step = niceStep((hi - lo) / 3);
  return [Math.floor(lo / step) * step, Math.ceil(hi / step) * step];
}

/** Pixel ↔ (frame, value) of one lane (pure, so tests can check the mapping). */
export class LaneScale {
  width = 0;
  height = 0;
  frames = 1;
  lo = -1;
  hi = 1;

  x(frame: number): number {
    return MARGIN.left + (frame / Math.max(this.frames - 1, 1)) * Math.max(this.width - MARGIN.left - MARGIN.right, 1);
  }

  y(value: number): number {
    const v = Math.min(Math.max(value, this.lo - (this.hi - this.lo)), this.hi + (this.hi - this.lo));
    return MARGIN.top + ((this.hi - v) / (this.hi - this.lo || 1)) * Math.max(this.height - MARGIN.top - MARGIN.bottom, 1);
  }

  frameAt(px: number): number {
    return ((px - MARGIN.left) / Math.max(this.width - MARGIN.left - MARGIN.right, 1)) * Math.max(this.frames - 1, 1);
  }

  valueAt(py: number): number {
    return this.hi - ((py - MARGIN.top) / Math.max(this.height - MARGIN.top - MARGIN.bottom, 1)) * (this.hi - this.lo);
  }
}

interface Point {
  readonly group: SVGGElement;
  readonly dot: SVGCircleElement;
  readonly hit: SVGCircleElement;
  readonly line?: SVGLineElement;
  shown: string;
  /** What the accessible name describes (rewritten when the key rests, not per drag move). */
  labelled: string;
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
  /** The data's value range (keys, handles, curve). */
  dataMin: number;
  dataMax: number;
  axesKey: string;
  curveKey: number;
}

type Target = { readonly lane: number; readonly key: number; readonly kind: 'key' | 'in' | 'out' };

export class GraphEditor {
  readonly element: HTMLElement;
  private readonly lanes: Lane[] = [];
  private readonly strings: (typeof STRINGS)['en'];
  private readonly ro: ResizeObserver;
  private readonly timeAxis: SVGSVGElement;
  private readonly timeScale = new LaneScale();
  private frames: number;
  private cursorFrame = 0;
  private dragging: Target | null = null;
  private dragId: number | null = null;
  private originX = 0;
  private originY = 0;
  /** Offset between the pointer and the dragged point at the grab, (frames, value): no jump when grabbed off-centre. */
  private grabFrame = 0;
  private grabValue = 0;
  private focused: Target | null = null;
  private helpId: string;

  constructor(
    scope: Scope,
    host: HTMLElement,
    private readonly options: GraphEditorOptions,
  ) {
    this.strings = pick(options.lang, STRINGS);
    this.frames = Math.max(options.frames, 2);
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
    const axisRow = document.createElement('div');
    axisRow.className = 'ib-graph-lane ib-graph-axis-row';
    axisRow.appendChild(document.createElement('span'));
    this.timeAxis = el('svg', { class: 'ib-graph-time', 'aria-hidden': 'true' });
    axisRow.appendChild(this.timeAxis);
    this.element.appendChild(axisRow);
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
    const lane: Lane = { channel, root, svg, axes, curve, cursor, pointLayer, scale, keys: [], polyline: new Float64Array(0), count: 0, points: [], handles: [], dataMin: NaN, dataMax: NaN, axesKey: '', curveKey: -1 };
    this.enableScrub(lane, index);
    return lane;
  }

  /** The number of frames on the time axis. */
  setFrames(frames: number): void {
    const f = Math.max(frames, 2);
    if (f === this.frames) return;
    this.frames = f;
    this.timeScale.frames = f;
    for (const l of this.lanes) {
      l.scale.frames = f;
      this.redrawLane(l, true);
    }
    this.drawTimeAxis();
  }

  /**
   * A channel's keys and its curve (count (frame, value) pairs, copied). Rebuilds the key elements only
   * when the number of keys changed; otherwise moves them.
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
    lane.keys = keys.slice();
    for (const k of keys) {
      lo = Math.min(lo, k.value, k.handleIn ? k.value + k.handleIn[1] : k.value, k.handleOut ? k.value + k.handleOut[1] : k.value);
      hi = Math.max(hi, k.value, k.handleIn ? k.value + k.handleIn[1] : k.value, k.handleOut ? k.value + k.handleOut[1] : k.value);
    }
    lane.dataMin = lo;
    lane.dataMax = hi;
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

  /** A lane's value range as drawn. */
  valueRange(channel: number): [number, number] {
    const s = this.lanes[channel].scale;
    return [s.lo, s.hi];
  }

  private buildPoints(lane: Lane, laneIndex: number): void {
    const wasFocused = this.focused && this.focused.lane === laneIndex ? this.focused : null;
    lane.pointLayer.replaceChildren();
    lane.points = [];
    lane.handles = [];
    const id = lane.channel.id;
    lane.keys.forEach((k, j) => {
      for (const side of ['in', 'out'] as const) {
        if (!(side === 'in' ? k.handleIn : k.handleOut)) continue;
        const p = this.makePoint(lane, laneIndex, { lane: laneIndex, key: j, kind: side }, `${id}-${side}${j}`, true);
        lane.handles.push(p);
      }
    });
    lane.keys.forEach((_, j) => lane.points.push(this.makePoint(lane, laneIndex, { lane: laneIndex, key: j, kind: 'key' }, `${id}-key${j}`, false)));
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
    group.append(dot, hit);
    // Tangent handles below the keys: where they overlap, the key is grabbed.
    if (hollow) lane.pointLayer.insertBefore(group, lane.pointLayer.firstChild);
    else lane.pointLayer.appendChild(group);
    hit.addEventListener('pointerdown', (e) => this.onDown(e, target, lane));
    hit.addEventListener('pointermove', (e) => this.onMove(e));
    hit.addEventListener('pointerup', (e) => this.onUp(e, hit));
    hit.addEventListener('pointercancel', (e) => this.onUp(e, hit));
    hit.addEventListener('lostpointercapture', (e) => this.onUp(e, hit));
    hit.addEventListener('keydown', (e) => this.onKey(e, target));
    hit.addEventListener('focus', () => {
      this.focused = target;
      group.classList.add('ib-graph-focus');
      if (target.kind === 'key') this.options.onKeyFocus?.(laneIndex, target.key);
    });
    hit.addEventListener('blur', () => {
      endEdit(); // the next arrow-key run on this point is a new undo step
      if (this.focused === target) this.focused = null;
      group.classList.remove('ib-graph-focus');
    });
    return { group, dot, hit, line, shown: '', labelled: '' };
  }

  private onDown(e: PointerEvent, target: Target, lane: Lane): void {
    if (e.button !== 0 || this.dragId !== null) return;
    e.preventDefault();
    e.stopPropagation();
    const r = lane.svg.getBoundingClientRect();
    // The SVG's coordinates start inside its border (read once per drag, not per move).
    this.originX = r.left + lane.svg.clientLeft;
    this.originY = r.top + lane.svg.clientTop;
    const k = lane.keys[target.key];
    const h = target.kind === 'key' ? null : target.kind === 'in' ? k.handleIn : k.handleOut;
    const pf = lane.scale.frameAt(e.clientX - this.originX);
    const pv = lane.scale.valueAt(e.clientY - this.originY);
    this.grabFrame = k.frame + (h ? h[0] : 0) - pf;
    this.grabValue = k.value + (h ? h[1] : 0) - pv;
    const hit = e.currentTarget as SVGCircleElement;
    hit.setPointerCapture(e.pointerId);
    this.dragId = e.pointerId;
    this.dragging = target;
    hit.focus({ preventScroll: true });
    this.element.classList.add('ib-graph-dragging');
    gestureStarted();
  }

  private onMove(e: PointerEvent): void {
    if (e.pointerId !== this.dragId || !this.dragging) return;
    const t = this.dragging;
    const lane = this.lanes[t.lane];
    const frame = lane.scale.frameAt(e.clientX - this.originX) + this.grabFrame;
    const value = lane.scale.valueAt(e.clientY - this.originY) + this.grabValue;
    if (t.kind === 'key') this.options.onKeyMove(t.lane, t.key, frame, value);
    else {
      const k = lane.keys[t.key];
      this.options.onHandleMove(t.lane, t.key, t.kind, frame - k.frame, value - k.value);
    }
  }

  private onUp(e: PointerEvent, hit: SVGCircleElement): void {
    if (e.pointerId !== this.dragId) return;
    const lane = this.dragging ? this.lanes[this.dragging.lane] : null;
    this.dragId = null;
    this.dragging = null;
    if (hit.hasPointerCapture(e.pointerId)) hit.releasePointerCapture(e.pointerId);
    this.element.classList.remove('ib-graph-dragging');
    gestureEnded();
    // The value range follows the data again now that nothing is held.
    if (lane) this.redrawLane(lane, false);
  }

  private onKey(e: KeyboardEvent, target: Target): void {
    const lane = this.lanes[target.lane];
    const k = lane.keys[target.key];
    if (!k) return;
    if ((e.key === 'Delete' || e.key === 'Backspace') && target.kind === 'key' && this.options.onKeyDelete) {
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
    const valueStep = lane.channel.steps[step];
    // A run of arrow keys on one point is one undo step (as on a HandleLayer's handles).
    editAs(`graph:${lane.channel.id}-${target.kind}${target.key}`, () => {
      if (target.kind === 'key') {
        this.options.onKeyMove(target.lane, target.key, k.frame + dx * frameStep, k.value + dy * valueStep);
      } else {
        const h = (target.kind === 'in' ? k.handleIn : k.handleOut) ?? [0, 0];
        this.options.onHandleMove(target.lane, target.key, target.kind, h[0] + dx * frameStep, h[1] + dy * valueStep);
      }
    });
  }

  private enableScrub(lane: Lane, _index: number): void {
    const svg = lane.svg;
    let id: number | null = null;
    let left = 0;
    // One scrub (press to release) is one undo step.
    const scrub = (e: PointerEvent) => editAs('graph:scrub', () => this.options.onScrub?.(Math.min(Math.max(Math.round(lane.scale.frameAt(e.clientX - left)), 0), this.frames - 1)));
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
    // Hold the range while dragging so the point stays under the pointer.
    if (!this.dragging || force) {
      const [lo, hi] = fitRange(lane.dataMin, lane.dataMax, lane.channel.minSpan);
      if (lo !== s.lo || hi !== s.hi) {
        s.lo = lo;
        s.hi = hi;
        force = true;
      }
    }
    const axesKey = `${s.width}x${s.height}:${s.lo}:${s.hi}:${this.frames}`;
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
      lane.axes.appendChild(el('line', { x1: MARGIN.left, x2: s.width - MARGIN.right, y1: py, y2: py, class: Math.abs(y) < 1e-9 ? 'ib-plot-zero' : 'ib-plot-grid' }));
      const t = el('text', { x: MARGIN.left - 5, y: py + 4, 'text-anchor': 'end' });
      t.textContent = formatTick(y, digits);
      lane.axes.appendChild(t);
    }
    const xStep = niceStep(this.frames / 8);
    for (let f = 0; f < this.frames; f += xStep) {
      const px = s.x(f);
      lane.axes.appendChild(el('line', { x1: px, x2: px, y1: MARGIN.top, y2: s.height - MARGIN.bottom, class: 'ib-plot-grid' }));
    }
  }

  private drawTimeAxis(): void {
    const s = this.timeScale;
    s.frames = this.frames;
    this.timeAxis.replaceChildren();
    if (s.width === 0) return;
    const xStep = niceStep(this.frames / 8);
    for (let f = 0; f < this.frames; f += xStep) {
      const t = el('text', { x: s.x(f), y: 13, 'text-anchor': 'middle' });
      t.textContent = String(f);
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
    const ch = lane.channel;
    let h = 0;
    lane.keys.forEach((k, j) => {
      const x0 = s.x(k.frame);
      const y0 = s.y(k.value);
      const p = lane.points[j];
      if (p) {
        this.place(p, x0, y0);
        const described = `${k.frame},${k.value}`;
        if (p.labelled !== described && (!this.dragging || p.labelled === '')) {
          p.labelled = described;
          p.hit.setAttribute('aria-label', fill(this.options.keyText ?? this.strings.key, { channel: ch.label, frame: k.frame, value: `${formatNumber(k.value, ch.digits, '')}${ch.unit ?? ''}` }));
        }
      }
      for (const side of ['in', 'out'] as const) {
        const off = side === 'in' ? k.handleIn : k.handleOut;
        if (!off) continue;
        const hp = lane.handles[h++];
        if (!hp) continue;
        // Keep the point-key line correct when only the key moved (the handle's own key changes too).
        hp.shown = '';
        this.place(hp, s.x(k.frame + off[0]), s.y(k.value + off[1]), x0, y0);
        if (!hp.hit.hasAttribute('aria-label')) hp.hit.setAttribute('aria-label', fill(side === 'in' ? this.strings.handleIn : this.strings.handleOut, { channel: ch.label, frame: k.frame }));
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

  dispose(): void {
    this.ro.disconnect();
    if (this.dragId !== null) {
      this.dragId = null;
      gestureEnded();
    }
    this.element.remove();
  }
}

let GRAPH_IDS = 0;

/** Exposed for tests: the lanes' margins (px). */
export const GRAPH_MARGIN = MARGIN;
export const GRAPH_AXIS_HEIGHT = AXIS;
