/**
 * Announcements for screen readers: one polite live region per widget (the host creates it,
 * src/app/widget-host.ts, and hands the widget `ctx.announce`). Shared parts that are not handed the context
 * (handles, the StepPlayer) find their widget's region from their own element: `announceFrom(node, text)`.
 *
 * Debounced: the region says only the last text of a burst (a held arrow key, a run of steps), once the burst
 * has been quiet for ANNOUNCE_QUIET_MS (per channel: a handle's move and the verdict it changed are both said,
 * the move first) — one timer per region, re-armed only when it fires early (no timer
 * churn per key repeat). A text equal to the one already in the region is written again after clearing it,
 * so a screen reader says it again (the same point reached twice).
 */
export const ANNOUNCE_QUIET_MS = 350;

/** The attribute on a widget's root that marks it as owning a live region (`announceFrom` looks for it). */
const ROOT_ATTR = 'data-ib-announcer';

/** Channels said before the others in one announcement. */
const FIRST = ['move', 'step'];

const regions = new WeakMap<Element, LiveRegion>();

export class LiveRegion {
  readonly element: HTMLElement;
  /** Per channel, the text to say, or a reader of it called when the burst is over (a readout read once, not per change). */
  private readonly pending = new Map<string, string | (() => string)>();
  private timer = 0;
  private lastCall = 0;

  constructor(
    private readonly root: HTMLElement,
    private readonly quietMs = ANNOUNCE_QUIET_MS,
  ) {
    const el = document.createElement('div');
    el.className = 'ib-visually-hidden ib-live';
    el.setAttribute('aria-live', 'polite');
    el.setAttribute('aria-atomic', 'true');
    root.appendChild(el);
    root.setAttribute(ROOT_ATTR, '');
    regions.set(root, this);
    this.element = el;
  }

  /**
   * Say `text` once the burst it belongs to is over: the last text of each channel wins ('move' for handles,
   * 'step' for StepPlayers, 'status' for what a widget says itself). Empty text: nothing.
   */
  announce(text: string | (() => string), channel = 'status'): void {
    if (!text) return;
    this.pending.set(channel, text);
    this.lastCall = performance.now();
    if (this.timer) return;
    const wait = (ms: number) => {
      this.timer = window.setTimeout(() => {
        const quiet = performance.now() - this.lastCall;
        if (quiet < this.quietMs) return wait(this.quietMs - quiet);
        this.timer = 0;
        this.flush();
      }, ms);
    };
    wait(this.quietMs);
  }

  /** Write the pending text now. */
  flush(): void {
    if (this.pending.size === 0) return;
    // What was done (a move, a step) before what it did (a verdict the widget reports).
    let text = '';
    const add = (said: string | (() => string)) => {
      const t = typeof said === 'function' ? said() : said;
      if (t) text += (text ? ' ' : '') + t;
    };
    for (const first of FIRST) if (this.pending.has(first)) add(this.pending.get(first)!);
    for (const [channel, said] of this.pending) if (!FIRST.includes(channel)) add(said);
    this.pending.clear();
    if (!text) return; // readouts that emptied: nothing to say
    const el = this.element;
    if (el.textContent === text) el.textContent = '';
    // A new text node (not the same node's data changed): every screen reader notices it.
    el.replaceChildren(document.createTextNode(text));
  }

  dispose(): void {
    if (this.timer) clearTimeout(this.timer);
    this.timer = 0;
    this.pending.clear();
    if (regions.get(this.root) === this) {
      regions.delete(this.root);
      this.root.removeAttribute(ROOT_ATTR);
    }
    this.element.remove();
  }
}

/** The live region of the widget `node` is in (null outside a widget, e.g. a bare test page). */
export function regionOf(node: Element): LiveRegion | null {
  const root = node.closest(`[${ROOT_ATTR}]`);
  return root ? (regions.get(root) ?? null) : null;
}

/**
 * The text a screen reader reads in `el`: its text nodes outside aria-hidden parts, and of a typeset formula
 * its MathML without the TeX annotation (KaTeX draws each formula twice: once for the eye, aria-hidden).
 */
export function spokenTextOf(el: Element): string {
  let text = '';
  const walker = document.createTreeWalker(el, NodeFilter.SHOW_TEXT);
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    const parent = n.parentElement;
    if (parent && parent !== el && parent.closest('[aria-hidden="true"], annotation') !== null) continue;
    text += n.nodeValue;
  }
  return text.replace(/\s+/g, ' ').trim();
}

/**
 * A readout on the page whose changes are said through its widget's one live region (not a live region of its
 * own): each change of `el`'s text, once the burst of changes is over (a drag says where it ended). What it
 * shows when the widget opens is not said. Returns the stop.
 */
export function sayChanges(el: HTMLElement, channel: string): () => void {
  if (typeof MutationObserver === 'undefined') return () => {};
  let opened = false;
  // Read once the burst of changes is over (the region's debounce), not at every change of a drag.
  const read = () => (el.isConnected ? spokenTextOf(el) : '');
  const observer = new MutationObserver(() => {
    if (opened && el.isConnected) announceFrom(el, read, channel);
  });
  observer.observe(el, { childList: true, characterData: true, subtree: true });
  // The first text is written while the widget mounts (its first drawing); changes after that are news.
  requestAnimationFrame(() => (opened = true));
  return () => observer.disconnect();
}

/** Announce `text` in the live region of the widget `node` belongs to (nothing outside a widget). */
export function announceFrom(node: Element, text: string | (() => string), channel?: string): void {
  regionOf(node)?.announce(text, channel);
}

const GREEK: Record<string, string> = {
  alpha: 'α', beta: 'β', gamma: 'γ', delta: 'δ', theta: 'θ', kappa: 'κ', tau: 'τ', omega: 'ω', phi: 'φ', psi: 'ψ',
  lambda: 'λ', mu: 'μ', pi: 'π', sigma: 'σ', rho: 'ρ', epsilon: 'ε', varepsilon: 'ε', Delta: 'Δ', Theta: 'Θ', Phi: 'Φ',
  cdot: '·', times: '×', to: '→', rightarrow: '→', leftarrow: '←', approx: '≈', neq: '≠', ne: '≠', le: '≤', leq: '≤',
  ge: '≥', geq: '≥', infty: '∞', circ: '°', prime: '′', ldots: '…', dots: '…', cdots: '…', pm: '±', in: '∈', deg: '°',
};
const SUPER: Record<string, string> = { '0': '⁰', '1': '¹', '2': '²', '3': '³', '4': '⁴', '5': '⁵', '6': '⁶', '7': '⁷', '8': '⁸', '9': '⁹', T: 'ᵀ' };
const ACCENT: Record<string, string> = { hat: '\u0302', vec: '\u20d7', bar: '\u0304', dot: '\u0307', tilde: '\u0303' };

/** One TeX formula as plain text for a screen reader: `\mathbf{p}_0` → p0, `\hat{T}_i` → T̂i, `\alpha` → α. */
export function texToText(tex: string): string {
  let s = tex;
  for (let i = 0; i < 4; i++) {
    s = s
      .replace(/\\[td]?frac\{([^{}]*)\}\{([^{}]*)\}/g, '$1/$2')
      .replace(/\\(hat|vec|bar|dot|tilde)\{([^{}])\}/g, (_, a: string, x: string) => x + ACCENT[a])
      .replace(/\\(hat|vec|bar|dot|tilde)\{([^{}]*)\}/g, '$2')
      .replace(/\\(?:mathbf|mathrm|mathit|boldsymbol|text|textbf|operatorname|mathcal|bm)\{([^{}]*)\}/g, '$1');
  }
  return s
    .replace(/(^|[\s(=,{])-(?=[\w\\])/g, '$1\u2212')
    .replace(/\\\\(\[[^\]]*\])?|&/g, ' ')
    .replace(/\^\{?\\circ\}?/g, '°')
    .replace(/\^\{?([0-9T])\}?/g, (_, x: string) => SUPER[x] ?? x)
    .replace(/\\(left|right|big|Big|bigl|bigr|displaystyle)\b/g, '')
    .replace(/\\([A-Za-z]+)/g, (_m: string, name: string) => GREEK[name] ?? '')
    .replace(/\\[,;:! ]/g, ' ')
    .replace(/[_{}]/g, '')
    .replace(/~/g, ' ')
    .replace(/\s+/g, ' ')
    .trim();
}

/** A strings-table text (`$…$` is TeX) as plain text: every formula through `texToText`. */
export function plainText(text: string): string {
  return text.replace(/\$([^$]*)\$/g, (_, tex: string) => texToText(tex)).replace(/\s+/g, ' ').trim();
}
