/**
 * The phones' formats in the page: EAC RG11 is sampled compressed (its blocks are
 * turned over exactly, src/texture/flip.ts), ETC2 RGB is decoded on the CPU because its blocks
 * cannot be; both draw the same surface as the uncompressed map, within what each format loses.
 */
import { expect, test } from '@playwright/test';
import { canvasShot, differingFraction, openLesson } from './helpers';

const view = '?step=workbench&yaw=-30&pitch=20&dist=5&laz=-40&lel=35&fx=diffuse,normalMap,specular&lang=en';

test.describe('the phones’ formats on the cube', () => {
  test('EAC RG11 goes to the GPU compressed, right side up; ETC2 RGB is decoded first', async ({ page }) => {
    await openLesson(page, `${view}&left=eac-rg&right=etc2`);
    const status = await page.evaluate(() => window.normalMapLab!.renderer.currentStatus.normalMaps);
    expect(status[0]).toMatchObject({ path: 'compressed', internalFormat: 'COMPRESSED_RG11_EAC' });
    expect(status[1]).toMatchObject({ path: 'cpu-decoded', decodedBecause: 'not-flippable' });
  });

  test('each draws the surface of the uncompressed map: a block turned wrong would not', async ({ page }) => {
    await openLesson(page, `${view}&left=rgba8`);
    const reference = await canvasShot(page);
    for (const [format, most] of [
      ['eac-rg', 0.01],
      ['etc2', 0.05],
    ] as const) {
      await openLesson(page, `${view}&left=${format}`);
      // EAC's 11-bit x and y are all but exact; ETC2's 4 bits per texel move highlights more.
      expect(differingFraction(reference, await canvasShot(page)), format).toBeLessThan(most);
    }
  });
});
