/** `npm run screenshot`: the README's picture, taken by the project itself (docs/screenshot.png). */
import { mkdirSync } from 'node:fs';
import { chromium } from '@playwright/test';
import { CHROMIUM_HELP, findChromium } from './chromium.mjs';
import { CHROMIUM_ARGS, startPreview } from './preview-server.mjs';

const executablePath = await findChromium();
if (!executablePath) {
  console.error(CHROMIUM_HELP);
  process.exit(1);
}
const server = await startPreview();
try {
  const browser = await chromium.launch({ executablePath, args: CHROMIUM_ARGS });
  const page = await browser.newPage({ viewport: { width: 1100, height: 760 }, deviceScaleFactor: 1 });
  await page.goto(server.url);
  await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
  await page.waitForTimeout(500);
  mkdirSync('docs', { recursive: true });
  await page.screenshot({ path: 'docs/screenshot.png' });
  await browser.close();
  console.log('wrote docs/screenshot.png');
} finally {
  server.stop();
}
