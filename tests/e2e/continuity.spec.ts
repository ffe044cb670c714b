import { expect, test, type Page } from '@playwright/test';
import { differingPixels, dragHandle, openWidget, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

const ID = 'continuity';
interface ContinuityState {
  points: number[][];
  u: number;
  comb: boolean;
}
interface ContinuityProbe {
  class: string;
  report: { c0: boolean; g1: boolean; c1: boolean; c2: boolean; jumps: { position: number; velocity: number; acceleration: number; tangentAngle: number | null } };
  curves: number[];
  comb: number[];
  speeds: number[];
  angles: number[];
  object: number[];
  velocity: number[];
}
const state = (page: Page) => widgetState<ContinuityState>(page, ID);
const probe = (page: Page) => widgetProbe<ContinuityProbe>(page, ID);
/** The last sample of segment 1 and the first of segment 2 in the plots (101 per segment). */
const LEFT = 100;
const RIGHT = 101;
const sub = (a: number[], b: number[]) => [a[0] - b[0], a[1] - b[1]];
const len = (v: number[]) => Math.hypot(v[0], v[1]);
const holds = (page: Page, row: string) => page.locator(`[data-widget="${ID}"] td[data-row="${row}"][data-col="holds"]`);

test.describe('continuity widget (embed mode)', () => {
  // The e2e machine is shared: a generous timeout for the longer sequences (no time is asserted).
  test.describe.configure({ timeout: 180_000 });

  test('opens on a C⁰ corner: the tangents differ in direction and length, and so do speed and direction across the joint', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, ID);
    await expect(frame.locator('.ib-notice')).toBeHidden();
    await expect(page).toHaveScreenshot('continuity-embed.png');
    const [s, p] = [await state(page), await probe(page)];
    const P = s.points;
    expect(p.class).toBe('C0');
    await expect(frame.locator('.ib-ct-status')).toContainText('only C');
    await expect(holds(page, 'c0')).toHaveText('yes');
    await expect(holds(page, 'g1')).toHaveText('no');
    // Bezier end tangents: Q₁′(1) = 3(P3 − P2), Q₂′(0) = 3(P5 − P4).
    expect(p.speeds[LEFT]).toBeCloseTo(3 * len(sub(P[3], P[2])), 9);
    expect(p.speeds[RIGHT]).toBeCloseTo(3 * len(sub(P[5], P[4])), 9);
    const turn = (Math.atan2(P[5][1] - P[4][1], P[5][0] - P[4][0]) - Math.atan2(P[3][1] - P[2][1], P[3][0] - P[2][0])) * (180 / Math.PI);
    expect(p.angles[RIGHT] - p.angles[LEFT]).toBeCloseTo(turn, 6);
    expect(p.report.jumps.tangentAngle! * (180 / Math.PI)).toBeCloseTo(Math.abs(turn), 6);
    // The object is on the first segment at u = 0.75: the Bezier point from Bernstein weights.
    const t = s.u;
    const w = [(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t * t * (1 - t), t ** 3];
    [0, 1].forEach((j) => expect(p.object[j]).toBeCloseTo(w.reduce((acc, wk, k) => acc + wk * P[k][j], 0), 9));
    expect(p.comb.every(Number.isFinite)).toBe(true);
    expect(problems).toEqual([]);
  });

  test('the buttons impose G¹, C¹, C² (checked against the Bezier conditions); dragging breaks it live, the joint carries it; a degenerate G¹ is refused', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, ID);
    const view = frame.locator('.ib-view-host').first();
    const before = await view.screenshot();
    const button = (level: string) => frame.locator(`button[data-level="${level}"]`);

    await button('G1').click();
    let P = (await state(page)).points;
    let p = await probe(page);
    expect(p.class).toBe('G1');
    expect(P[4]).toEqual(P[3]);
    const d1 = sub(P[3], P[2]);
    const d2 = sub(P[5], P[4]);
    expect(d1[0] * d2[1] - d1[1] * d2[0]).toBeCloseTo(0, 9); // P5 on the line P2 P3, beyond P3
    expect(d1[0] * d2[0] + d1[1] * d2[1]).toBeGreaterThan(0);
    expect(p.angles[RIGHT]).toBeCloseTo(p.angles[LEFT], 6); // the direction carries on …
    expect(Math.abs(p.speeds[RIGHT] - p.speeds[LEFT])).toBeGreaterThan(0.5); // … the speed jumps
    await expect(holds(page, 'g1')).toHaveText('yes');
    await expect(holds(page, 'c1')).toHaveText('no');
    expect(differingPixels(before, await view.screenshot())).toBeGreaterThan(300);

    await button('C1').click();
    P = (await state(page)).points;
    p = await probe(page);
    expect(p.class).toBe('C1');
    [0, 1].forEach((j) => expect(P[5][j]).toBeCloseTo(2 * P[3][j] - P[2][j], 9)); // P5 = 2P3 − P2
    expect(p.speeds[RIGHT]).toBeCloseTo(p.speeds[LEFT], 9);

    await button('C2').click();
    P = (await state(page)).points;
    p = await probe(page);
    expect(p.class).toBe('C2');
    [0, 1].forEach((j) => expect(P[6][j]).toBeCloseTo(P[1][j] + 4 * (P[3][j] - P[2][j]), 9)); // P6 = P1 + 4(P3 − P2)
    await expect(frame.locator('.ib-ct-status')).toHaveAttribute('data-class', 'C2');

    // Dragging the joint carries P2, P4 and P5 along: still C²; dragging P2 alone breaks it (live report).
    await dragHandle(page, 'P3', 30, -30);
    expect((await probe(page)).class).toBe('C2');
    const moved = (await state(page)).points;
    expect(moved[3][0]).toBeGreaterThan(P[3][0] + 0.3);
    await dragHandle(page, 'P2', 0, 50);
    p = await probe(page);
    expect(p.class).toBe('C0');
    await expect(holds(page, 'c2')).toHaveText('no');

    // The keyboard opens the joint: P4 (under P3) by Tab from P3, Shift+↓ moves it 1 down — not even C⁰.
    await page.locator('[data-handle="P3"]').focus();
    await page.keyboard.press('Tab');
    await expect(page.locator('[data-handle="P4"]')).toBeFocused();
    await page.keyboard.press('Shift+ArrowDown');
    expect((await probe(page)).class).toBe('none');

    // A first segment with P3 = P2 has no tangent at the joint: G¹ is refused with a notice, nothing moves,
    // and nothing drawn is NaN.
    const degenerate = (await state(page)).points.map((q) => [...q]);
    degenerate[2] = [...degenerate[3]];
    await page.evaluate((pts) => window.__inbetween.host('continuity')!.setState({ points: pts }), degenerate);
    await button('G1').click();
    await expect(frame.locator('.ib-notice')).toContainText('no tangent');
    expect((await state(page)).points).toEqual(degenerate);
    p = await probe(page);
    for (const list of [p.comb, p.speeds, p.angles, p.curves]) expect(list.every(Number.isFinite)).toBe(true);
    expect(problems).toEqual([]);
  });

  test('the copied link restores the shape, u and the comb toggle; the object steps along u by keyboard', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const frame = await openWidget(page, ID);
    await frame.locator('button[data-level="C1"]').click();
    await dragHandle(page, 'P6', -30, 30);
    await frame.getByRole('checkbox', { name: 'Curvature comb' }).uncheck();
    await page.locator('[data-handle="object"]').focus();
    const u0 = (await state(page)).u;
    await page.keyboard.press('Shift+ArrowRight');
    const before = await state(page);
    expect(before.u).toBeGreaterThan(u0 + 0.1);
    const cls = (await probe(page)).class;
    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('embed=continuity');
    await page.goto(`${link}&test=1`);
    await waitForWidget(page, ID);
    const after = await state(page);
    expect(after.comb).toBe(false);
    expect(after.u).toBeCloseTo(before.u, 3);
    after.points.forEach((q, i) => q.forEach((x, j) => expect(x).toBeCloseTo(before.points[i][j], 3)));
    expect((await probe(page)).class).toBe(cls);
  });
});
