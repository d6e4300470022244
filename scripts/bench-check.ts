/**
 * `npm run bench:check`: what one "Check my shader" costs, per exercise, in headless Chromium
 * (WebGL2 on SwiftShader, the slowest GPU a student meets), through the page's own check
 * (`normalMapLab.exercise.checkText`, the path of the button without the click):
 * - first: the step's first check (the solution's renders made and kept, both programs compiled);
 * - passing: the solution again with a new define each time (new code: its program compiled
 *   anew, as the programs are kept by their code, comments aside; the solution's renders kept);
 * - failing: the step's first known mistake, a new define each time (the mistakes' renders made
 *   while each could still be the closest; their programs kept after the first).
 * Medians of RUNS (default 5) with min–max, the machine's load average beside them. Writes
 * bench/results/check-results.json.
 *   RUNS=5 npm run bench:check          NML_SKIP_BUILD=1 serves the dist/ already built
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { chromium } from '@playwright/test';
import { mistakesOf, mistakeText } from '../src/exercise/mistakes';
import '../src/i18n/sections';
import { shaderText } from '../src/lesson/shader-text';
import { chromiumOrExit } from './lib/chromium';
import { CHROMIUM_ARGS, startPreview } from './lib/preview-server';

const RUNS = Number(process.env.RUNS ?? 5);
const STEPS: Array<[id: string, file: string]> = [
  ['colour', '1-colour.frag'],
  ['diffuse', '2-diffuse.frag'],
  ['no-tbn', '3-no-tbn.frag'],
  ['tbn', '4-tbn.frag'],
  ['normalize', '5-normalize.frag'],
  ['z-stripped', '6-z-stripped.frag'],
];

interface Timed {
  ms: number;
  passed: boolean;
  poses: number;
  sides: number;
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const spread = (xs: number[]) => `${median(xs).toFixed(0)} (${Math.min(...xs).toFixed(0)}–${Math.max(...xs).toFixed(0)})`;

const executablePath = await chromiumOrExit();
const server = await startPreview();
const rows: Array<{ step: string; poses: number; first: Timed; passing: Timed[]; failing: Timed[]; mistake: string }> = [];
const loadBefore = loadavg()[0];
try {
  const browser = await chromium.launch({ executablePath, args: CHROMIUM_ARGS });
  const renderer = { name: '' };
  for (const [step, file] of STEPS) {
    const page = await browser.newPage({ viewport: { width: 1100, height: 800 } });
    await page.goto(`${server.url}?step=${step}&mode=exercise&lang=en`);
    await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
    await page.waitForTimeout(500);
    renderer.name ||= await page.evaluate(() => {
      const gl = window.normalMapLab!.renderer.gl;
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      return String(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
    });
    const solution = shaderText(readFileSync(`shaders/steps/${file}`, 'utf8'), 'en');
    const mistake = mistakesOf(step)[0];
    const wrong = mistakeText(solution, mistake);
    const time = (text: string) =>
      page.evaluate(async (text) => {
        const started = performance.now();
        const result = await window.normalMapLab!.exercise!.checkText(text);
        const ms = performance.now() - started;
        if (result?.kind !== 'compared') throw new Error(`The check answered ${result?.kind ?? 'nothing'}.`);
        return { ms, passed: result.passed, poses: result.plan.poses.length, sides: result.sidesDrawn };
      }, text);
    const first = await time(solution);
    const passing: Timed[] = [];
    const failing: Timed[] = [];
    for (let i = 0; i < RUNS; i++) passing.push(await time(`${solution}\n#define RUN_${i}\n`));
    for (let i = 0; i < RUNS; i++) failing.push(await time(`${wrong}\n#define RUN_${i}\n`));
    if (!first.passed || passing.some((r) => !r.passed) || failing.some((r) => r.passed))
      throw new Error(`${step}: a verdict came out wrong.`);
    rows.push({ step, poses: first.poses, first, passing, failing, mistake: mistake.id });
    console.log(
      `${step}: first ${first.ms.toFixed(0)} ms, passing ${spread(passing.map((r) => r.ms))} ms, failing ${spread(failing.map((r) => r.ms))} ms`,
    );
    await page.close();
  }
  await browser.close();
  const loadAfter = loadavg()[0];
  console.log(
    `\nOne check, ms (median of ${RUNS} (min–max)), headless Chromium, ${renderer.name}; load average ${loadBefore.toFixed(1)} before, ${loadAfter.toFixed(1)} after\n`,
  );
  console.log('| exercise | poses | first check | passing check | failing check (mistake) |');
  console.log('| --- | ---: | ---: | ---: | --- |');
  for (const row of rows) {
    console.log(
      `| ${row.step} | ${row.poses} | ${row.first.ms.toFixed(0)} | ${spread(row.passing.map((r) => r.ms))} | ${spread(row.failing.map((r) => r.ms))} (${row.mistake}) |`,
    );
  }
  writeFileSync(
    'bench/results/check-results.json',
    `${JSON.stringify({ runs: RUNS, renderer: renderer.name, loadAverage: { before: loadBefore, after: loadAfter }, rows }, null, 2)}\n`,
  );
} finally {
  server.stop();
}
