/**
 * The page-weight budgets of issue 13, computed from the production build (dist/ and Vite's manifest,
 * dist/.vite/manifest.json): what a browser must download before it can draw. Sizes are gzip (zlib level 9,
 * as a static server would send them) and deterministic for a build, so the e2e suite checks them
 * (tests/e2e/budgets.spec.ts) while `npm run bench:page` (bench/page.ts) adds the timings.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';

export const KB = 1024;
/**
 * JavaScript for one embed (the app's entry, its static imports, the widget's chunk and its imports, its
 * typeset formulas; issue 32: 300 → 220 KB once formulas were typeset at build time and KaTeX left the embed).
 */
export const EMBED_JS_BUDGET = 220 * KB;
/** The lecture page before any widget loads: the HTML, the entry's JavaScript (static imports) and the CSS. */
export const PAGE_BUDGET = 200 * KB;
/** First drawn frame of an embed, ms after navigation start (issue 32: 1.5 → 1.0 s). */
export const EMBED_FRAME_BUDGET_MS = 1000;
/** First drawn frame of the lecture page's first widget, ms after navigation start. */
export const PAGE_FRAME_BUDGET_MS = 2000;
/** The longest main-thread task while the lecture page is scrolled through (RAIL's response budget). */
export const SCROLL_TASK_BUDGET_MS = 100;

interface ManifestChunk {
  readonly file: string;
  readonly src?: string;
  readonly isEntry?: boolean;
  readonly imports?: readonly string[];
  readonly dynamicImports?: readonly string[];
  readonly css?: readonly string[];
}
type Manifest = Record<string, ManifestChunk>;

export function readManifest(dist: string): Manifest {
  return JSON.parse(readFileSync(join(dist, '.vite', 'manifest.json'), 'utf8')) as Manifest;
}

const gzipCache = new Map<string, number>();
/** A built file's gzip size in bytes. */
export function gzipSize(dist: string, file: string): number {
  const path = join(dist, file);
  let n = gzipCache.get(path);
  if (n === undefined) {
    n = gzipSync(readFileSync(path), { level: 9 }).length;
    gzipCache.set(path, n);
  }
  return n;
}

/** A chunk and everything it imports statically (what loads with it), as manifest keys. */
function closure(manifest: Manifest, key: string, into = new Set<string>()): Set<string> {
  if (into.has(key)) return into;
  const chunk = manifest[key];
  if (!chunk) throw new Error(`the build has no chunk ${key}`);
  into.add(key);
  for (const k of chunk.imports ?? []) closure(manifest, k, into);
  return into;
}

export interface SizeReport {
  /** gzip bytes of the JavaScript one embed of each widget loads, by widget id. */
  readonly embedJs: Record<string, number>;
  /** gzip bytes of the lecture page before any widget's chunk loads. */
  readonly page: number;
  readonly pageParts: { readonly html: number; readonly js: number; readonly css: number };
}

/** The sizes of the build in `dist` for the given widget ids (their modules are src/widgets/<id>/index.ts). */
export function measureSizes(dist: string, ids: readonly string[]): SizeReport {
  const manifest = readManifest(dist);
  const entry = closure(manifest, 'index.html');
  const js = (keys: Iterable<string>) => [...keys].reduce((sum, k) => sum + gzipSize(dist, manifest[k].file), 0);
  const embedJs: Record<string, number> = {};
  for (const id of ids) {
    const keys = closure(manifest, `src/widgets/${id}/index.ts`, new Set(entry));
    // Its formulas as the build typeset them load with it (src/widgets/registry.ts).
    const typeset = `virtual:typeset/${id}`;
    if (manifest[typeset]) closure(manifest, typeset, keys);
    embedJs[id] = js(keys);
  }
  const css = [...entry].flatMap((k) => manifest[k].css ?? []).reduce((sum, f) => sum + gzipSize(dist, f), 0);
  const html = gzipSize(dist, 'index.html');
  const entryJs = js(entry);
  return { embedJs, page: html + entryJs + css, pageParts: { html, js: entryJs, css } };
}
