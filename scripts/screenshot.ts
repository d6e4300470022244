/**
 * `npm run screenshot`: the README's picture, taken by the project itself (docs/screenshot.png):
 * step 6 on its opening view (DXT1 against Z-stripped DXT1 on the panels map, under the
 * specular highlight), with the loupe pinned on the highlight, where DXT1's 4×4 blocks show.
 */
import { mkdirSync } from 'node:fs';
import { chromium } from '@playwright/test';
import { chromiumOrExit } from './lib/chromium';
import { CHROMIUM_ARGS, startPreview } from './lib/preview-server';

/** Where the loupe is pinned, as fractions of the canvas. */
const LOUPE_AT = { x: 0.81, y: 0.32 };

const executablePath = await chromiumOrExit();
const server = await startPreview();
try {
  const browser = await chromium.launch({ executablePath, args: CHROMIUM_ARGS });
  const page = await browser.newPage({ viewport: { width: 1100, height: 760 }, deviceScaleFactor: 1 });
  await page.goto(`${server.url}?step=z-stripped&lang=en`);
  await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
  await page.locator('#loupe-on').check();
  await page.locator('#loupe-grid').uncheck(); // at this size the grid hides the blocks' steps of tone
  // A click pins the loupe: on a panel in the highlight, where the two sides' blocks differ
  // (the same spot with each side's map, whichever side of the divider it is on).
  const box = await page.locator('#view').boundingBox();
  if (!box) throw new Error('screenshot: the page has no canvas to pin the loupe on.');
  await page.mouse.click(box.x + box.width * LOUPE_AT.x, box.y + box.height * LOUPE_AT.y);
  await page.waitForTimeout(1000);
  mkdirSync('docs', { recursive: true });
  await page.screenshot({ path: 'docs/screenshot.png' });
  await browser.close();
  console.log('wrote docs/screenshot.png');
} finally {
  server.stop();
}
