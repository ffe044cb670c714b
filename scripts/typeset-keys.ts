/**
 * Writes src/widgets/typeset-keys.json: every formula each widget typesets in its first state, by shape
 * (src/ui/tex-cells.ts), so that the build typesets them (build/typeset.ts) and an embed draws without loading
 * KaTeX; and, as `page`, the formulas of the page's own text (header, chapters, intros, the task sheet). It opens
 * each widget's embed in English and Polish, on a desktop in each theme and scheme and on a phone, and its screen
 * in present mode; then the lecture page (scrolled through) and the task sheet in both languages; in headless
 * Chromium against the dev server, and reads the shapes each page typeset (the test hook `typeset()`) once it
 * has typeset nothing new for a second. Run `npm run gen:typeset` after changing a formula's TeX:
 * tests/e2e/a11y.spec.ts fails while a widget's first state needs KaTeX.
 */
import { chromium, type Page } from '@playwright/test';
import { writeFileSync } from 'node:fs';
import type { AddressInfo } from 'node:net';
import { createServer } from 'vite';
import e2e from '../playwright.config';
import { WIDGETS } from '../src/widgets/registry';

const OUT = 'src/widgets/typeset-keys.json';
type Hooks = { __inbetween?: { frames(): number; state(id: string): unknown; typeset(): { shapes: string[]; pageShapes: string[] } } };

/** The page's typesetting once its fonts are in and it has typeset nothing new for a second (parts load late). */
async function settled(page: Page): Promise<{ shapes: string[]; pageShapes: string[] }> {
  await page.evaluate(() => document.fonts.ready.then(() => undefined));
  let last = -1;
  for (let still = 0; still < 4; ) {
    await page.waitForTimeout(250);
    const n = await page.evaluate(() => (window as unknown as Hooks).__inbetween!.typeset().shapes.length);
    still = n === last ? still + 1 : 0;
    last = n;
  }
  return page.evaluate(() => (window as unknown as Hooks).__inbetween!.typeset());
}
const SIZES = [
  { width: 1280, height: 720 },
  { width: 390, height: 844 },
];

const server = await createServer({ configFile: 'vite.config.ts', logLevel: 'error', server: { port: 0, host: '127.0.0.1' } });
await server.listen();
const { port } = server.httpServer!.address() as AddressInfo;
const browser = await chromium.launch(e2e.use?.launchOptions);
const keys: Record<string, string[]> = {};
// A widget's first state; the page's own text is `page` (loaded by src/app/main.ts off an embed).
try {
  for (const w of WIDGETS) {
    const shapes = new Set<string>();
    for (const lang of ['en', 'pl']) {
      // The embed on a desktop in each theme and scheme (a formula may name a theme colour), on a phone, and
      // the widget's screen in present mode (its caption there differs).
      const visits: Array<[{ width: number; height: number }, string]> = [
        ...['', '&theme=projector'].flatMap((theme) => ['light', 'dark'].map((scheme) => [SIZES[0], `embed=${w.id}${theme}&scheme=${scheme}`] as [typeof SIZES[0], string])),
        [SIZES[1], `embed=${w.id}&scheme=light`],
        [SIZES[0], `present=${w.id}&scheme=light`],
      ];
      for (const [viewport, query] of visits) {
        const page = await browser.newPage({ viewport });
        await page.goto(`http://127.0.0.1:${port}/?${query}&lang=${lang}&test=1`);
        await page.waitForFunction((id) => { const h = (window as unknown as Hooks).__inbetween; return !!h && h.frames() > 0 && h.state(id) !== null; }, w.id, { timeout: 60_000 });
        const report = await settled(page);
        for (const s of report.shapes) shapes.add(s);
        await page.close();
      }
    }
    keys[w.id] = [...shapes].sort();
    console.log(`${w.id}: ${shapes.size} formulas`);
  }
  const page = new Set<string>();
  for (const lang of ['en', 'pl']) {
    for (const path of [`?lang=${lang}&test=1`, `?tasks&lang=${lang}&test=1`]) {
      const p = await browser.newPage({ viewport: SIZES[0] });
      await p.goto(`http://127.0.0.1:${port}/${path}`);
      await p.waitForLoadState('networkidle');
      // Through the whole page, so every chapter and widget has been shown once.
      for (let y = 0, last = -1; y !== last; ) {
        last = y;
        await p.mouse.wheel(0, 1500);
        await p.waitForTimeout(150);
        y = await p.evaluate(() => window.scrollY);
      }
      const report = await settled(p);
      for (const s of report.pageShapes) page.add(s);
      await p.close();
    }
  }
  keys.page = [...page].sort();
  console.log(`page: ${page.size} formulas`);
} finally {
  await browser.close();
  await server.close();
}
writeFileSync(OUT, `${JSON.stringify(keys, null, 1)}\n`);
console.log(`wrote ${OUT}`);
