import { expect, test, type Page } from '@playwright/test';
import { dragHandle, openWidget, pressHeld, recordLive, said, watchConsole, widgetState } from './helpers';

/**
 * The figure speaks for itself (issue 28): the widget's one polite live region says where a handle is after a
 * keyboard move (once for a run of keys) and after a drag (once, at its end), what a StepPlayer step says and a
 * verdict that changed; the main view's description follows the state. Three page loads carry it all.
 */

/** A number as the app writes it: two decimals, a true minus sign, no "−0.00". */
function f(x: number, digits = 2): string {
  const s = Math.abs(x).toFixed(digits);
  return (x < 0 && Number(s) !== 0 ? '\u2212' : '') + s;
}
const pt = (p: readonly number[]) => `(${p.map((x) => f(x)).join(', ')})`;

/** The text of the main view's accessible description. */
const figureDescription = (page: Page) =>
  page.evaluate(() => {
    const view = document.querySelector('.ib-widget [role="group"][aria-describedby]')!;
    return document.getElementById(view.getAttribute('aria-describedby')!)!.textContent ?? '';
  });

interface HermiteState {
  p0: number[];
  p1: number[];
  v0: number[];
  v1: number[];
  t: number;
}

/** Q(t) of the Hermite curve from the closed-form basis (independent of the app's core). */
function hermiteQ(st: HermiteState, t = st.t): number[] {
  const h = [2 * t ** 3 - 3 * t ** 2 + 1, -2 * t ** 3 + 3 * t ** 2, t ** 3 - 2 * t ** 2 + t, t ** 3 - t ** 2];
  return [0, 1].map((j) => h[0] * st.p0[j] + h[1] * st.p1[j] + h[2] * st.v0[j] + h[3] * st.v1[j]);
}

test.describe('announcements and figure descriptions', () => {
  test('hermite: a held arrow key is said once, a drag once at its end, Q(t) in the notation; the description follows', async ({ page }) => {
    test.setTimeout(90_000);
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'hermite', { lang: 'en' });
    await expect(frame.locator('.ib-live')).toHaveAttribute('aria-live', 'polite');
    expect(await frame.locator('[aria-live]').count()).toBe(1); // one live region per widget
    const start = await widgetState<HermiteState>(page, 'hermite');
    expect(await figureDescription(page)).toContain(`p0 ${pt(start.p0)} to p1 ${pt(start.p1)}`);
    expect(await figureDescription(page)).toContain(`Q(${f(start.t)}) = ${pt(hermiteQ(start))}`);
    await recordLive(page);

    // Five arrow presses of a held key: the point moves five steps, the region says it once, at the end.
    await page.locator('[data-handle="p0"]').focus();
    await pressHeld(page, 'ArrowRight', 5);
    const moved = await widgetState<HermiteState>(page, 'hermite');
    expect(moved.p0[0]).toBeCloseTo(start.p0[0] + 0.5, 9);
    await expect(frame.locator('.ib-live')).toHaveText(`p0 at ${pt(moved.p0)}`);
    expect(await said(page)).toEqual([`p0 at ${pt(moved.p0)}`]);
    // The description follows once the state is still.
    await expect.poll(() => figureDescription(page)).toContain(`p0 ${pt(moved.p0)}`);
    expect(await figureDescription(page)).toContain(`Q(${f(moved.t)}) = ${pt(hermiteQ(moved))}`);

    // A drag of p1: one announcement, at its end (none per move).
    await dragHandle(page, 'p1', 48, -36, 12);
    const dragged = await widgetState<HermiteState>(page, 'hermite');
    expect(dragged.p1).not.toEqual(moved.p1);
    await expect(frame.locator('.ib-live')).toHaveText(`p1 at ${pt(dragged.p1)}`);
    expect(await said(page)).toEqual([`p0 at ${pt(moved.p0)}`, `p1 at ${pt(dragged.p1)}`]);
    await expect.poll(() => figureDescription(page)).toContain(`p1 ${pt(dragged.p1)}`);

    // Q(t) says its parameter and point: the curve's point at the new t.
    await page.locator('[data-handle="q"]').focus();
    await pressHeld(page, 'ArrowRight', 3);
    const scrubbed = await widgetState<HermiteState>(page, 'hermite');
    expect(scrubbed.t).toBeCloseTo(dragged.t + 0.03, 9);
    await expect(frame.locator('.ib-live')).toHaveText(`Q(${f(scrubbed.t)}) = ${pt(hermiteQ(scrubbed))}`);
    expect(problems).toEqual([]);
  });

  test('arm in Polish: a StepPlayer step says its caption, a handle move is said in Polish', async ({ page }) => {
    test.setTimeout(90_000);
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'arm', { lang: 'pl' });
    await recordLive(page);
    await frame.getByRole('button', { name: 'Dalej', exact: true }).click();
    await expect(frame.locator('.ib-live')).toHaveText('Krok 2 z 7: Przesuwamy o −a, przenosząc a do początku układu.');
    // Only the step's own region speaks: the caption is not a second live region.
    expect(await frame.locator('.ib-steps-caption').getAttribute('aria-live')).toBeNull();
    await expect.poll(() => figureDescription(page)).toContain('w kroku budowy 2 z 7');

    await page.locator('[data-handle="S"]').focus();
    await pressHeld(page, 'ArrowUp', 2);
    const st = await widgetState<{ S: number[] }>(page, 'arm');
    await expect(frame.locator('.ib-live')).toHaveText(`S w punkcie ${pt(st.S)}`);
    expect(await said(page)).toEqual(['Krok 2 z 7: Przesuwamy o −a, przenosząc a do początku układu.', `S w punkcie ${pt(st.S)}`]);
    // The handle's own description is Polish too.
    await expect(page.locator('[data-handle="S"] .ib-visually-hidden')).toContainText('Strzałki go przesuwają');
    expect(problems).toEqual([]);
  });

  test('continuity: opening and closing the joint announces the move and the verdict, which is text on the page', async ({ page }) => {
    test.setTimeout(90_000);
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'continuity', { lang: 'en' });
    const status = frame.locator('.ib-ct-status');
    await expect(status).toContainText('only C');
    await recordLive(page);

    await page.locator('[data-handle="P4"]').focus();
    await pressHeld(page, 'ArrowUp', 2);
    let st = await widgetState<{ points: number[][] }>(page, 'continuity');
    await expect(frame.locator('.ib-live')).toHaveText(`P4 at ${pt(st.points[4])} The segments do not meet: not even C⁰.`);
    await expect(status).toContainText('do not meet');
    await expect.poll(() => figureDescription(page)).toContain('not even C⁰');

    await pressHeld(page, 'ArrowDown', 2);
    st = await widgetState<{ points: number[][] }>(page, 'continuity');
    expect(st.points[4]).toEqual(st.points[3]);
    await expect(frame.locator('.ib-live')).toHaveText(/^P4 at \(.*\) The joint is only C⁰: a corner — the direction jumps by \d+\.\d°\.$/);
    expect(await said(page)).toHaveLength(2);
    expect(problems).toEqual([]);
  });
  test("catmull-rom: a readout's change (the caption's warning) is said through the widget's one live region, once", async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'catmull-rom', { lang: 'en' });
    // Readouts and warnings are text on the page, not live regions of their own (the host's notice of a bad
    // link or an error is the one other, src/app/widget-host.ts).
    expect(await frame.locator('[aria-live], [role="status"]').evaluateAll((els) => els.map((e) => e.className))).toEqual(['ib-notice', 'ib-visually-hidden ib-live']);
    await recordLive(page);
    await frame.getByTitle(/uniform catmull-rom loops/i).click();
    const warning = frame.locator('.ib-area-caption .ib-warning');
    await expect(warning).toContainText('crosses itself within segment 1');
    await expect(frame.locator('.ib-live')).toHaveText(await warning.innerText());
    await frame.getByRole('radio', { name: /centripetal/ }).check();
    await expect(warning).toHaveText('');
    await page.waitForTimeout(600); // longer than ANNOUNCE_QUIET_MS: an emptied warning says nothing more
    expect(await said(page)).toHaveLength(1);
    expect(problems).toEqual([]);
  });
});
