/**
 * What accuracy costs in time, measured in the page: the reference variant has zero error and worse
 * ones more, the harness sees a known amount of work, the panel times nothing until asked, and
 * three.js draws the same cube.
 */
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import type { CostResult, MeasureOptions } from '../../src/measure/run';
import { COST_VARIANTS } from '../../src/measure/variants';
import { openLesson, seriousViolations, sharedPage } from './helpers';

/** The cost panel measures with the harness's short test run (src/measure/timing.ts), keeping what it got. */
async function quickPanel(page: Page, ids?: readonly string[], timing: MeasureOptions['timing'] = 'test'): Promise<void> {
  await page.evaluate(
    ({ ids, timing }) => {
      const lab = window.normalMapLab!;
      const real = lab.measure.bind(lab);
      lab.measure = async (options) => {
        const results = await real({ ...options, ...(ids ? { ids } : {}), timing });
        (window as unknown as { costResults: CostResult[] }).costResults = results;
        return results;
      };
    },
    { ids, timing },
  );
  await page.locator('#cost-panel summary').click();
}

const kept = (page: Page) => page.evaluate(() => (window as unknown as { costResults: CostResult[] }).costResults);

test.describe('what accuracy costs in time', () => {
  // One measurement of every choice (the test preset), made through the panel as a user asks for
  // it, and then read by the tests after it in order: what the results hold, what the harness saw,
  // and what the panel shows. The choice shown on the cube comes last, as it changes the scene.
  test.describe('one measurement of every choice, through the panel', () => {
    test.describe.configure({ mode: 'serial' });
    let page: Page;
    test.beforeAll(async ({ browser }, testInfo) => {
      page = await sharedPage(browser, testInfo);
    });
    test.afterAll(async () => {
      await page.context().close();
    });

    test('the panel times nothing while closed, and measures every choice when opened and asked', async () => {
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
      await openLesson(page, '?step=workbench&lang=en');
      await page.locator('#view').focus();
      await page.keyboard.press('ArrowLeft');
      await page.waitForTimeout(1000);
      expect(await page.evaluate(() => (window as unknown as { timerQueries: { queries: number } }).timerQueries.queries)).toBe(0);
      await quickPanel(page);
      await page.locator('#cost-measure').click();
      await expect(page.locator('#cost-table tbody tr')).toHaveCount(COST_VARIANTS.length, { timeout: 240_000 });
      await expect(page.locator('#cost-plot svg')).toBeVisible();
      await expect(page.locator('#cost-plot [role=button]')).toHaveCount(COST_VARIANTS.length);
      expect(await seriousViolations(page)).toEqual([]); // the measured panel is a main view too
      expect(await page.evaluate(() => (window as unknown as { timerQueries: { queries: number } }).timerQueries.queries)).toBeGreaterThan(
        0,
      );
    });

    test('the reference variant measures zero error; worse variants measure more; every result has its fields', async () => {
      const results = await kept(page);
      const byId = Object.fromEntries(results.map((r) => [r.id, r]));
      expect(Object.keys(byId).sort()).toEqual(COST_VARIANTS.map((v) => v.id).sort()); // every choice, once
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
      // Every row timed by the same run, the method and the renderer with it.
      const run = results[0].timing!;
      expect(['timer-query', 'cpu-readback']).toContain(run.method);
      expect(run).toMatchObject({ size: 128, drawsAsked: 2, repeats: 21, fragmentsPerSample: run.draws * 128 * 128 });
      expect(run.draws).toBeGreaterThanOrEqual(2);
      for (const r of results) expect(r.timing).toEqual(run);
      for (const probe of run.probes) expect(probe.samplesMs).toHaveLength(21);
      // The formats sample a 2048² chain (the 512² map tiled 4 × 4), down to 16².
      expect(run.textures.bc1).toMatchObject({ width: 2048, height: 2048, levels: 8 });
      expect(['compressed', 'cpu-decoded']).toContain(run.textures.bc1!.path);
      expect(run.textures.rgba8!.path).toBe('uncompressed');
      // The reference is its own yardstick; every other row has an interval around its ratio.
      expect(byId.reference.time).toMatchObject({ magnified: { probe: 'reference', verdict: 'reference', ratio: null }, minified: null });
      const ratio = byId['no-normalize'].time!.magnified.ratio!;
      expect(ratio.low).toBeLessThanOrEqual(ratio.value);
      expect(ratio.high).toBeGreaterThanOrEqual(ratio.value);
      expect(['slower', 'faster', 'same']).toContain(byId['no-normalize'].time!.magnified.verdict);
      // The format is timed, not the encoder: both efforts share the format's probes, magnified and minified.
      expect(byId['bc1-fast'].time).toEqual(byId['bc1-high'].time);
      expect(byId['bc1-high'].time!.minified!.probe).toBe('bc1:minified');
      for (const r of results) {
        expect(r.renderer).toMatch(/\w/);
        expect(r.browser).toMatch(/Chrome/);
        expect(r.canvas.width).toBeGreaterThan(0);
      }
      // The page's own scene and effort come back afterwards.
      expect(await page.evaluate(() => window.normalMapLab!.scene().maps)).toEqual({ left: 'bc1', right: 'bc1-xy', divider: 0.5 });
      expect(await page.evaluate(() => window.normalMapLab!.maps().quality)).toBe('high');
    });

    test('the harness sees a known amount of work: the synthetic loop comes out slower, its interval above 1, and slower still with more iterations', async () => {
      // The test preset: 2 × 128² fragments per sample, 21 repeats, loops of 64 and 256 steps.
      const result = (await kept(page)).find((r) => r.id === 'reference')!;
      const probe = (id: string) => result.timing!.probes.find((p) => p.id === id)!;
      const short = probe('loop-64'),
        long = probe('loop-256');
      expect(short.ratio!.low).toBeGreaterThan(1);
      expect(long.ratio!.low).toBeGreaterThan(short.ratio!.high); // four times the loop: clearly more
      expect(short.nsPerFragment!.value).toBeGreaterThan(probe('reference').nsPerFragment!.value);
      expect(long.nsPerFragment!.value).toBeGreaterThan(short.nsPerFragment!.value);
    });

    test('the measured panel: its plot is readable by eye and by keyboard, and each choice can be shown on the cube', async () => {
      // The table and the panel carry the intervals, and say how the times were taken.
      const ratios = await page.locator('#cost-table tbody tr td:nth-child(6)').allTextContents();
      expect(ratios[0]).toBe('the reference');
      for (const text of ratios.slice(1))
        expect(text).toMatch(
          /^(× \d+\.\d{2,3} \(\d+\.\d{2,3}–\d+\.\d{2,3}\)|no measurable difference \(\d+\.\d{2,3}–\d+\.\d{2,3}\)|the reference’s own program)$/,
        );
      await expect(page.locator('#cost-harness')).toContainText('fragments per sample');
      await expect(page.locator('#cost-harness')).toContainText('-step loop');

      // Labels as the browser draws them: none overlaps another label or any point's mark, none leaves the plot.
      const boxes = await page.evaluate(() => {
        const svg = document.querySelector<SVGSVGElement>('#cost-plot svg')!;
        const box = (e: SVGGraphicsElement) => {
          const b = e.getBBox();
          return { x: b.x, y: b.y, width: b.width, height: b.height };
        };
        const { width, height } = svg.viewBox.baseVal;
        return {
          view: { width, height },
          labels: [...svg.querySelectorAll<SVGTextElement>('.point .label')].map((e) => ({ text: e.textContent, ...box(e) })),
          marks: [...svg.querySelectorAll<SVGGraphicsElement>('.point > circle, .point > rect')].map(box),
        };
      });
      expect(boxes.labels).toHaveLength(COST_VARIANTS.length);
      const apart = (a: { x: number; y: number; width: number; height: number }, b: typeof a) =>
        a.x + a.width <= b.x + 0.5 || b.x + b.width <= a.x + 0.5 || a.y + a.height <= b.y + 0.5 || b.y + b.height <= a.y + 0.5;
      for (const [i, a] of boxes.labels.entries()) {
        for (const b of boxes.labels.slice(i + 1)) expect(apart(a, b), `${a.text} / ${b.text}`).toBe(true);
        for (const m of boxes.marks) expect(apart(a, m), `${a.text} over a point`).toBe(true);
        expect(a.x).toBeGreaterThanOrEqual(0);
        expect(a.x + a.width).toBeLessThanOrEqual(boxes.view.width);
        expect(a.y + a.height).toBeLessThanOrEqual(boxes.view.height);
      }

      // Each point by keyboard: focus marks its row, writes it out under the plot, and its name carries the row's figures.
      const first = page.locator('#cost-plot [data-id="no-normalize"]');
      await page.mouse.move(0, 0); // the pointer may rest where a point was drawn: hovering marks a row too
      await first.focus();
      await expect(page.locator('#cost-table tr[data-variant="no-normalize"]')).toHaveClass(/cost-current/);
      const row = await page.locator('#cost-table tr[data-variant="no-normalize"] > *').allTextContents();
      const expected = [
        row[0],
        `mean error: ${row[1]}`,
        `max error: ${row[2]}`,
        `N·L error: ${row[3]}`,
        `ns per fragment: ${row[4]}`,
        `× reference, magnified: ${row[5]}`,
        ...(row[9] ? [`Pareto: ${row[9]}`] : []),
      ];
      await expect(page.locator('#cost-plot .cost-point-row')).toHaveText(expected.join(' · '));
      await expect(page.locator('#cost-plot .cost-point-row')).toBeInViewport(); // beside the plot, where the focus is
      await expect(first).toHaveAttribute(
        'aria-label',
        /^no normalise: no normalise after unpacking; mean error 0\.\d{4}°; time (× |no measurable difference )/,
      );
      await page.mouse.move(0, 0); // nothing under the pointer: only the focus marks a row
      await page.keyboard.press('Tab');
      await expect(page.locator('#cost-table tr[data-variant="no-normalize"]')).not.toHaveClass(/cost-current/);
      await expect(page.locator('#cost-table tr.cost-current')).toHaveCount(1);

      // Each measured choice can be shown on the cube, from the table or from the plot, by mouse or keyboard.
      const frame = await page.evaluate(() => window.normalMapLab!.renderer.stats.frames);
      await page
        .getByRole('button', { name: 'Show tangent frame from screen-space derivatives (no tangent attribute) on the cube', exact: true })
        .click();
      await page.waitForFunction((n) => window.normalMapLab!.renderer.stats.frames > n, frame);
      expect(await page.evaluate(() => window.normalMapLab!.scene())).toMatchObject({
        maps: { left: 'rgba8', right: null },
        variant: { DERIVATIVE_TBN: true },
      });
      expect(await page.evaluate(() => window.normalMapLab!.renderer.currentStatus.error)).toBeNull();
      await page.locator('#cost-plot [data-id="scaled-model-matrix"] > circle').click(); // its mark, as a user aims
      await expect
        .poll(() => page.evaluate(() => window.normalMapLab!.scene()))
        .toMatchObject({ mesh: 'scaled-cube', effects: { normalMatrix: false }, maps: { left: 'rgba8' } });
      await page.locator('#cost-plot [data-id="bc1-fast"]').focus();
      await page.keyboard.press('Enter');
      await expect
        .poll(() => page.evaluate(() => ({ scene: window.normalMapLab!.scene(), quality: window.normalMapLab!.maps().quality })))
        .toMatchObject({ scene: { mesh: 'cube', maps: { left: 'bc1', right: null } }, quality: 'fast' });
      await expect(page.locator('#quality')).toHaveValue('fast');
    });
  });

  test('without a timer query the fallback says so, and the harness still sees the loop', async ({ page }) => {
    test.setTimeout(120_000);
    await page.addInitScript(() => {
      const prototype = WebGL2RenderingContext.prototype as unknown as { getExtension(name: string): unknown };
      const original = prototype.getExtension;
      prototype.getExtension = function (this: WebGL2RenderingContext, name: string) {
        return name === 'EXT_disjoint_timer_query_webgl2' ? null : original.call(this, name);
      };
    });
    await openLesson(page, '?step=workbench&lang=en');
    await quickPanel(page, ['reference', 'no-normalize'], { repeats: 11, synthetic: [256] });
    await page.locator('#cost-measure').click();
    await expect(page.locator('#cost-status')).toHaveText(/^Measured 2 choices on /, { timeout: 90_000 });
    await expect(page.locator('#cost-harness')).toContainText(
      'the CPU’s clock until a one-pixel readPixels returns, as this browser offers no GPU timer',
    );
    const [reference] = await kept(page);
    expect(reference.timing!.method).toBe('cpu-readback');
    const loop = reference.timing!.probes.find((p) => p.id === 'loop-256')!;
    expect(loop.ratio!.low).toBeGreaterThan(1);
  });

  test('the normal matrix matches a non-uniformly scaled cube where mat3(model) does not; the sphere measures re-orthogonalising T', async ({
    page,
  }) => {
    test.setTimeout(180_000);
    await openLesson(page, '?step=workbench');
    const ids = [
      'sphere',
      'sphere-no-reorthogonalize',
      'sphere-derivative-tbn',
      'scaled-normal-matrix',
      'scaled-derivative-tbn',
      'scaled-model-matrix',
    ];
    const results = await page.evaluate((ids) => window.normalMapLab!.measure({ ids, timing: false }), ids);
    const angle = Object.fromEntries(results.map((r) => [r.id, r.accuracy.meanAngle]));
    expect(Object.keys(angle).sort()).toEqual([...ids].sort());
    for (const r of results) {
      expect(r.accuracy.pixels).toBeGreaterThan(5_000);
      expect(r.time).toBeNull(); // asked not to time
    }
    // Measured (SwiftShader): scaled cube, normal matrix 0.00001°, the lesson's mat3(model) 35.6°;
    // sphere 0.060° re-orthogonalised, 0.056° not (the 48×24 tessellation dominates), derivatives 0.42°.
    expect(angle['scaled-normal-matrix']).toBeLessThan(0.01);
    expect(angle['scaled-model-matrix']).toBeGreaterThan(10);
    expect(angle.sphere).toBeLessThan(0.5);
    expect(angle['sphere-no-reorthogonalize']).toBeLessThan(0.5);
    expect(Math.abs(angle.sphere - angle['sphere-no-reorthogonalize'])).toBeGreaterThan(1e-4); // the define changes the frame
    expect(angle['sphere-derivative-tbn']).toBeGreaterThan(2 * angle.sphere); // a flat frame per triangle
  });

  test('our pipeline and three.js draw the same cube: pixel difference and frame-time ratio', async ({ page }) => {
    test.setTimeout(120_000);
    await openLesson(page, '?step=workbench');
    const result = await page.evaluate(() => window.normalMapLab!.compareWithThree());
    // Measured: 0.05 levels on average, 0.12 % of pixels (antialiased edges) more than 8 levels apart.
    expect(result.meanLevelDifference).toBeLessThan(1);
    expect(result.differingPixels).toBeLessThan(0.01);
    expect(result.frameTimeRatio).toBeGreaterThan(0);
    expect(Number.isFinite(result.frameTimeRatio)).toBe(true);
  });

  test('npm run bench -- --small finishes and writes its four files, the intervals in them, the distant highlight with them', () => {
    test.setTimeout(300_000);
    const out = mkdtempSync(join(tmpdir(), 'nml-bench-'));
    // Serves the dist/ this test run already built, rather than rebuilding it under the other tests.
    // Playwright's NODE_OPTIONS (its own module loader) must not reach the child processes.
    const { NODE_OPTIONS: _, ...env } = process.env;
    const run = spawnSync('npx', ['tsx', 'scripts/bench.ts', '--small', '--out', out], {
      encoding: 'utf8',
      timeout: 280_000,
      env: { ...env, NML_SKIP_BUILD: '1' },
    });
    expect(run.status, run.stderr).toBe(0);
    for (const file of ['results.json', 'highlight-results.json', 'results.md', 'plot.svg']) expect(existsSync(join(out, file))).toBe(true);
    const results = JSON.parse(readFileSync(join(out, 'results.json'), 'utf8')) as {
      meta: { renderer: string; preset: string };
      timing: { probes: Array<{ id: string; ratio: { low: number; high: number } | null }> };
      shader: Array<{ id: string; timing?: unknown }>;
      three: { meanLevelDifference: number };
      cpu: Array<{ method: string }>;
    };
    expect(results.meta).toMatchObject({ preset: 'quick', renderer: expect.stringMatching(/\w/) as unknown as string });
    expect(results.shader).toHaveLength(COST_VARIANTS.length);
    expect(results.shader.every((r) => r.timing === undefined)).toBe(true); // the run once, at the top
    expect(results.timing.probes.find((p) => p.id === 'loop-256')!.ratio!.low).toBeGreaterThan(1);
    expect(results.three.meanLevelDifference).toBeLessThan(1);
    expect(results.cpu.map((r) => r.method)).toEqual(
      expect.arrayContaining(['per-face (the lesson)', 'generateTangents (per vertex)', 'MikkTSpace (three.js port)']),
    );
    const markdown = readFileSync(join(out, 'results.md'), 'utf8');
    expect(markdown).toContain('× reference, magnified (95 % CI)');
    expect(markdown).toMatch(/× \d+\.\d\d \(\d+\.\d\d–\d+\.\d\d\)/);
    expect(readFileSync(join(out, 'plot.svg'), 'utf8')).toMatch(/^<svg/);
    // The distant highlight: every case against the truth, each effect timed by the same harness.
    const highlight = JSON.parse(readFileSync(join(out, 'highlight-results.json'), 'utf8')) as {
      figures: Record<string, { meanError: number; flicker: number; pixels: number }>;
      time: Array<{ id: string; time: { magnified: { ratio: { low: number; high: number } | null } } | null }>;
    };
    expect(Object.keys(highlight.figures)).toHaveLength(12); // three maps × four effects
    expect(Object.keys(highlight.figures)).toEqual(expect.arrayContaining(['rgba8/off', 'bc1/toksvig', 'bc5/geometric', 'bc5/both']));
    for (const f of Object.values(highlight.figures)) expect(f.pixels).toBeGreaterThan(300);
    expect(highlight.time.map((r) => r.id)).toEqual(['specular', 'toksvig', 'geometric-aa']);
    for (const row of highlight.time) expect(row.time!.magnified.ratio!.low).toBeLessThanOrEqual(row.time!.magnified.ratio!.high);
    expect(markdown).toContain('## A distant highlight: specular anti-aliasing');
  });
});
