/**
 * `npm run bench:editor`: how long from an edit to the new frame, in headless Chromium
 * (SwiftShader), over 20 edits that each change a constant of step 4's shader:
 * - typing: the edit waits for the pause in typing (150 ms), then compiles and draws;
 * - Ctrl+Enter: compiled and drawn at once.
 * Also the editor's share of the bundle (gzip), which loads only after the first frame.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { chromium } from '@playwright/test';
import { chromiumOrExit } from './lib/chromium';
import { CHROMIUM_ARGS, startPreview } from './lib/preview-server';

const EDITS = Number(process.env.EDITS ?? 20);
const executablePath = await chromiumOrExit();
const stats = (xs: readonly number[]): string => {
  const sorted = [...xs].sort((a, b) => a - b);
  return `median ${sorted[Math.floor(sorted.length / 2)].toFixed(0)} ms, worst ${sorted.at(-1)!.toFixed(0)} ms, best ${sorted[0].toFixed(0)} ms`;
};
const server = await startPreview();
try {
  const browser = await chromium.launch({ executablePath, args: CHROMIUM_ARGS });
  const page = await browser.newPage({ viewport: { width: 1100, height: 800 } });
  await page.goto(`${server.url}?step=tbn&lang=en`);
  await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
  await page.waitForTimeout(500);
  const original = await page.evaluate(() => window.normalMapLab!.lesson.currentText());
  const results: Record<'typing' | 'Ctrl+Enter', number[]> = { typing: [], 'Ctrl+Enter': [] };
  for (const mode of ['typing', 'Ctrl+Enter'] as const) {
    if (mode === 'Ctrl+Enter') await page.evaluate(() => (window.normalMapLab!.lesson.compileDelayMs = 600000));
    for (let i = 0; i < EDITS; i++) {
      const text = original.replace(
        'u_ambient + (1.0 - u_ambient) * diffuse',
        `u_ambient + ${(0.5 + i / (2 * EDITS)).toFixed(3)} * diffuse /* ${mode} */`,
      );
      await page.locator('.cm-content').click();
      await page.keyboard.press('ControlOrMeta+a');
      const before = await page.evaluate(() => window.normalMapLab!.renderer.stats.frames);
      const started = Date.now();
      await page.keyboard.insertText(text);
      if (mode === 'Ctrl+Enter') await page.keyboard.press('ControlOrMeta+Enter');
      await page.waitForFunction((n) => window.normalMapLab!.renderer.stats.frames > n, before, { polling: 'raf' });
      results[mode].push(Date.now() - started);
      await page.waitForTimeout(100);
    }
  }
  await browser.close();
  console.log(`\nEdit → new frame, ${EDITS} edits each (headless Chromium, SwiftShader)\n`);
  for (const [mode, times] of Object.entries(results)) console.log(`- ${mode}: ${stats(times)}`);
  const files = readdirSync('dist/assets').filter((f) => f.endsWith('.js'));
  const gz = (f: string): number => gzipSync(readFileSync(`dist/assets/${f}`), { level: 9 }).length;
  const editor = files.filter((f) => f.startsWith('editor-')).reduce((s, f) => s + gz(f), 0);
  const all = files.reduce((s, f) => s + gz(f), 0);
  const entry = files.filter((f) => f.startsWith('index-')).reduce((s, f) => s + gz(f), 0);
  console.log(
    `\nJavaScript, gzip: first load ${(entry / 1024).toFixed(1)} KiB; editor chunk ${(editor / 1024).toFixed(1)} KiB (loaded after the first frame); all chunks ${(all / 1024).toFixed(1)} KiB; the editor is ${((100 * editor) / all).toFixed(0)} % of all JavaScript.`,
  );
} finally {
  server.stop();
}
