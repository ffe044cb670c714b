import { expect, test, type Page } from '@playwright/test';
import { differingPixels, dragHandle, openWidget, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

const ID = 'cubic-compare';
const CURVES = ['natural', 'hermite', 'bezier', 'catmull', 'bspline'] as const;
type Curve = (typeof CURVES)[number];
interface CompareState extends Record<Curve, boolean> {
  points: number[][];
  hull: boolean;
  focus: number;
}
interface Facts {
  through: number[];
  joints: string[];
  inside: boolean;
  moved: number[];
  segments: number;
}
const state = (page: Page) => widgetState<CompareState>(page, ID);
const facts = async (page: Page) => (await widgetProbe<{ facts: Record<Curve, Facts> }>(page, ID)).facts;

/** The table as the page shows it: curve → column → text. */
async function table(page: Page): Promise<Record<string, Record<string, string>>> {
  return page.locator(`[data-widget="${ID}"] td[data-row]`).evaluateAll((cells) => {
    const out: Record<string, Record<string, string>> = {};
    for (const c of cells as HTMLElement[]) (out[c.dataset.row!] ??= {})[c.dataset.col!] = c.textContent ?? '';
    return out;
  });
}

test.describe('cubic-compare widget (embed mode)', () => {
  test('opens with seven points and a table of the lecture’s facts about each curve', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, ID);
    await expect(frame.locator('.ib-notice')).toBeHidden();
    await expect(page).toHaveScreenshot('cubic-compare-embed.png');
    const grid = frame.getByRole('table', { name: 'Measured on the current shape' });
    await expect(grid.getByRole('columnheader', { name: 'Passes through' })).toBeVisible();
    await expect(grid.getByRole('rowheader', { name: 'B-spline' })).toBeVisible();
    // Expected from the constructions, not from the code: 7 points, P3 chosen.
    // Natural: interpolates, C² (uniform knots), 6 segments all moved (global control).
    // Hermite with the Catmull-Rom tangents: interpolates, C¹; P3 enters the tangents of P2 … P4: segments 1 … 4.
    // Bezier P0…P3, P3…P6: through the segment ends, C⁰ at P3 (P2, P3, P4 not collinear), P3 is in both segments.
    // Catmull-Rom (slide's ends): P1 … P5, C¹, 4 segments each blending 4 consecutive points: P3 is in all of them.
    // B-spline: through none, C², segment i uses Pᵢ … Pᵢ₊₃: P3 is in all 4.
    expect(await table(page)).toEqual({
      natural: { through: 'all 7', joints: 'C² ×5', hull: 'no', local: '6 of 6' },
      hermite: { through: 'all 7', joints: 'C¹ ×5', hull: 'no', local: '4 of 6' },
      bezier: { through: 'P₀, P₃, P₆', joints: 'C⁰', hull: 'yes', local: '2 of 2' },
      catmull: { through: 'P₁–P₅', joints: 'C¹ ×3', hull: 'no', local: '4 of 4' },
      bspline: { through: 'none', joints: 'C² ×3', hull: 'yes', local: '4 of 4' },
    });
    const f = await facts(page);
    expect(f.hermite.moved).toEqual([1, 2, 3, 4]);
    expect(f.bspline.moved).toEqual([0, 1, 2, 3]);

    // Toggling a curve hides it, greys its row and changes the picture.
    const view = frame.locator('.ib-view-host').first();
    const before = await view.screenshot();
    await frame.getByRole('checkbox', { name: /Natural spline/ }).uncheck();
    expect((await state(page)).natural).toBe(false);
    await expect(frame.locator('tr[data-row="natural"]')).toHaveClass(/ib-table-dimmed/);
    expect(differingPixels(before, await view.screenshot())).toBeGreaterThan(300);
    expect(problems).toEqual([]);
  });

  test('moving points updates the table: local control, a C¹ Bezier joint, leftover points', async ({ page }) => {
    const frame = await openWidget(page, ID);
    // Dragging P0 chooses it: only the first segment of B-spline, Bezier and Catmull-Rom moves with it.
    await dragHandle(page, 'P0', 30, -40);
    const s = await state(page);
    expect(s.focus).toBe(0);
    let t = await table(page);
    expect([t.natural.local, t.hermite.local, t.bezier.local, t.catmull.local, t.bspline.local]).toEqual(['6 of 6', '2 of 6', '1 of 2', '1 of 4', '1 of 4']);
    expect(t.natural.through).toBe('all 7');
    await expect(frame.locator('.ib-compare-note').first()).toContainText('P0');

    // P2 = 2·P3 − P4 makes P2, P3, P4 equally spaced on a line: the Bezier joint at P3 becomes C¹.
    // From (−2.5, 3.1) to (−3.5, −1.9) by keyboard: Shift+← (−1), 5 × Shift+↓ (−5).
    await page.locator('[data-handle="P2"]').focus();
    await page.keyboard.press('Shift+ArrowLeft');
    for (let i = 0; i < 5; i++) await page.keyboard.press('Shift+ArrowDown');
    const p2 = (await state(page)).points[2];
    expect(p2[0]).toBeCloseTo(-3.5, 9);
    expect(p2[1]).toBeCloseTo(-1.9, 9);
    t = await table(page);
    expect(t.bezier.joints).toBe('C¹');
    expect(t.bspline.local).toBe('3 of 4'); // P2 is in segments 0, 1, 2

    // An eighth point: Bezier draws its complete segments only and says what is left over.
    await frame.getByRole('button', { name: /add point/i }).click();
    expect((await state(page)).points).toHaveLength(8);
    await expect(frame.locator('.ib-compare-note').last()).toContainText('left over');
    t = await table(page);
    expect(t.bezier.local).toMatch(/of 2$/);
    expect(t.bspline.joints).toBe('C² ×4');
    await page.keyboard.press('Delete');
    expect((await state(page)).points).toHaveLength(7);
    await expect(frame.locator('.ib-compare-note').last()).toBeHidden();
  });

  test('the copied link restores points, toggles and the chosen point', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const frame = await openWidget(page, ID);
    await dragHandle(page, 'P5', -40, 30);
    await frame.getByRole('checkbox', { name: /Hermite/ }).uncheck();
    await frame.getByRole('checkbox', { name: 'Convex hull' }).uncheck();
    const before = await state(page);
    const shown = await table(page);
    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('embed=cubic-compare');
    await page.goto(`${link}&test=1`);
    await waitForWidget(page, ID);
    const after = await state(page);
    expect({ ...after, points: [] }).toEqual({ ...before, points: [] });
    after.points.forEach((p, i) => p.forEach((x, j) => expect(x).toBeCloseTo(before.points[i][j], 3)));
    expect(after.focus).toBe(5);
    expect(await table(page)).toEqual(shown);
  });
});
