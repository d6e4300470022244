import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { expect, test } from '@playwright/test';
import { openLesson } from './helpers';

test.describe('what accuracy costs in time', () => {
  test('the reference variant measures zero error; worse variants measure more; every result has its fields', async ({ page }) => {
    test.setTimeout(180_000);
    await openLesson(page);
    const results = await page.evaluate(() => window.normalMapLab!.measure({ ids: ['reference', 'no-normalize', 'bc1'], repeats: 2, drawsPerSample: 5 }));
    const byId = Object.fromEntries(results.map((r) => [r.id, r]));
    expect(Object.keys(byId).sort()).toEqual(['bc1', 'no-normalize', 'reference']);
    // The reference is the lab's own shader on the uncompressed map, sampled as the CPU reference samples it.
    expect(byId.reference.accuracy.meanAngle).toBeLessThan(0.01);
    expect(byId.reference.accuracy.maxAngle).toBeLessThan(0.05);
    expect(byId.reference.accuracy.pixels).toBeGreaterThan(10_000);
    // DXT1 bends the normals; skipping normalize keeps their direction but not their length.
    expect(byId.bc1.accuracy.meanAngle).toBeGreaterThan(20 * byId.reference.accuracy.meanAngle + 0.1);
    expect(byId['no-normalize'].accuracy.meanDiffuseError).toBeGreaterThan(10 * byId.reference.accuracy.meanDiffuseError + 1e-4);
    for (const r of results) {
      expect(r.gpu.samplesMs).toHaveLength(2);
      expect(r.gpu.medianMs).toBeGreaterThan(0);
      expect(['timer-query', 'cpu-finish']).toContain(r.gpu.method);
      expect(r.renderer).toMatch(/\w/);
      expect(r.browser).toMatch(/Chrome/);
      expect(r.canvas.width).toBeGreaterThan(0);
    }
    // The page's own scene comes back afterwards.
    expect(await page.evaluate(() => window.normalMapLab!.scene().maps)).toEqual({ left: 'bc1', right: 'bc1-xy', divider: 0.5 });
  });

  test('the panel times nothing while closed, and measures when opened and asked', async ({ page }) => {
    test.setTimeout(180_000);
    await page.addInitScript(() => {
      const counter = { queries: 0 };
      (window as unknown as { timerQueries: typeof counter }).timerQueries = counter;
      const original = WebGL2RenderingContext.prototype.beginQuery;
      WebGL2RenderingContext.prototype.beginQuery = function (this: WebGL2RenderingContext, target: number, query: WebGLQuery) {
        counter.queries++;
        return original.call(this, target, query);
      };
    });
    await openLesson(page);
    await page.locator('#view').focus();
    await page.keyboard.press('ArrowLeft');
    await page.waitForTimeout(1000);
    expect(await page.evaluate(() => (window as unknown as { timerQueries: { queries: number } }).timerQueries.queries)).toBe(0);
    await page.locator('#cost-panel summary').click();
    await page.getByRole('button', { name: /^Measure \(/ }).click();
    await expect(page.locator('#cost-table tbody tr')).toHaveCount(8, { timeout: 150_000 });
    await expect(page.locator('#cost-plot')).toBeVisible();
    expect(await page.evaluate(() => (window as unknown as { timerQueries: { queries: number } }).timerQueries.queries)).toBeGreaterThan(0);
    // Each measured choice can be shown on the cube.
    const frame = await page.evaluate(() => window.normalMapLab!.renderer.stats.frames);
    await page.getByRole('button', { name: /^Show tangent frame from screen-space derivatives/ }).click();
    await page.waitForFunction((n) => window.normalMapLab!.renderer.stats.frames > n, frame);
    expect(await page.evaluate(() => window.normalMapLab!.scene())).toMatchObject({ maps: { left: 'rgba8', right: null }, variant: { DERIVATIVE_TBN: true } });
    expect(await page.evaluate(() => window.normalMapLab!.renderer.currentStatus.error)).toBeNull();
  });

  test('our pipeline and three.js draw the same cube: pixel difference and frame-time ratio', async ({ page }) => {
    test.setTimeout(120_000);
    await openLesson(page);
    const result = await page.evaluate(() => window.normalMapLab!.compareWithThree());
    // Measured: 0.05 levels on average, 0.12 % of pixels (antialiased edges) more than 8 levels apart.
    expect(result.meanLevelDifference).toBeLessThan(1);
    expect(result.differingPixels).toBeLessThan(0.01);
    expect(result.frameTimeRatio).toBeGreaterThan(0);
    expect(Number.isFinite(result.frameTimeRatio)).toBe(true);
  });

  test('npm run bench -- --small finishes and writes its three files', async () => {
    test.setTimeout(300_000);
    const out = mkdtempSync(join(tmpdir(), 'nml-bench-'));
    // Serves the dist/ this test run already built, rather than rebuilding it under the other tests.
    // Playwright's NODE_OPTIONS (its own module loader) must not reach the child processes.
    const { NODE_OPTIONS: _, ...env } = process.env;
    const run = spawnSync('npx', ['tsx', 'scripts/bench.ts', '--small', '--out', out], { encoding: 'utf8', timeout: 280_000, env: { ...env, NML_SKIP_BUILD: '1' } });
    expect(run.status, run.stderr).toBe(0);
    for (const file of ['results.json', 'results.md', 'plot.svg']) expect(existsSync(join(out, file))).toBe(true);
    const results = JSON.parse(readFileSync(join(out, 'results.json'), 'utf8'));
    expect(results.shader.length).toBeGreaterThanOrEqual(8);
    expect(results.three.meanLevelDifference).toBeLessThan(1);
    expect(results.cpu.map((r: { method: string }) => r.method)).toEqual(expect.arrayContaining(['per-face (the lesson)', 'generateTangents (per vertex)', 'MikkTSpace (three.js port)']));
    expect(readFileSync(join(out, 'plot.svg'), 'utf8')).toMatch(/^<svg/);
  });
});
