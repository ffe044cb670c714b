import { expect, test, type Page } from '@playwright/test';
import { openWidget, watchConsole, widgetProbe } from './helpers';

interface Probe { frames: number; counter: string; summary: string; dots: number }
const probe = (page: Page) => widgetProbe<Probe>(page, 'keyframes');

test('look', async ({ page }) => {
  const problems = watchConsole(page);
  await openWidget(page, 'keyframes');
  await page.screenshot({ path: '/tmp/kf/look.png' });
  console.log(JSON.stringify(await probe(page)).slice(0, 300));
  expect(problems).toEqual([]);
});
