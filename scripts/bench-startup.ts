/**
 * `npm run bench:startup`: what the first visit costs.
 * - bytes of the first load (the HTML, the script and style it pulls, and the assets the first
 *   scene fetches), raw and gzip-compressed;
 * - time from navigation to the first lit frame in headless Chromium (SwiftShader), beside the
 *   same cube built with three.js (bench/yardsticks/three-startup/: a box, the same colour PNG and DXT1 map
 *   through DDSLoader, MeshLambertMaterial, rendered once when both textures are in). Both pages
 *   are served by one plain static server and loaded alternately, each in a fresh browser
 *   context, RUNS times (default 9); the table gives medians, ranges and the ratio of medians;
 * - the same three.js cube on the lab's own page (its built HTML and CSS, the three.js script in
 *   place of the lab's; written to dist-bench/three-in-lab/ by this script): what the page alone
 *   costs the first picture, which the bare three.js page does not pay;
 * - that cube drawn by three.js in a module Worker on an OffscreenCanvas (bench/yardsticks/three-worker/),
 *   on a page of its own and on the lab's page: whether drawing off the main thread helps.
 * Software rendering: read the times as a baseline to compare against, not as a phone's.
 * BASELINE=<a built dist folder> (another version of the lab, e.g. an older commit's
 * `npx vite build` output) adds that page to each round, so a change is measured against what
 * came before in the same run.
 */
import { spawnSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { chromium, type Browser } from '@playwright/test';
import { chromiumOrExit } from './lib/chromium';
import { CHROMIUM_ARGS } from './lib/preview-server';
import { serveStatic } from './lib/static-server';

const RUNS = Number(process.env.RUNS ?? 9);
const executablePath = await chromiumOrExit();
const median = (xs: readonly number[]): number => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
for (const args of [
  ['vite', 'build', '--logLevel', 'warn'],
  ['vite', 'build', '--config', 'bench/yardsticks/three-startup/vite.config.ts'],
  ['vite', 'build', '--config', 'bench/yardsticks/three-worker/vite.config.ts'],
]) {
  if (spawnSync('npx', args, { stdio: 'inherit' }).status !== 0) throw new Error(`npx ${args.join(' ')} failed`);
}
/**
 * The lab's built page with a yardstick's script (dist-bench/<from>/) in place of its own, the
 * canvas given the size the yardstick's page gives it; its links point back at the lab's files
 * (one folder up). Written to dist-bench/<to>/.
 */
function writeOnLabPage(from: string, to: string): void {
  const yardstick = /<script type="module" crossorigin src="\.\/(assets\/[^"]+\.js)"><\/script>/.exec(
    readFileSync(`dist-bench/${from}/index.html`, 'utf8'),
  );
  const lab = readFileSync('dist/index.html', 'utf8');
  const entry = /<script type="module" crossorigin src="\.\/assets\/[^"]+\.js"><\/script>/;
  if (!yardstick || !entry.test(lab) || !lab.includes('<canvas id="view" '))
    throw new Error('bench:startup: the built pages are not as this script expects (their entry <script> or the canvas).');
  const page = lab
    .replace(entry, `<script type="module" crossorigin src="../${from}/${yardstick[1]}"></script>`)
    .replaceAll('href="./', 'href="../')
    .replace('<canvas id="view" ', '<canvas id="view" width="608" height="456" ');
  mkdirSync(`dist-bench/${to}`, { recursive: true });
  writeFileSync(`dist-bench/${to}/index.html`, page);
}
writeOnLabPage('three-startup', 'three-in-lab');
writeOnLabPage('three-worker', 'three-worker-in-lab');
const YARDSTICKS = ['three-startup', 'three-in-lab', 'three-worker', 'three-worker-in-lab'];
const server = await serveStatic({ '/': 'dist', ...Object.fromEntries(YARDSTICKS.map((name) => [`/${name}/`, `dist-bench/${name}`])) });
const BASELINE = process.env.BASELINE ?? null;
// Served alone at its root, as the lab is (its assets sit under its own folder).
const baselineServer = BASELINE ? await serveStatic({ '/': BASELINE }) : null;
// The lab opens on the Free lab, named in the link (its address alone opens the lesson's first
// step, or where a visitor left off): the view these figures have always been measured on.
const LAB_VIEW = '?step=workbench';
interface FirstFrame {
  /** Milliseconds from navigation to the first lit frame. */
  at: number;
  /** The paths fetched before it. */
  urls: string[];
  /** The page's performance marks, by name. */
  marks: Record<string, number>;
}
/** Milliseconds from navigation to the first lit frame of one fresh load, and the paths it fetched. */
async function firstFrame(browser: Browser, url: string, read: () => number | null | undefined): Promise<FirstFrame> {
  const context = await browser.newContext({ serviceWorkers: 'block' });
  const page = await context.newPage();
  await page.goto(url);
  await page.waitForFunction(read, undefined, { timeout: 60_000 });
  const at = (await page.evaluate(read))!;
  // The lab's milestones (src/app/lesson-app.ts), where it has them.
  const marks = await page.evaluate(() => Object.fromEntries(performance.getEntriesByType('mark').map((m) => [m.name, m.startTime])));
  // The files asked for before the first frame: what the first picture may have waited for.
  const urls = await page.evaluate(
    (at) => [
      location.pathname,
      ...performance
        .getEntriesByType('resource')
        .filter((r) => r.startTime < at)
        .map((r) => new URL(r.name).pathname),
    ],
    at,
  );
  await context.close();
  return { at, urls, marks };
}
const spreadOf = (xs: readonly number[]): string => `${Math.min(...xs).toFixed(0)}–${Math.max(...xs).toFixed(0)}`;
try {
  const browser = await chromium.launch({ executablePath, args: CHROMIUM_ARGS });
  const times: number[] = [];
  const threeTimes: number[] = [];
  /** The other yardsticks' times, by folder. */
  const yardstickTimes: Record<string, number[]> = { 'three-in-lab': [], 'three-worker': [], 'three-worker-in-lab': [] };
  const baselineTimes: number[] = [];
  const milestones: Array<Record<string, number>> = [];
  let loaded: string[] = [];
  let threeLoaded: string[] = [];
  await firstFrame(browser, `${server.url}${LAB_VIEW}`, () => window.normalMapLab?.firstFrameAt); // warm the disk cache for every page
  for (const name of Object.keys(yardstickTimes)) await firstFrame(browser, `${server.url}${name}/`, () => window.firstFrameAt);
  await firstFrame(browser, `${server.url}three-startup/`, () => window.firstFrameAt);
  for (let run = 0; run < RUNS; run++) {
    const ours = await firstFrame(browser, `${server.url}${LAB_VIEW}`, () => window.normalMapLab?.firstFrameAt);
    const three = await firstFrame(browser, `${server.url}three-startup/`, () => window.firstFrameAt);
    times.push(ours.at);
    milestones.push(ours.marks);
    threeTimes.push(three.at);
    for (const [name, list] of Object.entries(yardstickTimes))
      list.push((await firstFrame(browser, `${server.url}${name}/`, () => window.firstFrameAt)).at);
    if (baselineServer)
      baselineTimes.push((await firstFrame(browser, `${baselineServer.url}${LAB_VIEW}`, () => window.normalMapLab?.firstFrameAt)).at);
    loaded = ours.urls;
    threeLoaded = three.urls;
  }
  await browser.close();
  const rows = [...new Set(loaded)]
    .filter((p) => !p.endsWith('.map'))
    .map((path) => {
      const file = `dist${path === '/' ? '/index.html' : path}`;
      const bytes = readFileSync(file);
      return { path, raw: bytes.length, gzip: gzipSync(bytes, { level: 9 }).length };
    });
  const code = rows.filter((r) => /\.(html|js|css|svg)$|\/$/.test(r.path));
  const sum = (list: ReadonlyArray<{ raw: number; gzip: number }>, key: 'raw' | 'gzip'): number => list.reduce((s, r) => s + r[key], 0);
  console.log('\nFirst load (files the page fetched before its first frame)\n');
  console.log('| file | bytes | gzip |\n|---|---:|---:|');
  for (const r of rows) console.log(`| ${r.path} | ${r.raw} | ${r.gzip} |`);
  console.log(`| **code (html, js, css)** | ${sum(code, 'raw')} | ${sum(code, 'gzip')} |`);
  console.log(`| **everything** | ${sum(rows, 'raw')} | ${sum(rows, 'gzip')} |`);
  const threeFile = (p: string): string => `dist-bench${p}`;
  const threeCode = [...new Set(threeLoaded)]
    .filter((p) => /\.(html|js)$|\/$/.test(p))
    .map((p) => readFileSync(threeFile(p.endsWith('/') ? `${p}index.html` : p)));
  console.log(`\nNavigation → first lit frame, ${RUNS} runs each, alternating, one browser\n`);
  console.log('| page | JS + HTML gzip | median ms | range ms |\n|---|---:|---:|---:|');
  console.log(`| Normal Map Lab | ${sum(code, 'gzip')} | ${median(times).toFixed(0)} | ${spreadOf(times)} |`);
  console.log(
    `| three.js cube (bench/yardsticks/three-startup) | ${threeCode.reduce((s, b) => s + gzipSync(b, { level: 9 }).length, 0)} | ${median(threeTimes).toFixed(0)} | ${spreadOf(threeTimes)} |`,
  );
  const rowOf = (label: string, list: readonly number[]): void =>
    console.log(`| ${label} | — | ${median(list).toFixed(0)} | ${spreadOf(list)} |`);
  rowOf("three.js cube on the lab's page (its HTML and CSS)", yardstickTimes['three-in-lab']);
  rowOf('three.js cube drawn in a Worker (bench/yardsticks/three-worker)', yardstickTimes['three-worker']);
  rowOf("three.js cube drawn in a Worker, on the lab's page", yardstickTimes['three-worker-in-lab']);
  if (baselineServer)
    console.log(`| the lab of BASELINE=${BASELINE} | — | ${median(baselineTimes).toFixed(0)} | ${spreadOf(baselineTimes)} |`);
  console.log(`\nRatio of medians, lab / three.js: ${(median(times) / median(threeTimes)).toFixed(2)}×`);
  console.log(
    `Ratio of medians, lab / three.js on the lab's page: ${(median(times) / median(yardstickTimes['three-in-lab'])).toFixed(2)}×`,
  );
  if (baselineServer) console.log(`Ratio of medians, lab / BASELINE: ${(median(times) / median(baselineTimes)).toFixed(2)}×`);
  const js = rows.filter((r) => r.path.endsWith('.js'));
  console.log(
    `First-load JavaScript (the lab's, before its first frame): ${sum(js, 'gzip')} bytes gzip (${(sum(js, 'gzip') / 1024).toFixed(1)} KiB)`,
  );
  const names = ['lab:start', 'lab:context', 'lab:texts', 'lab:programs', 'lab:map', 'first-lit-frame'];
  console.log("\nThe lab's milestones, median ms from navigation\n");
  console.log(`| ${names.join(' | ')} |\n|${names.map(() => '---:').join('|')}|`);
  console.log(
    `| ${names
      .map((n) => {
        const xs = milestones.map((m) => m[n]).filter((x) => x != null);
        return xs.length ? median(xs).toFixed(0) : '—';
      })
      .join(' | ')} |`,
  );
} finally {
  server.stop();
  baselineServer?.stop();
}
