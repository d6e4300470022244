/**
 * Seeing the difference on the cube: light that reveals normals (a specular highlight, lighting
 * only, the light dragged with Shift), built-in maps with something to show, and no work the
 * view did not ask for (no encoder Worker at load: the built-in maps' figures are shipped).
 */
import { expect, test } from '@playwright/test';
import { canvasShot, differingFraction, frames, nextFrame, openLesson, settle } from './helpers';

test.describe('light that reveals normals', () => {
  test('the specular highlight changes the picture, and only while it is on', async ({ page }) => {
    // The light from where the camera is: the highlight sits where the map's normals face the eye.
    await openLesson(page, '?step=workbench&lang=en&right=none&laz=-35&lel=25');
    const diffuse = await canvasShot(page);
    let frame = await frames(page);
    await page.locator('#fx-specular').check();
    await nextFrame(page, frame);
    const shiny = await canvasShot(page);
    expect(differingFraction(diffuse, shiny)).toBeGreaterThan(0.003); // measured 0.009: the highlights on the waves' crests
    expect(await page.evaluate(() => window.normalMapLab!.renderer.currentStatus.missingUniforms)).toEqual([]);
    frame = await frames(page);
    await page.locator('#fx-specular').uncheck();
    await nextFrame(page, frame);
    expect(differingFraction(diffuse, await canvasShot(page))).toBe(0);
  });

  test('lighting only replaces the colour by grey: the colour texture is no longer read', async ({ page }) => {
    await openLesson(page, '?step=workbench&lang=en&right=none');
    const frame = await frames(page);
    await page.locator('#fx-lightingOnly').check();
    await nextFrame(page, frame);
    const passes = await page.evaluate(() => window.normalMapLab!.scene());
    expect(passes.effects.lightingOnly).toBe(true);
    const shot = await canvasShot(page);
    // Grey: every pixel of the cube has red, green and blue within a few levels of each other.
    let coloured = 0;
    let lit = 0;
    for (let i = 0; i < shot.data.length; i += 4) {
      const [r, g, b] = [shot.data[i], shot.data[i + 1], shot.data[i + 2]];
      if (r + g + b < 90) continue; // the background and the darkest shadow
      lit++;
      if (Math.max(r, g, b) - Math.min(r, g, b) > 6) coloured++;
    }
    expect(lit).toBeGreaterThan(10_000);
    expect(coloured / lit).toBeLessThan(0.01);
  });

  test('Shift + drag moves the light, not the camera', async ({ page }) => {
    await openLesson(page, '?step=workbench&lang=en');
    const before = await page.evaluate(() => window.normalMapLab!.scene().view);
    const box = (await page.locator('#view').boundingBox())!;
    await page.keyboard.down('Shift');
    await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.5);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.45, box.y + box.height * 0.4, { steps: 4 });
    await page.mouse.up();
    await page.keyboard.up('Shift');
    const after = await page.evaluate(() => window.normalMapLab!.scene().view);
    expect(after.yaw).toBe(before.yaw);
    expect(after.pitch).toBe(before.pitch);
    expect(after.lightAzimuth).not.toBe(before.lightAzimuth);
    expect(after.lightElevation).not.toBe(before.lightElevation);
  });
});

test.describe('maps that have something to show, and no work that was not asked for', () => {
  test('no encoder Worker and no progress bar at load; the page is quiet after its first frame', async ({ page }) => {
    await page.addInitScript(() => {
      const Original = window.Worker;
      const counts = { workers: 0, messages: 0 };
      (window as unknown as { workerCounts: typeof counts }).workerCounts = counts;
      window.Worker = new Proxy(Original, {
        construct(target, args: ConstructorParameters<typeof Worker>) {
          counts.workers++;
          const worker = new target(...args);
          const post = worker.postMessage.bind(worker) as (message: unknown, transfer: Transferable[]) => void;
          worker.postMessage = ((message: unknown, transfer: Transferable[] = []) => {
            counts.messages++;
            post(message, transfer);
          }) as Worker['postMessage'];
          return worker;
        },
      });
    });
    await openLesson(page, '?step=workbench&lang=en');
    const frame = await frames(page);
    await page.waitForTimeout(1000);
    expect(await frames(page)).toBe(frame);
    expect(await page.evaluate(() => (window as unknown as { workerCounts: { workers: number; messages: number } }).workerCounts)).toEqual({
      workers: 0,
      messages: 0,
    });
    await expect(page.locator('#work')).toBeHidden();
    // The numbers are there all the same: shipped with the site.
    await expect(page.locator('#numbers tr[data-format="bc1"]')).toBeVisible();
    await expect(page.locator('#numbers tr[data-format="bc1-xy"]')).toBeVisible();
  });

  test('choosing another built-in map shows it, with its own colour and numbers, and the link says so', async ({ page }) => {
    await openLesson(page, '?step=workbench&lang=en');
    const wavy = await canvasShot(page);
    const wavyMean = await page.locator('#numbers tr[data-format="bc1"] td').nth(3).innerText();
    const frame = await frames(page);
    await page.locator('#map-builtin').selectOption('tiles');
    await nextFrame(page, frame);
    await expect.poll(() => page.evaluate(() => window.normalMapLab!.maps().name)).toBe('tiles');
    await settle(page);
    expect(differingFraction(wavy, await canvasShot(page))).toBeGreaterThan(0.1); // measured 0.195 (the cube covers about 45 % of the canvas)
    await expect(page.locator('#numbers tr[data-format="bc1"] td').nth(3)).not.toHaveText(wavyMean);
    await expect.poll(() => page.evaluate(() => location.search)).toContain('map=tiles');
  });
});

test.describe('the loupe', () => {
  test('magnifies the same spot with each side’s map, nearest-neighbour; pinned by a click, moved by Alt + arrows', async ({ page }) => {
    await openLesson(page, '?step=workbench&lang=en&dist=2.5&yaw=-10&pitch=10');
    await expect(page.locator('#loupe')).toBeHidden();
    await page.locator('#loupe-on').check();
    await page.locator('#loupe-grid').uncheck();
    const box = (await page.locator('#view').boundingBox())!;
    await page.mouse.click(box.x + box.width * 0.3, box.y + box.height * 0.5); // a click pins
    await expect(page.locator('#loupe-status')).toContainText('Pinned');
    await expect(page.locator('#loupe-left-label')).toHaveText('Left: DXT1 (BC1)');
    await expect(page.locator('#loupe-right-label')).toHaveText('Right: Z-stripped DXT1');
    const panels = () =>
      page.evaluate(() =>
        ['loupe-left', 'loupe-right'].map((id) => {
          const canvas = document.getElementById(id) as HTMLCanvasElement;
          return Array.from(canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data);
        }),
      );
    const [left, right] = await panels();
    // Nearest-neighbour at 8×: every 8 × 8 cell of the panel is one colour.
    const cell = (x: number, y: number) => left.slice((y * 160 + x) * 4, (y * 160 + x) * 4 + 3).join();
    for (const [cx, cy] of [
      [3, 3],
      [7, 11],
      [12, 5],
    ]) {
      expect(cell(cx * 8, cy * 8)).toBe(cell(cx * 8 + 7, cy * 8 + 7));
    }
    // The same spot, two maps: the panels differ where DXT1 and Z-stripped DXT1 do.
    let differing = 0;
    for (let i = 0; i < left.length; i += 4) if (Math.abs(left[i] - right[i]) + Math.abs(left[i + 1] - right[i + 1]) > 2) differing++;
    expect(differing).toBeGreaterThan(0);
    const before = await page.evaluate(() => window.normalMapLab!.loupe!.state.spot);
    await page.locator('#view').focus();
    await page.keyboard.press('Alt+ArrowRight');
    const after = await page.evaluate(() => window.normalMapLab!.loupe!.state);
    expect(after.pinned).toBe(true);
    expect(after.spot!.x).toBeCloseTo(before!.x + 4, 5);
  });

  test('off, it draws nothing: the page stays quiet', async ({ page }) => {
    await openLesson(page, '?step=workbench&lang=en');
    const frame = await frames(page);
    const box = (await page.locator('#view').boundingBox())!;
    await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5);
    await page.mouse.move(box.x + box.width * 0.6, box.y + box.height * 0.4, { steps: 5 });
    await page.waitForTimeout(300);
    expect(await frames(page)).toBe(frame);
    await expect(page.locator('#loupe')).toBeHidden();
  });
});
