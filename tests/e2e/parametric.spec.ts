import { expect, test, type Page } from '@playwright/test';
import { differingPixels, dragHandle, openWidget, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

interface ParametricState {
  t: number;
  probe: number[];
  x: string;
  y: string;
  from: string;
  to: string;
  u: number;
}

interface ParametricProbe {
  t: number;
  point: number[];
  explicit: { x: number; upper: number; vertical: boolean };
  implicit: { probe: number[]; f: number; negativeDots: number; dots: number };
  custom: {
    from: number;
    to: number;
    samples: (number | null)[];
    gaps: number;
    drawnSegments: number;
    point: number[];
    errors: Record<string, string>;
    texts: Record<string, string>;
    paramRange: number[];
  };
}

const state = (page: Page) => widgetState<ParametricState>(page, 'parametric');
const probe = (page: Page) => widgetProbe<ParametricProbe>(page, 'parametric');
const SAMPLES = 801;

/** The typed curve's samples must be x(t_k), y(t_k) at t_k evenly over [from, to] (computed here). */
function expectSamples(p: ParametricProbe, x: (t: number) => number, y: (t: number) => number, from: number, to: number): void {
  expect(p.custom.samples).toHaveLength(2 * SAMPLES);
  for (const k of [0, 1, 137, 400, 799, 800]) {
    const t = from + ((to - from) * k) / (SAMPLES - 1);
    expect(p.custom.samples[2 * k], `x at sample ${k}`).toBeCloseTo(x(t), 9);
    expect(p.custom.samples[2 * k + 1], `y at sample ${k}`).toBeCloseTo(y(t), 9);
  }
}

test.describe('parametric widget (embed mode)', () => {
  test.describe.configure({ timeout: 240_000 });

  test('opens clean: the circle in three forms at t = 1, and the slide’s x = cos t, y = sin t typed', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'parametric');
    await expect(frame.locator('.ib-notice')).toBeHidden();
    await expect(page).toHaveScreenshot('parametric-embed.png');
    const p = await probe(page);
    expect(p.point[0]).toBeCloseTo(Math.cos(1), 12);
    expect(p.point[1]).toBeCloseTo(Math.sin(1), 12);
    // Explicit: the upper branch at x = cos 1 is sin 1 (the point lies on it); no vertical tangent here.
    expect(p.explicit.upper).toBeCloseTo(Math.sin(1), 12);
    expect(p.explicit.vertical).toBe(false);
    await expect(frame.locator('[data-cell="slope"]')).toHaveText((-Math.cos(1) / Math.sin(1)).toFixed(2).replace('-', '−'));
    // Implicit: f at the probe point, and the grid points (x, y) = (i, j)/10 shaded as inside are those with
    // x² + y² < 1, counted here in integers (i² + j² < 100; the points on the circle are f = 0, neither side).
    expect(p.implicit.f).toBeCloseTo(0.55 ** 2 + 0.4 ** 2 - 1, 12);
    let inside = 0;
    for (let j = -26; j <= 26; j++) for (let i = -20; i <= 20; i++) if (i * i + j * j < 100) inside++;
    expect(p.implicit.dots).toBe(41 * 53);
    expect(p.implicit.negativeDots).toBe(inside);
    await expect(frame.locator('.ib-parametric-note').nth(1)).toContainText(': inside');
    // The typed curve: the slide's example over [0, 2π], every sample on the unit circle.
    expectSamples(p, Math.cos, Math.sin, 0, 2 * Math.PI);
    expect(p.custom.gaps).toBe(0);
    expect(p.custom.drawnSegments).toBe(SAMPLES - 1);
    expect(p.custom.paramRange).toEqual([0, Number((2 * Math.PI).toFixed(3))].map((v, i) => (i === 0 ? 0 : expect.closeTo(v, 2))));
    expect(problems).toEqual([]);
  });

  test('dragging Q(t) and the probe, the arrow keys, a malformed formula (kept curve) and a preset', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'parametric');
    const views = frame.locator('.ib-view-host');
    const before = await views.nth(2).screenshot();

    // Drag Q(t) down and left: it slides along the circle, t is its angle.
    await dragHandle(page, 'q', -70, 60);
    let s = await state(page);
    let p = await probe(page);
    expect(s.t).toBeGreaterThan(1.5);
    expect(Math.hypot(p.point[0], p.point[1])).toBeCloseTo(1, 9);
    expect(Math.atan2(p.point[1], p.point[0])).toBeCloseTo(s.t > Math.PI ? s.t - 2 * Math.PI : s.t, 9);
    expect(differingPixels(before, await views.nth(2).screenshot())).toBeGreaterThan(200);
    // Arrow keys on Q(t) step t (plain 0.05, Shift 0.5).
    await page.locator('[data-handle="q"]').focus();
    const t0 = (await state(page)).t;
    await page.keyboard.press('ArrowRight');
    expect((await state(page)).t).toBeCloseTo(t0 + 0.05, 9);
    await page.keyboard.press('Shift+ArrowLeft');
    expect((await state(page)).t).toBeCloseTo(t0 - 0.45, 9);

    // The probe point dragged out of the circle: f > 0, "outside".
    await dragHandle(page, 'probe', 80, -60);
    p = await probe(page);
    s = await state(page);
    expect(p.implicit.f).toBeCloseTo(s.probe[0] ** 2 + s.probe[1] ** 2 - 1, 12);
    expect(p.implicit.f).toBeGreaterThan(0);
    await expect(frame.locator('.ib-parametric-note').nth(1)).toContainText(': outside');

    // A malformed formula: the error under its field, the last good curve kept, the state unchanged.
    const xField = frame.getByRole('textbox', { name: 'x of t' });
    await xField.fill('cos(t');
    await expect(frame.locator('.ib-text-field-error').first()).toHaveText('Character 6: a “)” is missing here.');
    await expect(xField).toHaveAttribute('aria-invalid', 'true');
    p = await probe(page);
    expect((await state(page)).x).toBe('cos(t)');
    expectSamples(p, Math.cos, Math.sin, 0, 2 * Math.PI);
    // Hostile names are unknown names, never looked up.
    await xField.fill('constructor(t)');
    await expect(frame.locator('.ib-text-field-error').first()).toContainText('unknown name “constructor”');
    await xField.fill('__proto__');
    await expect(frame.locator('.ib-text-field-error').first()).toContainText('unknown name “__proto__”');
    expect((await state(page)).x).toBe('cos(t)');
    // A good formula is taken at once.
    await xField.fill('2cos(t) - t/10');
    await expect(frame.locator('.ib-text-field-error').first()).toHaveText('');
    expect((await state(page)).x).toBe('2cos(t) - t/10');
    expectSamples(await probe(page), (t) => 2 * Math.cos(t) - t / 10, Math.sin, 0, 2 * Math.PI);
    // An interval the wrong way round keeps the curve too.
    const toField = frame.getByRole('textbox', { name: 'end of the interval of t' });
    await toField.fill('-1');
    await expect(frame.locator('.ib-text-field-error').nth(3)).toHaveText('the end of the interval must be greater than its start.');
    expect((await state(page)).to).toBe('2pi');
    // sqrt of a negative number: not drawn (gaps), the rest is.
    await toField.fill('2pi');
    await frame.getByRole('textbox', { name: 'y of t' }).fill('sqrt(sin(t))');
    p = await probe(page);
    expect(p.custom.gaps).toBeGreaterThan(300);
    expect(p.custom.drawnSegments).toBeLessThan(SAMPLES / 2 + 2);
    await expect(frame.locator('.ib-parametric-status')).toContainText('Not a real number');

    // Presets: Lissajous.
    await frame.getByRole('button', { name: 'Show the Lissajous' }).click();
    s = await state(page);
    expect([s.x, s.y]).toEqual(['1.8sin(3t)', '1.5sin(2t)']);
    await expect(xField).toHaveValue('1.8sin(3t)');
    expectSamples(await probe(page), (t) => 1.8 * Math.sin(3 * t), (t) => 1.5 * Math.sin(2 * t), 0, 2 * Math.PI);
    expect(problems).toEqual([]);
  });

  test('the copied link restores t, the probe and the typed curve; a bad link keeps the default curve', async ({ page, context }) => {
    const problems = watchConsole(page);
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const frame = await openWidget(page, 'parametric', { t: '4', x: 't cos(t)/(3pi)', y: 't sin(t)/(3pi)', to: '6pi', u: '10' });
    await frame.getByRole('textbox', { name: 'start of the interval of t' }).fill('pi');
    const saved = await state(page);
    expect(saved.from).toBe('pi');
    const savedProbe = await probe(page);
    expect(savedProbe.custom.from).toBeCloseTo(Math.PI, 12);
    expect(savedProbe.custom.point[0]).toBeCloseTo((10 * Math.cos(10)) / (3 * Math.PI), 9);
    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('embed=parametric');
    await page.goto(`${link}&test=1`);
    await waitForWidget(page, 'parametric');
    expect(await state(page)).toEqual(saved);
    const restored = await probe(page);
    expect(restored.custom.samples).toEqual(savedProbe.custom.samples);
    expect(restored.point).toEqual(savedProbe.point);

    // A link with a formula outside the language: the default curve and a notice naming the field.
    await openWidget(page, 'parametric', { x: 'alert(1)' });
    await expect(page.locator('.ib-notice')).toContainText('x = “alert(1)”');
    expect((await state(page)).x).toBe('cos(t)');
    expectSamples(await probe(page), Math.cos, Math.sin, 0, 2 * Math.PI);
    expect(problems).toEqual([]);
  });
});
