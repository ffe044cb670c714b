import { expect, test, type Page } from '@playwright/test';
import { differingPixels, dragHandle, openWidget, settle, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

interface SurfaceState {
  net: number[][];
  net2: number[][];
  basis: string;
  u: number;
  v: number;
  controlNet: boolean;
  second: boolean;
  c1: boolean;
}
interface SurfaceProbe {
  camera: number[];
  /** Q(a/8, b/8) for a, b = 0…8, row-major in a (u). */
  surface: number[][];
  surface2: number[][] | null;
  meshCorners: number[][];
  cursor: { u: number; v: number; point: number[]; du: number[]; dv: number[]; normal: number[] };
  seam: { position: number; derivative: number } | null;
  seamDerivatives: { first: number[]; second: number[] } | null;
  degenerate: number;
}

const probe = (page: Page) => widgetProbe<SurfaceProbe>(page, 'surface');
const state = (page: Page) => widgetState<SurfaceState>(page, 'surface');
const near = (a: number[], b: number[], digits = 4) => a.forEach((x, j) => expect(x).toBeCloseTo(b[j], digits));
const dot = (a: number[], b: number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
/** Bernstein cubic weights at t (an independent reference for the Bezier patch's edge). */
const bernstein = (t: number) => [(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t * t * (1 - t), t ** 3];

test.describe('surface widget (embed mode)', () => {
  // The shared machine can be very busy: a page load with fonts and KaTeX can take most of a minute.
  test.describe.configure({ timeout: 180_000 });
  test('Bezier patch: corners and edges from the net, the normal ⟂ both tangents; drag, keys in x, y and (Ctrl) z, orbit', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'surface');
    await expect(page).toHaveScreenshot('surface-embed.png');
    const s0 = await state(page);
    const p0 = await probe(page);
    // The Bezier patch interpolates its corners P00, P03, P30, P33 (probe samples and the drawn mesh).
    const corners = [0, 3, 12, 15].map((k) => s0.net[k]);
    [0, 8, 72, 80].forEach((k, i) => near(p0.surface[k], corners[i]));
    p0.meshCorners.forEach((m, i) => near(m, corners[i]));
    // The edge u = 0 is the Bezier curve of row 0 of the net: Q(0, 3/8) = Σ B_j(3/8) P_0j.
    const w = bernstein(3 / 8);
    near(p0.surface[3], [0, 1, 2].map((c) => w.reduce((acc, wj, j) => acc + wj * s0.net[j][c], 0)));
    // The unit normal at the cursor is orthogonal to both tangents.
    const { du, dv, normal } = p0.cursor;
    expect(Math.hypot(...normal)).toBeCloseTo(1, 6);
    expect(dot(normal, du) / Math.hypot(...du)).toBeCloseTo(0, 5);
    expect(dot(normal, dv) / Math.hypot(...dv)).toBeCloseTo(0, 5);

    // Dragging P12 moves it in the camera plane and reshapes the surface.
    const view = frame.locator('.ib-view-host').first();
    const shot = await view.screenshot();
    await dragHandle(page, 'P12', 0, -60);
    const s1 = await state(page);
    const moved = s1.net[6].map((x, c) => x - s0.net[6][c]);
    expect(Math.hypot(...moved)).toBeGreaterThan(0.5);
    // The camera looks at the net's bounding sphere (View.frameFigure): its orbit target.
    const [home] = await page.evaluate(() => (window.__inbetween as unknown as { views(id: string): { target: number[] }[] }).views('surface'));
    const toTarget = home.target.map((x, c) => x - p0.camera[c]);
    expect(Math.abs(dot(moved, toTarget)) / (Math.hypot(...moved) * Math.hypot(...toTarget))).toBeLessThan(0.05);
    s1.net.forEach((p, k) => k !== 6 && expect(p).toEqual(s0.net[k]));
    const p1 = await probe(page);
    expect(Math.hypot(...p1.surface[40].map((x, c) => x - p0.surface[40][c]))).toBeGreaterThan(0.1);
    expect(differingPixels(shot, await view.screenshot())).toBeGreaterThan(500);

    // Keys on a handle proxy: → x, ↑ y, Ctrl+↑ z (Shift coarse).
    await page.locator('[data-handle="P21"]').focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('Control+ArrowUp');
    await page.keyboard.press('Shift+Control+ArrowDown');
    const s2 = await state(page);
    near(s2.net[9], [s1.net[9][0] + 0.1, s1.net[9][1] + 0.1, s1.net[9][2] + 0.1 - 1], 9);
    // The (u, v) cursor's proxy: → u, ↑ v.
    await page.locator('[data-handle="uv"]').focus();
    await page.keyboard.press('Shift+ArrowRight');
    await page.keyboard.press('ArrowUp');
    const s3 = await state(page);
    expect(s3.u).toBeCloseTo(s2.u + 0.1, 9);
    expect(s3.v).toBeCloseTo(s2.v + 0.01, 9);

    // Dragging empty space orbits; the net stays where it is.
    const box = (await view.boundingBox())!;
    await page.mouse.move(box.x + 30, box.y + box.height - 30);
    await page.mouse.down();
    await page.mouse.move(box.x + 190, box.y + box.height - 50, { steps: 6 });
    await page.mouse.up();
    await settle(page);
    const cam = (await probe(page)).camera;
    expect(Math.hypot(...cam.map((x, c) => x - p0.camera[c]))).toBeGreaterThan(1);
    expect((await state(page)).net).toEqual(s3.net);
    expect(problems).toEqual([]);
  });

  test('B-spline toggle, a second patch joined C¹ (constraint keeps P2j, P3j, P4j collinear), the copied link restores it', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'surface');
    const s0 = await state(page);

    // B-spline over the same net: Q(0, 0) = (P00 + 4P01 + P02 + 4P10 + 16P11 + 4P12 + P20 + 4P21 + P22) / 36.
    await frame.getByRole('radio', { name: 'uniform B-spline' }).check();
    const b = await probe(page);
    const wb = [1, 4, 1];
    const ref = [0, 1, 2].map((c) => {
      let sum = 0;
      for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) sum += wb[i] * wb[j] * s0.net[4 * i + j][c];
      return sum / 36;
    });
    near(b.surface[0], ref);
    expect(Math.hypot(...b.surface[0].map((x, c) => x - s0.net[0][c]))).toBeGreaterThan(0.5);
    await frame.getByRole('radio', { name: 'Bezier' }).check();

    // The second patch shares row 3: C⁰ with a crease, then C¹.
    await frame.getByRole('checkbox', { name: 'Second patch' }).check();
    const c0 = await probe(page);
    expect(c0.seam!.position).toBeLessThan(1e-6);
    expect(c0.seam!.derivative).toBeGreaterThan(0.5);
    for (let k = 0; k <= 8; k++) near(c0.surface2![k], c0.surface[72 + k]);
    await frame.getByRole('checkbox', { name: /across the seam/ }).check();
    const c1 = await probe(page);
    expect(c1.seam!.derivative).toBeLessThan(1e-6);
    near(c1.seamDerivatives!.first, c1.seamDerivatives!.second, 6);

    // Dragging a row-4 point moves its mirror image in row 2: P2j + P4j = 2 P3j stays true.
    await dragHandle(page, 'P41', 0, -50);
    const s1 = await state(page);
    expect(Math.hypot(...s1.net2[1].map((x, c) => x - s0.net2[1][c]))).toBeGreaterThan(0.3);
    for (let j = 0; j < 4; j++) near(s1.net[8 + j].map((x, c) => x + s1.net2[j][c]), s1.net[12 + j].map((x) => 2 * x), 6);
    expect((await probe(page)).seam!.derivative).toBeLessThan(1e-6);

    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('embed=surface');
    await page.goto(`${link}&test=1`);
    await waitForWidget(page, 'surface');
    const restored = await state(page);
    expect(restored).toMatchObject({ basis: 'bezier', second: true, c1: true, controlNet: true });
    restored.net.forEach((p, k) => near(p, s1.net[k], 3));
    restored.net2.forEach((p, k) => near(p, s1.net2[k], 3));
    expect(problems).toEqual([]);
  });
});
