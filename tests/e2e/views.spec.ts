/**
 * The views that show a comparison: the difference view (each side against the uncompressed map, as
 * |difference| × k in the shaded picture) and the view each step opens on; step 6's opening view
 * shows DXT1's blocks: against the uncompressed map, at least 2 % of the cube's pixels on the
 * same side change by 8 levels or more.
 */
import { expect, test, type Page } from '@playwright/test';
import type { PNG } from 'pngjs';
import { canvasShot, differingFraction, frames, glError, nextFrame, openLesson, settle } from './helpers';

/**
 * Each side of the split in a canvas screenshot: its x range, a few pixels clear of the divider,
 * and the rows; both MARGIN pixels inside the canvas's edges, whose rounded corners (and a
 * screenshot's part-pixel row) show the page behind.
 */
const MARGIN = 8;
interface Sides {
  left: [number, number];
  right: [number, number];
  rows: [number, number];
}

async function sides(page: Page, shot: PNG): Promise<Sides> {
  const divider = await page.evaluate(() => window.normalMapLab!.scene().maps.divider);
  const at = divider * shot.width;
  return { left: [MARGIN, Math.floor(at) - 3], right: [Math.ceil(at) + 3, shot.width - MARGIN], rows: [MARGIN, shot.height - MARGIN] };
}

/** Per pixel of a strip, the largest channel of one screenshot (the difference view draws |difference| × k per channel). */
function channelMax(shot: PNG, [x0, x1]: [number, number], [y0, y1]: [number, number]): number[] {
  const out: number[] = [];
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * shot.width + x) * 4;
      out.push(Math.max(shot.data[i], shot.data[i + 1], shot.data[i + 2]));
    }
  }
  return out;
}

/** A frame after `change`, and the canvas then. */
async function after(page: Page, change: () => Promise<unknown>): Promise<PNG> {
  const before = await frames(page);
  await change();
  await nextFrame(page, before);
  return canvasShot(page);
}

test.describe('the difference view', () => {
  test('is zero on the side that shows the uncompressed map, and scales with k as min(255, k·d)', async ({ page }) => {
    await openLesson(page, '?step=z-stripped&lang=en');
    await after(page, () => page.locator('#map-left').selectOption('rgba8'));
    await expect(page.locator('#difference-legend')).toBeHidden();
    const at16 = await after(page, () => page.locator('#fx-differenceView').check());
    await expect(page.locator('#difference-legend')).toBeVisible();
    await expect(page.locator('#difference-legend-text')).toContainText('White: 16 of a channel’s 255 levels or more (k = 16)');
    const { left, right, rows } = await sides(page, at16);

    // Left: RGBA8 against RGBA8, the same program and texture: black (tolerance 1 level; measured 0).
    expect(Math.max(...channelMax(at16, left, rows))).toBeLessThanOrEqual(1);
    // Right: Z-stripped DXT1 against RGBA8: the highlight's blocks.
    const right16 = channelMax(at16, right, rows);
    const lit16 = right16.filter((v) => v > 0).length / right16.length;
    expect(lit16).toBeGreaterThan(0.3); // measured 0.62 (the strip holds background too, black here)

    // What the canvas draws, read exactly: a screenshot passes through the compositor, which
    // resamples the canvas to its CSS box (388.5 px high here) and so blends neighbouring rows.
    const frameAt = async (k: '4' | '16' | '64') => {
      await after(page, () => page.locator('#difference-scale').selectOption(k));
      await page.evaluate((k) => {
        const lab = window.normalMapLab!;
        const { width, height } = lab.renderer.gl.canvas;
        const frames = ((window as unknown as { differenceFrames?: Record<string, Uint8Array> }).differenceFrames ??= {});
        frames[k] = lab.renderer.offscreen.readRegion({ x: 0, y: 0, width, height }, { differenceView: true });
      }, k);
    };
    await frameAt('4');
    await expect(page.locator('#difference-legend-text')).toContainText('White: 64 of');
    await frameAt('64');
    await expect(page.locator('#difference-legend-text')).toContainText('White: 4 of');
    const at64 = await canvasShot(page);
    await frameAt('16');
    // Per pixel and channel, k·d clamped at 255: what k = 4 shows, times 4, is what k = 16 shows,
    // and times 16 what k = 64 shows (exact: the frames hold whole levels).
    const scaling = await page.evaluate(() => {
      const frames = (window as unknown as { differenceFrames: Record<string, Uint8Array> }).differenceFrames;
      const { width } = window.normalMapLab!.renderer.gl.canvas;
      const divider = Math.floor(window.normalMapLab!.scene().maps.divider * width);
      const out = { compared: 0, lit: 0, worst16: 0, worst64: 0, leftMax: 0 };
      for (let i = 0; i < frames['4'].length; i++) {
        if (i % 4 === 3) continue;
        const x = (i >> 2) % width;
        if (x < divider - 2) out.leftMax = Math.max(out.leftMax, frames['4'][i], frames['16'][i], frames['64'][i]);
        if (x < divider + 2) continue;
        if (frames['16'][i] > 0) out.lit++;
        if (frames['4'][i] === 255) continue; // clamped: d unknown
        out.compared++;
        out.worst16 = Math.max(out.worst16, Math.abs(frames['16'][i] - Math.min(255, 4 * frames['4'][i])));
        out.worst64 = Math.max(out.worst64, Math.abs(frames['64'][i] - Math.min(255, 16 * frames['4'][i])));
      }
      return out;
    });
    console.log(
      `difference view: ${(100 * lit16).toFixed(1)} % of the right strip not black at k = 16 (screenshot); frames: ${JSON.stringify(scaling)}`,
    );
    expect(scaling.compared).toBeGreaterThan(100_000);
    expect(scaling.lit).toBeGreaterThan(10_000);
    expect([scaling.worst16, scaling.worst64, scaling.leftMax]).toEqual([0, 0, 0]);
    expect(Math.max(...channelMax(at64, left, rows))).toBeLessThanOrEqual(1);
    // The link carries the view and its k (16, the default, is left out).
    expect(await page.evaluate(() => location.search)).not.toContain('dk=');
    await page.locator('#difference-scale').selectOption('64');
    await expect.poll(() => page.evaluate(() => location.search)).toContain('dk=64');
    expect(await page.evaluate(() => location.search)).toContain('differenceView');
  });

  test('a link opens it, with its k; the loupe magnifies the difference, black where the side is RGBA8', async ({ page }) => {
    await openLesson(page, '?step=z-stripped&lang=en&left=rgba8&fx=diffuse,normalMap,specular,differenceView&dk=64');
    expect(await page.evaluate(() => window.normalMapLab!.scene().differenceScale)).toBe(64);
    await expect(page.locator('#fx-differenceView')).toBeChecked();
    await expect(page.locator('#difference-scale')).toHaveValue('64');
    await page.locator('#loupe-on').check();
    const box = (await page.locator('#view').boundingBox())!;
    await page.mouse.click(box.x + box.width * 0.5, box.y + box.height * 0.45); // pins it on the front face
    await expect(page.locator('#loupe-left-label')).toHaveText('Left: RGBA8 (uncompressed), difference × 64');
    await expect(page.locator('#loupe-right-label')).toHaveText('Right: Z-stripped DXT1, difference × 64');
    const panels = () =>
      page.evaluate(() =>
        ['loupe-left', 'loupe-right'].map((id) => {
          const canvas = document.getElementById(id) as HTMLCanvasElement;
          const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
          let max = 0;
          let lit = 0;
          for (let i = 0; i < data.length; i += 4) {
            const v = Math.max(data[i], data[i + 1], data[i + 2]);
            max = Math.max(max, v);
            if (v > 20) lit++;
          }
          return { max, lit: lit / (data.length / 4) };
        }),
      );
    const [left, right] = await panels();
    expect(left.max).toBeLessThanOrEqual(1);
    expect(right.lit).toBeGreaterThan(0.05);
    // Off, the loupe shows the shaded picture again.
    await after(page, () => page.locator('#fx-differenceView').uncheck());
    await expect(page.locator('#loupe-left-label')).toHaveText('Left: RGBA8 (uncompressed)');
    expect((await panels())[0].lit).toBeGreaterThan(0.5);
  });
});

test.describe('the difference view’s GL objects', () => {
  test('nothing of it is fetched or built while it is off; turned on, its code comes', async ({ page }) => {
    const fetched: string[] = [];
    page.on('requestfinished', (request) => fetched.push(new URL(request.url()).pathname));
    await openLesson(page, '?step=z-stripped&lang=en');
    await page.waitForTimeout(500);
    expect(fetched.filter((path) => path.includes('difference-view'))).toEqual([]);
    const builds = await page.evaluate(() => window.normalMapLab!.renderer.stats.programBuilds);
    await after(page, () => page.locator('#fx-differenceView').check());
    expect(fetched.filter((path) => path.includes('difference-view'))).toHaveLength(1);
    // Its own program is not a cube program: the reference frame has the defines of a side that reads x, y, z (DXT1's here), so at most one more.
    expect(await page.evaluate(() => window.normalMapLab!.renderer.stats.programBuilds)).toBeLessThanOrEqual(builds + 1);
  });

  test('made once, remade at another canvas size without piling up, rebuilt after a context loss with the same picture', async ({
    page,
  }) => {
    // Live GL objects per kind: created minus deleted (zeroed when the context is lost: they die with it).
    await page.addInitScript(() => {
      const live: Record<string, number> = {};
      (window as unknown as { live: typeof live }).live = live;
      const prototype = WebGL2RenderingContext.prototype as unknown as Record<string, (...args: unknown[]) => unknown>;
      for (const kind of ['Texture', 'Framebuffer', 'Renderbuffer', 'VertexArray', 'Program']) {
        const create = prototype[`create${kind}`];
        const remove = prototype[`delete${kind}`];
        prototype[`create${kind}`] = function (this: WebGL2RenderingContext, ...args: unknown[]) {
          const made = create.apply(this, args);
          if (made) live[kind] = (live[kind] ?? 0) + 1;
          return made;
        };
        prototype[`delete${kind}`] = function (this: WebGL2RenderingContext, object: unknown) {
          if (object && !this.isContextLost()) live[kind] = (live[kind] ?? 0) - 1;
          return remove.call(this, object);
        };
      }
      document.addEventListener(
        'webglcontextlost',
        () => {
          for (const kind of Object.keys(live)) live[kind] = 0;
        },
        true,
      );
    });
    const live = () => page.evaluate(() => ({ ...(window as unknown as { live: Record<string, number> }).live }));
    await openLesson(page, '?step=z-stripped&lang=en');
    const off = await live();
    const on = await after(page, () => page.locator('#fx-differenceView').check());
    const made = await live();
    // Two colour targets, one depth buffer, two framebuffers, one program and its empty vertex array.
    expect(made.Framebuffer - (off.Framebuffer ?? 0)).toBe(2);
    expect(made.Renderbuffer - (off.Renderbuffer ?? 0)).toBe(1);
    expect(made.VertexArray - (off.VertexArray ?? 0)).toBe(1);
    for (const k of ['4', '64', '16']) await after(page, () => page.locator('#difference-scale').selectOption(k));
    expect(await live()).toEqual(made); // k is a uniform: nothing made
    const width = () => page.evaluate(() => window.normalMapLab!.renderer.gl.canvas.width);
    const wide = await width();
    await page.setViewportSize({ width: 900, height: 800 });
    await settle(page);
    expect(await width()).not.toBe(wide);
    await page.setViewportSize({ width: 1100, height: 800 });
    await settle(page);
    expect(await live()).toEqual(made); // the targets remade at each size, the old ones deleted
    expect(differingFraction(on, await canvasShot(page))).toBe(0);
    await page.evaluate(() => {
      const lose = window.normalMapLab!.renderer.gl.getExtension('WEBGL_lose_context')!;
      lose.loseContext();
      setTimeout(() => lose.restoreContext(), 50);
    });
    await page.waitForFunction(() => window.normalMapLab!.renderer.stats.contextRestores === 1);
    await settle(page);
    expect(differingFraction(on, await canvasShot(page))).toBe(0);
    expect(await glError(page)).toBe(0);
  });
});

test.describe('every step opens on a view that shows its point', () => {
  /** The scene's opening state against the step's own declaration (the lesson panel's current step). */
  const opening = (page: Page) =>
    page.evaluate(() => {
      const lab = window.normalMapLab!;
      const step = lab.lesson.currentStep();
      const scene = lab.scene();
      const effects = Object.fromEntries(
        Object.keys(step.effects).map((name) => [name, scene.effects[name as keyof typeof scene.effects]]),
      );
      return {
        declared: { view: step.view, map: step.map, shininess: step.shininess, effects: step.effects, maps: step.maps },
        scene: { view: scene.view, map: scene.map, shininess: scene.shininess, effects, maps: scene.maps },
        shown: lab.maps().name,
      };
    });

  test('opened by its link, and chosen from the list, each step shows what it declares', async ({ page }) => {
    test.setTimeout(120_000);
    await openLesson(page, '?step=workbench&lang=en');
    const ids = await page.locator('#steps button').evaluateAll((buttons) => buttons.map((b) => (b as HTMLElement).dataset.step!));
    expect(ids).toHaveLength(7);
    for (const id of ids) {
      await openLesson(page, `?step=${id}&lang=en`);
      const got = await opening(page);
      expect(got.scene, `step ${id} opened by its link`).toEqual(got.declared);
      expect(got.shown).toBe(got.declared.map);
      await expect(page.locator('#map-builtin')).toHaveValue(got.declared.map);
      await expect(page.locator('#light-azimuth')).toHaveValue(String(got.declared.view.lightAzimuth));
    }
    // From the list: each step's view replaces the one before (step 6 last: the most different).
    for (const id of [...ids.filter((id) => id !== 'z-stripped'), 'z-stripped']) {
      await page.locator(`#steps button[data-step="${id}"]`).click();
      await expect
        .poll(
          async () => {
            const got = await opening(page);
            return JSON.stringify(got.scene) === JSON.stringify(got.declared) && got.shown === got.declared.map;
          },
          { message: `step ${id} chosen from the list` },
        )
        .toBe(true);
    }
    // Step 6 opens on what shows its point: the panels map, the highlight on, DXT1 beside Z-stripped DXT1.
    const six = await opening(page);
    expect(six.scene).toMatchObject({
      map: 'tiles',
      effects: { specular: true, diffuse: true, normalMap: true },
      maps: { left: 'bc1', right: 'bc1-xy' },
    });
    expect(await page.evaluate(() => window.normalMapLab!.renderer.currentStatus.missingUniforms)).toEqual([]);
  });

  test('a link that names a view wins over the step’s, field by field; the step’s own view returns with the step', async ({ page }) => {
    await openLesson(page, '?step=z-stripped&lang=en&laz=-100&lel=40&map=rock&fx=diffuse,normalMap');
    const got = await opening(page);
    expect(got.scene.view).toEqual({ ...got.declared.view, lightAzimuth: -100, lightElevation: 40 });
    expect(got.scene.map).toBe('rock');
    expect(got.shown).toBe('rock');
    expect(got.scene.effects.specular).toBe(false);
    expect(got.scene.maps).toEqual(got.declared.maps); // not named: the step's
    // The link says only what differs from the step's view.
    await expect.poll(() => page.evaluate(() => location.search)).toContain('laz=-100');
    const search = new URLSearchParams(await page.evaluate(() => location.search));
    expect([search.get('yaw'), search.get('dist'), search.get('left')]).toEqual([null, null, null]);
    // Another step and back: the step's own view.
    await page.locator('#steps button[data-step="tbn"]').click();
    await page.locator('#steps button[data-step="z-stripped"]').click();
    await expect
      .poll(async () => {
        const back = await opening(page);
        return JSON.stringify(back.scene) === JSON.stringify(back.declared);
      })
      .toBe(true);
  });

  test('step 6: against the uncompressed map, DXT1 changes at least 2 % of the cube’s pixels by 8 levels or more', async ({ page }) => {
    await openLesson(page, '?step=z-stripped&lang=en');
    const dxt1 = await canvasShot(page);
    const rgba8 = await after(page, () => page.locator('#map-left').selectOption('rgba8'));
    expect(await page.evaluate(() => window.normalMapLab!.scene().maps.left)).toBe('rgba8');
    const { left, rows } = await sides(page, dxt1);
    // The cube's pixels: those that are not the background (its colour from inside a corner) in either picture.
    const corner = (MARGIN * dxt1.width + MARGIN) * 4;
    const background = [dxt1.data[corner], dxt1.data[corner + 1], dxt1.data[corner + 2]];
    let cube = 0;
    let changed = 0;
    for (let y = rows[0]; y < rows[1]; y++) {
      for (let x = left[0]; x < left[1]; x++) {
        const i = (y * dxt1.width + x) * 4;
        const off = (shot: PNG) => [0, 1, 2].some((c) => Math.abs(shot.data[i + c] - background[c]) > 4);
        if (!off(dxt1) && !off(rgba8)) continue;
        cube++;
        if ([0, 1, 2].some((c) => Math.abs(dxt1.data[i + c] - rgba8.data[i + c]) >= 8)) changed++;
      }
    }
    const fraction = changed / cube;
    test.info().annotations.push({
      type: 'step 6, left side',
      description: `${changed} of ${cube} cube pixels (${(100 * fraction).toFixed(2)} %) change by ≥ 8 levels`,
    });
    console.log(`step 6, left side: ${changed} of ${cube} cube pixels (${(100 * fraction).toFixed(2)} %) change by 8 levels or more`);
    expect(cube).toBeGreaterThan(20_000);
    expect(fraction).toBeGreaterThanOrEqual(0.02);
  });
});
