import { expect, test } from '@playwright/test';
import { execSync } from 'node:child_process';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { darkPixels, waitForWidget, watchConsole } from './helpers';

/**
 * release/inbetween.html (npm run build:single): the whole lecture page in one file, opened from file://
 * with every request that is not the file itself or inline data refused. One page load, several widgets.
 */
test.beforeAll(() => {
  // Build the single file when it is missing or older than the sources (a no-op otherwise).
  execSync('node scripts/ensure-build.mjs --single', { stdio: 'inherit' });
});

test('the single file works from file:// with no network: several widgets mount and draw, no console errors', async ({ page }) => {
  test.setTimeout(120_000);
  const problems = watchConsole(page);
  const file = pathToFileURL(resolve('release/inbetween.html')).href;
  const requests: string[] = [];
  await page.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('data:') || url.split(/[?#]/)[0] === file) return route.continue();
    requests.push(url);
    return route.abort();
  });
  await page.goto(`${file}?test=1#hermite`);
  for (const id of ['hermite', 'arm', 'bezier']) {
    await page.locator(`section#${id}`).scrollIntoViewIfNeeded();
    const frame = await waitForWidget(page, id);
    // Drawn: the view shows the curve or the arm (dark ink on the light background), KaTeX typeset.
    const shot = await frame.locator('.ib-view-host').first().screenshot();
    expect(darkPixels(shot, 120), id).toBeGreaterThan(150);
    await expect(frame.locator('.katex').first()).toBeVisible();
  }
  // The KaTeX fonts came from the file itself (woff2 data URLs), so formulas use them.
  expect(await page.evaluate(() => document.fonts.check('16px KaTeX_Main'))).toBe(true);
  expect(await page.evaluate(() => [...document.fonts].some((f) => f.family.includes('KaTeX') && f.status === 'loaded'))).toBe(true);
  expect(requests).toEqual([]);
  expect(problems).toEqual([]);
});
