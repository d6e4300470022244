/**
 * `npm run bench:startup`: what the first visit costs.
 * - bytes of the first load (the HTML, the script and style it pulls, and the assets the first
 *   scene fetches), raw and gzip-compressed;
 * - time from navigation to the first lit frame in headless Chromium (SwiftShader), 5 runs.
 * Software rendering: read the times as a baseline to compare against, not as a phone's.
 */
import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { chromium } from '@playwright/test';
import { CHROMIUM_HELP, findChromium } from './chromium.mjs';
import { CHROMIUM_ARGS, startPreview } from './preview-server.mjs';

const RUNS = Number(process.env.RUNS ?? 5);
const executablePath = await findChromium();
if (!executablePath) {
  console.error(CHROMIUM_HELP);
  process.exit(1);
}
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const server = await startPreview();
try {
  const browser = await chromium.launch({ executablePath, args: CHROMIUM_ARGS });
  const times = [];
  let loaded = [];
  for (let run = 0; run < RUNS; run++) {
    const context = await browser.newContext();
    const page = await context.newPage();
    const urls = [];
    page.on('requestfinished', (request) => urls.push(new URL(request.url()).pathname));
    await page.goto(server.url);
    await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
    times.push(await page.evaluate(() => window.normalMapLab.firstFrameAt));
    loaded = urls;
    await context.close();
  }
  await browser.close();
  const rows = [...new Set(loaded)].filter((p) => !p.endsWith('.map')).map((path) => {
    const file = `dist${path === '/' ? '/index.html' : path}`;
    const bytes = readFileSync(file);
    return { path, raw: bytes.length, gzip: gzipSync(bytes, { level: 9 }).length };
  });
  const code = rows.filter((r) => /\.(html|js|css|svg)$|\/$/.test(r.path));
  const sum = (list, key) => list.reduce((s, r) => s + r[key], 0);
  console.log('\nFirst load (files the page fetched before its first frame)\n');
  console.log('| file | bytes | gzip |\n|---|---:|---:|');
  for (const r of rows) console.log(`| ${r.path} | ${r.raw} | ${r.gzip} |`);
  console.log(`| **code (html, js, css)** | ${sum(code, 'raw')} | ${sum(code, 'gzip')} |`);
  console.log(`| **everything** | ${sum(rows, 'raw')} | ${sum(rows, 'gzip')} |`);
  const spread = `${Math.min(...times).toFixed(0)}–${Math.max(...times).toFixed(0)}`;
  console.log(`\nNavigation → first lit frame, ${RUNS} runs: median ${median(times).toFixed(0)} ms (range ${spread} ms)`);
} finally {
  server.stop();
}
