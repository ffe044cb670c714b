/**
 * Every keyboard shortcut, in one table that both dispatches keys and fills the help overlay. Keys a
 * slide deck needs (Space, PageUp/PageDown, the arrows, F, B, '.') are never taken globally; the arrows
 * act only on a focused handle (src/ui/handles.ts) or slider.
 */
import type { Lang } from './i18n';

export type ActionName = 'help' | 'play' | 'next' | 'prev' | 'reset' | 'resetView' | 'resetState' | 'tBack' | 'tForward' | 'projector' | 'undo' | 'redo';

/**
 * What a widget does for each action (keys here; the slide-deck protocol sends next, prev, goto, reset).
 * `goto` takes a step (StepPlayer) or a parameter value / frame (ParameterControl).
 */
export interface ActionHandlers extends Partial<Record<ActionName, () => void>> {
  goto?(target: number): void;
  /** Where a construction stands (StepPlayer widgets): present mode shows the steps as build steps. */
  steps?(): { readonly current: number; readonly count: number };
}

export interface Shortcut {
  /** KeyboardEvent.key values that trigger it (empty: documented only, handled elsewhere). */
  readonly keys: readonly string[];
  /** How the help overlay shows the keys. */
  readonly display: string;
  readonly action: ActionName | null;
  readonly description: Readonly<Record<Lang, string>>;
  /** The keys act only with Ctrl (or ⌘ on a Mac) held; `shift` says whether Shift must be held too. */
  readonly chord?: { readonly shift: boolean };
}

export const SHORTCUTS: readonly Shortcut[] = [
  { keys: ['?'], display: '?', action: 'help', description: { en: 'Show or hide this help', pl: 'Pokaż lub ukryj tę pomoc' } },
  { keys: ['k', 'K'], display: 'K', action: 'play', description: { en: 'Play or pause (t, the steps or the timeline)', pl: 'Odtwarzaj lub wstrzymaj (t, kroki lub oś czasu)' } },
  { keys: ['n', 'N'], display: 'N', action: 'next', description: { en: 'Next step of a construction (De Casteljau, the arm, a traversal)', pl: 'Następny krok konstrukcji (De Casteljau, ramię, przejście grafu)' } },
  { keys: ['p', 'P'], display: 'P', action: 'prev', description: { en: 'Previous step of a construction', pl: 'Poprzedni krok konstrukcji' } },
  { keys: [','], display: ',', action: 'tBack', description: { en: 'Step t (or the frame) back', pl: 'Cofnij t (lub klatkę)' } },
  { keys: [';'], display: ';', action: 'tForward', description: { en: 'Step t (or the frame) forward', pl: 'Przesuń t (lub klatkę) naprzód' } },
  { keys: ['0'], display: '0', action: 'resetView', description: { en: 'Reset pan and zoom of the views', pl: 'Przywróć przesunięcie i powiększenie widoków' } },
  { keys: ['R'], display: 'Shift+R', action: 'resetState', description: { en: 'Reset the widget to its starting configuration', pl: 'Przywróć początkową konfigurację widżetu' } },
  { keys: ['z', 'Z'], display: 'Ctrl/⌘ + Z', action: 'undo', chord: { shift: false }, description: { en: 'Undo the last change (a drag, a run of arrow-key moves, a slider drag is one change)', pl: 'Cofnij ostatnią zmianę (przeciągnięcie, seria ruchów strzałkami, przesunięcie suwaka to jedna zmiana)' } },
  { keys: ['z', 'Z'], display: 'Ctrl/⌘ + Shift + Z', action: 'redo', chord: { shift: true }, description: { en: 'Redo the change undone last', pl: 'Ponów ostatnio cofniętą zmianę' } },
  { keys: ['y', 'Y'], display: 'Ctrl + Y', action: 'redo', chord: { shift: false }, description: { en: 'Redo (as Ctrl/⌘ + Shift + Z)', pl: 'Ponów (jak Ctrl/⌘ + Shift + Z)' } },
  { keys: ['h', 'H'], display: 'H', action: 'projector', description: { en: 'Toggle the high-contrast projector theme', pl: 'Włącz lub wyłącz kontrastowy motyw projektora' } },
  { keys: [], display: 'Tab / Shift+Tab', action: null, description: { en: 'Move between draggable points and controls', pl: 'Przechodź między punktami i kontrolkami' } },
  { keys: [], display: '← → ↑ ↓', action: null, description: { en: 'Move the focused point by a step (a point on a curve slides along it)', pl: 'Przesuń zaznaczony punkt o krok (punkt na krzywej przesuwa się po niej)' } },
  { keys: [], display: 'Shift + ← → ↑ ↓', action: null, description: { en: 'Move the focused point further (a coarse step)', pl: 'Przesuń zaznaczony punkt dalej (duży krok)' } },
  { keys: [], display: 'Alt + ← → ↑ ↓', action: null, description: { en: 'Move the focused point finer (a fine step)', pl: 'Przesuń zaznaczony punkt dokładniej (mały krok)' } },
  { keys: [], display: 'Ctrl/⌘ + ↑ ↓', action: null, description: { en: 'Move the focused point in depth (z) in a 3D view', pl: 'Przesuń zaznaczony punkt w głąb (z) w widoku 3D' } },
  { keys: [], display: 'Delete', action: null, description: { en: 'Remove the focused point of a point list (Add point adds one; so does a double-click on empty space)', pl: 'Usuń zaznaczony punkt listy (Dodaj punkt dodaje nowy; podobnie dwuklik w pustym miejscu)' } },
  { keys: [], display: '← → ↑ ↓ (graph)', action: null, description: { en: 'On a key of the graph editor (keyframes): ← → one frame (Shift: 10), ↑ ↓ its value (Shift: further, Alt: finer); Delete removes the key', pl: 'Na kluczu edytora wykresów (klatki kluczowe): ← → o klatkę (Shift: o 10), ↑ ↓ jego wartość (Shift: dalej, Alt: dokładniej); Delete usuwa klucz' } },
  { keys: [], display: '← → Home End', action: null, description: { en: 'On a slider (t, a step, a frame): change it; Home and End go to its ends', pl: 'Na suwaku (t, krok, klatka): zmień wartość; Home i End przechodzą na jego końce' } },
  { keys: [], display: 'Drag', action: null, description: { en: 'Move a point; drag empty space to pan (2D) or orbit (3D); Ctrl + wheel zooms; double-click resets', pl: 'Przesuń punkt; przeciągnij puste miejsce, by przesunąć (2D) lub obrócić (3D) widok; Ctrl + kółko powiększa; dwuklik przywraca' } },
  { keys: [], display: 'Click, click', action: null, description: { en: 'Without dragging: click (tap) a point to select it, then click (tap) where it should go; Escape or a click outside the view cancels', pl: 'Bez przeciągania: kliknij (stuknij) punkt, by go zaznaczyć, potem miejsce, w które ma trafić; Escape lub kliknięcie poza widokiem anuluje' } },
  { keys: [], display: 'Touch', action: null, description: { en: 'One finger drags a point, or pans (2D) and orbits (3D); two fingers pinch to zoom and move to pan; a double tap resets the view', pl: 'Jeden palec przeciąga punkt albo przesuwa (2D) i obraca (3D) widok; dwa palce: rozsuń lub zsuń, by powiększyć, przesuń, by przesunąć; podwójne stuknięcie przywraca widok' } },
  { keys: [], display: 'Ctrl/⌘ + P', action: null, description: { en: 'Print the lecture page as a handout: every widget as a still picture of its current state', pl: 'Wydrukuj stronę wykładu jako materiały: każdy widżet jako nieruchomy obraz jego bieżącego stanu' } },
  { keys: [], display: 'Esc', action: null, description: { en: 'Close this help', pl: 'Zamknij tę pomoc' } },
  { keys: [], display: 'PageDown / PageUp', action: null, description: { en: 'In a slide: the deck’s next / previous slide (passed on to the deck); in present mode: next / previous screen', pl: 'Na slajdzie: następny / poprzedni slajd (przekazane do prezentacji); w trybie prezentacji: następny / poprzedni ekran' } },
];

/** Keys that belong to the slide deck (reveal.js, PowerPoint, Google Slides) and must never be bound. */
export const RESERVED_KEYS: readonly string[] = [' ', 'PageUp', 'PageDown', 'ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'f', 'F', 'b', 'B', '.'];

/**
 * The action for a key press, or null. Chords with Ctrl or ⌘ are only the table's own (undo and redo);
 * every other modifier chord but Shift is left to the browser.
 */
export function actionForKey(e: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'metaKey' | 'altKey'> & { readonly shiftKey?: boolean }): ActionName | null {
  if (e.altKey) return null;
  const chord = e.ctrlKey || e.metaKey;
  for (const s of SHORTCUTS) {
    if (!s.action || !s.keys.includes(e.key)) continue;
    if (chord !== (s.chord !== undefined)) continue;
    if (s.chord && s.chord.shift !== (e.shiftKey === true)) continue;
    return s.action;
  }
  return null;
}

/**
 * Rows a shared part with keys of its own (the graph editor, src/ui/graph-editor.ts) adds to the help when it
 * is first built, after the table's: documented only (`keys: []`, the part handles them), and in the help only
 * where the part is on the page — their text loads with the part, not with every page.
 */
const PART_ROWS: Shortcut[] = [];
export function addHelpRows(rows: readonly Shortcut[]): void {
  for (const r of rows) if (!PART_ROWS.includes(r)) PART_ROWS.push(r);
}

/** Builds the help overlay (a modal dialog) from the table. */
const HELP = { en: { label: 'Keyboard shortcuts', title: 'Keyboard and mouse', close: 'Close' }, pl: { label: 'Skróty klawiszowe', title: 'Klawiatura i mysz', close: 'Zamknij' } } as const;

export function createHelpOverlay(doc: Document = document, lang: Lang = 'en'): { element: HTMLDialogElement; toggle(): void } {
  const dialog = doc.createElement('dialog');
  dialog.className = 'ib-help';
  dialog.setAttribute('aria-label', HELP[lang].label);
  const h = doc.createElement('h2');
  h.textContent = HELP[lang].title;
  const table = doc.createElement('table');
  let partRows = 0;
  const rows = (list: readonly Shortcut[]) => {
    for (const s of list) {
      const tr = doc.createElement('tr');
      const k = doc.createElement('th');
      const kbd = doc.createElement('kbd');
      kbd.textContent = s.display;
      k.appendChild(kbd);
      const d = doc.createElement('td');
      d.textContent = s.description[lang];
      tr.append(k, d);
      table.appendChild(tr);
    }
  };
  rows(SHORTCUTS);
  const close = doc.createElement('button');
  close.type = 'button';
  close.className = 'ib-button';
  close.textContent = HELP[lang].close;
  close.addEventListener('click', () => dialog.close());
  dialog.append(h, table, close);
  doc.body.appendChild(dialog);
  return {
    element: dialog,
    toggle() {
      if (dialog.open) dialog.close();
      else {
        rows(PART_ROWS.slice(partRows));
        partRows = PART_ROWS.length;
        dialog.showModal();
      }
    },
  };
}
