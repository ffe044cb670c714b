import { expect, test, type Page } from '@playwright/test';
import { dragHandle, openWidget, settle, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

interface Key {
  frame: number;
  value: number;
  interpolation: string;
}
interface Track {
  keys: Key[];
  period?: number;
}
interface KeyframesState {
  sx: Track;
  sy: Track;
  alpha: Track;
  beta: Track;
  frame: number;
  seconds: number;
  fps: number;
  loop: boolean;
  speed: string;
  onion: boolean;
  ch: string;
  key: number;
}
interface KeyframesProbe {
  frames: number;
  keyFrames: number[];
  pose: { S: number[]; alpha: number; beta: number };
  hand: number[];
  path: number[];
  dots: number;
  graphKey: number[] | null;
  counter: string;
  summary: string;
}

const state = (page: Page) => widgetState<KeyframesState>(page, 'keyframes');
const probe = (page: Page) => widgetProbe<KeyframesProbe>(page, 'keyframes');
const goto = (page: Page, frame: number) => page.evaluate((f) => window.__inbetween.goto('keyframes', f), frame);
const undoDepth = (page: Page) => page.evaluate(() => window.__inbetween.undoDepth('keyframes'));

test.describe('keyframes widget (embed mode)', () => {
  // Generous: 1800 dots and four graph lanes on a software GL renderer, on a shared machine.
  test.describe.configure({ timeout: 180_000 });
  test('opens on the slide’s numbers without console errors, matches its screenshot, and steps frames by keyboard', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'keyframes');
    await expect(frame.locator('.ib-notice')).toBeHidden();
    const p = await probe(page);
    expect(p.frames).toBe(1800);
    expect(p.keyFrames).toEqual([0, 360, 720, 1080, 1440, 1799]);
    expect(p.dots).toBe(1800);
    expect(p.path.length).toBe(3600);
    // The drawn arm's hand (its matrix A applied to h) is on the path (A·h in closed form) at the current frame.
    const { frame: shown } = await widgetState<{ frame: number }>(page, 'keyframes');
    expect(Math.hypot(p.hand[0] - p.path[2 * shown], p.hand[1] - p.path[2 * shown + 1])).toBeLessThan(1e-3);
    await expect(frame.locator('.ib-timeline-summary')).toHaveText('1800 frames, 6 keys, 1794 generated');
    await expect(frame.locator('.ib-timeline-counter')).toHaveText('frame 437 / 1800 — inbetween');
    await expect(page).toHaveScreenshot('keyframes-embed.png');
    // ';' and ',' step one frame; the deck's next goes to the next key frame (720, the third key).
    await page.locator('.ib-widget').click({ position: { x: 5, y: 5 } });
    await page.keyboard.press(';');
    expect((await state(page)).frame).toBe(438);
    await page.keyboard.press(',');
    await page.keyboard.press(',');
    expect((await state(page)).frame).toBe(436);
    await page.evaluate(() => window.__inbetween.action('keyframes', 'next'));
    await expect(frame.locator('.ib-timeline-counter')).toHaveText('frame 720 / 1800 — key 3');
    // Slide-deck keys are left alone.
    for (const key of ['Space', 'PageDown', 'ArrowRight', 'f', 'b', '.']) await page.keyboard.press(key);
    expect((await state(page)).frame).toBe(720);
    expect(problems).toEqual([]);
  });

  test('dragging a key changes the pose at its frame; keys move by arrows and go with Delete; Catmull-Rom out of key 1 changes the dots', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'keyframes');
    await goto(page, 360);
    const before = await probe(page);
    expect(before.pose.alpha).toBeCloseTo(110, 9);

    // Drag the α key at frame 360 up: its value grows, the frame stays, and the arm at frame 360 follows.
    // The whole drag is one undo step.
    const depthBefore = (await undoDepth(page))!;
    await dragHandle(page, 'alpha-key1', 0, -30, 6);
    expect(await undoDepth(page)).toBe(depthBefore + 1);
    const s1 = await state(page);
    const moved = s1.alpha.keys[1];
    expect(moved.frame).toBe(360);
    expect(moved.value).toBeGreaterThan(125);
    const after = await probe(page);
    expect(after.pose.alpha).toBeCloseTo(moved.value, 9);
    expect(Math.hypot(after.hand[0] - before.hand[0], after.hand[1] - before.hand[1])).toBeGreaterThan(0.3);
    expect(s1.ch).toBe('alpha');
    expect(s1.key).toBe(1);

    // The keyboard: ↑ +1°, Shift+→ ten frames later; a key frame of its own makes 7 keys; Delete removes it.
    const key2 = page.locator('[data-handle="alpha-key2"]');
    await key2.focus();
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('Shift+ArrowRight');
    const s2 = await state(page);
    expect(s2.alpha.keys[2]).toMatchObject({ frame: 730, value: 6 });
    await expect(frame.locator('.ib-timeline-summary')).toHaveText('1800 frames, 7 keys, 1793 generated');
    await page.keyboard.press('Delete');
    const s3 = await state(page);
    expect(s3.alpha.keys.map((k) => k.frame)).toEqual([0, 360, 1080, 1440, 1799]);
    await expect(frame.locator('.ib-timeline-summary')).toHaveText('1800 frames, 6 keys, 1794 generated');

    // Key 1 (frame 0) from linear to Catmull-Rom, for the whole pose: the dots up to frame 360 move, no later one.
    const pathBefore = (await probe(page)).path;
    await page.locator('[data-handle="sx-key0"]').focus();
    await expect(frame.locator('.ib-kf-mode select')).toHaveValue('linear');
    await frame.locator('.ib-kf-mode select').selectOption('catmull-rom', { force: true });
    const s4 = await state(page);
    for (const c of ['sx', 'sy', 'alpha', 'beta'] as const) expect(s4[c].keys[0].interpolation).toBe('catmull-rom');
    const pathAfter = (await probe(page)).path;
    const movedDots = (from: number, to: number) => {
      let n = 0;
      for (let f = from; f < to; f++) if (Math.hypot(pathAfter[2 * f] - pathBefore[2 * f], pathAfter[2 * f + 1] - pathBefore[2 * f + 1]) > 1e-3) n++;
      return n;
    };
    expect(movedDots(1, 360)).toBeGreaterThan(300);
    expect(movedDots(360, 1800)).toBe(0);
    expect(problems).toEqual([]);
  });

  test('plays and pauses, scrubs, and the copied link restores keys, modes and frame; a malformed track falls back with a notice', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const frame = await openWidget(page, 'keyframes');
    await frame.getByRole('radio', { name: '4×' }).check();
    // Playback is not an edit: the undo history does not grow while the frames advance.
    const depthBefore = await undoDepth(page);
    await frame.getByRole('button', { name: /play the animation/i }).click();
    await expect.poll(async () => (await state(page)).frame, { timeout: 60_000 }).toBeGreaterThan(437);
    await frame.getByRole('button', { name: /pause the animation/i }).click();
    const paused = (await state(page)).frame;
    expect(await undoDepth(page)).toBe(depthBefore);
    // Test mode: 1/60 s per animation frame at 30 fps × 4 is two frames per tick.
    expect((paused - 437) % 2).toBe(0);
    await page.waitForTimeout(250);
    expect((await state(page)).frame).toBe(paused);
    await frame.locator('.ib-timeline-scrub').fill('1000');
    await expect(frame.locator('.ib-timeline-counter')).toHaveText('frame 1000 / 1800 — inbetween');

    // A change of every kind, then the link.
    await page.locator('[data-handle="beta-key3"]').focus();
    await frame.locator('.ib-kf-mode select').selectOption('tcb', { force: true });
    await frame.locator('.ib-kf-tcb input').first().fill('0.5');
    await frame.locator('.ib-kf-tcb input').first().press('Enter');
    await dragHandle(page, 'beta-key2', 0, 20, 4);
    await frame.getByRole('checkbox', { name: /onion skin/i }).check();
    const s = await state(page);
    expect(s.beta.keys[3]).toMatchObject({ interpolation: 'tcb', tension: 0.5 });
    const p = await probe(page);
    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('embed=keyframes');
    await page.goto(link.includes('test=1') ? link : `${link}&test=1`);
    await waitForWidget(page, 'keyframes');
    expect(await state(page)).toEqual(s);
    expect((await probe(page)).path).toEqual(p.path);

    // Malformed tracks and frame: a notice each, the default animation, no exception.
    const problems = watchConsole(page);
    const bad = await openWidget(page, 'keyframes', { alpha: '0,10,l;30,20,l;30,5,c', sx: 'hammer', frame: '1e9' });
    const notice = bad.locator('.ib-notice');
    await expect(notice).toBeVisible();
    await expect(notice).toContainText('two keys on frame 30');
    await expect(notice).toContainText('sx=hammer');
    await expect(notice).toContainText('the default animation');
    const fallback = await probe(page);
    expect(fallback.keyFrames).toEqual([0, 360, 720, 1080, 1440, 1799]);
    expect((await state(page)).frame).toBe(437);
    expect(problems).toEqual([]);
  });

  test('unmounting frees every geometry it created, and a remount uses as many', async ({ page }) => {
    await openWidget(page, 'keyframes');
    const mounted = await page.evaluate(() => window.__inbetween.memory());
    expect(mounted.geometries).toBeGreaterThan(10);
    await page.evaluate(() => window.__inbetween.host('keyframes')!.unmount());
    await settle(page);
    expect(await page.evaluate(() => window.__inbetween.memory())).toEqual({ geometries: 0, textures: 0 });
    expect(await page.locator('[data-handle]').count()).toBe(0);
    await page.evaluate(() => window.__inbetween.host('keyframes')!.mountFromUrl());
    await settle(page);
    expect(await page.evaluate(() => window.__inbetween.memory())).toEqual(mounted);
  });
});
