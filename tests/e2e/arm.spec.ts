import { expect, test, type Page } from '@playwright/test';
import { differingPixels, dragHandle, markPrograms, openWidget, settle, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

interface ArmState {
  step: number;
  S: number[];
  alpha: number;
  beta: number;
  a: number[];
  b: number[];
  c: number[];
  edit: boolean;
}
interface ArmProbe {
  position: number;
  forearm: number[][];
  upperArm: number[][];
  elbow: number[];
  shoulder: number[];
  formulaStep: number;
}

const state = (page: Page) => widgetState<ArmState>(page, 'arm');
const probe = (page: Page) => widgetProbe<ArmProbe>(page, 'arm');

/**
 * The closed form of the slides, written out independently of the widget's code: A·p = S + R(−β)·(c − b +
 * R(α)·(p − a)), so A is the rotation by α − β with translation S + R(−β)·(c − b − R(α)·a).
 */
function closedForm(s: ArmState): number[][] {
  const al = (s.alpha * Math.PI) / 180;
  const be = (s.beta * Math.PI) / 180;
  const rot = (t: number, v: number[]) => [Math.cos(t) * v[0] - Math.sin(t) * v[1], Math.sin(t) * v[0] + Math.cos(t) * v[1]];
  const ra = rot(al, s.a);
  const u = rot(-be, [s.c[0] - s.b[0] - ra[0], s.c[1] - s.b[1] - ra[1]]);
  const th = al - be;
  return [
    [Math.cos(th), -Math.sin(th), s.S[0] + u[0]],
    [Math.sin(th), Math.cos(th), s.S[1] + u[1]],
    [0, 0, 1],
  ];
}

function expectMatrix(actual: number[][], expected: number[][]): void {
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) expect(actual[r][c]).toBeCloseTo(expected[r][c], 6);
}

test.describe('arm widget (embed mode)', () => {
  test('stepping 1 → 7 with N ends at the closed form; each step shows its sentence and product', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'arm');
    expect((await state(page)).step).toBe(0);
    await expect(frame.locator('.ib-steps-caption')).toContainText('B is hiding behind A');
    await page.locator('.ib-widget').click({ position: { x: 5, y: 5 } });
    const captions: string[] = [];
    for (let i = 0; i < 6; i++) {
      await page.keyboard.press('n');
      captions.push((await frame.locator('.ib-steps-caption').textContent()) ?? '');
      if (i === 3) {
        // Step 5: T(−b), with the note about the slide's "−a".
        await expect(frame.locator('.ib-steps-note')).toBeVisible();
        await expect(frame.locator('.ib-steps-note')).toContainText('The slide says');
      }
    }
    expect(captions[1]).toContain('rotate A by the “elbow” angle');
    expect(captions[5]).toContain('Finally, translate by the shoulder position');
    await expect(frame.locator('.ib-steps-note')).toBeHidden();
    const s = await state(page);
    expect(s.step).toBe(6);
    const p = await probe(page);
    expect(p.position).toBe(6);
    expectMatrix(p.forearm, closedForm(s));
    // The elbow holds and b sits on S.
    expect(p.shoulder[0]).toBeCloseTo(s.S[0], 9);
    expect(p.shoulder[1]).toBeCloseTo(s.S[1], 9);
    const cW = [0, 1].map((r) => p.upperArm[r][0] * s.c[0] + p.upperArm[r][1] * s.c[1] + p.upperArm[r][2]);
    expect(p.elbow[0]).toBeCloseTo(cW[0], 9);
    expect(p.elbow[1]).toBeCloseTo(cW[1], 9);
    // The formula writes the final product with its numbers.
    expect(p.formulaStep).toBe(6);
    await expect(frame.locator('[data-cell="AR02"]')).toHaveText(closedForm(s)[0][2].toFixed(2).replace('-', '−'));
    await expect(frame.locator('.ib-area-formula')).toContainText('T(S)');
    await expect(page).toHaveScreenshot('arm-embed.png');
    // P goes back one step (and the products with it).
    await page.keyboard.press('p');
    expect((await state(page)).step).toBe(5);
    expect(problems).toEqual([]);
  });

  test('after step 7, dragging S, the α handle and the β slider pose the arm live; the link restores it', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const frame = await openWidget(page, 'arm', { step: '6' });
    const view = frame.locator('.ib-view-host').first();
    const before = await view.screenshot();
    const s0 = await state(page);
    const p0 = await probe(page);
    // The figure's flat see-through marks (the pieces, the points' discs and halos) are drawn double-sided alike:
    // one shader program for all of them, linked once at the first draw.
    const flat = await markPrograms(page, false);
    expect(flat.kinds.length, flat.kinds.join(' ')).toBeGreaterThanOrEqual(2);
    expect(flat.programs, flat.kinds.join(' ')).toBe(1);

    await dragHandle(page, 'S', 80, -60);
    const s1 = await state(page);
    expect(s1.S[0]).toBeGreaterThan(s0.S[0] + 0.5);
    expect(s1.S[1]).toBeGreaterThan(s0.S[1] + 0.4);
    const p1 = await probe(page);
    expect(p1.shoulder[0]).toBeCloseTo(s1.S[0], 9);
    expect(p1.shoulder[1]).toBeCloseTo(s1.S[1], 9);
    expectMatrix(p1.forearm, closedForm(s1));
    // The whole arm moved rigidly with S: the elbow by the same vector.
    expect(p1.elbow[0] - p0.elbow[0]).toBeCloseTo(s1.S[0] - s0.S[0], 9);
    expect(differingPixels(before, await view.screenshot())).toBeGreaterThan(500);

    // Dragging the α handle around the elbow (counter-clockwise on screen) raises α; the elbow stays.
    const handle = (await page.locator('[data-handle="alpha"]').boundingBox())!;
    const elbowBox = p1.elbow;
    await dragHandle(page, 'alpha', -40, -40);
    const s2 = await state(page);
    expect(s2.alpha).not.toBeCloseTo(s1.alpha, 0);
    const p2 = await probe(page);
    expect(p2.elbow[0]).toBeCloseTo(elbowBox[0], 9);
    expectMatrix(p2.forearm, closedForm(s2));
    expect(handle.width).toBeGreaterThan(20);
    // Keyboard: the focused α handle turns by 1° per arrow (10° with Shift).
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('Shift+ArrowUp');
    expect((await state(page)).alpha).toBeCloseTo(s2.alpha + 11, 6);
    // The β slider.
    await frame.getByRole('slider', { name: /β, shoulder angle/ }).fill('-40');
    const s3 = await state(page);
    expect(s3.beta).toBe(-40);
    expectMatrix((await probe(page)).upperArm.slice(0, 2).concat([[0, 0, 1]]), [
      [Math.cos((40 * Math.PI) / 180), -Math.sin((40 * Math.PI) / 180), (await probe(page)).upperArm[0][2]],
      [Math.sin((40 * Math.PI) / 180), Math.cos((40 * Math.PI) / 180), (await probe(page)).upperArm[1][2]],
      [0, 0, 1],
    ]);

    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('embed=arm');
    await page.goto(`${link}&test=1`);
    await waitForWidget(page, 'arm');
    const restored = await state(page);
    expect(restored.step).toBe(6);
    for (const k of ['S', 'a', 'b', 'c'] as const) for (const j of [0, 1]) expect(restored[k][j]).toBeCloseTo(s3[k][j], 3);
    expect(restored.alpha).toBeCloseTo(s3.alpha, 2);
    expect(restored.beta).toBe(-40);
    expectMatrix((await probe(page)).forearm, closedForm(restored));
  });

  test('edit structure: a, b, c are dragged on the untransformed pieces; stepping on leaves the editor', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'arm', { step: '3' });
    await expect(page.locator('[data-handle="c"]')).toBeHidden();
    await frame.getByLabel(/Edit structure/).check();
    await settle(page); // the hint line appears, the view shrinks: the proxies move on the next frame
    let s = await state(page);
    expect(s.edit).toBe(true);
    expect(s.step).toBe(0);
    await expect(page.locator('[data-handle="c"]')).toBeVisible();
    await expect(page.locator('[data-handle="S"]')).toBeHidden();
    const c0 = s.c;
    await dragHandle(page, 'c', -50, 0);
    s = await state(page);
    expect(s.c[0]).toBeLessThan(c0[0] - 0.3);
    // Dragged far away, c stays on B (the upper arm spans x 0.75…4.65, y 0.6…1.4).
    await dragHandle(page, 'c', 0, -400);
    s = await state(page);
    expect(s.c[1]).toBeLessThanOrEqual(1.4);
    await page.locator('.ib-widget').click({ position: { x: 5, y: 5 } });
    for (let i = 0; i < 6; i++) await page.keyboard.press('n');
    s = await state(page);
    expect(s.edit).toBe(false);
    expect(s.step).toBe(6);
    expectMatrix((await probe(page)).forearm, closedForm(s));
    // Unmounting frees every geometry (pieces, ghosts, arcs, discs, grid).
    await page.evaluate(() => window.__inbetween.host('arm')!.unmount());
    await settle(page);
    expect(await page.evaluate(() => window.__inbetween.memory())).toEqual({ geometries: 0, textures: 0 });
    expect(problems).toEqual([]);
  });
});

test.describe('arm widget transitions', () => {
  test.use({ reducedMotion: 'no-preference' });
  test('a step animates its own parameter: T(c) slides the elbow along c, R(α) turns A about a', async ({ page }) => {
    await openWidget(page, 'arm', { step: '2' });
    const s = await state(page);
    // Next: step 4, T(c). Mid-way the elbow A·a = f·c for the fraction f of the way.
    await page.evaluate(() => window.__inbetween.action('arm', 'next'));
    await expect.poll(async () => (await probe(page)).position).toBeGreaterThan(2.1);
    // A transition takes 0.9 s of fixed 1/60 s frames: the probe right after the poll is still mid-way.
    let p = await probe(page);
    expect(p.position).toBeLessThan(3);
    const f = p.elbow[0] / s.c[0];
    expect(f).toBeGreaterThan(0);
    expect(f).toBeLessThan(1);
    expect(p.elbow[1]).toBeCloseTo(f * s.c[1], 9);
    await expect.poll(async () => (await probe(page)).position, { timeout: 30_000 }).toBe(3);
    // From step 2 to step 3: during R(α) the elbow a stays at the origin while A turns.
    await openWidget(page, 'arm', { step: '1' });
    await page.evaluate(() => window.__inbetween.action('arm', 'next'));
    await expect.poll(async () => (await probe(page)).position).toBeGreaterThan(1.05);
    p = await probe(page);
    expect(Math.hypot(p.elbow[0], p.elbow[1])).toBeLessThan(1e-9);
    expect(p.position).toBeLessThan(2);
    // Rigid mid-turn (blending matrix entries would shrink A: |first column| < 1).
    expect(Math.hypot(p.forearm[0][0], p.forearm[1][0])).toBeCloseTo(1, 9);
    const turned = Math.atan2(p.forearm[1][0], p.forearm[0][0]);
    expect(turned).toBeGreaterThan(0);
    expect(turned).toBeLessThan((s.alpha * Math.PI) / 180);
  });
});
