import { expect, test, type Locator, type Page } from '@playwright/test';
import { differingPixels, dragHandle, openWidget, settle, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

interface RibbonState {
  points: number[][];
  closed: boolean;
  frame: string;
  shape: string;
  seam: boolean;
  clones: number;
  s: number;
  bank: boolean;
  roll: number[][];
}
interface RibbonProbe {
  samples: number;
  frame: string;
  preset: string | null;
  undefinedFrames: number;
  holonomyDeg: number;
  seamGapDeg: number | null;
  normalsAt: { i: number; V: number[] }[];
  flips: number;
  angleMinusIntegral: number;
  sweeps: number;
  geometries: number[];
  rider: { position: number[]; up: number[] };
  middle: number[];
  bank: boolean;
  /** At the samples of normalsAt: the frame before banking, the Frenet normal, the tangent, the roll (°). */
  at: { U: number[]; N: number[]; T: number[]; deg: number }[];
  threeInput: { closed: boolean; points: number[]; tangents: number[] } | null;
  ready: boolean;
}
/** The roll plot and three's frames load on first use: wait until what the state asks for is there. */
const ready = (page: Page) => expect.poll(async () => (await probe(page)).ready).toBe(true);
const probe = (page: Page) => widgetProbe<RibbonProbe>(page, 'ribbon');
const dot = (a: number[], b: number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const normalAt = (p: RibbonProbe, i: number) => p.normalsAt.find((n) => n.i === i)!.V;
const cross = (a: number[], b: number[]) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

/** Every shown normal is the unbanked one turned about T̂ by the roll there: cos and sin of φ, checked apart. */
function expectBanked(p: RibbonProbe): void {
  p.normalsAt.forEach(({ V }, k) => {
    const { U, T, deg } = p.at[k], phi = (deg * Math.PI) / 180, t = Math.hypot(T[0], T[1], T[2]);
    expect(dot(U, V)).toBeCloseTo(Math.cos(phi), 5);
    expect(dot(cross(U, V), T) / t).toBeCloseTo(Math.sin(phi), 5);
  });
}

/** A screenshot of the main view's square around the curve's middle sample. */
async function aroundMiddle(page: Page, frame: Locator): Promise<Buffer> {
  const box = (await frame.locator('.ib-view-host').first().boundingBox())!;
  const [x, y] = (await probe(page)).middle;
  return page.screenshot({ clip: { x: box.x + x - 90, y: box.y + y - 70, width: 180, height: 140 } });
}

test.describe('ribbon widget (embed mode)', () => {
  // Two 3D views with 4096-sample lit surfaces on SwiftShader (CPU): a load takes a while on a busy machine.
  test.describe.configure({ timeout: 120_000 });
  test('opens clean on the trefoil and matches its screenshot; a drag re-sweeps the 4096-sample ribbon in place', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'ribbon');
    await expect(frame.locator('.ib-notice')).toBeHidden();
    await expect(page).toHaveScreenshot('ribbon-embed.png');
    const p0 = await probe(page);
    expect(p0.samples).toBe(4096);
    expect(p0.preset).toBe('trefoil');
    expect(p0.frame).toBe('transport');
    // Closed and seam fixed: the last normal is the first; the holonomy to spread is a real twist.
    expect(Math.abs(p0.holonomyDeg)).toBeGreaterThan(10);
    expect(p0.seamGapDeg!).toBeLessThan(0.01);
    // Where the Frenet frame exists the angle from V⃗ to N̂ is ∫τ ds + const (O(h²) apart at 4096 samples).
    expect(p0.angleMinusIntegral).toBeLessThan(5e-3);

    const s0 = await widgetState<RibbonState>(page, 'ribbon');
    const view = frame.locator('.ib-view-host').first();
    const before = await view.screenshot();
    // During the drag the plots, the readout and the rider view wait, dimmed (redrawn every third move they kept
    // the drag over its budget); the ribbon follows every move. When the point is let go they show the new curve.
    const kappaPath = () => frame.locator('.ib-ribbon-plot path').first().getAttribute('d');
    const formula = frame.locator('.ib-area-formula');
    const riderView = frame.locator('.ib-area-side .ib-view-host');
    const plotBefore = await kappaPath();
    const handle = (await page.locator('[data-handle="P3"]').first().boundingBox())!;
    const hx = handle.x + handle.width / 2, hy = handle.y + handle.height / 2;
    await page.mouse.move(hx, hy);
    await page.mouse.down();
    await page.mouse.move(hx + 10, hy - 8, { steps: 2 });
    await settle(page);
    const plotEarly = await kappaPath();
    const sweepsEarly = (await probe(page)).sweeps;
    const riderEarly = await riderView.screenshot();
    await page.mouse.move(hx + 50, hy - 40, { steps: 6 });
    await settle(page);
    await expect(formula).toHaveClass(/ib-ribbon-waiting/);
    const frameLabels = frame.locator('.ib-area-main .ib-label');
    await expect(frameLabels).toHaveCount(3);
    for (const label of await frameLabels.all()) await expect(label).toBeHidden(); // its arrows stay
    expect(await kappaPath()).toBe(plotEarly);
    expect((await probe(page)).sweeps).toBeGreaterThanOrEqual(sweepsEarly + 6);
    await expect(riderView).toHaveClass(/ib-ribbon-waiting/);
    expect(differingPixels(riderEarly, await riderView.screenshot())).toBe(0); // held: the camera moved, the picture waits
    await page.mouse.up();
    await settle(page);
    await expect(formula).not.toHaveClass(/ib-ribbon-waiting/);
    await expect(riderView).not.toHaveClass(/ib-ribbon-waiting/);
    expect(differingPixels(riderEarly, await riderView.screenshot())).toBeGreaterThan(300);
    for (const label of await frameLabels.all()) await expect(label).toBeVisible();
    const plotAfter = await kappaPath();
    expect(plotAfter).not.toBe(plotEarly);
    expect(plotAfter).not.toBe(plotBefore);
    const s1 = await widgetState<RibbonState>(page, 'ribbon');
    expect(s1.points[3]).not.toEqual(s0.points[3]);
    expect(s1.points[2]).toEqual(s0.points[2]);
    const p1 = await probe(page);
    expect(p1.sweeps).toBeGreaterThan(p0.sweeps + 2); // one re-sweep per pointer move
    expect(p1.geometries).toEqual(p0.geometries); // the same geometries: buffers rewritten, none created
    expect(p1.preset).toBeNull();
    expect(differingPixels(before, await view.screenshot())).toBeGreaterThan(300);
    expect(problems).toEqual([]);
  });

  test('on the S-curve, Frenet → parallel transport changes the picture at the inflection, the normals there and the camera', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'ribbon', { s: '0.8' });
    await frame.locator('[data-preset="s-curve"]').click();
    await frame.getByLabel(/^Frenet/).check();
    await settle(page);
    const frenet = await probe(page);
    expect(frenet.preset).toBe('s-curve');
    expect(frenet.flips).toBe(1); // N̂ flips once, at the inflection between samples 2047 and 2048
    expect(dot(normalAt(frenet, 2040), normalAt(frenet, 2056))).toBeLessThan(-0.99);
    expect(frenet.angleMinusIntegral).toBeCloseTo(Math.PI, 6); // the flip is a jump of π the torsion does not see
    expect(frenet.rider.up[1]).toBeLessThan(-0.99); // past the inflection the Frenet camera rides upside down
    const picFrenet = await aroundMiddle(page, frame);

    await frame.getByLabel(/^Parallel transport/).check();
    await settle(page);
    const pt = await probe(page);
    expect(pt.frame).toBe('transport');
    expect(pt.flips).toBe(0);
    expect(dot(normalAt(pt, 2040), normalAt(pt, 2056))).toBeGreaterThan(0.99);
    // Before the inflection both frames agree (they start equal); after it they are opposite.
    expect(dot(normalAt(pt, 1024), normalAt(frenet, 1024))).toBeGreaterThan(0.999);
    expect(dot(normalAt(pt, 3072), normalAt(frenet, 3072))).toBeLessThan(-0.999);
    expect(pt.rider.up[1]).toBeGreaterThan(0.99); // the transported camera stays upright
    expect(differingPixels(picFrenet, await aroundMiddle(page, frame))).toBeGreaterThan(200);
    // Double reflection gives the same frames as parallel transport here (a planar curve).
    await frame.getByLabel(/^Rotation-minimizing/).check();
    const rmf = await probe(page);
    expect(dot(normalAt(rmf, 3072), normalAt(pt, 3072))).toBeGreaterThan(0.9999);
    expect(problems).toEqual([]);
  });

  test('a closed loop shows the seam mismatch and the fix; the straight piece pinches Frenet; Copy link restores it all', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const frame = await openWidget(page, 'ribbon');
    const fixed = await probe(page);
    await frame.getByLabel(/^Close the seam/).uncheck();
    const open = await probe(page);
    expect(open.seamGapDeg!).toBeCloseTo(Math.abs(fixed.holonomyDeg), 2); // the mismatch is the holonomy
    await frame.getByLabel(/^Close the seam/).check();
    expect((await probe(page)).seamGapDeg!).toBeLessThan(0.01);

    await frame.locator('[data-preset="straight"]').click();
    await frame.getByLabel(/^Frenet/).check();
    await frame.getByLabel(/^Tube/).check();
    const straight = await probe(page);
    expect(straight.undefinedFrames).toBeGreaterThan(700); // u ∈ [2, 3] of 5 segments: a fifth of 4096
    expect(normalAt(straight, 2048)).toEqual([0, 0, 0]); // undefined, drawn pinched — never garbage
    await expect(frame.locator('.ib-area-caption .ib-warning')).toContainText('undefined');
    await page.locator('[data-handle="P1"]').focus();
    await page.keyboard.press('Shift+ArrowUp');
    const state = await widgetState<RibbonState>(page, 'ribbon');
    expect(state.shape).toBe('tube');
    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    await page.goto(`${link}&test=1`);
    await waitForWidget(page, 'ribbon');
    const restored = await widgetState<RibbonState>(page, 'ribbon');
    expect(restored).toEqual(state);
  });

  test('banking: a dragged roll key turns the normals about T̂, the link restores the keys; three.js computeFrenetFrames is three’s own and not Frenet', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'ribbon', { frame: 'rmf' });
    const flat = await probe(page);
    await frame.getByLabel(/^Bank/).check();
    await ready(page);
    await settle(page);
    const banked = await probe(page);
    expect(banked.bank).toBe(true);
    expect(banked.at.map((a) => a.U)).toEqual(flat.normalsAt.map((n) => n.V)); // banking adds to the frame, it does not change it
    expect(Math.max(...banked.at.map((a) => Math.abs(a.deg)))).toBeGreaterThan(20);
    expectBanked(banked);
    expect(banked.seamGapDeg!).toBeLessThan(0.01); // the roll repeats round the loop: the seam stays closed
    await expect(page).toHaveScreenshot('ribbon-banked.png');

    // Drag the second key (30 %, 60°) right and down: the roll there drops, the normals turn back.
    const s0 = await widgetState<RibbonState>(page, 'ribbon');
    await frame.locator('[data-handle="roll-key1"]').scrollIntoViewIfNeeded();
    await dragHandle(page, 'roll-key1', 20, 40);
    const s1 = await widgetState<RibbonState>(page, 'ribbon');
    expect(s1.roll[1][0]).toBeGreaterThan(s0.roll[1][0]);
    expect(s1.roll[1][1]).toBeLessThan(s0.roll[1][1] - 10);
    expect(s1.roll.filter((_, k) => k !== 1)).toEqual(s0.roll.filter((_, k) => k !== 1));
    const dragged = await probe(page);
    expectBanked(dragged);
    const turned = dragged.normalsAt.filter((n, k) => dot(n.V, banked.normalsAt[k].V) < 0.99);
    expect(turned.length).toBeGreaterThan(0);

    // Copy link restores the keys and the banked frame.
    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('roll=');
    await page.goto(`${link}&test=1`);
    await waitForWidget(page, 'ribbon');
    await ready(page);
    expect((await widgetState<RibbonState>(page, 'ribbon')).roll).toEqual(s1.roll);
    expect((await probe(page)).normalsAt).toEqual(dragged.normalsAt);
    // The keys by keyboard: ↑ raises the focused key by 5°, Delete removes it, the button adds one back.
    await page.locator('[data-handle="roll-key0"]').focus();
    await page.keyboard.press('ArrowUp');
    expect((await widgetState<RibbonState>(page, 'ribbon')).roll[0]).toEqual([s1.roll[0][0], s1.roll[0][1] + 5]);
    await page.keyboard.press('Delete');
    expect((await widgetState<RibbonState>(page, 'ribbon')).roll).toEqual(s1.roll.slice(1));
    await page.locator('[data-widget="ribbon"]').getByRole('button', { name: /^Add a roll key/ }).click();
    expect((await widgetState<RibbonState>(page, 'ribbon')).roll.length).toBe(s1.roll.length);

    // three.js's computeFrenetFrames, banking off: the widget's normals are what three computes, in this
    // page, on the same samples (three's own build, loaded beside the app) — and they are not Frenet's.
    expect(problems).toEqual([]);
    await page.route('**/__three/three.core.js', (route) => route.fulfill({ path: 'node_modules/three/build/three.core.js', contentType: 'text/javascript' }));
    await page.addScriptTag({ type: 'module', content: "import * as THREE from '/__three/three.core.js'; window.__THREE = THREE;" });
    await page.waitForFunction(() => (window as unknown as { __THREE?: unknown }).__THREE !== undefined);
    const widget = page.locator('[data-widget="ribbon"]');
    await widget.getByLabel(/^Bank/).uncheck();
    await widget.getByLabel(/^three\.js computeFrenetFrames/).check();
    await ready(page);
    await settle(page);
    const three = await probe(page);
    expect(three.frame).toBe('three');
    expect(three.threeInput!.closed).toBe(true); // the closed trefoil with its seam closed: three's `closed`
    const theirs = await page.evaluate(
      ({ input, at }) => {
        type V3 = { x: number; y: number; z: number; set(x: number, y: number, z: number): V3; normalize(): V3 };
        const T = (window as unknown as { __THREE: { Curve: new () => object; Vector3: new () => V3 } }).__THREE;
        const n = input.points.length / 3;
        // A three Curve through the widget's samples: points linear between them, unit tangents at them,
        // parameter = sample index / (n − 1) (no arc-length respacing, so frame i is at sample i).
        class Sampled extends (T.Curve as new () => { computeFrenetFrames(s: number, c: boolean): { normals: V3[] } }) {
          getPoint(t: number, target = new T.Vector3()) {
            const x = t * (n - 1), i = Math.min(Math.floor(x), n - 2), f = x - i, p = input.points;
            return target.set(p[3 * i] * (1 - f) + p[3 * i + 3] * f, p[3 * i + 1] * (1 - f) + p[3 * i + 4] * f, p[3 * i + 2] * (1 - f) + p[3 * i + 5] * f);
          }
          getTangent(t: number, target = new T.Vector3()) {
            const i = Math.round(t * (n - 1)), d = input.tangents;
            return target.set(d[3 * i], d[3 * i + 1], d[3 * i + 2]).normalize();
          }
          getUtoTmapping(u: number) {
            return u;
          }
        }
        const { normals } = new Sampled().computeFrenetFrames(n - 1, input.closed);
        return at.map((i) => [normals[i].x, normals[i].y, normals[i].z]);
      },
      { input: three.threeInput!, at: three.normalsAt.map((n) => n.i) },
    );
    three.normalsAt.forEach((n, k) => n.V.forEach((x, j) => expect(x).toBeCloseTo(theirs[k][j], 5)));
    // Not the Frenet frame: on the trefoil its normals stand away from ±N̂ (measured: 18° at the worst probe sample).
    const apart = three.normalsAt.map((n, k) => Math.abs(dot(n.V, three.at[k].N)));
    expect(Math.min(...apart)).toBeLessThan(0.99);
    // The only message since: three's own, about the second copy this test loaded beside the app's.
    expect(problems).toEqual(['warning: THREE.WARNING: Multiple instances of Three.js being imported.']);
  });
});
