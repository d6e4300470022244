/**
 * The lesson's own address starts the lesson: a first visit without `?step=` opens step 1 with the
 * step list showing it, a returning student opens where they left off, and the Free lab is one
 * click away with a link of its own. These tests open the address without a step on purpose;
 * every other opening names its step.
 */
import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import '../../src/i18n/sections';
import { shaderText } from '../../src/lesson/shader-text';
import { currentShader, openLesson, STEP_SHADER_FILES } from './helpers';

const current = (page: Page) => page.locator('#steps button[aria-current="step"]');
const stepOf = (page: Page) => page.evaluate(() => window.normalMapLab!.lesson.currentStep().id);

test.describe('the lesson’s address', () => {
  test('a first visit opens step 1, shown in the step list, and the address then names it', async ({ page }) => {
    await openLesson(page, '?lang=en');
    expect(await stepOf(page)).toBe('colour');
    await expect(page.locator('#step-title')).toHaveText('1. The colour texel');
    await expect(current(page)).toHaveCount(1);
    await expect(current(page)).toHaveAttribute('data-step', 'colour');
    // Step 1's own short shader in the editor, not the Free lab's with every effect a #define.
    const text = await currentShader(page);
    expect(text).toBe(shaderText(readFileSync(`shaders/steps/${STEP_SHADER_FILES.colour}`, 'utf8'), 'en'));
    expect(text).not.toContain('#ifdef NORMAL_MAP');
    await expect.poll(() => new URL(page.url()).searchParams.get('step')).toBe('colour');
  });

  test('the Free lab is one click away and has its own link', async ({ page, context }) => {
    await openLesson(page, '');
    await page.locator('#steps button[data-step="workbench"]').click();
    await expect(current(page)).toHaveAttribute('data-step', 'workbench');
    await expect.poll(() => new URL(page.url()).searchParams.get('step')).toBe('workbench');
    // The address as it now reads, in another browser (nothing kept there): the Free lab again.
    const other = await context.browser()!.newContext({ viewport: { width: 1100, height: 800 }, serviceWorkers: 'block' });
    const fresh = await other.newPage();
    await fresh.goto(page.url());
    await fresh.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
    expect(await stepOf(fresh)).toBe('workbench');
    await other.close();
  });

  test('a returning student opens where they left off, in the mode they left it', async ({ page }) => {
    await openLesson(page, '?step=tbn&mode=exercise&lang=en');
    await page.locator('#steps button[data-step="normalize"]').click();
    await expect.poll(() => new URL(page.url()).searchParams.get('step')).toBe('normalize');
    await openLesson(page, '');
    expect(await stepOf(page)).toBe('normalize');
    await expect(current(page)).toHaveAttribute('data-step', 'normalize');
    expect(await page.evaluate(() => window.normalMapLab!.exercise!.mode)).toBe('exercise');
    await expect.poll(() => new URL(page.url()).searchParams.get('mode')).toBe('exercise');
  });

  test('with checks kept but no step: the first exercise not yet passed', async ({ page }) => {
    await page.addInitScript(() => {
      const at = Date.UTC(2026, 10, 1);
      localStorage.setItem(
        'normal-map-lab:progress',
        JSON.stringify({
          version: 1,
          steps: {
            colour: { passedAt: at, checks: 1, lastCheckAt: at, lastPassed: true },
            diffuse: { passedAt: at, checks: 2, lastCheckAt: at, lastPassed: true },
            'no-tbn': { passedAt: null, checks: 3, lastCheckAt: at, lastPassed: false },
          },
        }),
      );
    });
    await openLesson(page, '?lang=en');
    expect(await stepOf(page)).toBe('no-tbn');
    expect(await page.evaluate(() => window.normalMapLab!.exercise!.mode)).toBe('exercise');
  });

  test('a link that names a step or the Free lab opens exactly that, whatever this browser kept', async ({ page }) => {
    await openLesson(page, '?step=z-stripped&lang=en');
    await expect.poll(() => page.evaluate(() => localStorage.getItem('normal-map-lab:place'))).toContain('z-stripped');
    for (const step of ['workbench', 'diffuse', 'colour']) {
      await openLesson(page, `?step=${step}&lang=en`);
      expect(await stepOf(page)).toBe(step);
    }
  });

  test('whatever is stored, the address opens: a damaged place is dropped and step 1 opens', async ({ page }) => {
    await page.addInitScript(() => {
      if (sessionStorage.getItem('seeded')) return;
      sessionStorage.setItem('seeded', '1');
      localStorage.setItem('normal-map-lab:place', '{"version":1,"step":"<img src=x onerror=alert(1)>","mode":"exercise"}');
      localStorage.setItem('normal-map-lab:progress', '{not json');
    });
    await openLesson(page, '?lang=en');
    expect(await stepOf(page)).toBe('colour');
    await page.evaluate(() => localStorage.setItem('normal-map-lab:place', 'x'.repeat(100_000)));
    await openLesson(page, '?lang=en');
    expect(await stepOf(page)).toBe('colour');
  });
});
