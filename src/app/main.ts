import './style.css';
import './theme-dark.css';
import { nonFiniteAttributes } from '../render/finite-check';
import { sharedStage, type Stage } from '../render/stage';
import { themeByName, type Theme } from '../render/theme';
import { darkTheme } from '../render/theme-dark';
import { appendRichText } from '../ui/controls';
import { fill, isLang, pick, type Lang } from '../ui/i18n';
import { actionForKey, createHelpOverlay, type ActionName } from '../ui/shortcuts';
import { auditTypeset, loadFormulaFaces, typesetReport } from '../ui/tex';
import { expectTypeset } from '../ui/typeset-table';
import { titleOf, widgetById, widgets } from '../widgets/registry';
import { loadTypeset } from '../widgets/typeset';
import { connectDeck } from './deck-bridge';
import { attributeInputErrors } from './error-boundary';
import { installPrint } from './print-hooks';
import { APP_STRINGS } from './strings';
import { isSyncName, readParam } from './url';
import type { WidgetSync } from './sync';
import { WidgetHost, type HostOptions } from './widget-host';

const embedId = readParam('embed');
const testMode = readParam('test') === '1';
const lang = chooseLang();
const reducedMotion = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;

/** `?lang=pl` (remembered for later visits), else the remembered choice, else English. */
function chooseLang(): Lang {
  const asked = readParam('lang');
  let stored: string | null = null;
  try {
    if (isLang(asked)) localStorage.setItem('inbetween.lang', asked);
    stored = localStorage.getItem('inbetween.lang');
  } catch {
    // Storage can be blocked (file://, privacy settings): the parameter alone still works.
  }
  return isLang(asked) ? asked : isLang(stored) ? stored : 'en';
}
type Scheme = 'light' | 'dark';
/** `?scheme=dark` / `?scheme=light` (remembered for later visits), else the remembered choice, else light. */
function chooseScheme(): Scheme {
  const asked = readParam('scheme');
  const valid = (x: string | null): x is Scheme => x === 'light' || x === 'dark';
  let stored: string | null = null;
  try {
    if (valid(asked)) localStorage.setItem('inbetween.scheme', asked);
    stored = localStorage.getItem('inbetween.scheme');
  } catch {
    // Storage blocked: the parameter alone still works.
  }
  return valid(asked) ? asked : valid(stored) ? stored : 'light';
}
/** `?print` (the handout) is always light: paper. */
const handout = readParam('print') !== null && embedId === null && readParam('present') === null;
let scheme: Scheme = handout ? 'light' : chooseScheme();
const themeFor = (name: string | null) => (scheme === 'dark' ? darkTheme(themeByName(name)) : themeByName(name));
let theme: Theme = themeFor(readParam('theme'));
const hosts: WidgetHost[] = [];
let activeHost: WidgetHost | null = null;
let presentation: { current(): WidgetHost | null } | null = null;
/** `?sync=<name>`: each widget kept identical with the same widget in other windows (src/app/sync.ts). */
const syncs = new Map<WidgetHost, WidgetSync>();
function syncHost(host: WidgetHost): void {
  const name = readParam('sync');
  if (!isSyncName(name)) return;
  // Loaded only when asked for (the embed's entry stays within its budget); a widget mounted meanwhile
  // says hello as soon as its sync starts.
  void import('./sync').then(({ startSync }) => {
    const sync = startSync(host, name);
    if (sync) syncs.set(host, sync);
  });
}

/** Every mounted host: the page's, or present mode's current one. */
function allHosts(): WidgetHost[] {
  const current = presentation?.current();
  return current ? [...hosts, current] : hosts;
}

const hostById = (id: string) => allHosts().find((h) => h.entry.id === id) ?? null;

function applyThemeClass(): void {
  document.documentElement.dataset.theme = theme.name;
  document.documentElement.dataset.scheme = scheme;
  document.getElementById('scheme-button')?.setAttribute('aria-pressed', String(scheme === 'dark'));
  document.documentElement.lang = lang;
}

function startEmbed(stage: Stage, id: string): void {
  document.body.classList.add('ib-embed');
  const root = document.getElementById('app')!;
  root.replaceChildren();
  const entry = widgetById(id, testMode);
  if (!entry) {
    const p = document.createElement('div');
    p.className = 'ib-notice';
    p.setAttribute('role', 'status');
    p.append(fill(pick(lang, APP_STRINGS).noSuchWidget, { id: id.slice(0, 40) }));
    widgets(testMode).forEach((w, i) => {
      const a = document.createElement('a');
      a.href = `?embed=${w.id}`;
      a.textContent = w.id;
      p.append(i ? ', ' : '', a);
    });
    root.appendChild(p);
    return;
  }
  document.title = `${titleOf(entry, lang)} — Inbetween`;
  const host = new WidgetHost(entry, root, hostOptions(stage, true));
  // Task mode (`&task=<id>`): its code and the widget's tasks load alongside the widget, only when asked for.
  const task = readParam('task');
  if (task !== null) {
    const mode = import('./task-mode');
    host.prepare = (inLink) => mode.then((m) => m.openTask(host, task, inLink, reducedMotion));
  }
  connectDeck(host, stage, readParam('origin'));
  syncHost(host);
  hosts.push(host);
  activeHost = host;
  void host.load();
}

// The lecture page and present mode are loaded only where they are shown: an embed (a slide) never runs them.
/** How long the lecture page waits for its formulas' faces before it is built without them (a slow network). */
const FACES_WAIT_MS = 1500;

/**
 * The page's own formulas (header, chapters, intros, task sheet) as the build typeset them, and the KaTeX
 * faces they use: fetched at start, off an embed; resolves when both are in (the faces: at most FACES_WAIT_MS).
 */
function pageFormulas(): Promise<unknown> {
  const faces = Promise.race([loadFormulaFaces(), new Promise<void>((resolve) => setTimeout(resolve, FACES_WAIT_MS))]);
  return Promise.all([expectTypeset(loadTypeset('page')), faces]);
}

async function startLecture(stage: Stage, formulas: Promise<unknown>): Promise<void> {
  // The page is built once its formulas and their faces are here too: arriving later, each was one layout
  // of the whole page (5,000 boxes, 100-200 ms under SwiftShader) just after its first widget drew.
  const [{ startLecturePage }, { INTRO_STRINGS }] = await Promise.all([import('./lecture-page'), import('../widgets/intro-strings'), formulas]);
  const root = document.getElementById('app')!;
  const injected = testMode ? (readParam('inject') ?? '').split(',').flatMap((id) => widgetById(id, true) ?? []) : [];
  installPrint({ stage, hosts: () => hosts, lang, theme: () => theme, lightTheme: () => themeByName(theme.name) }, handout);
  hosts.push(...startLecturePage(root, document.getElementById('toc'), stage, (st) => hostOptions(st, false), lang, injected, INTRO_STRINGS));
  // Each widget of the page syncs once it has loaded (its first mount says hello to the peers).
  for (const host of hosts) syncHost(host);
  activeHost = hosts[0] ?? null;
}

function hostOptions(stage: Stage, embed: boolean): HostOptions {
  return { stage, theme, embed, testMode, lang, reducedMotion };
}

function setTheme(name: 'default' | 'projector'): void {
  theme = themeFor(name);
  applyThemeClass();
  const url = new URL(window.location.href);
  if (name === 'default') url.searchParams.delete('theme');
  else url.searchParams.set('theme', name);
  window.history.replaceState(window.history.state, '', url);
  for (const h of hosts) if (h.mounted) h.remount({ theme });
}

/** Light or dark, for the default and the projector theme alike; in the URL and remembered. */
function setScheme(next: Scheme): void {
  scheme = next;
  try {
    localStorage.setItem('inbetween.scheme', next);
  } catch {
    // Storage blocked: the URL still carries it.
  }
  theme = themeFor(theme.name);
  applyThemeClass();
  const url = new URL(window.location.href);
  if (next === 'light') url.searchParams.delete('scheme');
  else url.searchParams.set('scheme', next);
  window.history.replaceState(window.history.state, '', url);
  for (const h of allHosts()) if (h.mounted) h.remount({ theme });
}

function runAction(action: ActionName, help: { toggle(): void }): boolean {
  if (action === 'help') {
    help.toggle();
    return true;
  }
  if (action === 'projector') {
    setTheme(theme.name === 'projector' ? 'default' : 'projector');
    return true;
  }
  return (presentation?.current() ?? activeHost)?.action(action) ?? false;
}

/** The page header in the interface language (index.html carries the English text for no-JS visitors). */
function localizeHeader(): void {
  const s = pick(lang, APP_STRINGS);
  const set = (id: string, text: string, label?: string) => {
    const el = document.getElementById(id);
    if (!el) return;
    el.replaceChildren();
    appendRichText(el, text);
    if (label) el.setAttribute('aria-label', label);
  };
  set('tagline', s.tagline);
  set('present-link', s.present, s.presentLabel);
  set('theme-button', s.projector, s.projectorLabel);
  set('help-button', s.help);
  // Named by its text "? Help" (WCAG 2.5.3); what it opens is its tooltip and description.
  document.getElementById('help-button')?.setAttribute('title', s.helpLabel);
  set('scheme-button', s.dark, s.darkLabel);
}

function start(): void {
  applyThemeClass();
  attributeInputErrors(document);
  // An embed's widget code is fetched and compiled while the WebGL context is created (a few hundred ms
  // under SwiftShader); the host's own load() later gets the same module from the browser's module map.
  if (embedId !== null) void widgetById(embedId, testMode)?.load().catch(() => undefined);
  // Off an embed the page's formulas and their faces are fetched at once (the lecture page is built once in).
  const formulas = embedId === null ? pageFormulas() : null;
  const stage = sharedStage();
  const help = createHelpOverlay(document, lang);
  localizeHeader();
  document.getElementById('help-button')?.addEventListener('click', () => help.toggle());
  document.getElementById('theme-button')?.addEventListener('click', () => runAction('projector', help));
  document.getElementById('scheme-button')?.addEventListener('click', () => setScheme(scheme === 'dark' ? 'light' : 'dark'));

  // The widget under the pointer or holding focus receives the shortcuts.
  const track = (e: Event) => {
    const frame = (e.target as Element | null)?.closest?.('.ib-widget');
    const host = hosts.find((h) => h.frame === frame);
    if (host) activeHost = host;
  };
  document.addEventListener('pointerdown', track, true);
  document.addEventListener('focusin', track, true);
  document.addEventListener('keydown', (e) => {
    const target = e.target as HTMLElement | null;
    if (target && (target.isContentEditable || ['INPUT', 'TEXTAREA', 'SELECT'].includes(target.tagName))) {
      if (!(target instanceof HTMLInputElement && (target.type === 'range' || target.type === 'checkbox'))) return;
    }
    const action = actionForKey(e);
    if (action && runAction(action, help)) e.preventDefault();
  });

  const present = readParam('present');
  if (embedId !== null) startEmbed(stage, embedId);
  else if (present !== null) {
    void import('./present').then(({ startPresentation }) => {
      presentation = startPresentation(document.getElementById('app')!, stage, (st) => hostOptions(st, true), lang, present);
    });
  } else if (readParam('tasks') !== null) {
    // The task sheet: every task by chapter with the best scores kept in this browser (its own chunk).
    void import('./task-sheet').then(({ startTaskSheet }) => startTaskSheet(document.getElementById('app')!, document.getElementById('toc'), lang));
  } else void startLecture(stage, formulas ?? Promise.resolve());

  if (testMode) {
    // A small handle for the end-to-end tests; only in test mode.
    const seenPrograms = new WeakSet<object>();
    (window as unknown as { __inbetween: unknown }).__inbetween = {
      stage,
      hosts: allHosts,
      host: hostById,
      state: (id: string) => hostById(id)?.getState() ?? null,
      probe: (id: string) => hostById(id)?.probe() ?? null,
      action: (id: string, name: ActionName) => hostById(id)?.action(name) ?? false,
      /** How many steps the widget's undo history holds. */
      undoDepth: (id: string) => hostById(id)?.history.depth ?? null,
      goto: (id: string, target: number) => hostById(id)?.goto(target) ?? false,
      memory: () => ({ ...(stage.renderer?.info.memory ?? { geometries: 0, textures: 0 }) }),
      /** Shader programs compiled since the last call (a widget mounted again compiles none: Stage.keepPrograms). */
      newPrograms: () => {
        let fresh = 0;
        for (const program of stage.renderer?.info.programs ?? []) {
          if (seenPrograms.has(program)) continue;
          seenPrograms.add(program);
          fresh++;
        }
        return fresh;
      },
      frames: () => stage.frames,
      /** Views drawn so far (a frame may draw none: the first, before any widget has mounted). */
      viewsDrawn: () => stage.viewsDrawn,
      /** Pan and zoom of the widget's views, in document order (View.viewState). */
      views: (id: string) => {
        const host = hostById(id);
        return host ? stage.viewsWithin(host.frame).map((v) => v.viewState()) : null;
      },
      /** The handle a press of `pointerType` at client (x, y) would grab, and the one selected for tap-to-place. */
      handleAt: async (x: number, y: number, pointerType: string) => (await import('../ui/handles')).handleAt(x, y, pointerType),
      selectedHandle: async () => (await import('../ui/handles')).selectedForPlacing()?.spec.name ?? null,
      renderNow: () => stage.renderNow(),
      /** Vertex buffers holding NaN or Infinity, in every view ("object.attribute[index]"). */
      nonFinite: () => {
        const found: string[] = [];
        stage.eachView((v) => found.push(...nonFiniteAttributes(v.scene)));
        return found;
      },
      failed: (id: string) => hostById(id)?.failed ?? null,
      /** Any registered widget's state schema, its code loaded without mounting it (on any page of the app). */
      loadSchema: async (id: string) => (await widgetById(id, testMode)?.load())?.schema ?? null,
      widgetIds: () => widgets(false).map((w) => w.id),
      /** The formula shapes typeset so far and the TeX that needed KaTeX (src/ui/tex.ts). */
      typeset: () => typesetReport(),
      /** The formulas copied from the build whose DOM differs from KaTeX's own typesetting (loads KaTeX). */
      typesetAudit: () => auditTypeset(),
      /** The window sync's counts for a widget (null without `?sync=`). */
      syncStats: (id: string) => {
        const host = hostById(id);
        const sync = host ? syncs.get(host) : undefined;
        return sync ? { ...sync.stats, sender: sync.sender } : null;
      },
    };
  }
}

// In a task of its own: the document first finishes loading (DOMContentLoaded and load come at once, and its first
// paint), then the WebGL context is created (a few hundred ms under SwiftShader). Started inside the module's own
// evaluation, the page stayed "loading" through all of it: the browser animated its loading indicator the whole
// time, and in headless Chromium each of those frames is read back through SwiftShader (10-60 ms each in the
// GPU process, which the context's creation and the first draw wait on). An embed's first frame came 20-300 ms
// later (median of six loads, each of eight widgets).
setTimeout(start, 0);
