import { expect, test, type Page } from '@playwright/test';
import { dragHandle, openWidget, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

interface TransportState {
  points: number[][];
  closed: boolean;
  n: number;
  phi: number;
  step: number;
}
interface TransportProbe {
  step: number;
  position: number;
  part: { kind: string; i?: number };
  highlighted: number[];
  tangents: number[][];
  normals: number[][];
  v0: number[];
  thetas: number[];
  axes: (number[] | null)[];
}
const probe = (page: Page) => widgetProbe<TransportProbe>(page, 'parallel-transport');
const dot = (a: number[], b: number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: number[], b: number[]) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a: number[]) => Math.hypot(...a);

/** The slide's algorithm, written here again with a rotation matrix, on the widget's tangents and V⃗₀. */
function slide(T: number[][], v0: number[]): number[][] {
  const V = [v0];
  for (let i = 0; i + 1 < T.length; i++) {
    const B = cross(T[i], T[i + 1]);
    if (norm(B) <= 1e-9) {
      V.push(V[i]);
      continue;
    }
    const [x, y, z] = B.map((c) => c / norm(B));
    const th = Math.acos(Math.min(1, Math.max(-1, dot(T[i], T[i + 1]))));
    const c = Math.cos(th), s = Math.sin(th), C = 1 - c;
    const R = [
      [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
      [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
      [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
    ];
    V.push(R.map((row) => dot(row, V[i])));
  }
  return V;
}

test.describe('parallel-transport widget (embed mode)', () => {
  test.describe.configure({ timeout: 90_000 });

  test('opens clean, matches its screenshot, and N steps the slide\'s algorithm line by line with the slide\'s numbers', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'parallel-transport');
    await expect(frame.locator('.ib-notice')).toBeHidden();
    await expect(page).toHaveScreenshot('parallel-transport-embed.png');
    const p0 = await probe(page);
    expect(p0.tangents).toHaveLength(13); // N = 12 steps: 13 samples
    expect(p0.highlighted).toEqual([0]); // INPUT
    // The transported normals are the slide's, computed independently here.
    const ref = slide(p0.tangents, p0.v0);
    p0.normals.forEach((v, i) => v.forEach((x, j) => expect(x).toBeCloseTo(ref[i][j], 12)));
    p0.normals.forEach((v, i) => expect(Math.abs(dot(v, p0.tangents[i]))).toBeLessThan(1e-12)); // V⃗ᵢ ⊥ T̂ᵢ

    // Keys N / P step (the shortcut table); the pseudo-code follows.
    await frame.locator('.ib-area-caption').click();
    await page.keyboard.press('n');
    let p = await probe(page);
    expect(p.part).toEqual({ kind: 'cross', i: 0 });
    expect(p.highlighted).toEqual([1, 2]);
    await expect(frame.locator('.ib-pseudo [aria-current="step"]')).toHaveCount(2);
    await page.keyboard.press('n');
    p = await probe(page);
    expect(p.highlighted).toEqual([5, 6, 7]); // else: B̂ ← B⃗/‖B⃗‖, θ ← arccos(T̂₀ · T̂₁)
    await expect(frame.locator('[data-cell="theta"]')).toHaveText(((p.thetas[0] * 180) / Math.PI).toFixed(2));
    await page.keyboard.press('n');
    p = await probe(page);
    expect(p.highlighted).toEqual([8]); // V⃗₁ ← R(B̂, θ) V⃗₀
    await expect(frame.locator('.ib-steps-counter')).toHaveText('Step 4 of 38');
    await page.keyboard.press('p');
    expect((await widgetState<TransportState>(page, 'parallel-transport')).step).toBe(2);
    await page.evaluate(() => window.__inbetween.goto('parallel-transport', 37));
    expect((await probe(page)).highlighted).toEqual([10, 11]); // end for, OUTPUT
    expect(problems).toEqual([]);
  });

  test('dragging V⃗₀ around T̂₀, a straight piece (‖B⃗‖ = 0), changing N; the link keeps it', async ({ page }) => {
    const problems = watchConsole(page);
    await openWidget(page, 'parallel-transport');
    const p0 = await probe(page);
    await dragHandle(page, 'v0', 60, 30);
    const s1 = await widgetState<TransportState>(page, 'parallel-transport');
    expect(Math.abs(s1.phi)).toBeGreaterThan(5);
    const p1 = await probe(page);
    expect(Math.abs(dot(p1.v0, p1.tangents[0]))).toBeLessThan(1e-12); // still ⊥ T̂₀, still unit
    expect(norm(p1.v0)).toBeCloseTo(1, 12);
    // Turning V⃗₀ by φ turns every transported V⃗ᵢ by φ about T̂ᵢ: the angle between V⃗ᵢ and its old self is |φ|.
    const phi = (Math.abs(s1.phi) * Math.PI) / 180;
    p1.normals.forEach((v, i) => expect(Math.acos(Math.min(1, dot(v, p0.normals[i])))).toBeCloseTo(phi, 9));
    // Arrow keys turn it by 5° (Shift 15°).
    await page.locator('[data-handle="v0"]').focus();
    await page.keyboard.press('ArrowRight');
    expect((await widgetState<TransportState>(page, 'parallel-transport')).phi).toBeCloseTo(s1.phi + 5, 6);

    // On the straight piece the tangent does not turn: the |B⃗| = 0 branch keeps V⃗.
    await page.locator('[data-preset="straight"]').click();
    await page.locator('input[aria-label^="N, the number of steps"]').fill('10');
    await page.locator('input[aria-label^="N, the number of steps"]').press('Enter');
    const p2 = await probe(page);
    expect(p2.tangents).toHaveLength(11);
    // Samples 4…6 lie on u ∈ [2, 3], the straight segment: steps 4 and 5 have no axis.
    expect(p2.axes[4]).toBeNull();
    expect(p2.axes[5]).toBeNull();
    expect(p2.normals[5]).toEqual(p2.normals[4]);
    await page.evaluate(() => window.__inbetween.goto('parallel-transport', 3 * 4 + 2));
    expect((await probe(page)).highlighted).toEqual([3, 4]); // if ‖B⃗‖ = 0 then V⃗ᵢ₊₁ ← V⃗ᵢ
    await expect(page.locator('.ib-steps-counter')).toHaveText('Step 15 of 32');

    const state = await widgetState<TransportState>(page, 'parallel-transport');
    await expect.poll(() => new URL(page.url()).searchParams.get('step')).toBe('14');
    await page.reload();
    await waitForWidget(page, 'parallel-transport');
    expect(await widgetState<TransportState>(page, 'parallel-transport')).toEqual(state);
    expect(problems).toEqual([]);
  });
});
