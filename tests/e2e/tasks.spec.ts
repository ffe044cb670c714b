import { expect, test, type Page } from '@playwright/test';
import { openWidget, watchConsole } from './helpers';

/**
 * Practice tasks (issue 30): the five tasks the issue fixes, checked through the protocol from a hosting
 * page (an iframe, as a deck or an LMS page holds a widget); the task panel by keyboard, Show solution as
 * one undo step, Copy link of an answer reopening it solved, and the task sheet keeping a score over a reload.
 * The states are written out here from the conditions (not taken from the declarations' answers).
 */

/** A hosting page on the app's origin: an iframe, `ask` (a request and its reply by requestId), the scores posted unasked. */
const PARENT = `<!doctype html><html><body><iframe id="w" width="1100" height="700" title="widget"></iframe><script>
window.ready = []; window.scores = [];
const pending = new Map(); let n = 0;
addEventListener('message', (e) => {
  const d = e.data;
  if (!d || typeof d !== 'object') return;
  if (d.type === 'inbetween:ready') window.ready.push(d.id);
  if ('requestId' in d && pending.has(d.requestId)) { pending.get(d.requestId)(d); pending.delete(d.requestId); }
  else if (d.type === 'inbetween:score') window.scores.push(d);
});
const frame = () => document.getElementById('w').contentWindow;
window.ask = (msg) => new Promise((resolve) => { const id = 'r' + (++n); pending.set(id, resolve); frame().postMessage({ ...msg, requestId: id }, '*'); });
window.send = (msg) => frame().postMessage(msg, '*');
window.show = (src) => { window.ready = []; document.getElementById('w').src = src; };
</script></body></html>`;

interface Score {
  type: string;
  id: string;
  requestId?: string;
  task: string | null;
  score: number | null;
  solved: boolean;
  hint: string | null;
  shown: boolean;
}
interface ParentWindow {
  ready: string[];
  scores: Score[];
  ask(m: object): Promise<Record<string, unknown>>;
  send(m: object): void;
  show(src: string): void;
}

async function hostPage(page: Page): Promise<void> {
  await page.route('**/tasks-parent.html', (route) => route.fulfill({ contentType: 'text/html', body: PARENT }));
  await page.goto('./tasks-parent.html');
}

async function openInFrame(page: Page, widget: string, task: string): Promise<void> {
  await page.evaluate((src) => (window as unknown as ParentWindow).show(src), `./?embed=${widget}&task=${task}&test=1`);
  await page.waitForFunction((id) => (window as unknown as ParentWindow).ready.includes(id), widget, { timeout: 30_000 });
}

const ask = (page: Page, m: object) => page.evaluate((msg) => (window as unknown as ParentWindow).ask(msg), m);
const check = (page: Page) => ask(page, { type: 'inbetween:check' }) as Promise<unknown> as Promise<Score>;
const setState = (page: Page, state: object) => page.evaluate((s) => (window as unknown as ParentWindow).send({ type: 'inbetween:setState', state: s }), state);

// The continuity widget's segments: P0…P3, then P4…P7; its default joint P3 = P4 = (−0.5, 0), P2 = (−2.2, 2.4).
const FIRST = [[-6, -1], [-5, 2], [-2.2, 2.4], [-0.5, 0]];
const TAIL = [[3.5, 2.6], [6, 0.6]];
/** P5 = P3 + k·(P3 − P2): on the tangent's ray, k times as long. */
const joint = (k: number) => [...FIRST, [-0.5, 0], [-0.5 + k * 1.7, -k * 2.4], ...TAIL];

interface Case {
  widget: string;
  task: string;
  nearMiss: Record<string, unknown>;
  /** What the near miss's hint must name. */
  hint: RegExp;
  answers: Record<string, unknown>[];
}

const CASES: Case[] = [
  // C¹: P5 = 2P3 − P2. The near miss is G¹ with the second tangent half as long.
  { widget: 'continuity', task: 'c1', nearMiss: { points: joint(0.5) }, hint: /G\^1\$, not \$C\^1/, answers: [{ points: joint(1) }] },
  // G¹ not C¹: a tangent 3 % longer is within the 5 % rule (C¹ in effect), 50 % shorter is not.
  { widget: 'continuity', task: 'g1-not-c1', nearMiss: { points: joint(1.03) }, hint: /C\^1\$, more than asked/, answers: [{ points: joint(0.5) }, { points: joint(1.5) }] },
  // v0 2.29° above +x is outside the 2° band; 1.9° and 0.8° are inside, the lengths do not matter.
  {
    widget: 'hermite',
    task: 'level-then-up',
    nearMiss: { v0: [5, 0.2], v1: [0, 7] },
    hint: /\\mathbf\{v\}_0\$ does not point along \$\+x/,
    answers: [{ v0: [5, 0], v1: [0, 7] }, { v0: [3, -0.0995], v1: [0.1, 7] }],
  },
  // P1 = P0 + (2, 0), P2 = P3 − (0, 2), wherever P0 and P3 are; 0.15 off is a miss.
  {
    widget: 'bezier',
    task: 'as-hermite',
    nearMiss: { points: [[-4, -1], [-1.85, -1], [4, -1], [4, 1]] },
    hint: /P_1\$ is not yet at/,
    answers: [{ points: [[-4, -1], [-2, -1], [4, -1], [4, 1]] }, { points: [[1, 2], [3.05, 2.05], [-3, -2], [-3, 0]] }],
  },
  // β ≡ 0 and α − β ≡ 90: α = 90 with β = 30 is the "α is absolute" mistake.
  {
    widget: 'arm',
    task: 'upright',
    nearMiss: { alpha: 90, beta: 30 },
    hint: /elbow angle, measured from B/,
    answers: [{ alpha: 90, beta: 0, S: [2, 3] }, { alpha: 91.5, beta: 1.5 }, { alpha: 88.1, beta: -1.9 }],
  },
];

test('the five fixed tasks through the protocol: listed, start not solved, a near miss not solved with its hint, the answers solved', async ({ page }) => {
  test.setTimeout(150_000);
  const problems = watchConsole(page);
  await hostPage(page);
  for (const c of CASES) {
    await openInFrame(page, c.widget, c.task);
    const listed = (await ask(page, { type: 'inbetween:getTasks' })) as { type: string; id: string; tasks: { id: string; title: string }[] };
    expect(listed.type).toBe('inbetween:tasks');
    expect(listed.id).toBe(c.widget);
    expect(listed.tasks.length, `${c.widget} lists at least two tasks`).toBeGreaterThanOrEqual(2);
    expect(listed.tasks.map((t) => t.id)).toContain(c.task);

    const start = await check(page);
    expect(start).toMatchObject({ type: 'inbetween:score', id: c.widget, task: c.task, solved: false });
    expect(start.score).toBeLessThan(1);

    await setState(page, c.nearMiss);
    const miss = await check(page);
    expect(miss.solved, `${c.task}: near miss`).toBe(false);
    expect(miss.score).toBeLessThan(1);
    expect(miss.hint ?? '').toMatch(c.hint);

    for (const answer of c.answers) {
      await setState(page, answer);
      const ok = await check(page);
      expect(ok, `${c.task}: ${JSON.stringify(answer)}`).toMatchObject({ solved: true, score: 1, hint: null, shown: false });
    }
  }
  // A check asked by the page is answered, not also posted unasked (only the student's checks are).
  expect(await page.evaluate(() => (window as unknown as ParentWindow).scores.length)).toBe(0);
  expect(problems).toEqual([]);
});

test('getTasks and check outside task mode: the tasks listed; a named task checked, no task without one', async ({ page }) => {
  await hostPage(page);
  await page.evaluate(() => (window as unknown as ParentWindow).show('./?embed=hermite&test=1&lang=pl'));
  await page.waitForFunction(() => (window as unknown as ParentWindow).ready.includes('hermite'), undefined, { timeout: 30_000 });
  const listed = (await ask(page, { type: 'inbetween:getTasks' })) as { tasks: { id: string; title: string }[]; requestId: string };
  expect(listed.requestId).toMatch(/^r\d+$/);
  // In the page's language.
  expect(listed.tasks.find((t) => t.id === 'level-then-up')?.title).toBe('Wyjdź w prawo, dojdź w górę');
  expect(await check(page)).toMatchObject({ task: null, score: null, solved: false });
  await setState(page, { v0: [4, 0], v1: [0, 4] });
  expect(await ask(page, { type: 'inbetween:check', task: 'level-then-up' })).toMatchObject({ task: 'level-then-up', solved: true, score: 1 });
});

test('the task panel by keyboard: Check, Show solution (a tween, one undo step, shown not solved), Copy link of an answer reopens it solved; the sheet keeps the score', async ({ page }) => {
  test.setTimeout(150_000);
  const problems = watchConsole(page);
  await page.emulateMedia({ reducedMotion: 'no-preference' });
  const frame = await openWidget(page, 'continuity', { task: 'c1' });
  const panel = frame.locator('.ib-task-panel');
  await expect(panel.locator('.ib-task-title')).toContainText('Make the joint');
  const result = panel.locator('.ib-task-result');
  await expect(result).toHaveAttribute('aria-live', 'polite');

  // The panel comes first in the tab order: Check, Show solution, Next task.
  await page.locator('body').focus();
  await page.keyboard.press('Tab');
  await expect(panel.locator('.ib-task-check')).toBeFocused();
  await page.keyboard.press('Enter');
  // The default joint is a corner: C⁰ only.
  await expect(result.locator('.ib-task-score')).toHaveText('Score: 30 %. Not solved yet.');
  await expect(result.locator('.ib-task-hint')).toContainText('a corner');

  const depth = await page.evaluate(() => window.__inbetween.undoDepth('continuity'));
  await page.keyboard.press('Tab');
  await expect(panel.locator('.ib-task-show')).toBeFocused();
  await page.keyboard.press('Enter');
  await expect(result.locator('.ib-task-score')).toContainText('Solution shown', { timeout: 10_000 });
  const shown = (await page.evaluate(() => window.__inbetween.state('continuity'))) as { points: number[][] };
  // The model answer: P4 = P3, P5 = 2P3 − P2 = (1.2, −2.4).
  expect(shown.points[4][0]).toBeCloseTo(-0.5, 9);
  expect(shown.points[5][0]).toBeCloseTo(1.2, 9);
  expect(shown.points[5][1]).toBeCloseTo(-2.4, 9);
  await expect(panel).not.toHaveClass(/ib-task-solved/);
  // The tween's frames were not recorded: the whole move is one undo step, and Undo takes it back.
  expect(await page.evaluate(() => window.__inbetween.undoDepth('continuity'))).toBe((depth ?? 0) + 1);
  await page.evaluate(() => window.__inbetween.action('continuity', 'undo'));
  expect(((await page.evaluate(() => window.__inbetween.state('continuity'))) as { points: number[][] }).points[5]).toEqual([1.5, -1.3]);

  // The student's own answer: the widget's "Impose C¹" button. Copy link hands it in.
  await frame.locator('button[data-level="C1"]').click();
  await frame.locator('.ib-copy-link').click();
  const link = await frame.locator('.ib-link-out').inputValue();
  expect(new URL(link).searchParams.get('task')).toBe('c1');
  await page.goto(link);
  const reopened = page.locator('[data-widget="continuity"] .ib-task-panel');
  await reopened.locator('.ib-task-check').click();
  await expect(reopened.locator('.ib-task-score')).toHaveText('Score: 100 %. Solved!');
  await expect(reopened).toHaveClass(/ib-task-solved/);

  // The sheet: the best score, kept in this browser, over a reload.
  await page.goto('./?tasks&test=1');
  const row = page.locator('li[data-task="continuity/c1"]');
  await expect(row.locator('.ib-task-status')).toContainText('best 100 % · solved · solution shown');
  await expect(page.locator('li[data-task="hermite/level-then-up"] .ib-task-status')).toHaveText('not tried');
  await page.reload();
  await expect(row.locator('.ib-task-status')).toContainText('best 100 %');
  await expect(row.locator('a.ib-task-link')).toHaveAttribute('href', /embed=continuity&task=c1/);
  const download = page.waitForEvent('download');
  await page.locator('.ib-task-download').click();
  const file = await download;
  const text = await (await file.createReadStream()).toArray();
  const results = JSON.parse(Buffer.concat(text).toString('utf8')) as { results: { widget: string; task: string; best: number | null; solved: boolean; answer: string | null }[] };
  const c1 = results.results.find((r) => r.widget === 'continuity' && r.task === 'c1');
  expect(c1).toMatchObject({ best: 1, solved: true });
  expect(new URL(c1?.answer ?? 'x:').searchParams.get('task')).toBe('c1');
  expect(problems).toEqual([]);
});

test('check=live checks as the student goes and posts each check to the hosting page; an unknown task is a notice', async ({ page }) => {
  await hostPage(page);
  await page.evaluate(() => (window as unknown as ParentWindow).show('./?embed=arm&task=upright&check=live&test=1'));
  await page.waitForFunction(() => (window as unknown as ParentWindow).ready.includes('arm'), undefined, { timeout: 30_000 });
  await setState(page, { alpha: 90, beta: 0 });
  const iframe = page.frameLocator('#w');
  await expect(iframe.locator('.ib-task-score')).toHaveText('Score: 100 %. Solved!');
  await page.waitForFunction(() => (window as unknown as ParentWindow).scores.some((s) => s.solved));
  const posted = await page.evaluate(() => (window as unknown as ParentWindow).scores.find((s) => s.solved));
  expect(posted).toMatchObject({ type: 'inbetween:score', id: 'arm', task: 'upright', score: 1, solved: true, shown: false });
  expect(posted && 'requestId' in posted).toBe(false);

  await openWidget(page, 'hermite', { task: 'no-such-task', lang: 'pl' });
  await expect(page.locator('.ib-notice')).toContainText('Ten widżet nie ma zadania „no-such-task”; jego zadania: level-then-up, straight-line.');
  await expect(page.locator('.ib-task-panel')).toHaveCount(0);
});

test('the lecture page: a chapter’s Practise block lists its tasks when opened', async ({ page }) => {
  await page.goto('./?test=1&lang=pl');
  const block = page.locator('#ch-hermite details.ib-practise');
  await expect(block.locator('summary')).toHaveText('Ćwiczenia: zadania z tego rozdziału');
  await expect(block.locator('li')).toHaveCount(0);
  await block.locator('summary').click();
  await expect(block.locator('li[data-task="hermite/level-then-up"] a.ib-task-link')).toContainText('Wyjdź w prawo');
  await expect(block.locator('li')).toHaveCount(2);
});
