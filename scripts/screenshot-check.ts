/**
 * `npm run screenshot:check`: the picture of a failed check in docs/exercise-mode.md (docs/exercise-check.png),
 * taken by the project itself: step 4 in exercise mode with the tangent left unnormalised, which
 * only the non-uniformly scaled cube can show, checked as a student would (typed in, button pressed).
 */
import { mkdirSync, readFileSync } from 'node:fs';
import { chromium } from '@playwright/test';
import { mistakesOf, mistakeText } from '../src/exercise/mistakes';
import '../src/i18n/sections';
import { shaderText } from '../src/lesson/shader-text';
import { chromiumOrExit } from './lib/chromium';
import { CHROMIUM_ARGS, startPreview } from './lib/preview-server';

const MISTAKE = process.env.MISTAKE ?? 'tangent-not-normalised';
const executablePath = await chromiumOrExit();
const server = await startPreview();
try {
  const browser = await chromium.launch({ executablePath, args: CHROMIUM_ARGS });
  const page = await browser.newPage({ viewport: { width: 1100, height: 1400 }, deviceScaleFactor: 1 });
  await page.goto(`${server.url}?step=tbn&mode=exercise&lang=${process.env.LAB_LANG ?? 'en'}`);
  await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
  const text = mistakeText(
    shaderText(readFileSync('shaders/steps/4-tbn.frag', 'utf8'), process.env.LAB_LANG === 'es' ? 'es' : 'en'),
    mistakesOf('tbn').find((m) => m.id === MISTAKE)!,
  );
  await page.locator('.cm-content').click();
  await page.keyboard.press('ControlOrMeta+a');
  await page.keyboard.insertText(text);
  await page.locator('#check-shader').click();
  await page.waitForSelector('.check-verdict', { timeout: 60_000 });
  await page.waitForTimeout(300);
  mkdirSync('docs', { recursive: true });
  await page.locator('#exercise').screenshot({ path: 'docs/exercise-check.png' });
  await browser.close();
  console.log('wrote docs/exercise-check.png');
} finally {
  server.stop();
}
