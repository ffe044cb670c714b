import type { FullResult, Reporter, TestCase, TestResult, TestStep } from '@playwright/test/reporter';
import { writeFileSync } from 'node:fs';

/**
 * Where the e2e suite's time goes: `npx playwright test --reporter=dot,./tests/e2e/timing-reporter.ts`
 * writes (to $E2E_TIMING_OUT, default e2e-timing.txt) the total time of every top-level step by its call
 * site (file:line and the step's title: a page load, an expect, an evaluate), and every test's duration,
 * largest first. For work on the suite's length; not part of `npm test`.
 */
export default class TimingReporter implements Reporter {
  private readonly bySite = new Map<string, { ms: number; n: number }>();
  private readonly tests: Array<{ name: string; ms: number }> = [];

  onStepEnd(_test: TestCase, _result: TestResult, step: TestStep): void {
    if (step.parent) return; // a nested step's time is inside its parent's
    const site = step.location ? `${step.location.file.split('/').pop()}:${step.location.line}` : '?';
    const key = `${site} ${step.category}:${step.title.slice(0, 50).replace(/\s+/g, ' ')}`;
    const row = this.bySite.get(key) ?? { ms: 0, n: 0 };
    row.ms += step.duration;
    row.n++;
    this.bySite.set(key, row);
  }

  onTestEnd(test: TestCase, result: TestResult): void {
    this.tests.push({ name: `${test.location.file.split('/').pop()} | ${test.title.slice(0, 70)}`, ms: result.duration });
  }

  onEnd(result: FullResult): void {
    const s = (ms: number) => (ms / 1000).toFixed(1).padStart(7);
    const sites = [...this.bySite].sort((a, b) => b[1].ms - a[1].ms).map(([k, r]) => `${s(r.ms)} s ${String(r.n).padStart(5)}×  ${k}`);
    const tests = this.tests.sort((a, b) => b.ms - a.ms).map((t) => `${s(t.ms)} s  ${t.name}`);
    const total = this.tests.reduce((sum, t) => sum + t.ms, 0);
    const text = [`wall ${s(result.duration)} s, test time ${s(total)} s`, '--- top-level steps by call site', ...sites, '--- tests', ...tests].join('\n');
    writeFileSync(process.env.E2E_TIMING_OUT ?? 'e2e-timing.txt', `${text}\n`);
  }
}
