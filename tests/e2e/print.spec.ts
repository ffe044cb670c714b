import { expect, test, type Page } from '@playwright/test';
import { writeFileSync } from 'node:fs';
import { inflateSync } from 'node:zlib';
import { CHAPTERS } from '../../src/widgets/chapters';
import { WIDGETS } from '../../src/widgets/registry';
import { watchConsole } from './helpers';

/**
 * Printed handouts (src/app/print.ts): `?print` shows the lecture page as a handout, every widget replaced
 * by ONE still picture at print resolution (all its views composed at their places) with the widget's
 * description as its alternative text; Ctrl+P on the normal page prepares the same before the print dialog
 * opens. The PDF Chromium prints is read back: its pages and the images it embeds.
 */

/** The lecture page shows every chapter with a widget, and the summary (src/app/lecture-page.ts). */
const CHAPTERS_SHOWN = CHAPTERS.filter((c) => c.id === 'summary' || WIDGETS.some((w) => w.chapter === c.id)).length;

/** What a picture shows inside one of its widget's view hosts. */
interface Region {
  /** The host's box lies within the picture (±1 CSS px). */
  inside: boolean;
  /** Share of pixels that differ clearly from the region's most common colour (its background). */
  ink: number;
  /** Brightness 0–255 of that background (0 where the picture is transparent: nothing drawn there). */
  background: number;
}

interface Still {
  widget: string;
  alt: string;
  /** The figure's description of its current state (the module's `describe`, the main view's aria-describedby). */
  current: string;
  /** Its pixel size ("1356×716"). */
  size: string;
  /** The image's pixels over its CSS box size (print resolution). */
  scaleX: number;
  scaleY: number;
  /** One per view host of the widget that the page shows, in document order. */
  regions: Region[];
}

/**
 * Every still on the page, decoded in the page into a canvas, and measured inside each view host of its
 * widget (found from the page's DOM, not from print.ts's bookkeeping).
 */
function readStills(page: Page): Promise<Still[]> {
  return page.evaluate(async () => {
    const out: Still[] = [];
    for (const img of document.querySelectorAll<HTMLImageElement>('img.ib-print-still')) {
      await img.decode();
      const canvas = document.createElement('canvas');
      canvas.width = img.naturalWidth;
      canvas.height = img.naturalHeight;
      const c = canvas.getContext('2d', { willReadFrequently: true })!;
      c.drawImage(img, 0, 0);
      const box = img.getBoundingClientRect();
      const sx = img.naturalWidth / box.width;
      const sy = img.naturalHeight / box.height;
      const frame = img.closest<HTMLElement>('[data-widget]')!;
      const regions: Region[] = [];
      for (const host of frame.querySelectorAll<HTMLElement>('.ib-view-host')) {
        const r = host.getBoundingClientRect();
        if (r.width < 1 || r.height < 1) continue; // a view its widget hides
        const inside = r.left >= box.left - 1 && r.top >= box.top - 1 && r.right <= box.right + 1 && r.bottom <= box.bottom + 1;
        // 4 px in from the host's border (and its rounded corners).
        const x0 = Math.max(0, Math.round((r.left - box.left + 4) * sx));
        const y0 = Math.max(0, Math.round((r.top - box.top + 4) * sy));
        const x1 = Math.min(canvas.width, Math.round((r.right - box.left - 4) * sx));
        const y1 = Math.min(canvas.height, Math.round((r.bottom - box.top - 4) * sy));
        if (x1 <= x0 || y1 <= y0) {
          regions.push({ inside, ink: 0, background: 0 });
          continue;
        }
        const data = c.getImageData(x0, y0, x1 - x0, y1 - y0).data;
        // Every third pixel is plenty to tell a figure from a flat frame (and quick on a busy machine).
        const STRIDE = 12;
        const counts = new Map<number, number>();
        for (let i = 0; i < data.length; i += STRIDE) {
          // Transparent pixels count as black: a region nothing was drawn into has a dark "background".
          const a = data[i + 3] / 255;
          const key = (Math.round(data[i] * a) << 16) | (Math.round(data[i + 1] * a) << 8) | Math.round(data[i + 2] * a);
          counts.set(key, (counts.get(key) ?? 0) + 1);
        }
        let bg = 0;
        let most = 0;
        for (const [k, n] of counts) if (n > most) [bg, most] = [k, n];
        const [br, bgG, bb] = [bg >> 16, (bg >> 8) & 255, bg & 255];
        let ink = 0;
        for (let i = 0; i < data.length; i += STRIDE) {
          if (Math.abs(data[i] - br) + Math.abs(data[i + 1] - bgG) + Math.abs(data[i + 2] - bb) > 60) ink++;
        }
        regions.push({ inside, ink: ink / (data.length / STRIDE), background: (br + bgG + bb) / 3 });
      }
      const current = frame.querySelector('.ib-figure-description')?.textContent ?? '';
      out.push({ widget: frame.dataset.widget!, alt: img.alt, current, size: `${img.naturalWidth}×${img.naturalHeight}`, scaleX: sx, scaleY: sy, regions });
    }
    return out;
  });
}

/**
 * Exactly one picture per registered widget, with its description and that of its current state as alt, at 2×, covering every view of the
 * widget with a drawn figure in each; some widgets (ribbon: main and rider view) have several views.
 */
function expectStills(stills: Still[]): void {
  expect(stills.map((s) => s.widget).sort()).toEqual(WIDGETS.map((w) => w.id).sort());
  for (const w of WIDGETS) {
    const s = stills.find((x) => x.widget === w.id)!;
    // What the picture is, then what it shows now (issue 28: the figure's description serves the alt text).
    expect(s.current.length, w.id).toBeGreaterThan(20);
    expect(s.alt, w.id).toBe(`${w.strings.en.description} ${s.current}`);
    expect(s.scaleX, w.id).toBeCloseTo(2, 1);
    expect(s.scaleY, w.id).toBeCloseTo(2, 1);
    expect(s.regions.length, w.id).toBeGreaterThan(0);
    s.regions.forEach((r, i) => {
      expect(r.inside, `${w.id} view ${i} within the picture`).toBe(true);
      // A drawn figure: curves, discs, arms, meshes — more than a few stray pixels, on a light background.
      expect(r.ink, `${w.id} view ${i} ink`).toBeGreaterThan(0.004);
      expect(r.background, `${w.id} view ${i} background`).toBeGreaterThan(200);
    });
  }
  const multi = stills.filter((s) => s.regions.length > 1).map((s) => s.widget);
  expect(multi).toContain('ribbon');
}

interface PdfImage {
  width: number;
  height: number;
  /** Whether it is a soft mask (another image's alpha), not a picture. */
  mask: boolean;
  /** Share of its samples that differ from its first sample (0: one flat colour, a blank frame). */
  varied: number;
}

/** The page count and the image XObjects of a PDF as Chromium (Skia) writes it: plain objects, Flate streams. */
function readPdf(pdf: Buffer): { pages: number; images: PdfImage[] } {
  const text = pdf.toString('latin1');
  const pages = (text.match(/\/Type\s*\/Page\b(?!s)/g) ?? []).length;
  const masks = new Set([...text.matchAll(/\/SMask\s+(\d+)\s+0\s+R/g)].map((m) => m[1]));
  const images: PdfImage[] = [];
  for (const m of text.matchAll(/(\d+)\s+0\s+obj\s*<<((?:[^>]|>(?!>))*?\/Subtype\s*\/Image(?:[^>]|>(?!>))*?)>>\s*stream\r?\n/g)) {
    const dict = m[2];
    const num = (key: string) => Number(new RegExp(`/${key}\\s+(\\d+)`).exec(dict)?.[1] ?? NaN);
    const start = m.index! + m[0].length;
    const raw = pdf.subarray(start, start + num('Length'));
    let varied = NaN;
    if (/\/FlateDecode/.test(dict)) {
      const data = inflateSync(raw);
      let differ = 0;
      const channels = /DeviceGray/.test(dict) ? 1 : 3;
      for (let i = 0; i < data.length; i += channels) if (data[i] !== data[0] || data[i + channels - 1] !== data[channels - 1]) differ++;
      varied = differ / (data.length / channels);
    }
    images.push({ width: num('Width'), height: num('Height'), mask: masks.has(m[1]), varied });
  }
  return { pages, images };
}

test('?print: one still per widget at 2× with its description as alt, controls hidden, and the PDF has a page per chapter and one picture per widget', async ({ page }, testInfo) => {
  // Mounting all twenty widgets and drawing every view twice at 2× with 4× multisampling under SwiftShader.
  test.setTimeout(420_000);
  const problems = watchConsole(page);
  const started = Date.now();
  await page.goto('./?print&test=1');
  await page.waitForFunction(() => document.documentElement.dataset.printReady !== undefined, null, { timeout: 360_000 });
  const ready = Date.now() - started;
  expect(Number(await page.evaluate(() => document.documentElement.dataset.printReady))).toBe(WIDGETS.length);
  await expect(page.locator('[data-widget]')).toHaveCount(WIDGETS.length);
  const stills = await readStills(page);
  expectStills(stills);
  await expect(page.locator('.ib-print-missing')).toHaveCount(0);

  await page.emulateMedia({ media: 'print' });
  // Interactive-only parts are hidden; the caption and the formula with its numbers stay.
  for (const hidden of ['.ib-toc', '.ib-page-tools', '.ib-widget-bar', '.ib-widget .ib-button', '.ib-widget input[type="range"]', '.ib-handle', 'canvas.ib-stage-canvas']) {
    const shown = await page.locator(hidden).evaluateAll((els) => els.filter((e) => getComputedStyle(e).display !== 'none').length);
    expect(shown, hidden).toBe(0);
  }
  for (const w of WIDGETS) {
    const frame = page.locator(`[data-widget="${w.id}"]`);
    await expect(frame.locator('.ib-area-caption').first(), w.id).toBeVisible();
    await expect(frame.locator('img.ib-print-still'), w.id).toBeVisible();
  }
  await expect(page.locator('.ib-chapter')).toHaveCount(CHAPTERS_SHOWN);
  const breaks = await page.locator('.ib-chapter').evaluateAll((els) => els.map((e) => getComputedStyle(e).breakBefore));
  expect(breaks).toEqual(['auto', ...Array(CHAPTERS_SHOWN - 1).fill('page')]);

  const printing = Date.now();
  const pdf = await page.pdf({ preferCSSPageSize: true });
  // Kept in test-results/ to look at.
  writeFileSync(testInfo.outputPath('handout.pdf'), pdf);
  console.log(`print.spec: handout ready after ${ready} ms, PDF in ${Date.now() - printing} ms`);
  const { pages, images } = readPdf(pdf);
  const pictures = images.filter((i) => !i.mask);
  console.log(`print.spec: ${pdf.length} bytes, ${pages} pages, ${pictures.length} pictures (${images.length - pictures.length} masks), sizes ${pictures.map((p) => `${p.width}×${p.height}`).join(' ')}`);
  expect(pages).toBeGreaterThanOrEqual(CHAPTERS_SHOWN);
  // The stills themselves, one per widget, at their print resolution.
  expect(pictures.length).toBe(WIDGETS.length);
  expect(pictures.map((p) => `${p.width}×${p.height}`).sort()).toEqual(stills.map((s) => s.size).sort());
  for (const p of pictures) {
    // Not one flat colour: a figure was drawn in every frame.
    expect(p.varied).toBeGreaterThan(0.004);
  }
  expect(problems).toEqual([]);
});

test('Ctrl+P on the lecture page mounts every widget and draws its stills light in the handout layout before the print dialog; afterprint restores the dark page', async ({ page }) => {
  test.setTimeout(420_000);
  const problems = watchConsole(page);
  // The dialog itself cannot be driven headless: window.print records that it was asked for, with the page as it is then.
  await page.addInitScript(() => {
    window.print = () => {
      const root = document.documentElement;
      (window as unknown as { printedWith: unknown }).printedWith = {
        layout: root.classList.contains('ib-print'),
        scheme: root.dataset.scheme,
        stills: document.querySelectorAll('img.ib-print-still').length,
      };
    };
  });
  await page.goto('./?test=1&scheme=dark');
  await page.waitForFunction(() => window.__inbetween?.state('transforms') != null);
  await expect(page.locator('.ib-widget-pending')).not.toHaveCount(0);
  // The browser's own Print menu sends only beforeprint: the print code, fetched once the page is idle (after
  // the load event, which comes before the app starts), draws stills of the widgets mounted by then.
  await page.waitForFunction(() => performance.getEntriesByType('resource').some((e) => /\/print-[\w-]+\.js$/.test(e.name)), null, { timeout: 30_000 });
  await expect
    .poll(async () => {
      await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
      const stills = await page.locator('img.ib-print-still').count();
      await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
      return stills;
    })
    .toBeGreaterThan(0);
  await expect(page.locator('.ib-widget-pending')).not.toHaveCount(0);
  await page.keyboard.press('Control+p');
  const printed = await page.waitForFunction(() => (window as unknown as { printedWith?: unknown }).printedWith, null, { timeout: 360_000 });
  expect(await printed.jsonValue()).toEqual({ layout: true, scheme: 'light', stills: WIDGETS.length });
  expect(await page.locator('.ib-widget-pending').count()).toBe(0);
  expectStills(await readStills(page));

  await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
  await expect(page.locator('img.ib-print-still')).toHaveCount(0);
  await expect(page.locator('.ib-print-anchor')).toHaveCount(0);
  expect(await page.evaluate(() => ({ layout: document.documentElement.classList.contains('ib-print'), scheme: document.documentElement.dataset.scheme }))).toEqual({ layout: false, scheme: 'dark' });
  // The widgets are the page's again: mounted, and drawn by the live canvas.
  const frames = await page.evaluate(() => window.__inbetween.frames());
  await page.evaluate(() => window.__inbetween.action('hermite', 'tForward'));
  await page.waitForFunction((f) => window.__inbetween.frames() > f, frames);
  expect(problems).toEqual([]);
});

test('?print without WebGL2: no picture and no error, every widget prints its description, caption and formulas', async ({ page }) => {
  test.setTimeout(240_000);
  const problems = watchConsole(page);
  await page.addInitScript(() => {
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      if (type === 'webgl2') return null;
      return (original as (this: HTMLCanvasElement, ...args: unknown[]) => unknown).call(this, type, ...rest);
    } as typeof original;
  });
  await page.goto('./?print&test=1');
  await page.waitForFunction(() => document.documentElement.dataset.printReady !== undefined, null, { timeout: 200_000 });
  expect(await page.evaluate(() => document.documentElement.dataset.printReady)).toBe('0');
  await expect(page.locator('img.ib-print-still')).toHaveCount(0);
  for (const w of WIDGETS) {
    const frame = page.locator(`[data-widget="${w.id}"]`);
    const current = (await frame.locator('.ib-figure-description').textContent()) ?? '';
    expect(current.length, w.id).toBeGreaterThan(20);
    await expect(frame.locator('.ib-print-missing'), w.id).toHaveText(`${w.strings.en.description} ${current}`);
    await expect(frame.locator('.ib-area-caption').first(), w.id).toBeVisible();
  }
  const pdf = await page.pdf({ preferCSSPageSize: true });
  const { pages, images } = readPdf(pdf);
  expect(pages).toBeGreaterThanOrEqual(CHAPTERS_SHOWN);
  expect(images).toEqual([]);
  expect(problems).toEqual([]);
});
