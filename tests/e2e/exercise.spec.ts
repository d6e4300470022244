/**
 * The exercise mode in a real browser (WebGL2 on SwiftShader): the check draws the student's
 * shader and the solution and compares them, so these tests type shaders into the editor and
 * press "Check my shader" as a student would. The texts come from the shader files and the
 * mistake catalogue (src/exercise/mistakes.ts), never from expected pictures.
 */
import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { mistakesOf, mistakeText } from '../../src/exercise/mistakes';
import type { Language } from '../../src/i18n/i18n';
import '../../src/i18n/sections';
import { shaderText } from '../../src/lesson/shader-text';
import {
  currentShader,
  frames,
  glError,
  openEditor,
  seriousViolations,
  setEditorText,
  settle,
  sharedPage,
  STEP_SHADER_FILES as FILES,
} from './helpers';

/** The files are templates (a marker per comment line); the page shows them in its language. */
const solutionOf = (step: string, lang: Language = 'en') => shaderText(readFileSync(`shaders/steps/${FILES[step]}`, 'utf8'), lang);
const starterOf = (step: string, lang: Language = 'en') => shaderText(readFileSync(`shaders/exercise/${FILES[step]}`, 'utf8'), lang);

interface Answer {
  kind: string;
  passed: boolean | null;
  mistake: string | null;
  exact: boolean | null;
  /** The largest share of a view's pixels whose read-back normal differs (null: unlit, or no comparison). */
  normalWorst: number | null;
}

/** Presses "Check my shader" and waits for its answer on the page. */
async function check(page: Page, name = 'Check my shader'): Promise<Answer> {
  const before = await page.evaluate(() => window.normalMapLab!.exercise!.lastResult);
  await page.getByRole('button', { name }).click();
  await page.waitForFunction(
    (old) => {
      const panel = window.normalMapLab!.exercise!;
      return panel.lastResult !== old && !document.querySelector<HTMLButtonElement>('#check-shader')!.disabled;
    },
    before,
    { timeout: 60_000 },
  );
  return page.evaluate(() => {
    const r = window.normalMapLab!.exercise!.lastResult!;
    return r.kind === 'compared'
      ? {
          kind: r.kind,
          passed: r.passed,
          mistake: r.mistake?.id ?? null,
          exact: r.mistake?.exact ?? null,
          normalWorst: r.comparison.normal?.worstShare ?? null,
        }
      : { kind: r.kind, passed: null, mistake: null, exact: null, normalWorst: null };
  });
}

async function openExercise(page: Page, step: string, lang = 'en'): Promise<void> {
  await openEditor(page, `?step=${step}&mode=exercise&lang=${lang}`);
}

test.describe('exercise mode: the check', () => {
  test.describe('every step, one after another on one page, as a student goes through them', () => {
    test.describe.configure({ mode: 'serial' });
    let page: Page;
    test.beforeAll(async ({ browser }, testInfo) => {
      page = await sharedPage(browser, testInfo);
    });
    test.afterAll(async () => {
      await page.context().close();
    });

    for (const [index, step] of Object.keys(FILES).entries()) {
      test(`${step}: the starter fails, each known mistake fails and is named, the solution passes`, async () => {
        test.setTimeout(240_000);
        // The first step opens the page; each later one is reached by its button in the step list.
        if (index === 0) await openExercise(page, step);
        else await page.locator(`#steps button[data-step="${step}"]`).click();
        await expect.poll(() => currentShader(page)).toBe(starterOf(step));
        expect(new URL(page.url()).searchParams.get('mode')).toBe('exercise');

        const starter = await check(page);
        expect(starter).toMatchObject({ kind: 'compared', passed: false });
        await expect(page.locator('.check-verdict')).toHaveText(/^✗ Not yet/);

        for (const mistake of mistakesOf(step)) {
          await setEditorText(page, mistakeText(solutionOf(step), mistake));
          const answer = await check(page);
          expect(answer, mistake.id).toMatchObject({ kind: 'compared', passed: false, mistake: mistake.id, exact: true });
          await expect(page.locator('.check-verdict')).toHaveText(/^✗ Not yet/);
          await expect(page.locator(`.check-mistake[data-mistake="${mistake.id}"] .mistake-name`)).toContainText(
            'It behaves exactly like a known mistake',
          );
          await expect(page.locator('#check-heat')).toBeVisible();
        }

        await setEditorText(page, solutionOf(step));
        const solved = await check(page);
        expect(solved).toMatchObject({ kind: 'compared', passed: true, mistake: null });
        expect(solved.normalWorst).toBe(step === 'colour' ? null : 0);
        await expect(page.locator('.check-verdict')).toHaveText(/^✓ Correct/);
        await expect(page.locator(`#steps button[data-step="${step}"] + .step-progress`)).toHaveAttribute('data-state', 'passed');
        expect(await glError(page)).toBe(0);
      });
    }
  });

  test('the same maths written another way passes; the known mistake is named in Spanish', async ({ page }) => {
    test.setTimeout(120_000);
    await openExercise(page, 'tbn', 'es');
    const solution = solutionOf('tbn', 'es'); // the student's text in Spanish: judged by its code alone
    // TBN · n as a sum of its columns, and the normal's renormalisation by hand.
    const rewritten = solution
      .replace('N = TBN * n;', 'N = n.x * T + n.y * B + n.z * N;')
      .replace('vec3 N = normalize(v_normal);', 'vec3 N = v_normal * inversesqrt(dot(v_normal, v_normal));');
    expect(rewritten).not.toBe(solution);
    await setEditorText(page, rewritten);
    expect(await check(page, 'Comprobar mi shader')).toMatchObject({ passed: true });
    await expect(page.locator('.check-verdict')).toHaveText(/^✓ Correcto/);
    await setEditorText(
      page,
      mistakeText(
        solution,
        mistakesOf('tbn').find((m) => m.id === 'cross-t-n')!,
      ),
    );
    const crossed = await check(page, 'Comprobar mi shader');
    expect(crossed).toMatchObject({ passed: false, mistake: 'cross-t-n' });
    // The normal read back from the axis lights sees it too: B reversed tilts most bumps the other way.
    expect(crossed.normalWorst).toBeGreaterThan(0.5);
    await expect(page.locator('.check-mistake')).toContainText(
      'Se comporta exactamente como un error conocido: cross(T, N) en lugar de cross(N, T)',
    );
    await expect(page.locator('.check-mistake')).toContainText('El producto vectorial cambia de signo');
    expect(await seriousViolations(page)).toEqual([]);
  });
});

test.describe('exercise mode: hostile and broken shaders', () => {
  test('a shader that loses the GPU context is reported, the text is kept, and the lab recovers', async ({ page }) => {
    test.setTimeout(120_000);
    await openExercise(page, 'tbn');
    const solution = solutionOf('tbn');
    await setEditorText(page, solution);
    await settle(page);
    // As a GPU that gives up on a draw: the context goes while the check reads its first pose back.
    await page.evaluate(() => {
      const gl = window.normalMapLab!.renderer.gl;
      const lose = gl.getExtension('WEBGL_lose_context')!;
      (window as unknown as { lose: WEBGL_lose_context }).lose = lose;
      const readPixels = gl.readPixels;
      let fired = false;
      Object.defineProperty(gl, 'readPixels', {
        value: (...args: unknown[]) => {
          if (!fired && args[5] === gl.FLOAT) {
            fired = true;
            lose.loseContext();
          }
          Reflect.apply(readPixels, gl, args);
        },
      });
    });
    expect(await check(page)).toMatchObject({ kind: 'context-lost' });
    await expect(page.locator('.check-problem')).toContainText('The GPU context was lost during the check');
    await expect(page.locator('#status')).toContainText('context was lost');
    expect(await currentShader(page)).toBe(solution);
    // The browser gives the context back: everything is rebuilt, the page draws, the check works.
    const drawn = await frames(page);
    await page.evaluate(() => (window as unknown as { lose: WEBGL_lose_context }).lose.restoreContext());
    await page.waitForFunction(() => window.normalMapLab!.renderer.stats.contextRestores === 1);
    await page.waitForFunction((n) => window.normalMapLab!.renderer.stats.frames > n, drawn);
    expect(await currentShader(page)).toBe(solution);
    expect(await check(page)).toMatchObject({ kind: 'compared', passed: true });
    expect(await glError(page)).toBe(0);
  });

  test('an endless loop never reaches the GPU: it is refused in words on its line, and the page keeps drawing', async ({ page }) => {
    test.setTimeout(90_000);
    await openExercise(page, 'diffuse');
    const lines = solutionOf('diffuse').split('\n');
    const at = lines.findIndex((l) => l.includes('float diffuse ='));
    lines.splice(at, 0, '  float spin = 0.0;', '  while (spin < 1.0) { spin *= 2.0; }');
    const text = lines.join('\n');
    await setEditorText(page, text);
    await expect(page.locator('#compile-status')).toHaveText(/1 error/);
    expect(await check(page)).toMatchObject({ kind: 'compile-error' });
    await expect(page.locator('.check-problem')).toHaveText(
      `Your shader does not compile, so it cannot be checked. The first error, on line ${at + 2}: The lab does not run while loops: their turns depend on the data and might never end, which freezes the page on a software GPU. Use a for loop with a fixed bound, such as for (int i = 0; i < 16; i++).`,
    );
    // The page answers and draws: the camera turns.
    const drawn = await frames(page);
    await page.locator('#view').focus();
    await page.keyboard.press('ArrowLeft');
    await page.waitForFunction((n) => window.normalMapLab!.renderer.stats.frames > n, drawn);
    expect(await currentShader(page)).toBe(text);
    // A for loop without a bound the lab can read, and one with too many turns, are refused too.
    await setEditorText(page, text.replace('while (spin < 1.0)', 'for (int i = 0; i < 100000; i++)'));
    expect(await check(page)).toMatchObject({ kind: 'compile-error' });
    await expect(page.locator('.check-problem')).toContainText('The loops take 100000 turns per pixel');
  });

  test('a text that does not compile gets its first error, on its line', async ({ page }) => {
    await openExercise(page, 'no-tbn');
    const lines = solutionOf('no-tbn').split('\n');
    const at = lines.findIndex((l) => l.includes('float diffuse ='));
    lines[at] = lines[at].replace('u_lightDirection', 'u_lightDirektion');
    await setEditorText(page, lines.join('\n'));
    expect(await check(page)).toMatchObject({ kind: 'compile-error' });
    await expect(page.locator('.check-problem')).toContainText(
      `does not compile, so it cannot be checked. The first error, on line ${at + 1}:`,
    );
    await expect(page.locator('.check-problem')).toContainText('u_lightDirektion');
  });

  test('a very long text is refused before anything is built, and kept', async ({ page }) => {
    await openExercise(page, 'colour');
    const long = `${solutionOf('colour')}\n// ${'a very long comment '.repeat(1600)}\n`;
    await setEditorText(page, long);
    expect(await check(page)).toMatchObject({ kind: 'refused' });
    await expect(page.locator('.check-problem')).toContainText(
      `This text is ${long.length} characters long; the check takes at most 30000`,
    );
    expect(await currentShader(page)).toBe(long);
  });

  test('a pose slower than the budget stops the check, which says so; with the budget back it passes', async ({ page }) => {
    await openExercise(page, 'colour');
    await setEditorText(page, solutionOf('colour'));
    await page.evaluate(() => (window.normalMapLab!.exercise!.poseBudgetMs = 0)); // every pose is "too slow"
    expect(await check(page)).toMatchObject({ kind: 'too-slow' });
    await expect(page.locator('.check-problem')).toContainText('(the limit is 0 ms), so the check stopped');
    await page.evaluate(() => (window.normalMapLab!.exercise!.poseBudgetMs = 2000));
    expect(await check(page)).toMatchObject({ kind: 'compared', passed: true });
  });
});

test.describe('exercise mode: modes, links and progress', () => {
  test('the switch shows the starter or the worked example, each text saved on its own; the links name the mode', async ({ page }) => {
    await openEditor(page, '?step=tbn&lang=en');
    const solution = solutionOf('tbn');
    expect(await currentShader(page)).toBe(solution);
    await expect(page.getByRole('radio', { name: 'Worked example' })).toBeChecked();
    await expect(page.locator('#mistake-row')).toBeVisible();
    await expect(page.getByRole('button', { name: 'Check my shader' })).toBeHidden();

    await page.getByRole('radio', { name: 'Exercise: you write it' }).check();
    await expect.poll(() => currentShader(page)).toBe(starterOf('tbn'));
    await expect(page.locator('#mistake-row')).toBeHidden(); // the starter has no SHOW_MISTAKE blocks
    await expect.poll(() => new URL(page.url()).searchParams.get('mode')).toBe('exercise');
    const mine = `${starterOf('tbn')}\n// my attempt\n`;
    await setEditorText(page, mine);

    await page.getByRole('radio', { name: 'Worked example' }).check();
    await expect.poll(() => currentShader(page)).toBe(solution);
    await expect.poll(() => new URL(page.url()).searchParams.get('mode')).toBeNull();
    await page.getByRole('radio', { name: 'Exercise: you write it' }).check();
    await expect.poll(() => currentShader(page)).toBe(mine);
    await expect.poll(() => new URL(page.url()).searchParams.get('mode')).toBe('exercise');

    await page.reload();
    await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
    expect(await currentShader(page)).toBe(mine);
    await expect(page.getByRole('link', { name: 'Link to the worked example' })).toHaveAttribute('href', '?step=tbn&mode=solution&lang=en');
    await expect(page.getByRole('link', { name: 'Link to this exercise' })).toHaveAttribute('href', '?step=tbn&mode=exercise&lang=en');
    await page.getByRole('link', { name: 'Link to the worked example' }).click();
    await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
    expect(await currentShader(page)).toBe(solution);
    // The free lab has no exercise: no switch.
    await page.getByRole('button', { name: 'Free lab' }).click();
    await expect(page.locator('#exercise-mode')).toBeHidden();
  });

  test('progress survives a reload, shows in the step list and the report, and corrupt storage is dropped with a word', async ({
    page,
  }) => {
    test.setTimeout(120_000);
    await openExercise(page, 'colour');
    await setEditorText(page, mistakeText(solutionOf('colour'), mistakesOf('colour')[1]));
    expect(await check(page)).toMatchObject({ passed: false });
    await expect(page.locator('#steps button[data-step="colour"] + .step-progress')).toHaveAttribute('data-state', 'tried');
    await setEditorText(page, solutionOf('colour'));
    expect(await check(page)).toMatchObject({ passed: true });

    await page.reload();
    await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
    const badge = page.locator('#steps button[data-step="colour"] + .step-progress');
    await expect(badge).toHaveAttribute('data-state', 'passed');
    await expect(badge).toHaveText('✓(passed)');
    await page.getByRole('button', { name: 'My progress' }).click();
    const report = page.getByRole('dialog', { name: 'My progress in the Normal Map Lab exercises' });
    await expect(report).toBeVisible();
    await expect(report.locator('tr[data-step="colour"] td').nth(1)).toHaveText('passed');
    await expect(report.locator('tr[data-step="colour"] td').nth(3)).toHaveText('2');
    await expect(report.locator('tr[data-step="tbn"] td').nth(1)).toHaveText('not tried');
    await expect(report).toContainText('1 of 6 exercises passed.');
    await page.getByRole('button', { name: 'Close' }).click();

    // Storage a hand or another version broke: the page works, what is not valid is gone, and it says so.
    for (const junk of [
      '}{',
      JSON.stringify({
        version: 1,
        steps: {
          colour: { passedAt: 'yesterday', checks: 1, lastCheckAt: Date.now(), lastPassed: true },
          tbn: { passedAt: null, checks: 3, lastCheckAt: Date.now(), lastPassed: false },
        },
      }),
    ]) {
      await page.evaluate((junk) => localStorage.setItem('normal-map-lab:progress', junk), junk);
      await page.reload();
      await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
      await expect(page.locator('#check-status')).toHaveText(/could not all be read/);
      await expect(page.locator('#steps button[data-step="colour"] + .step-progress')).toHaveCount(0);
    }
    await expect(page.locator('#steps button[data-step="tbn"] + .step-progress')).toHaveAttribute('data-state', 'tried');
    // And the next check is saved over it.
    await setEditorText(page, solutionOf('colour'));
    expect(await check(page)).toMatchObject({ passed: true });
    const stored = await page.evaluate(
      () => JSON.parse(localStorage.getItem('normal-map-lab:progress')!) as { steps: Record<string, { checks: number }> },
    );
    expect(Object.keys(stored.steps).sort()).toEqual(['colour', 'tbn']);
    expect(stored.steps.colour.checks).toBe(1);
  });
});
