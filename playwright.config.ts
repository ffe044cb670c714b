import { defineConfig } from '@playwright/test';
import { existsSync } from 'node:fs';

/**
 * End-to-end tests in headless Chromium against the built app (`vite preview`), started by Playwright.
 * Browser: $CHROMIUM_PATH, else Debian's /usr/bin/chromium, else Playwright's own (after
 * `npx playwright install chromium`). SwiftShader gives WebGL2 without a GPU, deterministically.
 */
const systemChromium = process.env.CHROMIUM_PATH || (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined);
// PW_PORT lets several checkouts (git worktrees) run their e2e tests side by side.
const PORT = Number(process.env.PW_PORT ?? 4173);

export default defineConfig({
  testDir: 'tests/e2e',
  timeout: 60_000,
  expect: { timeout: 10_000, toHaveScreenshot: { maxDiffPixelRatio: 0.002, threshold: 0.2, animations: 'disabled', caret: 'hide' } },
  fullyParallel: true,
  workers: 2,
  retries: 0,
  forbidOnly: true,
  reporter: [['list']],
  snapshotPathTemplate: '{testDir}/__screenshots__/{testFilePath}/{arg}{ext}',
  use: {
    baseURL: `http://127.0.0.1:${PORT}/`,
    viewport: { width: 1280, height: 720 },
    deviceScaleFactor: 1,
    colorScheme: 'light',
    reducedMotion: 'reduce',
    // One browser context and page per worker (experimental in Playwright 1.65, meant for component tests:
    // it trades per-test isolation for speed), reset by Playwright between tests (storage and cache of the
    // visited origins cleared, routes, bindings and init scripts removed, viewport and emulation re-applied,
    // the page navigated to about:blank; a test.use() with another deviceScaleFactor gets a fresh context).
    // A new context and page cost ~1 s a test here and the first load in it 0.5 s more (a new renderer
    // process): 111 tests went from 684 s to 640 s of wall time, from 1342 s to 1250 s of test time.
    // So a test must not rely on state the reset keeps: granted permissions, window.name, history.
    reuseContext: true,
    launchOptions: {
      executablePath: systemChromium,
      args: [
        '--use-angle=swiftshader',
        '--enable-unsafe-swiftshader',
        '--no-sandbox',
        '--disable-background-networking',
        '--disable-component-update',
        '--font-render-hinting=none',
        // Debian's chromium wrapper adds --enable-gpu-rasterization; Chromium leaves it off with SwiftShader,
        // where it rasterises the page's text and SVG through the software GPU. Off, the same screenshots,
        // 15–25 % less CPU per page load (measured), so a shorter suite on two cores.
        '--disable-gpu-rasterization',
      ],
    },
  },
  webServer: {
    // The tests run against the production build; (re)build first when it is missing or stale.
    command: `node scripts/ensure-build.mjs && exec npx vite preview --host 127.0.0.1 --port ${PORT} --strictPort`,
    url: `http://127.0.0.1:${PORT}/`,
    reuseExistingServer: !process.env.CI,
    timeout: 120_000,
  },
});
