/**
 * `npm run bench:first-visit`: what a student's first visit to the lesson's address downloads,
 * counted by the server (every byte it sends, the service worker's fetches included), in a fresh
 * headless Chromium with service workers allowed:
 * - to the first lit frame: the document and the files whose responses ended before the page's
 *   first frame (its resource timing, the page's own clock);
 * - once the page is quiet: the service worker installed and in control, nothing sent for QUIET_MS;
 * - for the whole lesson offline: after "Make the whole lesson available offline" has finished.
 * One plain static server (no compression, no cache headers: each file fetched is sent whole; a
 * host that compresses or answers revalidations with 304 sends less). BASELINE=<a built dist
 * folder> measures that build's first visit too (its quiet page; it has no whole-lesson button).
 * RUNS (default 3) fresh visits each; the table gives medians, and the range where runs differ
 * (on a loaded machine the first frame can come after the page's few-second net, and the error
 * pictures that wait for it are then counted before it). VIEW=<a query>, e.g. VIEW='?step=workbench', visits that link instead of the bare address (the
 * same link for BASELINE). NML_SKIP_BUILD=1 measures the dist/ already there.
 */
import { spawnSync } from 'node:child_process';
import { chromium, type Browser } from '@playwright/test';
import { chromiumOrExit } from './lib/chromium';
import { CHROMIUM_ARGS } from './lib/preview-server';
import { serveStatic } from './lib/static-server';

const QUIET_MS = 3000;
const VIEW = process.env.VIEW ?? '';
const RUNS = Number(process.env.RUNS ?? 3);
const executablePath = await chromiumOrExit();
if (process.env.NML_SKIP_BUILD !== '1' && spawnSync('npx', ['vite', 'build', '--logLevel', 'warn'], { stdio: 'inherit' }).status !== 0)
  throw new Error('vite build failed');

const KiB = (bytes: number) => `${(bytes / 1024).toFixed(0)} KiB`;
const MiB = (bytes: number) => `${(bytes / 1024 / 1024).toFixed(2)} MiB`;

interface Visit {
  step: string;
  toFirstFrame: number;
  quiet: number;
  files: number;
  whole: number | null;
  shown: string | null;
}

/** One first visit to `folder`'s lesson address; the bytes sent at each milestone, and the files. */
async function firstVisit(browser: Browser, folder: string, { wholeLesson }: { wholeLesson: boolean }): Promise<Visit> {
  const served: Array<{ path: string; bytes: number }> = [];
  const server = await serveStatic({ '/': folder }, { onServed: (path, bytes) => served.push({ path, bytes }) });
  const context = await browser.newContext({ serviceWorkers: 'allow', viewport: { width: 1100, height: 800 } });
  try {
    const page = await context.newPage();
    await page.goto(`${server.url}${VIEW}`);
    await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null, undefined, { timeout: 60_000 });
    // What came before the first frame, by the page's own clock: the document and every file whose response ended before it.
    const beforeFrame = await page.evaluate(() => [
      new URL(location.href).pathname,
      ...performance
        .getEntriesByType('resource')
        .filter((entry) => (entry as PerformanceResourceTiming).responseEnd <= window.normalMapLab!.firstFrameAt!)
        .map((entry) => new URL(entry.name).pathname),
    ]);
    const step = await page.evaluate(() => window.normalMapLab!.lesson.currentStep().id);
    await page.evaluate(async () => {
      await navigator.serviceWorker.ready;
      if (!navigator.serviceWorker.controller)
        await new Promise((resolve) =>
          navigator.serviceWorker.addEventListener('controllerchange', () => resolve(undefined), { once: true }),
        );
    });
    // This build's offline control, where it has one, shows once the worker has kept what the page fetched before it.
    if (wholeLesson) await page.locator('#offline').waitFor({ state: 'visible', timeout: 60_000 });
    const quiet = async () => {
      for (let count = -1; count !== served.length;) {
        count = served.length;
        await page.waitForTimeout(QUIET_MS);
      }
    };
    await quiet();
    const sum = (list: ReadonlyArray<{ bytes: number }>) => list.reduce((total, file) => total + file.bytes, 0);
    const firstServed = (path: string) => served.find((file) => file.path === path) ?? { bytes: 0 };
    const result: Visit = {
      step,
      toFirstFrame: sum([...new Set(beforeFrame)].map(firstServed)),
      quiet: sum(served),
      files: served.length,
      whole: null,
      shown: null,
    };
    if (wholeLesson) {
      result.shown = await page.locator('#offline-all').textContent();
      await page.locator('#offline-all').click();
      await page
        .locator('#offline-status')
        .filter({ hasText: /whole lesson is on this device/ })
        .waitFor({ timeout: 300_000 });
      await quiet();
      result.whole = sum(served);
    }
    return result;
  } finally {
    await context.close();
    server.stop();
  }
}

/** The median of each figure over RUNS visits, with its range where the runs differ. */
async function visits(browser: Browser, folder: string, options: { wholeLesson: boolean }) {
  const runs: Visit[] = [];
  for (let run = 0; run < RUNS; run++) runs.push(await firstVisit(browser, folder, options));
  const figure = (key: 'toFirstFrame' | 'quiet' | 'whole', unit: (bytes: number) => string) => {
    const values = runs.map((r) => r[key]);
    if (values.some((value) => value === null)) return '—';
    const known = (values as number[]).sort((a, b) => a - b);
    const median = known[Math.floor(known.length / 2)];
    const range = known[0] === known.at(-1) ? '' : `, ${unit(known[0])}–${unit(known.at(-1)!)}`;
    return `${unit(median)} (${median} B${range})`;
  };
  return {
    step: runs[0].step,
    shown: runs[0].shown,
    toFirstFrame: figure('toFirstFrame', KiB),
    quiet: figure('quiet', MiB),
    whole: figure('whole', MiB),
  };
}

const browser = await chromium.launch({ executablePath, args: CHROMIUM_ARGS });
try {
  const ours = await visits(browser, 'dist', { wholeLesson: true });
  const baseline = process.env.BASELINE ? await visits(browser, process.env.BASELINE, { wholeLesson: false }) : null;
  console.log(
    `\nA first visit to ${VIEW ? `the link ${VIEW}` : "the lesson's address"} (bytes sent by the server, no compression; median of ${RUNS})\n`,
  );
  console.log('| build | opens | to the first lit frame | once the page is quiet | the whole lesson offline |\n|---|---|---:|---:|---:|');
  console.log(`| this one | ${ours.step} | ${ours.toFirstFrame} | ${ours.quiet} | ${ours.whole} |`);
  if (baseline) console.log(`| BASELINE=${process.env.BASELINE} | ${baseline.step} | ${baseline.toFirstFrame} | ${baseline.quiet} | — |`);
  console.log(`\nThe button said: ${ours.shown}`);
} finally {
  await browser.close();
}
