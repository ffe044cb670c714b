import { expect, test, type Page } from '@playwright/test';
import { dragHandle, openWidget, pressHeld, recordLive, said, settle, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

interface Key {
  frame: number;
  value: number;
  interpolation: string;
  handleType?: string;
  handleIn?: { frames: number; value: number };
  handleOut?: { frames: number; value: number };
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
  graphHandles: (number[] | null)[];
  valueRanges: number[][];
  timeRange: number[];
  selection: { channel: number; key: number }[];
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
    await dragHandle(page, 'alpha-key1', 0, -12, 6);
    expect(await undoDepth(page)).toBe(depthBefore + 1);
    const s1 = await state(page);
    const moved = s1.alpha.keys[1];
    expect(moved.frame).toBe(360);
    expect(moved.value).toBeGreaterThan(120);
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
    // The tension slider by keyboard: ten steps of 0.05.
    const tension = frame.getByRole('slider', { name: 'Tension' });
    await tension.focus();
    for (let k = 0; k < 10; k++) await page.keyboard.press('ArrowRight');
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

  test('the graph editor as animators know it: a box selection dragged, handle types by keyboard, snapping, copy and paste, frame all, all of it in the link', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'keyframes');
    const center = async (name: string) => {
      const b = (await page.locator(`[data-handle="${name}"]`).boundingBox())!;
      return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
    };
    const lane = async (i: number) => (await frame.locator('.ib-graph-svg').nth(i).boundingBox())!;
    // Tab goes through a lane in reading order, left to right: a key's in-handle, the key, its out-handle.
    expect(await frame.locator('.ib-graph-svg').first().locator('[data-handle][tabindex="0"]').evaluateAll((els) => els.map((e) => e.getAttribute('data-handle')))).toEqual(
      ['sx-key0', 'sx-key1', 'sx-key2', 'sx-out2', 'sx-in3', 'sx-key3', 'sx-out3', 'sx-in4', 'sx-key4', 'sx-key5'],
    );

    // A box from above the S_x lane (between frames 0 and 360) down into the S_y lane past frame 720:
    // the keys at 360 and 720 of both lanes, none of alpha's or beta's.
    const sx = await lane(0);
    const sy = await lane(1);
    const k1 = await center('sx-key1');
    const k2 = await center('sx-key2');
    await page.mouse.move(k1.x - 40, sx.y + 3);
    await page.mouse.down();
    await page.mouse.move(k2.x + 20, sy.y + sy.height - 3, { steps: 6 });
    await page.mouse.up();
    expect((await probe(page)).selection).toEqual([
      { channel: 0, key: 1 },
      { channel: 0, key: 2 },
      { channel: 1, key: 1 },
      { channel: 1, key: 2 },
    ]);
    await expect(frame.locator('.ib-graph-selected')).toHaveCount(4);

    // Dragging one of them moves all four by the same whole frames, as one undo step.
    const s0 = await state(page);
    const depth = (await undoDepth(page))!;
    await dragHandle(page, 'sx-key1', 25, 0, 5);
    const s1 = await state(page);
    const d = s1.sx.keys[1].frame - 360;
    expect(d).toBeGreaterThan(20);
    expect([s1.sx.keys[2].frame, s1.sy.keys[1].frame, s1.sy.keys[2].frame]).toEqual([720 + d, 360 + d, 720 + d]);
    expect(s1.sx.keys.map((k) => k.value)).toEqual(s0.sx.keys.map((k) => k.value));
    expect(s1.alpha).toEqual(s0.alpha);
    expect(await undoDepth(page)).toBe(depth + 1);
    await page.evaluate(() => window.__inbetween.action('keyframes', 'undo'));
    expect((await state(page)).sx).toEqual(s0.sx);
    await page.evaluate(() => window.__inbetween.action('keyframes', 'redo'));

    // The handle type by keyboard on the focused α key at 720 (Bezier, Auto): V → Auto Clamped, V → Free, Shift+V back.
    await page.locator('[data-handle="alpha-key2"]').focus();
    await page.keyboard.press('Escape'); // the selection is cleared: V acts on this key alone
    await page.keyboard.press('v');
    expect((await state(page)).alpha.keys[2].handleType).toBe('auto-clamped');
    await expect(frame.locator('.ib-kf-handles select')).toHaveValue('auto-clamped');
    await page.keyboard.press('v');
    await page.keyboard.press('v');
    const free = (await state(page)).alpha.keys[2];
    expect(free.handleType).toBe('aligned');
    await page.keyboard.press('Shift+V');
    expect((await state(page)).alpha.keys[2].handleType).toBe('free');

    // Snapping: a handle lands on whole frames; with Alt it moves freely; with Ctrl its angle is a multiple of 15°.
    await dragHandle(page, 'alpha-out2', 13, -9, 4);
    const snapped = (await state(page)).alpha.keys[2].handleOut!;
    expect(Number.isInteger(snapped.frames)).toBe(true);
    await page.keyboard.down('Alt');
    await dragHandle(page, 'alpha-out2', 7, 5, 4);
    await page.keyboard.up('Alt');
    const freeMove = (await state(page)).alpha.keys[2].handleOut!;
    expect(Number.isInteger(freeMove.frames)).toBe(false);
    await page.keyboard.down('Control');
    await dragHandle(page, 'alpha-out2', 9, -14, 4);
    await page.keyboard.up('Control');
    const p = await probe(page);
    const [kx, ky] = p.graphKey!;
    const [hx, hy] = p.graphHandles[1]!;
    const angle = (Math.atan2(ky - hy, hx - kx) * 180) / Math.PI;
    expect(Math.abs(angle / 15 - Math.round(angle / 15))).toBeLessThan(0.05);
    // A key's value on the channel's step with Ctrl (α: 1°), off the step without.
    await page.keyboard.down('Control');
    await dragHandle(page, 'beta-key1', 0, -7, 4);
    await page.keyboard.up('Control');
    expect(Number.isInteger((await state(page)).beta.keys[1].value)).toBe(true);
    await dragHandle(page, 'beta-key1', 0, 5, 4);
    expect(Number.isInteger((await state(page)).beta.keys[1].value)).toBe(false);

    // Copy a key and paste it at the current frame.
    await goto(page, 1600);
    await page.locator('[data-handle="sy-key3"]').click();
    await page.keyboard.press('Control+c');
    await page.keyboard.press('Control+v');
    const pasted = (await state(page)).sy.keys.find((k) => k.frame === 1600)!;
    expect(pasted.value).toBe((await state(page)).sy.keys[3].value);

    // Zoom time with Ctrl + wheel, a lane's values with Ctrl + Shift + wheel; Home frames all again.
    const a = await lane(2);
    await page.mouse.move(a.x + a.width / 2, a.y + a.height / 2);
    await page.keyboard.down('Control');
    await page.mouse.wheel(0, -400);
    await page.keyboard.down('Shift');
    await page.mouse.wheel(0, -300);
    await page.keyboard.up('Shift');
    await page.keyboard.up('Control');
    await settle(page);
    const zoomed = await probe(page);
    expect(zoomed.timeRange[1] - zoomed.timeRange[0]).toBeLessThan(1000);
    const before = await state(page);
    expect(zoomed.valueRanges[2][1] - zoomed.valueRanges[2][0]).toBeLessThan(150);
    await page.locator('[data-handle="alpha-key1"]').focus();
    await page.keyboard.press('Home');
    const all = await probe(page);
    expect(all.timeRange).toEqual([0, 1799]);
    expect(all.valueRanges[2][1] - all.valueRanges[2][0]).toBeGreaterThan(150);
    // By keyboard: + zooms time about the focused key (frame 360), ] pans a quarter on, Shift+Home frames the key.
    await page.keyboard.press('+');
    const z = (await probe(page)).timeRange;
    expect(z[1] - z[0]).toBeCloseTo(1799 / 1.5, 6);
    expect(z[0]).toBeCloseTo(360 - (360 / 1799) * (1799 / 1.5), 6);
    await page.keyboard.press(']');
    const zp = (await probe(page)).timeRange;
    expect(zp[0]).toBeCloseTo(z[0] + (z[1] - z[0]) / 4, 6);
    // The pasted key is the selection: Shift+Home frames it; with none (Escape), the focused key.
    await page.keyboard.press('Shift+Home');
    expect((await probe(page)).timeRange).toEqual([1590, 1610]);
    await page.keyboard.press('Escape');
    await page.keyboard.press('Shift+Home');
    expect((await probe(page)).timeRange).toEqual([350, 370]);
    await page.keyboard.press('Home');
    expect((await probe(page)).timeRange).toEqual([0, 1799]);
    const after = await state(page);
    for (const c of ['sx', 'sy', 'alpha', 'beta'] as const) expect(after[c]).toEqual(before[c]); // the view is not the animation

    // The link keeps it all: handle types, handles, moved and pasted keys.
    const s = await state(page);
    await frame.getByRole('button', { name: /^copy link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    await page.goto(link.includes('test=1') ? link : `${link}&test=1`);
    await waitForWidget(page, 'keyframes');
    expect(await state(page)).toEqual(s);
    expect(problems).toEqual([]);
  });

  test('the key editor shows the TCB sliders and tangents of a Kochanek–Bartels key and eases a segment; a refused track is explained in Polish', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'keyframes');
    // A finger 19 px right and below β's first key (outside the mouse's 14 px reach, inside the 44 × 44 px square
    // of a coarse pointer) grabs it; a mouse pressed there grabs nothing.
    const key0 = (await page.locator('[data-handle="beta-key0"]').boundingBox())!;
    const [x, y] = [key0.x + key0.width / 2 + 19, key0.y + key0.height / 2 + 19];
    const b0 = (await state(page)).beta.keys[0].value;
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x, y - 20, { steps: 3 });
    await page.mouse.up();
    expect((await state(page)).beta.keys[0].value).toBe(b0);
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y }] });
    for (let i = 1; i <= 4; i++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y: y - i * 6 }] });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await cdp.detach();
    await settle(page);
    expect((await state(page)).beta.keys[0].value).toBeGreaterThan(b0 + 5);
    await page.evaluate(() => window.__inbetween.action('keyframes', 'undo'));
    // β's key at 1440 is Kochanek–Bartels (T = 0.5): its sliders and the tangents with their numbers.
    await page.locator('[data-handle="beta-key4"]').focus();
    await expect(frame.locator('.ib-kf-tcb')).toBeVisible();
    await expect(frame.getByRole('slider', { name: 'Tension' })).toHaveValue('0.5');
    // Leaving: (1 − T)(1 + B)(1 + C)/2 = 0.25 of (35 − (−50)) = 85, plus 0.25 of (0 − 35): 12.5.
    await expect(frame.locator('.ib-kf-tcb-formula p').first()).toHaveText('leaving, d⁺: 0.250 · (85.0) + 0.250 · (−35.0) = 12.5, slope 0.0348 per frame');
    // Ease in-out on the α segment out of frame 0 (Shift+click is the selection), as Bezier handles.
    await page.locator('[data-handle="alpha-key0"]').click();
    await frame.getByRole('button', { name: /Ease in-out/ }).click();
    const st = await state(page);
    expect(st.alpha.keys[0]).toMatchObject({ interpolation: 'bezier', handleType: 'free', handleOut: { frames: 151.2, value: 0 } });
    expect(st.alpha.keys[1]).toMatchObject({ handleType: 'free', handleIn: { frames: -151.2, value: 0 } });
    await page.evaluate(() => window.__inbetween.goto('keyframes', 180));
    expect((await probe(page)).pose.alpha).toBeCloseTo(75, 6); // the middle of an ease in-out is half way: (40 + 110)/2
    // The picture: the eased segment, the selected key's ring, the TCB sliders and formula of β's key.
    await page.locator('[data-handle="beta-key4"]').focus();
    await settle(page);
    await expect(page).toHaveScreenshot('keyframes-graph-editor.png');
    expect(problems).toEqual([]);

    const pl = await openWidget(page, 'keyframes', { lang: 'pl', alpha: '0,10,l;30,20,l;30,5,c', beta: '0,10,b,Hq' });
    const notice = pl.locator('.ib-notice');
    await expect(notice).toContainText('dwa klucze w klatce 30');
    await expect(notice).toContainText('nie jest typem uchwytów');
    await expect(notice).toContainText('domyślna animacja');
  });

  test('a key’s move is said once where it ends (a held arrow key, a selection, a drag), in English and Polish', async ({ page }) => {
    test.setTimeout(90_000);
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'keyframes', { lang: 'en' });
    const live = frame.locator('.ib-live');
    await recordLive(page);
    // Five presses of a held → on the α key at frame 360 (110°): five frames later, said once, at the end.
    await page.locator('[data-handle="alpha-key1"]').focus();
    await pressHeld(page, 'ArrowRight', 5);
    expect((await state(page)).alpha.keys[1]).toMatchObject({ frame: 365, value: 110 });
    await expect(live).toHaveText('alpha key at frame 365, 110.0°');
    await pressHeld(page, 'ArrowUp', 2);
    await expect(live).toHaveText('alpha key at frame 365, 112.0°');
    // Two selected keys moved by an arrow on one of them: how many, and where the focused one is.
    await page.locator('[data-handle="alpha-key2"]').focus();
    await page.keyboard.press('Enter');
    await page.locator('[data-handle="alpha-key3"]').focus();
    await page.keyboard.press('Shift+Enter');
    await pressHeld(page, 'ArrowRight', 1);
    expect((await state(page)).alpha.keys.map((k) => k.frame)).toEqual([0, 365, 721, 1081, 1440, 1799]);
    await expect(live).toHaveText('The 2 selected keys moved; alpha key at frame 1081, 115.0°');
    expect(await said(page)).toEqual(['alpha key at frame 365, 110.0°', 'alpha key at frame 365, 112.0°', 'The 2 selected keys moved; alpha key at frame 1081, 115.0°']);
    expect(problems).toEqual([]);
    // The `?` help lists the graph editor's keys where a graph editor is on the page (its rows come with it).
    await page.keyboard.press('?');
    const help = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
    await expect(help.getByRole('row', { name: /Graph editor: V \/ T \/ E/ })).toContainText('next handle type (Free, Aligned, Vector, Auto, Auto Clamped)');
    await expect(help.getByRole('row', { name: /Graph editor: Alt \/ Ctrl/ })).toContainText('a handle’s angle on 15°');
    await page.keyboard.press('Escape');

    // In Polish, a drag of β's key at frame 360 is said at its end (none per move), in the lane's words.
    await openWidget(page, 'keyframes', { lang: 'pl' });
    await recordLive(page);
    await dragHandle(page, 'beta-key1', 0, -12, 6);
    const k = (await state(page)).beta.keys[1];
    expect(k.value).toBeGreaterThan(-45);
    const value = `${k.value < 0 ? '\u2212' : ''}${Math.abs(k.value).toFixed(1)}°`;
    await expect(frame.locator('.ib-live')).toHaveText(`beta: klucz w klatce ${k.frame}, ${value}`);
    expect(await said(page)).toEqual([`beta: klucz w klatce ${k.frame}, ${value}`]);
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
