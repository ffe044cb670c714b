import { expect, test, type Page } from '@playwright/test';
import { bezierPoint, convexHull, deCasteljau } from '../../src/core';
import { differingPixels, dragHandle, openWidget, settle, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

interface BezierState {
  points: number[][];
  t: number;
  step: number;
  hermite: boolean;
  split: boolean;
  hull: boolean;
}

interface BezierProbe {
  degree: number;
  position: number;
  levels: number[][][];
  revealedLevels: number;
  finalPoint: number[] | null;
  dots: number;
  q: number[];
  v0: number[];
  v1: number[];
  left: number[][] | null;
  right: number[][] | null;
  hull: number[][] | null;
  samples: number[];
}

const state = (page: Page) => widgetState<BezierState>(page, 'bezier');
const probe = (page: Page) => widgetProbe<BezierProbe>(page, 'bezier');

test.describe('bezier widget (embed mode)', () => {
  // The e2e machine is shared: a generous timeout for the longer interaction sequences (no time is asserted).
  test.describe.configure({ timeout: 120_000 });
  test('opens clean on the cubic; N reveals one De Casteljau level at a time and ends at Q(t) = bezierPoint', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'bezier');
    await expect(frame.locator('.ib-notice')).toBeHidden();
    await expect(page).toHaveScreenshot('bezier-embed.png');
    const s0 = await state(page);
    expect(s0.points.length).toBe(4);
    // The default shows the whole construction: 3 + 2 + 1 intermediate points.
    let p = await probe(page);
    expect(p.revealedLevels).toBe(3);
    expect(p.dots).toBe(6);
    // The legend's weights are the Bernstein polynomials at t (the cubic form slide).
    await expect(frame.locator('[data-series="B1,3"]')).toHaveText((3 * s0.t * (1 - s0.t) ** 2).toFixed(3));

    await page.locator('.ib-widget').click({ position: { x: 5, y: 5 } });
    for (let i = 0; i < 3; i++) await page.keyboard.press('p');
    p = await probe(page);
    expect((await state(page)).step).toBe(0);
    expect(p.revealedLevels).toBe(0);
    expect(p.dots).toBe(0);
    expect(p.finalPoint).toBeNull();
    await expect(frame.locator('.ib-steps-caption')).toContainText('Level 0');

    const reference = deCasteljau(s0.points, s0.t);
    for (let r = 1; r <= 3; r++) {
      await page.keyboard.press('n');
      await settle(page);
      p = await probe(page);
      expect(p.revealedLevels).toBe(r);
      // Level r has 4 − r points: 3, then 3 + 2, then 3 + 2 + 1 are drawn.
      expect(p.dots).toBe([0, 3, 5, 6][r]);
      for (let k = 0; k < reference[r].length; k++) {
        expect(p.levels[r][k][0]).toBeCloseTo(reference[r][k][0], 12);
        expect(p.levels[r][k][1]).toBeCloseTo(reference[r][k][1], 12);
      }
      await expect(frame.locator('.ib-steps-caption')).toContainText(`Level ${r}`);
    }
    const q = bezierPoint(s0.points, s0.t);
    expect(p.finalPoint![0]).toBeCloseTo(q[0], 12);
    expect(p.finalPoint![1]).toBeCloseTo(q[1], 12);
    expect(p.q).toEqual(p.finalPoint);
    // The formula's Q(t) says the same; one more N stays at the last level.
    await expect(frame.locator('[data-cell="qx"]')).toHaveText(q[0].toFixed(2).replace('-', '−'));
    await page.keyboard.press('n');
    expect((await state(page)).step).toBe(3);
    // Present mode reads the same levels as build steps.
    expect(await page.evaluate(() => (window.__inbetween.host('bezier') as unknown as { steps(): unknown }).steps())).toEqual({ current: 3, count: 4 });
    // ';' steps t, and the whole construction follows.
    await page.keyboard.press(';');
    const s1 = await state(page);
    expect(s1.t).toBeCloseTo(s0.t + 0.05, 9);
    const q1 = bezierPoint(s1.points, s1.t);
    expect((await probe(page)).finalPoint![0]).toBeCloseTo(q1[0], 12);
    await expect(frame.locator('[data-cell="t1"]')).toHaveText(s1.t.toFixed(3));
    expect(problems).toEqual([]);
  });

  test('points are added and removed (degree 1 to 10), dragged, and the toggles draw what the core computes', async ({ page }) => {
    const frame = await openWidget(page, 'bezier');
    const add = frame.getByRole('button', { name: /add point/i });
    await add.click();
    let s = await state(page);
    expect(s.points.length).toBe(5);
    // The construction shown to the end stays at the end at the new degree; the formula is now the Bernstein sum.
    expect(s.step).toBe(4);
    expect((await probe(page)).dots).toBe(4 + 3 + 2 + 1);
    await expect(frame.locator('[data-cell="b4"]')).toBeVisible();
    await expect(frame.locator('[data-cell="g00"]')).toHaveCount(0);
    await expect(frame.locator('.ib-plot-legend-item')).toHaveCount(5);
    await expect(page.locator('[data-handle="P4"]')).toBeFocused();
    // Delete removes the focused point, down to two (a line) and no further.
    for (let i = 0; i < 3; i++) await page.keyboard.press('Delete');
    s = await state(page);
    expect(s.points.length).toBe(2);
    await page.keyboard.press('Delete');
    expect((await state(page)).points.length).toBe(2);
    await expect(frame.locator('.ib-points-status')).toHaveText('At least 2 points are needed.');
    const line = await probe(page);
    expect(line.degree).toBe(1);
    const mid = [(s.points[0][0] + s.points[1][0]) / 2, (s.points[0][1] + s.points[1][1]) / 2];
    expect(line.samples[2 * 128]).toBeCloseTo(mid[0], 12);
    // Ten points through the host (quicker than nine clicks), then the button adds the eleventh and stops.
    const ten = Array.from({ length: 10 }, (_, i) => [i - 4.5, (i % 2) * 2 - 1]);
    await page.evaluate((points) => window.__inbetween.host('bezier')!.setState({ points }), ten);
    await add.click();
    s = await state(page);
    expect(s.points.length).toBe(11);
    await expect(add).toBeDisabled();
    expect((await probe(page)).degree).toBe(10);
    await expect(frame.locator('.ib-plot-legend-item')).toHaveCount(11);

    // Back to the default cubic, then drag P2: picture, state and the matrix cells change.
    await frame.getByRole('button', { name: 'Reset the curve to its starting configuration' }).click();
    const view = frame.locator('.ib-view-host').first();
    const before = await view.screenshot();
    const s0 = await state(page);
    await dragHandle(page, 'P2', -80, 60);
    s = await state(page);
    expect(s.points[2][0]).toBeLessThan(s0.points[2][0] - 0.5);
    expect(s.points[0]).toEqual(s0.points[0]);
    expect(differingPixels(before, await view.screenshot())).toBeGreaterThan(500);
    await expect(frame.locator('[data-cell="g20"]')).toHaveText(s.points[2][0].toFixed(2).replace('-', '−'));

    // The toggles: hull, split at t, as Hermite — each read back against the core.
    await frame.getByLabel('Convex hull').check();
    await frame.getByLabel(/Split at/).check();
    await frame.getByLabel(/As Hermite/).check();
    const p = await probe(page);
    expect(p.hull).toEqual(convexHull(s.points));
    const t = s.t;
    for (const u of [0.25, 0.5, 1]) {
      const l = bezierPoint(p.left!, u);
      const r = bezierPoint(p.right!, u);
      const ql = bezierPoint(s.points, u * t);
      const qr = bezierPoint(s.points, t + u * (1 - t));
      expect(l[0]).toBeCloseTo(ql[0], 10);
      expect(l[1]).toBeCloseTo(ql[1], 10);
      expect(r[0]).toBeCloseTo(qr[0], 10);
      expect(r[1]).toBeCloseTo(qr[1], 10);
    }
    // v0 = 3(P1 − P0), v1 = 3(P3 − P2): the slide's α is the degree.
    const P = s.points;
    expect(p.v0[0]).toBeCloseTo(3 * (P[1][0] - P[0][0]), 12);
    expect(p.v1[1]).toBeCloseTo(3 * (P[3][1] - P[2][1]), 12);
    await expect(frame.locator('[data-cell="v0x"]')).toHaveText((3 * (P[1][0] - P[0][0])).toFixed(2).replace('-', '−'));
    await expect(frame.locator('.ib-area-caption')).toContainText('is 3 for the cubic, the degree');
    await expect(page).toHaveScreenshot('bezier-toggles.png');
    // Unmounting frees every GPU geometry it made (the instanced dots and the hull fill included).
    await page.evaluate(() => window.__inbetween.host('bezier')!.unmount());
    await settle(page);
    expect(await page.evaluate(() => window.__inbetween.memory())).toEqual({ geometries: 0, textures: 0 });
  });

  test('the copied link restores points, t, step and toggles; a step past the degree is refused with a notice', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const frame = await openWidget(page, 'bezier');
    await frame.getByRole('button', { name: /add point/i }).click();
    await page.keyboard.press('Shift+ArrowUp');
    await frame.locator('.ib-slider input[type="range"]').fill('0.7');
    await page.locator('.ib-widget').click({ position: { x: 5, y: 5 } });
    await page.keyboard.press('p');
    await frame.getByLabel('Convex hull').check();
    const saved = await state(page);
    expect(saved.step).toBe(3);
    const levels = (await probe(page)).levels;
    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('embed=bezier');
    expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(link);

    await page.goto(`${link}&test=1`);
    await waitForWidget(page, 'bezier');
    const restored = await state(page);
    expect(restored.points.length).toBe(5);
    restored.points.forEach((pt, i) => {
      expect(pt[0]).toBeCloseTo(saved.points[i][0], 3);
      expect(pt[1]).toBeCloseTo(saved.points[i][1], 3);
    });
    expect({ ...restored, points: null }).toEqual({ ...saved, points: null });
    const again = await probe(page);
    expect(again.revealedLevels).toBe(3);
    expect(again.levels[4][0][0]).toBeCloseTo(levels[4][0][0], 2);

    const problems = watchConsole(page);
    const bad = await openWidget(page, 'bezier', { step: '9' });
    await expect(bad.locator('.ib-notice')).toContainText('step=9');
    expect((await state(page)).step).toBe(3);
    expect(problems).toEqual([]);
  });
});
