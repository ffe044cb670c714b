import { describe, expect, it } from 'vitest';
import { SHORTCUTS, actionForKey } from '../../src/ui/shortcuts';

// The ? help is built from SHORTCUTS alone (createHelpOverlay): what it must list is checked on the table.
describe('the ? help lists every shortcut, in English and Polish', () => {
  const shown = (display: string) => SHORTCUTS.find((s) => s.display === display);
  it.each([
    ['Ctrl/⌘ + Z', 'undo'],
    ['Ctrl/⌘ + Shift + Z', 'redo'],
    ['Ctrl + Y', 'redo'],
    ['Shift+R', 'resetState'],
    ['?', 'help'],
    ['K', 'play'],
    ['N', 'next'],
    ['P', 'prev'],
  ])('%s (%s), and the key does it', (display, action) => {
    const s = shown(display);
    expect(s?.action).toBe(action);
    const chord = s!.chord;
    expect(actionForKey({ key: s!.keys[0], ctrlKey: chord !== undefined, metaKey: false, altKey: false, shiftKey: chord?.shift ?? display.startsWith('Shift') })).toBe(action);
  });
  it('the handle keys: the arrows, with Shift (coarse) and Alt (fine), Ctrl for depth, Delete; the graph editor and sliders', () => {
    for (const d of ['← → ↑ ↓', 'Shift + ← → ↑ ↓', 'Alt + ← → ↑ ↓', 'Ctrl/⌘ + ↑ ↓', 'Delete', '← → ↑ ↓ (graph)', '← → Home End', 'Tab / Shift+Tab', 'Esc']) expect(shown(d), d).toBeDefined();
  });
  it('every row says what it does in both languages, each row differently', () => {
    for (const lang of ['en', 'pl'] as const) {
      const texts = SHORTCUTS.map((s) => s.description[lang]);
      for (const t of texts) expect(t.trim().length).toBeGreaterThan(5);
      expect(new Set(texts).size).toBe(texts.length);
    }
    for (const s of SHORTCUTS) expect(s.description.pl).not.toBe(s.description.en);
  });
});
