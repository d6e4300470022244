/**
 * `npx tsx scripts/screenshot-distance.ts`: the pictures of the distant highlight, taken by the
 * project itself.
 * - docs/images/distant-highlight.png: the measured setup (src/measure/highlight-aliasing.ts,
 *   DISTANT_HIGHLIGHT: the wavy map at shininess 256, a cube about 26 px wide in 64 × 64) at four
 *   of its poses, magnified 4 × without smoothing: the truth (16 × 16 samples of level 0 per
 *   pixel, averaged in linear light), no anti-aliasing, Toksvig, and the geometric method. The
 *   frames are the renderer's own off-screen frames (RGBA8, as the canvas shows them).
 * - docs/images/distance-<lang>.png and distance-text-<lang>-360.png: the Free lab after "Show me
 *   from afar", its section open, at a desktop size, and the section as a phone 360 px wide shows
 *   it (says whether the page scrolls sideways).
 */
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from '@playwright/test';
import { PNG } from 'pngjs';
import { distantSetup, DISTANT_HIGHLIGHT } from '../src/measure/highlight-aliasing';
import { chromiumOrExit } from './lib/chromium';
import { CHROMIUM_ARGS, startPreview } from './lib/preview-server';

const SCALE = 4;
const POSES = [0, 2, 4, 6]; // indices into DISTANT_HIGHLIGHT.yaws

/** RGBA8 rows bottom first, size², magnified SCALE× (nearest), rows top first. */
function magnified(rgba: number[], size: number): PNG {
  const png = new PNG({ width: size * SCALE, height: size * SCALE });
  for (let y = 0; y < size * SCALE; y++)
    for (let x = 0; x < size * SCALE; x++) {
      const i = 4 * ((size - 1 - Math.floor(y / SCALE)) * size + Math.floor(x / SCALE));
      const o = 4 * (y * size * SCALE + x);
      png.data.set([rgba[i], rgba[i + 1], rgba[i + 2], 255], o);
      if (rgba[i + 3] === 0) png.data.set([18, 20, 26, 255], o);
    }
  return png;
}

const executablePath = await chromiumOrExit();
const server = await startPreview();
try {
  const browser = await chromium.launch({ executablePath, args: CHROMIUM_ARGS });
  mkdirSync('docs/images', { recursive: true });
  const page = await browser.newPage({ viewport: { width: 1100, height: 800 }, deviceScaleFactor: 1 });
  // tsx names the functions it compiles with a helper the page does not have.
  await page.addInitScript({ content: 'window.__name = (f) => f;' });
  await page.goto(`${server.url}?step=workbench&lang=en&${DISTANT_HIGHLIGHT.query}`);
  await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
  const view = await page.evaluate(() => window.normalMapLab!.scene().view);
  const setup = distantSetup(view);
  // Every map made and uploadable (the measurement waits for them), the truth's too.
  await page.evaluate((setup) => window.normalMapLab!.measureHighlight(setup, []), setup);
  const rows = await page.evaluate(
    ({ setup, poses }) => {
      const lab = window.normalMapLab!;
      const { width, factor } = setup;
      const big = width * factor;
      const encoded = (l: number) => Math.round(255 * (l <= 0.0031308 ? 12.92 * l : 1.055 * Math.min(1, l) ** (1 / 2.4) - 0.055));
      const frame = (view: (typeof setup.views)[number], effects: Record<string, boolean>, left: 'rgba8' | 'bc1' = 'rgba8') =>
        Array.from(
          lab.renderer.offscreen.readRegion(
            { x: 0, y: 0, width, height: width },
            { size: { width, height: width }, view, effects, maps: { left, right: null, divider: 0.5 }, transparent: true },
          ),
        );
      const truth = (view: (typeof setup.views)[number]) => {
        const rgba = lab.renderer.offscreen.readFloat({
          size: { width: big, height: big },
          view,
          effects: { toksvig: false, geometricAA: false },
          maps: { left: 'rgba8', right: null, divider: 0.5 },
          defines: { LINEAR_OUTPUT: true, SAMPLE_LEVEL0: true },
          transparent: true,
        });
        const out = new Array<number>(width * width * 4).fill(0);
        for (let y = 0; y < big; y++)
          for (let x = 0; x < big; x++)
            for (let c = 0; c < 4; c++)
              out[4 * (Math.floor(y / factor) * width + Math.floor(x / factor)) + c] += rgba[4 * (y * big + x) + c] / factor ** 2;
        return out.map((v, i) => (i % 4 === 3 ? Math.round(255 * v) : encoded(v)));
      };
      const views = poses.map((k) => setup.views[k]);
      return {
        truth: views.map(truth),
        off: views.map((v) => frame(v, {})),
        toksvig: views.map((v) => frame(v, { toksvig: true })),
        geometric: views.map((v) => frame(v, { geometricAA: true })),
        dxt1: views.map((v) => frame(v, {}, 'bc1')),
        dxt1Toksvig: views.map((v) => frame(v, { toksvig: true }, 'bc1')),
      };
    },
    { setup, poses: POSES },
  );
  const dir = mkdtempSync(join(tmpdir(), 'nml-distance-'));
  const labels = {
    truth: 'truth (16×16 samples of level 0)',
    off: 'RGBA8, no anti-aliasing',
    toksvig: 'RGBA8, Toksvig',
    geometric: 'RGBA8, geometric (dFdx, dFdy of N)',
    dxt1: 'DXT1, no anti-aliasing',
    dxt1Toksvig: 'DXT1, Toksvig',
  };
  const files: string[] = [];
  for (const [name, frames] of Object.entries(rows) as Array<[keyof typeof labels, number[][]]>)
    frames.forEach((rgba, k) => {
      const file = join(dir, `${name}-${k}.png`);
      writeFileSync(file, PNG.sync.write(magnified(rgba, setup.width)));
      files.push('-label', `${labels[name]}, yaw ${DISTANT_HIGHLIGHT.yaws[POSES[k]]}°`, file);
    });
  execFileSync('montage', [
    ...files,
    '-tile',
    `${POSES.length}x6`,
    '-geometry',
    '+4+4',
    '-background',
    '#12141a',
    '-fill',
    '#dde',
    '-pointsize',
    '13',
    'docs/images/distant-highlight.png',
  ]);
  console.log('wrote docs/images/distant-highlight.png');
  await page.close();

  for (const lang of ['es', 'en'] as const)
    for (const viewport of [
      { width: 1280, height: 1000 },
      { width: 360, height: 800 },
    ]) {
      const page = await browser.newPage({ viewport, deviceScaleFactor: 1 });
      await page.goto(`${server.url}?step=workbench&lang=${lang}&right=none`);
      await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
      await page.locator('#distance summary').click();
      await page.locator('#distance-text p').first().waitFor();
      await page.locator('#distance-show').click();
      await page.waitForTimeout(1500);
      await page.locator('#turntable').click(); // still, for the picture
      await page.waitForTimeout(800);
      const suffix = viewport.width === 360 ? '-360' : '';
      await page.locator('#view').evaluate((element) => element.scrollIntoView({ block: 'start' }));
      // The desktop page with the distant cube, and the section's text as a phone shows it.
      if (suffix) await page.locator('#distance').screenshot({ path: `docs/images/distance-text-${lang}-360.png` });
      else await page.screenshot({ path: `docs/images/distance-${lang}.png` });
      const fit = await page.evaluate(() => ({
        scroll: document.documentElement.scrollWidth,
        client: document.documentElement.clientWidth,
      }));
      console.log(`${lang} at ${viewport.width} px: page ${fit.scroll} px wide in ${fit.client} px`);
      await page.close();
    }
  await browser.close();
} finally {
  server.stop();
}
