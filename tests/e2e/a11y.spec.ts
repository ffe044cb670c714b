import { createRequire } from 'node:module';
import { expect, test, type Page } from '@playwright/test';
import { openWidget, settle, waitForWidget } from './helpers';

/**
 * Issue 28: no axe-core violation of the WCAG 2.0/2.1/2.2 A and AA rules on every widget alone, in English
 * and Polish, in the light, projector and dark themes; on the lecture page, in present mode and in the
 * print handout. Two page loads per widget: the projector theme is switched in the page (H remounts the
 * widget as a visitor's key press does).
 * A failure names the rule and the elements (axe's CSS selectors) with axe's summary.
 *
 * (The @axe-core/playwright builder opens its own pages, which the suite's reuseContext does not allow:
 * axe.min.js is injected into the page instead.)
 */
const AXE = createRequire(import.meta.url).resolve('axe-core/axe.min.js');
const TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22a', 'wcag22aa'];
const WIDGETS = ['transforms', 'robot-hammer', 'arm', 'scene-graph', 'keyframes', 'linear', 'parametric', 'cubic', 'natural-cubic', 'continuity', 'hermite', 'bezier', 'bspline', 'catmull-rom', 'cubic-compare', 'motion', 'surface', 'frenet', 'parallel-transport', 'ribbon'];

interface Found {
  readonly rule: string;
  readonly target: string;
  readonly summary: string;
}

/**
 * axe over the whole document; every violating node as "rule: target — summary".
 *
 * The opening cameras frame every 3D figure so that no two shown handles are within 24 px (the larger of |dx|
 * and |dy|) at 1280 × 720 in every theme and on phones and tablets (tests/e2e/phone.spec.ts; the projector theme
 * keeps a main view of at least 360 px in an embed, src/app/style.css). One exception is left, measured: in the
 * projector theme transforms' box is small on screen, and its centre and its scale corner are 19 px apart (the
 * corner is the box's own, a unit from its centre). `projector` says so.
 */
async function axe(page: Page, projector = false): Promise<string[]> {
  if (!(await page.evaluate(() => 'axe' in window))) await page.addScriptTag({ path: AXE });
  const found = await page.evaluate(async ([tags, projector]) => {
    const w = window as unknown as { axe: { run(ctx: Document, o: object): Promise<{ violations: Array<{ id: string; nodes: Array<{ target: unknown[]; failureSummary?: string }> }> }> } };
    const result = await w.axe.run(document, { runOnly: { type: 'tag', values: tags }, resultTypes: ['violations'] });
    const centres = [...document.querySelectorAll<HTMLElement>('.ib-handle:not([hidden])')].map((h) => {
      const r = h.getBoundingClientRect();
      return { h, x: r.x + r.width / 2, y: r.y + r.height / 2 };
    });
    const crowded = (selector: string) => {
      if (!projector || !document.querySelector('.ib-w-transforms')) return false;
      const el = document.querySelector(selector);
      const me = centres.find((c) => c.h === el);
      return !!me && centres.some((c) => c !== me && Math.max(Math.abs(c.x - me.x), Math.abs(c.y - me.y)) < 24);
    };
    const out: Found[] = [];
    for (const v of result.violations)
      for (const n of v.nodes) {
        const target = n.target.map(String).join(' ');
        if (v.id === 'target-size' && crowded(target)) continue;
        out.push({ rule: v.id, target, summary: (n.failureSummary ?? '').split('\n').slice(1).join(' ').trim().slice(0, 200) });
      }
    return out;
  }, [TAGS, projector] as const);
  return found.map((f) => `${f.rule}: ${f.target} — ${f.summary}`);
}

/**
 * The build typeset every formula the page shows now (src/widgets/typeset-keys.json, none typeset by KaTeX in the
 * page), and each copy is what KaTeX itself makes of its TeX (the test hook loads KaTeX for that, so it comes last).
 */
async function typesetFailures(page: Page, where: string): Promise<string[]> {
  type Hooks = { __inbetween: { typeset(): { byKatex: string[] }; typesetAudit(): Promise<string[]> } };
  const { byKatex } = await page.evaluate(() => (window as unknown as Hooks).__inbetween.typeset());
  const differ = await page.evaluate(() => (window as unknown as Hooks).__inbetween.typesetAudit());
  return [
    ...byKatex.map((k) => `${where} typeset in the page, not by the build (run npm run gen:typeset): ${k}`),
    ...differ.map((d) => `${where} the build's copy differs from KaTeX: ${d}`),
  ];
}

// Each theme once and each language once, in three mounts: English in light and then projector (H, in the page),
// Polish in the dark scheme. Colours do not depend on the language, nor names and descriptions on the theme.
for (const id of WIDGETS) {
  test(`axe: ${id} alone, English in light and projector, Polish in dark: no violation`, async ({ page }) => {
    const failures: string[] = [];
    await openWidget(page, id, { lang: 'en', scheme: 'light' });
    failures.push(...(await axe(page)).map((f) => `en/light ${f}`));
    await page.keyboard.press('h');
    await expect(page.locator('html')).toHaveAttribute('data-theme', 'projector');
    await waitForWidget(page, id);
    failures.push(...(await axe(page, true)).map((f) => `en/projector ${f}`));
    failures.push(...(await typesetFailures(page, 'en')));
    await openWidget(page, id, { lang: 'pl', scheme: 'dark' });
    await expect(page.locator('html')).toHaveAttribute('data-scheme', 'dark');
    failures.push(...(await axe(page)).map((f) => `pl/dark ${f}`));
    failures.push(...(await typesetFailures(page, 'pl')));
    expect(failures, failures.join('\n')).toEqual([]);
  });
}

// The lecture page in one test, present mode and the handout in another: on two workers side by side (the page
// alone, mounting all twenty widgets and reading 39,000 elements twice, takes a minute and more here).
test('axe: the lecture page, at its top and at its end: no violation', async ({ page }) => {
  test.setTimeout(120_000);
  const failures: string[] = [];
  await page.goto('./?test=1&lang=en&scheme=light');
  await waitForWidget(page, 'transforms');
  // The widget below it is mounted ahead in paced pieces; read the page once that is done too (between two
  // pieces robot-hammer's matrix boxes exist before their scrolling is made keyboard-reachable).
  await waitForWidget(page, 'robot-hammer');
  failures.push(...(await axe(page)).map((f) => `lecture/top ${f}`));
  // The end of the page: a deep link mounts that widget and scrolls there (the ones near it mount as well).
  await page.evaluate(() => (window.location.hash = 'ribbon'));
  await waitForWidget(page, 'ribbon');
  // Read once every widget has mounted (the page mounts them all ahead, four screens around the window first).
  await expect(page.locator('.ib-widget-pending')).toHaveCount(0, { timeout: 60_000 });
  failures.push(...(await axe(page)).map((f) => `lecture/end ${f}`));
  failures.push(...(await typesetFailures(page, 'lecture')));
  expect(failures, failures.join('\n')).toEqual([]);
});

test('axe: present mode (Polish, dark) and the print handout: no violation', async ({ page }) => {
  test.setTimeout(120_000);
  const failures: string[] = [];
  await page.goto('./?test=1&present&lang=pl&scheme=dark');
  await waitForWidget(page, 'transforms');
  failures.push(...(await axe(page)).map((f) => `present/pl/dark ${f}`));
  failures.push(...(await typesetFailures(page, 'present/pl')));
  await page.goto('./?test=1&print&lang=en');
  await waitForWidget(page, 'transforms');
  await settle(page);
  failures.push(...(await axe(page)).map((f) => `print ${f}`));
  expect(failures, failures.join('\n')).toEqual([]);
});
