import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { expect, test } from '@playwright/test';
import { COST_VARIANTS } from '../../src/measure/variants';
import { openLesson, seriousViolations } from './helpers';

test.describe('what accuracy costs in time', () => {
  test('the reference variant measures zero error; worse variants measure more; every result has its fields', async ({ page }) => {
    test.setTimeout(180_000);
    await openLesson(page);
    const results = await page.evaluate(() => window.normalMapLab!.measure({ ids: ['reference', 'no-normalize', 'bc1-high', 'bc1-fast'], repeats: 2, drawsPerSample: 5 }));
    const byId = Object.fromEntries(results.map((r) => [r.id, r]));
    expect(Object.keys(byId).sort()).toEqual(['bc1-fast', 'bc1-high', 'no-normalize', 'reference']);
    // The reference is the lab's own shader on the uncompressed map, sampled as the CPU reference samples it.
    expect(byId.reference.accuracy.meanAngle).toBeLessThan(0.01);
    expect(byId.reference.accuracy.maxAngle).toBeLessThan(0.05);
    expect(byId.reference.accuracy.pixels).toBeGreaterThan(10_000);
    // DXT1 bends the normals; skipping normalize keeps their direction but not their length.
    expect(byId['bc1-high'].accuracy.meanAngle).toBeGreaterThan(20 * byId.reference.accuracy.meanAngle + 0.1);
    // Each effort is drawn with its own map: the two DXT1 encodes differ, on the cube and as maps.
    expect(byId['bc1-fast'].accuracy.meanAngle).not.toBe(byId['bc1-high'].accuracy.meanAngle);
    for (const id of ['bc1-fast', 'bc1-high']) {
      const texture = byId[id].texture!;
      expect(texture.meanAngle).toBeGreaterThan(0.1);
      expect(texture.maxAngle).toBeGreaterThan(texture.meanAngle);
      expect(texture.encodeMs).toBeGreaterThan(0);
      expect(texture.megapixelsPerSecond).toBeGreaterThan(0);
      expect(texture.bytes).toBe(174_776); // 512² DXT1 with its whole mip chain: 8 bytes per 4×4 block
    }
    expect(byId.reference.texture).toBeNull();
    expect(byId['no-normalize'].accuracy.meanDiffuseError).toBeGreaterThan(10 * byId.reference.accuracy.meanDiffuseError + 1e-4);
    for (const r of results) {
      expect(r.gpu.samplesMs).toHaveLength(2);
      expect(r.gpu.medianMs).toBeGreaterThan(0);
      expect(['timer-query', 'cpu-finish']).toContain(r.gpu.method);
      expect(r.renderer).toMatch(/\w/);
      expect(r.browser).toMatch(/Chrome/);
      expect(r.canvas.width).toBeGreaterThan(0);
    }
    // The page's own scene and effort come back afterwards.
    expect(await page.evaluate(() => window.normalMapLab!.scene().maps)).toEqual({ left: 'bc1', right: 'bc1-xy', divider: 0.5 });
    expect(await page.evaluate(() => window.normalMapLab!.maps().quality)).toBe('high');
  });

  test('the normal matrix matches a non-uniformly scaled cube where mat3(model) does not; the sphere measures re-orthogonalising T', async ({ page }) => {
    test.setTimeout(180_000);
    await openLesson(page);
    const ids = ['sphere', 'sphere-no-reorthogonalize', 'sphere-derivative-tbn', 'scaled-normal-matrix', 'scaled-derivative-tbn', 'scaled-model-matrix'];
    const results = await page.evaluate((ids) => window.normalMapLab!.measure({ ids, repeats: 1, drawsPerSample: 2 }), ids);
    const angle = Object.fromEntries(results.map((r) => [r.id, r.accuracy.meanAngle]));
    expect(Object.keys(angle).sort()).toEqual([...ids].sort());
    for (const r of results) expect(r.accuracy.pixels).toBeGreaterThan(5_000);
    // Measured (SwiftShader): scaled cube, normal matrix 0.00001°, the lesson's mat3(model) 35.6°;
    // sphere 0.060° re-orthogonalised, 0.056° not (the 48×24 tessellation dominates), derivatives 0.42°.
    expect(angle['scaled-normal-matrix']).toBeLessThan(0.01);
    expect(angle['scaled-model-matrix']).toBeGreaterThan(10);
    expect(angle.sphere).toBeLessThan(0.5);
    expect(angle['sphere-no-reorthogonalize']).toBeLessThan(0.5);
    expect(Math.abs(angle.sphere - angle['sphere-no-reorthogonalize'])).toBeGreaterThan(1e-4); // the define changes the frame
    expect(angle['sphere-derivative-tbn']).toBeGreaterThan(2 * angle.sphere); // a flat frame per triangle
  });

  test('the panel times nothing while closed, and measures when opened and asked', async ({ page }) => {
    test.setTimeout(300_000);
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
    await expect(page.locator('#cost-table tbody tr')).toHaveCount(COST_VARIANTS.length, { timeout: 240_000 });
    await expect(page.locator('#cost-plot svg')).toBeVisible();
    await expect(page.locator('#cost-plot [role=button]')).toHaveCount(COST_VARIANTS.length);
    expect(await seriousViolations(page)).toEqual([]); // the measured panel is a main view too
    expect(await page.evaluate(() => (window as unknown as { timerQueries: { queries: number } }).timerQueries.queries)).toBeGreaterThan(0);
    // Each measured choice can be shown on the cube.
    const frame = await page.evaluate(() => window.normalMapLab!.renderer.stats.frames);
    await page.getByRole('button', { name: 'Show tangent frame from screen-space derivatives (no tangent attribute) on the cube', exact: true }).click();
    await page.waitForFunction((n) => window.normalMapLab!.renderer.stats.frames > n, frame);
    expect(await page.evaluate(() => window.normalMapLab!.scene())).toMatchObject({ maps: { left: 'rgba8', right: null }, variant: { DERIVATIVE_TBN: true } });
    expect(await page.evaluate(() => window.normalMapLab!.renderer.currentStatus.error)).toBeNull();
    // So can each point of the plot, by mouse or by keyboard.
    await page.locator('#cost-plot [data-id="scaled-model-matrix"]').click();
    await expect.poll(() => page.evaluate(() => window.normalMapLab!.scene())).toMatchObject({ mesh: 'scaled-cube', effects: { normalMatrix: false }, maps: { left: 'rgba8' } });
    await page.locator('#cost-plot [data-id="bc1-fast"]').focus();
    await page.keyboard.press('Enter');
    await expect.poll(() => page.evaluate(() => ({ scene: window.normalMapLab!.scene(), quality: window.normalMapLab!.maps().quality })))
      .toMatchObject({ scene: { mesh: 'cube', maps: { left: 'bc1', right: null } }, quality: 'fast' });
    await expect(page.locator('#quality')).toHaveValue('fast');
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

  test('npm run bench -- --small finishes and writes its three files', () => {
    test.setTimeout(300_000);
    const out = mkdtempSync(join(tmpdir(), 'nml-bench-'));
    // Serves the dist/ this test run already built, rather than rebuilding it under the other tests.
    // Playwright's NODE_OPTIONS (its own module loader) must not reach the child processes.
    const { NODE_OPTIONS: _, ...env } = process.env;
    const run = spawnSync('npx', ['tsx', 'scripts/bench.ts', '--small', '--out', out], { encoding: 'utf8', timeout: 280_000, env: { ...env, NML_SKIP_BUILD: '1' } });
    expect(run.status, run.stderr).toBe(0);
    for (const file of ['results.json', 'results.md', 'plot.svg']) expect(existsSync(join(out, file))).toBe(true);
    const results = JSON.parse(readFileSync(join(out, 'results.json'), 'utf8')) as { shader: unknown[]; three: { meanLevelDifference: number }; cpu: Array<{ method: string }> };
    expect(results.shader.length).toBeGreaterThanOrEqual(8);
    expect(results.three.meanLevelDifference).toBeLessThan(1);
    expect(results.cpu.map((r) => r.method)).toEqual(expect.arrayContaining(['per-face (the lesson)', 'generateTangents (per vertex)', 'MikkTSpace (three.js port)']));
    expect(readFileSync(join(out, 'plot.svg'), 'utf8')).toMatch(/^<svg/);
  });
});
