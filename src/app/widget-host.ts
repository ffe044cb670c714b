import { Scope } from '../render/scope';
import { WIDGET_ERROR_EVENT, type Stage } from '../render/stage';
import type { Theme } from '../render/theme';
import { titleOf, type WidgetEntry } from '../widgets/registry';
import type { WidgetInstance, WidgetModule } from '../widgets/types';
import type { Lang } from '../ui/i18n';
import type { ActionName } from '../ui/shortcuts';
import { seededRandom } from '../core/random';
import { parsePatch, parseState, serializeState, type Schema } from '../widgets/schema';
import { APP_STRINGS } from './strings';
import { embedUrl, isSyncName, PAGE_PARAMS, paramNames, readParam, writeWidgetParams } from './url';
import { fill, pick } from '../ui/i18n';
import { afterGesture, inGesture } from '../ui/interaction';
import { download, figureView, viewPng, viewSvg } from './export';
import { startAutoplay } from '../ui/playback';
import type { SyncTarget } from './sync';
import { Store } from '../ui/store';
import { History, editAs, unrecorded } from '../ui/history';
import { LiveRegion } from '../ui/announce';
import { keyboardScrollers } from '../ui/scroll-focus';

/** Four corner brackets (SVG, so no font needs the glyph). */
function fullscreenIcon(): SVGSVGElement {
  const ns = 'http://www.w3.org/2000/svg';
  const svg = document.createElementNS(ns, 'svg');
  svg.setAttribute('viewBox', '0 0 16 16');
  svg.setAttribute('width', '1em');
  svg.setAttribute('height', '1em');
  svg.setAttribute('aria-hidden', 'true');
  const path = document.createElementNS(ns, 'path');
  path.setAttribute('d', 'M1 5V1h4M11 1h4v4M15 11v4h-4M5 15H1v-4');
  path.setAttribute('fill', 'none');
  path.setAttribute('stroke', 'currentColor');
  path.setAttribute('stroke-width', '2');
  svg.appendChild(path);
  return svg;
}

function errorMessage(err: unknown): string {
  return (err instanceof Error ? err.message : String(err)).slice(0, 300);
}

/** The address bar follows the state once it has been still this long. */
const URL_QUIET_MS = 250;
/** The figure's description follows the state once it has been still this long (and no drag is under way). */
const DESCRIBE_QUIET_MS = 300;
let DESCRIPTION_IDS = 0;

export interface HostOptions {
  readonly stage: Stage;
  readonly theme: Theme;
  /** The widget fills the window (embed and present mode): full-size layout, wheel zoom without modifier. */
  readonly embed: boolean;
  /**
   * URL parameters are `<id>.<field>` (the lecture page and present mode share one address bar for many
   * widgets) rather than plain `<field>` (embed mode). Default: not embed.
   */
  readonly namespaced?: boolean;
  readonly testMode: boolean;
  readonly lang: Lang;
  readonly reducedMotion: boolean;
}

/**
 * The app side of one widget on the page: its frame (notice, body, link button), loading its module,
 * reading its state from the URL, writing it back on change, and remounting (theme change).
 */
export class WidgetHost implements SyncTarget {
  readonly frame: HTMLElement;
  readonly body: HTMLElement;
  private readonly notice: HTMLElement;
  private readonly linkOut: HTMLInputElement;
  private readonly svgButton: HTMLButtonElement;
  private module: WidgetModule | null = null;
  private loading: Promise<void> | null = null;
  private instance: WidgetInstance | null = null;
  /** Owns everything the mounted instance created; disposed on unmount. */
  private scope: Scope | null = null;
  private writeTimer = 0;
  private lastChange = 0;
  private readonly problems: { url: string[]; widget: string[] } = { url: [], widget: [] };
  private readonly s: (typeof APP_STRINGS)['en'];
  private options: HostOptions;
  /** The state a failed widget restarts from (null while it runs). */
  private failedState: Record<string, unknown> | null = null;
  /** The mounted widget's state (null while nothing is mounted); created here from the schema and the URL. */
  private store: Store<Record<string, unknown>> | null = null;
  /** Undo and redo, for the page's life: a remount attaches its new store to the same history. */
  readonly history = new History();
  /** The state the widget was first opened with: what Reset goes back to. */
  private openedState: Record<string, unknown> | null = null;
  private readonly undoButton: HTMLButtonElement;
  private readonly redoButton: HTMLButtonElement;
  /**
   * Task mode (src/app/task-mode.ts): asked before the first mount, given which fields the link sets; its
   * patch fills the others (a task's start state), its sentences join the notice, `started` runs after the mount.
   */
  prepare: ((inLink: (field: string) => boolean) => Promise<{ patch: Record<string, unknown>; problems: string[]; started?: () => void }>) | null = null;
  /** Told after every mount and on every change the widget reports (the window sync, src/app/sync.ts). */
  private readonly observers = new Set<(event: 'mounted' | 'changed') => void>();
  /** The widget's one polite live region (ctx.announce; handles and StepPlayers find it from their element). */
  readonly live: LiveRegion;
  /** The main view's accessible description: the module's `describe` of the current state (visually hidden). */
  private readonly descriptionEl: HTMLElement;
  private describeTimer = 0;
  private lastDescribeChange = 0;

  constructor(
    readonly entry: WidgetEntry,
    parent: HTMLElement,
    options: HostOptions,
  ) {
    this.options = options;
    this.s = pick(options.lang, APP_STRINGS);
    const frame = document.createElement('section');
    frame.className = 'ib-widget';
    frame.dataset.widget = entry.id;
    frame.setAttribute('aria-label', titleOf(entry, options.lang));
    frame.setAttribute('aria-description', entry.strings[options.lang].description);
    this.notice = document.createElement('div');
    this.notice.className = 'ib-notice';
    this.notice.setAttribute('role', 'status');
    this.notice.hidden = true;
    this.body = document.createElement('div');
    this.body.className = 'ib-widget-body';
    const bar = document.createElement('div');
    bar.className = 'ib-widget-bar';
    const copy = document.createElement('button');
    copy.type = 'button';
    copy.className = 'ib-button ib-copy-link';
    copy.textContent = options.embed ? this.s.copyLink : this.s.copyEmbedLink;
    // Named by what it shows (WCAG 2.5.3); the sentence with the widget's title is the tooltip and description.
    copy.title = fill(this.s.copyLabel, { title: titleOf(entry, options.lang) });
    this.linkOut = document.createElement('input');
    this.linkOut.className = 'ib-link-out';
    this.linkOut.readOnly = true;
    this.linkOut.hidden = true;
    this.linkOut.setAttribute('aria-label', this.s.linkLabel);
    copy.addEventListener('click', () => void this.copyText(this.link()));
    bar.appendChild(copy);
    if (!options.embed) {
      const embed = document.createElement('button');
      embed.type = 'button';
      embed.className = 'ib-button ib-embed-snippet';
      embed.textContent = this.s.embed;
      embed.title = fill(this.s.embedLabel, { title: titleOf(entry, options.lang) });
      embed.addEventListener('click', () => void this.copyText(this.iframeSnippet()));
      bar.appendChild(embed);
    }
    const full = document.createElement('button');
    full.type = 'button';
    full.className = 'ib-button ib-fullscreen';
    // In embed mode the bar shares the top row with the widget's controls: an icon is enough there.
    if (options.embed) full.appendChild(fullscreenIcon());
    else full.textContent = this.s.fullscreen;
    full.title = fill(this.s.fullscreenLabel, { title: titleOf(entry, options.lang) });
    // The icon alone (embed mode) has no text to name it.
    if (options.embed) full.setAttribute('aria-label', this.s.fullscreen);
    full.addEventListener('click', () => void this.toggleFullscreen());
    // Handout exports of the figure: PNG at 2×, SVG of the first 2D view (hidden when the widget has none).
    const png = document.createElement('button');
    png.type = 'button';
    png.className = 'ib-button ib-export ib-export-png';
    png.textContent = options.embed ? 'PNG' : this.s.exportPng;
    png.title = fill(this.s.exportPngLabel, { title: titleOf(entry, options.lang) });
    if (options.embed) png.setAttribute('aria-label', this.s.exportPng);
    png.addEventListener('click', () => void this.exportPng());
    this.svgButton = document.createElement('button');
    this.svgButton.type = 'button';
    this.svgButton.className = 'ib-button ib-export ib-export-svg';
    this.svgButton.textContent = options.embed ? 'SVG' : this.s.exportSvg;
    this.svgButton.title = fill(this.s.exportSvgLabel, { title: titleOf(entry, options.lang) });
    if (options.embed) this.svgButton.setAttribute('aria-label', this.s.exportSvg);
    this.svgButton.addEventListener('click', () => this.exportSvg());
    this.undoButton = this.historyButton(this.s.undo, this.s.undoLabel, 'ib-undo', () => this.undo());
    this.redoButton = this.historyButton(this.s.redo, this.s.redoLabel, 'ib-redo', () => this.redo());
    bar.prepend(this.undoButton, this.redoButton);
    this.history.onChange(() => this.refreshHistoryButtons());
    this.refreshHistoryButtons();
    bar.append(png, this.svgButton, full, this.linkOut);
    frame.classList.add('ib-widget-pending');
    frame.append(this.notice, this.body, bar);
    this.descriptionEl = document.createElement('p');
    this.descriptionEl.className = 'ib-visually-hidden ib-figure-description';
    this.descriptionEl.id = `ib-figure-description-${DESCRIPTION_IDS++}`;
    frame.appendChild(this.descriptionEl);
    this.live = new LiveRegion(frame);
    parent.appendChild(frame);
    this.frame = frame;
    // The widget's boundary: a view whose drawing threw, or an event handler inside the frame that threw
    // (src/app/main.ts attributes those), stops this widget only.
    frame.addEventListener(WIDGET_ERROR_EVENT, (e) => this.fail((e as CustomEvent).detail));
  }

  private historyButton(text: string, label: string, className: string, onClick: () => void): HTMLButtonElement {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = `ib-button ib-history ${className}`;
    b.textContent = text;
    b.title = fill(label, { title: titleOf(this.entry, this.options.lang) });
    b.addEventListener('click', onClick);
    return b;
  }

  private refreshHistoryButtons(): void {
    const undo = !this.history.canUndo;
    const redo = !this.history.canRedo;
    if (this.undoButton.disabled !== undo) this.undoButton.disabled = undo;
    if (this.redoButton.disabled !== redo) this.redoButton.disabled = redo;
  }

  /** Undo the widget's last recorded change (Ctrl+Z, the Undo button, `inbetween:undo`). */
  undo(): boolean {
    return this.guard(false, () => this.history.undo());
  }

  /** Redo what was undone last (Ctrl+Shift+Z, Ctrl+Y, the Redo button, `inbetween:redo`). */
  redo(): boolean {
    return this.guard(false, () => this.history.redo());
  }

  /** Back to the state the widget was opened with: one undo step. */
  reset(): void {
    const opened = this.openedState;
    if (!opened || !this.store) return;
    const store = this.store;
    this.guard(undefined, () => editAs('reset', () => store.set(opened)));
  }

  /** Parameter prefix: none in embed mode (one widget per page), `<id>.` on the lecture page. */
  private get prefix(): string {
    return (this.options.namespaced ?? !this.options.embed) ? `${this.entry.id}.` : '';
  }

  /** The widget's state schema, once its code has loaded (tests build hostile and degenerate input from it). */
  get schema(): Schema | null {
    return this.module?.schema ?? null;
  }

  get mounted(): boolean {
    return this.instance !== null;
  }

  /**
   * Load the widget's code and mount it (once, however often it is asked for). `pace`, when given, is
   * awaited between the pieces of the first mount (the widget's mount, its parts' first drawing): the lecture
   * page mounts ahead of the scroll in pieces that leave the main thread free in between.
   */
  load(pace?: () => Promise<void>): Promise<void> {
    this.loading ??= (async () => {
      try {
        this.module = await this.entry.load();
        const { state, problems } = this.stateFromUrl(this.module);
        const prepared = this.prepare ? await this.prepare((field) => readParam(this.prefix + field) !== null) : null;
        if (prepared) {
          Object.assign(state, prepared.patch);
          problems.push(...prepared.problems);
        }
        if (pace) await pace();
        const rest = this.mountParts(state);
        if (pace && rest) await pace();
        rest?.();
        this.svgButton.hidden = !figureView(this.options.stage, this.body, '2d');
        this.showProblems(problems);
        if (this.instance) prepared?.started?.();
        // `autoplay=1` in a slide's link starts the widget playing, unless the viewer prefers reduced motion.
        if (this.options.embed && readParam('autoplay') === '1') startAutoplay(() => this.action('play'), this.options.reducedMotion);
      } catch (err) {
        this.showFailure(err);
      } finally {
        this.frame.classList.remove('ib-widget-pending');
      }
    })();
    return this.loading;
  }

  private mountWith(state: Record<string, unknown>): void {
    this.mountParts(state)?.();
  }

  /** Mount the widget; returns the rest (its parts' first drawing), or null when there is nothing more to do. */
  private mountParts(state: Record<string, unknown>): (() => void) | null {
    const module = this.module;
    if (!module) return null;
    const scope = new Scope();
    this.scope = scope;
    this.openedState ??= state;
    const store = new Store<Record<string, unknown>>(state, module.normalize as never);
    this.store = store;
    // The widget's watchers hold its parts: a store kept by anything after the unmount must not keep them.
    scope.onDispose(() => store.clear());
    scope.onDispose(this.history.attach(store as Store<object>));
    scope.onDispose(
      store.subscribe(() => {
        this.scheduleWrite();
        this.scheduleDescribe();
        this.emit('changed');
      }),
    );
    try {
      this.instance = module.mount(this.body, {
        store: store as never,
        reset: () => this.reset(),
        stage: this.options.stage,
        theme: this.options.theme,
        scope,
        lang: this.options.lang,
        embed: this.options.embed,
        testMode: this.options.testMode,
        reducedMotion: this.options.reducedMotion,
        random: this.options.testMode ? seededRandom(1) : Math.random,
        notify: (problems) => this.showProblems(problems, 'widget'),
        announce: (text) => this.live.announce(text),
      });
    } catch (err) {
      this.disposeScope();
      this.showFailure(err);
      return null;
    }
    // Parts that scroll already take the focus now: on the lecture page the rest comes a few tasks later
    // (a paced mount), and a box that scrolls must never be out of the keyboard's reach meanwhile.
    const scrollersAtMount = keyboardScrollers(this.body);
    scope.onDispose(scrollersAtMount);
    return () => {
      // Unmounted or failed meanwhile (a paced first mount).
      if (this.scope !== scope) return;
      try {
        // Every part's first drawing, now that all of them exist; settings it corrects are not undo steps.
        unrecorded(() => store.start());
        // Parts that scroll (a wide formula, a code listing) take the focus while their content overflows:
        // looked for again (the first drawing may add some), in place of those found at the mount.
        scrollersAtMount();
        scope.onDispose(keyboardScrollers(this.body));
        // Views follow the theme's background (the dark scheme), also where a widget left the default white.
        // … and a 3D view that framed its figure at a layout before the watchers placed its parts (a paced mount) frames it again.
        for (const view of this.options.stage.viewsWithin(this.body)) {
          view.background.set(this.options.theme.background);
          view.refitFigure();
        }
        figureView(this.options.stage, this.body)?.element.setAttribute('aria-describedby', this.descriptionEl.id);
        this.writeDescription();
        this.options.stage.requestRender();
      } catch (err) {
        this.disposeScope();
        this.showFailure(err);
      }
      if (this.instance && this.scope === scope) this.emit('mounted');
    };
  }

  private disposeScope(): void {
    const scope = this.scope;
    this.scope = null;
    try {
      scope?.dispose();
    } catch (err) {
      console.error(err);
    }
  }

  private showFailure(err: unknown, template: string = this.s.couldNotStart, restart?: () => void): void {
    const p = document.createElement('p');
    p.className = 'ib-error';
    p.setAttribute('role', 'alert');
    p.textContent = fill(template, { message: errorMessage(err) });
    if (restart) {
      const again = document.createElement('button');
      again.type = 'button';
      again.className = 'ib-button ib-restart';
      again.textContent = this.s.restart;
      again.addEventListener('click', restart);
      p.append(' ', again);
    }
    this.body.replaceChildren(p);
    console.error(err);
  }

  /** Whether the widget stopped after an error at run time (its frame shows the failure). */
  get failed(): boolean {
    return this.failedState !== null;
  }

  /**
   * Stop this widget after an error at run time: release what it holds, say so in its frame with a
   * Restart button (which mounts it again from the last state it reported), leave every other widget be.
   */
  fail(err: unknown): void {
    if (this.failedState) return;
    let state: Record<string, unknown> | null = null;
    try {
      state = this.instance ? { ...this.currentState() } : null;
    } catch {
      state = null;
    }
    const restartWith = state ?? (this.module ? this.stateFromUrl(this.module).state : {});
    this.failedState = restartWith;
    try {
      this.unmount();
    } catch (disposeError) {
      console.error(disposeError);
    }
    this.showFailure(err, this.s.stopped, () => {
      this.failedState = null;
      this.body.replaceChildren();
      this.mountWith(restartWith);
    });
  }

  /** Run a call into the widget; an exception stops the widget (not the caller) and gives `fallback`. */
  private guard<T>(fallback: T, fn: () => T): T {
    try {
      return fn();
    } catch (err) {
      this.fail(err);
      return fallback;
    }
  }

  /**
   * The notice above the widget: what the link had wrong (source 'url') and what the widget refused
   * (source 'widget'), each replaced independently; hidden when both are empty.
   */
  showProblems(problems: readonly string[], source: 'url' | 'widget' = 'url'): void {
    this.problems[source] = [...problems];
    const { url, widget } = this.problems;
    if (url.length === 0 && widget.length === 0) {
      this.notice.hidden = true;
      return;
    }
    const parts: Node[] = [];
    if (url.length) {
      const title = document.createElement('strong');
      title.textContent = `${this.s.notUnderstood} `;
      const list = document.createElement('span');
      list.textContent = url.join(' ');
      parts.push(title, list);
    }
    if (widget.length) {
      const list = document.createElement('span');
      list.className = 'ib-notice-widget';
      list.textContent = widget.join(' ');
      parts.push(list);
    }
    const close = document.createElement('button');
    close.type = 'button';
    close.className = 'ib-notice-close';
    close.textContent = '×';
    close.setAttribute('aria-label', this.s.dismiss);
    close.addEventListener('click', () => {
      this.notice.hidden = true;
    });
    this.notice.replaceChildren(...parts, close);
    this.notice.hidden = false;
  }

  private params(): Array<[string, string]> {
    if (!this.instance || !this.module) return [];
    return serializeState(this.module.schema, this.currentState() as never);
  }

  /** The widget's state: the host's store's. */
  private currentState(): Record<string, unknown> {
    return this.store?.state ?? {};
  }

  private patchState(patch: Record<string, unknown>): void {
    this.store?.set(patch);
  }

  private scheduleWrite(): void {
    // URL writes wait until the state has been still for a moment: history.replaceState costs ~10 ms in
    // Chromium (measured during a drag), so writing while a point moves would double the cost of the drag.
    // One timer, re-armed only when it fires early (no timer churn per pointer move).
    // During a drag it waits for the drag's end.
    this.lastChange = performance.now();
    if (this.writeTimer) return;
    const wait = (ms: number) => {
      this.writeTimer = window.setTimeout(() => {
        const quiet = performance.now() - this.lastChange;
        if (quiet < URL_QUIET_MS) wait(URL_QUIET_MS - quiet);
        else if (inGesture()) afterGesture(() => wait(URL_QUIET_MS));
        else {
          this.writeTimer = 0;
          this.writeUrl();
        }
      }, ms);
    };
    wait(URL_QUIET_MS);
  }

  /**
   * The figure's description in words: the module's `describe` of the current state, or the static
   * description of the entry strings when the widget has none (or is not mounted).
   */
  figureDescription(): string {
    const fallback = this.entry.strings[this.options.lang].description;
    const describe = this.module?.describe;
    if (!describe || !this.store) return fallback;
    // A description that cannot be made (a degenerate state the figure itself survives) is no reason to stop
    // the widget: the static description stands in.
    try {
      return describe(this.store.state as never, this.options.lang) || fallback;
    } catch {
      return fallback;
    }
  }

  /** Follow the state in the figure's description once it is still (one timer; after a drag's end). */
  private scheduleDescribe(): void {
    this.lastDescribeChange = performance.now();
    if (this.describeTimer) return;
    const wait = (ms: number) => {
      this.describeTimer = window.setTimeout(() => {
        const quiet = performance.now() - this.lastDescribeChange;
        if (quiet < DESCRIBE_QUIET_MS) wait(DESCRIBE_QUIET_MS - quiet);
        else if (inGesture()) afterGesture(() => wait(0));
        else {
          this.describeTimer = 0;
          this.writeDescription();
        }
      }, ms);
    };
    wait(DESCRIBE_QUIET_MS);
  }

  /** Write the figure's description now (only when it changed: a text change costs a layout). */
  private writeDescription(): void {
    if (this.describeTimer) {
      clearTimeout(this.describeTimer);
      this.describeTimer = 0;
    }
    if (!this.store) return;
    const text = this.figureDescription();
    if (this.descriptionEl.textContent !== text) this.descriptionEl.textContent = text;
  }

  /** Write the state to the address bar now. */
  writeUrl(): void {
    if (this.writeTimer) {
      clearTimeout(this.writeTimer);
      this.writeTimer = 0;
    }
    writeWidgetParams(this.prefix, this.params());
  }

  /** The link that reproduces this widget's current configuration on its own. */
  link(): string {
    return embedUrl(this.entry.id, this.params());
  }

  /** The iframe that shows this configuration in a slide (the lecture page's Embed button copies it). */
  iframeSnippet(): string {
    const title = titleOf(this.entry, this.options.lang).replace(/[<>&"]/g, '');
    return `<iframe src="${this.link().replace(/"/g, '%22')}" width="1280" height="720" style="border:0" allow="fullscreen; clipboard-write" title="${title}"></iframe>`;
  }

  private async exportPng(): Promise<void> {
    const view = figureView(this.options.stage, this.body);
    if (!view) return;
    try {
      download(`${this.entry.id}.png`, await viewPng(this.options.stage, view));
    } catch (err) {
      this.showProblems([fill(this.s.exportFailed, { message: err instanceof Error ? err.message : String(err) })], 'widget');
    }
  }

  private async exportSvg(): Promise<void> {
    const view = figureView(this.options.stage, this.body, '2d');
    if (!view) return;
    try {
      download(`${this.entry.id}.svg`, new Blob([await viewSvg(view)], { type: 'image/svg+xml' }));
    } catch (err) {
      this.showProblems([fill(this.s.exportFailed, { message: err instanceof Error ? err.message : String(err) })], 'widget');
    }
  }

  private async toggleFullscreen(): Promise<void> {
    try {
      if (document.fullscreenElement) await document.exitFullscreen();
      else await this.frame.requestFullscreen();
    } catch {
      // Not allowed here (an iframe without allow="fullscreen"): the button simply does nothing.
    }
  }

  private async copyText(text: string): Promise<void> {
    this.writeUrl();
    const url = text;
    this.linkOut.value = url;
    this.linkOut.hidden = false;
    this.linkOut.select();
    try {
      await navigator.clipboard.writeText(url);
      this.linkOut.title = this.s.copied;
    } catch {
      this.linkOut.title = this.s.selectToCopy;
    }
  }

  action(name: ActionName): boolean {
    if (!this.instance) return false;
    if (name === 'undo') return this.undo();
    if (name === 'redo') return this.redo();
    // Reset is the host's, the same everywhere: back to the state the widget was opened with.
    if (name === 'resetState') {
      this.reset();
      return true;
    }
    const fn = this.instance?.actions?.[name];
    if (!fn) return false;
    return this.guard(false, () => {
      fn();
      return true;
    });
  }

  /** The widget's construction steps (current, count), when it has a StepPlayer. */
  steps(): { current: number; count: number } | null {
    return this.guard(null, () => this.instance?.actions?.steps?.() ?? null);
  }

  /** The deck's `goto`: a step or a parameter value, when the widget has one. */
  goto(target: number): boolean {
    const fn = this.instance?.actions?.goto;
    if (!fn) return false;
    return this.guard(false, () => {
      fn(target);
      return true;
    });
  }

  /**
   * Apply settings given as parameter text (a slide deck's setState): validated by the widget's schema;
   * refused ones are named in the notice, the rest applied. Returns whether anything was applied.
   */
  applyParams(raw: ReadonlyMap<string, string>, report = true): boolean {
    if (!this.instance || !this.module) return false;
    const { patch, problems } = parsePatch(this.module.schema, raw, this.options.lang);
    if (report) this.showProblems(problems, 'widget');
    if (Object.keys(patch).length === 0) return false;
    return this.guard(false, () => {
      this.patchState(patch);
      return true;
    });
  }

  /** The page's language. */
  get lang(): Lang {
    return this.options.lang;
  }

  /** The widget's id (SyncTarget). */
  get id(): string {
    return this.entry.id;
  }

  /** SyncTarget: the state as parameter text (what Copy link writes), null while nothing is mounted. */
  syncParams(): Array<[string, string]> | null {
    return this.instance ? this.guard(null, () => this.params()) : null;
  }

  /** SyncTarget: a peer window's fields, checked by the schema like a deck's setState; refusals dropped quietly. */
  applySyncParams(params: ReadonlyMap<string, string>): void {
    this.applyParams(params, false);
  }

  /** SyncTarget: listen for mounts and reported changes; returns the unsubscribe. */
  observe(listener: (event: 'mounted' | 'changed') => void): () => void {
    this.observers.add(listener);
    return () => this.observers.delete(listener);
  }

  private emit(event: 'mounted' | 'changed'): void {
    for (const fn of this.observers) fn(event);
  }

  /** Test mode: the widget's probe values (sampled curves, poses), or null. */
  probe(): Record<string, unknown> | null {
    return this.guard(null, () => this.instance?.probe?.() ?? null);
  }

  getState(): Record<string, unknown> | null {
    return this.guard(null, () => (this.instance ? { ...this.currentState() } : null));
  }

  setState(patch: Record<string, unknown>): void {
    this.guard(undefined, () => this.instance && this.patchState(patch));
  }

  /** Dispose and mount again with the same state (e.g. after a theme change). */
  remount(options: Partial<HostOptions> = {}): void {
    const state = this.getState();
    this.unmount();
    this.options = { ...this.options, ...options };
    if (state) this.mountWith(state);
  }

  unmount(): void {
    try {
      this.instance?.dispose?.();
    } finally {
      this.instance = null;
      this.store = null;
      this.disposeScope();
    }
  }

  /** Mount again after unmount, from the URL state. */
  mountFromUrl(): void {
    if (!this.module || this.instance) return;
    this.mountWith(this.stateFromUrl(this.module).state);
  }

  /** The state from the address, with a sentence for every value refused and every parameter ignored. */
  private stateFromUrl(module: WidgetModule) {
    const result = parseState(module.schema, (k) => readParam(this.prefix + k), this.options.lang);
    result.problems.push(...(module.linkProblems?.(result.state as never, this.options.lang) ?? []));
    const prefix = this.prefix;
    const known = (name: string) => Object.prototype.hasOwnProperty.call(module.schema, name);
    for (const key of paramNames()) {
      const field = prefix ? (key.startsWith(prefix) ? key.slice(prefix.length) : null) : PAGE_PARAMS.has(key) ? null : key;
      if (field !== null && !known(field)) result.problems.push(fill(this.s.unknownParam, { name: key.slice(0, 40) }));
    }
    const sync = readParam('sync');
    if (sync !== null && !isSyncName(sync)) result.problems.push(fill(this.s.badSyncName, { name: sync.slice(0, 40) }));
    return result;
  }
}
