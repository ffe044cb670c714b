import { expect, test } from '@playwright/test';
import { CHAPTERS } from '../../src/widgets/chapters';
import { WIDGETS } from '../../src/widgets/registry';
import { embedUrl, openWidget, settle, waitForWidget, watchConsole, widgetSchemas, widgetState } from './helpers';

/** The app around the widgets: the lecture page, present mode, and the slide-deck protocol. */

test.describe('lecture page', () => {
  test.use({ viewport: { width: 1280, height: 900 } });
  test('every widget in its section, one WebGL context, the table of contents follows, deep links open', async ({ page }) => {
    test.setTimeout(240_000);
    const problems = watchConsole(page);
    await page.goto('./?test=1');
    // Every registered widget, in its chapter under the entry's title, the chapters in the lecture's order
    // (the page is built once its chunk and the intros' have loaded).
    await expect(page.locator('section.ib-widget-section')).toHaveCount(WIDGETS.length);
    const placed = await page.locator('section.ib-widget-section').evaluateAll((els) =>
      els.map((e) => {
        const chapter = e.closest('section.ib-chapter');
        return { id: e.id, title: e.querySelector(':scope > h3')?.textContent, chapter: chapter?.id, chapterTitle: chapter?.querySelector(':scope > h2')?.textContent };
      }),
    );
    const ids = placed.map((p) => p.id);
    expect([...ids].sort()).toEqual(WIDGETS.map((w) => w.id).sort());
    for (const w of WIDGETS) {
      const chapter = CHAPTERS.find((c) => c.id === w.chapter)!;
      expect(placed.find((p) => p.id === w.id), w.id).toEqual({ id: w.id, title: w.strings.en.title, chapter: `ch-${w.chapter}`, chapterTitle: chapter.en.title });
    }
    const chapterOrder = [...new Set(placed.map((p) => p.chapter))];
    expect(chapterOrder).toEqual(CHAPTERS.filter((c) => chapterOrder.includes(`ch-${c.id}`)).map((c) => `ch-${c.id}`));
    // Scroll through the lecture: each widget mounts as it comes near, draws, and opens in its default state.
    const schemas = await widgetSchemas(page, ids);
    for (const id of ids) {
      await page.locator(`section#${id}`).scrollIntoViewIfNeeded();
      await waitForWidget(page, id);
      const defaults = Object.fromEntries(Object.entries(schemas[id]!).map(([k, f]) => [k, f.default]));
      // Both as JSON, as widgetSchemas reads the schemas (a preset's −0 is then 0 on both sides).
      const state = JSON.parse(JSON.stringify(await widgetState(page, id)));
      expect(state, `${id} opens in its default state`).toEqual(defaults);
    }
    // No formula beside a figure is cut off at 1280 px: each fits its column, scaled where it must be
    // (src/ui/layout.ts's fitFormulas; surface's stack overflowed its column by 25 px, its last rows cut).
    await expect
      .poll(() => page.locator('.ib-area-side .ib-formula').evaluateAll((els) => els.filter((el) => el.scrollWidth > el.clientWidth + 1).map((el) => el.closest('[data-widget]')?.getAttribute('data-widget'))))
      .toEqual([]);
    expect(await page.locator('canvas').count()).toBe(1);
    const contexts = await page.evaluate(() => [...document.querySelectorAll('canvas')].filter((c) => c.getContext('webgl2') !== null).length);
    expect(contexts).toBe(1);
    // The table of contents marks the chapter at the top of the window.
    await page.locator('#ch-hermite').evaluate((el) => el.scrollIntoView({ block: 'start' }));
    await expect(page.locator('#toc a[href="#ch-hermite"]')).toHaveAttribute('aria-current', 'true');
    await expect(page.locator('#toc a[aria-current]')).toHaveCount(1);
    // The stage's fence (the lecture page reads a widget's links once the GPU process has caught up) resolves.
    expect(await page.evaluate(() => (window as unknown as { __inbetween: { stage: { gpuCaughtUp(): Promise<void> } } }).__inbetween.stage.gpuCaughtUp().then(() => 'caught up'))).toBe('caught up');
    expect(problems).toEqual([]);

    // A deep link opens at its widget, mounted.
    const last = ids[ids.length - 1];
    await page.goto(`./?test=1#${last}`);
    await waitForWidget(page, last);
    const box = await page.locator(`section#${last}`).boundingBox();
    expect(box!.y).toBeLessThan(120);
    expect(box!.y).toBeGreaterThan(-40);
  });

  test('the Embed button copies an iframe with the widget’s current state', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await page.goto('./?test=1&hermite.t=0.6#hermite');
    const frame = await waitForWidget(page, 'hermite');
    await frame.getByTitle(/iframe snippet/i).click();
    const snippet = await page.evaluate(() => navigator.clipboard.readText());
    expect(snippet).toMatch(/^<iframe src="[^"]*\?embed=hermite[^"]*t=0\.6[^"]*" width="1280" height="720"/);
  });
});

test.describe('present mode', () => {
  test('one widget per screen in lecture order, PageDown steps through a construction before moving on', async ({ page }) => {
    test.setTimeout(120_000);
    const problems = watchConsole(page);
    await page.goto('./?present=bezier&test=1');
    await waitForWidget(page, 'bezier');
    await expect(page.locator('.ib-present-title')).toContainText('Bezier');
    const progress = () => page.locator('.ib-present-progress').getAttribute('aria-valuenow').then(Number);
    const p0 = await progress();
    // The Bezier widget's steps are build steps: PageDown reveals them one by one.
    const steps = await page.evaluate(() => window.__inbetween.host('bezier')!.steps());
    expect(steps!.current).toBe(0);
    await page.keyboard.press('PageDown');
    expect((await widgetState<{ step: number }>(page, 'bezier')).step).toBe(1);
    expect(await progress()).toBeGreaterThan(p0);
    for (let i = 1; i < steps!.count; i++) await page.keyboard.press('PageDown');
    // Past the last step: the next widget, whose title is shown.
    await expect.poll(() => new URL(page.url()).searchParams.get('present')).not.toBe('bezier');
    const next = new URL(page.url()).searchParams.get('present')!;
    await waitForWidget(page, next);
    // PageUp goes back to the Bezier widget at its last step.
    await page.keyboard.press('PageUp');
    await waitForWidget(page, 'bezier');
    await expect.poll(async () => (await widgetState<{ step: number }>(page, 'bezier')).step).toBe(steps!.count - 1);
    expect(problems).toEqual([]);
  });
});

test.describe('slide-deck protocol', () => {
  test('goto, setState, getState, slide:stop and slide:start; junk is ignored', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'hermite');
    const post = (data: unknown) =>
      page.evaluate(async (d) => {
        window.postMessage(d, '*');
        await new Promise((r) => setTimeout(r, 50));
      }, data);
    await post({ type: 'inbetween:goto', value: 0.8 });
    expect((await widgetState<{ t: number }>(page, 'hermite')).t).toBeCloseTo(0.8, 9);
    await post({ type: 'inbetween:setState', state: { p0: [-1, -1], t: 0.25 } });
    let s = await widgetState<{ t: number; p0: number[] }>(page, 'hermite');
    expect(s.p0).toEqual([-1, -1]);
    expect(s.t).toBe(0.25);
    // A refused value is named in the notice; the good ones still apply.
    await post({ type: 'inbetween:setState', state: { t: 7, p1: [1, 2] } });
    await expect(frame.locator('.ib-notice')).toContainText('t=7');
    s = await widgetState<{ t: number; p0: number[] }>(page, 'hermite');
    expect(s.t).toBe(0.25);
    // Junk of every kind: nothing happens, nothing throws.
    for (const junk of [null, 42, 'next', [1, 2], { type: 'inbetween:goto', value: 'x' }, { type: 'evil', state: {} }, { type: 'inbetween:setState', state: { __proto__: { t: 1 } } }]) await post(junk);
    expect((await widgetState<{ t: number }>(page, 'hermite')).t).toBe(0.25);
    expect(await page.evaluate(() => ({} as Record<string, unknown>).t)).toBeUndefined();
    // getState is answered to the sender.
    const reply = await page.evaluate(
      () =>
        new Promise<unknown>((resolve) => {
          window.addEventListener('message', (e) => {
            if ((e.data as { type?: string })?.type === 'inbetween:state') resolve(e.data);
          });
          window.postMessage({ type: 'inbetween:getState', requestId: 7 }, '*');
        }),
    );
    expect(reply).toMatchObject({ type: 'inbetween:state', id: 'hermite', requestId: 7, state: { t: 0.25, p0: [-1, -1] } });
    // A hidden slide draws nothing; shown again, it draws the current state.
    await post('slide:stop');
    const f0 = await page.evaluate(() => window.__inbetween.frames());
    await post({ type: 'inbetween:goto', value: 0.5 });
    await settle(page);
    expect(await page.evaluate(() => window.__inbetween.frames())).toBe(f0);
    await post('slide:start');
    await settle(page);
    expect(await page.evaluate(() => window.__inbetween.frames())).toBeGreaterThan(f0);
    expect(problems).toEqual([]);
  });

  test('inside an iframe, PageDown and PageUp are passed on to the deck as reveal.js commands', async ({ page }) => {
    await page.goto('./?test=1&embed=none'); // any page of the app's origin to host the iframe
    const src = embedUrl('hermite');
    await page.evaluate((url) => {
      document.body.replaceChildren();
      const received: unknown[] = [];
      (window as unknown as { received: unknown[] }).received = received;
      window.addEventListener('message', (e) => received.push(e.data));
      const f = document.createElement('iframe');
      f.src = url;
      f.width = '900';
      f.height = '600';
      document.body.appendChild(f);
    }, src);
    const inner = page.frameLocator('iframe');
    await expect(inner.locator('[data-handle="p0"]')).toBeAttached();
    await inner.locator('[data-handle="p0"]').focus();
    await page.keyboard.press('PageDown');
    await page.keyboard.press('PageUp');
    await expect.poll(() => page.evaluate(() => (window as unknown as { received: unknown[] }).received.filter((m) => typeof m === 'string'))).toEqual([
      JSON.stringify({ method: 'next', args: [] }),
      JSON.stringify({ method: 'prev', args: [] }),
    ]);
  });
});
