import { expect, test, type Page } from '@playwright/test';
import { dragHandle, openWidget, settle, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

interface MotionState {
  points: number[][];
  curve: string;
  timing: string;
  ease: string;
  time: number;
  loop: boolean;
}
interface MotionProbe {
  segments: number;
  length: number;
  /** The drawn path at 256 samples per segment, evenly spaced in u, flattened x, y. */
  path: number[];
  dotParameters: number[];
  dots: number[][];
  object: { position: number[]; heading: number; u: number };
  frame: number;
  dotCount: number;
}

const probe = (page: Page) => widgetProbe<MotionProbe>(page, 'motion');

/**
 * The distance along the drawn path between consecutive dots, from the probe's dense samples of the path (a
 * polyline, cut at the dots' parameters by linear interpolation): independent of the widget's arc length.
 */
function gapsAlongPath(p: MotionProbe): number[] {
  const n = p.path.length / 2 - 1; // polyline pieces
  const at = (k: number) => [p.path[2 * k], p.path[2 * k + 1]];
  const point = (u: number) => {
    const x = (u / p.segments) * n;
    const k = Math.min(Math.floor(x), n - 1);
    const f = x - k;
    const a = at(k), b = at(k + 1);
    return [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])];
  };
  const distance = (u0: number, u1: number) => {
    let sum = 0;
    let prev = point(u0);
    const k0 = Math.ceil((u0 / p.segments) * n), k1 = Math.floor((u1 / p.segments) * n);
    for (let k = k0; k <= k1; k++) {
      const q = at(k);
      sum += Math.hypot(q[0] - prev[0], q[1] - prev[1]);
      prev = q;
    }
    const end = point(u1);
    return sum + Math.hypot(end[0] - prev[0], end[1] - prev[1]);
  };
  return p.dotParameters.slice(1).map((u, i) => distance(p.dotParameters[i], u));
}

test.describe('motion widget (embed mode)', () => {
  // The shared machine can be very busy: a page load with fonts and KaTeX can take most of a minute.
  test.describe.configure({ timeout: 180_000 });
  test('t as time spaces the dots unevenly; arc length makes equal-time dots equidistant within 1 %; easing bunches them at the ends', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'motion');
    await expect(frame.locator('.ib-notice')).toBeHidden();
    await expect(page).toHaveScreenshot('motion-embed.png');

    const raw = await probe(page);
    expect(raw.dotCount).toBe(31);
    const rawGaps = gapsAlongPath(raw);
    expect(rawGaps.reduce((a, b) => a + b, 0)).toBeCloseTo(raw.length, 2);
    expect(Math.max(...rawGaps) / Math.min(...rawGaps)).toBeGreaterThan(3); // fast on the long legs, slow at P1…P3
    // t as time: the dots sit at equal steps of the curve parameter, n/30 apart.
    raw.dotParameters.forEach((u, k) => expect(u).toBeCloseTo((k * raw.segments) / 30, 9));
    await expect(frame.locator('.ib-motion-frame')).toHaveText('frame 51 / 120');

    await frame.getByRole('radio', { name: 'arc length' }).check();
    const arc = await probe(page);
    expect((await widgetState<MotionState>(page, 'motion')).timing).toBe('arc');
    const gaps = gapsAlongPath(arc);
    const mean = gaps.reduce((a, b) => a + b, 0) / gaps.length;
    for (const g of gaps) expect(Math.abs(g - mean) / mean).toBeLessThan(0.01);
    // Switching the timing moved the dots (the path is the same).
    expect(arc.path).toEqual(raw.path);
    const moved = arc.dots.map((d, k) => Math.hypot(d[0] - raw.dots[k][0], d[1] - raw.dots[k][1]));
    expect(Math.max(...moved)).toBeGreaterThan(0.5);
    // The object moved along with the time it shows: same frame, another place.
    expect(Math.hypot(arc.object.position[0] - raw.object.position[0], arc.object.position[1] - raw.object.position[1])).toBeGreaterThan(0.3);

    await frame.getByRole('radio', { name: 'ease in–out' }).check();
    const eased = gapsAlongPath(await probe(page));
    // smoothstep: the first and last steps of 4 frames cover (3τ² − 2τ³)·L with τ = 1/30 — tiny; the middle ones 1.5× the mean.
    const L = arc.length;
    expect(eased[0]).toBeCloseTo(L * (3 / 900 - 2 / 27000), 3);
    expect(eased[29]).toBeCloseTo(eased[0], 3);
    expect(eased[15] / mean).toBeGreaterThan(1.45);
    expect(problems).toEqual([]);
  });

  test('dragging a control point reshapes the path and its timing; the copied link restores everything', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const frame = await openWidget(page, 'motion', { timing: 'arc' });
    const before = await probe(page);
    const view = frame.locator('.ib-view-host').first();
    const shot = await view.screenshot();
    await dragHandle(page, 'P4', 50, -90);
    const s1 = await widgetState<MotionState>(page, 'motion');
    expect(s1.points[4][0]).toBeGreaterThan(1.2 + 0.3);
    expect(s1.points[4][1]).toBeGreaterThan(-1.9 + 0.5);
    const after = await probe(page);
    expect(after.length).not.toBeCloseTo(before.length, 2);
    const gaps = gapsAlongPath(after);
    const mean = gaps.reduce((a, b) => a + b, 0) / gaps.length;
    for (const g of gaps) expect(Math.abs(g - mean) / mean).toBeLessThan(0.01);
    expect(await view.screenshot()).not.toEqual(shot);

    // Keyboard: the arrows move the focused point, Alt finely.
    await page.locator('[data-handle="P0"]').focus();
    await page.keyboard.press('Alt+ArrowUp');
    expect((await widgetState<MotionState>(page, 'motion')).points[0][1]).toBeCloseTo(-2.4 + 0.01, 9);

    await frame.getByRole('radio', { name: 'ease in–out' }).check();
    await frame.getByRole('radio', { name: 'sine' }).check();
    await frame.getByRole('radio', { name: 'Bezier' }).check();
    await frame.locator('input[type="range"]').first().fill(String(91 / 30));
    const state = await widgetState<MotionState>(page, 'motion');
    expect(state).toMatchObject({ timing: 'ease', ease: 'sine', curve: 'bezier' });
    await expect(frame.locator('.ib-motion-frame')).toHaveText('frame 91 / 120');
    // Six points as a Bezier path: a cubic and a quadratic (degree-elevated), said in the caption.
    expect((await probe(page)).segments).toBe(2);
    await expect(frame.locator('.ib-area-caption .ib-warning')).toContainText('quadratic');

    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('embed=motion');
    await page.goto(`${link}&test=1`);
    await waitForWidget(page, 'motion');
    const restored = await widgetState<MotionState>(page, 'motion');
    expect(restored).toMatchObject({ timing: 'ease', ease: 'sine', curve: 'bezier', loop: true });
    expect(restored.time).toBeCloseTo(state.time, 3);
    restored.points.forEach((p, i) => p.forEach((x, j) => expect(x).toBeCloseTo(state.points[i][j], 3)));
  });

  test('play runs the frames at 30 per second and loops; pause stops; K and the frame keys', async ({ page }) => {
    const frame = await openWidget(page, 'motion', { time: '3.95' });
    await frame.getByRole('button', { name: /play the animation/i }).click();
    // From 3.95 s it passes the end (4 s) and starts again at 0.
    // (Frames come slowly on a loaded machine: generous timeouts, nothing timed.)
    await expect.poll(async () => (await widgetState<MotionState>(page, 'motion')).time, { timeout: 60_000 }).toBeLessThan(1);
    await expect.poll(async () => (await widgetState<MotionState>(page, 'motion')).time, { timeout: 60_000 }).toBeGreaterThan(0.05);
    await frame.getByRole('button', { name: /pause the animation/i }).click();
    const t1 = (await widgetState<MotionState>(page, 'motion')).time;
    await page.waitForTimeout(300);
    await settle(page);
    expect((await widgetState<MotionState>(page, 'motion')).time).toBe(t1);
    const p = await probe(page);
    expect(p.frame).toBe(Math.round(t1 * 30));
    await expect(frame.locator('.ib-motion-frame')).toHaveText(`frame ${p.frame} / 120`);
    // The object faces along the path: its heading is the direction of Q'(t).
    expect(Number.isFinite(p.object.heading)).toBe(true);

    // ';' steps one frame, ',' back one; K toggles play.
    await page.locator('.ib-widget').click({ position: { x: 5, y: 5 } });
    await page.keyboard.press(';');
    // One frame on, onto the frame grid: t1 + 1/30 rounded to a frame. Test mode advances 1/60 s per animation
    // frame, so t1 may lie halfway between two frames (either neighbour of the tie is right), and the value is
    // kept to 3 decimals (up to 0.015 of a frame off the grid).
    const stepped = (await widgetState<MotionState>(page, 'motion')).time * 30;
    expect(Math.abs(stepped - Math.round(stepped))).toBeLessThan(0.02);
    expect(Math.abs(stepped - (t1 * 30 + 1))).toBeLessThanOrEqual(0.52);
    await page.keyboard.press('k');
    await expect(frame.getByRole('button', { name: /pause the animation/i })).toBeVisible();
    await page.keyboard.press('k');
    await expect(frame.getByRole('button', { name: /play the animation/i })).toBeVisible();
  });
});
