/**
 * `npm run bench:interaction [-- id …]`: the main-thread cost of dragging a point, per widget, against a
 * reference page (bench/interaction/reference.ts: one Line2 of 256 points and one DOM handle), in one
 * headless Chromium run. The team's rule: every widget's drag costs at most 2× the reference.
 *
 * For each page: load it in a fresh browser context (its own renderer process, so no other page's tasks
 * land in its counters), warm up with a short drag, then press the mouse on the first grabbable
 * `[data-handle]` and make MOVES moves round a circle, waiting one animation frame after each. Main-thread
 * time is Chrome's Performance.getMetrics TaskDuration before and after, per move. Pages are measured in
 * ROUNDS rounds; in a round the reference is measured first and again after every widget, and a widget's
 * ratio is taken against the mean of the two references either side of it (so a machine that slows down
 * over a round hits both alike); medians over the rounds are reported. Each round also measures the
 * harness alone (the same moves without a press), the floor under every figure. In the last round each
 * page makes one more, traced drag for the breakdown (bench/interaction/trace.ts); tracing slows the
 * page, so those figures are larger than the untraced ms/move — read them as shares.
 *
 * Ends with one JSON line. Exits 0 when a widget is over budget (this is a measurement, not a test);
 * non-zero only when the bench itself failed.
 */
import { chromium, type Browser, type CDPSession, type Page } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import { extname, join, normalize, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { performance } from 'node:perf_hooks';
import { build } from 'vite';
import e2e from '../playwright.config';
import { WIDGETS } from '../src/widgets/registry';
import { breakdown, type Breakdown, type StackFrame, type TraceEvent } from './interaction/trace';

const MOVES = 120;
const WARMUP_MOVES = 20;
const ROUNDS = 3;
/** Radius of the circle the pointer draws, CSS px: a realistic drag that stays inside any view. */
const RADIUS = 60;
const BUDGET = 2;
/** Rounds of one page further apart than this factor mean a busy machine (TaskDuration is wall time). */
const NOISY = 1.3;
const VIEWPORT = { width: 1280, height: 720 };
const TRACE_CATEGORIES = ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'disabled-by-default-devtools.timeline.stack'];

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const APP_DIST = join(ROOT, 'dist');
const REFERENCE_ROOT = join(ROOT, 'bench', 'interaction');
const REFERENCE_DIST = join(REFERENCE_ROOT, 'dist');
/** The reference page is served under this prefix, the app at the root. */
const REFERENCE_PREFIX = '/reference/';

// ---- build and serve -------------------------------------------------------------------------------

/** The production build of the app (rebuilt when stale, as for the e2e tests) and of the reference page. */
async function buildPages(): Promise<void> {
  execFileSync(process.execPath, ['scripts/ensure-build.mjs'], { cwd: ROOT, stdio: 'inherit' });
  // Always rebuilt: it takes well under a second, and a stale yardstick would be worse.
  await build({
    configFile: false,
    root: REFERENCE_ROOT,
    base: './',
    logLevel: 'warn',
    build: {
      outDir: REFERENCE_DIST,
      emptyOutDir: true,
      target: 'es2022',
      chunkSizeWarningLimit: 900,
      rolldownOptions: { input: join(REFERENCE_ROOT, 'reference.html') },
    },
  });
}

const CONTENT_TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
};

/** The file a request path maps to, or null outside the served folders. */
function fileFor(pathname: string): string | null {
  const [dir, rest] = pathname.startsWith(REFERENCE_PREFIX)
    ? [REFERENCE_DIST, pathname.slice(REFERENCE_PREFIX.length)]
    : [APP_DIST, pathname.slice(1)];
  const file = normalize(join(dir, rest.endsWith('/') || rest === '' ? `${rest}index.html` : rest));
  return file.startsWith(dir + sep) ? file : null;
}

/**
 * A static server on an ephemeral port: not `vite preview`, which refuses to run twice for one project
 * (other worktrees may be running theirs).
 */
async function serve(): Promise<{ origin: string; close: () => void }> {
  const server = createServer((req, res) => {
    const file = fileFor(decodeURIComponent(new URL(req.url ?? '/', 'http://localhost').pathname));
    if (!file) {
      res.writeHead(403).end();
      return;
    }
    readFile(file).then(
      (body) => res.writeHead(200, { 'content-type': CONTENT_TYPES[extname(file)] ?? 'application/octet-stream' }).end(body),
      () => res.writeHead(404).end(),
    );
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address() as AddressInfo;
  return { origin: `http://127.0.0.1:${port}`, close: () => server.close() };
}

// ---- pages -----------------------------------------------------------------------------------------

interface Target {
  readonly name: string;
  readonly path: string;
  /** Resolves when the page is mounted, typeset and drawn. */
  ready(page: Page): Promise<void>;
  /** Frames the page has drawn so far. */
  frames(page: Page): Promise<number>;
}

/** The app's test hook (src/app/main.ts), as much as the bench reads of it. */
type AppWindow = Window & { __inbetween?: { state(id: string): unknown; frames(): number } };

const twoFrames = (page: Page) =>
  page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));
const fontsReady = (page: Page) => page.evaluate(() => document.fonts.ready.then(() => undefined));

const REFERENCE: Target = {
  name: 'reference',
  path: `${REFERENCE_PREFIX}reference.html`,
  async ready(page) {
    await page.waitForFunction(() => (window.__reference?.frames() ?? 0) > 0);
    await fontsReady(page);
    await twoFrames(page);
  },
  frames: (page) => page.evaluate(() => window.__reference!.frames()),
};

function widgetTarget(id: string): Target {
  return {
    name: id,
    path: `/?embed=${encodeURIComponent(id)}&test=1`,
    async ready(page) {
      await page.waitForFunction((wid) => (window as AppWindow).__inbetween?.state(wid) != null, id);
      await fontsReady(page);
      await page.waitForFunction(() => ((window as AppWindow).__inbetween?.frames() ?? 0) > 0);
      await twoFrames(page);
    },
    frames: (page) => page.evaluate(() => (window as AppWindow).__inbetween!.frames()),
  };
}

/**
 * The centre of the first `[data-handle]` that the pointer would grab there (a handle covered by another
 * element at its centre is passed over); 'none' when the page has no handle at all.
 */
async function findHandle(page: Page): Promise<{ name: string; x: number; y: number } | 'none' | 'covered'> {
  return page.evaluate(() => {
    const handles = [...document.querySelectorAll<HTMLElement>('[data-handle]')];
    if (handles.length === 0) return 'none' as const;
    for (const el of handles) {
      const r = el.getBoundingClientRect();
      const x = r.left + r.width / 2;
      const y = r.top + r.height / 2;
      if (document.elementFromPoint(x, y)?.closest('[data-handle]') === el) return { name: el.dataset.handle ?? '', x, y };
    }
    return 'covered' as const;
  });
}

/**
 * `moves` points on a circle of RADIUS through the start point, centred towards the middle of the window
 * (so the drag stays on screen), ending back at the start.
 */
function circle(x0: number, y0: number, moves: number): Array<readonly [number, number]> {
  const dx = VIEWPORT.width / 2 - x0;
  const dy = VIEWPORT.height / 2 - y0;
  const len = Math.hypot(dx, dy) || 1;
  const cx = x0 + (RADIUS * dx) / len;
  const cy = y0 + (RADIUS * dy) / len;
  const a0 = Math.atan2(y0 - cy, x0 - cx);
  return Array.from({ length: moves }, (_, i) => {
    const a = a0 + (2 * Math.PI * (i + 1)) / moves;
    return [cx + RADIUS * Math.cos(a), cy + RADIUS * Math.sin(a)] as const;
  });
}

/** The same wait after every move on every page: one animation frame, in which the page renders. */
const nextFrame = (page: Page) => page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => r())));

async function press(page: Page, at: { x: number; y: number }): Promise<void> {
  await page.mouse.move(at.x, at.y);
  await page.mouse.down();
  await nextFrame(page);
}

/** `moves` pointer moves round the circle from `at`, each followed by the same one-frame wait. */
async function moveAround(page: Page, at: { x: number; y: number }, moves: number): Promise<void> {
  for (const [x, y] of circle(at.x, at.y, moves)) {
    await page.mouse.move(x, y);
    await nextFrame(page);
  }
}

async function release(page: Page): Promise<void> {
  await page.mouse.up();
  await nextFrame(page);
}

const METRICS = ['TaskDuration', 'ThreadTime', 'ScriptDuration', 'LayoutDuration', 'RecalcStyleDuration'] as const;
type Metrics = Record<(typeof METRICS)[number], number>;

async function metrics(cdp: CDPSession): Promise<Metrics> {
  const { metrics: list } = await cdp.send('Performance.getMetrics');
  const get = (name: string) => list.find((m) => m.name === name)?.value ?? NaN;
  return Object.fromEntries(METRICS.map((n) => [n, get(n)])) as Metrics;
}

interface Run {
  /** Main-thread ms per move (TaskDuration: wall-clock length of its tasks), and the parts Chrome counts itself. */
  readonly ms: number;
  /**
   * Main-thread CPU ms per move (ThreadTime). TaskDuration also counts the time the OS ran other processes
   * in the middle of a task; on a loaded machine this figure is the steadier one.
   */
  readonly cpuMs: number;
  readonly scriptMs: number;
  readonly layoutMs: number;
  readonly styleMs: number;
  /** Frames drawn per move: 1 when the page really rendered every move. */
  readonly framesPerMove: number;
  /** Wall-clock ms per move. Work on a timer (the app's throttled URL write) weighs more per move when this is larger. */
  readonly paceMs: number;
}

/** MOVES moves round the circle from `at` between two readings of the counters. */
async function measuredMoves(page: Page, cdp: CDPSession, target: Target, at: { x: number; y: number }): Promise<Run> {
  const frames0 = await target.frames(page);
  const before = await metrics(cdp);
  const t0 = performance.now();
  await moveAround(page, at, MOVES);
  const paceMs = (performance.now() - t0) / MOVES;
  const after = await metrics(cdp);
  const frames = (await target.frames(page)) - frames0;
  const perMove = (key: keyof Metrics) => ((after[key] - before[key]) * 1000) / MOVES;
  return {
    ms: perMove('TaskDuration'),
    cpuMs: perMove('ThreadTime'),
    scriptMs: perMove('ScriptDuration'),
    layoutMs: perMove('LayoutDuration'),
    styleMs: perMove('RecalcStyleDuration'),
    framesPerMove: frames / MOVES,
    paceMs,
  };
}

type Measurement = { handle: string; run: Run; harness?: Run; trace?: Breakdown } | { skipped: string };

/**
 * One page in a fresh context: load, warm up, one measured drag and, if asked, one traced drag. With
 * `harness`, also the same moves and waits without pressing the mouse: the bench's own cost (input
 * dispatch, the frame each wait asks for, the CDP round trips), the floor under every figure.
 */
async function measure(browser: Browser, origin: string, target: Target, options: { traced: boolean; harness: boolean }): Promise<Measurement> {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
  try {
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(origin + target.path);
    await target.ready(page);
    const at = await findHandle(page);
    if (at === 'none') return { skipped: 'no handle' };
    if (at === 'covered') throw new Error(`${target.name}: every [data-handle] is covered by another element at its centre`);

    const cdp = await context.newCDPSession(page);
    await cdp.send('Performance.enable');
    // Every circle ends where it began, so the handle is back at `at` for the next drag.
    await press(page, at);
    await moveAround(page, at, WARMUP_MOVES);
    await release(page);

    await press(page, at);
    const run = await measuredMoves(page, cdp, target, at);
    await release(page);

    const harness = options.harness ? await measuredMoves(page, cdp, target, at) : undefined;

    let trace: Breakdown | undefined;
    if (options.traced) {
      await press(page, at);
      await browser.startTracing(page, { categories: TRACE_CATEGORIES });
      await moveAround(page, at, MOVES);
      const json = (await browser.stopTracing()).toString('utf8');
      await release(page);
      trace = breakdown((JSON.parse(json) as { traceEvents: TraceEvent[] }).traceEvents, origin, MOVES);
    }
    if (errors.length) throw new Error(`${target.name}: page errors: ${errors.join('; ')}`);
    return { handle: at.name, run, harness, trace };
  } finally {
    await context.close();
  }
}

// ---- report ----------------------------------------------------------------------------------------

const median = (xs: readonly number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};
const round2 = (x: number) => Math.round(x * 100) / 100;
const ms = (x: number | undefined) => (x === undefined ? '—' : x.toFixed(1));

/** A minified location made readable: file:line:col, the function and the code right there. */
function describeFrame(frame: StackFrame): string {
  const path = URL.canParse(frame.url) ? new URL(frame.url).pathname : '';
  const file = path ? fileFor(path) : null;
  // The served file is the one the trace points into; without it the location alone still helps.
  const line = file && existsSync(file) ? (readFileSync(file, 'utf8').split('\n')[frame.lineNumber - 1] ?? '') : '';
  const code = line.slice(Math.max(0, frame.columnNumber - 1 - 30), frame.columnNumber - 1 + 50);
  const where = path ? path.slice(1) : frame.url || '(evaluated code)';
  return `${where}:${frame.lineNumber}:${frame.columnNumber} in ${frame.functionName || '(anonymous)'}${code ? `  …${code}…` : ''}`;
}

/** One row of the report: a page (or the harness floor) over all rounds. */
interface Row {
  readonly name: string;
  handle: string;
  skipped?: string;
  readonly runs: Run[];
  /** Per run (widgets only), the mean of the reference runs just before and just after it: the ratios' yardstick. */
  readonly refs: Run[];
  trace?: Breakdown;
}

async function main(): Promise<void> {
  const wanted = process.argv.slice(2);
  const unknown = wanted.filter((id) => !WIDGETS.some((w) => w.id === id));
  if (unknown.length) throw new Error(`unknown widget ${unknown.join(', ')}; registered: ${WIDGETS.map((w) => w.id).join(', ')}`);
  const widgets = WIDGETS.filter((w) => wanted.length === 0 || wanted.includes(w.id)).map((w) => widgetTarget(w.id));

  await buildPages();
  const server = await serve();
  // The e2e tests' browser: $CHROMIUM_PATH or Debian's Chromium, WebGL2 through SwiftShader.
  const browser = await chromium.launch(e2e.use?.launchOptions);
  const row = (name: string, handle = ''): Row => ({ name, handle, runs: [], refs: [] });
  const reference = row(REFERENCE.name);
  const harness = row('harness', 'no press');
  const rows = new Map(widgets.map((t) => [t.name, row(t.name)]));
  try {
    for (let round = 0; round < ROUNDS; round++) {
      const traced = round === ROUNDS - 1;
      // The reference is measured again after every widget, and a widget's ratio is taken against the two
      // references either side of it: the machine drifts over a round of twenty widgets (minutes), and a
      // reference measured only at its start flattered the first widgets and penalised the last.
      const measureReference = async (first: boolean): Promise<Run> => {
        const ref = await measure(browser, server.origin, REFERENCE, { traced: traced && first, harness: first });
        if ('skipped' in ref) throw new Error('the reference page has no handle');
        reference.handle = ref.handle;
        reference.runs.push(ref.run);
        reference.trace = ref.trace ?? reference.trace;
        if (ref.harness) harness.runs.push(ref.harness);
        return ref.run;
      };
      let before = await measureReference(true);
      const progress = [`reference ${ms(before.ms)}`, `harness ${ms(harness.runs[harness.runs.length - 1].ms)}`];
      for (const target of widgets) {
        const r = rows.get(target.name)!;
        if (r.skipped) continue;
        const m = await measure(browser, server.origin, target, { traced, harness: false });
        if ('skipped' in m) {
          r.skipped = m.skipped;
          continue;
        }
        const after = await measureReference(false);
        r.handle = m.handle;
        r.runs.push(m.run);
        r.refs.push(meanRun(before, after));
        r.trace = m.trace ?? r.trace;
        progress.push(`${target.name} ${ms(m.run.ms)} (ref ${ms(after.ms)})`);
        before = after;
      }
      process.stderr.write(`round ${round + 1}/${ROUNDS}, ms/move: ${progress.join(', ')}\n`);
    }
  } finally {
    await browser.close();
    server.close();
  }
  report(reference, harness, [...rows.values()]);
}

/** Every figure of two runs averaged (the references measured just before and just after a widget). */
function meanRun(a: Run, b: Run): Run {
  const out: { -readonly [K in keyof Run]: Run[K] } = { ...a };
  for (const key of Object.keys(a) as Array<keyof Run>) out[key] = (a[key] + b[key]) / 2;
  return out;
}

/** Median over the rounds of a page's figure divided by the mean of the references either side of it. */
const ratio = (r: Row, key: 'ms' | 'cpuMs') => median(r.runs.map((x, i) => x[key] / r.refs[i][key]));

function report(reference: Row, harness: Row, widgets: readonly Row[]): void {
  const header = ['page', 'ms/move', 'runs', '×ref', 'cpu', '×ref cpu', 'script', 'gc', 'style', 'layout', 'paint', 'other', 'traced', 'render', 'input', 'forced', 'frames', 'pace', `≤ ${BUDGET}×`];
  const cells = (r: Row): string[] => {
    const name = r.handle ? `${r.name} (${r.handle})` : r.name;
    if (r.skipped) return [`${r.name}: ${r.skipped}`, ...header.slice(1).map(() => '')];
    const t = r.trace;
    const all = r.runs.map((x) => x.ms);
    const widget = r.refs.length > 0;
    const over = widget ? ratio(r, 'ms') : 0;
    return [
      name,
      ms(median(all)),
      `${ms(Math.min(...all))}–${ms(Math.max(...all))}`,
      widget ? over.toFixed(2) : '',
      ms(median(r.runs.map((x) => x.cpuMs))),
      widget ? ratio(r, 'cpuMs').toFixed(2) : '',
      ms(t?.script),
      ms(t?.gc),
      ms(t?.style),
      ms(t?.layout),
      ms(t?.paint),
      ms(t?.other),
      ms(t?.total),
      ms(t?.render),
      ms(t?.input),
      t ? t.forced.toFixed(2) : '',
      Math.min(...r.runs.map((x) => x.framesPerMove)).toFixed(2),
      ms(median(r.runs.map((x) => x.paceMs))),
      widget ? (over <= BUDGET ? 'yes' : 'no') : '',
    ];
  };
  const rows = [reference, harness, ...widgets].map(cells);
  const widths = header.map((h, i) => Math.max(h.length, ...rows.map((r) => r[i].length)));
  const line = (c: readonly string[]) => c.map((x, i) => (i === 0 ? x.padEnd(widths[i]) : x.padStart(widths[i]))).join('  ');
  console.log(
    `Interaction bench: main-thread ms per pointer move while dragging a handle (${MOVES} moves, one frame after each; ` +
      `${ROUNDS} rounds; Chromium ${VIEWPORT.width}×${VIEWPORT.height}, DPR 1)`,
  );
  console.log(line(header));
  console.log(widths.map((w) => '─'.repeat(w)).join('  '));
  for (const r of rows) console.log(line(r));
  console.log(
    [
      'ms/move: Performance.getMetrics TaskDuration, median over the rounds (runs: min–max); ×ref: median of the ratios to the references measured just before and after;',
      `the budget is ×ref ≤ ${BUDGET}. cpu: main-thread CPU time (ThreadTime), steadier than TaskDuration when other processes load the machine.`,
      'harness: the same moves and waits on the reference page without pressing: the bench\'s own cost, included in every figure.',
      'script…other: CPU self time per trace event name, summing to `traced` (one extra, traced drag; tracing inflates every part: read them as shares).',
      'render: inside requestAnimationFrame callbacks; input: inside pointer/mouse event handlers (both overlap the columns before them).',
      'forced: style/layout updates forced by JS per move; frames: frames drawn per move (least over the rounds); pace: wall ms per move.',
    ].join('\n'),
  );
  const spread = [reference, ...widgets].filter((r) => !r.skipped && Math.max(...r.runs.map((x) => x.ms)) > NOISY * Math.min(...r.runs.map((x) => x.ms)));
  if (spread.length) {
    console.log(
      `warning: TaskDuration varied by more than ${Math.round((NOISY - 1) * 100)}% between rounds for ${spread.map((r) => r.name).join(', ')}: ` +
        'the machine was busy (see `uptime`), so ×ref is unreliable; ×ref cpu is the steadier figure.',
    );
  }
  for (const r of [reference, ...widgets]) {
    if (r.runs.some((x) => x.framesPerMove < 0.95)) console.log(`warning: ${r.name} drew fewer frames than moves, so its figure may be unfairly low`);
    for (const site of r.trace?.forcedAt ?? []) {
      console.log(`forced ${site.kind} in ${r.name}: ${site.perMove.toFixed(2)}/move, ${site.ms.toFixed(2)} ms/move traced, at ${describeFrame(site.frame)}`);
    }
  }

  const figures = (r: Row) => {
    const t = r.trace;
    const med = (key: keyof Run) => round2(median(r.runs.map((x) => x[key])));
    return {
      ms: med('ms'),
      runs_ms: r.runs.map((x) => round2(x.ms)),
      cpu_ms: med('cpuMs'),
      // Chrome's own untraced split of ms (its ScriptDuration, LayoutDuration, RecalcStyleDuration).
      chrome_script: med('scriptMs'),
      chrome_layout: med('layoutMs'),
      chrome_style: med('styleMs'),
      frames_per_move: round2(Math.min(...r.runs.map((x) => x.framesPerMove))),
      pace_ms: med('paceMs'),
      ...(t && {
        script: round2(t.script),
        gc: round2(t.gc),
        style: round2(t.style),
        layout: round2(t.layout),
        paint: round2(t.paint),
        other: round2(t.other),
        traced: round2(t.total),
        render: round2(t.render),
        input: round2(t.input),
        forced_per_move: round2(t.forced),
      }),
    };
  };
  const json: Record<string, unknown> = {};
  for (const r of widgets) {
    json[r.name] = r.skipped
      ? { skipped: r.skipped }
      : { ...figures(r), ratio: round2(ratio(r, 'ms')), cpu_ratio: round2(ratio(r, 'cpuMs')), within_budget: ratio(r, 'ms') <= BUDGET };
  }
  console.log(
    JSON.stringify({
      reference_ms: round2(median(reference.runs.map((x) => x.ms))),
      harness_ms: round2(median(harness.runs.map((x) => x.ms))),
      budget_ratio: BUDGET,
      reference: figures(reference),
      harness: figures(harness),
      widgets: json,
    }),
  );
}

main().catch((err: unknown) => {
  console.error(err instanceof Error ? err.stack : err);
  process.exitCode = 1;
});
