import { expect, test, type Page } from '@playwright/test';
import { differingPixels, dragHandle, openWidget, settle, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

interface RhState {
  rel: string;
  part: string;
  baseT: number[];
  lowerArmT: number[];
  upperArmT: number[];
  hammerT: number[];
  baseA: number[];
  lowerArmA: number[];
  upperArmA: number[];
  hammerA: number[];
}
interface RhProbe {
  rel: string;
  solid: Record<string, number[][]>;
  ghost: Record<string, number[][]>;
  ghostVisible: boolean;
  local: Record<string, number[][]>;
  outOfPlace: string[];
  camera: number[];
}
const state = (page: Page) => widgetState<RhState>(page, 'robot-hammer');
const probe = (page: Page) => widgetProbe<RhProbe>(page, 'robot-hammer');
const origin = (M: number[][]) => [M[0][3], M[1][3], M[2][3]];

/**
 * The robot hammer's joints by hand (src/core/scene-graph.ts's rest pose): the lower arm 0.5 above the
 * base, the upper arm 2.6 higher and leaning by −1 rad about z, the hammer 2.2 along the upper arm.
 */
const hammerJoint = (x: number) => [x + 2.2 * Math.sin(1), 3.1 + 2.2 * Math.cos(1), 0];
/** Ry(θ) · Rz(φ) · T as a row-major 4×4, by hand. */
function expectMatrix(actual: number[][], expected: number[][]): void {
  for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) expect(actual[r][c], `[${r}][${c}]`).toBeCloseTo(expected[r][c], 9);
}
function expectPoint(actual: number[], expected: number[]): void {
  for (let j = 0; j < 3; j++) expect(actual[j]).toBeCloseTo(expected[j], 9);
}

test.describe('robot-hammer widget (embed mode)', () => {
  test.setTimeout(180_000);

  test('relative to the origin every part needs its own move; relative to the parent the base carries everything', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'robot-hammer');
    // Lecture-ready default: "translate base by (5, 0, 0)" relative to the origin moved only the base.
    let p = await probe(page);
    expect(p.rel).toBe('origin');
    expectPoint(origin(p.solid.base), [5, 0, 0]);
    expectPoint(origin(p.solid.lowerArm), [0, 0.5, 0]);
    expectPoint(origin(p.solid.hammer), hammerJoint(0));
    expectPoint(origin(p.ghost.hammer), hammerJoint(5)); // where it belongs
    expect(p.outOfPlace).toEqual(['lowerArm', 'upperArm', 'hammer']);
    // L = W_parent⁻¹·W: the lower arm now sits 5 to the left of its base.
    expectPoint(origin(p.local.lowerArm), [-5, 0.5, 0]);
    await expect(frame.locator('.ib-rh-status')).toHaveText('Out of place relative to its parent: lower arm, upper arm, hammer.');
    await expect(frame.locator('[data-cell="baseW03"]')).toHaveText('5.00');
    await expect(page).toHaveScreenshot('robot-hammer-embed.png');

    // The slide's repetition: translate lower arm, upper arm and hammer by (5, 0, 0) one by one.
    const translate = frame.getByTitle('Translate the selected part by (5, 0, 0)');
    await translate.click(); // the lower arm is selected
    expect((await probe(page)).outOfPlace).toEqual(['upperArm', 'hammer']);
    for (const name of ['upper arm', 'hammer']) {
      await frame.getByRole('radio', { name, exact: true }).check();
      await translate.click();
    }
    p = await probe(page);
    expect(p.outOfPlace).toEqual([]);
    expectPoint(origin(p.solid.hammer), hammerJoint(5));

    // Rotating the lower arm relative to the origin leaves its descendants behind.
    const upperBefore = p.solid.upperArm;
    await frame.getByTitle('Rotate the lower arm by −90 degrees about its local y axis').click();
    p = await probe(page);
    expect((await state(page)).lowerArmA).toEqual([-90, 0]);
    expectMatrix(p.solid.upperArm, upperBefore);
    expect(p.outOfPlace).toEqual(['upperArm', 'hammer']);

    // Relative to the parent: from the model pose, translate the base (and its descendants), then rotate.
    await frame.getByRole('button', { name: 'Reset every part to the model pose' }).click();
    await frame.getByRole('radio', { name: 'relative to its parent' }).check();
    await frame.getByRole('radio', { name: 'base', exact: true }).check();
    await translate.click();
    p = await probe(page);
    expect([p.rel, p.ghostVisible, p.outOfPlace]).toEqual(['parent', false, []]);
    expectPoint(origin(p.solid.hammer), hammerJoint(5));
    await frame.getByTitle('Rotate the lower arm by −90 degrees about its local y axis').click();
    p = await probe(page);
    // W_lower = T(5, 0.5, 0)·Ry(−90°) by hand; the hammer's joint swings from +x to +z about the lower arm.
    expectMatrix(p.solid.lowerArm, [
      [0, 0, -1, 5],
      [0, 1, 0, 0.5],
      [1, 0, 0, 0],
      [0, 0, 0, 1],
    ]);
    expectMatrix(p.local.lowerArm, [
      [0, 0, -1, 0],
      [0, 1, 0, 0.5],
      [1, 0, 0, 0],
      [0, 0, 0, 1],
    ]);
    expectPoint(origin(p.solid.hammer), [5, 3.1 + 2.2 * Math.cos(1), 2.2 * Math.sin(1)]);
    await expect(frame.locator('[data-cell="lowerArmW02"]')).toHaveText('−1.00');
    expect(problems).toEqual([]);
  });

  test('orbit, drag a joint, the keyboard, the copied link, and disposal', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'robot-hammer');
    const view = frame.locator('.ib-view-host').first();
    const before = await view.screenshot();
    const cam0 = (await probe(page)).camera;
    const box = (await view.boundingBox())!;
    await page.mouse.move(box.x + box.width * 0.1, box.y + box.height * 0.85);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.4, box.y + box.height * 0.75, { steps: 8 });
    await page.mouse.up();
    await settle(page);
    const cam1 = (await probe(page)).camera;
    expect(Math.hypot(...cam1.map((v, j) => v - cam0[j]))).toBeGreaterThan(1);
    expect(differingPixels(before, await view.screenshot())).toBeGreaterThan(1000);

    // Drag the hammer's joint: relative to the origin only the hammer moves, and it is selected.
    const hammerBefore = (await probe(page)).solid.hammer;
    await dragHandle(page, 'hammer', 70, 30);
    const st = await state(page);
    expect(st.part).toBe('hammer');
    expect(Math.hypot(...st.hammerT)).toBeGreaterThan(0.3);
    let p = await probe(page);
    expectPoint(origin(p.solid.hammer), hammerJoint(0).map((v, j) => v + st.hammerT[j]));
    expect(Math.hypot(...origin(p.solid.hammer).map((v, j) => v - hammerBefore[j][3]))).toBeGreaterThan(0.3);
    expectPoint(origin(p.solid.upperArm), [0, 3.1, 0]);

    // Keyboard: the lower arm's joint, → moves it by 0.1 in x; a joint slider with the arrow keys.
    await page.locator('[data-handle="lowerArm"]').focus();
    await page.keyboard.press('ArrowRight');
    expect((await state(page)).lowerArmT[0]).toBeCloseTo(0.1, 9);
    const slider = frame.getByRole('slider', { name: 'Bend of the lower arm about its local z axis, in degrees' });
    await slider.focus();
    for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
    expect((await state(page)).lowerArmA).toEqual([0, 5]);
    p = await probe(page);
    // Tilted by 5° about its own joint: its top (2.6 up the box) moves to −2.6·sin 5° in x.
    const top = [p.solid.lowerArm[0][1] * 2.6 + p.solid.lowerArm[0][3], p.solid.lowerArm[1][1] * 2.6 + p.solid.lowerArm[1][3]];
    expect(top[0]).toBeCloseTo(0.1 - 2.6 * Math.sin((5 * Math.PI) / 180), 9);
    expect(top[1]).toBeCloseTo(0.5 + 2.6 * Math.cos((5 * Math.PI) / 180), 9);

    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('embed=robot-hammer');
    const saved = await state(page);
    await page.goto(`${link}&test=1`);
    await waitForWidget(page, 'robot-hammer');
    expect(await state(page)).toEqual(saved);
    expectPoint(origin((await probe(page)).solid.hammer), origin(p.solid.hammer));

    await page.evaluate(() => window.__inbetween.host('robot-hammer')!.unmount());
    await settle(page);
    expect(await page.evaluate(() => window.__inbetween.memory())).toEqual({ geometries: 0, textures: 0 });
    expect(problems).toEqual([]);
  });
});
