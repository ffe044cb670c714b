import { expect, test, type Download, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { embedUrl, waitForWidget, watchConsole } from './helpers';


/** openWidget with room for a busy machine: the first mount may take longer than expect's 10 s. */
async function openSlowly(page: Page, id: string, params: Record<string, string> = {}) {
  await page.goto(embedUrl(id, params));
  await expect(page.locator(`[data-widget="${id}"] .ib-view-host`).first()).toBeVisible({ timeout: 60_000 });
  return waitForWidget(page, id);
}

/** The widget bar's handout exports: PNG at 2× the figure's size, SVG of the 2D figure with the curve. */
const read = async (d: Download) => readFileSync((await d.path())!);

test('Export PNG is twice the view’s size and shows the figure; Export SVG parses and draws the curve through p0 and p1', async ({ page }) => {
  // Rendering 2× with 4× multisampling on the CPU (SwiftShader) and encoding the PNG take a while.
  test.setTimeout(150_000);
  const problems = watchConsole(page);
  const frame = await openSlowly(page, 'hermite');
  const view = frame.locator('.ib-view-host').first();
  const box = (await view.boundingBox())!;
  // In a slide the exports wait in the bar until it is hovered (the bar stays small on the projector).
  await expect(frame.locator('.ib-export-png')).toBeHidden();
  await frame.locator('.ib-widget-bar').hover();

  const [pngDownload] = await Promise.all([page.waitForEvent('download', { timeout: 100_000 }), frame.locator('.ib-export-png').click()]);
  expect(pngDownload.suggestedFilename()).toBe('hermite.png');
  const png = PNG.sync.read(await read(pngDownload));
  expect(png.width).toBe(Math.round(box.width) * 2);
  expect(png.height).toBe(Math.round(box.height) * 2);
  // Not blank: the curve's dark ink and coloured handles on the white background.
  let ink = 0;
  let white = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
    if (r < 80 && g < 80 && b < 80) ink++;
    if (r > 245 && g > 245 && b > 245) white++;
  }
  expect(ink).toBeGreaterThan(500);
  expect(white).toBeGreaterThan(png.width * png.height * 0.5);

  const [svgDownload] = await Promise.all([page.waitForEvent('download', { timeout: 100_000 }), frame.locator('.ib-export-svg').click()]);
  expect(svgDownload.suggestedFilename()).toBe('hermite.svg');
  const svg = (await read(svgDownload)).toString('utf8');
  // Where p0 and p1 are on screen (their handles' centres, view-local px): the curve runs from one to the other.
  const handleAt = async (name: string) => {
    const b = (await frame.locator(`[data-handle="${name}"]`).boundingBox())!;
    return [b.x + b.width / 2 - box.x, b.y + b.height / 2 - box.y];
  };
  const p0 = await handleAt('p0');
  const p1 = await handleAt('p1');
  const parsed = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    if (doc.querySelector('parsererror')) return null;
    const root = doc.documentElement;
    // The longest stroke in the curve's colour is Q(t).
    const lines = [...doc.querySelectorAll('path.ib-svg-line')].map((p) => ({ stroke: p.getAttribute('stroke'), points: (p.getAttribute('d') ?? '').match(/-?\d+(\.\d+)?/g)!.map(Number) }));
    const curve = lines.filter((l) => l.stroke === '#1d2430').sort((a, b) => b.points.length - a.points.length)[0];
    return { tag: root.tagName, width: Number(root.getAttribute('width')), lines: lines.length, curve: curve?.points ?? [], labels: doc.querySelectorAll('.ib-svg-labels text').length };
  }, svg);
  expect(parsed).not.toBeNull();
  expect(parsed!.tag).toBe('svg');
  expect(parsed!.width).toBe(Math.round(box.width));
  expect(parsed!.labels).toBeGreaterThan(3);
  const pts = parsed!.curve;
  expect(pts.length).toBeGreaterThan(100);
  const first = pts.slice(0, 2);
  const last = pts.slice(-2);
  expect(Math.hypot(first[0] - p0[0], first[1] - p0[1])).toBeLessThan(1.5);
  expect(Math.hypot(last[0] - p1[0], last[1] - p1[1])).toBeLessThan(1.5);
  // The handles' discs keep their colours (each instance's own, over a white material): the small filled shapes
  // about p0 and p1 are not all white, and they differ from each other.
  const discFills = await page.evaluate(
    ({ text, centres }) => {
      const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
      const shapes = [...doc.querySelectorAll('path')].filter((p) => p.getAttribute('fill') !== 'none');
      return centres.map(([cx, cy]) =>
        shapes
          .filter((p) => {
            const n = (p.getAttribute('d') ?? '').match(/-?\d+(\.\d+)?/g)!.map(Number);
            const xs = n.filter((_, i) => i % 2 === 0);
            const ys = n.filter((_, i) => i % 2 === 1);
            const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
            // One disc of this path's is about the centre (a path holds a run of discs of one colour).
            return xs.some((x, i) => Math.hypot(x - cx, ys[i] - cy) < 12) && x0 <= cx + 12 && x1 >= cx - 12 && y0 <= cy + 12 && y1 >= cy - 12;
          })
          .map((p) => p.getAttribute('fill')),
      );
    },
    { text: svg, centres: [p0, p1] },
  );
  const coloured = discFills.map((fills) => fills.filter((f) => f !== '#ffffff'));
  expect(coloured[0], `fills about p0: ${discFills[0].join(' ')}`).not.toEqual([]);
  expect(coloured[1], `fills about p1: ${discFills[1].join(' ')}`).not.toEqual([]);
  expect(coloured[0]).not.toEqual(coloured[1]);
  expect(problems).toEqual([]);
});
