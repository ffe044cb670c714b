import { expect, test, type Page } from '@playwright/test';
import { differingPixels, dragHandle, openWidget, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

interface LinearState {
  keys: number[][];
  fps: number;
  time: number;
  smooth: boolean;
}

interface LinearProbe {
  keys: number[][];
  frameCount: number;
  framesDrawn: number;
  frames: number[][];
  smoothFrames: number[][];
  smoothShown: boolean;
  segmentSpeeds: number[];
  jumps: { key: number; linear: number[][]; smooth: number[][] }[];
  object: number[];
  velocity: number[];
  segment: [number, number];
  paramMax: number;
}

const state = (page: Page) => widgetState<LinearState>(page, 'linear');
const probe = (page: Page) => widgetProbe<LinearProbe>(page, 'linear');

/** (1 − t)p0 + t p1, written out here (the reference the widget's frames must match). */
const mix = (a: number[], b: number[], t: number) => [(1 - t) * a[0] + t * b[0], (1 - t) * a[1] + t * b[1]];

/** The frames of linear interpolation between keys one second apart, fps per second. */
function expectedFrames(keys: number[][], fps: number): number[][] {
  const out: number[][] = [];
  for (let k = 0; k <= (keys.length - 1) * fps; k++) {
    const i = Math.min(Math.floor(k / fps), keys.length - 2);
    out.push(mix(keys[i], keys[i + 1], k / fps - i));
  }
  return out;
}

function expectClose(actual: number[][], expected: number[][], digits = 9): void {
  expect(actual.length).toBe(expected.length);
  actual.forEach((p, k) => {
    expect(p[0], `point ${k}`).toBeCloseTo(expected[k][0], digits);
    expect(p[1], `point ${k}`).toBeCloseTo(expected[k][1], digits);
  });
}

test.describe('linear widget (embed mode)', () => {
  test.describe.configure({ timeout: 240_000 });

  test('opens clean: six keys, 31 frames of (1 − t)p0 + t·p1, and a speed that jumps at every key', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'linear');
    await expect(frame.locator('.ib-notice')).toBeHidden();
    await expect(page).toHaveScreenshot('linear-embed.png');
    const s = await state(page);
    const p = await probe(page);
    expect(s.keys).toHaveLength(6);
    expect(p.frameCount).toBe(5 * 6 + 1);
    expect(p.framesDrawn).toBe(p.frameCount);
    expectClose(p.frames, expectedFrames(s.keys, s.fps));
    await expect(frame.locator('.ib-linear-status')).toHaveText('6 keys, 5 s at 6 frames/s = 31 frames: 25 of them inbetweens.');
    // Speed per key interval is |p(i+1) − p(i)| (keys 1 s apart); it differs on both sides of every inner key.
    p.segmentSpeeds.forEach((v, i) => expect(v).toBeCloseTo(Math.hypot(s.keys[i + 1][0] - s.keys[i][0], s.keys[i + 1][1] - s.keys[i][1]), 9));
    for (const j of p.jumps) {
      const [left, right] = j.linear;
      expect(Math.hypot(left[0] - right[0], left[1] - right[1]), `velocity jump at key ${j.key}`).toBeGreaterThan(0.5);
      const [sl, sr] = j.smooth;
      expect(Math.hypot(sl[0] - sr[0], sl[1] - sr[1]), `Catmull-Rom at key ${j.key}`).toBeLessThan(1e-6);
      // Catmull-Rom's velocity at a key is half the vector from the previous key to the next (the lecture's rule).
      expect(sr[0]).toBeCloseTo((s.keys[j.key + 1][0] - s.keys[j.key - 1][0]) / 2, 6);
    }
    // The object at time 1.6 s: 60 % of the way from p1 to p2, moving at p2 − p1 per second.
    expect(p.segment[0]).toBe(1);
    expect(p.segment[1]).toBeCloseTo(0.6, 9);
    expect(p.object[0]).toBeCloseTo(mix(s.keys[1], s.keys[2], 0.6)[0], 9);
    expect(p.velocity).toEqual([s.keys[2][0] - s.keys[1][0], s.keys[2][1] - s.keys[1][1]]);
    await expect(frame.locator('[data-cell="speed"]')).toHaveText(p.segmentSpeeds[1].toFixed(2));
    await expect(frame.locator('[data-series="linear, speed"]')).toHaveText(p.segmentSpeeds[1].toFixed(2));
    expect(problems).toEqual([]);
  });

  test('dragging a key, the frame rate, the Catmull-Rom toggle, a new key and the frame step all change the picture', async ({ page }) => {
    const frame = await openWidget(page, 'linear');
    const view = frame.locator('.ib-view-host').first();
    const shot = await view.screenshot();
    await dragHandle(page, 'p2', 50, 60);
    let s = await state(page);
    expect(s.keys[2][0]).toBeGreaterThan(-1.2 + 0.3);
    expect(s.keys[2][1]).toBeLessThan(2.6 - 0.3);
    let p = await probe(page);
    expectClose(p.frames, expectedFrames(s.keys, s.fps));
    expect(differingPixels(shot, await view.screenshot())).toBeGreaterThan(300);

    // Frame rate by keyboard on its slider: 6 → 8 frames per second.
    const fps = frame.getByRole('slider', { name: /frames per second/ });
    await fps.focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    expect((await state(page)).fps).toBe(8);
    p = await probe(page);
    expect(p.frameCount).toBe(5 * 8 + 1);
    expectClose(p.frames, expectedFrames(s.keys, 8));

    // Catmull-Rom overlay: its frames pass through every key (every 8th frame), its legend entry appears.
    const legend = frame.locator('.ib-plot-legend-item').nth(1);
    await expect(legend).toBeHidden();
    await frame.getByLabel('Catmull-Rom through the same keys').check();
    p = await probe(page);
    expect(p.smoothShown).toBe(true);
    await expect(legend).toBeVisible();
    s.keys.forEach((key, i) => {
      expect(p.smoothFrames[8 * i][0]).toBeCloseTo(key[0], 9);
      expect(p.smoothFrames[8 * i][1]).toBeCloseTo(key[1], 9);
    });

    // A seventh key: the time control now runs to 6 s.
    await frame.getByRole('button', { name: /add point/i }).click();
    s = await state(page);
    expect(s.keys).toHaveLength(7);
    p = await probe(page);
    expect(p.paramMax).toBe(6);
    expect(p.frameCount).toBe(6 * 8 + 1);
    await expect(frame.locator('.ib-linear-status')).toContainText('7 keys, 6 s at 8 frames/s = 49 frames: 42 of them');

    // ',' and ';' go to the next and previous frame (frame k at k/8 s): the object sits on a frame dot.
    await page.locator('.ib-widget').click({ position: { x: 5, y: 5 } });
    const k0 = Math.round(s.time * 8);
    await page.keyboard.press(';');
    await page.keyboard.press(';');
    expect((await state(page)).time).toBe((k0 + 2) / 8);
    await page.keyboard.press(',');
    expect((await state(page)).time).toBe((k0 + 1) / 8);
    p = await probe(page);
    expect(p.object[0]).toBeCloseTo(p.frames[k0 + 1][0], 9);
    expect(p.object[1]).toBeCloseTo(p.frames[k0 + 1][1], 9);
  });

  test('the copied link restores keys, frame rate, time and the overlay', async ({ page, context }) => {
    const problems = watchConsole(page);
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const frame = await openWidget(page, 'linear', { fps: '4', smooth: '1' });
    await page.locator('[data-handle="p4"]').focus();
    await page.keyboard.press('Shift+ArrowUp');
    await frame.locator('input[type="range"]').first().fill('3.25');
    const saved = await state(page);
    const savedProbe = await probe(page);
    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('embed=linear');
    await page.goto(`${link}&test=1`);
    await waitForWidget(page, 'linear');
    const restored = await state(page);
    expect(restored.fps).toBe(4);
    expect(restored.smooth).toBe(true);
    expect(restored.time).toBeCloseTo(3.25, 9);
    restored.keys.forEach((k, i) => {
      expect(k[0]).toBeCloseTo(saved.keys[i][0], 3);
      expect(k[1]).toBeCloseTo(saved.keys[i][1], 3);
    });
    expect(restored.keys[4][1]).toBeCloseTo(1.3 + 1, 9);
    expectClose((await probe(page)).frames, savedProbe.frames, 3);
    expect(problems).toEqual([]);
  });
});
