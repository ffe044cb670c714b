import { expect, test, type Page } from '@playwright/test';
import { bSpline, segmentsMovedBy } from '../../src/core';
import { differingPixels, dragHandle, openWidget, settle, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

interface BSplineState {
  points: number[][];
  selected: number;
  closed: boolean;
}

interface BSplineProbe {
  selected: number;
  closed: boolean;
  moved: number[];
  dragging: number | null;
  bezier: number[];
  bezierSamples: number;
  bspline: number[];
  bsplineSamples: number;
  bsplineSegments: number;
  emphasized: number[];
}

const state = (page: Page) => widgetState<BSplineState>(page, 'bspline');
const probe = (page: Page) => widgetProbe<BSplineProbe>(page, 'bspline');

test.describe('bspline widget (embed mode)', () => {
  // The e2e machine is shared: a generous timeout for the longer interaction sequences (no time is asserted).
  test.describe.configure({ timeout: 120_000 });
  test('opens clean with P5 selected: 4 of 8 B-spline segments highlighted, its basis functions emphasised', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'bspline');
    await expect(frame.locator('.ib-notice')).toBeHidden();
    await expect(page).toHaveScreenshot('bspline-embed.png');
    const p = await probe(page);
    expect(p.selected).toBe(5);
    expect(p.bsplineSegments).toBe(8);
    expect(p.moved).toEqual([2, 3, 4, 5]);
    expect(p.emphasized).toEqual([1, 1]);
    await expect(frame.locator('.ib-bspline-live')).toContainText('4 of its 8 segments');
    // Tab to P6: it becomes the selected point (keyboard reach), its segments 3 … 6.
    await page.locator('[data-handle="P5"]').focus();
    await page.keyboard.press('Tab');
    expect((await state(page)).selected).toBe(6);
    expect((await probe(page)).moved).toEqual([3, 4, 5, 6]);
    expect(problems).toEqual([]);
  });

  test('dragging P0: the B-spline beyond its first segment is unchanged, the Bezier moves everywhere by B₀,₁₀(t)·ΔP0', async ({ page }) => {
    const frame = await openWidget(page, 'bspline');
    const view = frame.locator('.ib-view-host').first();
    const before = await probe(page);
    const s0 = await state(page);
    const shot = await view.screenshot();

    // During the drag the dragged point's functions stand out and the old curves stay as ghosts.
    const box = (await page.locator('[data-handle="P0"]').boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 40, box.y + box.height / 2 - 70, { steps: 6 });
    await settle(page);
    const during = await probe(page);
    expect(during.dragging).toBe(0);
    expect(during.selected).toBe(0);
    expect(during.moved).toEqual([0]);
    await expect(frame.locator('.ib-bspline-live')).toContainText('1 of its 8 segments');
    await page.mouse.up();
    await settle(page);

    const after = await probe(page);
    const s1 = await state(page);
    const d = [s1.points[0][0] - s0.points[0][0], s1.points[0][1] - s0.points[0][1]];
    expect(Math.hypot(d[0], d[1])).toBeGreaterThan(0.5);
    expect(s1.points.slice(1)).toEqual(s0.points.slice(1));
    // B-spline: segment s uses P_s … P_{s+3}; P0 is in segment 0 only. Every sample from u = 1 on (so in
    // particular beyond the fourth segment) is bit-for-bit what it was; the first segment moved.
    const N = after.bsplineSamples;
    const segs = after.bsplineSegments;
    let changedInFirst = 0;
    for (let k = 0; k < N; k++) {
      const u = (k * segs) / (N - 1);
      const same = after.bspline[2 * k] === before.bspline[2 * k] && after.bspline[2 * k + 1] === before.bspline[2 * k + 1];
      if (u >= 1) expect(same, `B-spline sample at u = ${u}`).toBe(true);
      else if (!same) changedInFirst++;
    }
    // P0's weight in segment 0 is (1 − t)³/6 > 0 for t < 1: all 32 samples there moved.
    expect(changedInFirst).toBe((N - 1) / segs);
    // Bezier: Q(t) moves by B₀,₁₀(t)·ΔP0 = (1 − t)¹⁰·ΔP0 at every t — visibly everywhere it is representable.
    const M = after.bezierSamples;
    for (let k = 0; k < M; k++) {
      const t = k / (M - 1);
      const w = (1 - t) ** 10;
      const dx = after.bezier[2 * k] - before.bezier[2 * k];
      const dy = after.bezier[2 * k + 1] - before.bezier[2 * k + 1];
      expect(Math.abs(dx - w * d[0])).toBeLessThan(1e-9);
      expect(Math.abs(dy - w * d[1])).toBeLessThan(1e-9);
      if (t <= 0.9) expect(dx !== 0 || dy !== 0, `Bezier sample at t = ${t}`).toBe(true);
    }
    // The probe's B-spline is the core's.
    const reference = bSpline(s1.points).point(0.5);
    const half = (N - 1) / segs / 2;
    expect(after.bspline[2 * half]).toBeCloseTo(reference[0], 5);
    expect(differingPixels(shot, await view.screenshot())).toBeGreaterThan(300);
  });

  test('closed loop, then the copied link restores points, selection and loop', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const frame = await openWidget(page, 'bspline');
    await frame.getByLabel(/Closed loop/).check();
    await dragHandle(page, 'P8', 30, 40);
    const saved = await state(page);
    expect(saved.closed).toBe(true);
    expect(saved.selected).toBe(8);
    const p = await probe(page);
    expect(p.bsplineSegments).toBe(11);
    expect(p.moved).toEqual(segmentsMovedBy((q) => bSpline(q, { closed: true }), saved.points, 8));
    expect(p.moved).toEqual([6, 7, 8, 9]);
    // The loop closes: the last sample is the first.
    expect(p.bspline[2 * (p.bsplineSamples - 1)]).toBeCloseTo(p.bspline[0], 6);
    // P0 on the loop reaches around the joint: segments 9, 10, 0, 1 (u from 9 on to 2).
    await page.locator('[data-handle="P0"]').focus();
    expect((await probe(page)).moved).toEqual([0, 1, 9, 10]);
    await expect(frame.locator('.ib-bspline-live')).toContainText('4 of its 11 segments');
    await expect(frame.locator('.ib-bspline-live')).toContainText('[9,11]∪[0,2]');
    await page.locator('[data-handle="P8"]').focus();

    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('embed=bspline');
    expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(link);
    await page.goto(`${link}&test=1`);
    await waitForWidget(page, 'bspline');
    const restored = await state(page);
    expect(restored.closed).toBe(true);
    expect(restored.selected).toBe(8);
    restored.points.forEach((pt, i) => {
      expect(pt[0]).toBeCloseTo(saved.points[i][0], 3);
      expect(pt[1]).toBeCloseTo(saved.points[i][1], 3);
    });
    expect((await probe(page)).moved).toEqual([6, 7, 8, 9]);
    await page.evaluate(() => window.__inbetween.host('bspline')!.unmount());
    await settle(page);
    expect(await page.evaluate(() => window.__inbetween.memory())).toEqual({ geometries: 0, textures: 0 });
  });
});
