import { expect, test, type Frame, type Page } from '@playwright/test';
import { differingPixels, dragHandle, openWidget, settle, watchConsole, widgetProbe, widgetState } from './helpers';

/**
 * Windows in sync (`?sync=<name>`, src/app/sync.ts): pages of ONE browser context (a BroadcastChannel is
 * per origin and context) show the same widget; a change in one shows in the others, a page opened later
 * takes the current state, closing one leaves the rest working, and nothing echoes back and forth.
 */
interface SyncStats {
  sent: number;
  replies: number;
  applied: number;
  received: number;
}
const stats = (page: Page, id: string) =>
  page.evaluate((wid) => (window.__inbetween as unknown as { syncStats(id: string): SyncStats | null }).syncStats(wid), id);

interface HermiteState {
  p0: number[];
  p1: number[];
  v0: number[];
  v1: number[];
  t: number;
}
/** The fields as their link writes them (3 decimals): what a peer receives. */
const asLink = (s: HermiteState) => JSON.stringify([s.p0, s.p1, s.v0, s.v1, s.t].map((v) => (Array.isArray(v) ? v.map((x) => x.toFixed(3)) : v.toFixed(3))));
const picture = (page: Page) => page.locator('[data-widget="hermite"] .ib-view-host').first().screenshot();
const SYNC = { sync: 'lecture' };

test('hermite in three windows: a mouse drag and a t step follow, a late window takes the state, closing one leaves the rest in sync, no echo', async ({ page, context }) => {
  test.setTimeout(90_000);
  const a = page;
  const b = await context.newPage();
  const problems = [...[a, b].map(watchConsole)];
  await openWidget(a, 'hermite', SYNC);
  await openWidget(b, 'hermite', SYNC);
  const bBefore = await picture(b);

  // A drag with the mouse in A: B's state and picture follow.
  await dragHandle(a, 'p1', -60, 80);
  const dragged = await widgetState<HermiteState>(a, 'hermite');
  expect(dragged.p1[0]).toBeLessThan(3 - 0.5);
  await expect.poll(async () => asLink(await widgetState<HermiteState>(b, 'hermite'))).toBe(asLink(dragged));
  await settle(b);
  const bAfter = await picture(b);
  expect(differingPixels(bBefore, bAfter)).toBeGreaterThan(2000);
  // The two views match, once A's dragged handle has lost its hover and focus ring: B shows the link's 3
  // decimals of A's position, a shift far below a pixel (~130 of 355 000 pixels antialiased differently).
  await a.mouse.move(2, 2);
  await a.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await settle(a);
  expect(differingPixels(await picture(a), bAfter)).toBeLessThan(300);

  // A step of t (the ';' key) in B: A follows.
  await b.keyboard.press(';');
  const stepped = await widgetState<HermiteState>(b, 'hermite');
  expect(stepped.t).not.toBeCloseTo(dragged.t, 3);
  await expect.poll(async () => (await widgetState<HermiteState>(a, 'hermite')).t).toBeCloseTo(stepped.t, 3);

  // No echo: each window sent only its own changes, applied only the other's; then everything is quiet.
  await a.waitForTimeout(400);
  const [sa, sb] = [await stats(a, 'hermite'), await stats(b, 'hermite')];
  expect(sa!.applied).toBe(1);
  expect(sb!.sent).toBe(1);
  expect(sa!.sent).toBeGreaterThanOrEqual(1); // the drag: one message per frame, however many moves
  await a.waitForTimeout(600);
  expect(await stats(a, 'hermite')).toEqual(sa);
  expect(await stats(b, 'hermite')).toEqual(sb);

  // A window opened later, with other values in its link, takes the lecture's state.
  const c = await context.newPage();
  problems.push(watchConsole(c));
  await openWidget(c, 'hermite', { ...SYNC, t: '0.9', p0: '0,0' });
  const now = await widgetState<HermiteState>(a, 'hermite');
  await expect.poll(async () => asLink(await widgetState<HermiteState>(c, 'hermite'))).toBe(asLink(now));
  expect((await stats(c, 'hermite'))!.sent).toBe(0);

  // Closing A leaves B and C in sync: a drag in C shows in B.
  await a.close();
  await dragHandle(c, 'p0', 50, -40);
  const late = await widgetState<HermiteState>(c, 'hermite');
  expect(late.p0[0]).toBeGreaterThan(now.p0[0] + 0.5);
  await expect.poll(async () => asLink(await widgetState<HermiteState>(b, 'hermite'))).toBe(asLink(late));
  expect(problems.flat()).toEqual([]);
});

test('arm in two windows: a step follows and lands on the same pose; Copy link keeps sync; a bad name gets the notice', async ({ page, context }) => {
  test.setTimeout(60_000);
  const a = page;
  const b = await context.newPage();
  const problems = [a, b].map(watchConsole);
  await openWidget(a, 'arm', SYNC);
  const frameB = await openWidget(b, 'arm', SYNC);
  await a.locator('.ib-widget').click({ position: { x: 5, y: 5 } });
  await a.keyboard.press('n');
  await a.keyboard.press('n');
  await expect.poll(async () => (await widgetState<{ step: number }>(b, 'arm')).step).toBe(2);
  await expect(frameB.locator('.ib-steps-counter')).toContainText('3');
  // B's transition settles on the same pose as A's.
  await expect.poll(async () => (await widgetProbe<{ position: number }>(b, 'arm')).position).toBe(2);
  const [pa, pb] = [await widgetProbe<{ forearm: number[][] }>(a, 'arm'), await widgetProbe<{ forearm: number[][] }>(b, 'arm')];
  for (let r = 0; r < 3; r++) for (let col = 0; col < 3; col++) expect(pb.forearm[r][col]).toBeCloseTo(pa.forearm[r][col], 9);
  expect((await stats(b, 'arm'))!.sent).toBe(0);

  await frameB.getByRole('button', { name: /^copy( embed)? link$/i }).click();
  const link = new URL(await frameB.locator('.ib-link-out').inputValue());
  expect(link.searchParams.get('sync')).toBe('lecture');
  expect(link.searchParams.get('step')).toBe('2');

  // A malformed name: the usual notice, and this window stays out of the sync.
  await b.goto('./?embed=arm&test=1&sync=two%20words');
  await expect(b.locator('[data-widget="arm"] .ib-notice')).toContainText('is not a sync name');
  await expect.poll(() => stats(b, 'arm')).toBeNull();
  expect(problems.flat()).toEqual([]);
});

interface DeckWindow {
  deck: {
    isReady(): boolean;
    getPlugin(id: 'notes'): { open(): void };
    getPlugin(id: 'inbetween'): { request(iframe: HTMLIFrameElement, m: { type: string }): Promise<{ state: Record<string, unknown> }> };
  };
}
/** A widget's state in a deck (frame), asked through the protocol by the deck's plugin. */
const deckState = (deck: Page | Frame, iframeId: string) =>
  deck.evaluate(async (fid) => {
    const reply = await (window as unknown as DeckWindow).deck.getPlugin('inbetween').request(document.getElementById(fid) as HTMLIFrameElement, { type: 'inbetween:getState' });
    return reply.state as unknown as HermiteState;
  }, iframeId);

test('the example deck: reveal.js speaker view shows the dragged widget identically; its next-slide preview stays out', async ({ page, context }) => {
  test.setTimeout(120_000);
  const problems = watchConsole(page);
  await page.goto('./examples/deck.html#/1');
  await page.waitForFunction(() => (window as unknown as Partial<DeckWindow>).deck?.isReady() === true);
  const main = page.frameLocator('#hermite');
  await expect(main.locator('.ib-widget .ib-view-host').first()).toBeVisible({ timeout: 30_000 });

  // The speaker view (what S opens): a popup with the current slide and the next one, each a deck of its own.
  const [speaker] = await Promise.all([context.waitForEvent('page'), page.evaluate(() => (window as unknown as DeckWindow).deck.getPlugin('notes').open())]);
  problems.push(...watchConsole(speaker));
  const current = speaker.frameLocator('#current-slide iframe');
  await expect(current.frameLocator('#hermite').locator('.ib-widget .ib-view-host').first()).toBeAttached({ timeout: 60_000 });
  await expect(speaker.frameLocator('#upcoming-slide iframe').frameLocator('#hermite').locator('.ib-widget .ib-view-host').first()).toBeAttached({ timeout: 60_000 });
  const deckFrame = (marker: string) => speaker.frames().find((f) => f.url().includes('deck.html') && f.url().includes(marker))!;
  await expect.poll(() => deckFrame('postMessageEvents=true')?.evaluate(() => (window as unknown as Partial<DeckWindow>).deck?.isReady() === true) ?? false).toBe(true);
  await expect.poll(() => deckFrame('controls=false')?.evaluate(() => (window as unknown as Partial<DeckWindow>).deck?.isReady() === true) ?? false).toBe(true);

  // The lecturer drags p1 in the deck with the mouse.
  const box = (await main.locator('[data-handle="p1"]').boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 - 60, box.y + box.height / 2 + 50, { steps: 8 });
  await page.mouse.up();
  const dragged = await deckState(page, 'hermite');
  expect(dragged.p1[0]).toBeLessThan(3 - 0.3);
  // The speaker view's current slide follows; the preview of the next slide is not in the sync.
  await expect.poll(async () => asLink(await deckState(deckFrame('postMessageEvents=true'), 'hermite'))).toBe(asLink(dragged));
  const preview = deckFrame('controls=false');
  expect(await preview.evaluate(() => (document.getElementById('hermite') as HTMLIFrameElement).src)).not.toContain('sync=');
  expect((await deckState(preview, 'hermite')).p1).toEqual([3, 1]);
  expect(problems).toEqual([]);
});
