import { expect, test } from '@playwright/test';
import { existsSync } from 'node:fs';
import { WIDGETS } from '../../src/widgets/registry';
import { watchConsole } from './helpers';

// Chromium with its 3D APIs switched off: `getContext('webgl2')` gives null, as on a machine without a GPU
// driver or with WebGL disabled by policy. (A launch option forces its own worker, hence its own file.)
test.use({
  launchOptions: {
    executablePath: process.env.CHROMIUM_PATH || (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined),
    args: ['--disable-3d-apis', '--disable-webgl', '--no-sandbox', '--disable-background-networking', '--font-render-hinting=none'],
  },
});

test('every widget says what is missing and keeps its text, formulas and controls; nothing throws', async ({ page }) => {
  test.setTimeout(180_000);
  const problems = watchConsole(page);
  for (const { id } of WIDGETS) {
    await page.goto(`./?embed=${id}&test=1`);
    const frame = page.locator(`[data-widget="${id}"]`);
    await expect(frame.locator('.ib-no-webgl').first(), id).toContainText('WebGL2');
    await page.waitForFunction((wid) => window.__inbetween?.state(wid) != null, id);
    expect(await page.evaluate(() => document.querySelector('canvas.ib-stage-canvas'))).toBeNull();
    // The rest of the widget is there: controls and typeset text.
    expect(await frame.locator('button, input, select').count(), `${id} controls`).toBeGreaterThan(0);
    expect(((await frame.locator('.ib-widget-body').textContent()) ?? '').length, `${id} text`).toBeGreaterThan(40);
    // Its actions and state changes run without a renderer.
    await page.evaluate((wid) => {
      for (const a of ['next', 'prev', 'reset'] as const) window.__inbetween.action(wid, a);
    }, id);
    expect(await page.evaluate((wid) => window.__inbetween.failed(wid), id)).toBe(false);
  }
  expect(problems).toEqual([]);
});
