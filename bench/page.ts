/**
 * `npm run bench:page`: the page budgets of issue 13 from headless Chromium on localhost (the e2e tests'
 * browser and flags, playwright.config.ts), against the production build (rebuilt when stale):
 *   - JavaScript for one embed ≤ 220 KB gzip (every registered widget; sizes from bench/page-budget.ts)
 *   - the lecture page before any widget loads ≤ 200 KB gzip
 *   - first drawn frame of an embed ≤ 1.0 s (every widget, median of ROUNDS fresh loads)
 *   - the lecture page's first widget drawn ≤ 2 s (median of ROUNDS fresh loads)
 *   - scrolling the whole lecture page (1280 × 800, the wheel 200 px every 50 ms, from the first widget drawn
 *     to the bottom) blocks the main thread ≤ 100 ms at once: the longest of the long tasks a
 *     PerformanceObserver ('longtask', tasks over 50 ms) reports, the median of ROUNDS fresh loads; printed
 *     with their count and the total blocked time (the sum of each task's time over 50 ms), and the
 *     widgets seen on screen before they had mounted (must be none); each scroll in a browser of its own
 * Times are from navigation start to the end of the first frame in which the shared stage drew a widget's
 * view (the test hook's `viewsDrawn`, looked at after each animation callback; the stage's very first frame,
 * cleared before any widget has mounted, does not count): a user-blocking task posted from that frame runs
 * once its rendering (layout, paint, commit) is done, and tells the bench on the console. Polling the hook
 * every frame (Playwright's waitForFunction) found it a frame later, after whatever tasks came between (a
 * formula's placement), and added Playwright's own script to the page's start: 40-450 ms later here (median
 * about 80). Prints a pass/fail line per budget and one JSON line. A
 * measurement, not a test: exits 0 when over budget, non-zero only when the bench itself failed. The size
 * budgets are also checked by the e2e suite (tests/e2e/budgets.spec.ts); times are not (never assert time).
 */
import { chromium, type Browser } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { readFile } from 'node:fs/promises';
import { createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import { extname, join, normalize, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import e2e from '../playwright.config';
import { WIDGETS } from '../src/widgets/registry';
import { EMBED_FRAME_BUDGET_MS, EMBED_JS_BUDGET, KB, measureSizes, PAGE_BUDGET, PAGE_FRAME_BUDGET_MS, SCROLL_TASK_BUDGET_MS } from './page-budget';

const ROUNDS = 3;
const ROOT = fileURLToPath(new URL('..', import.meta.url));
const DIST = join(ROOT, 'dist');
const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
};

/** A static server for dist/ on an ephemeral port (not `vite preview`: other checkouts may run theirs). */
async function serve(): Promise<{ origin: string; close: () => void }> {
  const server = createServer((req, res) => {
    let path = decodeURIComponent(new URL(req.url ?? '/', 'http://localhost').pathname);
    if (path.endsWith('/')) path += 'index.html';
    const file = normalize(join(DIST, path));
    if (!file.startsWith(DIST + sep)) {
      res.writeHead(403).end();
      return;
    }
    readFile(file).then(
      (body) => res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' }).end(body),
      () => res.writeHead(404).end(),
    );
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address() as AddressInfo;
  return { origin: `http://127.0.0.1:${port}`, close: () => server.close() };
}

type HookWindow = { __inbetween?: { viewsDrawn(): number } };
type FrameWindow = HookWindow & {
  /** Set once the first frame that drew a view is over (it says so on the console, FIRST_DRAWN). */
  __firstDrawn?: boolean;
  scheduler?: { postTask(task: () => void, options: { priority: string }): unknown };
};
/** The console line by which the page tells the bench the time its first frame with a view ended. */
const FIRST_DRAWN = 'inbetween-bench first drawn at ';

/** ms from navigation start to the end of the first frame that drew a widget's view, in a fresh context (cold cache). */
async function firstFrame(browser: Browser, url: string): Promise<number> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });
  try {
    const page = await context.newPage();
    // Told on the console, not polled: Playwright's first evaluation in a page injects its own script (a task of
    // 50-90 ms here), which polling would add to the page's start (10-55 ms later first frames, measured).
    await page.addInitScript((prefix) => {
      const w = window as unknown as FrameWindow;
      const request = window.requestAnimationFrame.bind(window);
      // Every animation callback (the stage draws in one) is followed by a look at the hook.
      window.requestAnimationFrame = (callback) =>
        request((time) => {
          callback(time);
          if (w.__firstDrawn || !(w.__inbetween && w.__inbetween.viewsDrawn() > 0)) return;
          w.__firstDrawn = true;
          // (No named function here: tsx would wrap it in a helper the page does not have.)
          if (w.scheduler) w.scheduler.postTask(() => console.debug(prefix + performance.now()), { priority: 'user-blocking' });
          else setTimeout(() => console.debug(prefix + performance.now()), 0);
        });
    }, FIRST_DRAWN);
    const told = page.waitForEvent('console', { predicate: (m) => m.text().startsWith(FIRST_DRAWN), timeout: 60_000 });
    await page.goto(url, { waitUntil: 'commit' });
    return Number((await told).text().slice(FIRST_DRAWN.length));
  } finally {
    await context.close();
  }
}

type ScrollWindow = { __scroll?: { tasks: Array<{ start: number; duration: number }>; late: Set<string>; watch?: () => void } };

export interface ScrollRun {
  /** Long tasks during the scroll: count, the longest, total blocked time (ms over 50 per task). */
  readonly count: number;
  readonly longest: number;
  readonly blocked: number;
  /** Widgets on screen (their frame intersecting the window) while still unmounted. */
  readonly late: readonly string[];
  readonly distance: number;
}

/**
 * Scroll the lecture page from the top to the bottom in a fresh context, the wheel 200 px every 50 ms over
 * the middle of the window (the lecture page's views zoom only with Ctrl held), from the moment its first
 * widget is drawn; long tasks are collected from that moment until a second after the bottom.
 */
async function scrollPage(browser: Browser, url: string): Promise<ScrollRun> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  try {
    const page = await context.newPage();
    await page.addInitScript(() => {
      const w = window as unknown as ScrollWindow;
      const record: NonNullable<ScrollWindow['__scroll']> = { tasks: [], late: new Set<string>() };
      w.__scroll = record;
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) record.tasks.push({ start: e.startTime, duration: e.duration });
      }).observe({ type: 'longtask', buffered: true });
      // A widget frame on screen (intersecting the window) that has not mounted yet is late. Which frames are
      // on screen comes from an IntersectionObserver, computed in the frame's own layout: a box read every
      // frame here would force a layout of its own into each frame of the page measured.
      const onScreen = new Set<HTMLElement>();
      const seen = new IntersectionObserver((entries) => {
        for (const e of entries) {
          const el = e.target as HTMLElement;
          if (e.isIntersecting) onScreen.add(el);
          else onScreen.delete(el);
        }
      });
      // Every widget frame is on the page from its start (src/app/lecture-page.ts); watched from the first frame.
      record.watch = () => document.querySelectorAll('.ib-widget').forEach((el) => seen.observe(el));
      const check = () => {
        for (const el of onScreen) if (el.classList.contains('ib-widget-pending')) record.late.add(el.dataset.widget ?? '?');
        requestAnimationFrame(check);
      };
      requestAnimationFrame(check);
    });
    await page.goto(url, { waitUntil: 'commit' });
    await page.waitForFunction(() => {
      const hook = (window as unknown as HookWindow).__inbetween;
      return !!hook && hook.viewsDrawn() > 0;
    }, undefined, { polling: 'raf', timeout: 60_000 });
    const t0 = await page.evaluate(() => {
      const rec = (window as unknown as ScrollWindow).__scroll!;
      rec.late.clear();
      rec.watch?.();
      return performance.now();
    });
    await page.mouse.move(640, 400);
    let last = -1;
    let still = 0;
    // Until the page stops moving (the bottom; the page may still grow while widgets mount above it).
    while (still < 10) {
      await page.mouse.wheel(0, 200);
      await page.waitForTimeout(50);
      const y = await page.evaluate(() => window.scrollY);
      still = y === last ? still + 1 : 0;
      last = y;
    }
    await page.waitForTimeout(1000);
    const out = await page.evaluate((start) => {
      const rec = (window as unknown as ScrollWindow).__scroll!;
      const tasks = rec.tasks.filter((t) => t.start >= start);
      return {
        count: tasks.length,
        longest: tasks.reduce((m, t) => Math.max(m, t.duration), 0),
        blocked: tasks.reduce((s, t) => s + Math.max(0, t.duration - 50), 0),
        late: [...rec.late],
        distance: window.scrollY,
      };
    }, t0);
    return out;
  } finally {
    await context.close();
  }
}

const median = (xs: readonly number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

const showScroll = (r: ScrollRun) =>
  `${r.count} long tasks, longest ${Math.round(r.longest)} ms, blocked ${Math.round(r.blocked)} ms, ${r.distance} px${r.late.length ? `, late: ${r.late.join(' ')}` : ''}`;

async function main(): Promise<void> {
  // `npm run bench:page -- scroll`: only the lecture page's scroll (a quicker loop while working on it).
  const onlyScroll = process.argv.includes('scroll');
  execFileSync(process.execPath, ['scripts/ensure-build.mjs'], { cwd: ROOT, stdio: 'inherit' });
  const ids = onlyScroll ? [] : WIDGETS.map((w) => w.id);
  const sizes = measureSizes(DIST, ids);
  const server = await serve();
  const browser = await chromium.launch(e2e.use?.launchOptions);
  const embedMs: Record<string, number[]> = Object.fromEntries(ids.map((id) => [id, []]));
  const pageMs: number[] = [];
  const scrolls: ScrollRun[] = [];
  try {
    for (let round = 0; round < ROUNDS; round++) {
      for (const id of ids) embedMs[id].push(await firstFrame(browser, `${server.origin}/?embed=${id}&test=1`));
      if (!onlyScroll) pageMs.push(await firstFrame(browser, `${server.origin}/?test=1`));
      // In a browser of its own, as a student opening the page: in the one that has just drawn every embed,
      // the GPU process is still tearing down their contexts while the page scrolls.
      const fresh = await chromium.launch(e2e.use?.launchOptions);
      try {
        scrolls.push(await scrollPage(fresh, `${server.origin}/?test=1`));
      } finally {
        await fresh.close();
      }
      console.log(`scroll ${round + 1}: ${showScroll(scrolls[round])}`);
    }
  } finally {
    await browser.close();
    server.close();
  }
  const scrollLongest = median(scrolls.map((r) => r.longest));
  const late = [...new Set(scrolls.flatMap((r) => r.late))];
  if (onlyScroll) {
    console.log(`${scrollLongest <= SCROLL_TASK_BUDGET_MS && late.length === 0 ? 'PASS' : 'FAIL'}  scroll: longest task ${Math.round(scrollLongest)} ms (median of ${ROUNDS}) ≤ ${SCROLL_TASK_BUDGET_MS} ms${late.length ? `; late: ${late.join(' ')}` : ''}`);
    return;
  }

  const kb = (n: number) => `${(n / KB).toFixed(1)} KB`;
  const ms = (n: number) => `${Math.round(n)} ms`;
  const embedMedian = Object.fromEntries(ids.map((id) => [id, median(embedMs[id])]));
  const worst = <T extends Record<string, number>>(rec: T) => Object.entries(rec).reduce((a, b) => (b[1] > a[1] ? b : a));
  const [jsId, jsMax] = worst(sizes.embedJs);
  const [frameId, frameMax] = worst(embedMedian);
  const pageFrame = median(pageMs);
  const budgets = [
    { name: 'embed JavaScript (gzip)', value: jsMax, budget: EMBED_JS_BUDGET, show: kb, worst: jsId },
    { name: 'lecture page before any widget (gzip)', value: sizes.page, budget: PAGE_BUDGET, show: kb, worst: '' },
    { name: 'embed first drawn frame', value: frameMax, budget: EMBED_FRAME_BUDGET_MS, show: ms, worst: frameId },
    { name: 'lecture page first widget drawn', value: pageFrame, budget: PAGE_FRAME_BUDGET_MS, show: ms, worst: '' },
    { name: 'lecture page scroll: longest task', value: scrollLongest, budget: SCROLL_TASK_BUDGET_MS, show: ms, worst: '' },
    { name: 'lecture page scroll: widgets late on screen', value: late.length, budget: 0, show: (n: number) => String(n), worst: late.join(' ') },
  ];

  console.log(`\nper widget (embed): JS gzip · first frame (median of ${ROUNDS}, runs)`);
  for (const id of ids) console.log(`  ${id.padEnd(16)} ${kb(sizes.embedJs[id]).padStart(10)}   ${ms(embedMedian[id]).padStart(8)}   [${embedMs[id].map((x) => Math.round(x)).join(', ')}]`);
  console.log(`lecture page: ${kb(sizes.page)} (html ${kb(sizes.pageParts.html)}, js ${kb(sizes.pageParts.js)}, css ${kb(sizes.pageParts.css)}); first widget ${ms(pageFrame)} [${pageMs.map((x) => Math.round(x)).join(', ')}]`);
  console.log(`lecture page scroll (1280 × 800, 200 px per 50 ms):\n${scrolls.map((r) => `  ${showScroll(r)}`).join('\n')}\n`);
  for (const b of budgets) {
    const ok = b.value <= b.budget;
    console.log(`${ok ? 'PASS' : 'FAIL'}  ${b.name.padEnd(40)} ${b.show(b.value).padStart(10)}  ≤ ${b.show(b.budget)}${b.worst ? `  (worst: ${b.worst})` : ''}`);
  }
  console.log(
    JSON.stringify({
      bench: 'page',
      rounds: ROUNDS,
      budgets: budgets.map((b) => ({ name: b.name, value: Math.round(b.value), budget: b.budget, pass: b.value <= b.budget, worst: b.worst || undefined })),
      embedJsBytes: sizes.embedJs,
      embedFirstFrameMs: Object.fromEntries(ids.map((id) => [id, Math.round(embedMedian[id])])),
      pageBytes: sizes.pageParts,
      pageFirstWidgetMs: Math.round(pageFrame),
      scroll: scrolls.map((r) => ({ count: r.count, longestMs: Math.round(r.longest), blockedMs: Math.round(r.blocked), late: r.late })),
    }),
  );
}

main().catch((err) => {
  console.error(err);
  process.exit(1);
});
