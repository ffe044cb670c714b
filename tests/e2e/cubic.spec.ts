import { expect, test, type Page } from '@playwright/test';
import { differingPixels, dragHandle, openWidget, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

interface CubicProbe {
  coefficients: number[][];
  pins: { kind: 'point' | 'tangent'; t: number; value: number[] }[];
  rank: number;
  free: string[];
  pinned: string[];
  redundant: number[];
  condition: number;
  curve: { t: number; q: number[] }[];
  point: number[];
  handles: number[][];
  disabledFields: string[];
  systemShown: boolean;
}

const probe = (page: Page) => widgetProbe<CubicProbe>(page, 'cubic');
const state = (page: Page) => widgetState<Record<string, unknown>>(page, 'cubic');

/** Q(t) = a t³ + b t² + c t + d and Q'(t), written out here from the coefficients. */
const q = (k: number[][], t: number) => [0, 1].map((j) => k[0][j] * t ** 3 + k[1][j] * t ** 2 + k[2][j] * t + k[3][j]);
const dq = (k: number[][], t: number) => [0, 1].map((j) => 3 * k[0][j] * t ** 2 + 2 * k[1][j] * t + k[2][j]);

function expectVec(actual: number[], expected: number[], digits = 9): void {
  expect(actual[0]).toBeCloseTo(expected[0], digits);
  expect(actual[1]).toBeCloseTo(expected[1], digits);
}

test.describe('cubic widget (embed mode)', () => {
  test.describe.configure({ timeout: 240_000 });

  test('opens clean: the slide’s Qx(t) = 1 − t + t² − t³, two pinned points and two coefficients still free', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'cubic');
    await expect(frame.locator('.ib-notice')).toBeHidden();
    await expect(page).toHaveScreenshot('cubic-embed.png');
    const p = await probe(page);
    expect(p.coefficients.map((c) => c[0])).toEqual([-1, 1, -1, 1]);
    for (const { t, q: v } of p.curve) expect(v[0]).toBeCloseTo(1 - t + t * t - t ** 3, 12);
    // Two point constraints Q(0), Q(1): rank 2, two of a, b, c, d free (their fields editable), the rest read-only.
    expect(p.pins.map((x) => [x.kind, x.t])).toEqual([
      ['point', 0],
      ['point', 1],
    ]);
    expect(p.rank).toBe(2);
    expect(p.free).toHaveLength(2);
    expect(p.disabledFields).toEqual(expect.arrayContaining(p.pinned));
    expect(p.disabledFields).toHaveLength(2);
    await expect(frame.locator('.ib-cubic-status')).toContainText('2 of 4 constraints pinned: 2 still free');
    // The system's rows are [t³ t² t 1] at t = 0 and t = 1.
    await expect(frame.locator('.ib-cubic-system [data-cell="A00"]')).toHaveText('0.000');
    await expect(frame.locator('.ib-cubic-system [data-cell="A10"]')).toHaveText('1.000');
    await expect(frame.locator('.ib-cubic-system [data-cell="B11"]')).toHaveText('1.000');
    expect(problems).toEqual([]);
  });

  test('drag a pinned point, pin two tangents (a Hermite curve), the keyboard, a contradiction refused, a preset', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'cubic');
    const view = frame.locator('.ib-view-host').first();
    const shot = await view.screenshot();
    const before = await probe(page);

    // Drag Q(t2) = Q(1): the curve still passes through both pins; the free coefficients keep their values.
    await dragHandle(page, 'pin2', 60, 40);
    let p = await probe(page);
    expect(p.pins[1].value[0]).toBeGreaterThan(0.1);
    expectVec(q(p.coefficients, 1), p.pins[1].value);
    expectVec(q(p.coefficients, 0), [1, 0]);
    const idx = (u: string) => ['a', 'b', 'c', 'd'].indexOf(u);
    for (const u of p.free) expect(p.coefficients[idx(u)]).toEqual(before.coefficients[idx(u)]);
    expect(differingPixels(shot, await view.screenshot())).toBeGreaterThan(200);

    // Tangents at t = 0 and t = 1: four constraints, one solution — the Hermite curve of p0, p1, v0, v1.
    const slider = frame.locator('input[type="range"]').first();
    await slider.fill('0');
    await frame.getByRole('button', { name: /pin the tangent/i }).click();
    await slider.fill('1');
    await frame.getByRole('button', { name: /pin the tangent/i }).click();
    p = await probe(page);
    expect(p.pins.map((x) => x.kind)).toEqual(['point', 'point', 'tangent', 'tangent']);
    expect(p.rank).toBe(4);
    expect(p.free).toEqual([]);
    expect(p.disabledFields).toEqual(['a', 'b', 'c', 'd']);
    await expect(frame.locator('.ib-cubic-status')).toHaveText('Four independent constraints determine the cubic: the system has exactly one solution.');
    await expect(frame.getByRole('button', { name: /pin the point/i })).toBeDisabled();

    // Arrow keys on the tangent tip at t = 0: the tip moves 0.02 (drawn at a third), so Q'(0) grows by 0.06.
    const v0 = p.pins[2].value;
    await page.locator('[data-handle="pin3"]').focus();
    await page.keyboard.press('ArrowRight');
    p = await probe(page);
    expect(p.pins[2].value[0]).toBeCloseTo(v0[0] + 0.06, 3);
    const [p0, p1, t0, t1] = p.pins.map((x) => x.value);
    // Hermite's closed form: a = 2p0 − 2p1 + v0 + v1, b = −3p0 + 3p1 − 2v0 − v1, c = v0, d = p0.
    const hermite = [0, 1].map((j) => [2 * p0[j] - 2 * p1[j] + t0[j] + t1[j], -3 * p0[j] + 3 * p1[j] - 2 * t0[j] - t1[j], t0[j], p0[j]]);
    p.coefficients.forEach((c, r) => expectVec(c, [hermite[0][r], hermite[1][r]]));
    expectVec(dq(p.coefficients, 0), t0);

    // Moving the second tangent to t = 0 as well would contradict the first: refused, nothing changes.
    const t4 = frame.getByRole('spinbutton', { name: 't of constraint 4' });
    await t4.fill('0');
    await t4.press('Enter');
    await expect(page.locator('.ib-notice')).toContainText('Constraint 4 would contradict the others');
    const refused = await probe(page);
    expect(refused.pins[3].t).toBe(1);
    expect(refused.coefficients).toEqual(p.coefficients);
    await expect(t4).toHaveValue('1');

    // The second slide example releases every pin.
    await frame.getByTitle(/1 - t \+ 3t\^2 - t\^3/).click();
    p = await probe(page);
    expect(p.pins).toEqual([]);
    expect(p.free).toEqual(['a', 'b', 'c', 'd']);
    for (const { t, q: v } of p.curve) expect(v[0]).toBeCloseTo(1 - t + 3 * t * t - t ** 3, 12);
    await expect(frame.locator('.ib-cubic-status')).toContainText('No constraint pinned');
    // A typed coefficient: b_x = 2.
    const bx = frame.getByRole('spinbutton', { name: /^b x, the coefficient/ });
    await bx.fill('2');
    await bx.press('Enter');
    p = await probe(page);
    expect(p.coefficients[1][0]).toBe(2);
    expect(p.curve[2].q[0]).toBeCloseTo(1 - 0.5 + 2 * 0.25 - 0.125, 12);
    expect(problems).toEqual([]);
  });

  test('the copied link restores coefficients and pins; a malformed pin list is refused', async ({ page, context }) => {
    const problems = watchConsole(page);
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const frame = await openWidget(page, 'cubic', { pins: 'p,0,0,0;v,0,1,2;p,0.6,1,1', t: '0.25' });
    let p = await probe(page);
    expect(p.rank).toBe(3);
    expectVec(q(p.coefficients, 0.6), [1, 1]);
    expectVec(dq(p.coefficients, 0), [1, 2]);
    await page.locator('[data-handle="pin3"]').focus();
    await page.keyboard.press('Shift+ArrowUp');
    const saved = await state(page);
    const savedProbe = await probe(page);
    expect(savedProbe.pins[2].value[1]).toBeCloseTo(1.2, 9);
    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('embed=cubic');
    await page.goto(`${link}&test=1`);
    await waitForWidget(page, 'cubic');
    expect(await state(page)).toEqual(saved);
    p = await probe(page);
    expect(p.pins).toEqual(savedProbe.pins);
    p.coefficients.forEach((c, r) => expectVec(c, savedProbe.coefficients[r], 6));

    await openWidget(page, 'cubic', { pins: 'p,2,0,0' });
    await expect(page.locator('.ib-notice')).toContainText('could not be read');
    expect((await probe(page)).pins).toEqual([]);
    expect(problems).toEqual([]);
  });
});
