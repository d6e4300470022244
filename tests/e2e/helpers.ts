import AxeBuilder from '@axe-core/playwright';
import { expect, type Browser, type Page, type TestInfo } from '@playwright/test';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import { testMap } from '../../src/assets/test-maps';
import { encodeNormalsRGBA8 } from '../../src/texture/normals/normal-map';

/**
 * A page that several tests of a serial describe walk through one after another (open it in
 * `beforeAll`, close its context in `afterAll`): in a context of its own (as axe-core asks), made
 * with the project's settings (base URL, viewport, service workers), which the browser alone would not apply.
 */
export async function sharedPage(browser: Browser, testInfo: TestInfo): Promise<Page> {
  const { baseURL, viewport, deviceScaleFactor, serviceWorkers } = testInfo.project.use;
  const context = await browser.newContext({ baseURL, viewport, deviceScaleFactor, serviceWorkers });
  return context.newPage();
}

/** Loads the lesson and waits for its first lit frame and for the frames to stop. */
export async function openLesson(page: Page, query = ''): Promise<void> {
  await page.goto(`./${query}`);
  await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
  await settle(page);
}

export async function frames(page: Page): Promise<number> {
  return page.evaluate(() => window.normalMapLab!.renderer.stats.frames);
}

/** Waits until no frame has been drawn for `quietMs`. */
export async function settle(page: Page, quietMs = 300): Promise<void> {
  let last = await frames(page);
  let since = Date.now();
  while (Date.now() - since < quietMs) {
    await page.waitForTimeout(50);
    const now = await frames(page);
    if (now !== last) {
      last = now;
      since = Date.now();
    }
  }
}

/** Waits for at least one more frame than `before`, then for quiet. */
export async function nextFrame(page: Page, before: number): Promise<void> {
  await page.waitForFunction((n) => window.normalMapLab!.renderer.stats.frames > n, before);
  await settle(page);
}

/**
 * Runs `shot` with the labels and the divider laid over the canvas hidden. Through element.style
 * (CSSOM), because the page's Content Security Policy refuses the <style> element that
 * Playwright's own `style` option would inject.
 */
export async function withoutOverlays<T>(page: Page, shot: () => Promise<T>): Promise<T> {
  const set = (hidden: boolean) =>
    page.evaluate((hidden) => {
      for (const element of document.querySelectorAll<HTMLElement>('.side-label, .divider')) {
        if (hidden) element.style.setProperty('visibility', 'hidden', 'important');
        else element.style.removeProperty('visibility');
      }
    }, hidden);
  await set(true);
  try {
    return await shot();
  } finally {
    await set(false);
  }
}

/** The canvas as drawn, without the labels and divider laid over it. */
export async function canvasShot(page: Page): Promise<PNG> {
  return PNG.sync.read(await withoutOverlays(page, () => page.locator('#view').screenshot()));
}

/** Fraction of pixels that differ beyond pixelmatch's colour threshold. */
export function differingFraction(a: PNG, b: PNG, threshold = 0.1): number {
  expect([a.width, a.height]).toEqual([b.width, b.height]);
  return pixelmatch(a.data, b.data, undefined, a.width, a.height, { threshold }) / (a.width * a.height);
}

export async function glError(page: Page): Promise<number> {
  return page.evaluate(() => window.normalMapLab!.renderer.gl.getError());
}

/** A PNG normal map of one of the test surfaces, as someone might bring one. */
export function normalMapPng(size: number, name: 'bumps' | 'grazing' = 'bumps'): Buffer {
  const png = new PNG({ width: size, height: size });
  png.data = Buffer.from(encodeNormalsRGBA8(testMap(name, size)));
  return PNG.sync.write(png);
}

/** axe-core's serious and critical findings on the page as it is (WCAG 2.1 A/AA and best practice). */
export async function seriousViolations(page: Page): Promise<string[]> {
  const results = await new AxeBuilder({ page }).withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'best-practice']).analyze();
  return results.violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map((v) => `${v.id} (${v.impact}): ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
}

/** Opens a lesson step and waits for its editor (loaded after the first frame). */
export async function openEditor(page: Page, query = '?step=tbn&lang=en'): Promise<void> {
  await openLesson(page, query);
  await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
  await settle(page);
}

/** Replaces the editor's whole text, as a student pasting would. */
export async function setEditorText(page: Page, text: string): Promise<void> {
  await page.locator('.cm-content').click();
  await page.keyboard.press('ControlOrMeta+a');
  await page.keyboard.insertText(text);
}

export async function currentShader(page: Page): Promise<string> {
  return page.evaluate(() => window.normalMapLab!.lesson.currentText());
}

/** The line numbers that carry an error marker in the lint gutter. */
export async function erroredLines(page: Page): Promise<number[]> {
  return page.evaluate(() => {
    const root = document.getElementById('editor')!.shadowRoot!; // the editor lives in a shadow root (see src/editor/editor.ts)
    const lines = [...root.querySelectorAll('.cm-gutterElement')].filter((g) => g.querySelector('.cm-lint-marker-error'));
    return lines.map((g) => {
      const top = (g as HTMLElement).offsetTop;
      const numbers = [...root.querySelectorAll('.cm-lineNumbers .cm-gutterElement')] as HTMLElement[];
      return Number(numbers.find((n) => n.offsetTop === top)?.innerText ?? NaN);
    });
  });
}

/** Each step's own shader, by step id: its file under shaders/steps/ (a template, see src/shader/shader-comments.ts). */
export const STEP_SHADER_FILES: Readonly<Record<string, string>> = {
  colour: '1-colour.frag',
  diffuse: '2-diffuse.frag',
  'no-tbn': '3-no-tbn.frag',
  tbn: '4-tbn.frag',
  normalize: '5-normalize.frag',
  'z-stripped': '6-z-stripped.frag',
};
