/**
 * `npm run bench:page`: the page budgets of issue 13 from headless Chromium on localhost (the e2e tests'
 * browser and flags, playwright.config.ts), against the production build (rebuilt when stale):
 *   - JavaScript for one embed ≤ 300 KB gzip (every registered widget; sizes from bench/page-budget.ts)
 *   - the lecture page before any widget loads ≤ 350 KB gzip
 *   - first drawn frame of an embed ≤ 1.5 s (every widget, median of ROUNDS fresh loads)
 *   - the lecture page's first widget drawn ≤ 2 s (median of ROUNDS fresh loads)
 * Times are from navigation start to the first frame the shared stage drew (the test hook's frame count,
 * polled every animation frame in the page). Prints a pass/fail line per budget and one JSON line. A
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
import { EMBED_FRAME_BUDGET_MS, EMBED_JS_BUDGET, KB, measureSizes, PAGE_BUDGET, PAGE_FRAME_BUDGET_MS } from './page-budget';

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

type HookWindow = { __inbetween?: { frames(): number } };

/** ms from navigation start to the stage's first drawn frame, in a fresh context (cold cache). */
async function firstFrame(browser: Browser, url: string): Promise<number> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });
  try {
    const page = await context.newPage();
    await page.goto(url, { waitUntil: 'commit' });
    const handle = await page.waitForFunction(
      () => {
        const hook = (window as unknown as HookWindow).__inbetween;
        return hook && hook.frames() > 0 ? performance.now() : false;
      },
      undefined,
      { polling: 'raf', timeout: 60_000 },
    );
    return (await handle.jsonValue()) as number;
  } finally {
    await context.close();
  }
}

const median = (xs: readonly number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

async function main(): Promise<void> {
  execFileSync(process.execPath, ['scripts/ensure-build.mjs'], { cwd: ROOT, stdio: 'inherit' });
  const ids = WIDGETS.map((w) => w.id);
  const sizes = measureSizes(DIST, ids);
  const server = await serve();
  const browser = await chromium.launch(e2e.use?.launchOptions);
  const embedMs: Record<string, number[]> = Object.fromEntries(ids.map((id) => [id, []]));
  const pageMs: number[] = [];
  try {
    for (let round = 0; round < ROUNDS; round++) {
      for (const id of ids) embedMs[id].push(await firstFrame(browser, `${server.origin}/?embed=${id}&test=1`));
      pageMs.push(await firstFrame(browser, `${server.origin}/?test=1`));
    }
  } finally {
    await browser.close();
    server.close();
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
  ];

  console.log(`\nper widget (embed): JS gzip · first frame (median of ${ROUNDS}, runs)`);
  for (const id of ids) console.log(`  ${id.padEnd(16)} ${kb(sizes.embedJs[id]).padStart(10)}   ${ms(embedMedian[id]).padStart(8)}   [${embedMs[id].map((x) => Math.round(x)).join(', ')}]`);
  console.log(`lecture page: ${kb(sizes.page)} (html ${kb(sizes.pageParts.html)}, js ${kb(sizes.pageParts.js)}, css ${kb(sizes.pageParts.css)}); first widget ${ms(pageFrame)} [${pageMs.map((x) => Math.round(x)).join(', ')}]\n`);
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
    }),
  );
}

main().catch((err) => {
  console.error(err);
  process.exit(1);
});
