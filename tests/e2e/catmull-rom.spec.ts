import { expect, test, type Page } from '@playwright/test';
import { catmullRom, type CatmullRomEnds } from '../../src/core';
import { dragHandle, openWidget, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

interface CatmullState {
  points: number[][];
  param: 'uniform' | 'centripetal' | 'chordal';
  ends: CatmullRomEnds;
  closed: boolean;
  compare: boolean;
  u: number;
  focus: number;
}
interface CatmullProbe {
  sampleCount: number;
  samples: number[];
  segmentCount: number;
  segment: number;
  q: number[];
  tangent: number[] | null;
  curveTangent: number[] | null;
  crossings: { segment: number; point: number[] }[];
  otherCrossings: Partial<Record<CatmullState['param'], number>>;
  handles: number;
}

const ID = 'catmull-rom';
const state = (page: Page) => widgetState<CatmullState>(page, ID);
const probe = (page: Page) => widgetProbe<CatmullProbe>(page, ID);
const focused = (page: Page) => page.evaluate(() => document.activeElement?.getAttribute('data-handle') ?? null);
const ALPHA = { uniform: 0, centripetal: 0.5, chordal: 1 };

/** The drawn samples against the core's catmullRom for the widget's own state (Float32 buffer: 1e-5). */
async function expectCoreSamples(page: Page): Promise<CatmullProbe> {
  const [s, p] = [await state(page), await probe(page)];
  const reference = catmullRom(s.points, { alpha: ALPHA[s.param], ends: s.ends, closed: s.closed });
  expect(p.segmentCount).toBe(reference.segmentCount);
  const expected = reference.sampleInto(new Float64Array(2 * p.sampleCount), p.sampleCount);
  expect(p.samples).toHaveLength(expected.length);
  for (let k = 0; k < expected.length; k++) expect(Math.abs(p.samples[k] - expected[k])).toBeLessThan(1e-5);
  return p;
}

test.describe('catmull-rom widget (embed mode)', () => {
  test('opens on the slide’s picture, draws the core’s curve, and the parametrisation changes it', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, ID);
    await expect(frame.locator('.ib-notice')).toBeHidden();
    await expect(page).toHaveScreenshot('catmull-rom-embed.png');
    const s0 = await state(page);
    expect(s0).toMatchObject({ param: 'uniform', ends: 'none', closed: false, focus: 2 });
    const uniform = await expectCoreSamples(page);
    // The slide's end rule: 6 points, 3 segments, from P1 to P4.
    expect(uniform.segmentCount).toBe(3);
    expect(uniform.samples.slice(0, 2)).toEqual(s0.points[1]);
    // The tangent construction at P2 is half of P1 → P3 (the slide: p′ᵢ = (pᵢ₊₁ − pᵢ₋₁)/2).
    const half = [0, 1].map((j) => (s0.points[3][j] - s0.points[1][j]) / 2);
    expect(uniform.tangent![0]).toBeCloseTo(half[0], 12);
    expect(uniform.tangent![1]).toBeCloseTo(half[1], 12);
    await expect(frame.locator('[data-cell="tx"]')).toHaveText(half[0].toFixed(2));
    // The matrix view shows [P1 P2 P3 P4] for the segment under Q(t) (u = 1.35: segment 2 of 3, i = 2).
    await expect(frame.locator('[data-cell="i"]')).toHaveText('2');
    await expect(frame.locator('[data-cell="g30"]')).toHaveText(s0.points[4][0].toFixed(2).replace('-', '−'));
    await expect(frame.locator('[data-cell="qx"]')).toHaveText(uniform.q[0].toFixed(2).replace('-', '−'));

    // Centripetal: a different curve (still the core's), the Hermite form instead of ½·M_CR, the curve's own tangent.
    await frame.getByRole('radio', { name: /centripetal/ }).check();
    const centripetal = await expectCoreSamples(page);
    expect((await state(page)).param).toBe('centripetal');
    const moved = centripetal.samples.reduce((m, x, k) => Math.max(m, Math.abs(x - uniform.samples[k])), 0);
    expect(moved).toBeGreaterThan(0.05);
    await expect(frame.locator('[data-cell="qx"]')).toBeHidden();
    await expect(frame.locator('[data-cell="hqx"]')).toHaveText(centripetal.q[0].toFixed(2).replace('-', '−'));
    await expect(frame.locator('.ib-cr-note')).toContainText('uniform matrix');
    expect(centripetal.curveTangent).not.toEqual(centripetal.tangent);
    // Reflect ends reach P0 and P5 (5 segments); a closed loop has 6.
    await frame.getByRole('radio', { name: 'reflect' }).check();
    expect((await expectCoreSamples(page)).segmentCount).toBe(5);
    await frame.getByRole('checkbox', { name: 'Closed loop' }).check();
    const loop = await expectCoreSamples(page);
    expect(loop.segmentCount).toBe(6);
    expect(loop.samples.slice(-2)).toEqual(loop.samples.slice(0, 2));
    expect(problems).toEqual([]);
  });

  test('points are added and removed by keyboard and in the URL; the construction follows the focus', async ({ page }) => {
    const frame = await openWidget(page, ID, { points: '-6,-1;-3,2;0,-1;3,2;6,-1' });
    expect((await state(page)).points).toEqual([[-6, -1], [-3, 2], [0, -1], [3, 2], [6, -1]]);
    expect((await probe(page)).handles).toBe(5);
    await expect(page.locator('[data-handle]')).toHaveCount(6); // the points and Q(t)

    // Focus P1, then the Add button by keyboard: a point halfway to P2 is inserted and focused.
    await page.locator('[data-handle="P1"]').focus();
    expect((await state(page)).focus).toBe(1);
    const add = frame.getByRole('button', { name: /add point/i });
    await add.focus();
    await page.keyboard.press('Enter');
    let s = await state(page);
    expect(s.points).toEqual([[-6, -1], [-3, 2], [-1.5, 0.5], [0, -1], [3, 2], [6, -1]]);
    expect(await focused(page)).toBe('P2');
    expect(s.focus).toBe(2);
    let p = await expectCoreSamples(page);
    expect(p.tangent).toEqual([1.5, -1.5]); // (P3 − P1)/2
    // Tab order: the points, then Q(t) last (also after the list grew).
    await page.locator('[data-handle="P5"]').focus();
    await page.keyboard.press('Tab');
    expect(await focused(page)).toBe('q');

    // Arrow keys move the focused point; Delete removes it; the URL follows.
    await page.locator('[data-handle="P3"]').focus();
    await page.keyboard.press('Shift+ArrowUp');
    s = await state(page);
    expect(s.points[3]).toEqual([0, 0]);
    await page.keyboard.press('Delete');
    s = await state(page);
    expect(s.points).toEqual([[-6, -1], [-3, 2], [-1.5, 0.5], [3, 2], [6, -1]]);
    await expect.poll(() => new URL(page.url()).searchParams.get('points')).toBe('-6,-1;-3,2;-1.5,0.5;3,2;6,-1');
    await page.keyboard.press('Delete');
    await page.keyboard.press('Delete'); // refused: 4 points is the minimum
    expect((await state(page)).points).toHaveLength(4);
    await expect(frame.locator('.ib-points-status')).toContainText('At least 4');
    p = await expectCoreSamples(page);
    expect(p.segmentCount).toBe(1);
    // The first point has no left neighbour under the slide's end rule: no construction, and it says why.
    await page.locator('[data-handle="P0"]').focus();
    expect((await probe(page)).tangent).toBeNull();
    await expect(frame.locator('.ib-cr-status').last()).toContainText('no left neighbour');

    // A malformed list falls back to the default with a notice.
    await openWidget(page, ID, { points: '1,2;3' });
    await expect(frame.locator('.ib-notice')).toContainText('points=1,2;3');
    expect((await state(page)).points).toHaveLength(6);
  });

  test('Q(t) slides along the spline; the preset loops only when uniform; the copied link restores it all', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const frame = await openWidget(page, ID);
    const u0 = (await state(page)).u;
    await dragHandle(page, 'q', 120, -40, 10);
    const u1 = (await state(page)).u;
    expect(u1).toBeGreaterThan(u0 + 0.1);
    // The dragged Q(t) lies on the drawn curve: the probe's Q is the core's point at the new u.
    const s1 = await state(page);
    const onCurve = catmullRom(s1.points, { ends: 'none' }).point(s1.u);
    const q = (await probe(page)).q;
    expect(Math.hypot(q[0] - onCurve[0], q[1] - onCurve[1])).toBeLessThan(1e-9);
    await page.locator('[data-handle="q"]').focus();
    await page.keyboard.press('ArrowRight');
    expect((await state(page)).u).toBeCloseTo(u1 + 0.05, 3);
    // The slider spans the whole spline, u ∈ [0, segmentCount].
    await expect(frame.locator('input[type="range"]')).toHaveAttribute('max', '3');

    await frame.getByTitle(/uniform catmull-rom loops/i).click();
    let p = await probe(page);
    expect(p.crossings.map((c) => c.segment)).toEqual([0]);
    expect(p.otherCrossings).toEqual({ centripetal: 0, chordal: 0 });
    await expect(frame.locator('.ib-area-caption .ib-warning')).toContainText('crosses itself within segment 1');
    const view = frame.locator('.ib-view-host').first();
    await expect(view).toHaveScreenshot('catmull-rom-preset.png');
    await frame.getByRole('radio', { name: /centripetal/ }).check();
    p = await probe(page);
    expect(p.crossings).toEqual([]);
    expect(p.otherCrossings.uniform).toBe(1);
    await expect(frame.locator('.ib-area-caption .ib-warning')).toHaveText('');

    await page.locator('[data-handle="P3"]').focus();
    await page.keyboard.press('ArrowLeft');
    await frame.locator('input[type="range"]').fill('0.8');
    const before = await state(page);
    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('embed=catmull-rom');
    await page.goto(`${link}&test=1`);
    await waitForWidget(page, ID);
    const after = await state(page);
    expect({ ...after, points: [] }).toEqual({ ...before, points: [] });
    after.points.forEach((pt, i) => pt.forEach((x, j) => expect(x).toBeCloseTo(before.points[i][j], 3)));
    await expectCoreSamples(page);
  });
});
