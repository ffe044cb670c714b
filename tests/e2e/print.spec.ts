import { expect, test, type Page } from '@playwright/test';
import { inflateSync } from 'node:zlib';
import { CHAPTERS } from '../../src/widgets/chapters';
import { WIDGETS } from '../../src/widgets/registry';
import { watchConsole } from './helpers';

/**
 * Printed handouts (src/app/print.ts): `?print` shows the lecture page as a handout, every widget's views
 * replaced by stills at print resolution with the widget's description as the figure's alternative text;
 * Ctrl+P on the normal page prepares the same before the print dialog opens. The PDF Chromium prints is
 * read back: its pages and the images it embeds.
 */

/** The lecture page shows every chapter with a widget, and the summary (src/app/lecture-page.ts). */
const CHAPTERS_SHOWN = CHAPTERS.filter((c) => c.id === 'summary' || WIDGETS.some((w) => w.chapter === c.id)).length;

interface Still {
  widget: string;
  figure: boolean;
  alt: string;
  /** Its pixel size ("1356×716"). */
  size: string;
  /** The image's pixels over its CSS box size (print resolution). */
  scaleX: number;
  scaleY: number;
  /** Share of pixels that differ clearly from the picture's most common colour (its background). */
  ink: number;
  /** Brightness 0–255 of that background. */
  background: number;
}

/** Every still on the page, decoded in the page into a canvas and measured. */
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
      const data = c.getImageData(0, 0, canvas.width, canvas.height).data;
      // Every third pixel is plenty to tell a figure from a flat frame (and quick on a busy machine).
      const STRIDE = 12;
      const counts = new Map<number, number>();
      for (let i = 0; i < data.length; i += STRIDE) {
        const key = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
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
      const box = img.getBoundingClientRect();
      out.push({
        widget: img.closest<HTMLElement>('[data-widget]')!.dataset.widget!,
        figure: img.dataset.figure === 'true',
        alt: img.alt,
        size: `${img.naturalWidth}×${img.naturalHeight}`,
        scaleX: img.naturalWidth / box.width,
        scaleY: img.naturalHeight / box.height,
        ink: ink / (data.length / STRIDE),
        background: (br + bgG + bb) / 3,
      });
    }
    return out;
  });
}

/** Every widget has exactly one figure still with its description as alt, and every still has ink. */
function expectStills(stills: Still[], viewCount: number): void {
  expect(stills.length).toBe(viewCount);
  for (const w of WIDGETS) {
    const figures = stills.filter((s) => s.widget === w.id && s.figure);
    expect(figures.map((s) => s.alt), w.id).toEqual([w.strings.en.description]);
  }
  for (const s of stills) {
    expect(s.alt.length, s.widget).toBeGreaterThan(10);
    expect(s.scaleX, s.widget).toBeCloseTo(2, 1);
    expect(s.scaleY, s.widget).toBeCloseTo(2, 1);
    // A drawn figure: curves, discs, arms, meshes — more than a few stray pixels, on a light background.
    expect(s.ink, s.widget).toBeGreaterThan(0.004);
    expect(s.background, s.widget).toBeGreaterThan(200);
  }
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

test('?print: every widget is a still at 2× with its description as alt, controls hidden, and the PDF has a page per chapter and one picture per view', async ({ page }) => {
  // Mounting all twenty widgets and drawing every view twice at 2× with 4× multisampling under SwiftShader.
  test.setTimeout(420_000);
  const problems = watchConsole(page);
  const started = Date.now();
  await page.goto('./?print&test=1');
  await page.waitForFunction(() => document.documentElement.dataset.printReady !== undefined, null, { timeout: 360_000 });
  const ready = Date.now() - started;
  const views = await page.locator('.ib-view-host').count();
  expect(Number(await page.evaluate(() => document.documentElement.dataset.printReady))).toBe(views);
  await expect(page.locator('[data-widget]')).toHaveCount(WIDGETS.length);
  const stills = await readStills(page);
  expectStills(stills, views);

  await page.emulateMedia({ media: 'print' });
  // Interactive-only parts are hidden; the caption and the formula with its numbers stay.
  for (const hidden of ['.ib-toc', '.ib-page-tools', '.ib-widget-bar', '.ib-widget .ib-button', '.ib-widget input[type="range"]', '.ib-handle', 'canvas.ib-stage-canvas']) {
    const shown = await page.locator(hidden).evaluateAll((els) => els.filter((e) => getComputedStyle(e).display !== 'none').length);
    expect(shown, hidden).toBe(0);
  }
  for (const w of WIDGETS) {
    const frame = page.locator(`[data-widget="${w.id}"]`);
    await expect(frame.locator('.ib-area-caption').first(), w.id).toBeVisible();
    await expect(frame.locator('img.ib-print-still').first(), w.id).toBeVisible();
  }
  await expect(page.locator('.ib-chapter')).toHaveCount(CHAPTERS_SHOWN);
  const breaks = await page.locator('.ib-chapter').evaluateAll((els) => els.map((e) => getComputedStyle(e).breakBefore));
  expect(breaks).toEqual(['auto', ...Array(CHAPTERS_SHOWN - 1).fill('page')]);

  const printing = Date.now();
  const pdf = await page.pdf({ preferCSSPageSize: true });
  console.log(`print.spec: handout ready after ${ready} ms, PDF in ${Date.now() - printing} ms`);
  const { pages, images } = readPdf(pdf);
  const pictures = images.filter((i) => !i.mask);
  console.log(`print.spec: ${pdf.length} bytes, ${pages} pages, ${pictures.length} pictures (${images.length - pictures.length} masks), sizes ${pictures.map((p) => `${p.width}×${p.height}`).join(' ')}`);
  expect(pages).toBeGreaterThanOrEqual(CHAPTERS_SHOWN);
  // The stills themselves, at their print resolution.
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
        figures: document.querySelectorAll('img.ib-print-still[data-figure="true"]').length,
      };
    };
  });
  await page.goto('./?test=1&scheme=dark');
  await page.waitForFunction(() => window.__inbetween?.state('transforms') != null);
  await expect(page.locator('.ib-widget-pending')).not.toHaveCount(0);
  await page.keyboard.press('Control+p');
  const printed = await page.waitForFunction(() => (window as unknown as { printedWith?: unknown }).printedWith, null, { timeout: 360_000 });
  expect(await printed.jsonValue()).toEqual({ layout: true, scheme: 'light', figures: WIDGETS.length });
  expect(await page.locator('.ib-widget-pending').count()).toBe(0);
  const views = await page.locator('.ib-view-host').count();
  expectStills(await readStills(page), views);

  await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
  await expect(page.locator('img.ib-print-still')).toHaveCount(0);
  expect(await page.evaluate(() => ({ layout: document.documentElement.classList.contains('ib-print'), scheme: document.documentElement.dataset.scheme }))).toEqual({ layout: false, scheme: 'dark' });
  // The widgets are the page's again: mounted, and drawn by the live canvas.
  const frames = await page.evaluate(() => window.__inbetween.frames());
  await page.evaluate(() => window.__inbetween.action('hermite', 'tForward'));
  await page.waitForFunction((f) => window.__inbetween.frames() > f, frames);
  expect(problems).toEqual([]);
});
