/**
 * Writes src/widgets/typeset-keys.json: every formula each widget typesets in its first state, by shape
 * (src/ui/tex-cells.ts), so that the build typesets them (build/typeset.ts) and an embed draws without loading
 * KaTeX; and, as `page`, the formulas of the page's own text (header, chapters, intros, the task sheet). It opens
 * each widget's embed in English and Polish, on a desktop and a phone, and its screen in present mode; then the
 * lecture page (scrolled through) and the task sheet in both languages; in headless Chromium against the dev
 * server, and reads the shapes each page typeset (the test hook `typeset()`). Run `npm run gen:typeset` after
 * changing a formula's TeX: tests/e2e/a11y.spec.ts fails while a widget's first state needs KaTeX.
 */
import { chromium } from '@playwright/test';
import { writeFileSync } from 'node:fs';
import type { AddressInfo } from 'node:net';
import { createServer } from 'vite';
import e2e from '../playwright.config';
import { WIDGETS } from '../src/widgets/registry';

const OUT = 'src/widgets/typeset-keys.json';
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
      // The embed on a desktop and a phone, and the widget's screen in present mode (its caption there differs).
      for (const [viewport, mode] of [...SIZES.map((s) => [s, 'embed'] as const), [SIZES[0], 'present'] as const]) {
        const page = await browser.newPage({ viewport });
        await page.goto(`http://127.0.0.1:${port}/?${mode}=${w.id}&lang=${lang}&test=1`);
        await page.waitForFunction(() => (window as unknown as { __inbetween?: { frames(): number } }).__inbetween?.frames() ?? 0 > 0, null, { timeout: 60_000 });
        await page.waitForTimeout(300);
        const report = await page.evaluate(() => (window as unknown as { __inbetween: { typeset(): { shapes: string[] } } }).__inbetween.typeset());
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
      const report = await p.evaluate(() => (window as unknown as { __inbetween: { typeset(): { pageShapes: string[] } } }).__inbetween.typeset());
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
