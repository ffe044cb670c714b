import { expect, test, type Locator, type Page } from '@playwright/test';
import { WIDGETS } from '../../src/widgets/registry';
import { PNG } from 'pngjs';
import { openWidget, settle, waitForWidget, watchConsole, widgetState } from './helpers';

/**
 * Phones and tablets (issue 29, layout): every widget in Playwright's mobile emulation (touch, a mobile
 * viewport honouring the page's meta viewport), its layout measured from the page. One page load per widget
 * per device; the landscape and 320 px checks resize that same page (a rotation), which must re-lay it out
 * without a reload.
 */

const PHONE = { width: 390, height: 844 };
const LANDSCAPE = { width: 844, height: 390 };
const SMALL = { width: 320, height: 568 };
const TABLET = { width: 820, height: 1180 };
const TABLET_LANDSCAPE = { width: 1024, height: 768 };
/** The 3D widgets whose opening camera must keep every two shown handles 24 px apart (issue 28, target size). */
const FRAMED_CURVES = new Set(['frenet', 'parallel-transport', 'ribbon']);

interface Box {
  top: number;
  left: number;
  width: number;
  height: number;
}
interface Layout {
  /** How much wider the page is than the window (its own scroll width against the device's width). */
  overflow: number;
  /** The figure area (`.ib-area-main`) and its first view, in page coordinates. */
  main: Box | null;
  view: Box | null;
  controls: Box | null;
  /** Formulas that are cut off: neither inside the window nor inside a box that scrolls sideways. */
  clipped: string[];
  /** Boxes that scroll sideways but cannot be reached by the keyboard or have no name. */
  unreachable: string[];
}

/** The layout of the page in a window `vw` wide (the device's width: a mobile page wider than it zooms out). */
function measure(page: Page, vw: number): Promise<Layout> {
  return page.evaluate((vw) => {
    const box = (e: Element | null): Box | null => {
      if (!e) return null;
      const r = e.getBoundingClientRect();
      return { top: r.top + scrollY, left: r.left + scrollX, width: r.width, height: r.height };
    };
    const scrolls = (e: Element) => {
      const x = getComputedStyle(e).overflowX;
      return (x === 'auto' || x === 'scroll') && e.scrollWidth > e.clientWidth + 1;
    };
    const clipped: string[] = [];
    for (const k of document.querySelectorAll('.katex')) {
      const r = k.getBoundingClientRect();
      // Labels inside a figure go where their point is (the view clips them like the drawing).
      if (r.width === 0 || k.closest('.ib-view-host, [hidden]')) continue;
      let inScroller = false;
      let cut = '';
      for (let e = k.parentElement; e && e !== document.body; e = e.parentElement) {
        if (getComputedStyle(e).overflowX === 'visible') continue;
        const er = e.getBoundingClientRect();
        if (r.left >= er.left - 0.5 && r.right <= er.right + 0.5) continue;
        if (scrolls(e)) inScroller = true;
        else cut = `cut by .${[...e.classList].join('.')}`;
        break;
      }
      if (!cut && !inScroller && (r.left < -0.5 || r.right > vw + 0.5)) cut = 'outside the window';
      if (cut) clipped.push(`${(k.textContent ?? '').slice(0, 40)} (${Math.round(r.left)}…${Math.round(r.right)}): ${cut}`);
    }
    const unreachable: string[] = [];
    for (const e of document.querySelectorAll<HTMLElement>('body *')) {
      if (!scrolls(e) || e.closest('.ib-view-host')) continue;
      const focusable = e.tabIndex >= 0 || e.querySelector('a[href], button, input, select, textarea, [tabindex]:not([tabindex="-1"])');
      const named = e.getAttribute('aria-label') || e.getAttribute('aria-labelledby');
      if (!focusable || (e.tabIndex >= 0 && !named)) unreachable.push(`.${[...e.classList].join('.')}`);
    }
    return {
      overflow: document.scrollingElement!.scrollWidth - vw,
      main: box(document.querySelector('.ib-area-main')),
      view: box(document.querySelector('.ib-area-main .ib-view-host')),
      controls: box(document.querySelector('.ib-area-controls')),
      clipped,
      unreachable,
    };
  }, vw);
}

/** The rules of the layout in a window of `size`: no sideways scrolling, nothing cut off, the figure first. */
function expectFigureFirst(l: Layout, size: { width: number; height: number }, what: string): void {
  expect(l.overflow, `${what}: page wider than the window`).toBeLessThanOrEqual(0);
  expect(l.clipped, `${what}: formulas cut off`).toEqual([]);
  expect(l.unreachable, `${what}: scrolling boxes out of the keyboard's reach`).toEqual([]);
  const { main, view } = l;
  expect(main && view, `${what}: a main view`).toBeTruthy();
  if (!main || !view) return;
  expect(view.top, `${what}: the view starts in the upper half of the first screen`).toBeLessThan(size.height / 2);
  expect(main.height, `${what}: the figure at least 40 % of the width tall`).toBeGreaterThanOrEqual(0.4 * size.width);
  // Not a strip: the view itself is at least 40 % as high as it is wide (parametric's three forms included).
  expect(view.height, `${what}: the view's proportions`).toBeGreaterThanOrEqual(0.4 * view.width - 1);
  expect(view.left + view.width, `${what}: the view inside the window`).toBeLessThanOrEqual(size.width + 0.5);
}

const mobile = { hasTouch: true, isMobile: true, deviceScaleFactor: 1 };

/**
 * Every shown handle's centre (CSS px) and whether it lies inside its view: a 3D view's opening camera frames
 * its whole figure at every size (View.frameFigure), a 2D view's home bounds hold its points.
 */
function handleSpots(page: Page): Promise<{ name: string; x: number; y: number; inside: boolean }[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('[data-handle]')]
      .filter((h) => !h.hidden && h.offsetParent !== null)
      .map((h) => {
        const r = h.getBoundingClientRect();
        const x = r.left + r.width / 2;
        const y = r.top + r.height / 2;
        const v = (h.closest('.ib-view-host, svg') ?? h.parentElement!).getBoundingClientRect();
        return { name: h.dataset.handle!, x, y, inside: x >= v.left && x <= v.right && y >= v.top && y <= v.bottom };
      }),
  );
}

/** The framing rules of `id`'s handles in the window `what`: all inside their views; 24 px apart in the framed curves. */
async function expectHandlesFramed(page: Page, id: string, what: string): Promise<void> {
  const spots = await handleSpots(page);
  expect(spots.filter((h) => !h.inside).map((h) => h.name), `${what}: handles outside their view`).toEqual([]);
  if (!FRAMED_CURVES.has(id)) return;
  const close: string[] = [];
  spots.forEach((a, i) => spots.slice(i + 1).forEach((b) => Math.max(Math.abs(a.x - b.x), Math.abs(a.y - b.y)) < 24 && close.push(`${a.name}–${b.name}`)));
  expect(close, `${what}: handles within 24 px of each other`).toEqual([]);
}

/**
 * Every shown handle is grabbed by a finger pressed at its own centre, in the window as it is now: nothing lies
 * over its view there (a panel), and the view's nearest-target picking gives the press to it (src/ui/handles.ts,
 * ViewTargets).
 */
async function expectHandlesReachable(frame: Locator): Promise<void> {
  const covered = await frame.evaluate(async (f) => {
    const hook = window.__inbetween as unknown as { handleAt(x: number, y: number, t: string): Promise<string | null | undefined> };
    const out: string[] = [];
    for (const h of f.querySelectorAll<HTMLElement>('[data-handle]')) {
      if (h.hidden || h.offsetParent === null) continue;
      const r = h.getBoundingClientRect();
      const x = r.left + r.width / 2;
      const y = r.top + r.height / 2;
      const view = (h.closest('.ib-view-host, svg') ?? h.parentElement!).getBoundingClientRect();
      // Off its view (not shown) or below the first screen: not asked here.
      if (x < view.left || x > view.right || y < view.top || y > view.bottom || y < 0 || y > innerHeight) continue;
      const at = document.elementFromPoint(x, y);
      const own = h.closest('.ib-view');
      const grabbed = own ? (at?.closest('.ib-view') === own ? await hook.handleAt(x, y, 'touch') : undefined) : at === h || (at !== null && h.contains(at)) ? h.dataset.handle : undefined;
      // Two handles on one spot (continuity's joint P3 = P4) share it: the press goes to one of them.
      const other = grabbed ? f.querySelector<HTMLElement>(`[data-handle="${grabbed}"]`)?.getBoundingClientRect() : undefined;
      const sameSpot = other !== undefined && Math.hypot(other.left + other.width / 2 - x, other.top + other.height / 2 - y) < 1;
      if (grabbed !== h.dataset.handle && !sameSpot) out.push(`${h.dataset.handle} (${grabbed === undefined ? 'covered' : `gives ${grabbed}`})`);
    }
    return out;
  });
  expect(covered).toEqual([]);
}

/** The mean colour of the 4 × 4 CSS px of the page at the centre of a handle's proxy (what is drawn under it). */
async function colourUnder(page: Page, name: string): Promise<number[]> {
  const b = (await page.locator(`[data-handle="${name}"]`).boundingBox())!;
  const png = PNG.sync.read(await page.screenshot({ clip: { x: b.x + b.width / 2 - 2, y: b.y + b.height / 2 - 2, width: 4, height: 4 } }));
  const sum = [0, 0, 0];
  for (let i = 0; i < png.data.length; i += 4) for (let c = 0; c < 3; c++) sum[c] += png.data[i + c];
  return sum.map((v) => v / (png.data.length / 4));
}

test.describe('on a phone (390 × 844, touch), then turned to landscape (844 × 390), at 320 px and on a tablet (820 × 1180, 1024 × 768)', () => {
  test.use({ viewport: PHONE, ...mobile });
  for (const { id } of WIDGETS) {
    test(`${id}: the figure first, nothing cut off or wider than the screen; its screenshot; the controls' toggle; every handle reachable on a tablet`, async ({ page }) => {
      test.setTimeout(60_000);
      const problems = watchConsole(page);
      const frame = await openWidget(page, id);
      const portrait = await measure(page, PHONE.width);
      expectFigureFirst(portrait, PHONE, 'portrait');
      await expectHandlesFramed(page, id, 'portrait');
      // The controls follow the figure, in the same column.
      expect(portrait.controls!.top).toBeGreaterThanOrEqual(portrait.main!.top + portrait.main!.height - 1);
      await expect(page).toHaveScreenshot(`${id}-phone.png`);

      // The controls' panel opens and closes with one tap, and from the keyboard; the address does not change.
      const toggle = frame.locator('.ib-controls-toggle');
      const url = page.url();
      await expect(toggle).toHaveAttribute('aria-expanded', 'true');
      await toggle.tap();
      await expect(toggle).toHaveAttribute('aria-expanded', 'false');
      await expect(frame.locator('.ib-area-controls')).toBeHidden();
      await toggle.focus();
      await page.keyboard.press('Enter');
      await expect(toggle).toHaveAttribute('aria-expanded', 'true');
      await expect(frame.locator('.ib-area-controls')).toBeVisible();
      expect(page.url()).toBe(url);

      // Turned to landscape: the figure at the left as high as the window, the rest in the column beside it.
      await page.setViewportSize(LANDSCAPE);
      await settle(page);
      const landscape = await measure(page, LANDSCAPE.width);
      expectFigureFirst(landscape, LANDSCAPE, 'landscape');
      await expectHandlesFramed(page, id, 'landscape');
      expect(landscape.controls!.left).toBeGreaterThanOrEqual(landscape.main!.left + landscape.main!.width - 1);

      await page.setViewportSize(SMALL);
      await settle(page);
      expectFigureFirst(await measure(page, SMALL.width), SMALL, '320 px');
      await expectHandlesFramed(page, id, '320 px');

      // The same page on a tablet (820 × 1180, touch) and turned to landscape (1024 × 768): a window that changes
      // size re-lays out as a page opened at that size does (one load per widget for all five sizes).
      await page.setViewportSize(TABLET);
      await settle(page);
      expectFigureFirst(await measure(page, TABLET.width), TABLET, 'tablet');
      await expectHandlesFramed(page, id, 'tablet');
      await expectHandlesReachable(frame);
      // Turned to landscape: the two-column layout, its figure's row still at least 40 % of the width high.
      await page.setViewportSize(TABLET_LANDSCAPE);
      await settle(page);
      expectFigureFirst(await measure(page, TABLET_LANDSCAPE.width), TABLET_LANDSCAPE, 'tablet, landscape');
      await expectHandlesFramed(page, id, 'tablet, landscape');
      expect(problems).toEqual([]);
    });
  }

  test('a rotation re-lays out without a reload and keeps the state, the closed panel and the drawing', async ({ page }) => {
    await openWidget(page, 'hermite');
    await page.evaluate(() => ((window as unknown as { notReloaded: boolean }).notReloaded = true));
    const handle = page.locator('[data-handle="p0"]');
    await handle.focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowUp');
    const before = await widgetState(page, 'hermite');
    await page.locator('.ib-controls-toggle').tap();
    const width = async () => (await page.locator('.ib-area-main .ib-view-host').boundingBox())!.width;
    const portraitWidth = await width();
    const disc = await colourUnder(page, 'p0');
    // The disc is p0's colour, not the background (the check below means something).
    expect(Math.max(...disc) - Math.min(...disc)).toBeGreaterThan(60);

    await page.setViewportSize(LANDSCAPE);
    await settle(page);
    expect(await page.evaluate(() => (window as unknown as { notReloaded?: boolean }).notReloaded)).toBe(true);
    expect(await widgetState(page, 'hermite')).toEqual(before);
    await expect(page.locator('.ib-controls-toggle')).toHaveAttribute('aria-expanded', 'false');
    expect(await width()).toBeGreaterThan(portraitWidth + 50);
    // p0's proxy still sits over its drawn disc: the view was laid out again and drawn where it now is.
    const after = await colourUnder(page, 'p0');
    for (let c = 0; c < 3; c++) expect(Math.abs(after[c] - disc[c])).toBeLessThan(40);

    await page.setViewportSize(PHONE);
    await settle(page);
    expect(await widgetState(page, 'hermite')).toEqual(before);
    expect(await width()).toBeCloseTo(portraitWidth, 0);
  });

  test('the lecture page: the chapter list is a menu button, the first chapter on the first screen, each introduction said once', async ({ page }) => {
    const problems = watchConsole(page);
    await page.goto('./?test=1');
    await waitForWidget(page, WIDGETS[0].id);
    const menu = page.locator('.ib-toc-toggle');
    await expect(menu).toBeVisible();
    await expect(menu).toHaveAttribute('aria-expanded', 'false');
    await expect(page.locator('#toc')).toBeHidden();
    const first = page.locator('.ib-chapter').first();
    expect((await first.locator('h2').boundingBox())!.y).toBeLessThan(PHONE.height / 2);
    const l = await measure(page, PHONE.width);
    expect(l.overflow).toBeLessThanOrEqual(0);
    expect(l.clipped).toEqual([]);
    expect(l.view!.height).toBeGreaterThanOrEqual(0.4 * PHONE.width);
    // "Modeling with transformations": the widget's introduction does not say the chapter's sentences again.
    const chapterText = await first.locator(':scope > p').first().textContent();
    await expect(first.locator('.ib-widget-intro').first()).not.toBeEmpty();
    const intro = (await first.locator('.ib-widget-intro').first().textContent())!;
    expect(chapterText).toContain('Create elementary geometric objects');
    expect(intro).not.toContain('Create elementary geometric objects');
    expect(intro).not.toContain('do not move in a constrained way');
    expect(intro).toContain('Each object is placed by one matrix');
    await expect(page).toHaveScreenshot('lecture-phone.png');

    // The menu opens by a tap and from the keyboard, and a chosen chapter closes it.
    await menu.tap();
    await expect(menu).toHaveAttribute('aria-expanded', 'true');
    await expect(page.locator('#toc')).toBeVisible();
    await page.keyboard.press('Escape');
    await expect(menu).toHaveAttribute('aria-expanded', 'false');
    await expect(menu).toBeFocused();
    await page.keyboard.press('Enter');
    await expect(page.locator('#toc')).toBeVisible();
    await page.locator('#toc a[href="#ch-continuity"]').tap();
    await expect(menu).toHaveAttribute('aria-expanded', 'false');
    await expect(page).toHaveURL(/#ch-continuity$/);
    expect(problems).toEqual([]);
  });
});

test.describe('on a tablet (820 × 1180, touch), then turned to landscape (1024 × 768)', () => {
  test.use({ viewport: TABLET, ...mobile });
  test('present mode on a tablet and on a phone in landscape: the widget fills the screen below the bar, the buttons step through', async ({ page }) => {
    const problems = watchConsole(page);
    await page.goto('./?present=hermite&test=1');
    await waitForWidget(page, 'hermite');
    const l = await measure(page, TABLET.width);
    expectFigureFirst(l, TABLET, 'present, tablet');
    await page.setViewportSize(LANDSCAPE);
    await settle(page);
    expectFigureFirst(await measure(page, LANDSCAPE.width), LANDSCAPE, 'present, landscape');
    await page.locator('.ib-present-next').tap();
    await waitForWidget(page, 'bezier');
    await expect(page.locator('.ib-present-title')).toContainText('Bezier');
    expectFigureFirst(await measure(page, LANDSCAPE.width), LANDSCAPE, 'present, landscape, next');
    await page.locator('.ib-present-prev').tap();
    await waitForWidget(page, 'hermite');
    expect(problems).toEqual([]);
  });
});

test('a wide formula on a phone scales down to its minimum, then scrolls in its own box: focusable, named, a shadow at its edge', async ({ page }) => {
  await page.setViewportSize(SMALL);
  await openWidget(page, 'catmull-rom');
  const boxes = await page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('.ib-formula')].map((f) => ({
      fit: Number(f.dataset.fit ?? 1),
      scrolls: f.classList.contains('ib-scrolls'),
      wider: f.scrollWidth > f.clientWidth + 1,
      tabIndex: f.tabIndex,
      label: f.getAttribute('aria-label'),
      shadow: getComputedStyle(f).backgroundImage,
    })),
  );
  const scrolling = boxes.filter((b) => b.wider);
  expect(scrolling.length).toBeGreaterThan(0);
  for (const b of scrolling) {
    expect(b.fit).toBe(0.72); // FORMULA_MIN_SCALE in src/ui/layout.ts
    expect(b.scrolls).toBe(true);
    expect(b.tabIndex).toBe(0);
    expect(b.label).toBeTruthy();
    expect(b.shadow).toContain('radial-gradient');
  }
  // Boxes that fit are neither scaled nor focusable.
  for (const b of boxes.filter((x) => !x.wider && x.fit === 1)) expect(b.tabIndex).toBe(-1);
  await page.setViewportSize({ width: 1280, height: 720 });
  await settle(page);
  await settle(page);
  // Back on a desktop window: nothing scaled or scrolling, as before.
  const desktop = await page.evaluate(() => [...document.querySelectorAll<HTMLElement>('.ib-formula')].map((f) => [f.dataset.fit ?? null, f.tabIndex]));
  for (const [fit, tab] of desktop) expect([fit, tab]).toEqual([null, -1]);
});
