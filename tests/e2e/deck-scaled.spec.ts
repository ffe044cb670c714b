import { expect, test, type Page } from '@playwright/test';
import { HIT_RADIUS_PX } from '../../src/render/theme';
import { settle, watchConsole } from './helpers';

/**
 * The example reveal.js deck (examples/deck.html, served from dist/examples/ like tests/e2e/deck.spec.ts) in a
 * small window: reveal.js scales the 1280×760 slides by a CSS transform to about 0.6. A handle dragged by the
 * mouse lands under the pointer, and the widget — told the scale by examples/inbetween-plugin.js
 * (inbetween:scale) — keeps its hit targets, focus ring and bar buttons at their usual size on screen.
 * Every on-screen measure is computed here from the iframe's box in the deck page and the element's box inside
 * the iframe times the iframe's drawn scale, not taken from the widget.
 */
interface DeckWindow {
  deck: {
    isReady(): boolean;
    slide(h: number): void;
    getScale(): number;
    getPlugin(id: string): { request(iframe: HTMLIFrameElement, m: { type: string }): Promise<{ state: Record<string, unknown> }> };
  };
}

interface ScreenBox {
  readonly name: string;
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** The hermite widget's state, asked through the protocol by the plugin (inbetween:getState). */
const hermiteState = (page: Page) =>
  page.evaluate(async () => {
    const deck = (window as unknown as DeckWindow).deck;
    const reply = await deck.getPlugin('inbetween').request(document.getElementById('hermite') as HTMLIFrameElement, { type: 'inbetween:getState' });
    return reply.state as { p0: number[]; p1: number[] };
  });

/**
 * On-screen (deck page CSS px) boxes of the shown elements matching `selector` inside the hermite iframe,
 * and the iframe's drawn scale (its on-screen width over its layout width).
 */
const onScreen = (page: Page, selector: string) =>
  page.evaluate((sel) => {
    const iframe = document.getElementById('hermite') as HTMLIFrameElement;
    const frame = iframe.getBoundingClientRect();
    const scale = frame.width / iframe.offsetWidth;
    const originX = frame.left + iframe.clientLeft * scale;
    const originY = frame.top + iframe.clientTop * scale;
    const boxes: ScreenBox[] = [];
    for (const el of iframe.contentDocument!.querySelectorAll<HTMLElement>(sel)) {
      if (el.hidden || el.getClientRects().length === 0) continue;
      const r = el.getBoundingClientRect();
      const name = el.dataset.handle ?? el.className;
      boxes.push({ name, x: originX + r.left * scale, y: originY + r.top * scale, width: r.width * scale, height: r.height * scale });
    }
    return { scale, boxes };
  }, selector);

const centre = (b: ScreenBox) => ({ x: b.x + b.width / 2, y: b.y + b.height / 2 });

test.use({ viewport: { width: 800, height: 500 } });

test('a reveal.js deck scaled to ~0.6: a dragged handle lands under the pointer, hit targets, focus ring and bar keep their size on screen', async ({ page }) => {
  test.setTimeout(120_000);
  const problems = watchConsole(page);
  // Only the Hermite widget loads for real: the other slides' iframes get an empty page (deck.spec.ts runs
  // all three), which keeps this test to one widget's start-up on two busy cores.
  await page.route(/index\.html\?embed=(?!hermite)/, (route) => route.fulfill({ contentType: 'text/html', body: '<!doctype html><title>another slide</title>' }));
  // Straight to the Hermite slide (the deck's hash), so that no slide transition moves the iframe meanwhile.
  await page.goto('./examples/deck.html#/1');
  await page.waitForFunction(() => (window as unknown as Partial<DeckWindow>).deck?.isReady() === true);
  const widget = page.frameLocator('#hermite');
  await expect(widget.locator('[data-handle="p0"]')).toBeVisible({ timeout: 30_000 });
  // Typeset and still (KaTeX's fonts move the layout when they arrive): p0's box the same in two reads a
  // frame apart. On a busy machine the deck's three widgets take a while.
  await widget.locator('body').evaluate(() => document.fonts.ready.then(() => undefined));
  const p0At = async () => JSON.stringify((await onScreen(page, '[data-handle="p0"]')).boxes);
  await expect.poll(async () => (await p0At()) === (await settle(page), await p0At()), { timeout: 30_000 }).toBe(true);

  // reveal.js's scale, read from the slides' transform, is ~0.6; the iframe is drawn at that scale.
  const slidesScale = await page.evaluate(() => new DOMMatrix(getComputedStyle(document.querySelector('.reveal .slides')!).transform).a);
  expect(slidesScale).toBeGreaterThan(0.5);
  expect(slidesScale).toBeLessThan(0.7);
  expect(await page.evaluate(() => (window as unknown as DeckWindow).deck.getScale())).toBeCloseTo(slidesScale, 6);

  // A handle with no other near it keeps its hit radius HIT_RADIUS_PX on screen (a hit box of 2·24 px): p1,
  // 68 px from v1 on screen. Two near each other share the space between them (src/ui/handles.ts
  // spaceHandles), each box still ≥ 24 px (below): p0 and Q(t), at t = 0 on the same spot. The plugin's scale
  // message arrives after the widget's ready, hence the poll.
  const isolatedHitBox = async () => Math.min(...(await onScreen(page, '[data-handle="p1"]')).boxes.flatMap((b) => [b.width, b.height]));
  await expect.poll(isolatedHitBox).toBeGreaterThanOrEqual(2 * HIT_RADIUS_PX - 0.5);
  const { scale, boxes } = await onScreen(page, '[data-handle]');
  expect(scale).toBeCloseTo(slidesScale, 3);
  expect(boxes.map((b) => b.name)).toEqual(expect.arrayContaining(['p0', 'v0', 'p1', 'v1']));
  for (const b of boxes) {
    expect(b.width, b.name).toBeGreaterThanOrEqual(24);
    expect(b.height, b.name).toBeGreaterThanOrEqual(24);
  }
  // The same box as Playwright measures it (a second reference for the frame offset and scale).
  const p0Box = boxes.find((b) => b.name === 'p0')!;
  const pw = (await widget.locator('[data-handle="p0"]').boundingBox())!;
  for (const [ours, theirs] of [[p0Box.x, pw.x], [p0Box.y, pw.y], [p0Box.width, pw.width], [p0Box.height, pw.height]]) expect(Math.abs(ours - theirs)).toBeLessThan(1);

  // The view's world → screen map, measured from where p0 and p1 are drawn on screen (their proxies' centres)
  // and where the state puts them: x and y each affine, y pointing down on screen.
  const s0 = await hermiteState(page);
  const c0 = centre(p0Box);
  const c1 = centre(boxes.find((b) => b.name === 'p1')!);
  const kx = (c1.x - c0.x) / (s0.p1[0] - s0.p0[0]);
  const ky = (c1.y - c0.y) / (s0.p1[1] - s0.p0[1]);
  expect(kx).toBeGreaterThan(0);
  expect(ky).toBeCloseTo(-kx, 1); // equal axes, y up in the world
  const worldAt = (x: number, y: number) => [s0.p0[0] + (x - c0.x) / kx, s0.p0[1] + (y - c0.y) / ky];

  // Drag p0 by the page's mouse, from its on-screen centre to a point 150 px right and 90 px up (screen px):
  // far enough that a mapping off by 1 % misses by more than the tolerance.
  const target = { x: c0.x + 150, y: c0.y - 90 };
  await page.mouse.move(c0.x, c0.y);
  await page.mouse.down();
  await page.mouse.move(target.x, target.y, { steps: 8 });
  await page.mouse.up();
  await widget.locator('body').evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
  await settle(page);
  const s1 = await hermiteState(page);
  const expected = worldAt(target.x, target.y);
  // Within 1 px on screen of the world point under the pointer.
  expect(Math.abs(s1.p0[0] - expected[0]) * kx).toBeLessThan(1);
  expect(Math.abs(s1.p0[1] - expected[1]) * -ky).toBeLessThan(1);
  expect(s1.p1).toEqual(s0.p1);
  const after = centre((await onScreen(page, '[data-handle="p0"]')).boxes[0]);
  expect(Math.hypot(after.x - target.x, after.y - target.y)).toBeLessThan(1);

  // The focus ring keeps its 3 px on screen: a key pressed on the dragged (focused) handle makes it visible.
  const p0 = widget.locator('[data-handle="p0"]');
  await p0.press('ArrowLeft');
  const ring = await p0.evaluate((el) => {
    const style = getComputedStyle(el, '::after');
    return { shadow: style.boxShadow, shown: el.matches(':focus-visible') };
  });
  expect(ring.shown).toBe(true);
  const spread = Number(/(-?[\d.]+)px\s*$/.exec(ring.shadow.replace(/^rgba?\([^)]*\)\s*/, ''))?.[1]);
  expect(spread * scale).toBeCloseTo(3, 1);

  // The bar's buttons (Copy link, Fullscreen) and the controls (Play, the t slider, the Bezier checkbox's
  // label, Reset) stay at least 24 px high and wide on screen.
  const controls = await onScreen(page, '.ib-button, .ib-check, input[type="range"]');
  expect(controls.boxes.map((b) => b.name)).toEqual(expect.arrayContaining(['ib-button ib-copy-link', 'ib-button ib-fullscreen', 'ib-button ib-play', 'ib-check']));
  for (const b of controls.boxes) {
    expect(b.height, b.name).toBeGreaterThanOrEqual(24 - 0.5);
    expect(b.width, b.name).toBeGreaterThanOrEqual(24 - 0.5);
  }

  // A larger window: reveal.js rescales (its resize event), the plugin tells the widget, and the hit radius
  // follows to 24 px on screen again.
  await page.setViewportSize({ width: 1000, height: 620 });
  await expect.poll(() => page.evaluate(() => (window as unknown as DeckWindow).deck.getScale())).toBeGreaterThan(slidesScale + 0.1);
  await expect.poll(async () => {
    const { scale: s2, boxes: b2 } = await onScreen(page, '[data-handle="p1"]');
    return Math.round((b2[0].width / s2) * 10) / 10; // the hit box in the iframe's own px: 2·24 / scale
  }).toBeCloseTo((2 * HIT_RADIUS_PX) / (await page.evaluate(() => (window as unknown as DeckWindow).deck.getScale())), 0);
  expect(await isolatedHitBox()).toBeGreaterThanOrEqual(2 * HIT_RADIUS_PX - 0.5);
  expect(problems).toEqual([]);
});
