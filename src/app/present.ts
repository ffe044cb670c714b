import type { Stage } from '../render/stage';
import { appendRichText } from '../ui/controls';
import { fill, pick, type Lang } from '../ui/i18n';
import { CHAPTERS, chapterText } from '../widgets/chapters';
import { titleOf, widgets, type WidgetEntry } from '../widgets/registry';
import { APP_STRINGS } from './strings';
import { WidgetHost, type HostOptions } from './widget-host';

/**
 * Present mode (`?present`, or `?present=<widget id>` to start there): the lecture page as a presentation,
 * one widget per screen at full size in lecture order. PageDown / → / ↓ advance and PageUp / ← / ↑ go
 * back; a widget with construction steps (a StepPlayer) shows them as build steps before the next screen.
 * A progress line and the slide's title show where the lecture is. One widget is mounted at a time (its
 * state is kept in the address bar, namespaced by id like on the lecture page).
 */
export function startPresentation(root: HTMLElement, stage: Stage, options: (stage: Stage) => HostOptions, lang: Lang, start: string | null): { current(): WidgetHost | null } {
  const s = pick(lang, APP_STRINGS);
  const order = CHAPTERS.flatMap((c) => widgets(false).filter((w) => w.chapter === c.id));
  document.body.classList.add('ib-embed', 'ib-present');
  root.replaceChildren();
  const bar = document.createElement('header');
  bar.className = 'ib-present-bar';
  const title = document.createElement('h1');
  title.className = 'ib-present-title';
  const counter = document.createElement('span');
  counter.className = 'ib-present-counter';
  counter.setAttribute('aria-live', 'polite');
  const progress = document.createElement('div');
  progress.className = 'ib-present-progress';
  progress.setAttribute('role', 'progressbar');
  progress.setAttribute('aria-label', s.progress);
  progress.setAttribute('aria-valuemin', '0');
  progress.setAttribute('aria-valuemax', '100');
  const fillBar = document.createElement('div');
  progress.appendChild(fillBar);
  // Buttons for a touch screen (a tablet, a phone in landscape), where there are no PageUp / PageDown keys.
  const step = (text: string, label: string, className: string, go: () => void) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = `ib-button ib-present-step ${className}`;
    b.textContent = text;
    b.setAttribute('aria-label', label);
    b.title = label;
    b.addEventListener('click', () => go());
    return b;
  };
  const back = step('‹', s.previousScreen, 'ib-present-prev', () => prev());
  const forward = step('›', s.nextScreen, 'ib-present-next', () => next());
  bar.append(title, counter, back, forward, progress);
  const slot = document.createElement('div');
  slot.className = 'ib-present-slot';
  root.append(bar, slot);

  let index = Math.max(0, order.findIndex((w) => w.id === start));
  let host: WidgetHost | null = null;

  const chapterOf = (w: WidgetEntry) => CHAPTERS.find((c) => c.id === w.chapter)!;
  const showProgress = () => {
    const steps = host?.steps();
    const within = steps && steps.count > 1 ? steps.current / (steps.count - 1) : 0;
    const value = order.length > 1 ? ((index + within) / order.length) * 100 : 100;
    fillBar.style.width = `${value.toFixed(1)}%`;
    progress.setAttribute('aria-valuenow', value.toFixed(0));
    counter.textContent = fill(s.slideCounter, { i: index + 1, n: order.length });
  };
  const show = async (i: number, atEnd: boolean) => {
    host?.writeUrl();
    host?.unmount();
    slot.replaceChildren();
    index = i;
    const entry = order[i];
    title.replaceChildren();
    appendRichText(title, `${chapterText(chapterOf(entry), lang).title} — ${titleOf(entry, lang)}`);
    document.title = `${titleOf(entry, lang)} — Inbetween`;
    const url = new URL(window.location.href);
    url.searchParams.set('present', entry.id);
    window.history.replaceState(window.history.state, '', url);
    host = new WidgetHost(entry, slot, { ...options(stage), embed: true, namespaced: true });
    await host.load();
    const steps = host.steps();
    if (steps) host.goto(atEnd ? steps.count - 1 : 0);
    showProgress();
  };
  const next = () => {
    const steps = host?.steps();
    if (host && steps && steps.current < steps.count - 1) {
      host.action('next');
      showProgress();
    } else if (index < order.length - 1) void show(index + 1, false);
  };
  const prev = () => {
    const steps = host?.steps();
    if (host && steps && steps.current > 0) {
      host.action('prev');
      showProgress();
    } else if (index > 0) void show(index - 1, true);
  };
  document.addEventListener('keydown', (e) => {
    if (e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey) return;
    const t = e.target as HTMLElement | null;
    // Arrows belong to a focused handle (it stops them) or form control (a slider, a radio group).
    const inControl = !!t && (['INPUT', 'SELECT', 'TEXTAREA'].includes(t.tagName) || t.isContentEditable);
    const forward = e.key === 'PageDown' || (!inControl && (e.key === 'ArrowRight' || e.key === 'ArrowDown'));
    const back = e.key === 'PageUp' || (!inControl && (e.key === 'ArrowLeft' || e.key === 'ArrowUp'));
    if (!forward && !back) return;
    e.preventDefault();
    if (forward) next();
    else prev();
  });
  if (order.length) void show(index, false);
  return { current: () => host };
}
