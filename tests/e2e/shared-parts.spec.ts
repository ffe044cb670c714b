import { expect, test, type Page } from '@playwright/test';
import { dragHandle, markPrograms, openWidget, settle, watchConsole, widgetProbe, widgetState } from './helpers';

/** The shared parts on their test-only fixtures (src/widgets/fixture-parts, src/widgets/fixture-3d). */

interface PartsState {
  points: number[][];
  step: number;
  t: number;
}
interface PartsProbe {
  position: number;
  lineCapacity: number;
  handles: number;
}
const probe = (page: Page, id: string) => widgetProbe<PartsProbe>(page, id);
const focused = (page: Page) => page.evaluate(() => document.activeElement?.getAttribute('data-handle') ?? null);
/**
 * Handle discs drawn (non-zero instances of the view's shared instanced discs, src/render/handle-discs.ts)
 * and the draw calls of a frame.
 */
const discs = (page: Page) =>
  page.evaluate(() => {
    type Inst = { isInstancedMesh?: boolean; parent: { renderOrder: number } | null; geometry: { type: string }; count: number; instanceMatrix: { array: ArrayLike<number> } };
    const stage = (window.__inbetween as unknown as { stage: { renderNow(): void; renderer: { info: { render: { calls: number } } }; eachView(f: (v: { scene: { traverse(f: (o: Inst) => void): void } }) => void): void } }).stage;
    stage.renderNow();
    let drawn = 0;
    stage.eachView((v) =>
      v.scene.traverse((o) => {
        if (!o.isInstancedMesh || o.parent?.renderOrder !== 20 || o.geometry.type !== 'CircleGeometry') return;
        const e = o.instanceMatrix.array;
        for (let i = 0; i < o.count; i++) if (Math.hypot(e[16 * i], e[16 * i + 1], e[16 * i + 2]) > 0) drawn++;
      }),
    );
    return { drawn, calls: stage.renderer.info.render.calls };
  });
const labels = (page: Page) => page.locator('[data-handle]').evaluateAll((els) => els.map((e) => e.getAttribute('aria-label')));

test.describe('point lists', () => {
  test('a list in the URL, add by button and double-click, delete by key, limits, growing line, dispose', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'fixture-parts', { points: '-3,0;0,2;3,0' });
    expect((await widgetState<PartsState>(page, 'fixture-parts')).points).toEqual([[-3, 0], [0, 2], [3, 0]]);
    expect(await labels(page)).toEqual(['P0', 'P1', 'P2']);
    const three = await discs(page);
    expect(three.drawn).toBe(3);
    // A dot's disc and ring are the same kind of mesh (instance colours on both): one shader program for
    // them all, not one for the coloured part and one for the white (a program costs a link at first draw).
    const dots = await markPrograms(page, true);
    expect(dots.meshes).toBeGreaterThanOrEqual(2);
    expect(dots.programs).toBe(1);

    // The button inserts after the focused point, halfway to the next, and focuses the new one.
    await page.locator('[data-handle="P0"]').focus();
    await frame.getByRole('button', { name: /add point/i }).click();
    let s = await widgetState<PartsState>(page, 'fixture-parts');
    expect(s.points).toEqual([[-3, 0], [-1.5, 1], [0, 2], [3, 0]]);
    expect(await labels(page)).toEqual(['P0', 'P1', 'P2', 'P3']);
    expect(await focused(page)).toBe('P1');
    // The polyline grew past its initial capacity of 2 points.
    expect((await probe(page, 'fixture-parts')).lineCapacity).toBeGreaterThanOrEqual(4);

    // Double-click on empty space adds a point there, inserted into the nearest segment (P2–P3).
    const view = frame.locator('.ib-view-host').first();
    const box = (await view.boundingBox())!;
    // World (1.5, 1) in a view fitting [-5, 5] × [-3, 3]: units per px = max(10 / w, 6 / h).
    const upp = Math.max(10 / box.width, 6 / box.height);
    await page.mouse.dblclick(box.x + box.width / 2 + 1.5 / upp, box.y + box.height / 2 - 1 / upp);
    s = await widgetState<PartsState>(page, 'fixture-parts');
    expect(s.points).toHaveLength(5);
    expect(s.points[3][0]).toBeCloseTo(1.5, 1);
    expect(s.points[3][1]).toBeCloseTo(1, 1);
    expect(await focused(page)).toBe('P3');

    // Adding stops at the maximum of 6, with a message.
    await frame.getByRole('button', { name: /add point/i }).click();
    await expect(frame.getByRole('button', { name: /add point/i })).toBeDisabled();
    expect((await widgetState<PartsState>(page, 'fixture-parts')).points).toHaveLength(6);
    // Six handles draw six discs in as many draw calls as three did (one instanced disc and ring per view).
    await page.locator('[data-handle="P0"]').focus();
    const six = await discs(page);
    expect(six.drawn).toBe(6);
    await page.locator('[data-handle="P0"]').blur();
    expect((await discs(page)).calls).toBe(three.calls);

    // Delete removes the focused point; focus moves to its neighbour; labels renumber.
    await page.locator('[data-handle="P1"]').focus();
    await page.keyboard.press('Delete');
    s = await widgetState<PartsState>(page, 'fixture-parts');
    expect(s.points).toHaveLength(5);
    expect(s.points[1]).toEqual([0, 2]);
    expect(await focused(page)).toBe('P1');
    for (let i = 0; i < 3; i++) await page.keyboard.press('Backspace');
    expect((await widgetState<PartsState>(page, 'fixture-parts')).points).toHaveLength(2);
    await page.keyboard.press('Delete'); // refused at the minimum of 2
    expect((await widgetState<PartsState>(page, 'fixture-parts')).points).toHaveLength(2);
    await expect(frame.locator('.ib-points-status')).toContainText('At least 2');
    // The removed points' discs are no longer drawn.
    expect((await discs(page)).drawn).toBe(2);

    // The list round-trips through the address bar.
    await dragHandle(page, 'P0', 30, -20);
    const now = (await widgetState<PartsState>(page, 'fixture-parts')).points;
    await expect.poll(() => new URL(page.url()).searchParams.get('points')).toBe(now.map((p) => p.map((x) => Number(x.toFixed(3))).join(',')).join(';'));

    // Dispose frees every geometry, including those of added and removed points.
    await page.evaluate(() => window.__inbetween.host('fixture-parts')!.unmount());
    await settle(page);
    expect(await page.evaluate(() => window.__inbetween.memory())).toEqual({ geometries: 0, textures: 0 });
    expect(problems).toEqual([]);
  });

  test('a malformed list gives the default points and a notice naming it', async ({ page }) => {
    const frame = await openWidget(page, 'fixture-parts', { points: '1,2;abc' });
    await expect(frame.locator('.ib-notice')).toContainText('points=1,2;abc');
    expect((await widgetState<PartsState>(page, 'fixture-parts')).points).toHaveLength(4);
    const tooMany = await openWidget(page, 'fixture-parts', { points: Array.from({ length: 7 }, (_, i) => `${i},0`).join(';') });
    await expect(tooMany.locator('.ib-notice')).toContainText('2 to 6 points');
  });
});

test.describe('step player', () => {
  test('N and P step, goto and reset from the deck actions, the caption follows, reduced motion jumps', async ({ page }) => {
    const frame = await openWidget(page, 'fixture-parts');
    await frame.locator('.ib-steps').click({ position: { x: 2, y: 2 } });
    await page.keyboard.press('n');
    await page.keyboard.press('N');
    expect((await widgetState<PartsState>(page, 'fixture-parts')).step).toBe(2);
    await expect(frame.locator('.ib-steps-caption')).toContainText('Step 3');
    await expect(frame.locator('.ib-steps-counter')).toHaveText('Step 3 of 4');
    // Playwright asks for reduced motion: the displayed position jumps with the step.
    expect((await probe(page, 'fixture-parts')).position).toBe(2);
    await page.keyboard.press('p');
    expect((await widgetState<PartsState>(page, 'fixture-parts')).step).toBe(1);
    await page.evaluate(() => window.__inbetween.goto('fixture-parts', 3));
    expect((await widgetState<PartsState>(page, 'fixture-parts')).step).toBe(3);
    await page.keyboard.press('n'); // already at the last step
    expect((await widgetState<PartsState>(page, 'fixture-parts')).step).toBe(3);
    await page.evaluate(() => window.__inbetween.action('fixture-parts', 'reset'));
    expect((await widgetState<PartsState>(page, 'fixture-parts')).step).toBe(0);
    // The step is part of the link.
    await page.evaluate(() => window.__inbetween.goto('fixture-parts', 2));
    await expect.poll(() => new URL(page.url()).searchParams.get('step')).toBe('2');
  });

  test.describe('with motion', () => {
    test.use({ reducedMotion: 'no-preference' });
    test('a step change is a smooth transition in fixed time steps that settles on the step', async ({ page }) => {
      await openWidget(page, 'fixture-parts');
      await page.evaluate(() => window.__inbetween.action('fixture-parts', 'next'));
      const seen: number[] = [];
      for (let i = 0; i < 60; i++) {
        const p = (await probe(page, 'fixture-parts')).position;
        seen.push(p);
        if (p === 1) break;
        await settle(page);
      }
      expect(seen[seen.length - 1]).toBe(1);
      expect(seen.some((p) => p > 0.05 && p < 0.95)).toBe(true);
      for (let i = 1; i < seen.length; i++) expect(seen[i]).toBeGreaterThanOrEqual(seen[i - 1]);
    });
  });
});

test.describe('3D handles', () => {
  interface Fixture3D {
    a: number[];
    b: number[];
  }
  test('drag in the camera plane, arrow keys in x, y and (with Ctrl) z, orbit, and a screenshot', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'fixture-3d');
    await expect(page).toHaveScreenshot('fixture-3d.png');
    const s0 = await widgetState<Fixture3D>(page, 'fixture-3d');
    const cam0 = (await widgetProbe<{ camera: number[] }>(page, 'fixture-3d')).camera;

    // A drag moves a in the plane through it facing the camera: the displacement is ⟂ to the view direction.
    await dragHandle(page, 'a', 80, -40);
    const s1 = await widgetState<Fixture3D>(page, 'fixture-3d');
    const d = s1.a.map((x, j) => x - s0.a[j]);
    const target = [0, 0.5, 0];
    const view = target.map((x, j) => x - cam0[j]);
    const dot = d.reduce((acc, x, j) => acc + x * view[j], 0) / (Math.hypot(...d) * Math.hypot(...view));
    expect(Math.hypot(...d)).toBeGreaterThan(0.5);
    expect(Math.abs(dot)).toBeLessThan(0.05);

    // Keys: → x + 0.1, ↑ y + 0.1, Ctrl+↑ z + 0.1, Shift+Ctrl+↓ z − 1.
    await page.locator('[data-handle="a"]').focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('Control+ArrowUp');
    await page.keyboard.press('Shift+Control+ArrowDown');
    const s2 = await widgetState<Fixture3D>(page, 'fixture-3d');
    expect(s2.a[0]).toBeCloseTo(s1.a[0] + 0.1, 9);
    expect(s2.a[1]).toBeCloseTo(s1.a[1] + 0.1, 9);
    expect(s2.a[2]).toBeCloseTo(s1.a[2] + 0.1 - 1, 9);
    expect(s2.b).toEqual(s0.b);

    // Dragging empty space orbits: the camera moves and the proxies follow the new projection.
    const before = (await page.locator('[data-handle="b"]').boundingBox())!;
    const box = (await frame.locator('.ib-view-host').boundingBox())!;
    await page.mouse.move(box.x + 40, box.y + box.height - 40);
    await page.mouse.down();
    await page.mouse.move(box.x + 200, box.y + box.height - 60, { steps: 6 });
    await page.mouse.up();
    await settle(page);
    const cam1 = (await widgetProbe<{ camera: number[] }>(page, 'fixture-3d')).camera;
    expect(Math.hypot(...cam1.map((x, j) => x - cam0[j]))).toBeGreaterThan(0.5);
    const after = (await page.locator('[data-handle="b"]').boundingBox())!;
    expect(Math.hypot(after.x - before.x, after.y - before.y)).toBeGreaterThan(10);
    expect((await widgetState<Fixture3D>(page, 'fixture-3d')).b).toEqual(s0.b);
    expect(problems).toEqual([]);
  });
});
