/**
 * The first frame waits only for what it draws: the textures on screen are asked for at once,
 * beside the colour texture and the figures, not after them; the programs are built while they
 * travel; the error pictures (the workbench's panel) wait for the first frame; and the first
 * frame waits neither for the page's texts nor for its panels.
 * Orders of events, read from the browser's resource timing: no durations are asserted.
 */
import { expect, test } from '@playwright/test';
import { currentShader, openEditor, openLesson } from './helpers';

interface Fetch {
  name: string;
  start: number;
  end: number;
}

async function fetches(page: import('@playwright/test').Page): Promise<{ list: Fetch[]; firstFrameAt: number }> {
  return page.evaluate(() => ({
    list: performance.getEntriesByType('resource').map((entry) => {
      const timing = entry as PerformanceResourceTiming;
      return { name: new URL(timing.name).pathname.split('/').pop() ?? '', start: timing.startTime, end: timing.responseEnd };
    }),
    firstFrameAt: window.normalMapLab!.firstFrameAt!,
  }));
}

test.describe('the first frame waits only for what it draws', () => {
  for (const [query, textures] of [
    ['?step=workbench', ['wavy-bc1.dds', 'wavy-bc1-xy.dds']],
    ['?step=diffuse&map=tiles', []],
    ['?step=tbn&map=rock', ['rock-bc1.dds']],
  ] as const) {
    test(`${query || 'the free lab'}: the textures on screen are fetched beside the colour, the error pictures after the first frame`, async ({
      page,
    }) => {
      await openLesson(page, query);
      const { list, firstFrameAt } = await fetches(page);
      const colour = list.find((f) => f.name.endsWith('-color.png'));
      expect(colour, 'the colour texture was fetched').toBeDefined();
      for (const name of textures) {
        const texture = list.find((f) => f.name === name);
        expect(texture, `${name} was fetched`).toBeDefined();
        // Asked for before the colour texture had even arrived: not queued behind it.
        expect(texture!.start).toBeLessThan(colour!.end);
      }
      const drawnOnly = list
        .filter((f) => f.name.endsWith('.dds') || f.name.endsWith('.ktx2'))
        .map((f) => f.name)
        .sort();
      expect(drawnOnly, 'no texture the view does not show').toEqual([...textures].sort());
      // Each texture on screen brings its error picture once the first frame is drawn; a view with
      // no normal map on screen (the diffuse step) asks for none.
      const expected = textures.map((name) => name.replace(/\.dds$/, '-error.png')).sort();
      const errorPictures = async () => (await fetches(page)).list.filter((f) => f.name.endsWith('-error.png'));
      await expect
        .poll(async () => (await errorPictures()).map((f) => f.name).sort(), {
          message: 'the error pictures of the textures on screen were fetched',
        })
        .toEqual(expected);
      for (const picture of await errorPictures()) {
        expect(picture.start, `${picture.name} waits for the first frame`).toBeGreaterThanOrEqual(firstFrameAt);
      }
    });
  }

  test('with the error view on, the first frame shows the error pictures: they are not held back', async ({ page }) => {
    await openLesson(page, '?step=workbench&fx=diffuse,normalMap,errorView');
    const { list, firstFrameAt } = await fetches(page);
    const pictures = list.filter((f) => f.name.endsWith('-error.png'));
    expect(pictures.map((f) => f.name).sort()).toEqual(['wavy-bc1-error.png', 'wavy-bc1-xy-error.png']);
    // Fetched for the first frame, not after it (nor after the few seconds' net).
    for (const picture of pictures) expect(picture.end).toBeLessThan(firstFrameAt);
  });

  test('the programs are built before the textures arrive, so the first frame only uploads and draws', async ({ page }) => {
    // Hold the normal maps back until the page has had time to build its programs.
    let release: () => void = () => {};
    const held = new Promise<void>((resolve) => (release = resolve));
    await page.route('**/*.dds', async (route) => {
      await held;
      await route.continue();
    });
    await page.goto('./?step=workbench');
    await page.waitForFunction(() => window.normalMapLab?.renderer != null || document.querySelector('#status li') !== null);
    // Nothing is drawn while the maps are held, yet both programs of the split view are built.
    await expect.poll(() => page.evaluate(() => window.normalMapLab?.renderer.stats.programBuilds ?? 0)).toBeGreaterThanOrEqual(2);
    expect(await page.evaluate(() => window.normalMapLab!.renderer.stats.frames)).toBe(0);
    const builds = await page.evaluate(() => window.normalMapLab!.renderer.stats.programBuilds);
    release();
    await page.waitForFunction(() => window.normalMapLab!.firstFrameAt != null);
    expect(await page.evaluate(() => window.normalMapLab!.renderer.stats.programBuilds)).toBe(builds);
  });

  test('the first picture does not wait for the page’s texts or its panels; the page is built after it', async ({ page }) => {
    // Hold the page's texts back: the panels cannot be built without them.
    let release: () => void = () => {};
    const held = new Promise<void>((resolve) => (release = resolve));
    let asked = false;
    await page.route(/\/assets\/(en|es)-[\w-]+\.js$/, async (route) => {
      asked = true;
      await held;
      await route.continue();
    });
    await page.goto('./?step=workbench&lang=en');
    await page.waitForFunction(() => performance.getEntriesByName('first-lit-frame').length > 0);
    expect(asked, 'the texts were asked for (and are held)').toBe(true);
    // Drawn, yet the page is not built: no debugging handle, no lesson text.
    expect(await page.evaluate(() => window.normalMapLab === undefined)).toBe(true);
    await expect(page.locator('#step-title')).toHaveText('');
    release();
    await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
    const { firstFrameAt, mark, frames } = await page.evaluate(() => ({
      firstFrameAt: window.normalMapLab!.firstFrameAt!,
      mark: performance.getEntriesByName('first-lit-frame')[0].startTime,
      frames: window.normalMapLab!.renderer.stats.frames,
    }));
    expect(firstFrameAt, 'the handle gives the time the picture was drawn').toBe(mark);
    expect(frames).toBeGreaterThanOrEqual(1);
    await expect(page.locator('#compile-status')).toHaveText(/compiled in \d+ ms/);
  });
});

test('the first frame asks the GPU process for no shader log; a warning the compiler gives still reaches the page', async ({ page }) => {
  // A saved text that links with a warning (an extension no GPU has, asked for with `enable`).
  // It is new to this browser: Chrome does not compile a text again, and gives an empty log then.
  await openEditor(page);
  const warned = `#extension GL_LAB_no_such_extension : enable\n// ${test.info().testId} ${Date.now()}\n${await currentShader(page)}`;
  await page.evaluate((text) => localStorage.setItem('normal-map-lab:step:tbn', JSON.stringify({ version: 1, text })), warned);
  await page.addInitScript(() => {
    const read = WebGL2RenderingContext.prototype.getShaderInfoLog;
    const counts = { beforeFirstFrame: 0, all: 0 };
    (window as unknown as { logReads: typeof counts }).logReads = counts;
    WebGL2RenderingContext.prototype.getShaderInfoLog = function (shader) {
      counts.all++;
      if (performance.getEntriesByName('first-lit-frame').length === 0) counts.beforeFirstFrame++;
      return read.call(this, shader);
    };
  });
  await page.reload();
  await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
  expect(await currentShader(page)).toBe(warned);
  await expect(page.locator('#compile-status')).toHaveText(/1 warning/);
  const reads = await page.evaluate(() => (window as unknown as { logReads: { beforeFirstFrame: number; all: number } }).logReads);
  expect(reads.beforeFirstFrame, 'no log was read before the first frame').toBe(0);
  expect(reads.all, 'the logs were read after it').toBeGreaterThan(0);
});
