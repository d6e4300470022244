/**
 * `npx tsx scripts/screenshot-basis.ts [--url http://127.0.0.1:5173/]`: the Free lab with a
 * built-in map's Basis UASTC file brought (transcoded by the page's copy of three.js's
 * transcoder), at 1280 and 360 CSS pixels wide, into test-results/basis-<width>.png, to look at
 * (the label names it "Basis UASTC → <target>"; nothing may push the page sideways). Without
 * --url it builds the site and serves it with `vite preview`, which sends the CSP header; with
 * it, it drives whatever answers there (the dev server, `npm run dev`). Says how long the bring
 * took and whether the page is wider than the window.
 */
import { mkdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { chromium } from '@playwright/test';
import { ASSET_DIR } from './make-assets';
import { chromiumOrExit } from './lib/chromium';
import { CHROMIUM_ARGS, startPreview } from './lib/preview-server';

const WIDTHS = [1280, 360] as const;
const FILE = 'tiles-uastc.ktx2';

const executablePath = await chromiumOrExit();
const urlArgument = process.argv.indexOf('--url');
const server = urlArgument > 0 ? { url: process.argv[urlArgument + 1], stop: () => {} } : await startPreview();
try {
  const browser = await chromium.launch({ executablePath, args: CHROMIUM_ARGS });
  mkdirSync('test-results', { recursive: true });
  for (const width of WIDTHS) {
    const page = await browser.newPage({ viewport: { width, height: 900 }, deviceScaleFactor: 1 });
    const errors: string[] = [];
    page.on('pageerror', (error) => errors.push(error.message));
    await page.goto(`${server.url}?step=workbench&lang=en&map=tiles&left=bc1&right=rgba8`);
    await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
    const started = Date.now();
    await page.setInputFiles('#map-file', {
      name: FILE,
      mimeType: 'application/octet-stream',
      buffer: readFileSync(join(ASSET_DIR, FILE)),
    });
    await page.locator('#work-messages li', { hasText: `${FILE} (Basis UASTC) was transcoded to` }).waitFor({ timeout: 30_000 });
    const ms = Date.now() - started;
    await page.waitForTimeout(500);
    const sideways = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
    const label = await page.locator('#label-right .side-full').textContent();
    const path = `test-results/basis-${width}.png`;
    await page.screenshot({ path, fullPage: true });
    console.log(
      `${path}: brought in ${ms} ms; right label "${label}"; ${sideways} px wider than the window; errors: ${errors.length ? errors.join(' | ') : 'none'}`,
    );
    await page.close();
  }
  await browser.close();
} finally {
  server.stop();
}
