/**
 * A saved or shared shader that does not build must never lock the lesson: the step's own
 * shader draws in its place, the editor opens with the student's text and its diagnostics,
 * Reset step brings the original back as one undoable edit. And the editor never waits on the
 * picture: without WebGL2, or with the context lost before the first frame, the lesson text
 * and the editor load and the page says in words why nothing is drawn.
 */
import { expect, test, type Page } from '@playwright/test';
import { encodeShare } from '../../src/editor/share';
import { canvasShot, currentShader, differingFraction, erroredLines, openLesson, settle } from './helpers';

const STEP_IDS = ['colour', 'diffuse', 'no-tbn', 'tbn', 'normalize', 'z-stripped', 'workbench'] as const;
const STORAGE_PREFIX = 'normal-map-lab:step:';

/** Texts a student can leave behind, each with the line its first error belongs on. */
const BROKEN: ReadonlyArray<{ kind: string; make(original: string): string; errorLine(text: string): number }> = [
  {
    kind: 'does not compile',
    make: (original) => `${original.replace(/\s*$/, '')}\nthis is not glsl at all;\n`,
    errorLine: (text) => text.split('\n').findIndex((line) => line.startsWith('this is not glsl')) + 1,
  },
  {
    // Compiles on its own; the linker refuses an input the vertex shader never writes.
    kind: 'compiles but does not link',
    make: (original) =>
      `in highp vec3 v_notFromTheVertexShader;\n${original.replaceAll('void main() {', 'void main() {\n  if (v_notFromTheVertexShader.x > 1e30) discard;')}`,
    errorLine: () => 1, // a link log has no line: it goes on the first line
  },
  { kind: 'is empty', make: () => '', errorLine: () => 1 },
];

async function waitForEditor(page: Page): Promise<void> {
  await page.waitForFunction(() => window.normalMapLab?.editorReady === true);
}

/** The error-marked lines once `line` is scrolled into the editor's view (CodeMirror draws only what is visible). */
async function markedLines(page: Page, line: number): Promise<number[]> {
  await page.locator('.cm-content').click();
  await page.keyboard.press(line === 1 ? 'ControlOrMeta+Home' : 'ControlOrMeta+End');
  return erroredLines(page);
}

async function storeText(page: Page, step: string, text: string): Promise<void> {
  await page.evaluate(([key, text]) => localStorage.setItem(key, JSON.stringify({ version: 1, text })), [
    STORAGE_PREFIX + step,
    text,
  ] as const);
}

test.describe('a saved shader that does not build', () => {
  for (const id of STEP_IDS) {
    test(`step ${id}: each broken text draws the step's own shader, opens in the editor with its errors, and Reset restores it`, async ({
      page,
    }) => {
      await openLesson(page, `?step=${id}&lang=en`);
      await waitForEditor(page);
      const original = await currentShader(page);
      const reference = await canvasShot(page);
      for (const broken of BROKEN) {
        const text = broken.make(original);
        await storeText(page, id, text);
        await page.reload();
        await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
        await waitForEditor(page);
        await settle(page);
        expect(await currentShader(page), broken.kind).toBe(text);
        await expect(page.locator('#compile-status'), broken.kind).toHaveText(/\d+ errors?/);
        await expect.poll(() => markedLines(page, broken.errorLine(text)), { message: broken.kind }).toContain(broken.errorLine(text));
        // The step's own shader draws in place of the broken one: the picture of a clean load.
        expect(differingFraction(reference, await canvasShot(page)), broken.kind).toBeLessThan(0.001);
        await expect(page.locator('#status'), broken.kind).toContainText('the step’s own shader');
      }
      // Reset is one undoable edit: the original back, then Ctrl+Z the student's text.
      const last = BROKEN.at(-1)!.make(original);
      await page.locator('#reset-step').click();
      await expect.poll(() => currentShader(page)).toBe(original);
      await expect(page.locator('#compile-status')).toHaveText(/compiled in \d+ ms/);
      await page.locator('.cm-content').click();
      await page.keyboard.press('ControlOrMeta+z');
      await expect.poll(() => currentShader(page)).toBe(last);
    });
  }

  test('a share link whose text does not compile opens in the editor, and the step’s own shader draws', async ({ page }) => {
    await openLesson(page, '?step=tbn&lang=en');
    await waitForEditor(page);
    const original = await currentShader(page);
    const reference = await canvasShot(page);
    const text = BROKEN[0].make(original);
    await page.goto('about:blank'); // a new document, not a hash change on the same one
    await page.goto(`./?step=tbn&lang=en#${encodeShare(text)}`);
    await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
    await waitForEditor(page);
    await settle(page);
    expect(await currentShader(page)).toBe(text);
    await expect.poll(() => markedLines(page, BROKEN[0].errorLine(text))).toContain(BROKEN[0].errorLine(text));
    expect(differingFraction(reference, await canvasShot(page))).toBeLessThan(0.001);
  });
});

test.describe('the editor never waits on the picture', () => {
  test('without WebGL2 the lesson text and the editor load, and the page says why nothing is drawn', async ({ page }) => {
    await page.addInitScript(() => {
      const getContext = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, kind: string, ...rest: unknown[]) {
        if (kind === 'webgl2') return null;
        return (getContext as (this: HTMLCanvasElement, kind: string, ...rest: unknown[]) => RenderingContext | null).call(
          this,
          kind,
          ...rest,
        );
      } as typeof getContext;
    });
    await page.goto('./?step=tbn&lang=en');
    await waitForEditor(page);
    await expect(page.locator('#step-title')).toHaveText(/TBN/);
    await expect(page.locator('#status')).toContainText('WebGL2');
    await expect(page.locator('#status')).toContainText('nothing is drawn');
    expect(await page.evaluate(() => window.normalMapLab!.firstFrameAt)).toBeNull();
    await expect(page.locator('.cm-content')).toContainText('cross(N, T)');
  });

  test('with the context lost before the first frame the editor loads, the page says so, and the picture comes with the context', async ({
    page,
  }) => {
    await page.addInitScript(() => {
      const getContext = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, kind: string, ...rest: unknown[]) {
        const context = (getContext as (this: HTMLCanvasElement, kind: string, ...rest: unknown[]) => RenderingContext | null).call(
          this,
          kind,
          ...rest,
        );
        if (kind === 'webgl2' && context && !(window as unknown as { lostOnce?: WEBGL_lose_context }).lostOnce) {
          const lose = (context as WebGL2RenderingContext).getExtension('WEBGL_lose_context')!;
          (window as unknown as { lostOnce?: WEBGL_lose_context }).lostOnce = lose;
          lose.loseContext();
        }
        return context;
      } as typeof getContext;
    });
    await page.goto('./?step=tbn&lang=en');
    await waitForEditor(page);
    await expect(page.locator('#status')).toContainText('context was lost');
    expect(await page.evaluate(() => window.normalMapLab!.firstFrameAt)).toBeNull();
    await page.evaluate(() => (window as unknown as { lostOnce: WEBGL_lose_context }).lostOnce.restoreContext());
    await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
    await expect(page.locator('#status')).not.toContainText('context was lost');
  });
});
