import { expect, test } from '@playwright/test';
import { resolve } from 'node:path';
import { EMBED_JS_BUDGET, measureSizes, PAGE_BUDGET, readManifest } from '../../bench/page-budget';
import { WIDGETS } from '../../src/widgets/registry';

/**
 * The size budgets of `npm run bench:page`, on the build under test (the web server rebuilds dist/ when
 * stale). Sizes are deterministic; the time budgets stay in the bench (never assert time).
 */
test('the page budgets: JavaScript for each embed ≤ 220 KB gzip, the lecture page before any widget ≤ 200 KB gzip; KaTeX only on demand', () => {
  const sizes = measureSizes(resolve('dist'), WIDGETS.map((w) => w.id));
  expect(Object.keys(sizes.embedJs)).toEqual(WIDGETS.map((w) => w.id));
  for (const [id, bytes] of Object.entries(sizes.embedJs)) {
    // A widget's embed includes the app's entry (three.js, the app) and its own chunk on top.
    expect(bytes, id).toBeGreaterThan(sizes.pageParts.js);
    expect(bytes, id).toBeLessThanOrEqual(EMBED_JS_BUDGET);
  }
  expect(sizes.page).toBeLessThanOrEqual(PAGE_BUDGET);
  // KaTeX is no page's static import: it loads only for a formula the build did not typeset (src/ui/tex.ts).
  const manifest = readManifest(resolve('dist'));
  const katex = Object.keys(manifest).filter((k) => /node_modules\/katex\/.*\.(ts|js)$/.test(k));
  expect(katex.length).toBeGreaterThan(0);
  for (const [key, chunk] of Object.entries(manifest)) for (const k of katex) expect(chunk.imports ?? [], `${key} imports KaTeX`).not.toContain(k);
  expect(manifest['index.html'].dynamicImports ?? []).toEqual(expect.arrayContaining(katex));
});
