import { defineConfig } from '@playwright/test';
import { findChromium } from './scripts/lib/chromium';

const executablePath: string | undefined = (await findChromium()) ?? undefined;
// LAB_PORT lets two checkouts run their browser tests side by side.
const port = Number(process.env.LAB_PORT ?? 4173);

export default defineConfig({
  testDir: 'tests/e2e',
  // SwiftShader renders on the CPU: one worker per core keeps frames quick and timings sane.
  workers: 2,
  fullyParallel: true,
  timeout: 60_000,
  expect: { timeout: 15_000, toHaveScreenshot: { maxDiffPixelRatio: 0.01, threshold: 0.1 } },
  snapshotPathTemplate: '{testDir}/__screenshots__/{testFilePath}/{arg}{ext}',
  reporter: [['list'], ['json', { outputFile: 'test-results/e2e.json' }]],
  use: {
    baseURL: `http://127.0.0.1:${port}/`,
    viewport: { width: 1100, height: 800 },
    deviceScaleFactor: 1,
    // The built site registers a service worker; only the offline test lets it run, so that
    // every other test sees the network (and page.route) as it is.
    serviceWorkers: 'block',
    launchOptions: {
      executablePath,
      args: [
        '--use-angle=swiftshader',
        '--enable-unsafe-swiftshader',
        '--disable-background-networking',
        '--disable-component-update',
        '--no-first-run',
      ],
    },
  },
  webServer: {
    command: `npx vite build --logLevel warn && npx vite preview --port ${port} --strictPort --host 127.0.0.1`,
    url: `http://127.0.0.1:${port}/`,
    reuseExistingServer: !process.env.CI,
    timeout: 120_000,
  },
});
