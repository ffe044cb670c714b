import './style.css';
import { sharedStage, type Stage } from '../render/stage';
import { themeByName, type Theme } from '../render/theme';
import { appendRichText } from '../ui/controls';
import { actionForKey, createHelpOverlay, type ActionName } from '../ui/shortcuts';
import { WIDGETS, widgetById } from '../widgets/registry';
import { CHAPTERS } from '../widgets/chapters';
import { readParam } from './url';
import { WidgetHost } from './widget-host';

const embedId = readParam('embed');
const testMode = readParam('test') === '1';
let theme: Theme = themeByName(readParam('theme'));
const hosts: WidgetHost[] = [];
let activeHost: WidgetHost | null = null;

function applyThemeClass(): void {
  document.documentElement.dataset.theme = theme.name;
}

function startEmbed(stage: Stage, id: string): void {
  document.body.classList.add('ib-embed');
  const root = document.getElementById('app')!;
  root.replaceChildren();
  const entry = widgetById(id);
  if (!entry) {
    const p = document.createElement('div');
    p.className = 'ib-notice';
    p.setAttribute('role', 'status');
    p.append(`There is no widget called “${id.slice(0, 40)}”. Available: `);
    WIDGETS.forEach((w, i) => {
      const a = document.createElement('a');
      a.href = `?embed=${w.id}`;
      a.textContent = w.id;
      p.append(i ? ', ' : '', a);
    });
    root.appendChild(p);
    return;
  }
  document.title = `${entry.title} — Inbetween`;
  const host = new WidgetHost(entry, root, { stage, theme, embed: true, testMode });
  hosts.push(host);
  activeHost = host;
  void host.load();
}

function startLecture(stage: Stage): void {
  const root = document.getElementById('app')!;
  const toc = document.getElementById('toc');
  root.replaceChildren();
  const observer =
    'IntersectionObserver' in window
      ? new IntersectionObserver(
          (entries) => {
            for (const e of entries) {
              if (!e.isIntersecting) continue;
              const host = hosts.find((h) => h.frame === e.target);
              observer?.unobserve(e.target);
              void host?.load();
            }
          },
          { rootMargin: '400px 0px' },
        )
      : null;
  for (const chapter of CHAPTERS) {
    const widgets = WIDGETS.filter((w) => w.chapter === chapter.id);
    if (widgets.length === 0) continue;
    const section = document.createElement('section');
    section.className = 'ib-chapter';
    section.id = chapter.id;
    const h2 = document.createElement('h2');
    h2.textContent = chapter.title;
    section.appendChild(h2);
    for (const para of chapter.text) {
      const p = document.createElement('p');
      appendRichText(p, para);
      section.appendChild(p);
    }
    for (const w of widgets) {
      const host = new WidgetHost(w, section, { stage, theme, embed: false, testMode });
      hosts.push(host);
      if (observer) observer.observe(host.frame);
      else void host.load();
    }
    root.appendChild(section);
    if (toc) {
      const li = document.createElement('li');
      const a = document.createElement('a');
      a.href = `#${chapter.id}`;
      a.textContent = chapter.title;
      li.appendChild(a);
      toc.appendChild(li);
    }
  }
  activeHost = hosts[0] ?? null;
}

function setTheme(name: 'default' | 'projector'): void {
  theme = themeByName(name);
  applyThemeClass();
  const url = new URL(window.location.href);
  if (name === 'default') url.searchParams.delete('theme');
  else url.searchParams.set('theme', name);
  window.history.replaceState(window.history.state, '', url);
  for (const h of hosts) if (h.mounted) h.remount({ theme });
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
  return activeHost?.action(action) ?? false;
}

function start(): void {
  applyThemeClass();
  const stage = sharedStage();
  const help = createHelpOverlay();
  document.getElementById('help-button')?.addEventListener('click', () => help.toggle());
  document.getElementById('theme-button')?.addEventListener('click', () => runAction('projector', help));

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

  if (embedId !== null) startEmbed(stage, embedId);
  else startLecture(stage);

  if (testMode) {
    // A small handle for the end-to-end tests; only in test mode.
    (window as unknown as { __inbetween: unknown }).__inbetween = {
      stage,
      hosts,
      host: (id: string) => hosts.find((h) => h.entry.id === id) ?? null,
      state: (id: string) => hosts.find((h) => h.entry.id === id)?.getState() ?? null,
      memory: () => ({ ...(stage.renderer?.info.memory ?? { geometries: 0, textures: 0 }) }),
      frames: () => stage.frames,
      renderNow: () => stage.renderNow(),
    };
  }
}

start();
