import { expect, test, type Page } from '@playwright/test';
import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { extname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import { seededRandom } from '../../src/core/random';
import { WIDGETS } from '../../src/widgets/registry';
import { differingPixels, settle, waitForWidget, watchConsole } from './helpers';

/**
 * Page-wide reliability: one widget failing leaves the others working; the lecture page survives a lost
 * WebGL context; a long seeded soak of random interactions; and the built app under a strict Content Security
 * Policy. Every widget without WebGL2 is in robustness-no-webgl.spec.ts (it needs its own browser).
 */

/** Mount every section's widget of the lecture page now (they normally mount as they come near). */
async function mountAll(page: Page): Promise<void> {
  await page.evaluate(async () => {
    const hosts = (window.__inbetween as unknown as { hosts(): Array<{ load(): Promise<void> }> }).hosts();
    await Promise.all(hosts.map((h) => h.load()));
  });
  await settle(page);
}

test('one failing widget stops alone, says so in its frame, and restarts; the others keep working', async ({ page }) => {
  test.setTimeout(120_000);
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  // The fixture sits first in the first chapter, before the arm.
  await page.goto('./?test=1&inject=fixture-fail&fixture-fail.fail=click#fixture-fail');
  const failing = await waitForWidget(page, 'fixture-fail');
  await page.locator('#arm').scrollIntoViewIfNeeded();
  await waitForWidget(page, 'arm');
  await failing.getByRole('button', { name: 'Throw' }).click();
  await expect(failing.locator('.ib-error')).toContainText('stopped after an error: fixture-fail: thrown by a click');
  expect(errors.some((m) => m.includes('thrown by a click'))).toBe(true);
  expect(await page.evaluate(() => window.__inbetween.failed('fixture-fail'))).toBe(true);
  // The arm still steps and draws.
  const armFrames = await page.evaluate(() => window.__inbetween.frames());
  const step = await page.evaluate(() => window.__inbetween.host('arm')!.steps()!.current);
  expect(await page.evaluate(() => window.__inbetween.action('arm', 'next'))).toBe(true);
  await settle(page);
  expect(await page.evaluate(() => window.__inbetween.host('arm')!.steps()!.current)).toBe(step + 1);
  expect(await page.evaluate(() => window.__inbetween.frames())).toBeGreaterThan(armFrames);
  expect(await page.evaluate(() => window.__inbetween.failed('arm'))).toBe(false);

  // Restart: mounted again from its last state; now it fails while drawing — caught by the stage.
  await failing.getByRole('button', { name: 'Restart it' }).click();
  await expect(failing.locator('.ib-error')).toHaveCount(0);
  expect(await page.evaluate(() => window.__inbetween.failed('fixture-fail'))).toBe(false);
  await page.evaluate(() => window.__inbetween.host('fixture-fail')!.setState({ fail: 'render' }));
  await settle(page);
  await expect(failing.locator('.ib-error')).toContainText('thrown while drawing');
  // The stage goes on drawing the others (the arm's next frame comes).
  const before = await page.evaluate(() => window.__inbetween.frames());
  await page.evaluate(() => window.__inbetween.action('arm', 'prev'));
  await settle(page);
  expect(await page.evaluate(() => window.__inbetween.frames())).toBeGreaterThan(before);

  // A deck action that throws, and a drag whose handler throws. (Restarting resumes the last state, which
  // would fail to draw again: the fault is switched in the same task, before the next frame.)
  const restartAs = (fail: string) =>
    page.evaluate((f) => {
      document.querySelector<HTMLButtonElement>('[data-widget="fixture-fail"] .ib-restart')!.click();
      window.__inbetween.host('fixture-fail')!.setState({ fail: f });
    }, fail);
  await restartAs('action');
  expect(await page.evaluate(() => window.__inbetween.action('fixture-fail', 'next'))).toBe(false);
  await expect(failing.locator('.ib-error')).toContainText('thrown by a deck action');
  await restartAs('drag');
  // The handle must be on screen and placed by a drawn frame before the mouse can grab it.
  const point = failing.locator('[data-handle="p"]');
  await point.scrollIntoViewIfNeeded();
  await settle(page);
  await settle(page);
  const box = (await point.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + 60, box.y + 20, { steps: 3 });
  await page.mouse.up();
  await expect(failing.locator('.ib-error')).toContainText('thrown while dragging');
  expect(await page.evaluate(() => window.__inbetween.failed('arm'))).toBe(false);

  // Failing while mounting: the frame says it could not start.
  await page.goto('./?embed=fixture-fail&test=1&fail=mount');
  await expect(page.locator('[data-widget="fixture-fail"] .ib-error')).toContainText('could not start: fixture-fail: thrown while mounting');
});

test('the lecture page draws the same picture after its WebGL context is lost and restored', async ({ page }) => {
  test.setTimeout(120_000);
  const problems = watchConsole(page);
  await page.goto('./?test=1#hermite');
  await waitForWidget(page, 'hermite');
  await mountAll(page);
  const mounted = await page.evaluate(() => (window.__inbetween as unknown as { hosts(): Array<{ mounted: boolean }> }).hosts().filter((h) => h.mounted).length);
  expect(mounted).toBe(WIDGETS.length);
  await page.evaluate(() => window.__inbetween.renderNow());
  await settle(page);
  const before = await page.screenshot();
  const restored = await page.evaluate(
    () =>
      new Promise<boolean>((resolve) => {
        const canvas = document.querySelector<HTMLCanvasElement>('canvas.ib-stage-canvas')!;
        const gl = canvas.getContext('webgl2')!;
        const ext = gl.getExtension('WEBGL_lose_context')!;
        canvas.addEventListener('webglcontextlost', () => setTimeout(() => ext.restoreContext(), 50), { once: true });
        canvas.addEventListener('webglcontextrestored', () => setTimeout(() => resolve(true), 50), { once: true });
        ext.loseContext();
      }),
  );
  expect(restored).toBe(true);
  await page.evaluate(() => window.__inbetween.renderNow());
  await settle(page);
  const after = await page.screenshot();
  expect(differingPixels(before, after)).toBeLessThan(50);
  // Still interactive: a widget's action draws a new frame.
  const frames = await page.evaluate(() => window.__inbetween.frames());
  await page.evaluate(() => window.__inbetween.action('hermite', 'play'));
  await page.evaluate(() => window.__inbetween.action('hermite', 'play'));
  await page.evaluate(() => window.__inbetween.host('hermite')!.setState({ t: 0.25 }));
  await settle(page);
  expect(await page.evaluate(() => window.__inbetween.frames())).toBeGreaterThan(frames);
  expect(problems.filter((p) => !/CONTEXT_LOST_WEBGL|context lost/i.test(p))).toEqual([]);
});

const SOAK = Number(process.env.SOAK_INTERACTIONS ?? 100);
const SOAK_SEED = Number(process.env.SOAK_SEED ?? 20261214);

test(`soak: ${SOAK} seeded random interactions across the lecture page (seed ${SOAK_SEED}; SOAK_INTERACTIONS=10000 for the long run)`, async ({ page }) => {
  test.setTimeout(Math.max(300_000, SOAK * 2000));
  const problems = watchConsole(page);
  await page.goto('./?test=1');
  await mountAll(page);
  // The core's seeded generator, so a failing soak can be replayed with its seed.
  const random = seededRandom(SOAK_SEED);
  const pick = <T,>(list: readonly T[]): T => list[Math.floor(random() * list.length)];
  const ids = WIDGETS.map((w) => w.id);
  const keys = ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'Shift+ArrowRight', 'Alt+ArrowUp', 'n', 'p', ',', ';', 'k', 'Home', 'End', 'Delete', 'Insert'];
  let done = 0;
  // What is on screen in a widget's frame, found in one round trip to the page (locators would take
  // several per interaction): centres of visible elements matching `selector`, on screen unless `anywhere`.
  const onScreen = (id: string, selector: string, anywhere = false) =>
    page.evaluate(
      ({ wid, sel, anywhere }) => {
        const frame = document.querySelector(`[data-widget="${wid}"]`);
        if (!frame) return [];
        const out: Array<{ x: number; y: number; i: number }> = [];
        frame.querySelectorAll<HTMLElement>(sel).forEach((el, i) => {
          const b = el.getBoundingClientRect();
          if (b.width === 0 || b.height === 0 || el.closest('[hidden]') || getComputedStyle(el).visibility === 'hidden') return;
          const x = b.left + b.width / 2;
          const y = b.top + b.height / 2;
          if (!anywhere && (y < 0 || y > innerHeight || x < 0 || x > innerWidth)) return;
          out.push({ x, y, i });
        });
        return out;
      },
      { wid: id, sel: selector, anywhere },
    );
  // Picks that find nothing to do (no handle on screen, a hidden control) do not count. About three in four
  // find nothing (a random widget of twenty is mostly off screen), so the cap on picks is far above SOAK:
  // with 4 × SOAK, a run once ended at 98 of 100.
  for (let i = 0; done < SOAK && i < SOAK * 10; i++) {
    const id = pick(ids);
    const kind = random();
    if (i % 25 === 0) {
      await page.locator(`[data-widget="${id}"]`).scrollIntoViewIfNeeded();
      await settle(page);
    }
    if (kind < 0.45) {
      // Drag a handle (by its proxy) a random distance.
      const handles = await onScreen(id, '[data-handle]');
      if (handles.length === 0) continue;
      const { x, y } = handles[Math.floor(random() * handles.length)];
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.move(x + (random() - 0.5) * 300, y + (random() - 0.5) * 300, { steps: 2 });
      await page.mouse.up();
    } else if (kind < 0.75) {
      // Keys on a focused handle or control of the widget.
      const selector = '[data-handle], .ib-widget-body input, .ib-widget-body button, .ib-widget-body select';
      // Focusing scrolls the target into view, so it may be anywhere on the page.
      const focusables = await onScreen(id, selector, true);
      if (focusables.length === 0) continue;
      const { i: index } = focusables[Math.floor(random() * focusables.length)];
      await page.evaluate(({ wid, sel, index }) => document.querySelectorAll<HTMLElement>(`[data-widget="${wid}"] :is(${sel})`)[index]?.focus(), { wid: id, sel: selector, index });
      await page.keyboard.press(pick(keys));
    } else if (kind < 0.9) {
      // Click a control (toggles, buttons, choices): never the frame's link, embed or fullscreen buttons.
      const controls = await onScreen(id, '.ib-widget-body button, .ib-widget-body input[type="checkbox"], .ib-widget-body input[type="radio"]');
      if (controls.length === 0) continue;
      const { x, y } = controls[Math.floor(random() * controls.length)];
      await page.mouse.click(x, y);
    } else {
      // Scrub: a deck's goto, or a step.
      await page.evaluate(({ wid, v }) => window.__inbetween.goto(wid, v), { wid: id, v: Math.floor(random() * 8) });
    }
    done++;
  }
  await settle(page);
  expect(done).toBe(SOAK);
  expect(await page.evaluate(() => window.__inbetween.nonFinite())).toEqual([]);
  for (const id of ids) expect(await page.evaluate((wid) => window.__inbetween.failed(wid), id), `${id} still running`).toBe(false);
  // The soaked page itself still answers input within a frame: a key on a focused handle moves it by the
  // next frame (left when the soak left it against the view's right edge).
  await page.locator('[data-widget="hermite"]').scrollIntoViewIfNeeded();
  await waitForWidget(page, 'hermite');
  const moved = await page.evaluate(async () => {
    const h = document.querySelector<HTMLElement>('[data-widget="hermite"] [data-handle="p0"]')!;
    h.focus();
    for (const key of ['ArrowRight', 'ArrowLeft']) {
      // p0 only: the soak may have left t playing.
      const before = JSON.stringify(window.__inbetween.state('hermite')!.p0);
      h.dispatchEvent(new KeyboardEvent('keydown', { key, bubbles: true }));
      await new Promise((r) => requestAnimationFrame(r));
      if (JSON.stringify(window.__inbetween.state('hermite')!.p0) !== before) return true;
    }
    return false;
  });
  expect(moved).toBe(true);
  expect(problems).toEqual([]);
});

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.json': 'application/json',
};

test('the built app works under a strict Content Security Policy (script-src self, no eval, no inline script)', async ({ page }) => {
  test.setTimeout(180_000);
  const dist = fileURLToPath(new URL('../../dist', import.meta.url));
  const csp = "default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; font-src 'self' data:; object-src 'none'; base-uri 'none'; frame-ancestors *";
  const server: Server = createServer((req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname));
    let file = join(dist, path);
    if (!file.startsWith(dist) || !existsSync(file) || statSync(file).isDirectory()) file = join(dist, 'index.html');
    res.writeHead(200, { 'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream', 'Content-Security-Policy': csp });
    createReadStream(file).pipe(res);
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  const port = (server.address() as { port: number }).port;
  try {
    const violations: string[] = [];
    await page.exposeFunction('__cspViolation', (v: string) => violations.push(v));
    await page.addInitScript(() => {
      document.addEventListener('securitypolicyviolation', (e) => (window as unknown as { __cspViolation(v: string): void }).__cspViolation(`${e.violatedDirective} ${e.blockedURI}`));
    });
    const problems = watchConsole(page);
    for (const id of ['hermite', 'arm']) {
      await page.goto(`http://127.0.0.1:${port}/?embed=${id}&test=1`);
      await waitForWidget(page, id);
    }
    await page.goto(`http://127.0.0.1:${port}/?test=1#bezier`);
    await waitForWidget(page, 'bezier');
    // KaTeX typeset (its fonts and styles load under the policy).
    expect(await page.locator('.katex').count()).toBeGreaterThan(5);
    expect(violations).toEqual([]);
    expect(problems).toEqual([]);
  } finally {
    await new Promise((r) => server.close(r));
  }
});
