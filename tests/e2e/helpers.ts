import { expect, type Page } from '@playwright/test';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';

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

/** The canvas as drawn, without the labels and divider laid over it. */
export async function canvasShot(page: Page): Promise<PNG> {
  return PNG.sync.read(await page.locator('#view').screenshot({ style: CANVAS_ONLY }));
}

export const CANVAS_ONLY = '.side-label, .divider { visibility: hidden !important; }';

/** Fraction of pixels that differ beyond pixelmatch's colour threshold. */
export function differingFraction(a: PNG, b: PNG, threshold = 0.1): number {
  expect([a.width, a.height]).toEqual([b.width, b.height]);
  return pixelmatch(a.data, b.data, undefined, a.width, a.height, { threshold }) / (a.width * a.height);
}

export async function glError(page: Page): Promise<number> {
  return page.evaluate(() => window.normalMapLab!.renderer.gl.getError());
}
