/**
 * Device profiles in the page (issue 17, item 3): the Device select (and `dev=` in the link)
 * hides the compression extensions that device lacks in the lesson's own GL context; the maps it
 * cannot sample are then decoded on the CPU and uploaded as RGBA8, the status line says so
 * naming the device, and the formats menus mark what is native there. The workbench's profile
 * table lists, per device, the formats it samples with their size and error, what the numbers
 * favour, and what three.js's KTX2Loader would pick.
 */
import { expect, test, type Page } from '@playwright/test';
import { openLesson, settle } from './helpers';

const view = '?fx=diffuse,normalMap&left=bc1&right=bc5&lang=en';

/** What the renderer's context answers now, through the mask, and how each side was uploaded. */
async function gpuState(page: Page) {
  return page.evaluate(() => {
    const { gl, currentStatus, stats } = window.normalMapLab!.renderer;
    const names = ['WEBGL_compressed_texture_s3tc', 'EXT_texture_compression_rgtc', 'EXT_texture_compression_bptc', 'WEBGL_compressed_texture_etc', 'WEBGL_compressed_texture_astc'];
    return {
      got: Object.fromEntries(names.map((name) => [name, gl.getExtension(name) !== null])),
      listed: gl.getSupportedExtensions() ?? [],
      sides: currentStatus.normalMaps.map((map) => map && { path: map.path, internalFormat: map.internalFormat }),
      uploads: stats.textureUploads,
    };
  });
}

async function chooseDevice(page: Page, device: string): Promise<void> {
  await page.locator('#device').selectOption(device);
  await expect.poll(() => page.evaluate(() => window.normalMapLab!.scene().device ?? '')).toBe(device);
  await settle(page);
}

test.describe('the Device switch', () => {
  test('Android hides S3TC and RGTC: DXT1 and BC5 are decoded on the CPU, the status names the phone; desktop brings them back', async ({ page }) => {
    await openLesson(page, view);
    const before = await gpuState(page);
    // SwiftShader has them all: what follows is the mask's doing.
    expect(before.got).toMatchObject({ WEBGL_compressed_texture_s3tc: true, EXT_texture_compression_rgtc: true, WEBGL_compressed_texture_etc: true });
    expect(before.sides).toEqual([{ path: 'compressed', internalFormat: 'COMPRESSED_RGB_S3TC_DXT1_EXT' }, { path: 'compressed', internalFormat: 'COMPRESSED_RED_GREEN_RGTC2_EXT' }]);

    await chooseDevice(page, 'android');
    const android = await gpuState(page);
    expect(android.got).toEqual({ WEBGL_compressed_texture_s3tc: false, EXT_texture_compression_rgtc: false, EXT_texture_compression_bptc: false, WEBGL_compressed_texture_etc: true, WEBGL_compressed_texture_astc: true });
    for (const hidden of ['WEBGL_compressed_texture_s3tc', 'WEBGL_compressed_texture_s3tc_srgb', 'EXT_texture_compression_rgtc', 'EXT_texture_compression_bptc']) expect(android.listed).not.toContain(hidden);
    expect(android.listed).toContain('WEBGL_compressed_texture_etc');
    expect(android.listed).toContain('WEBGL_lose_context'); // only compression extensions are hidden
    // The same images, uploaded again the way an Android phone must.
    expect(android.sides).toEqual([{ path: 'cpu-decoded', internalFormat: 'RGBA8' }, { path: 'cpu-decoded', internalFormat: 'RGBA8' }]);
    expect(android.uploads).toBeGreaterThanOrEqual(before.uploads + 2);
    await expect(page.locator('#status')).toContainText('Left: An Android phone cannot sample DXT1 (BC1): it lacks WEBGL_compressed_texture_s3tc. So the map was decoded on the CPU and uploaded as RGBA8');
    await expect(page.locator('#status')).toContainText('Right: An Android phone cannot sample BC5 (RGTC2): it lacks EXT_texture_compression_rgtc.');
    // The menus mark what the phone samples natively.
    await expect(page.locator('#map-left option[value="bc1"]')).toHaveText('DXT1 (BC1) — decoded on the CPU');
    await expect(page.locator('#map-left option[value="eac-rg"]')).toHaveText('EAC RG11 — native');
    await expect(page.locator('#map-left option[value="rgba8"]')).toHaveText('RGBA8 (uncompressed)');

    await chooseDevice(page, 'desktop');
    const desktop = await gpuState(page);
    expect(desktop.got).toMatchObject({ WEBGL_compressed_texture_s3tc: true, EXT_texture_compression_rgtc: true, WEBGL_compressed_texture_etc: false, WEBGL_compressed_texture_astc: false });
    expect(desktop.sides).toEqual(before.sides);
    await expect(page.locator('#status')).toContainText('Left: A desktop computer samples DXT1 (BC1) as it is: uploaded compressed as COMPRESSED_RGB_S3TC_DXT1_EXT');
    await expect(page.locator('#map-left option[value="eac-rg"]')).toHaveText('EAC RG11 — decoded on the CPU');

    await chooseDevice(page, '');
    expect((await gpuState(page)).got).toMatchObject({ WEBGL_compressed_texture_etc: true, WEBGL_compressed_texture_s3tc: true });
    await expect(page.locator('#map-left option[value="bc1"]')).toHaveText('DXT1 (BC1)');
  });

  test('dev= opens on the device, survives a reload and a lost context; a broken value is ignored with a note', async ({ page }) => {
    await openLesson(page, `${view}&dev=iphone`);
    await expect(page.locator('#device')).toHaveValue('iphone');
    expect((await gpuState(page)).sides[0]).toEqual({ path: 'cpu-decoded', internalFormat: 'RGBA8' });
    await expect(page.locator('#status')).toContainText('Left: An iPhone cannot sample DXT1 (BC1)');
    await page.locator('#map-right').selectOption('eac-rg');
    await expect.poll(() => new URL(page.url()).searchParams.get('right')).toBe('eac-rg');
    expect(new URL(page.url()).searchParams.get('dev')).toBe('iphone');
    await page.reload();
    await page.waitForFunction(() => window.normalMapLab?.firstFrameAt != null);
    await settle(page);
    await expect(page.locator('#device')).toHaveValue('iphone');
    expect((await gpuState(page)).sides).toEqual([{ path: 'cpu-decoded', internalFormat: 'RGBA8' }, { path: 'compressed', internalFormat: 'COMPRESSED_RG11_EAC' }]);

    // After a loss the context is given back with the same mask: the support is queried through it.
    await page.evaluate(() => {
      const lose = window.normalMapLab!.renderer.gl.getExtension('WEBGL_lose_context')!;
      (window as unknown as { lose: WEBGL_lose_context }).lose = lose;
      lose.loseContext();
    });
    await expect.poll(() => page.evaluate(() => window.normalMapLab!.renderer.currentStatus.contextLost)).toBe(true);
    await page.evaluate(() => (window as unknown as { lose: WEBGL_lose_context }).lose.restoreContext());
    await expect.poll(() => page.evaluate(() => window.normalMapLab!.renderer.stats.contextRestores)).toBe(1);
    await settle(page);
    const restored = await gpuState(page);
    expect(restored.got.WEBGL_compressed_texture_s3tc).toBe(false);
    expect(restored.sides).toEqual([{ path: 'cpu-decoded', internalFormat: 'RGBA8' }, { path: 'compressed', internalFormat: 'COMPRESSED_RG11_EAC' }]);

    await openLesson(page, `${view}&dev=nokia`);
    await expect(page.locator('#device')).toHaveValue('');
    await expect(page.locator('#status')).toContainText('Ignored dev: not a device of the lab.');
    expect((await gpuState(page)).sides[0]).toEqual({ path: 'compressed', internalFormat: 'COMPRESSED_RGB_S3TC_DXT1_EXT' });
  });

  test('WebGL2 core has no compression extension at all', async ({ page }) => {
    await openLesson(page, `${view}&dev=core`);
    const core = await gpuState(page);
    expect(Object.values(core.got)).toEqual([false, false, false, false, false]);
    expect(core.listed.filter((name) => /compress/i.test(name))).toEqual([]);
    await expect(page.locator('#status')).toContainText('Left: WebGL2 without extensions cannot sample DXT1 (BC1)');
  });
});
