import { expect, test } from '@playwright/test';
import { darkPixels, differingPixels, dragHandle, embedUrl, openWidget, settle, waitForWidget, watchConsole, widgetState } from './helpers';

interface HermiteState {
  p0: number[];
  p1: number[];
  v0: number[];
  v1: number[];
  t: number;
  bezier: boolean;
}

// One page load serves several checks in sequence (the suite must stay within ~10 minutes on 2 cores); each
// test still starts from its own fresh page.
test.describe('hermite widget (embed mode)', () => {
  test('loads clean and matches its screenshot; dispose releases its GPU memory; renders on demand; a drag, arrow keys and the shortcuts', async ({ page }) => {
    test.setTimeout(120_000); // several checks in sequence on one page
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'hermite');
    await expect(frame.locator('.ib-notice')).toBeHidden();
    await expect(page).toHaveScreenshot('hermite-embed.png');
    expect(problems).toEqual([]);

    // Dispose releases every GPU geometry and texture it created; mounting again uses the same amount.
    const mounted = await page.evaluate(() => window.__inbetween.memory());
    expect(mounted.geometries).toBeGreaterThan(5);
    await page.evaluate(() => window.__inbetween.host('hermite')!.unmount());
    await settle(page);
    expect(await page.evaluate(() => window.__inbetween.memory())).toEqual({ geometries: 0, textures: 0 });
    expect(await page.locator('[data-handle]').count()).toBe(0);
    await page.evaluate(() => window.__inbetween.host('hermite')!.mountFromUrl());
    await settle(page);
    expect(await page.evaluate(() => window.__inbetween.memory())).toEqual(mounted);
    await waitForWidget(page, 'hermite');

    // Renders on demand: no frames while nothing changes, a frame after a key.
    const f0 = await page.evaluate(() => window.__inbetween.frames());
    await page.waitForTimeout(400);
    expect(await page.evaluate(() => window.__inbetween.frames())).toBe(f0);
    await page.locator('[data-handle="p0"]').focus();
    await page.keyboard.press('ArrowUp');
    await settle(page);
    expect(await page.evaluate(() => window.__inbetween.frames())).toBeGreaterThan(f0);

    // Arrow keys move the focused v0 tip: plain 0.1, Shift 1, Alt 0.01 (v = 3 × tip offset).
    {
      const s0 = await widgetState<HermiteState>(page, 'hermite');
      const tip = page.locator('[data-handle="v0"]');
      await expect(tip).toHaveAttribute('aria-label', 'v0 tip');
      await tip.focus();
      await page.keyboard.press('ArrowRight');
      let s = await widgetState<HermiteState>(page, 'hermite');
      expect(s.v0[0]).toBeCloseTo(s0.v0[0] + 0.3, 9);
      expect(s.v0[1]).toBeCloseTo(s0.v0[1], 9);
      await page.keyboard.press('Shift+ArrowDown');
      s = await widgetState<HermiteState>(page, 'hermite');
      expect(s.v0[1]).toBeCloseTo(s0.v0[1] - 3, 9);
      await page.keyboard.press('Alt+ArrowLeft');
      s = await widgetState<HermiteState>(page, 'hermite');
      expect(s.v0[0]).toBeCloseTo(s0.v0[0] + 0.27, 9);
      expect(s.p0).toEqual(s0.p0);
    }

    // Dragging p1 with the mouse moves the curve, the state and the matrix numbers.
    {
      const view = frame.locator('.ib-view-host').first();
      await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
      await settle(page);
      const before = await view.screenshot();
      const g10 = frame.locator('[data-cell="g10"]');
      const g11 = frame.locator('[data-cell="g11"]');
      await expect(g10).toHaveText(/3\.00/);
      const s0 = await widgetState<HermiteState>(page, 'hermite');

      await dragHandle(page, 'p1', -60, 80);

      const s1 = await widgetState<HermiteState>(page, 'hermite');
      expect(s1.p1[0]).toBeLessThan(s0.p1[0] - 0.5);
      expect(s1.p1[1]).toBeLessThan(s0.p1[1] - 0.5);
      expect(s1.p0).toEqual(s0.p0);
      expect(s1.v1).toEqual(s0.v1); // the tangent moves with its point
      const after = await view.screenshot();
      expect(differingPixels(before, after)).toBeGreaterThan(500);
      await expect(g10).toHaveText(s1.p1[0].toFixed(2).replace('-', '−'));
      await expect(g11).toHaveText(s1.p1[1].toFixed(2).replace('-', '−'));
      // The formula's Q(t) is the curve's point at t (the widget and the core agree).
      const qx = Number((await frame.locator('[data-cell="qx"]').textContent())!.replace('−', '-'));
      const t = s1.t;
      const h = [2 * t ** 3 - 3 * t ** 2 + 1, -2 * t ** 3 + 3 * t ** 2, t ** 3 - 2 * t ** 2 + t, t ** 3 - t ** 2];
      const expected = h[0] * s1.p0[0] + h[1] * s1.p1[0] + h[2] * s1.v0[0] + h[3] * s1.v1[0];
      expect(qx).toBeCloseTo(expected, 2);
    }

    // Handles cannot be dragged out of the view.
    {
      await dragHandle(page, 'p0', -2000, 2000, 4);
      const view = (await frame.locator('.ib-view-host').first().boundingBox())!;
      const proxy = (await page.locator('[data-handle="p0"]').boundingBox())!;
      const cx = proxy.x + proxy.width / 2;
      const cy = proxy.y + proxy.height / 2;
      expect(cx).toBeGreaterThanOrEqual(view.x);
      expect(cy).toBeLessThanOrEqual(view.y + view.height);
      expect(cx).toBeLessThan(view.x + 20);
      expect(cy).toBeGreaterThan(view.y + view.height - 20);
    }

    // Shortcuts step t and never take the slide-deck keys.
    await page.locator('.ib-widget').click({ position: { x: 5, y: 5 } });
    const t0 = (await widgetState<HermiteState>(page, 'hermite')).t;
    for (const key of [' ', 'PageDown', 'PageUp', 'ArrowRight', 'f', 'b', '.']) await page.keyboard.press(key === ' ' ? 'Space' : key);
    expect((await widgetState<HermiteState>(page, 'hermite')).t).toBe(t0);
    await page.keyboard.press(';');
    expect((await widgetState<HermiteState>(page, 'hermite')).t).toBeCloseTo(t0 + 0.05, 9);
    await page.keyboard.press(',');
    await page.keyboard.press(',');
    expect((await widgetState<HermiteState>(page, 'hermite')).t).toBeCloseTo(t0 - 0.05, 9);
    await page.keyboard.press('?');
    await expect(page.getByRole('dialog', { name: 'Keyboard shortcuts' })).toBeVisible();
    // A widget without a graph editor: the help has no rows for one.
    await expect(page.getByRole('dialog', { name: 'Keyboard shortcuts' })).not.toContainText('Graph editor');
    expect(problems).toEqual([]);
  });

  test('play steps t frame by frame and pause stops it; a touch drag; scrubbing t in the basis plot; the copied link restores the state after a reload', async ({ page, context }) => {
    test.setTimeout(120_000); // several checks in sequence on one page
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const frame = await openWidget(page, 'hermite', { t: '0' });

    // Play advances t frame by frame (fixed step in test mode) and pause stops it.
    {
      const play = frame.getByRole('button', { name: /play t/i });
      await play.click();
      await expect.poll(async () => (await widgetState<HermiteState>(page, 'hermite')).t).toBeGreaterThan(0.05);
      await frame.getByRole('button', { name: /pause t/i }).click();
      const t1 = (await widgetState<HermiteState>(page, 'hermite')).t;
      await page.waitForTimeout(300);
      expect((await widgetState<HermiteState>(page, 'hermite')).t).toBe(t1);
      // 1/60 s per frame over a 3 s pass: t is a whole number of steps of 1/180.
      expect(Math.abs(t1 * 180 - Math.round(t1 * 180))).toBeLessThan(1e-6);
    }

    // A touch drag moves a handle (Pointer Events from a touchscreen).
    {
      const s0 = await widgetState<{ p1: number[] }>(page, 'hermite');
      const box = (await page.locator('[data-handle="p1"]').boundingBox())!;
      const x = box.x + box.width / 2;
      const y = box.y + box.height / 2;
      const cdp = await page.context().newCDPSession(page);
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y }] });
      for (let i = 1; i <= 6; i++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x + i * 10, y: y - i * 8 }] });
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
      await cdp.detach();
      await settle(page);
      const s1 = await widgetState<{ p1: number[] }>(page, 'hermite');
      expect(s1.p1[0]).toBeGreaterThan(s0.p1[0] + 0.5);
      expect(s1.p1[1]).toBeGreaterThan(s0.p1[1] + 0.4);
    }

    // Scrubbing t in the basis plot moves the cursor in every view.
    {
      const svg = frame.locator('.ib-plot-svg');
      const box = (await svg.boundingBox())!;
      // The plot's x axis spans the svg minus its margins (38 px left, 12 px right).
      const x = box.x + 38 + 0.75 * (box.width - 38 - 12);
      await page.mouse.click(x, box.y + box.height / 2);
      await settle(page);
      const s = await widgetState<HermiteState>(page, 'hermite');
      expect(s.t).toBeCloseTo(0.75, 2);
      await expect(frame.locator('input[type="range"]')).toHaveValue(String(s.t));
      await expect(frame.locator('[data-cell="t1"]')).toHaveText(s.t.toFixed(3));
      // H_p1(t) = 3t² − 2t³ in the legend.
      await expect(frame.locator('[data-series="H p1"]')).toHaveText((3 * s.t ** 2 - 2 * s.t ** 3).toFixed(3));
      // Dragging Q(t) along the curve changes t the other way.
      await dragHandle(page, 'q', -150, 0, 10);
      expect((await widgetState<HermiteState>(page, 'hermite')).t).toBeLessThan(s.t - 0.1);
    }

    // The copied link restores the state after a reload.
    await dragHandle(page, 'p0', 40, -50);
    await page.locator('[data-handle="v1"]').focus();
    await page.keyboard.press('Shift+ArrowUp');
    await page.locator('input[type="range"]').first().fill('0.8');
    const state = await widgetState<HermiteState>(page, 'hermite');
    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('embed=hermite');
    expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(link);

    await page.goto(`${link}&test=1`);
    await waitForWidget(page, 'hermite');
    const restored = await widgetState<HermiteState>(page, 'hermite');
    for (const k of ['p0', 'p1', 'v0', 'v1'] as const) {
      expect(restored[k][0]).toBeCloseTo(state[k][0], 3);
      expect(restored[k][1]).toBeCloseTo(state[k][1], 3);
    }
    expect(restored.t).toBeCloseTo(0.8, 6);
    // The address bar itself carries the state too (a plain reload keeps it).
    await page.reload();
    await waitForWidget(page, 'hermite');
    expect((await widgetState<HermiteState>(page, 'hermite')).t).toBeCloseTo(0.8, 6);
  });

  test('a malformed parameter shows a notice and falls back, and the curve is still drawn; the stage redraws after the WebGL context is lost and restored', async ({ page }) => {
    test.setTimeout(120_000); // several checks in sequence on one page
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'hermite', { p0: 'abc', t: '7' });
    const notice = frame.locator('.ib-notice');
    await expect(notice).toBeVisible();
    await expect(notice).toContainText('p0=abc');
    await expect(notice).toContainText('t=7');
    const s = await widgetState<HermiteState>(page, 'hermite');
    expect(s.p0).toEqual([-4, -1.5]);
    expect(s.t).toBe(0.35);
    const view = frame.locator('.ib-view-host').first();
    const before = await view.screenshot();
    expect(darkPixels(before)).toBeGreaterThan(400); // the thick curve
    expect(problems).toEqual([]);

    // The same picture after the context is lost and restored.
    await page.evaluate(async () => {
      const gl = document.querySelector('canvas')!.getContext('webgl2')!;
      const ext = gl.getExtension('WEBGL_lose_context')!;
      const lost = new Promise((r) => gl.canvas.addEventListener('webglcontextlost', r, { once: true }));
      ext.loseContext();
      await lost;
      // restoreContext is ignored when called in the same task as the loss event; wait a moment.
      await new Promise((r) => setTimeout(r, 100));
      const restored = new Promise((r) => gl.canvas.addEventListener('webglcontextrestored', r, { once: true }));
      ext.restoreContext();
      await restored;
    });
    await settle(page);
    await settle(page);
    const after = await view.screenshot();
    expect(differingPixels(before, after)).toBeLessThan(50);
    expect(darkPixels(after)).toBeGreaterThan(400);
  });

  test('a zero tangent is explained and can be pulled out again; Tab walks p0, v0 tip, p1, v1 tip, Q(t)', async ({ page }) => {
    const frame = await openWidget(page, 'hermite', { v0: '0,0' });
    await expect(frame.locator('.ib-warning')).toContainText('leaves');
    // The v0 tip sits on p0; dragging there pulls the tangent out and leaves p0 in place.
    await dragHandle(page, 'p0', 60, -60);
    const s = await widgetState<HermiteState>(page, 'hermite');
    expect(s.p0).toEqual([-4, -1.5]);
    expect(s.v0[0]).toBeGreaterThan(1);
    expect(s.v0[1]).toBeGreaterThan(1);
    await expect(frame.locator('.ib-warning')).toHaveText('');
    await page.locator('[data-handle="p0"]').focus();
    const order: (string | null)[] = [];
    for (let i = 0; i < 4; i++) {
      await page.keyboard.press('Tab');
      order.push(await page.evaluate(() => document.activeElement?.getAttribute('data-handle') ?? null));
    }
    expect(order).toEqual(['v0', 'p1', 'v1', 'q']);
    // Arrow keys on Q(t) step t along the curve instead of moving in x/y.
    const t0 = (await widgetState<HermiteState>(page, 'hermite')).t;
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowUp');
    await page.keyboard.press('Alt+ArrowLeft');
    expect((await widgetState<HermiteState>(page, 'hermite')).t).toBeCloseTo(t0 + 0.01 + 0.1 - 0.001, 9);
  });

  test('without WebGL2 the view says what is missing and the formula still works', async ({ page }) => {
    await page.addInitScript(() => {
      const original = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
        if (type === 'webgl2') return null;
        return (original as (...a: unknown[]) => unknown).call(this, type, ...rest);
      } as typeof original;
    });
    await page.goto(embedUrl('hermite'));
    const frame = page.locator('[data-widget="hermite"]');
    await expect(frame.locator('.ib-no-webgl')).toContainText('needs WebGL2');
    await frame.locator('input[type="range"]').fill('0.5');
    await expect(frame.locator('[data-cell="t1"]')).toHaveText('0.500');
  });

});

test.describe('hermite widget on the lecture page', () => {
  test.use({ viewport: { width: 1280, height: 1000 } });
  test('sits in its chapter and behaves the same', async ({ page }) => {
    const problems = watchConsole(page);
    await page.goto('./?test=1');
    const chapter = page.locator('section.ib-widget-section#hermite');
    await expect(chapter.locator('> h3')).toHaveText('Hermite curves');
    await expect(page.locator('section.ib-chapter#ch-hermite > h2')).toHaveText('Hermite curves');
    await chapter.scrollIntoViewIfNeeded();
    await waitForWidget(page, 'hermite');
    const s0 = await widgetState<HermiteState>(page, 'hermite');
    await dragHandle(page, 'p1', -40, 40);
    const s1 = await widgetState<HermiteState>(page, 'hermite');
    expect(s1.p1[0]).toBeLessThan(s0.p1[0] - 0.3);
    // On the lecture page the widget's parameters are namespaced by its id.
    await expect.poll(() => new URL(page.url()).searchParams.get('hermite.p1')).toBe(s1.p1.map((x) => Number(x.toFixed(3))).join(','));
    // The page mounts every widget ahead of the scroll in idle time; the position of this one (to a fraction of a
    // pixel, which changes how its text rasterises) is final once those above it have mounted.
    await expect(page.locator('.ib-widget-pending')).toHaveCount(0, { timeout: 60_000 });
    await expect(chapter.locator('.ib-widget')).toHaveScreenshot('hermite-lecture.png');
    expect(problems).toEqual([]);
  });
});

test.describe('high-DPI and resizing', () => {
  test.use({ deviceScaleFactor: 2, viewport: { width: 900, height: 640 } });
  test('the canvas has devicePixelRatio × CSS pixels and follows a resize', async ({ page }) => {
    const frame = await openWidget(page, 'hermite');
    const size = () => page.evaluate(() => { const c = document.querySelector('canvas')!; return [c.width, c.height, document.documentElement.clientWidth, document.documentElement.clientHeight]; });
    let [w, h, cw, ch] = await size();
    expect(w).toBe(cw * 2);
    expect(h).toBe(ch * 2);
    await page.setViewportSize({ width: 1100, height: 700 });
    await settle(page);
    await settle(page);
    [w, h, cw, ch] = await size();
    expect([w, h]).toEqual([cw * 2, ch * 2]);
    expect(darkPixels(await frame.locator('.ib-view-host').first().screenshot())).toBeGreaterThan(800);
  });
});

test.describe('projector theme', () => {
  test('draws thicker, darker lines and survives a switch with its state', async ({ page }) => {
    const frame = await openWidget(page, 'hermite');
    const normal = darkPixels(await frame.locator('.ib-view-host').first().screenshot());
    await page.locator('[data-handle="p0"]').focus();
    await page.keyboard.press('Shift+ArrowUp');
    const state = await widgetState<{ p0: number[] }>(page, 'hermite');
    await page.keyboard.press('h'); // the projector shortcut: remounts with the same state
    await expect(page.locator('html')).toHaveAttribute('data-theme', 'projector');
    await waitForWidget(page, 'hermite');
    expect(await widgetState<{ p0: number[] }>(page, 'hermite')).toEqual(state);
    const projector = darkPixels(await frame.locator('.ib-view-host').first().screenshot());
    expect(projector).toBeGreaterThan(normal * 1.3);
    expect(new URL(page.url()).searchParams.get('theme')).toBe('projector');
    await expect(page).toHaveScreenshot('hermite-projector.png');
  });
});
