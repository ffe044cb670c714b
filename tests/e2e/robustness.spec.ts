import { expect, test, type CDPSession, type Page } from '@playwright/test';
import { WIDGETS } from '../../src/widgets/registry';
import { settle, waitForWidget, watchConsole, widgetSchemas } from './helpers';

/**
 * Reliability over every registered widget (the list comes from the registry, so a new widget is covered
 * by being registered): a hostile link, junk deck messages, 12 mount/dispose cycles (SOAK_CYCLES=50 for the soak), every handle dragged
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
 * Every widget's schema, read once per worker: each widget's code loaded, none mounted, on a page of the
 * app that shows no widget (the lecture page with every module loaded took 11–12 s; a page load per
 * widget about 2.5 s each). Read in the test's own page before it opens its hostile link: a second page
 * would start a renderer process of its own.
 */
let schemas: Record<string, Record<string, FieldInfo>> | null = null;
async function schemaOf(page: Page, id: string): Promise<Record<string, FieldInfo>> {
  if (!schemas) {
    await page.goto('./?test=1&embed=none');
    await page.waitForFunction(() => window.__inbetween != null);
    schemas = await widgetSchemas<FieldInfo>(page, WIDGETS.map((w) => w.id));
  }
  const schema = schemas![id];
  if (!schema) throw new Error(`no schema for ${id}`);
  return schema;
}

/** The page's V8 heap after a full collection: in use, and in use but for V8's compiled code. */
interface HeapFigure {
  used: number;
  code: number;
  withoutCode: number;
}

/**
 * Mount/dispose cycles per widget: 12 in the suite (a mount kept alive by each cycle shows as +130 % of the
 * heap per cycle, far past the 10 % allowed); SOAK_CYCLES=50 for the soak that also catches slow growth.
 */
const CYCLES = Math.max(7, Number(process.env.SOAK_CYCLES ?? 12));

type TraceEvent = { ph: string; pid: number; ts: number; args?: { dumps?: { allocators?: Record<string, { attrs: Record<string, { value: string }> }> } } };

/**
 * Heap figures through Chromium's memory-infra dumps (`Tracing.requestMemoryDump`, V8's heap by space;
 * a heap snapshot of one widget takes 15–25 s). `code` is V8's code_space and trusted_space: machine code
 * (InstructionStream) and what only compiled code uses — Code headers, bytecode, relocation and
 * source-position tables, deoptimisation data — never an object of the page. V8 compiles a function again,
 * in a faster tier, as it grows hot, so mounting a widget 50 times adds code every time a new tier is
 * reached. `withoutCode` is the heap in use after the collection less that code. Call `take()` at each
 * point, then `end()` for the figures in order.
 */
async function heapFigures(page: Page, cdp: CDPSession): Promise<{ take(): Promise<void>; end(): Promise<HeapFigure[]> }> {
  const events: TraceEvent[] = [];
  const collect = (e: { value: Array<Record<string, unknown>> }) => events.push(...(e.value as unknown as TraceEvent[]));
  cdp.on('Tracing.dataCollected', collect);
  // Only the dumps asked for, at the 'background' level of detail: it has V8's spaces and is a tenth of
  // a 'light' dump (the protocol types the config's values as strings).
  const memoryDumpConfig = { triggers: [], allowed_dump_modes: ['background'] } as unknown as Record<string, string>;
  await cdp.send('Tracing.start', {
    traceConfig: { includedCategories: ['disabled-by-default-memory-infra'], excludedCategories: ['*'], memoryDumpConfig },
    transferMode: 'ReportEvents',
  });
  const used: number[] = [];
  return {
    async take() {
      // Two frames first: a disposed mount's pending requestAnimationFrame callbacks (a Formula placing its
      // numbers, a plot) hold it until the next frame — 30 cycles in one task left 30 of them alive.
      await page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
      await cdp.send('HeapProfiler.collectGarbage');
      await cdp.send('HeapProfiler.collectGarbage');
      used.push((await cdp.send('Runtime.getHeapUsage')).usedSize);
      const { success } = await cdp.send('Tracing.requestMemoryDump', { deterministic: false, levelOfDetail: 'background' });
      if (!success) throw new Error('memory dump failed');
    },
    async end() {
      const complete = new Promise((resolve) => cdp.once('Tracing.tracingComplete', resolve));
      await cdp.send('Tracing.end');
      await complete;
      cdp.off('Tracing.dataCollected', collect);
      const spaces = (d: TraceEvent) => {
        const out = new Map<string, number>();
        for (const [name, { attrs }] of Object.entries(d.args?.dumps?.allocators ?? {})) {
          const space = /^v8\/main\/heap\/([a-z_]+)$/.exec(name)?.[1];
          if (space) out.set(space, parseInt(attrs.allocated_objects_size?.value ?? '0', 16));
        }
        return out;
      };
      const sum = (d: TraceEvent, keep: (space: string) => boolean) => [...spaces(d)].reduce((s, [name, size]) => (keep(name) ? s + size : s), 0);
      const isCode = (space: string) => /^(code|trusted)_/.test(space);
      const isYoung = (space: string) => space.startsWith('new_');
      // A dump covers every process: this page's renderer is the one whose V8 spaces add up to its heap.
      const dumps = events.filter((e) => e.ph === 'v' && spaces(e).has('code_space'));
      const ofPid = (pid: number) => dumps.filter((d) => d.pid === pid).sort((a, b) => a.ts - b.ts);
      const miss = (pid: number) => ofPid(pid).reduce((s, d, i) => s + Math.abs(sum(d, (n) => !isYoung(n)) - (used[i] ?? 0)), 0);
      const pids = [...new Set(dumps.map((d) => d.pid))].sort((a, b) => miss(a) - miss(b));
      const own = ofPid(pids[0]!);
      if (own.length !== used.length) throw new Error(`${own.length} memory dumps for ${used.length} points`);
      return own.map((d, i) => {
        // The heap in use is read right after the collection; the dump comes later, with what the page
        // allocated meanwhile (up to 0.3 MB measured), so only the code is taken from it.
        const code = sum(d, isCode);
        const dumped = sum(d, (n) => !isYoung(n));
        expect(Math.abs(dumped - used[i]!), `the dump's V8 spaces (${dumped}) against the heap in use (${used[i]})`).toBeLessThan(used[i]! * 0.1);
        return { used: used[i]!, code, withoutCode: used[i]! - code };
      });
    },
  };
}

for (const { id } of WIDGETS) {
  test(`${id}: a hostile link, junk messages, ${CYCLES} mount/dispose cycles, degenerate geometry`, async ({ page }) => {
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

    // 3. Mount and dispose CYCLES times: the renderer's geometries and textures come back to their counts after
    // every cycle, and the JS heap after the last cycle is within 10 % of the heap after the first cycle, counted
    // without V8's compiled code (heapFigures): V8 adds 0.8–1.3 MB of it over the 50 cycles (15–24 % of the
    // page's heap; heap snapshots: InstructionStream, TrustedByteArray, Code, deoptimisation data) as the
    // mount path grows hot. The rest moved −6 … +7 % in every widget (measured; it holds V8's share too:
    // feedback vectors, optimised code's dependency lists, the number→string cache); one mount's DOM kept
    // alive is +130 %. DOM nodes and event listeners must not grow at all.
    const cdp = await page.context().newCDPSession(page);
    const domCounts = async () => {
      const { nodes, jsEventListeners } = await cdp.send('Memory.getDOMCounters');
      return { nodes, jsEventListeners };
    };
    // Every fifth mount, and the last, is drawn (three counts a geometry or texture once it is drawn, so a
    // leak shows in the drawn cycles as in any other; drawing all 50 queued 50 full frames for SwiftShader,
    // 1–3 s of the test's wait).
    const cycle = (n: number) =>
      page.evaluate(
        ({ wid, n }) => {
          const host = window.__inbetween.host(wid)!;
          for (let i = 0; i < n; i++) {
            host.unmount();
            host.mountFromUrl();
            if (i % 5 === 4 || i === n - 1) window.__inbetween.renderNow();
          }
          return window.__inbetween.memory();
        },
        { wid: id, n },
      );
    await page.evaluate(() => window.__inbetween.renderNow());
    const start = await page.evaluate(() => window.__inbetween.memory());
    const heap = await heapFigures(page, cdp);
    expect(await cycle(1)).toEqual(start);
    await heap.take();
    const domAfterFirst = await domCounts();
    // Mounted again, a widget reuses the shader programs it compiled (no compile per mount).
    await page.evaluate(() => window.__inbetween.newPrograms());
    expect(await cycle(5)).toEqual(start);
    expect(await page.evaluate(() => window.__inbetween.newPrograms()), 'shader programs compiled by 5 more mounts').toBe(0);
    expect(await cycle(CYCLES - 6)).toEqual(start);
    await heap.take();
    const domAfterAll = await domCounts();
    const [first, last] = await heap.end();
    const mb = (bytes: number) => (bytes / 2 ** 20).toFixed(2);
    const report = `heap without V8's compiled code ${mb(first!.withoutCode)} → ${mb(last!.withoutCode)} MB from cycle 1 to ${CYCLES} (in all ${mb(first!.used)} → ${mb(last!.used)} MB)`;
    test.info().annotations.push({ type: 'heap', description: report });
    expect(last!.withoutCode, report).toBeLessThanOrEqual(first!.withoutCode * 1.1);
    expect(domAfterAll.nodes, `DOM nodes after ${CYCLES} cycles`).toBeLessThanOrEqual(domAfterFirst.nodes);
    expect(domAfterAll.jsEventListeners, `event listeners after ${CYCLES} cycles`).toBeLessThanOrEqual(domAfterFirst.jsEventListeners);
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
      await page.mouse.move(cx, cy, { steps: 2 }); // a press, a move on the way and one onto the point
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
