/**
 * The lesson's cube in a real browser: lit and normal-mapped with the DXT1 map uploaded compressed,
 * drawn only when something changes, the same after a context loss or without S3TC, and its view,
 * light and maps in the URL.
 */
import { expect, test } from '@playwright/test';
import { canvasShot, differingFraction, frames, glError, nextFrame, openLesson, settle, withoutOverlays } from './helpers';

test.describe('the lesson’s cube', () => {
  test('loads with no console errors and no GL error', async ({ page }) => {
    const problems: string[] = [];
    page.on('console', (message) => {
      // The browser tests block service workers (playwright.config.ts), and Playwright says so.
      if (message.text() === 'Service Worker registration blocked by Playwright') return;
      if (message.type() === 'error' || message.type() === 'warning') problems.push(message.text());
    });
    page.on('pageerror', (error) => problems.push(error.message));
    await openLesson(page, '?step=workbench');
    expect(problems).toEqual([]);
    expect(await glError(page)).toBe(0);
  });

  test('shows the lit, normal-mapped cube', async ({ page }) => {
    await openLesson(page, '?step=workbench');
    await withoutOverlays(page, () => expect(page.locator('#view')).toHaveScreenshot('cube-default.png'));
  });

  test('uploads the normal map as DXT1 with compressedTexImage2D, every mip level', async ({ page }) => {
    await page.addInitScript(() => {
      const calls: Array<{ level: number; format: number; width: number }> = [];
      (window as unknown as { compressedCalls: typeof calls }).compressedCalls = calls;
      const original = WebGL2RenderingContext.prototype.compressedTexImage2D;
      WebGL2RenderingContext.prototype.compressedTexImage2D = function (this: WebGL2RenderingContext, ...args: unknown[]) {
        calls.push({ level: args[1] as number, format: args[2] as number, width: args[3] as number });
        return (original as (...a: unknown[]) => void).apply(this, args);
      };
    });
    await openLesson(page, '?step=workbench');
    const calls = await page.evaluate(
      () => (window as unknown as { compressedCalls: Array<{ level: number; format: number; width: number }> }).compressedCalls,
    );
    const DXT1 = 0x83f0; // COMPRESSED_RGB_S3TC_DXT1_EXT
    // Two maps, DXT1 and Z-stripped DXT1, each with its ten levels 512 … 1.
    const levels = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9];
    expect(calls.map((c) => c.level)).toEqual([...levels, ...levels]);
    expect(calls.every((c) => c.format === DXT1)).toBe(true);
    expect(calls.filter((c) => c.level === 0).map((c) => c.width)).toEqual([512, 512]);
    await expect(page.locator('#status')).toContainText('COMPRESSED_RGB_S3TC_DXT1_EXT');
  });

  test('switching the normal map off changes the lit pixels', async ({ page }) => {
    await openLesson(page, '?step=workbench');
    const mapped = await canvasShot(page);
    const before = await frames(page);
    await page.getByLabel('Normal map through TBN').uncheck();
    await nextFrame(page, before);
    const flat = await canvasShot(page);
    expect(differingFraction(mapped, flat)).toBeGreaterThan(0.05);
    await expect(page.locator('#status')).toContainText('no normal-map texture is on the GPU');
    await expect(page.locator('#divider')).toBeHidden();
  });

  test('draws nothing while nothing changes', async ({ page }) => {
    await openLesson(page, '?step=workbench');
    const before = await frames(page);
    await page.waitForTimeout(1000);
    expect(await frames(page)).toBe(before);
  });

  test('one input asks for one frame, not a loop', async ({ page }) => {
    await openLesson(page, '?step=workbench');
    const before = await frames(page);
    await page.locator('#view').focus();
    await page.keyboard.press('ArrowLeft');
    await nextFrame(page, before);
    expect(await frames(page)).toBe(before + 1);
  });

  test('a forced context loss and restore gives the same image', async ({ page }) => {
    await openLesson(page, '?step=workbench');
    const original = await canvasShot(page);
    await page.evaluate(() => {
      const lab = window.normalMapLab!;
      const lose = lab.renderer.gl.getExtension('WEBGL_lose_context')!;
      lose.loseContext();
      setTimeout(() => lose.restoreContext(), 100);
    });
    await page.waitForFunction(() => window.normalMapLab!.renderer.stats.contextRestores === 1);
    await settle(page);
    await expect(page.locator('#status')).not.toContainText('context was lost');
    const restored = await canvasShot(page);
    expect(differingFraction(original, restored)).toBe(0);
    expect(await glError(page)).toBe(0);
  });

  test('warns about the uniform the course text misnames, while the image stays the same', async ({ page }) => {
    await openLesson(page, '?step=workbench');
    const right = await canvasShot(page);
    await expect(page.locator('#status')).not.toContainText('tex_diffuse');
    const before = await frames(page);
    await page.getByLabel(/Declare the sampler as the course text does/).check();
    await nextFrame(page, before);
    await expect(page.locator('#status li.warning')).toContainText('no uniform "tex_diffuse"');
    // The trap: nothing on screen changes, because the unset sampler reads unit 0 anyway.
    expect(differingFraction(right, await canvasShot(page))).toBeLessThan(0.001);
  });

  test('without WEBGL_compressed_texture_s3tc it decodes on the CPU, says so, and looks the same', async ({ page, browser }) => {
    await openLesson(page, '?step=workbench');
    const compressed = await canvasShot(page);
    const context = await browser.newContext();
    const phone = await context.newPage();
    await phone.addInitScript(() => {
      const original = WebGL2RenderingContext.prototype.getExtension;
      WebGL2RenderingContext.prototype.getExtension = function (this: WebGL2RenderingContext, name: string) {
        return /s3tc/i.test(name) ? null : original.call(this, name as Parameters<typeof original>[0]);
      } as typeof original;
    });
    await openLesson(phone, '?step=workbench');
    await expect(phone.locator('#status')).toContainText('decoded on the CPU');
    // Same texels reach the shader, so the images agree to within filtering differences.
    expect(differingFraction(compressed, await canvasShot(phone))).toBeLessThan(0.002);
    await context.close();
  });
});

test('a map that cannot be made gives a message, and the last image stays', async ({ page }) => {
  // The encoder's Worker cannot even start. (The built-in maps' compressed formats are shipped
  // files; RGBA8 is made by the encoder from the map's own generator.)
  await page.route('**/encode-worker*', (route) => route.fulfill({ status: 404, body: '' }));
  await openLesson(page, '?step=workbench');
  const before = await canvasShot(page);
  await page.getByLabel('Right', { exact: true }).selectOption('rgba8');
  await expect(page.locator('#work-messages')).toContainText('RGBA8 (uncompressed) of wavy: The encoder stopped unexpectedly');
  await settle(page);
  expect(differingFraction(before, await canvasShot(page))).toBe(0);
  await expect(page.locator('#label-right')).toContainText('could not be measured');
  // Another format still works.
  const frame = await frames(page);
  await page.getByLabel('Right', { exact: true }).selectOption('bc1');
  await nextFrame(page, frame);
  expect(await glError(page)).toBe(0);
});

test.describe('camera, light and the URL', () => {
  test('the query sets the view, the effects and the maps', async ({ page }) => {
    await openLesson(page, '?step=workbench&yaw=60&pitch=-20&fx=diffuse&left=bc5&right=none');
    await expect(page.getByLabel('Normal map through TBN')).not.toBeChecked();
    await expect(page.getByLabel(/Diffuse light/)).toBeChecked();
    await expect(page.getByLabel('Left', { exact: true })).toHaveValue('bc5');
    await expect(page.getByLabel('Right', { exact: true })).toHaveValue('none');
    const view = await page.evaluate(() => window.normalMapLab!.scene().view);
    expect(view).toMatchObject({ yaw: 60, pitch: -20 });
  });

  test('dragging orbits the camera and the URL follows', async ({ page }) => {
    await openLesson(page, '?step=workbench');
    const box = (await page.locator('#view').boundingBox())!;
    // Away from the divider, which has its own drag.
    await page.mouse.move(box.x + box.width / 4, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 4 + 100, box.y + box.height / 2, { steps: 5 });
    await page.mouse.up();
    await settle(page);
    const view = await page.evaluate(() => window.normalMapLab!.scene().view);
    expect(view.yaw).toBeCloseTo(-35 - 40, 0);
    await expect.poll(() => new URL(page.url()).searchParams.get('yaw')).toBe(String(view.yaw));
  });

  test('the light slider moves the light', async ({ page }) => {
    await openLesson(page, '?step=workbench');
    const before = await canvasShot(page);
    const frame = await frames(page);
    await page.getByLabel(/Around/).fill('120');
    await nextFrame(page, frame);
    expect(differingFraction(before, await canvasShot(page))).toBeGreaterThan(0.05);
  });

  test('a broken query shows a note and the default view', async ({ page }) => {
    await openLesson(page, '?step=workbench&yaw=%3Cimg%20src=x%3E&fx=nonsense');
    await expect(page.locator('#status')).toContainText('Ignored yaw');
    await expect(page.locator('#status img')).toHaveCount(0);
  });
});
