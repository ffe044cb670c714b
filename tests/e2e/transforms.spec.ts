import { expect, test, type Page } from '@playwright/test';
import { dragHandle, openWidget, settle, waitForWidget, watchConsole, widgetProbe, widgetState } from './helpers';

interface TfState {
  kinds: string[];
  t: number[][];
  r: number[][];
  s: number[][];
  order: string;
  sel: number;
}
interface TfObject {
  kind: string;
  drawn: number[][];
  other: number[][];
  visible: boolean;
}
interface TfProbe {
  order: string;
  selected: number;
  objects: TfObject[];
  visibleMeshes: number;
  corner: number[];
  camera: number[];
}
const state = (page: Page) => widgetState<TfState>(page, 'transforms');
const probe = (page: Page) => widgetProbe<TfProbe>(page, 'transforms');
const origin = (M: number[][]) => [M[0][3], M[1][3], M[2][3]];
const RAD = Math.PI / 180;

/** T·R·S or R·T·S for a rotation about z only, written out by hand (row-major, column vectors). */
function placedAboutZ(order: 'TRS' | 'RTS', t: number[], deg: number, s: number[]): number[][] {
  const c = Math.cos(deg * RAD), n = Math.sin(deg * RAD);
  const move = order === 'TRS' ? t : [c * t[0] - n * t[1], n * t[0] + c * t[1], t[2]];
  return [
    [c * s[0], -n * s[1], 0, move[0]],
    [n * s[0], c * s[1], 0, move[1]],
    [0, 0, s[2], move[2]],
    [0, 0, 0, 1],
  ];
}
function expectMatrix(actual: number[][], expected: number[][], digits = 9): void {
  for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) expect(actual[r][c], `[${r}][${c}]`).toBeCloseTo(expected[r][c], digits);
}

test.describe('transforms widget (embed mode)', () => {
  test.setTimeout(180_000);

  test('each object is placed by T·R·S; swapping to R·T·S rotates the translation; the robot hammer preset', async ({ page }) => {
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'transforms');
    // Lecture-ready default: a box, a cylinder and a sphere, translated, rotated and scaled.
    let p = await probe(page);
    expect(p.objects.map((o) => o.kind)).toEqual(['box', 'cylinder', 'sphere']);
    expect(p.visibleMeshes).toBe(3);
    expectMatrix(p.objects[0].drawn, placedAboutZ('TRS', [-2.6, 0.9, 0], 30, [1.8, 0.6, 1]));
    expectMatrix(p.objects[0].other, placedAboutZ('RTS', [-2.6, 0.9, 0], 30, [1.8, 0.6, 1]));
    expectMatrix(p.objects[1].drawn, placedAboutZ('TRS', [0, 1, 0], -20, [0.7, 2, 0.7]));
    await expect(frame.locator('[data-cell="o003"]')).toHaveText('−2.60');
    await expect(frame.locator('[data-cell="m00"]')).toHaveText((1.8 * Math.cos(30 * RAD)).toFixed(2));
    await expect(page).toHaveScreenshot('transforms-embed.png');

    // The order toggle: R·T·S turns the box's translation by 30° about the origin.
    await frame.getByRole('radio', { name: /R\s*T\s*S/ }).check();
    p = await probe(page);
    expect(p.order).toBe('RTS');
    expectMatrix(p.objects[0].drawn, placedAboutZ('RTS', [-2.6, 0.9, 0], 30, [1.8, 0.6, 1]));
    await expect(frame.locator('[data-cell="o003"]')).toHaveText((Math.cos(30 * RAD) * -2.6 - Math.sin(30 * RAD) * 0.9).toFixed(2).replace('-', '−'));
    await expect(frame.locator('.ib-area-caption')).toContainText('Order matters');

    // The preset builds the robot hammer from seven primitives; in T·R·S its hammer head sits on the hammer.
    await frame.getByRole('radio', { name: /T\s*R\s*S/ }).first().check();
    await frame.getByTitle('Build the robot hammer from seven primitives').click();
    p = await probe(page);
    expect(p.objects.map((o) => o.kind)).toEqual(['cylinder', 'sphere', 'box', 'sphere', 'box', 'cylinder', 'box']);
    // By hand: the hammer's joint is 2.2 along the upper arm (−1 rad), its head 1.2 further along −1.9 rad.
    const joint = [2.2 * Math.sin(1), 3.1 + 2.2 * Math.cos(1)];
    const head = [joint[0] + 1.2 * Math.sin(1.9), joint[1] + 1.2 * Math.cos(1.9), 0];
    const drawnHead = origin(p.objects[6].drawn);
    for (let j = 0; j < 3; j++) expect(drawnHead[j]).toBeCloseTo(head[j], 3);
    expect(Math.atan2(p.objects[6].drawn[1][0], p.objects[6].drawn[0][0])).toBeCloseTo(-1.9, 3);
    // In R·T·S the same numbers put the head far off.
    const off = origin(p.objects[6].other);
    expect(Math.hypot(off[0] - head[0], off[1] - head[1])).toBeGreaterThan(2);
    await expect(page).toHaveScreenshot('transforms-hammer.png');
    expect(problems).toEqual([]);
  });

  test('drag a centre and the scale corner, type a rotation, add and remove, the copied link, and disposal', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const problems = watchConsole(page);
    const frame = await openWidget(page, 'transforms');

    // Drag the sphere's centre: it is selected and its matrix's translation is its new t.
    await dragHandle(page, 'object-2', -60, -40);
    let st = await state(page);
    expect(st.sel).toBe(2);
    expect(Math.hypot(st.t[2][0] - 2.6, st.t[2][1] - 0.8, st.t[2][2])).toBeGreaterThan(0.3);
    let p = await probe(page);
    expectMatrix(p.objects[2].drawn, placedAboutZ('TRS', st.t[2], 0, st.s[2]));

    // The hollow corner scales the selected object; the corner stays under the pointer's ray.
    const s0 = st.s[2];
    await dragHandle(page, 'scale', 40, -30);
    st = await state(page);
    expect(Math.hypot(...st.s[2].map((v, j) => v - s0[j]))).toBeGreaterThan(0.2);
    p = await probe(page);
    expectMatrix(p.objects[2].drawn, placedAboutZ('TRS', st.t[2], 0, st.s[2]));
    expect(p.corner).toEqual([0, 1, 2].map((j) => expect.closeTo(st.t[2][j] + st.s[2][j] / 2, 9)));

    // A number field: the box's rotation about z typed as 90°.
    await frame.locator('.ib-tf-row[data-object="0"]').click();
    const rz = frame.getByRole('spinbutton', { name: 'Rotation about z of the selected object, in degrees' });
    await rz.fill('90');
    await rz.press('Enter');
    await rz.blur();
    st = await state(page);
    expect(st.r[0]).toEqual([0, 0, 90]);
    expectMatrix((await probe(page)).objects[0].drawn, placedAboutZ('TRS', [-2.6, 0.9, 0], 90, [1.8, 0.6, 1]));
    // Keyboard on a centre handle: → moves the box by 0.1 in x.
    await page.locator('[data-handle="object-0"]').focus();
    await page.keyboard.press('ArrowRight');
    expect((await state(page)).t[0][0]).toBeCloseTo(-2.5, 9);

    // Add a sphere (selected, drawn), remove the cylinder.
    await frame.getByRole('button', { name: 'Add a sphere' }).click();
    st = await state(page);
    expect([st.kinds, st.sel]).toEqual([['box', 'cylinder', 'sphere', 'sphere'], 3]);
    expect((await probe(page)).visibleMeshes).toBe(4);
    await frame.locator('.ib-tf-row[data-object="1"]').click();
    await frame.getByRole('button', { name: 'Remove the selected object' }).click();
    st = await state(page);
    expect(st.kinds).toEqual(['box', 'sphere', 'sphere']);
    expect((await probe(page)).visibleMeshes).toBe(3);

    await frame.getByRole('radio', { name: /R\s*T\s*S/ }).check();
    await frame.getByRole('button', { name: /^copy( embed)? link$/i }).click();
    const link = await frame.locator('.ib-link-out').inputValue();
    expect(link).toContain('embed=transforms');
    const saved = await state(page);
    const drawn = (await probe(page)).objects.map((o) => o.drawn);
    await page.goto(`${link}&test=1`);
    await waitForWidget(page, 'transforms');
    expect(await state(page)).toEqual(saved);
    (await probe(page)).objects.forEach((o, i) => expectMatrix(o.drawn, drawn[i]));

    await page.evaluate(() => window.__inbetween.host('transforms')!.unmount());
    await settle(page);
    expect(await page.evaluate(() => window.__inbetween.memory())).toEqual({ geometries: 0, textures: 0 });
    expect(problems).toEqual([]);
  });
});
