import { expect, test, type Page } from '@playwright/test';
import { watchConsole } from './helpers';

/**
 * The example reveal.js deck (examples/deck.html, built into dist/examples/): real reveal.js from npm, the
 * widgets in iframes, fragments stepping the arm through examples/inbetween-plugin.js, and a clicker's
 * PageDown pressed inside a focused widget moving the deck on.
 */
interface DeckWindow {
  deck: {
    isReady(): boolean;
    slide(h: number, v?: number, f?: number): void;
    getIndices(): { h: number; v: number; f?: number };
    getPlugin(id: string): { request(iframe: HTMLIFrameElement, m: { type: string }): Promise<{ state: Record<string, unknown> }> };
  };
}

/** The arm's step, asked through the protocol (inbetween:getState → inbetween:state) by the plugin. */
const armStep = (page: Page) =>
  page.evaluate(async () => {
    const deck = (window as unknown as DeckWindow).deck;
    const reply = await deck.getPlugin('inbetween').request(document.getElementById('arm') as HTMLIFrameElement, { type: 'inbetween:getState' });
    return reply.state.step as number;
  });
const indices = (page: Page) => page.evaluate(() => (window as unknown as DeckWindow).deck.getIndices());

test('the example deck: widgets load in reveal.js, fragments step the arm, PageDown in a focused widget advances the deck', async ({ page }) => {
  test.setTimeout(120_000);
  const problems = watchConsole(page);
  await page.goto('./examples/deck.html');
  await page.waitForFunction(() => (window as unknown as Partial<DeckWindow>).deck?.isReady() === true);
  // Every slide's widget mounts in its iframe.
  for (const id of ['hermite', 'arm', 'third']) await expect(page.frameLocator(`#${id}`).locator('.ib-widget .ib-view-host').first()).toBeAttached({ timeout: 30_000 });

  // To the arm slide: no fragment shown yet, so the arm is at its first step.
  await page.evaluate(() => (window as unknown as DeckWindow).deck.slide(2));
  const arm = page.frameLocator('#arm');
  await expect(arm.locator('.ib-view-host').first()).toBeVisible();
  await expect.poll(() => armStep(page)).toBe(0);
  // A fragment (the deck's → key) steps the construction.
  await page.locator('body').press('ArrowRight');
  await expect.poll(() => armStep(page)).toBe(1);
  await expect(arm.locator('.ib-steps-counter')).toContainText('2');

  // The clicker's PageDown while a handle in the widget has focus goes to the deck: the next fragment.
  await arm.locator('[data-handle="S"]').focus();
  await page.keyboard.press('PageDown');
  await expect.poll(() => armStep(page)).toBe(2);
  expect((await indices(page)).h).toBe(2);
  await page.keyboard.press('PageUp');
  await expect.poll(() => armStep(page)).toBe(1);

  // On the Hermite slide, PageDown inside its focused widget moves to the arm slide, whose fragments start
  // hidden again: the plugin puts the arm back at its first step.
  await page.evaluate(() => (window as unknown as DeckWindow).deck.slide(1));
  const hermite = page.frameLocator('#hermite');
  await hermite.locator('[data-handle="p0"]').focus();
  await page.keyboard.press('PageDown');
  await expect.poll(async () => (await indices(page)).h).toBe(2);
  await expect.poll(() => armStep(page)).toBe(0);
  expect(problems).toEqual([]);
});
