import { expect, test, type Page } from '@playwright/test';
import { WIDGETS } from '../../src/widgets/registry';
import { settle, waitForWidget, watchConsole } from './helpers';

/**
 * Reliability over every registered widget (the list comes from the registry, so a new widget is covered
 * by being registered): a hostile link, junk deck messages, 50 mount/dispose cycles, every handle dragged
 * onto one point and degenerate settings through the deck protocol — in one page load per widget.
 * The page-wide checks (no WebGL2, lost context, one widget failing, the soak, the CSP) are in
 * robustness-page.spec.ts.
 */

interface FieldInfo {
  kind: string;
  dim?: number;
  default: unknown;
  min?: number;
  max?: number;
}

declare global {
  interface Window {
    __pwned?: unknown;
  }
}

const HOSTILE_BY_KIND: Record<string, string> = {
  number: '1e999',
  vec: '<img src=x onerror="window.__pwned=1">',
  points: 'javascript:window.__pwned=1',
  bool: '{"__proto__":{"polluted":1}}',
  choice: '<script>window.__pwned=1</script>',
  text: '<img src=x onerror="window.__pwned=1">',
};

/** Parameter text that collapses a widget: every point on one spot, every vector zero, numbers 0 where allowed. */
function degenerateParams(schema: Record<string, FieldInfo>): Record<string, string> {
  const out: Record<string, string> = {};
  for (const [key, f] of Object.entries(schema)) {
    const zero = (dim: number) => Array.from({ length: dim }, () => '0').join(',');
    if (f.kind === 'vec') out[key] = zero(f.dim ?? 2);
    else if (f.kind === 'points') {
      const list = f.default as number[][];
      out[key] = list.map(() => zero(f.dim ?? list[0]?.length ?? 2)).join(';');
    } else if (f.kind === 'number' && (f.min ?? -Infinity) <= 0 && (f.max ?? Infinity) >= 0) out[key] = '0';
  }
  return out;
}

/** Resolves once the window has delivered every message posted before (they arrive in order): no fixed sleep. */
function messagesDelivered(page: Page): Promise<void> {
  return page.evaluate(
    () =>
      new Promise<void>((resolve) => {
        const marker = `inbetween-test-flush-${Math.random()}`;
        const onMessage = (e: MessageEvent) => {
          if (e.data !== marker) return;
          window.removeEventListener('message', onMessage);
          // The app's own listener for the last junk message ran in an earlier task; one more frame for its effects.
          requestAnimationFrame(() => resolve());
        };
        window.addEventListener('message', onMessage);
        window.postMessage(marker, '*');
      }),
  );
}

async function pollutionAndInjection(page: Page): Promise<{ pwned: unknown; polluted: unknown; images: number; scripts: number }> {
  return page.evaluate(() => ({
    pwned: window.__pwned,
    polluted: (({}) as Record<string, unknown>).polluted,
    images: document.querySelectorAll('img[src="x"]').length,
    scripts: [...document.scripts].filter((s) => s.textContent?.includes('__pwned')).length,
  }));
}

/**
 * Every widget's schema, read once per worker from one lecture page with every widget's module loaded
 * (a clean page load per widget only for this took about 2.5 s each).
 */
let schemas: Record<string, Record<string, FieldInfo>> | null = null;
async function schemaOf(from: Page, id: string): Promise<Record<string, FieldInfo>> {
  if (!schemas) {
    const page = await from.context().newPage();
    await page.goto('./?test=1');
    await waitForWidget(page, WIDGETS[0].id);
    schemas = await page.evaluate(async (ids) => {
      const api = window.__inbetween as unknown as { hosts(): Array<{ load(): Promise<void> }>; schema(id: string): unknown };
      await Promise.all(api.hosts().map((h) => h.load()));
      return Object.fromEntries(ids.map((wid) => [wid, JSON.parse(JSON.stringify(api.schema(wid)))]));
    }, WIDGETS.map((w) => w.id));
    await page.close();
  }
  const schema = schemas![id];
  if (!schema) throw new Error(`no schema for ${id}`);
  return schema;
}

for (const { id } of WIDGETS) {
  test(`${id}: a hostile link, junk messages, 50 mount/dispose cycles, degenerate geometry`, async ({ page }) => {
    test.setTimeout(180_000);
    // 1. A link with a hostile value in every parameter of the widget's schema.
    const schema = await schemaOf(page, id);
    const hostile = new URLSearchParams({ embed: id, test: '1' });
    for (const [key, f] of Object.entries(schema)) hostile.set(key, HOSTILE_BY_KIND[f.kind] ?? '<b>x</b>');
    hostile.append('__proto__[polluted]', '1');
    hostile.append('constructor[prototype][polluted]', '1');
    hostile.append('<img src=x onerror=window.__pwned=1>', '1');
    const problems = watchConsole(page);
    await page.goto(`./?${hostile.toString()}`);
    const frame = await waitForWidget(page, id);
    expect(await pollutionAndInjection(page)).toEqual({ pwned: undefined, polluted: undefined, images: 0, scripts: 0 });
    const notice = frame.locator('.ib-notice');
    await expect(notice).toBeVisible();
    const text = (await notice.textContent()) ?? '';
    // Every refused parameter is named (a text field may take the payload as plain text).
    for (const [key, f] of Object.entries(schema)) if (f.kind !== 'text') expect(text, `notice names ${key}`).toContain(key);
    for (const key of ['__proto__[polluted]', 'constructor[prototype][polluted]']) expect(text).toContain(key);
    const drawn = await page.evaluate(() => window.__inbetween.frames());
    expect(drawn).toBeGreaterThan(0);

    // 2. Junk through the deck protocol: ignored, nothing thrown, the state unchanged.
    const before = await page.evaluate((wid) => JSON.stringify(window.__inbetween.state(wid)), id);
    await page.evaluate(() => {
      const junk: unknown[] = [
        null, 42, 'inbetween:next', [], ['inbetween:next'], { type: 42 }, { type: 'inbetween:bogus' },
        { type: 'inbetween:goto', step: 'x' }, { type: 'inbetween:goto', step: Number.NaN }, { type: 'inbetween:goto' },
        { type: 'inbetween:setState', state: 5 }, { type: 'inbetween:setState', state: [1, 2] },
        { type: 'inbetween:setState', state: JSON.parse('{"__proto__":{"polluted":1}}') },
        { type: 'inbetween:getState', requestId: { toString: 1 } }, JSON.stringify({ method: 'next' }),
        Object.create({ type: 'inbetween:next' }), { type: 'inbetween:next ' }, { type: 'INBETWEEN:NEXT' },
      ];
      for (const m of junk) window.postMessage(m, '*');
    });
    await messagesDelivered(page);
    expect(await page.evaluate((wid) => JSON.stringify(window.__inbetween.state(wid)), id)).toBe(before);
    expect((await pollutionAndInjection(page)).polluted).toBeUndefined();

    // 3. Mount and dispose 50 times: the renderer's geometries and textures come back to their counts after
    // every cycle, and the JS heap does not keep growing. The first cycles warm V8 and KaTeX up (measured:
    // +15–25 % over the first 25 cycles, then +0.05 MB per 25 at 100 cycles), so the heap is compared
    // between cycle 25 and cycle 50: a leak grows linearly, warm-up does not.
    const cdp = await page.context().newCDPSession(page);
    const heap = async () => {
      await cdp.send('HeapProfiler.collectGarbage');
      await cdp.send('HeapProfiler.collectGarbage');
      return (await cdp.send('Runtime.getHeapUsage')).usedSize;
    };
    const cycle = (n: number) =>
      page.evaluate(
        ({ wid, n }) => {
          const host = window.__inbetween.host(wid)!;
          for (let i = 0; i < n; i++) {
            host.unmount();
            host.mountFromUrl();
            window.__inbetween.renderNow();
          }
          return window.__inbetween.memory();
        },
        { wid: id, n },
      );
    await page.evaluate(() => window.__inbetween.renderNow());
    const start = await page.evaluate(() => window.__inbetween.memory());
    expect(await cycle(1)).toEqual(start);
    // Mounted again, a widget reuses the shader programs it compiled (no compile per mount).
    await page.evaluate(() => window.__inbetween.newPrograms());
    expect(await cycle(19)).toEqual(start);
    expect(await page.evaluate(() => window.__inbetween.newPrograms()), 'shader programs compiled by 19 more mounts').toBe(0);
    // Each heap figure is the lower of two five cycles apart: a collection can leave a few hundred KB
    // (measured ±0.3 MB of 6 MB), a leak is in both.
    const h20 = await heap();
    expect(await cycle(5)).toEqual(start);
    const afterWarmUp = Math.min(h20, await heap());
    expect(await cycle(20)).toEqual(start);
    const h45 = await heap();
    expect(await cycle(5)).toEqual(start);
    const afterAll = Math.min(h45, await heap());
    expect(afterAll, `heap ${afterWarmUp} → ${afterAll} bytes from cycle 25 to 50`).toBeLessThanOrEqual(afterWarmUp * 1.1);
    await waitForWidget(page, id);

    // 4. Every handle dragged onto one point (the middle of the first view), with the mouse.
    const view = await frame.locator('.ib-view-host').first().boundingBox();
    if (!view) throw new Error('no view on screen');
    const cx = view.x + view.width / 2;
    const cy = view.y + view.height / 2;
    const handles = frame.locator('[data-handle]');
    const count = Math.min(await handles.count(), 12);
    for (let i = 0; i < count; i++) {
      // Visible and its box in one round trip (read before each drag: a drag can move the other handles).
      const box = await handles.nth(i).evaluate((el) => {
        const r = el.getBoundingClientRect();
        return el.checkVisibility({ visibilityProperty: true }) && r.width > 0 && r.height > 0 ? { x: r.left, y: r.top, width: r.width, height: r.height } : null;
      });
      if (!box) continue;
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      await page.mouse.down();
      await page.mouse.move(cx, cy, { steps: 3 });
      await page.mouse.up();
    }
    await settle(page);
    expect(await page.evaluate(() => window.__inbetween.nonFinite())).toEqual([]);

    // 5. Degenerate settings through the deck protocol: coincident points, zero vectors and lengths.
    const degenerate = degenerateParams(schema);
    await page.evaluate((state) => window.postMessage({ type: 'inbetween:setState', state }, '*'), degenerate);
    await messagesDelivered(page);
    const framesBefore = await page.evaluate(() => window.__inbetween.frames());
    await page.evaluate(() => window.__inbetween.renderNow());
    await settle(page);
    expect(await page.evaluate(() => window.__inbetween.frames())).toBeGreaterThan(framesBefore);
    expect(await page.evaluate(() => window.__inbetween.nonFinite())).toEqual([]);
    expect(await page.evaluate((wid) => window.__inbetween.failed(wid), id)).toBe(false);
    expect(problems).toEqual([]);
  });
}
