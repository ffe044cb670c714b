/**
 * Every keyboard shortcut, in one table that both dispatches keys and fills the help overlay. Keys a
 * slide deck needs (Space, PageUp/PageDown, the arrows, F, B, '.') are never taken globally; the arrows
 * act only on a focused handle (src/ui/handles.ts) or slider.
 */
export type ActionName = 'help' | 'play' | 'next' | 'prev' | 'reset' | 'resetView' | 'resetState' | 'tBack' | 'tForward' | 'projector';

/**
 * What a widget does for each action (keys here; the slide-deck protocol sends next, prev, goto, reset).
 * `goto` takes a step (StepPlayer) or a parameter value / frame (ParameterControl).
 */
export interface ActionHandlers extends Partial<Record<ActionName, () => void>> {
  goto?(target: number): void;
}

export interface Shortcut {
  /** KeyboardEvent.key values that trigger it (empty: documented only, handled elsewhere). */
  readonly keys: readonly string[];
  /** How the help overlay shows the keys. */
  readonly display: string;
  readonly action: ActionName | null;
  readonly description: string;
}

export const SHORTCUTS: readonly Shortcut[] = [
  { keys: ['?'], display: '?', action: 'help', description: 'Show or hide this help' },
  { keys: ['k', 'K'], display: 'K', action: 'play', description: 'Play or pause (t, the steps or the timeline)' },
  { keys: ['n', 'N'], display: 'N', action: 'next', description: 'Next step of a construction (De Casteljau, the arm, a traversal)' },
  { keys: ['p', 'P'], display: 'P', action: 'prev', description: 'Previous step of a construction' },
  { keys: [','], display: ',', action: 'tBack', description: 'Step t (or the frame) back' },
  { keys: [';'], display: ';', action: 'tForward', description: 'Step t (or the frame) forward' },
  { keys: ['0'], display: '0', action: 'resetView', description: 'Reset pan and zoom of the views' },
  { keys: ['R'], display: 'Shift+R', action: 'resetState', description: 'Reset the widget to its starting configuration' },
  { keys: ['h', 'H'], display: 'H', action: 'projector', description: 'Toggle the high-contrast projector theme' },
  { keys: [], display: 'Tab / Shift+Tab', action: null, description: 'Move between draggable points and controls' },
  { keys: [], display: '← → ↑ ↓', action: null, description: 'Move the focused point (Shift: further, Alt: finer)' },
  { keys: [], display: 'Ctrl/⌘ + ↑ ↓', action: null, description: 'Move the focused point in depth (z) in a 3D view' },
  { keys: [], display: 'Delete', action: null, description: 'Remove the focused point of a point list (Add point adds one; so does a double-click on empty space)' },
  { keys: [], display: 'Drag', action: null, description: 'Move a point; drag empty space to pan; Ctrl + wheel zooms; double-click resets' },
];

/** Keys that belong to the slide deck (reveal.js, PowerPoint, Google Slides) and must never be bound. */
export const RESERVED_KEYS: readonly string[] = [' ', 'PageUp', 'PageDown', 'ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'f', 'F', 'b', 'B', '.'];

/** The action for a key press, or null (modifier chords other than Shift are left to the browser). */
export function actionForKey(e: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'metaKey' | 'altKey'>): ActionName | null {
  if (e.ctrlKey || e.metaKey || e.altKey) return null;
  for (const s of SHORTCUTS) if (s.action && s.keys.includes(e.key)) return s.action;
  return null;
}

/** Builds the help overlay (a modal dialog) from the table. */
export function createHelpOverlay(doc: Document = document): { element: HTMLDialogElement; toggle(): void } {
  const dialog = doc.createElement('dialog');
  dialog.className = 'ib-help';
  dialog.setAttribute('aria-label', 'Keyboard shortcuts');
  const h = doc.createElement('h2');
  h.textContent = 'Keyboard and mouse';
  const table = doc.createElement('table');
  for (const s of SHORTCUTS) {
    const tr = doc.createElement('tr');
    const k = doc.createElement('th');
    const kbd = doc.createElement('kbd');
    kbd.textContent = s.display;
    k.appendChild(kbd);
    const d = doc.createElement('td');
    d.textContent = s.description;
    tr.append(k, d);
    table.appendChild(tr);
  }
  const close = doc.createElement('button');
  close.type = 'button';
  close.className = 'ib-button';
  close.textContent = 'Close';
  close.addEventListener('click', () => dialog.close());
  dialog.append(h, table, close);
  doc.body.appendChild(dialog);
  return {
    element: dialog,
    toggle() {
      if (dialog.open) dialog.close();
      else dialog.showModal();
    },
  };
}
