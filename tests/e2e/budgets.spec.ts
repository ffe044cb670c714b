import { expect, test } from '@playwright/test';
import { resolve } from 'node:path';
import { EMBED_JS_BUDGET, measureSizes, PAGE_BUDGET } from '../../bench/page-budget';
import { WIDGETS } from '../../src/widgets/registry';

/**
 * The size budgets of `npm run bench:page`, on the build under test (the web server rebuilds dist/ when
 * stale). Sizes are deterministic; the time budgets stay in the bench (never assert time).
 */
test('the page budgets: JavaScript for each embed ≤ 300 KB gzip, the lecture page before any widget ≤ 350 KB gzip', () => {
  const sizes = measureSizes(resolve('dist'), WIDGETS.map((w) => w.id));
  expect(Object.keys(sizes.embedJs)).toEqual(WIDGETS.map((w) => w.id));
  for (const [id, bytes] of Object.entries(sizes.embedJs)) {
    // A widget's embed includes the app's entry (three.js, KaTeX) and its own chunk on top.
    expect(bytes, id).toBeGreaterThan(sizes.pageParts.js);
    expect(bytes, id).toBeLessThanOrEqual(EMBED_JS_BUDGET);
  }
  expect(sizes.page).toBeLessThanOrEqual(PAGE_BUDGET);
});
