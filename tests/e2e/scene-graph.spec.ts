import { expect, test, type Page } from '@playwright/test';
import { differingPixels, openWidget, settle, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

interface SgState {
  step: number;
  slide: boolean;
  baseX: number;
}
interface SgProbe {
  step: number;
  kind: string;
  node: string | null;
  depth: number;
  stack: string[];
  lit: string | null;
  drawn: string[];
  codeLine: number;
  solid: Record<string, number[][]>;
  ghost: Record<string, number[][]>;
  camera: number[];
}
const state = (page: Page) => widgetState<SgState>(page, 'scene-graph');
const probe = (page: Page) => widgetProbe<SgProbe>(page, 'scene-graph');
const origin = (M: number[][]) => [M[0][3], M[1][3], M[2][3]];

/**
 * The robot hammer's joints by hand: base at (x, 0, 0); the lower arm 0.5 up; the upper arm 2.6 higher,
 * turned by −1 rad about z; the hammer 2.2 along it, turned by another −0.9 rad.
 */
const rz = (t: number, v: number[]) => [v[0] * Math.cos(t) - v[1] * Math.sin(t), v[0] * Math.sin(t) + v[1] * Math.cos(t), v[2]];
const add = (u: number[], v: number[]) => u.map((x, j) => x + v[j]);
function hammerJoint(x: number): number[] {
  return [x + 2.2 * Math.sin(1), 3.1 + 2.2 * Math.cos(1), 0];
}
/** The slide's order L_hammer·L_upper·L_lower·L_base applied to the origin. */
function hammerJointSlide(x: number): number[] {
  const lower = [x, 0.5, 0]; // T(0, 0.5, 0)·T(x, 0, 0)·0
  const upper = add([0, 2.6, 0], rz(-1, lower));
  return add([0, 2.2, 0], rz(-0.9, upper));
}
function expectPoint(actual: number[], expected: number[]): void {
  for (let j = 0; j < 3; j++) expect(actual[j]).toBeCloseTo(expected[j], 9);
}

test.describe('scene-graph widget (embed mode)', () => {
  test('steps the traversal: push, draw, pop with the stack depth, the lit part and the code line', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'scene-graph');
    // Lecture-ready default: the deepest point, drawing the hammer with four matrices on the stack.
    let p = await probe(page);
    expect([p.kind, p.node, p.depth, p.lit, p.codeLine]).toEqual(['draw', 'hammer', 4, 'hammer', 3]);
    expect(p.stack).toEqual(['base', 'lowerArm', 'upperArm', 'hammer']);
    expectPoint(origin(p.solid.hammer), hammerJoint(1.5));
    await expect(frame.locator('.ib-code-current')).toHaveText('    mesh->draw(transform);');
    await expect(frame.locator('.ib-sg-current')).toHaveAttribute('data-node', 'hammer');
    await expect(frame.locator('[data-cell="m303"]')).toHaveText(hammerJoint(1.5)[0].toFixed(2));
    await expect(page).toHaveScreenshot('scene-graph-embed.png');

    await page.locator('.ib-widget').click({ position: { x: 5, y: 5 } });
    await page.keyboard.press('n'); // pop hammer
    p = await probe(page);
    expect([p.kind, p.node, p.depth, p.lit, p.codeLine]).toEqual(['pop', 'hammer', 3, null, 13]);
    await expect(frame.locator('[data-cell="m303"]')).toHaveCount(0); // the hammer's matrix left the stack
    for (let i = 0; i < 3; i++) await page.keyboard.press('n');
    p = await probe(page);
    expect([p.kind, p.node, p.depth]).toEqual(['pop', 'base', 0]);
    expect(p.drawn).toEqual(['base', 'lowerArm', 'upperArm', 'hammer']);

    await frame.getByTitle('Go to the first step').click();
    p = await probe(page);
    expect([p.kind, p.depth, p.drawn.length]).toEqual(['start', 0, 0]);
    const depths: number[] = [];
    const lits: (string | null)[] = [];
    for (let i = 0; i < 12; i++) {
      await page.keyboard.press('n');
      p = await probe(page);
      depths.push(p.depth);
      lits.push(p.lit);
      if (p.kind === 'push') expect(p.codeLine).toBe(p.node === 'base' ? 0 : 11);
    }
    expect(depths).toEqual([1, 1, 2, 2, 3, 3, 4, 4, 3, 2, 1, 0]);
    expect(lits).toEqual([null, 'base', null, 'lowerArm', null, 'upperArm', null, 'hammer', null, null, null, null]);
    expect((await state(page)).step).toBe(12);
    expect(problems).toEqual([]);
  });

  test("the slide's order draws the parts in the wrong place; the slide's code is quoted; the link restores it", async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'scene-graph');
    await expect(frame.locator('.ib-code-changed')).toHaveCount(2);
    await frame.getByLabel(/The slide’s order/).check();
    expect((await state(page)).slide).toBe(true);
    const lines = await frame.locator('.ib-code-line').allTextContents();
    expect(lines[9]).toBe('        Mesh subMesh = mesh->getSubMesh();');
    expect(lines[11]).toBe('        renderMesh(subMeshTransform * transform, subMesh);');
    await expect(frame.locator('.ib-code-changed')).toHaveCount(0);
    const p = await probe(page);
    // Solid parts sit where L·M_parent puts them; the ghosts where M_parent·L does.
    expectPoint(origin(p.solid.hammer), hammerJointSlide(1.5));
    expectPoint(origin(p.ghost.hammer), hammerJoint(1.5));
    const off = Math.hypot(...origin(p.solid.hammer).map((v, j) => v - hammerJoint(1.5)[j]));
    expect(off).toBeGreaterThan(1);
    expectPoint(origin(p.solid.base), [1.5, 0, 0]); // the root is the same either way
    await expect(frame.locator('.ib-area-caption')).toContainText('wrong place');
    await expect(page).toHaveScreenshot('scene-graph-slide.png');

    // The push captions follow the order: the hammer's push names L_hammer·L_upper·L_lower·L_base.
    await page.evaluate(() => window.__inbetween.goto('scene-graph', 7));
    await expect(frame.locator('.ib-steps-caption annotation').last()).toHaveText(/L_\{\\text\{hammer\}\}\\,L_\{\\text\{upper\}\}/);
    await page.evaluate(() => window.__inbetween.goto('scene-graph', 5));
    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('embed=scene-graph');
    await page.goto(`${link}&test=1`);
    await waitForWidget(page, 'scene-graph');
    expect(await state(page)).toEqual({ step: 5, slide: true, baseX: 1.5 });
    const q = await probe(page);
    expect([q.kind, q.node, q.depth]).toEqual(['push', 'upperArm', 3]);
    expect(problems).toEqual([]);
  });

  test('orbit the camera by dragging the view; moving the base carries every part (parent · local)', async ({ page }) => {
    const frame = await openWidget(page, 'scene-graph');
    const view = frame.locator('.ib-view-host').first();
    const before = await view.screenshot();
    const cam0 = (await probe(page)).camera;
    const box = (await view.boundingBox())!;
    await page.mouse.move(box.x + box.width * 0.15, box.y + box.height * 0.8);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.45, box.y + box.height * 0.7, { steps: 8 });
    await page.mouse.up();
    await settle(page);
    const cam1 = (await probe(page)).camera;
    expect(Math.hypot(...cam1.map((v, j) => v - cam0[j]))).toBeGreaterThan(1);
    expect(differingPixels(before, await view.screenshot())).toBeGreaterThan(1000);

    await frame.getByRole('slider', { name: /Translate the base/ }).fill('4');
    const p = await probe(page);
    expect((await state(page)).baseX).toBe(4);
    expectPoint(origin(p.solid.lowerArm), [4, 0.5, 0]);
    expectPoint(origin(p.solid.hammer), hammerJoint(4));
    await expect(frame.locator('.ib-sg-node[data-node="base"] > .ib-sg-row .ib-sg-local')).toHaveText('L = T(4, 0, 0)');
    // Unmounting frees every geometry (parts, ghosts, edges, grid, axes).
    await page.evaluate(() => window.__inbetween.host('scene-graph')!.unmount());
    await settle(page);
    expect(await page.evaluate(() => window.__inbetween.memory())).toEqual({ geometries: 0, textures: 0 });
  });
});
