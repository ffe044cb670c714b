import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { entryStringsSource, ENTRY_KEYS, introStringsSource } from '../../scripts/entry-strings';
import { ENTRY_STRINGS } from '../../src/widgets/entry-strings';
import { INTRO_STRINGS } from '../../src/widgets/intro-strings';
import { CHAPTERS } from '../../src/widgets/chapters';
import { widgets } from '../../src/widgets/registry';

// The registry's four strings per widget are generated from each widget's own table (so the page entry
// does not carry every widget's full strings): the generated file must be current.
describe('entry strings', () => {
  const dir = resolve(__dirname, '../../src/widgets');
  it('src/widgets/entry-strings.ts is what `npm run gen:entry-strings` writes now', async () => {
    expect(readFileSync(resolve(dir, 'entry-strings.ts'), 'utf8')).toBe(await entryStringsSource(dir));
    expect(readFileSync(resolve(dir, 'intro-strings.ts'), 'utf8')).toBe(await introStringsSource(dir));
  });
  it('every registered widget has its registry strings and its intro in both languages, equal to its own table', async () => {
    for (const w of widgets(true)) {
      const own = ((await import(`../../src/widgets/${w.id}/strings.ts`)) as { STRINGS: Record<string, Record<string, string>> }).STRINGS;
      for (const lang of ['en', 'pl'] as const) {
        for (const k of ENTRY_KEYS) {
          expect(w.strings[lang][k], `${w.id} ${lang} ${k}`).toBe(own[lang][k]);
          expect(w.strings[lang][k].length, `${w.id} ${lang} ${k}`).toBeGreaterThan(3);
        }
      }
      expect(ENTRY_STRINGS).toHaveProperty(w.id);
      for (const lang of ['en', 'pl'] as const) expect(INTRO_STRINGS[w.id][lang], `${w.id} ${lang} intro`).toBe(own[lang].intro);
    }
  });
});

// The lecture page and present mode follow CHAPTERS (the e2e test checks the page against it); the order
// itself is the slides': modelling, the hierarchy and keyframing first, then the curves from parametric
// forms through Catmull-Rom, the comparison slide "Parametric Cubic Curves" right after it, then paths,
// surfaces and framing.
describe('chapters', () => {
  it('are in the lecture notes’ order, and every widget names one of them', () => {
    expect(CHAPTERS.map((c) => c.id)).toEqual([
      'modeling', 'model-world', 'hierarchy', 'scene-graph', 'keyframing', 'parametric', 'cubic', 'continuity', 'hermite',
      'bezier', 'bspline', 'catmull-rom', 'cubic-compare', 'animation-paths', 'surfaces', 'framing', 'summary',
    ]);
    const ids = new Set(CHAPTERS.map((c) => c.id));
    for (const w of widgets(true)) expect(ids.has(w.chapter), w.id).toBe(true);
  });
});
