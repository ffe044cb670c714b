import { EASE_PRESETS, HANDLE_TYPES, INTERPOLATIONS, formatNumber, handleTypeOf, tcbTangentsInto, trackEdit, wrapDelta, type EasePreset, type HandleType, type Interpolation, type Keyframe, type Track } from '../../core';
import type { Scope } from '../../render/scope';
import { button, setHidden } from '../../ui/controls';
import { editAs, endEdit } from '../../ui/history';
import { fill, pick, type Lang } from '../../ui/i18n';
import { renderTex } from '../../ui/tex';
import type { GraphCommand, KeyRef } from '../../ui/graph-editor';
import type { Store } from '../../ui/store';
import type { StateOf } from '../schema';
import { CHANNELS, MAX_KEYS, type schema } from './schema';
import { PANEL_STRINGS } from './lazy-strings';

/**
 * The selected key's properties, loaded when a key is first selected (an embed's JavaScript has a budget and
 * many visits only watch): the handle-type menu, the easing presets, and for a Kochanek–Bartels key its
 * three sliders with the tangents' formula and live numbers. The edits themselves are the widget's
 * (index.ts: every one is one store change, one undo step).
 */
type KeyframesState = StateOf<typeof schema>;

export interface KeyPanelOptions {
  readonly scope: Scope;
  readonly lang: Lang;
  /** Where the handle menu and the easing buttons go (inline in the key editor). */
  readonly host: HTMLElement;
  /** Where the TCB sliders and formula go (a row of their own). */
  readonly tcbHost: HTMLElement;
  readonly applyHandleType: (type: HandleType) => void;
  readonly applyEase: (preset: EasePreset) => void;
  /** The selected key's track, its index and the channel's digits (null: no key selected). */
  readonly selected: () => { readonly track: Track<number>; readonly key: number; readonly digits: number; readonly set: (track: Track<number> | null) => void } | null;
}

export class KeyPanel {
  private readonly typeSelect: HTMLSelectElement;
  private readonly tcbBox: HTMLElement;
  private readonly tcbFields: Record<'tension' | 'continuity' | 'bias', { input: HTMLInputElement; out: HTMLOutputElement }>;
  private readonly outLine: HTMLParagraphElement;
  private readonly inLine: HTMLParagraphElement;
  private readonly tcb = new Float64Array(6);
  private readonly s;

  constructor(private readonly o: KeyPanelOptions) {
    const { scope } = o;
    const s = (this.s = pick(o.lang, PANEL_STRINGS));
    const typeLabel = scope.element(o.host, 'label', 'ib-kf-handles');
    const typeSelect = (this.typeSelect = document.createElement('select'));
    typeSelect.setAttribute('aria-label', s.handlesLabel);
    for (const t of HANDLE_TYPES) typeSelect.appendChild(new Option(s[`handle.${t}`], t));
    typeLabel.append(s.handles, typeSelect);
    typeSelect.addEventListener('change', () => o.applyHandleType(typeSelect.value as HandleType));
    const easeBox = scope.element(o.host, 'span', 'ib-kf-ease');
    easeBox.append(s.ease);
    for (const preset of EASE_PRESETS) button(scope, easeBox, s[`ease.${preset}`], () => o.applyEase(preset), fill(s.easeLabel, { preset: s[`ease.${preset}`] }));

    // Kochanek–Bartels: three sliders for the selected key and the tangents' formula with its numbers.
    const tcbBox = (this.tcbBox = scope.element(o.tcbHost, 'div', 'ib-kf-tcb'));
    const slider = (name: 'tension' | 'continuity' | 'bias', letter: string) => {
      const label = scope.element(tcbBox, 'label', 'ib-kf-slider');
      const tex = document.createElement('span');
      renderTex(tex, letter);
      const input = document.createElement('input');
      input.type = 'range';
      input.min = '-1';
      input.max = '1';
      input.step = '0.05';
      input.setAttribute('aria-label', s[name]);
      const out = document.createElement('output');
      label.append(tex, input, out);
      input.addEventListener('input', () => {
        const sel = o.selected();
        const k = sel?.track.keys[sel.key];
        // One slider drag is one undo step.
        if (sel && k?.interpolation === 'tcb') editAs(`kf:tcb:${name}`, () => sel.set(trackEdit.withKey(sel.track, sel.key, { ...k, [name]: Number(input.value) })));
      });
      input.addEventListener('change', () => endEdit());
      return { input, out };
    };
    this.tcbFields = { tension: slider('tension', 'T'), continuity: slider('continuity', 'C'), bias: slider('bias', 'B') };
    const formula = scope.element(tcbBox, 'div', 'ib-kf-tcb-formula');
    formula.setAttribute('aria-label', s.tcbTitle);
    const tex = document.createElement('div');
    renderTex(tex, s.tcbTex, true);
    const numbers = document.createElement('div');
    numbers.className = 'ib-kf-tcb-numbers';
    this.outLine = document.createElement('p');
    this.inLine = document.createElement('p');
    numbers.append(this.outLine, this.inLine);
    formula.append(tex, numbers);
    this.sync();
  }

  /** Follow the selected key (the widget's watcher on the tracks and the selection calls this). */
  sync(): void {
    const sel = this.o.selected();
    const k: Keyframe<number> | undefined = sel?.track.keys[sel.key];
    if (k && this.typeSelect.value !== handleTypeOf(k)) this.typeSelect.value = handleTypeOf(k);
    setHidden(this.tcbBox, k?.interpolation !== 'tcb');
    if (!sel || k?.interpolation !== 'tcb') return;
    for (const name of ['tension', 'continuity', 'bias'] as const) {
      const v = String(k[name] ?? 0);
      const field = this.tcbFields[name];
      if (field.input.value !== v && document.activeElement !== field.input) field.input.value = v;
      const shown = formatNumber(k[name] ?? 0, 2, '');
      if (field.out.textContent !== shown) field.out.textContent = shown;
    }
    this.showNumbers(sel.track, sel.key, sel.digits);
  }

  /** The numbers of the formula for key i of a TCB track (text written only when it changes). */
  private showNumbers(t: Track<number>, i: number, digits: number): void {
    const s = this.s;
    const TCB = this.tcb;
    const keys = t.keys;
    const k = keys[i];
    const n = keys.length;
    const d = (a: number, b: number) => (t.period ? wrapDelta(b - a, t.period) : b - a);
    const dPrev = i > 0 ? d(keys[i - 1].value, k.value) : 0;
    const dNext = i + 1 < n ? d(k.value, keys[i + 1].value) : 0;
    tcbTangentsInto(TCB, k.tension ?? 0, k.continuity ?? 0, k.bias ?? 0, dPrev, dNext);
    const dtPrev = i > 0 ? k.frame - keys[i - 1].frame : n > 1 ? keys[1].frame - keys[0].frame : 1;
    const dtNext = i + 1 < n ? keys[i + 1].frame - k.frame : dtPrev;
    const f = (x: number, g = digits) => formatNumber(x, g, '');
    const line = (side: string, a: number, b: number, value: number) =>
      fill(s.tcbNumbers, { side, a: f(a, 3), b: f(b, 3), dPrev: f(dPrev), dNext: f(dNext), d: f(value), slope: f((2 * value) / (dtPrev + dtNext), 4) });
    const outText = line(s.tcbOut, TCB[2], TCB[3], TCB[1]);
    const inText = line(s.tcbIn, TCB[4], TCB[5], TCB[0]);
    if (this.outLine.textContent !== outText) this.outLine.textContent = outText;
    if (this.inLine.textContent !== inText) this.inLine.textContent = inText;
  }
}

export interface KeyCommandsOptions {
  readonly lang: Lang;
  readonly store: Store<KeyframesState>;
  readonly notify: (messages: string[]) => void;
  /** The animation's frames now. */
  readonly frames: () => number;
  /** Make these keys the graph editor's selection. */
  readonly select: (keys: KeyRef[]) => void;
  readonly channelLabel: (channel: number) => string;
  /** The widget's "a channel keeps at least one key" template ({channel}). */
  readonly lastKey: string;
  /** One edit of every key given (one store change: one undo step). */
  readonly editEach: (keys: readonly KeyRef[], fn: (t: Track<number>, i: number) => Track<number> | null) => void;
  readonly applyMode: (keys: readonly KeyRef[], mode: Interpolation) => void;
}

/** The key indices of each channel among `keys`. */
function byChannel(keys: readonly KeyRef[]): number[][] {
  const out: number[][] = CHANNELS.map(() => []);
  for (const r of keys) out[r.channel].push(r.key);
  return out;
}

/** The graph editor's commands on the selection (or the focused key): V, T, E, Delete, Ctrl+C, Ctrl+V. */
export class KeyCommands {
  private clip: Keyframe<number>[][] | null = null;
  private easeIndex = -1;
  private readonly s;

  constructor(private readonly o: KeyCommandsOptions) {
    this.s = pick(o.lang, PANEL_STRINGS);
  }

  applyHandleType(keys: readonly KeyRef[], type: HandleType): void {
    this.o.editEach(keys, (t, i) => trackEdit.setHandleType(t, i, type));
  }

  applyEase(keys: readonly KeyRef[], preset: EasePreset): void {
    const st = this.o.store.state;
    const usable = keys.filter((r) => r.key + 1 < st[CHANNELS[r.channel]].keys.length);
    this.o.notify(usable.length ? [] : [this.s.noSegment]);
    this.o.editEach(usable, (t, i) => trackEdit.applyEase(t, i, preset));
  }

  run(command: GraphCommand, keys: readonly KeyRef[], dir: 1 | -1): void {
    const { store, notify } = this.o;
    const s = this.s;
    const st = store.state;
    const first = keys[0] && st[CHANNELS[keys[0].channel]].keys[keys[0].key];
    if (command === 'handleType' && first) this.applyHandleType(keys, trackEdit.cycle(HANDLE_TYPES, handleTypeOf(first), dir));
    else if (command === 'interpolation' && first) this.o.applyMode(keys, trackEdit.cycle(INTERPOLATIONS, first.interpolation, dir));
    else if (command === 'ease' && first) {
      this.easeIndex = (((this.easeIndex + dir) % EASE_PRESETS.length) + EASE_PRESETS.length) % EASE_PRESETS.length;
      this.applyEase(keys, EASE_PRESETS[this.easeIndex]);
    } else if (command === 'delete') {
      const groups = byChannel(keys);
      const patch: Partial<KeyframesState> = {};
      const kept: string[] = [];
      CHANNELS.forEach((c, ci) => {
        if (groups[ci].length === 0) return;
        const t = trackEdit.deleteKeys(st[c], groups[ci]);
        if (t) patch[c] = t;
        else kept.push(fill(this.o.lastKey, { channel: this.o.channelLabel(ci) }));
      });
      notify(kept);
      const t = patch[st.ch as (typeof CHANNELS)[number]];
      store.set(t ? { ...patch, key: Math.min(st.key, t.keys.length - 1) } : patch);
    } else if (command === 'copy') {
      const groups = byChannel(keys);
      const base = Math.min(...keys.map((r) => st[CHANNELS[r.channel]].keys[r.key].frame));
      this.clip = CHANNELS.map((c, ci) => trackEdit.copyKeys(st[c], groups[ci], base));
    } else if (command === 'paste') {
      const clip = this.clip;
      if (!clip) {
        notify([s.pasted]);
        return;
      }
      const patch: Partial<KeyframesState> = {};
      let refused = false;
      CHANNELS.forEach((c, ci) => {
        if (clip[ci].length === 0) return;
        const t = trackEdit.pasteKeys(st[c], clip[ci], st.frame, this.o.frames(), MAX_KEYS);
        if (t) patch[c] = t;
        else refused = true;
      });
      if (refused || Object.keys(patch).length === 0) {
        notify([fill(s.pasteRoom, { frame: st.frame, max: MAX_KEYS })]);
        return;
      }
      notify([]);
      store.set(patch);
      // The pasted keys are the selection now.
      const next = store.state;
      const pasted: KeyRef[] = [];
      CHANNELS.forEach((c, channel) => {
        for (const k of clip[channel]) {
          const key = next[c].keys.findIndex((x) => x.frame === st.frame + k.frame);
          if (key >= 0) pasted.push({ channel, key });
        }
      });
      this.o.select(pasted);
    }
  }
}
