import { expect, test, type CDPSession, type Page } from '@playwright/test';
import { openWidget, settle, widgetState } from './helpers';

/**
 * Fingers on a phone (issue 29, "Touch and pen"): touch events through CDP's Input.dispatchTouchEvent, as a
 * touchscreen sends them, in a 390 × 844 phone with touch (isMobile, hasTouch). Positions come from the page
 * (the handles' proxies, the views' pan and zoom through the test hook), never from pixels.
 */

interface ViewState {
  kind: '2d' | '3d';
  center: [number, number];
  unitsPerPixel: number;
  distance: number;
  target: [number, number, number];
}

interface Finger {
  x: number;
  y: number;
  id: number;
}

type Box = { x: number; y: number; width: number; height: number };

test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
test.describe.configure({ timeout: 120_000 });

const views = (page: Page, id: string) => page.evaluate((wid) => (window.__inbetween as unknown as { views(id: string): ViewState[] }).views(wid), id);
const handleAt = (page: Page, x: number, y: number, type = 'touch') =>
  page.evaluate(({ x, y, type }) => (window.__inbetween as unknown as { handleAt(x: number, y: number, t: string): Promise<string | null | undefined> }).handleAt(x, y, type), { x, y, type });
const selectedHandle = (page: Page) => page.evaluate(() => (window.__inbetween as unknown as { selectedHandle(): Promise<string | null> }).selectedHandle());
const undoDepth = (page: Page, id: string) => page.evaluate((wid) => window.__inbetween.undoDepth(wid), id);
const scroll = (page: Page) => page.evaluate(() => [window.scrollX, window.scrollY, window.visualViewport?.scale ?? 1]);
/** Seconds since the epoch, the base of CDP's event timestamps (which become the events' timeStamp). */
const now = (page: Page) => page.evaluate(() => (performance.timeOrigin + performance.now()) / 1000);
const inGesture = (page: Page) => page.evaluate(() => document.documentElement.classList.contains('ib-in-gesture'));

async function centreOf(page: Page, selector: string): Promise<{ x: number; y: number }> {
  const box = (await page.locator(selector).first().boundingBox())!;
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

/** Scroll `selector` to the middle of the screen (a script's scroll: a finger on a view does not scroll the page). */
async function bringToMiddle(page: Page, selector: string): Promise<void> {
  await page.locator(selector).first().evaluate((el) => el.scrollIntoView({ block: 'center', inline: 'center' }));
  await settle(page);
}

async function send(cdp: CDPSession, type: 'touchStart' | 'touchMove' | 'touchEnd' | 'touchCancel', fingers: Finger[], timestamp?: number): Promise<void> {
  await cdp.send('Input.dispatchTouchEvent', { type, touchPoints: fingers.map((f) => ({ x: f.x, y: f.y, id: f.id })), ...(timestamp !== undefined ? { timestamp } : {}) });
}

/** Fingers from `from` to `to` in `steps` moves; lifted unless `lift` is false. */
async function gesture(cdp: CDPSession, from: Finger[], to: Finger[], steps = 8, lift = true): Promise<void> {
  await send(cdp, 'touchStart', from);
  for (let i = 1; i <= steps; i++) {
    const k = i / steps;
    await send(cdp, 'touchMove', from.map((f, j) => ({ id: f.id, x: f.x + (to[j].x - f.x) * k, y: f.y + (to[j].y - f.y) * k })));
  }
  if (lift) await send(cdp, 'touchEnd', []);
}

async function tap(cdp: CDPSession, x: number, y: number, timestamp?: number): Promise<void> {
  await send(cdp, 'touchStart', [{ x, y, id: 1 }], timestamp);
  await send(cdp, 'touchEnd', [], timestamp === undefined ? undefined : timestamp + 0.04);
}

/** A spot of the view at least `clear` px from every handle (a finger there grabs none), near (fx, fy) of the box. */
async function emptySpot(page: Page, box: Box, fx: number, fy: number, clear = 40): Promise<{ x: number; y: number }> {
  const spot = await page.evaluate(
    ({ box, fx, fy, clear }) => {
      const centres = [...document.querySelectorAll<HTMLElement>('.ib-handle:not([hidden])')].map((h) => {
        const r = h.getBoundingClientRect();
        return [r.x + r.width / 2, r.y + r.height / 2];
      });
      let best: [number, number] | null = null;
      let bestD = Infinity;
      for (let y = box.y + 30; y < box.y + box.height - 30; y += 6) {
        for (let x = box.x + 30; x < box.x + box.width - 30; x += 6) {
          if (centres.some(([cx, cy]) => Math.hypot(cx - x, cy - y) < clear)) continue;
          const d = Math.hypot(x - (box.x + fx * box.width), y - (box.y + fy * box.height));
          if (d < bestD) {
            bestD = d;
            best = [x, y];
          }
        }
      }
      return best;
    },
    { box, fx, fy, clear },
  );
  if (!spot) throw new Error('no empty spot in the view');
  return { x: spot[0], y: spot[1] };
}

/** World point of a 2D view under a client point (View: y down in px, up in the world). */
function worldUnder(v: ViewState, box: Box, x: number, y: number): [number, number] {
  return [v.center[0] + (x - box.x - box.width / 2) * v.unitsPerPixel, v.center[1] - (y - box.y - box.height / 2) * v.unitsPerPixel];
}

test('a finger drags bezier’s P0 with the finger, two fingers drag two points at once, the page never scrolls', async ({ page }) => {
  const frame = await openWidget(page, 'bezier');
  // The emulated phone is a coarse pointer: the proxies are the 64 px circles a finger grabs.
  expect(await page.evaluate(() => matchMedia('(pointer: coarse)').matches)).toBe(true);
  const proxyBox = (await page.locator('[data-handle="P0"]').boundingBox())!;
  expect([proxyBox.width, proxyBox.height]).toEqual([64, 64]);
  // The drawing covers the layout box the views are measured in, so the discs sit under their proxies (a
  // phone widens its layout viewport over a page wider than the screen; a canvas at 100 % of it was stretched).
  expect(await page.evaluate(() => {
    const r = document.querySelector('.ib-stage-canvas')!.getBoundingClientRect();
    return [r.width - document.documentElement.clientWidth, r.height - document.documentElement.clientHeight];
  })).toEqual([0, 0]);
  await bringToMiddle(page, '.ib-view-host');
  const cdp = await page.context().newCDPSession(page);
  const s0 = await widgetState<{ points: number[][] }>(page, 'bezier');
  const box = (await frame.locator('.ib-view-host').first().boundingBox())!;
  const upp = (await views(page, 'bezier'))[0].unitsPerPixel;
  const at = await centreOf(page, '[data-handle="P0"]');
  const before = await scroll(page);
  const depth0 = (await undoDepth(page, 'bezier'))!;
  // Grabbed 7 px off its centre: the point keeps that offset and follows the finger exactly.
  await gesture(cdp, [{ x: at.x + 7, y: at.y - 5, id: 1 }], [{ x: at.x + 7 + 60, y: at.y - 5 - 40, id: 1 }]);
  await settle(page);
  const after = await centreOf(page, '[data-handle="P0"]');
  expect(after.x).toBeCloseTo(at.x + 60, 0);
  expect(after.y).toBeCloseTo(at.y - 40, 0);
  const s1 = await widgetState<{ points: number[][] }>(page, 'bezier');
  expect(s1.points[0][0] - s0.points[0][0]).toBeCloseTo(60 * upp, 2);
  expect(s1.points[0][1] - s0.points[0][1]).toBeCloseTo(40 * upp, 2);
  expect(s1.points.slice(1)).toEqual(s0.points.slice(1));
  expect(await scroll(page)).toEqual(before);
  expect(await undoDepth(page, 'bezier')).toBe(depth0 + 1);
  expect(await inGesture(page)).toBe(false);
  expect(box.width).toBeGreaterThan(100);

  // Two fingers on P1 and P3, moving different ways: both points follow their own finger; one undo step.
  const p1 = await centreOf(page, '[data-handle="P1"]');
  const p3 = await centreOf(page, '[data-handle="P3"]');
  await gesture(cdp, [{ ...p1, id: 1 }, { ...p3, id: 2 }], [{ x: p1.x - 30, y: p1.y + 25, id: 1 }, { x: p3.x + 20, y: p3.y + 35, id: 2 }]);
  await settle(page);
  const q1 = await centreOf(page, '[data-handle="P1"]');
  const q3 = await centreOf(page, '[data-handle="P3"]');
  expect([q1.x, q1.y]).toEqual([expect.closeTo(p1.x - 30, 0), expect.closeTo(p1.y + 25, 0)]);
  expect([q3.x, q3.y]).toEqual([expect.closeTo(p3.x + 20, 0), expect.closeTo(p3.y + 35, 0)]);
  expect(await scroll(page)).toEqual(before);
  expect(await undoDepth(page, 'bezier')).toBe(depth0 + 2);
  expect(await inGesture(page)).toBe(false);

  // A pen hovering (where it reports hover) lights the handle it would grab, as a mouse does; away, none.
  const c0 = await centreOf(page, '[data-handle="P0"]');
  const p0 = page.locator('[data-handle="P0"]');
  await cdp.send('Input.dispatchMouseEvent', { type: 'mouseMoved', x: c0.x + 26, y: c0.y, pointerType: 'pen' });
  await expect(p0).toHaveClass(/ib-hover/);
  await expect(page.locator('.ib-handle.ib-hover')).toHaveCount(1);
  const away = await emptySpot(page, box, 0.5, 0.5, 60);
  await cdp.send('Input.dispatchMouseEvent', { type: 'mouseMoved', x: away.x, y: away.y, pointerType: 'pen' });
  await expect(page.locator('.ib-handle.ib-hover')).toHaveCount(0);
  await cdp.detach();
});

test('2D (bezier): a pinch zooms about the fingers, two fingers pan, a double tap resets; tap-to-place; pointercancel mid-drag', async ({ page }) => {
  const frame = await openWidget(page, 'bezier');
  await bringToMiddle(page, '.ib-view-host');
  const cdp = await page.context().newCDPSession(page);
  const box = (await frame.locator('.ib-view-host').first().boundingBox())!;
  const home = (await views(page, 'bezier'))[0];
  const before = await scroll(page);
  const depth0 = (await undoDepth(page, 'bezier'))!;
  const s0 = await widgetState<{ points: number[][] }>(page, 'bezier');

  // Pinch: two fingers 80 px apart about an empty spot spread to 200 px: 2.5× the zoom, the world point
  // under their midpoint stays under it.
  const m = await emptySpot(page, box, 0.5, 0.5);
  expect(await handleAt(page, m.x - 40, m.y)).toBeNull();
  expect(await handleAt(page, m.x + 40, m.y)).toBeNull();
  const under = worldUnder(home, box, m.x, m.y);
  await gesture(cdp, [{ x: m.x - 40, y: m.y, id: 1 }, { x: m.x + 40, y: m.y, id: 2 }], [{ x: m.x - 100, y: m.y, id: 1 }, { x: m.x + 100, y: m.y, id: 2 }], 10);
  await settle(page);
  const zoomed = (await views(page, 'bezier'))[0];
  expect(zoomed.unitsPerPixel / home.unitsPerPixel).toBeCloseTo(80 / 200, 3);
  const underAfter = worldUnder(zoomed, box, m.x, m.y);
  // Within a px (the touch points are whole px).
  expect(Math.abs(underAfter[0] - under[0])).toBeLessThan(zoomed.unitsPerPixel);
  expect(Math.abs(underAfter[1] - under[1])).toBeLessThan(zoomed.unitsPerPixel);

  // Two fingers moving together by (30, 20) px pan: the zoom stays, the centre moves against them.
  const n = await emptySpot(page, box, 0.5, 0.5);
  await gesture(cdp, [{ x: n.x - 35, y: n.y, id: 1 }, { x: n.x + 35, y: n.y, id: 2 }], [{ x: n.x - 5, y: n.y + 20, id: 1 }, { x: n.x + 65, y: n.y + 20, id: 2 }], 6);
  await settle(page);
  const panned = (await views(page, 'bezier'))[0];
  expect(panned.unitsPerPixel).toBeCloseTo(zoomed.unitsPerPixel, 9);
  expect(panned.center[0] - zoomed.center[0]).toBeCloseTo(-30 * zoomed.unitsPerPixel, 4);
  expect(panned.center[1] - zoomed.center[1]).toBeCloseTo(20 * zoomed.unitsPerPixel, 4);
  // Neither the page nor the points moved, and no undo step was made.
  expect(await scroll(page)).toEqual(before);
  expect((await widgetState<{ points: number[][] }>(page, 'bezier')).points).toEqual(s0.points);
  expect(await undoDepth(page, 'bezier')).toBe(depth0);

  // A double tap on empty space resets pan and zoom (the event times are given: no timing in the test).
  const d = await emptySpot(page, box, 0.3, 0.7);
  const t0 = (await now(page)) + 10;
  await tap(cdp, d.x, d.y, t0);
  await tap(cdp, d.x + 3, d.y + 2, t0 + 0.2);
  await settle(page);
  const reset = (await views(page, 'bezier'))[0];
  expect(reset.unitsPerPixel).toBeCloseTo(home.unitsPerPixel, 9);
  expect(reset.center).toEqual([expect.closeTo(home.center[0], 9), expect.closeTo(home.center[1], 9)]);
  // Two taps far apart in time are not a double tap.
  await gesture(cdp, [{ x: m.x - 40, y: m.y, id: 1 }, { x: m.x + 40, y: m.y, id: 2 }], [{ x: m.x - 60, y: m.y, id: 1 }, { x: m.x + 60, y: m.y, id: 2 }], 4);
  await settle(page);
  const zoomedAgain = (await views(page, 'bezier'))[0].unitsPerPixel;
  await tap(cdp, d.x, d.y, t0 + 20);
  await tap(cdp, d.x, d.y, t0 + 21);
  expect((await views(page, 'bezier'))[0].unitsPerPixel).toBe(zoomedAgain);
  await tap(cdp, d.x, d.y, t0 + 21.1);
  await settle(page);
  expect((await views(page, 'bezier'))[0].unitsPerPixel).toBeCloseTo(home.unitsPerPixel, 9);

  // Tap-to-place: a tap on P2 selects it (ring, aria-pressed), a tap on empty space moves it there.
  const p2 = page.locator('[data-handle="P2"]');
  const c2 = await centreOf(page, '[data-handle="P2"]');
  await tap(cdp, c2.x + 4, c2.y - 3); // within the tap slop: a tap, not a drag
  await expect(p2).toHaveAttribute('aria-pressed', 'true');
  expect(await selectedHandle(page)).toBe('P2');
  // Said as well as shown (WCAG 2.5.7's single-pointer alternative), then where the point went.
  await expect(page.locator('.ib-live')).toHaveText('P2 selected: tap where it should go, or Escape to cancel');
  const depth1 = (await undoDepth(page, 'bezier'))!;
  const sBefore = await widgetState<{ points: number[][] }>(page, 'bezier');
  expect(sBefore.points).toEqual(s0.points); // the tap moved nothing
  const dest = await emptySpot(page, box, 0.75, 0.35);
  await tap(cdp, dest.x, dest.y);
  await settle(page);
  const placed = await centreOf(page, '[data-handle="P2"]');
  expect(Math.hypot(placed.x - dest.x, placed.y - dest.y)).toBeLessThan(1.5);
  await expect(p2).toHaveAttribute('aria-pressed', 'false');
  expect(await selectedHandle(page)).toBeNull();
  await expect(page.locator('.ib-live')).toHaveText(/^P2 at \(/);
  const sPlaced = await widgetState<{ points: number[][] }>(page, 'bezier');
  const world = worldUnder((await views(page, 'bezier'))[0], box, dest.x, dest.y);
  expect(sPlaced.points[2][0]).toBeCloseTo(world[0], 1);
  expect(sPlaced.points[2][1]).toBeCloseTo(world[1], 1);
  expect(await undoDepth(page, 'bezier')).toBe(depth1 + 1);
  expect(await page.evaluate(() => window.__inbetween.action('bezier', 'undo'))).toBe(true);
  expect((await widgetState<{ points: number[][] }>(page, 'bezier')).points).toEqual(sBefore.points);
  expect(await page.evaluate(() => window.__inbetween.action('bezier', 'redo'))).toBe(true);
  expect((await widgetState<{ points: number[][] }>(page, 'bezier')).points).toEqual(sPlaced.points);

  // Escape clears a selection; so does a tap outside the view; a second tap on the handle too.
  await settle(page);
  const c1 = await centreOf(page, '[data-handle="P1"]');
  await tap(cdp, c1.x, c1.y);
  expect(await selectedHandle(page)).toBe('P1');
  await page.keyboard.press('Escape');
  expect(await selectedHandle(page)).toBeNull();
  await expect(page.locator('[data-handle="P1"]')).toHaveAttribute('aria-pressed', 'false');
  await tap(cdp, c1.x, c1.y);
  expect(await selectedHandle(page)).toBe('P1');
  await tap(cdp, c1.x, c1.y);
  expect(await selectedHandle(page)).toBeNull();
  await tap(cdp, c1.x, c1.y);
  expect(await selectedHandle(page)).toBe('P1');
  await tap(cdp, box.x + box.width / 2, box.y + box.height + 12); // below the view
  expect(await selectedHandle(page)).toBeNull();
  expect(await undoDepth(page, 'bezier')).toBe(depth1 + 1); // selecting is no step

  // A drag past the slop is a drag, not a tap: no selection.
  await gesture(cdp, [{ ...c1, id: 1 }], [{ x: c1.x + 14, y: c1.y, id: 1 }], 3);
  expect(await selectedHandle(page)).toBeNull();
  expect(await undoDepth(page, 'bezier')).toBe(depth1 + 2);

  // pointercancel mid-drag (the touch taken by the system): the point stays where the last move put it, the
  // gesture ends as one undo step, and the next drag works.
  await settle(page);
  const c3 = await centreOf(page, '[data-handle="P3"]');
  await gesture(cdp, [{ ...c3, id: 1 }], [{ x: c3.x - 40, y: c3.y - 30, id: 1 }], 5, false);
  await settle(page); // moves are delivered with the frame: the last one has arrived
  const mid = await widgetState<{ points: number[][] }>(page, 'bezier');
  expect(await inGesture(page)).toBe(true);
  await send(cdp, 'touchCancel', []);
  await settle(page);
  expect(await inGesture(page)).toBe(false);
  await expect(page.locator('[data-handle="P3"]')).not.toHaveClass(/ib-dragging/);
  expect((await widgetState<{ points: number[][] }>(page, 'bezier')).points).toEqual(mid.points);
  expect(await undoDepth(page, 'bezier')).toBe(depth1 + 3);
  const c3b = await centreOf(page, '[data-handle="P3"]');
  expect(c3b.x).toBeCloseTo(c3.x - 40, 0);
  await gesture(cdp, [{ ...c3b, id: 1 }], [{ x: c3b.x + 25, y: c3b.y + 10, id: 1 }], 4);
  await settle(page);
  const c3c = await centreOf(page, '[data-handle="P3"]');
  expect([c3c.x, c3c.y]).toEqual([expect.closeTo(c3b.x + 25, 0), expect.closeTo(c3b.y + 10, 0)]);
  expect(await undoDepth(page, 'bezier')).toBe(depth1 + 4);
  expect(await scroll(page)).toEqual(before);
  await cdp.detach();
});

test('3D (parallel-transport): a finger drags a control point with the finger, one finger orbits, a pinch zooms, two fingers pan, a double tap resets', async ({ page }) => {
  const frame = await openWidget(page, 'parallel-transport');
  const host = frame.locator('.ib-view-host').first();
  await host.evaluate((el) => el.scrollIntoView({ block: 'center' }));
  await settle(page);
  const cdp = await page.context().newCDPSession(page);
  const box = (await host.boundingBox())!;
  const home = (await views(page, 'parallel-transport'))[0];
  expect(home.kind).toBe('3d');
  const before = await scroll(page);

  // The control point nearest the view's middle, dragged by 40 px right and 30 px up: its proxy follows the finger.
  const name = await page.evaluate((b) => {
    let best = '';
    let bestD = Infinity;
    for (const h of document.querySelectorAll<HTMLElement>('.ib-view-host [data-handle^="P"]:not([hidden])')) {
      const r = h.getBoundingClientRect();
      const d = Math.hypot(r.x + r.width / 2 - (b.x + b.width / 2), r.y + r.height / 2 - (b.y + b.height / 2));
      if (d < bestD) {
        bestD = d;
        best = h.dataset.handle!;
      }
    }
    return best;
  }, box);
  const sel = `[data-handle="${name}"]`;
  const s0 = await widgetState<{ points: number[][] }>(page, 'parallel-transport');
  const at = await centreOf(page, sel);
  expect(await handleAt(page, at.x, at.y)).toBe(name);
  await gesture(cdp, [{ x: at.x, y: at.y, id: 1 }], [{ x: at.x + 40, y: at.y - 30, id: 1 }]);
  await settle(page);
  const after = await centreOf(page, sel);
  expect(after.x).toBeCloseTo(at.x + 40, 0);
  expect(after.y).toBeCloseTo(at.y - 30, 0);
  const s1 = await widgetState<{ points: number[][] }>(page, 'parallel-transport');
  const i = Number(name.slice(1));
  expect(s1.points[i]).not.toEqual(s0.points[i]);
  expect(s1.points.filter((_, j) => j !== i)).toEqual(s0.points.filter((_, j) => j !== i));
  expect((await views(page, 'parallel-transport'))[0]).toEqual(home); // the camera did not turn
  expect(await scroll(page)).toEqual(before);

  // One finger on empty space orbits: the camera turns about the target at the same distance.
  const e = await emptySpot(page, box, 0.5, 0.5);
  await gesture(cdp, [{ ...e, id: 1 }], [{ x: e.x + 50, y: e.y, id: 1 }], 5);
  await settle(page);
  const orbited = (await views(page, 'parallel-transport'))[0];
  expect(orbited.distance).toBeCloseTo(home.distance, 6);
  expect(orbited.target).toEqual(home.target);
  expect(await page.evaluate(() => window.__inbetween.action('parallel-transport', 'resetView'))).toBe(true);
  expect((await views(page, 'parallel-transport'))[0].distance).toBeCloseTo(home.distance, 9);

  // Pinch: fingers 60 → 150 px apart: the camera comes 2.5× closer to its target (three's dolly by the ratio).
  const m = await emptySpot(page, box, 0.5, 0.5, 80);
  await gesture(cdp, [{ x: m.x - 30, y: m.y, id: 1 }, { x: m.x + 30, y: m.y, id: 2 }], [{ x: m.x - 75, y: m.y, id: 1 }, { x: m.x + 75, y: m.y, id: 2 }], 10);
  await settle(page);
  const zoomed = (await views(page, 'parallel-transport'))[0];
  expect(zoomed.distance / home.distance).toBeCloseTo(60 / 150, 2);

  // Two fingers moving together pan: the target moves, the distance stays.
  const n = await emptySpot(page, box, 0.5, 0.5, 60);
  await gesture(cdp, [{ x: n.x - 30, y: n.y, id: 1 }, { x: n.x + 30, y: n.y, id: 2 }], [{ x: n.x + 10, y: n.y + 30, id: 1 }, { x: n.x + 70, y: n.y + 30, id: 2 }], 6);
  await settle(page);
  const panned = (await views(page, 'parallel-transport'))[0];
  expect(panned.distance).toBeCloseTo(zoomed.distance, 3);
  expect(Math.hypot(panned.target[0] - zoomed.target[0], panned.target[1] - zoomed.target[1], panned.target[2] - zoomed.target[2])).toBeGreaterThan(0.1);
  expect(await scroll(page)).toEqual(before);

  // A double tap on empty space puts the camera back home.
  const d = await emptySpot(page, box, 0.5, 0.5);
  const t0 = (await now(page)) + 10;
  await tap(cdp, d.x, d.y, t0);
  await tap(cdp, d.x, d.y, t0 + 0.2);
  await settle(page);
  const reset = (await views(page, 'parallel-transport'))[0];
  expect(reset.distance).toBeCloseTo(home.distance, 6);
  expect(reset.target).toEqual(home.target.map((v) => expect.closeTo(v, 9)));
  // The points are as the drag left them.
  expect((await widgetState<{ points: number[][] }>(page, 'parallel-transport')).points).toEqual(s1.points);
  await cdp.detach();
});

/**
 * Hit targets for a finger, for every widget: each handle's 44 × 44 px square about its centre is the
 * handle's wherever no other handle's centre is nearer (measured with the page's own hit test at 9 × 9
 * points of the square), and the reach of a finger is 32 px, the 64 px circle that holds the square.
 */
test('every handle of every widget is a 44 × 44 px target to a finger, overlaps going to the nearer handle', async ({ page }) => {
  test.setTimeout(400_000);
  await openWidget(page, 'hermite');
  const ids = await page.evaluate(() => window.__inbetween.widgetIds());
  let first = true;
  expect(ids.length).toBeGreaterThanOrEqual(20);
  const report: string[] = [];
  for (const id of ids) {
    if (!first || id !== 'hermite') await openWidget(page, id);
    first = false;
    const measured = await page.evaluate(async () => {
      const hook = window.__inbetween as unknown as { handleAt(x: number, y: number, t: string): Promise<string | null | undefined> };
      const handles = [...document.querySelectorAll<HTMLElement>('.ib-handle:not([hidden])')];
      const out: { name: string; owned: number; samples: number; wrong: string[]; reach: number; size: number }[] = [];
      for (const h of handles) {
        h.scrollIntoView({ block: 'center', inline: 'center' });
        // The stage places the handles of a view it draws: wait for the frame after the scroll.
        await new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)));
        if (!h.style.transform) continue; // never drawn (its view has no size)
        const viewRect = h.closest('.ib-view')!.getBoundingClientRect();
        const r = h.getBoundingClientRect();
        const cx = r.x + r.width / 2;
        const cy = r.y + r.height / 2;
        if (cx < viewRect.left || cx > viewRect.right || cy < viewRect.top || cy > viewRect.bottom) continue; // projected outside its view
        const name = h.dataset.handle!;
        const others = handles
          .filter((o) => o !== h && o.closest('.ib-view') === h.closest('.ib-view'))
          .map((o) => {
            const q = o.getBoundingClientRect();
            return { name: o.dataset.handle!, x: q.x + q.width / 2, y: q.y + q.height / 2 };
          });
        let owned = 0;
        let samples = 0;
        const wrong: string[] = [];
        for (let i = 0; i <= 8; i++) {
          for (let j = 0; j <= 8; j++) {
            const x = cx - 22 + (44 * i) / 8;
            const y = cy - 22 + (44 * j) / 8;
            if (x < viewRect.left + 1 || x > viewRect.right - 1 || y < viewRect.top + 1 || y > viewRect.bottom - 1) continue; // outside the view
            samples++;
            const got = await hook.handleAt(x, y, 'touch');
            const dSelf = Math.hypot(x - cx, y - cy);
            if (got === name) owned++;
            else {
              // Only a handle whose centre is nearer (or as near: a tie) may take the point.
              const o = others.find((k) => k.name === got);
              if (!o || Math.hypot(x - o.x, y - o.y) > dSelf + 1) wrong.push(`${got} at (${(x - cx).toFixed(0)}, ${(y - cy).toFixed(0)})`);
            }
          }
        }
        // The reach straight out, in px, where no other handle is nearer: up to the 32 px radius.
        let reach = 0;
        for (const [dx, dy] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
          let k = 0;
          while (k < 40 && (await hook.handleAt(cx + dx * (k + 1), cy + dy * (k + 1), 'touch')) === name) k++;
          reach = Math.max(reach, k);
        }
        out.push({ name, owned, samples, wrong, reach, size: r.width });
      }
      return { total: handles.length, out };
    });
    if (measured.total === 0) {
      report.push(`${id}: no handles`);
      continue;
    }
    const result = measured.out;
    expect(result.length, `${id}: handles measured`).toBeGreaterThan(0);
    for (const h of result) {
      expect(h.wrong, `${id} ${h.name}: points of its square taken by a farther handle`).toEqual([]);
      expect(h.size, `${id} ${h.name}: proxy size for a coarse pointer`).toBeCloseTo(64, 2);
    }
    // A finger reaches 32 px out from some handle's centre (the radius that holds a 44 × 44 px square) and no further.
    const reach = Math.max(...result.map((h) => h.reach));
    expect(reach, `${id}: a finger's reach`).toBeGreaterThanOrEqual(31);
    expect(reach, `${id}: a finger's reach`).toBeLessThanOrEqual(33);
    const full = result.filter((h) => h.owned === h.samples).length;
    const least = result.reduce((a, b) => (b.owned / b.samples < a.owned / a.samples ? b : a));
    report.push(`${id}: ${result.length} handles, ${full} own their whole 44×44 square; least: ${least.name} ${((100 * least.owned) / least.samples).toFixed(0)} %`);
  }
  console.log(report.join('\n'));
});
