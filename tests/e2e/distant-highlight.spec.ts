/**
 * A distant highlight, measured against its supersampled truth (src/measure/highlight-aliasing.ts):
 * the wavy map at shininess 256 on a cube about 26 pixels wide (a 64 × 64 frame, the camera 7.5
 * half-sizes away), the camera turning from −6° to +6° in steps of 2° with the light just above
 * it, lighting only (grey albedo: only the normals vary). The truth: the same poses 16 × 16 times
 * as fine, level 0 only, averaged in linear light (at 32 × 32 the figures agree to 4 digits).
 *
 * The bound, stated as a fraction of the truth's mean light over the measured pixels: flicker
 * (how much more a pixel jumps between poses than the truth does) above 40 % with no
 * anti-aliasing, below 40 % with Toksvig and with the geometric method. On SwiftShader the
 * figures are 51 %, 28 % and 29 %. Toksvig also brings the mean error down, to at most 80 % of
 * the unfiltered one's (measured 70 %); the geometric method, which sees only how N changes
 * between pixels, is not claimed to (measured 91 %).
 *
 * And the page: the two effects are offered only with the highlight on, and the turntable turns
 * the cube until it is pressed again.
 */
import { expect, test } from '@playwright/test';
import { frames, nextFrame, openLesson } from './helpers';

const FLICKER_BOUND = 0.4;

test('Toksvig and the geometric method stop a distant highlight flickering; the page offers them with the highlight, and turns the cube', async ({
  page,
}) => {
  await openLesson(
    page,
    '?step=workbench&lang=en&map=wavy&left=rgba8&fx=diffuse,normalMap,specular,lightingOnly&shin=256&yaw=0&pitch=0&laz=0&lel=10',
  );
  const { figures } = await page.evaluate(() => {
    const lab = window.normalMapLab!;
    const views = Array.from({ length: 7 }, (_, i) => ({ ...lab.scene().view, yaw: -6 + 2 * i, distance: 7.5 }));
    return lab.measureHighlight({ width: 64, height: 64, factor: 16, views }, [
      { name: 'off', effects: {} },
      { name: 'toksvig', effects: { toksvig: true } },
      { name: 'geometric', effects: { geometricAA: true } },
    ]);
  });
  const { off, toksvig, geometric } = figures;
  // The cube is small: a few hundred pixels wholly covered, the same ones in every case.
  expect(off.pixels).toBeGreaterThan(300);
  expect(off.pixels).toBeLessThan(1500);
  expect(toksvig.pixels).toBe(off.pixels);
  const relative = (value: number) => value / off.truthMean;
  expect(relative(off.flicker)).toBeGreaterThan(FLICKER_BOUND);
  expect(relative(toksvig.flicker)).toBeLessThan(FLICKER_BOUND);
  expect(relative(geometric.flicker)).toBeLessThan(FLICKER_BOUND);
  expect(toksvig.meanError).toBeLessThan(0.8 * off.meanError);

  // The page: both need the highlight; the turntable moves the yaw and stops when pressed again.
  const toksvigBox = page.locator('#fx-toksvig');
  await expect(toksvigBox).toBeEnabled();
  await page.locator('#fx-specular').uncheck();
  await expect(toksvigBox).toBeDisabled();
  await expect(page.locator('#fx-geometricAA')).toBeDisabled();
  const yaw = () => page.evaluate(() => window.normalMapLab!.scene().view.yaw);
  const before = await yaw();
  const turntable = page.locator('#turntable');
  await turntable.click();
  await expect(turntable).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(yaw).not.toBe(before);
  await turntable.click();
  await expect(turntable).toHaveAttribute('aria-pressed', 'false');
  const stopped = await yaw();
  const drawn = await frames(page);
  await page.locator('#fx-specular').check();
  await nextFrame(page, drawn);
  expect(await yaw()).toBe(stopped);
});
