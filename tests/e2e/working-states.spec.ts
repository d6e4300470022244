/**
 * Every "working…" state ends: a progress bar, a "measuring…" label or a "compiling…" status is
 * on screen only while its work runs; when the work ends, is cancelled or fails, the page says
 * so once and the working state goes away.
 */
import { expect, test, type Page } from '@playwright/test';
import { normalMapPng, openEditor, openLesson, setEditorText, settle } from './helpers';

/** How many items of a message list match. */
async function count(page: Page, list: string, text: RegExp): Promise<number> {
  return page.locator(`${list} li`).filter({ hasText: text }).count();
}

test.describe('the encoder’s progress bar', () => {
  test('done: the bar shows while a map encodes, then goes, and the page says once that it is shown', async ({ page }) => {
    await openLesson(page, '?step=workbench&lang=en');
    await page.setInputFiles('#map-file', { name: 'bumps.png', mimeType: 'image/png', buffer: normalMapPng(128) });
    await expect(page.locator('#work')).toBeVisible();
    await expect.poll(() => page.evaluate(() => window.normalMapLab!.maps().name), { timeout: 60_000 }).toBe('bumps.png');
    await expect(page.locator('#work')).toBeHidden();
    await expect.poll(() => count(page, '#work-messages', /Now showing bumps\.png/)).toBe(1);
    await page.waitForTimeout(500);
    expect(await count(page, '#work-messages', /Now showing bumps\.png/)).toBe(1);
    await expect(page.locator('#work')).toBeHidden();
  });

  test('after the page loads and its maps are ready, no bar stays', async ({ page }) => {
    await openLesson(page, '?step=workbench&lang=en');
    await expect.poll(() => page.evaluate(() => window.normalMapLab!.maps().busy), { timeout: 60_000 }).toBe(false);
    await expect(page.locator('#work')).toBeHidden();
    await expect(page.locator('#work-label')).toHaveText('');
  });

  test('cancelled: the bar goes and the page says once that it was cancelled', async ({ page }) => {
    await openLesson(page, '?step=workbench&lang=en');
    await page.getByLabel('Encoder effort').selectOption('high');
    await page.setInputFiles('#map-file', { name: 'big.png', mimeType: 'image/png', buffer: normalMapPng(1024, 'grazing') });
    await expect(page.locator('#work')).toBeVisible();
    await page.locator('#cancel').click();
    await expect(page.locator('#work')).toBeHidden();
    await expect.poll(() => count(page, '#work-messages', /Cancelled big\.png/)).toBe(1);
    await page.waitForTimeout(500);
    expect(await count(page, '#work-messages', /Cancelled big\.png/)).toBe(1);
    expect(await page.evaluate(() => window.normalMapLab!.maps().name)).toBe('wavy');
  });

  test('failed: a file that is no image ends the work with one message', async ({ page }) => {
    await openLesson(page, '?step=workbench&lang=en');
    await page.setInputFiles('#map-file', { name: 'notes.png', mimeType: 'image/png', buffer: Buffer.from('not a picture at all') });
    await expect.poll(() => count(page, '#work-messages', /notes\.png could not be used/)).toBe(1);
    await expect(page.locator('#work')).toBeHidden();
    await page.waitForTimeout(500);
    expect(await count(page, '#work-messages', /notes\.png could not be used/)).toBe(1);
  });
});

test.describe('the cost panel’s “measuring…”', () => {
  async function openPanel(page: Page, measure: 'small' | 'fail'): Promise<void> {
    await openLesson(page, '?step=workbench&lang=en');
    await page.evaluate((measure) => {
      const lab = window.normalMapLab!;
      const real = lab.measure.bind(lab);
      lab.measure =
        measure === 'fail'
          ? () => Promise.reject(new Error('a planted failure'))
          : (options) => real({ ...options, ids: ['reference', 'no-normalize'], repeats: 2, drawsPerSample: 2 });
    }, measure);
    await page.locator('#cost-panel summary').click();
  }

  test('done: the label says measuring while it runs, then what was measured', async ({ page }) => {
    test.setTimeout(120_000);
    await openPanel(page, 'small');
    await page.locator('#cost-measure').click();
    await expect(page.locator('#cost-status')).toHaveText(/Measuring/);
    await expect(page.locator('#cost-status')).toHaveText(/^Measured 2 choices on /, { timeout: 90_000 });
    await expect(page.locator('#cost-stop')).toBeHidden();
    await expect(page.locator('#cost-table tbody tr')).toHaveCount(2);
  });

  test('cancelled: Stop ends the measurement and says so', async ({ page }) => {
    test.setTimeout(120_000);
    await openLesson(page, '?step=workbench&lang=en');
    await page.locator('#cost-panel summary').click();
    await page.locator('#cost-measure').click();
    await expect(page.locator('#cost-status')).toHaveText(/Measuring/);
    await page.locator('#cost-stop').click();
    await expect(page.locator('#cost-status')).toHaveText(/stopped/i, { timeout: 60_000 });
    await expect(page.locator('#cost-stop')).toBeHidden();
    await expect(page.locator('#cost-measure')).toBeEnabled();
  });

  test('failed: the label says why, once', async ({ page }) => {
    await openPanel(page, 'fail');
    await page.locator('#cost-measure').click();
    await expect(page.locator('#cost-status')).toHaveText('The measurement failed: a planted failure');
    await expect(page.locator('#cost-stop')).toBeHidden();
  });
});

test.describe('the editor’s “compiling…”', () => {
  test('done and failed: the status gives the result of that very text', async ({ page }) => {
    await openEditor(page);
    const original = await page.evaluate(() => window.normalMapLab!.lesson.currentText());
    await setEditorText(page, `${original}\nnot glsl;\n`);
    await expect(page.locator('#compile-status')).toHaveText(/1 error/);
    // The same broken text again: a cached failure is still an answer.
    await page.keyboard.press('ControlOrMeta+Enter');
    await expect(page.locator('#compile-status')).toHaveText(/1 error/);
    await setEditorText(page, original);
    await expect(page.locator('#compile-status')).toHaveText(/compiled in \d+ ms/);
    await page.keyboard.press('ControlOrMeta+Enter');
    await expect(page.locator('#compile-status')).toHaveText(/compiled in \d+ ms|no change/);
  });

  test('while the GPU context is lost a compile says it waits for the GPU, and gets its answer when the context returns', async ({
    page,
  }) => {
    await openEditor(page);
    const original = await page.evaluate(() => window.normalMapLab!.lesson.currentText());
    await page.evaluate(() => {
      const lose = window.normalMapLab!.renderer.gl.getExtension('WEBGL_lose_context')!;
      (window as unknown as { lose: WEBGL_lose_context }).lose = lose;
      lose.loseContext();
    });
    await expect(page.locator('#status')).toContainText('context was lost');
    await setEditorText(page, `${original}\n// an edit while the GPU is away\n`);
    await expect(page.locator('#compile-status')).toHaveText(/waiting for the GPU/i);
    await page.evaluate(() => (window as unknown as { lose: WEBGL_lose_context }).lose.restoreContext());
    await expect(page.locator('#compile-status')).toHaveText(/compiled in \d+ ms/);
    await settle(page);
  });
});
