import type { Stage } from '../render/stage';
import { appendRichText } from '../ui/controls';
import { pick, type Lang } from '../ui/i18n';
import { CHAPTERS, chapterText } from '../widgets/chapters';
import type { INTRO_STRINGS } from '../widgets/intro-strings';
import { titleOf, widgets, type WidgetEntry } from '../widgets/registry';
import { practiseBlock } from './practise';
import { saidOnce } from './said-once';
import { APP_STRINGS } from './strings';
import type { HostOptions } from './widget-host';
import { WidgetHost } from './widget-host';

/**
 * The lecture page: every chapter of the lecture in order, each with its slide text and a section per
 * widget (`id="<widget id>"`: heading, a few sentences in the lecture's notation, the widget). A table of
 * contents follows the scroll position; a deep link (`#arm`) mounts that widget at once and scrolls to it.
 * Widgets mount as they come near the viewport (one shared WebGL context draws them all) and the stage
 * draws only the views on screen.
 */
export function startLecturePage(
  root: HTMLElement,
  toc: HTMLElement | null,
  stage: Stage,
  options: (stage: Stage) => HostOptions,
  lang: Lang,
  /** Test mode only: fixtures placed first in their chapters (`?inject=<id>,…`), e.g. a widget that fails. */
  extra: readonly WidgetEntry[] = [],
  /**
   * Every widget's intro (src/widgets/intro-strings.ts), when the caller has loaded it beside this chunk:
   * the intros are then in the page's first layout. Filled in later, they were one layout of all their text
   * and formulas (135 ms of one task under SwiftShader) just as the page began to be scrolled.
   */
  introTable?: typeof INTRO_STRINGS,
): WidgetHost[] {
  const s = pick(lang, APP_STRINGS);
  const hosts: WidgetHost[] = [];
  root.replaceChildren();
  const ahead = mountAhead(stage, hosts);
  const near = new IntersectionObserver(
    (entries) => {
      for (const e of entries) {
        if (!e.isIntersecting) continue;
        near.unobserve(e.target);
        const host = hosts.find((h) => h.frame === e.target);
        if (host) ahead.soon(host);
      }
    },
    { rootMargin: '3200px 0px' },
  );
  const tocLinks = new Map<Element, HTMLAnchorElement>();
  const all = [...extra, ...widgets(false)];
  const intros = introTable ? Promise.resolve(introTable) : import('../widgets/intro-strings').then((m) => m.INTRO_STRINGS);
  for (const chapter of CHAPTERS) {
    const inChapter = all.filter((w) => w.chapter === chapter.id);
    if (inChapter.length === 0 && chapter.id !== 'summary') continue;
    const text = chapterText(chapter, lang);
    const section = document.createElement('section');
    section.className = 'ib-chapter';
    section.id = `ch-${chapter.id}`;
    const h2 = document.createElement('h2');
    appendRichText(h2, text.title);
    section.appendChild(h2);
    for (const para of text.text) {
      const p = document.createElement('p');
      appendRichText(p, para);
      section.appendChild(p);
    }
    const li = toc ? document.createElement('li') : null;
    if (li && toc) {
      const a = document.createElement('a');
      a.href = `#${section.id}`;
      appendRichText(a, text.title);
      li.appendChild(a);
      toc.appendChild(li);
      tocLinks.set(section, a);
    }
    const sub = inChapter.length > 1 && li ? document.createElement('ol') : null;
    // What the chapter has said so far: its slide text, then each intro (said once, src/app/said-once.ts).
    let saidSoFar: Promise<string[]> = Promise.resolve([...text.text]);
    for (const w of inChapter) {
      const ws = document.createElement('section');
      ws.className = 'ib-widget-section';
      ws.id = w.id;
      const strings = w.strings[lang];
      const h3 = document.createElement('h3');
      appendRichText(h3, strings.title);
      const intro = document.createElement('p');
      intro.className = 'ib-widget-intro';
      // Filled when the intros' chunk arrives (a few ms): no embed carries every widget's intro.
      const full = intros.then((table) => table[w.id]?.[lang] ?? '');
      saidSoFar = Promise.all([saidSoFar, full]).then(([before, mine]) => {
        const kept = saidOnce(mine, before);
        appendRichText(intro, kept);
        intro.hidden = kept === '';
        return [...before, mine];
      });
      ws.append(h3, intro);
      section.appendChild(ws);
      const host = new WidgetHost(w, ws, options(stage));
      hosts.push(host);
      near.observe(host.frame);
      if (sub) {
        const item = document.createElement('li');
        const a = document.createElement('a');
        a.href = `#${w.id}`;
        a.textContent = titleOf(w, lang);
        item.appendChild(a);
        sub.appendChild(item);
      }
    }
    if (sub && li) li.appendChild(sub);
    section.append(practiseBlock(inChapter, lang) ?? '');
    root.appendChild(section);
  }
  if (toc) {
    toc.setAttribute('aria-label', s.contents);
    chapterMenu(toc, s.contents);
  }
  followScroll(tocLinks);
  openDeepLink(hosts);
  window.addEventListener('hashchange', () => openDeepLink(hosts));
  return hosts;
}

/** A task `ms` from now. */
const delay = (ms: number): Promise<void> => new Promise((resolve) => setTimeout(resolve, ms));
/** The next turn of the event loop (a task of its own; frames and input may run before it). */
const nextTask = (): Promise<void> => delay(0);
/** How long after the GPU process has taken a widget's compiles its links are first asked about. */
const LINK_WAIT_MS = 400;
/** The browser's next idle period (at the latest after `timeout` ms), or the next task where there are none. */
const idle = (timeout = 300): Promise<void> =>
  'requestIdleCallback' in window ? new Promise((resolve) => window.requestIdleCallback(() => resolve(), { timeout })) : nextTask();

/**
 * Mount every widget before it scrolls into view, in pieces that each leave the main thread free (RAIL: no
 * task over 100 ms while the page is scrolled): one at a time, the nearest to the window first, in idle time
 * from the moment the first widget near the window has drawn; each mount is split into the widget's mount,
 * its parts' first drawing, each shader program it needs and one hidden draw per view (buffers uploaded),
 * each a task of its own; a widget's links are read a while after its programs were compiled, while the
 * next widget mounts. A widget coming near the window (`soon`, four screens ahead) is taken next, and while
 * one is, pieces are paced by tasks rather than idle periods. Off-screen views are not drawn (the stage draws what is on screen).
 */
function mountAhead(stage: Stage, hosts: readonly WidgetHost[]): { soon(host: WidgetHost): void } {
  const urgent = new Set<WidgetHost>();
  const done = new Set<WidgetHost>();
  let running = false;
  // A widget's links are read once the GPU process has long taken its compiles, or at once when it comes
  // within a screen of the window: drawn with links not read yet, its first frame on screen would wait for
  // them all (measured: 140 ms in one frame, arm's lines, when the scroll reached it first).
  const closeBy = new Map<Element, () => void>();
  const close = new IntersectionObserver(
    (entries) => {
      for (const e of entries) if (e.isIntersecting) closeBy.get(e.target)?.();
    },
    { rootMargin: '100% 0px' },
  );
  const unwatch = (frame: Element) => {
    close.unobserve(frame);
    closeBy.delete(frame);
  };
  const comesClose = (host: WidgetHost): Promise<void> =>
    new Promise((resolve) => {
      closeBy.set(host.frame, resolve);
      close.observe(host.frame);
    });
  // After each piece the page is laid out (a box read) in a task of its own, so that its style and layout
  // are neither added to the piece's script nor to the next frame the scroll draws. While any widget is near
  // the window, every piece is paced by tasks (the one under way is finished first).
  const pace = (host: WidgetHost) => async () => {
    await nextTask();
    host.frame.getBoundingClientRect();
    await (urgent.size > 0 ? nextTask() : idle());
  };
  /** The first widget not yet mounted below the window's top, else the nearest above it. */
  const next = (): WidgetHost | null => {
    for (const h of hosts) if (!done.has(h) && urgent.has(h)) return h;
    let best: WidgetHost | null = null;
    let above: WidgetHost | null = null;
    for (const h of hosts) {
      if (done.has(h)) continue;
      if (h.frame.getBoundingClientRect().bottom >= 0) {
        best = h;
        break;
      }
      above = h;
    }
    return best ?? above;
  };
  const mount = async (host: WidgetHost) => {
    const wait = pace(host);
    await host.load(wait);
    const views = stage.viewsWithin(host.body);
    const warm = views.map((v) => stage.warmSteps(v));
    for (const { compile } of warm) {
      for (const step of compile) {
        await wait();
        step();
      }
    }
    // The links run in the GPU process meanwhile; read before they are done, each would wait for its own.
    // The next widget's mount goes on in the meantime.
    void (async () => {
      if (warm.some((w) => w.link.length > 0)) {
        // The fence tells when the GPU process has taken the compiles in; ANGLE compiles and links on
        // threads of its own after that (measured: a query right at the fence still waited up to 200 ms).
        const near = comesClose(host);
        await Promise.race([stage.gpuCaughtUp().then(() => delay(LINK_WAIT_MS)), near]);
        unwatch(host.frame);
      }
      for (const { link } of warm) {
        for (const step of link) {
          await wait();
          step();
        }
      }
      for (const v of views) {
        await wait();
        stage.prerender(v);
      }
    })();
  };
  const run = async () => {
    if (running) return;
    running = true;
    try {
      for (let host = next(); host; host = next()) {
        done.add(host);
        await mount(host);
        urgent.delete(host);
        if (urgent.size === 0) await idle();
      }
    } finally {
      running = false;
    }
  };
  return {
    soon(host) {
      if (done.has(host)) return;
      urgent.add(host);
      // In a task of its own: called from an observer's callback, the first piece would lengthen that task.
      if (!running) void nextTask().then(run);
    },
  };
}

/**
 * On a narrow screen (src/app/style.css: the page without its side column) the chapter list is a menu: a
 * button that opens and closes it (aria-expanded), closed again by a chosen chapter or Escape. Elsewhere the
 * button is not shown and the list always is.
 */
function chapterMenu(list: HTMLElement, label: string): void {
  const nav = list.parentElement;
  if (!nav) return;
  list.id ||= 'toc';
  const button = document.createElement('button');
  button.type = 'button';
  button.className = 'ib-button ib-toc-toggle';
  button.textContent = label;
  button.setAttribute('aria-expanded', 'false');
  button.setAttribute('aria-controls', list.id);
  const show = (open: boolean) => {
    nav.classList.toggle('ib-toc-open', open);
    button.setAttribute('aria-expanded', String(open));
  };
  button.addEventListener('click', () => show(!nav.classList.contains('ib-toc-open')));
  list.addEventListener('click', (e) => {
    if ((e.target as Element | null)?.closest('a')) show(false);
  });
  nav.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && nav.classList.contains('ib-toc-open')) {
      show(false);
      button.focus();
    }
  });
  nav.prepend(button);
}

/**
 * The chapter at the top of the window is marked current in the table of contents: the first, in page order,
 * of those in the window's upper part. Nothing is read from the page here: reading the chapters' boxes
 * forced a layout of the whole page into the callback, up to a hundred milliseconds while widgets mount.
 */
function followScroll(links: Map<Element, HTMLAnchorElement>): void {
  const visible = new Set<Element>();
  const spy = new IntersectionObserver(
    (entries) => {
      for (const e of entries) {
        if (e.isIntersecting) visible.add(e.target);
        else visible.delete(e.target);
      }
      let current: Element | null = null;
      for (const el of links.keys()) {
        if (visible.has(el)) {
          current = el;
          break;
        }
      }
      for (const [el, a] of links) {
        if (el === current) a.setAttribute('aria-current', 'true');
        else a.removeAttribute('aria-current');
      }
    },
    { rootMargin: '0px 0px -55% 0px' },
  );
  for (const el of links.keys()) spy.observe(el);
}

/** `#<widget id>` (or `#ch-<chapter>`): mount that widget now and bring it into view once it has its size. */
function openDeepLink(hosts: readonly WidgetHost[]): void {
  const id = decodeURIComponent(window.location.hash.slice(1));
  if (!id) return;
  const target = document.getElementById(id);
  if (!target) return;
  const host = hosts.find((h) => h.entry.id === id) ?? hosts.find((h) => target.contains(h.frame));
  const go = () => target.scrollIntoView({ block: 'start' });
  go();
  void host?.load().then(() => requestAnimationFrame(go));
}
