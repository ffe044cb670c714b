import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { embedUrl, settle, waitForWidget, watchConsole, widgetState } from './helpers';


/** openWidget with room for a busy machine: the first mount may take longer than expect's 10 s. */
async function openSlowly(page: Page, id: string, params: Record<string, string> = {}) {
  await page.goto(embedUrl(id, params));
  await expect(page.locator(`[data-widget="${id}"] .ib-view-host`).first()).toBeVisible({ timeout: 60_000 });
  return waitForWidget(page, id);
}

/** Presenting: the dark scheme (light and projector theme), and prefers-reduced-motion against autoplay. */

/** Mean brightness (0–255) of a corner of the view, away from the curve: the view's background. */
async function viewBackground(page: Page, id: string): Promise<number> {
  const shot = PNG.sync.read(await page.locator(`[data-widget="${id}"] .ib-view-host`).first().screenshot());
  let sum = 0;
  let n = 0;
  for (let y = 4; y < 24; y++) for (let x = shot.width - 40; x < shot.width - 8; x++) {
    const i = (y * shot.width + x) * 4;
    sum += (shot.data[i] + shot.data[i + 1] + shot.data[i + 2]) / 3;
    n++;
  }
  return sum / n;
}

test('the dark scheme: a toggle on the lecture page, in the URL, remembered, for the projector theme too', async ({ page }) => {
  test.setTimeout(180_000);
  const problems = watchConsole(page);
  await page.goto('./?test=1#hermite');
  await expect(page.locator('[data-widget="hermite"] .ib-view-host').first()).toBeVisible({ timeout: 60_000 });
  await waitForWidget(page, 'hermite');
  expect(await viewBackground(page, 'hermite')).toBeGreaterThan(230);
  await page.locator('#scheme-button').click();
  await expect(page.locator('html')).toHaveAttribute('data-scheme', 'dark');
  await expect(page.locator('#scheme-button')).toHaveAttribute('aria-pressed', 'true');
  expect(new URL(page.url()).searchParams.get('scheme')).toBe('dark');
  await waitForWidget(page, 'hermite');
  // The widgets of the lecture page are mounted again in the new scheme while others above still mount and
  // move the page (once, under load, the first look caught the view between two of its frames).
  await expect.poll(() => viewBackground(page, 'hermite'), { timeout: 10_000 }).toBeLessThan(40);
  // The page around it is dark as well.
  const bg = await page.evaluate(() => getComputedStyle(document.body).backgroundColor);
  expect(bg).toBe('rgb(11, 13, 18)');
  // Remembered: a plain link opens dark, here an embed in the projector theme (black ground).
  await openSlowly(page, 'hermite', { theme: 'projector' });
  await expect(page.locator('html')).toHaveAttribute('data-scheme', 'dark');
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'projector');
  expect(await viewBackground(page, 'hermite')).toBeLessThan(10);
  // ?scheme=light wins over the remembered choice.
  await openSlowly(page, 'hermite', { scheme: 'light' });
  await expect(page.locator('html')).toHaveAttribute('data-scheme', 'light');
  expect(await viewBackground(page, 'hermite')).toBeGreaterThan(230);
  expect(problems).toEqual([]);
});

test.describe('autoplay', () => {
  test('autoplay=1 plays t, unless the viewer prefers reduced motion', async ({ browser }) => {
    test.setTimeout(120_000);
    for (const reducedMotion of ['no-preference', 'reduce'] as const) {
      const context = await browser.newContext({ reducedMotion, viewport: { width: 1280, height: 720 } });
      const page = await context.newPage();
      await openSlowly(page, 'hermite', { autoplay: '1', t: '0.1' });
      const t0 = (await widgetState<{ t: number }>(page, 'hermite')).t;
      if (reducedMotion === 'reduce') {
        for (let i = 0; i < 10; i++) await settle(page);
        expect((await widgetState<{ t: number }>(page, 'hermite')).t).toBe(0.1);
      } else {
        await expect.poll(async () => (await widgetState<{ t: number }>(page, 'hermite')).t).not.toBe(t0);
      }
      await context.close();
    }
  });
});
