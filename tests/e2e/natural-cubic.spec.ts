import { expect, test, type Page } from '@playwright/test';
import { differingPixels, dragHandle, openWidget, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

const ID = 'natural-cubic';
interface NaturalState {
  points: number[][];
  t1: number;
  t2: number;
  t3: number;
  t4: number;
  spline: number[][];
}
interface NaturalProbe {
  kappa: number;
  drawn: boolean;
  ghost: boolean;
  samples: number[];
  ts: number[];
  coefficients: number[][];
  spline: { segments: number; samples: number[]; secondDerivatives: number[][]; joints: string[] };
}
const state = (page: Page) => widgetState<NaturalState>(page, ID);
const probe = (page: Page) => widgetProbe<NaturalProbe>(page, ID);
const cell = (page: Page, name: string) => page.locator(`[data-widget="${ID}"] [data-cell="${name}"]`);

/** Q(t) = a t³ + b t² + c t + d from the probe's coefficients. */
function evaluate(coef: number[][], t: number): number[] {
  return [0, 1].map((j) => ((coef[0][j] * t + coef[1][j]) * t + coef[2][j]) * t + coef[3][j]);
}

test.describe('natural-cubic widget (embed mode)', () => {
  // The e2e machine is shared: a generous timeout for the sequences with several page loads (no time is asserted).
  test.describe.configure({ timeout: 180_000 });
  test('opens on the slide’s system: the cubic passes through the four points at t = 0, ⅓, ⅔, 1; the spline is C² with Q″ = 0 at its ends', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, ID);
    await expect(frame.locator('.ib-notice')).toBeHidden();
    await expect(page).toHaveScreenshot('natural-cubic-embed.png');
    const [s, p] = [await state(page), await probe(page)];
    // T for t = 0, ⅓, ⅔, 1 by hand: ‖T‖∞ = 4 (the row of t = 1), ‖T⁻¹‖∞ = 54 (the t³ row: 4.5·(1 + 3 + 3 + 1)); κ∞ = 216.
    await expect(cell(page, 'k')).toHaveText('216');
    await expect(cell(page, 'T11')).toHaveText((1 / 9).toFixed(3)); // t₂² = 1/9
    await expect(cell(page, 'I01')).toHaveText('13.50'); // T⁻¹[0][1] = 27/2
    expect(p.kappa).toBeCloseTo(216, 9);
    expect(p.drawn).toBe(true);
    // The cubic interpolates: Q(tᵢ) = Pᵢ, and the drawn curve runs from Q(t1) to Q(t4).
    [s.t1, s.t2, s.t3, s.t4].forEach((t, i) => evaluate(p.coefficients, t).forEach((x, j) => expect(x).toBeCloseTo(s.points[i][j], 9)));
    expect(p.samples.slice(0, 2)).toEqual(s.points[0].map((x) => expect.closeTo(x, 5)));
    expect(p.samples.slice(-2)).toEqual(s.points[3].map((x) => expect.closeTo(x, 5)));
    // The spline: 5 points, 4 segments, 3 joints, every one C²; Q″ = 0 at both ends, not inside.
    expect(p.spline.segments).toBe(4);
    expect(p.spline.joints).toEqual(['C2', 'C2', 'C2']);
    const d2 = p.spline.secondDerivatives;
    for (const end of [d2[0], d2[4]]) end.forEach((x) => expect(Math.abs(x)).toBeLessThan(1e-9));
    for (const inner of d2.slice(1, 4)) expect(Math.hypot(inner[0], inner[1])).toBeGreaterThan(1);
    await expect(cell(page, 'e1y')).toHaveText('0.00');
    await expect(frame.locator('.ib-nc-status')).toContainText('at all 3');
    expect(problems).toEqual([]);
  });

  test('t2 dragged to t3 makes T ill-conditioned: κ grows, the curve gives way to a warning, no NaN; points and the spline list edit', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, ID);
    const view = frame.locator('.ib-view-host').first();
    const before = await view.screenshot();

    // Mouse: t2 towards t3; then the keyboard pushes it against t3 (it stops one step of 0.001 before it).
    await dragHandle(page, 't2', 90, 0, 6);
    let s = await state(page);
    expect(s.t2).toBeGreaterThan(1 / 3 + 0.08);
    await page.locator('[data-handle="t2"]').focus();
    for (let k = 0; k < 4; k++) await page.keyboard.press('Shift+ArrowRight');
    s = await state(page);
    expect(s.t2).toBeCloseTo(0.665, 9); // the last step of 0.001 at least 0.001 below t3 = ⅔
    let p = await probe(page);
    expect(p.kappa).toBeGreaterThan(1e4);
    expect(p.drawn).toBe(false);
    expect(p.ghost).toBe(true);
    expect(p.samples.every(Number.isFinite)).toBe(true);
    await expect(frame.locator('.ib-area-caption .ib-warning')).toContainText('ill-conditioned');
    // κ in the formula is the probe's, written as 4.9e4.
    expect(Number((await cell(page, 'k').textContent())!.replace('e', 'e+'))).toBeCloseTo(p.kappa, -4);

    // Keyboard: Shift+← moves t2 back by 0.1 — well-conditioned again, the new cubic interpolates the points.
    await page.keyboard.press('Shift+ArrowLeft');
    await page.keyboard.press('Alt+ArrowLeft');
    s = await state(page);
    expect(s.t2).toBeCloseTo(0.665 - 0.1 - 0.001, 9);
    p = await probe(page);
    expect(p.drawn).toBe(true);
    evaluate(p.coefficients, s.t2).forEach((x, j) => expect(x).toBeCloseTo(s.points[1][j], 9));
    await expect(frame.locator('.ib-area-caption .ib-warning')).toHaveText('');
    await expect(page.locator('[data-handle="t2"]')).toHaveAttribute('aria-label', `t2 = ${s.t2.toFixed(3)}`);

    // Dragging Q(t3) moves the point, the curve and the picture.
    await dragHandle(page, 'Q3', 0, -60);
    s = await state(page);
    expect(s.points[2][1]).toBeGreaterThan(-2 + 0.5);
    expect(differingPixels(before, await view.screenshot())).toBeGreaterThan(500);

    // The spline: a sixth point, still C² at all (now 4) joints; Delete takes it away again.
    await frame.getByRole('button', { name: /add point/i }).click();
    expect((await state(page)).spline).toHaveLength(6);
    p = await probe(page);
    expect(p.spline.joints).toEqual(['C2', 'C2', 'C2', 'C2']);
    const d2 = p.spline.secondDerivatives;
    for (const end of [d2[0], d2[5]]) end.forEach((x) => expect(Math.abs(x)).toBeLessThan(1e-9));
    await page.keyboard.press('Delete');
    expect((await state(page)).spline).toHaveLength(5);
    expect(problems).toEqual([]);
  });

  test('the copied link restores points and tᵢ; tᵢ out of order in a URL are refused with a notice', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const frame = await openWidget(page, ID);
    await frame.getByTitle(/next to each other/i).click();
    await dragHandle(page, 'Q1', 40, 40);
    await dragHandle(page, 'P2', -30, 20);
    const before = await state(page);
    expect([before.t2, before.t3]).toEqual([0.332, 0.334]);
    const kappa = (await probe(page)).kappa;
    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('embed=natural-cubic');
    await page.goto(`${link}&test=1`);
    await waitForWidget(page, ID);
    const after = await state(page);
    expect([after.t1, after.t2, after.t3, after.t4]).toEqual([before.t1, before.t2, before.t3, before.t4]);
    after.points.forEach((q, i) => q.forEach((x, j) => expect(x).toBeCloseTo(before.points[i][j], 3)));
    after.spline.forEach((q, i) => q.forEach((x, j) => expect(x).toBeCloseTo(before.spline[i][j], 3)));
    expect((await probe(page)).kappa).toBeCloseTo(kappa, -1);

    const problems = watchConsole(page);
    const bad = await openWidget(page, ID, { t2: '0.9' });
    await expect(bad.locator('.ib-notice')).toContainText('must increase');
    const s = await state(page);
    expect([s.t1, s.t2, s.t3, s.t4]).toEqual([0, 1 / 3, 2 / 3, 1]);
    expect((await probe(page)).drawn).toBe(true);
    expect(problems).toEqual([]);
  });
});
