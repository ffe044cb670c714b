import { expect, type Locator, type Page } from '@playwright/test';
import { PNG } from 'pngjs';

/** The test-mode hook the app installs on window (src/app/main.ts). */
interface InbetweenHook {
  state(id: string): Record<string, unknown> | null;
  /** The widget's test probe (sampled curves, poses), or null. */
  probe(id: string): Record<string, unknown> | null;
  /** Run a widget action (next, prev, reset, play, …); false when it has none. */
  action(id: string, name: string): boolean;
  goto(id: string, target: number): boolean;
  /** How many steps the widget's undo history holds (null: no such widget). */
  undoDepth(id: string): number | null;
  host(id: string): { unmount(): void; mountFromUrl(): void; setState(p: Record<string, unknown>): void; steps(): { current: number; count: number } | null } | null;
  memory(): { geometries: number; textures: number };
  newPrograms(): number;
  frames(): number;
  viewsDrawn(): number;
  renderNow(): void;
  /** Vertex buffers holding NaN or Infinity in any view ("object.attribute[index]"). */
  nonFinite(): string[];
  /** Whether the widget stopped after an error at run time (null: no such widget). */
  failed(id: string): boolean | null;
  /** Any registered widget's state schema, its code loaded without mounting it (null: no such widget). */
  loadSchema(id: string): Promise<Record<string, unknown> | null>;
  /** The lecture's widget ids in order. */
  widgetIds(): string[];
}
declare global {
  interface Window {
    __inbetween: InbetweenHook;
  }
}

/** Collects console errors and warnings and page errors from the moment it is attached. */
export function watchConsole(page: Page): string[] {
  const problems: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') problems.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  return problems;
}

/** Wait until the stage has drawn the latest changes (two animation frames, then a synchronous draw). */
export async function settle(page: Page): Promise<void> {
  await page.evaluate(
    () =>
      new Promise<void>((resolve) => {
        requestAnimationFrame(() => requestAnimationFrame(() => resolve()));
      }),
  );
}

/**
 * The shader programs that the drawn see-through marks of every view (MeshBasicMaterial, transparent, no depth
 * test) were last drawn with: the instanced ones (Dots, handle discs) or the others (discs, halos, pieces).
 * With how many meshes and which geometries.
 */
export function markPrograms(page: Page, instanced: boolean): Promise<{ programs: number; meshes: number; kinds: string[] }> {
  return page.evaluate((instanced) => {
    type Drawn = { isMesh?: boolean; isInstancedMesh?: boolean; geometry: { type: string }; material: { type: string; transparent: boolean; depthTest: boolean } };
    const stage = (window.__inbetween as unknown as { stage: { renderer: { properties: { get(m: object): { currentProgram?: object } } }; eachView(f: (v: { scene: { traverse(f: (o: Drawn) => void): void } }) => void): void } }).stage;
    const programs = new Set<object>();
    const kinds = new Set<string>();
    let meshes = 0;
    stage.eachView((v) =>
      v.scene.traverse((o) => {
        const m = o.material;
        if (!o.isMesh || !!o.isInstancedMesh !== instanced || m.type !== 'MeshBasicMaterial' || !m.transparent || m.depthTest) return;
        const program = stage.renderer.properties.get(m).currentProgram;
        if (!program) return;
        programs.add(program);
        kinds.add(o.geometry.type);
        meshes++;
      }),
    );
    return { programs: programs.size, meshes, kinds: [...kinds].sort() };
  }, instanced);
}

/** URL of a widget alone (embed mode) in test mode, with extra parameters. */
export function embedUrl(id: string, params: Record<string, string> = {}): string {
  const q = new URLSearchParams({ embed: id, test: '1', ...params });
  return `./?${q.toString()}`;
}

/** Open a widget in embed mode and wait until it is mounted, typeset and drawn. */
export async function openWidget(page: Page, id: string, params: Record<string, string> = {}): Promise<Locator> {
  await page.goto(embedUrl(id, params));
  return waitForWidget(page, id);
}

export async function waitForWidget(page: Page, id: string): Promise<Locator> {
  const frame = page.locator(`[data-widget="${id}"]`);
  // A widget on the lecture page mounts as it comes near; under load that can take several seconds.
  await expect(frame.locator('.ib-view-host').first()).toBeVisible({ timeout: 30_000 });
  await page.waitForFunction((wid) => window.__inbetween?.state(wid) != null, id);
  await page.evaluate(() => document.fonts.ready.then(() => undefined));
  await page.waitForFunction(() => window.__inbetween.viewsDrawn() > 0);
  await settle(page);
  return frame;
}

/** Widgets' state schemas (as JSON: field kinds, defaults, limits), their code loaded in `page` without mounting. */
export function widgetSchemas<F = { kind: string; default: unknown }>(page: Page, ids: readonly string[]): Promise<Record<string, Record<string, F>>> {
  return page.evaluate(async (list) => {
    const all = await Promise.all(list.map(async (wid) => [wid, JSON.parse(JSON.stringify(await window.__inbetween.loadSchema(wid)))] as const));
    return Object.fromEntries(all);
  }, ids);
}

/** The widget's state as the app sees it. */
export function widgetState<T = Record<string, unknown>>(page: Page, id: string): Promise<T> {
  return page.evaluate((wid) => window.__inbetween.state(wid), id) as Promise<T>;
}

/** The widget's test probe (what it draws, as numbers: sampled curves, poses). */
export function widgetProbe<T = Record<string, unknown>>(page: Page, id: string): Promise<T> {
  return page.evaluate((wid) => window.__inbetween.probe(wid), id) as Promise<T>;
}

/** Drag a handle by its DOM proxy with the mouse, by (dx, dy) CSS px, in several moves. */
export async function dragHandle(page: Page, name: string, dx: number, dy: number, steps = 8): Promise<void> {
  const proxy = page.locator(`[data-handle="${name}"]`).first();
  const box = await proxy.boundingBox();
  if (!box) throw new Error(`handle ${name} is not on screen`);
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps });
  await page.mouse.up();
  await settle(page);
}

/** Number of pixels that differ (any channel by more than `tolerance`) between two PNG screenshots. */
export function differingPixels(a: Buffer, b: Buffer, tolerance = 24): number {
  const pa = PNG.sync.read(a);
  const pb = PNG.sync.read(b);
  if (pa.width !== pb.width || pa.height !== pb.height) return Math.max(pa.width * pa.height, pb.width * pb.height);
  let n = 0;
  for (let i = 0; i < pa.data.length; i += 4) {
    if (
      Math.abs(pa.data[i] - pb.data[i]) > tolerance ||
      Math.abs(pa.data[i + 1] - pb.data[i + 1]) > tolerance ||
      Math.abs(pa.data[i + 2] - pb.data[i + 2]) > tolerance
    ) {
      n++;
    }
  }
  return n;
}

/** Number of "ink" pixels (dark, like the curve) in a PNG screenshot. */
export function darkPixels(png: Buffer, threshold = 90): number {
  const p = PNG.sync.read(png);
  let n = 0;
  for (let i = 0; i < p.data.length; i += 4) {
    if (p.data[i] < threshold && p.data[i + 1] < threshold && p.data[i + 2] < threshold) n++;
  }
  return n;
}

/** Record every text the live region is given (a MutationObserver): what a screen reader would be told. */
export async function recordLive(page: Page): Promise<void> {
  await page.evaluate(() => {
    const live = document.querySelector('.ib-live')!;
    const said: string[] = [];
    (window as unknown as { __said: string[] }).__said = said;
    new MutationObserver(() => {
      if (live.textContent) said.push(live.textContent);
    }).observe(live, { childList: true, characterData: true, subtree: true });
  });
}
export const said = (page: Page) => page.evaluate(() => [...(window as unknown as { __said: string[] }).__said]);

/** Key presses on the focused element, all within one task (a held key's repeats, faster than any debounce). */
export async function pressHeld(page: Page, key: string, times: number): Promise<void> {
  await page.evaluate(
    ([k, n]) => {
      const el = document.activeElement!;
      for (let i = 0; i < n; i++) el.dispatchEvent(new KeyboardEvent('keydown', { key: k, bubbles: true, cancelable: true, repeat: i > 0 }));
    },
    [key, times] as const,
  );
}
