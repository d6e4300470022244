/**
 * Reachable by everyone: axe-core finds no serious or critical violation on each main view,
 * every control is reached by Tab with a visible focus, and a reduced-motion preference stops
 * every animation (the editor's blinking caret is the one the page has).
 */
import { expect, test, type Page } from '@playwright/test';
import { normalMapPng, openLesson, seriousViolations, settle } from './helpers';

async function openEverything(page: Page): Promise<void> {
  await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
  await page.evaluate(() => document.querySelectorAll('details').forEach((d) => (d.open = true)));
  await settle(page);
}

test.describe('accessibility', () => {
  test('the lesson as it opens: no serious or critical violation', async ({ page }) => {
    await openLesson(page, '?step=workbench&lang=en');
    await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
    expect(await seriousViolations(page)).toEqual([]);
  });

  test('every panel open, in Spanish, with a shader error showing: no serious or critical violation', async ({ page }) => {
    await openLesson(page, '?step=tbn&lang=es');
    await openEverything(page);
    await page.locator('.cm-content').click();
    await page.keyboard.press('ControlOrMeta+End');
    await page.keyboard.insertText('\nnot glsl');
    await expect(page.locator('#compile-status')).toHaveText(/\d+ err/);
    expect(await seriousViolations(page)).toEqual([]);
  });

  test('the workbench with a map of one’s own measured: no serious or critical violation', async ({ page }) => {
    test.setTimeout(120_000);
    await openLesson(page, '?step=workbench&lang=en');
    await openEverything(page);
    await page.setInputFiles('#map-file', { name: 'bumps.png', mimeType: 'image/png', buffer: normalMapPng(64) });
    await expect.poll(() => page.evaluate(() => window.normalMapLab!.maps().name), { timeout: 60_000 }).toBe('bumps.png');
    await page.getByRole('button', { name: 'Measure every format' }).click();
    await expect(page.locator('#numbers tbody tr')).not.toHaveCount(0, { timeout: 60_000 });
    await settle(page);
    expect(await seriousViolations(page)).toEqual([]);
  });

  test('Tab reaches every control, each with a visible focus', async ({ page }) => {
    await openLesson(page, '?step=workbench&lang=en');
    await openEverything(page);
    // Opening the workbench measures the maps; its progress row (and Cancel) shows only meanwhile.
    await expect.poll(() => page.evaluate(() => window.normalMapLab!.maps().busy), { timeout: 60_000 }).toBe(false);
    await settle(page);
    const controls = await page.evaluate(() => {
      const candidates = document.querySelectorAll<HTMLElement>(
        'a[href], button, input, select, textarea, summary, [tabindex]:not([tabindex="-1"]), [contenteditable="true"]',
      );
      const inEditor = document.getElementById('editor')!.shadowRoot!.querySelectorAll<HTMLElement>('[contenteditable="true"]');
      return [...candidates, ...inEditor]
        .filter((e) => !(e as HTMLButtonElement).disabled && e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden')
        .map((e) => `${e.tagName.toLowerCase()}#${e.id || e.className || e.getAttribute('aria-label')}`);
    });
    expect(controls.length, 'controls to reach').toBeGreaterThan(0);
    const reached: string[] = [];
    const invisible: string[] = [];
    await page.locator('body').focus();
    for (let i = 0; i < controls.length + 5; i++) {
      await page.keyboard.press('Tab');
      await page.waitForTimeout(50); // CodeMirror marks its frame focused just after the focus event
      const focus = await page.evaluate(() => {
        let element = document.activeElement as HTMLElement | null;
        while (element?.shadowRoot?.activeElement) element = element.shadowRoot.activeElement as HTMLElement;
        if (!element || element === document.body) return null;
        // The focus ring may be drawn on the element or on the editor's frame around it.
        const framed = element.closest('.cm-editor') ?? element;
        const style = getComputedStyle(framed);
        const visible =
          (style.outlineStyle !== 'none' && parseFloat(style.outlineWidth) > 0) ||
          style.boxShadow !== 'none' ||
          (element.tagName === 'g' && getComputedStyle(element.querySelector('circle')!).strokeWidth !== '0px');
        const name = `${element.tagName.toLowerCase()}#${element.id || element.className || element.getAttribute('aria-label')}`;
        return { name, visible };
      });
      if (!focus) continue;
      if (reached.includes(focus.name) && focus.name === reached[0]) break; // wrapped round
      if (!reached.includes(focus.name)) reached.push(focus.name);
      if (!focus.visible) invisible.push(focus.name);
      // Tab inside the editor indents; Escape then Tab leaves it (CodeMirror's rule, said in the page).
      if (focus.name.startsWith('div#cm-content') || focus.name.includes('cm-content')) await page.keyboard.press('Escape');
    }
    expect(invisible).toEqual([]);
    expect(controls.filter((c) => !reached.includes(c))).toEqual([]);
  });

  test('with reduced motion nothing animates, not even the editor’s caret', async ({ browser }) => {
    for (const reducedMotion of ['no-preference', 'reduce'] as const) {
      const context = await browser.newContext({ reducedMotion, viewport: { width: 1100, height: 800 } });
      const page = await context.newPage();
      await openLesson(page, '?step=workbench&lang=en');
      await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
      await page.locator('.cm-content').click();
      await page.waitForTimeout(300);
      const running = await page.evaluate(() => {
        const root = document.getElementById('editor')!.shadowRoot!;
        const animations = [...document.getAnimations(), ...root.getAnimations()];
        return animations.filter((a) => a.playState === 'running').length;
      });
      // Without the preference the caret blinks: the check can see an animation when there is one.
      if (reducedMotion === 'reduce') expect(running).toBe(0);
      else expect(running).toBeGreaterThan(0);
      await context.close();
    }
  });
});
