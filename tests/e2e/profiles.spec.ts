/**
 * Device profiles in the page: the Device select (and `dev=` in the link)
 * hides the compression extensions that device lacks in the lesson's own GL context; the maps it
 * cannot sample are then decoded on the CPU and uploaded as RGBA8, the status line says so
 * naming the device, and the formats menus mark what is native there. The workbench's profile
 * table lists, per device, the formats it samples with their size and error, what the numbers
 * favour, and what three.js's KTX2Loader would pick.
 */
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { normalMapPng, openLesson, settle } from './helpers';

const view = '?step=workbench&fx=diffuse,normalMap&left=bc1&right=bc5&lang=en';

/** What the renderer's context answers now, through the mask, and how each side was uploaded. */
async function gpuState(page: Page) {
  return page.evaluate(() => {
    const { gl, currentStatus, stats } = window.normalMapLab!.renderer;
    const names = [
      'WEBGL_compressed_texture_s3tc',
      'EXT_texture_compression_rgtc',
      'EXT_texture_compression_bptc',
      'WEBGL_compressed_texture_etc',
      'WEBGL_compressed_texture_astc',
    ];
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
  test('Android hides S3TC and RGTC: DXT1 and BC5 are decoded on the CPU, the status names the phone; desktop brings them back', async ({
    page,
  }) => {
    await openLesson(page, view);
    const before = await gpuState(page);
    // SwiftShader has them all: what follows is the mask's doing.
    expect(before.got).toMatchObject({
      WEBGL_compressed_texture_s3tc: true,
      EXT_texture_compression_rgtc: true,
      WEBGL_compressed_texture_etc: true,
    });
    expect(before.sides).toEqual([
      { path: 'compressed', internalFormat: 'COMPRESSED_RGB_S3TC_DXT1_EXT' },
      { path: 'compressed', internalFormat: 'COMPRESSED_RED_GREEN_RGTC2_EXT' },
    ]);

    await chooseDevice(page, 'android');
    const android = await gpuState(page);
    expect(android.got).toEqual({
      WEBGL_compressed_texture_s3tc: false,
      EXT_texture_compression_rgtc: false,
      EXT_texture_compression_bptc: false,
      WEBGL_compressed_texture_etc: true,
      WEBGL_compressed_texture_astc: true,
    });
    for (const hidden of [
      'WEBGL_compressed_texture_s3tc',
      'WEBGL_compressed_texture_s3tc_srgb',
      'EXT_texture_compression_rgtc',
      'EXT_texture_compression_bptc',
    ])
      expect(android.listed).not.toContain(hidden);
    expect(android.listed).toContain('WEBGL_compressed_texture_etc');
    expect(android.listed).toContain('WEBGL_lose_context'); // only compression extensions are hidden
    // The same images, uploaded again the way an Android phone must.
    expect(android.sides).toEqual([
      { path: 'cpu-decoded', internalFormat: 'RGBA8' },
      { path: 'cpu-decoded', internalFormat: 'RGBA8' },
    ]);
    expect(android.uploads).toBeGreaterThanOrEqual(before.uploads + 2);
    await expect(page.locator('#status')).toContainText(
      'Left: An Android phone cannot sample DXT1 (BC1): it lacks WEBGL_compressed_texture_s3tc. So the map was decoded on the CPU and uploaded as RGBA8',
    );
    await expect(page.locator('#status')).toContainText(
      'Right: An Android phone cannot sample BC5 (RGTC2): it lacks EXT_texture_compression_rgtc.',
    );
    // The menus mark what the phone samples natively.
    await expect(page.locator('#map-left option[value="bc1"]')).toHaveText('DXT1 (BC1) — via the CPU');
    await expect(page.locator('#map-left option[value="eac-rg"]')).toHaveText('EAC RG11 — native');
    await expect(page.locator('#map-left option[value="rgba8"]')).toHaveText('RGBA8 (uncompressed)');

    await chooseDevice(page, 'desktop');
    const desktop = await gpuState(page);
    expect(desktop.got).toMatchObject({
      WEBGL_compressed_texture_s3tc: true,
      EXT_texture_compression_rgtc: true,
      WEBGL_compressed_texture_etc: false,
      WEBGL_compressed_texture_astc: false,
    });
    expect(desktop.sides).toEqual(before.sides);
    await expect(page.locator('#status')).toContainText(
      'Left: A desktop computer samples DXT1 (BC1) as it is: uploaded compressed as COMPRESSED_RGB_S3TC_DXT1_EXT',
    );
    await expect(page.locator('#map-left option[value="eac-rg"]')).toHaveText('EAC RG11 — via the CPU');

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
    expect((await gpuState(page)).sides).toEqual([
      { path: 'cpu-decoded', internalFormat: 'RGBA8' },
      { path: 'compressed', internalFormat: 'COMPRESSED_RG11_EAC' },
    ]);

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
    expect(restored.sides).toEqual([
      { path: 'cpu-decoded', internalFormat: 'RGBA8' },
      { path: 'compressed', internalFormat: 'COMPRESSED_RG11_EAC' },
    ]);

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

/** The profile table's row for a device: its native formats, what the numbers favour, KTX2Loader's two picks. */
async function profileRow(page: Page, profile: string) {
  const row = page.locator(`#profiles-table tbody tr[data-profile="${profile}"]`);
  const cells = row.locator('td');
  return {
    formats: await row.locator('li').evaluateAll((items) => items.map((item) => (item as HTMLElement).dataset.format)),
    texts: await row.locator('li').allTextContents(),
    smallest: await cells.nth(1).getAttribute('data-smallest'),
    best: await cells.nth(1).getAttribute('data-best'),
    uastc: { target: await cells.nth(2).getAttribute('data-target'), className: await cells.nth(2).getAttribute('class') },
    uastcText: await cells.nth(2).textContent(),
    etc1s: { target: await cells.nth(3).getAttribute('data-target'), className: await cells.nth(3).getAttribute('class') },
  };
}

async function openProfiles(page: Page): Promise<void> {
  await page.locator('#profiles-panel summary').click();
  await expect(page.locator('#profiles-table tbody tr')).toHaveCount(4);
}

test.describe('the profile table', () => {
  test('for a built-in map, from its shipped figures: a row per device with its native formats, sizes, errors and KTX2Loader’s picks', async ({
    page,
  }) => {
    await openLesson(page, '?step=workbench&lang=en');
    await openProfiles(page);
    const figures = JSON.parse(readFileSync('public/assets/wavy-figures.json', 'utf8')) as {
      formats: Record<string, { stats: { mean: number; max: number } }>;
    };
    const desktop = await profileRow(page, 'desktop');
    expect(desktop.formats).toEqual(expect.arrayContaining(['rgba8', 'bc1', 'bc1-xy', 'bc3n', 'bc5']));
    expect(desktop.formats).not.toContain('etc2');
    expect(desktop.formats).not.toContain('eac-rg');
    // DXT1 of the 512² map with its mips, and its shipped error.
    const bc1 = figures.formats.bc1.stats;
    expect(desktop.texts[desktop.formats.indexOf('bc1')]).toContain(
      `DXT1 (BC1): 170.7 KiB, ${bc1.mean.toFixed(2)}° / ${bc1.max.toFixed(2)}°`,
    );
    expect(desktop.uastc).toEqual({ target: 'bc7', className: 'differs' });
    const android = await profileRow(page, 'android');
    expect(android.formats).not.toContain('bc1');
    expect(android.formats).not.toContain('bc5');
    expect(android.formats).toEqual(expect.arrayContaining(['rgba8', 'etc2', 'etc2-xy', 'eac-rg']));
    expect(android.uastc.target).toBe('astc-4x4');
    // A Basis normal map keeps y in alpha: ETC1S goes to ETC2 RGBA there, not ETC1.
    expect(android.etc1s.target).toBe('etc2');
    // The built-in map's Basis file measured on that pick (bench/results/basis-figures.json), said in the cell.
    const basis = JSON.parse(readFileSync('bench/results/basis-figures.json', 'utf8')) as {
      maps: Array<{ map: string; codecs: Array<{ codec: string; bitsPerTexel: number; targets: Record<string, { mean: number }> }> }>;
    };
    const uastc = basis.maps.find((m) => m.map === 'wavy')!.codecs.find((c) => c.codec === 'uastc')!;
    expect(android.uastcText).toContain(
      `mean ${uastc.targets['astc-4x4'].mean.toFixed(2)}°, ${uastc.bitsPerTexel.toFixed(1)} bits per texel`,
    );
    const iphone = await profileRow(page, 'iphone');
    expect(iphone.formats).toEqual(android.formats);
    expect(iphone.uastc.target).toBe('astc-4x4');
    const core = await profileRow(page, 'core');
    expect(core.formats).toEqual(['rgba8']);
    expect([core.uastc.target, core.etc1s.target, core.smallest, core.best]).toEqual(['rgba32', 'rgba32', '', '']);
    // The rule, applied to the shipped figures: ★ the lowest mean of the fewest bits, ◆ the lowest mean of the compressed.
    const mean = (format: string) => figures.formats[format].stats.mean;
    const lowest = (formats: string[]) => formats.reduce((a, b) => (mean(b) < mean(a) ? b : a));
    expect(desktop.smallest).toBe(lowest(['bc1', 'bc1-xy']));
    expect(desktop.best).toBe(lowest(['bc1', 'bc1-xy', 'bc3n', 'bc5']));
    expect(android.smallest).toBe(lowest(['etc2', 'etc2-xy']));
    expect(android.best).toBe(lowest(['etc2', 'etc2-xy', 'eac-rg']));
    // Every format the lesson ships figures for is measured: nothing to measure.
    await expect(page.locator('#profiles-measure')).toHaveCount(0);
    await expect(page.locator('#profiles-source')).toHaveText('The figures of Waves that the lesson ships (high effort).');
  });

  test('for a map someone brings, from the Worker’s measurements, with a button that measures what is missing', async ({ page }) => {
    await openLesson(page, '?step=workbench&lang=en&left=bc1&right=bc5');
    await page.setInputFiles('#map-file', { name: 'bumps.png', mimeType: 'image/png', buffer: normalMapPng(64) });
    await expect(page.locator('#work-messages')).toContainText('Now showing bumps.png (64×64).', { timeout: 60_000 });
    await openProfiles(page);
    await expect(page.locator('#profiles-source')).toHaveText('The figures of bumps.png measured in this browser (high effort).');
    const before = await profileRow(page, 'android');
    expect(before.texts.find((text) => text.startsWith('EAC RG11'))).toContain('not measured');
    expect(before.best).toBe('');
    const button = page.locator('#profiles-measure');
    await expect(button).toHaveText(/^Measure what is missing \(\d formats\)$/);
    await button.click();
    await expect(button).toHaveCount(0, { timeout: 90_000 });
    const after = await profileRow(page, 'android');
    expect(after.texts.join('\n')).not.toContain('not measured');
    // ASTC is astcenc's: the page does not make it, and says how to bring it instead.
    expect(after.texts.find((text) => text.startsWith('ASTC 4×4'))).toContain('made by astcenc, not by the page');
    // The figures are the workbench's own: the same as its numbers table.
    const eacMean = await page.locator('#numbers tr[data-format="eac-rg"] td').nth(3).textContent();
    expect(after.texts.find((text) => text.startsWith('EAC RG11'))).toContain(`${eacMean} /`);
    expect(after.best).not.toBe('');
  });
});

/** A 64² bumps map written the DirectX way: green turned over. */
function directXPng(): Buffer {
  const png = PNG.sync.read(normalMapPng(64));
  for (let i = 1; i < png.data.length; i += 4) png.data[i] = 255 - png.data[i];
  return PNG.sync.write(png);
}

async function bring(page: Page, name: string, buffer: Buffer): Promise<void> {
  await page.setInputFiles('#map-file', { name, mimeType: 'image/png', buffer });
  await expect(page.locator('#work-messages')).toContainText(`Now showing ${name} (64×64).`, { timeout: 60_000 });
}

/** The mean and max of a format in the workbench's numbers table. */
const numbers = (page: Page, format: string) =>
  page.locator(`#numbers tr[data-format="${format}"] td`).evaluateAll((cells) => [cells[3].textContent, cells[6].textContent]);

test.describe('a map in DirectX convention', () => {
  test('is guessed as such, with its confidence; the switch flips green before encoding, and the figures are the original’s', async ({
    page,
  }) => {
    await openLesson(page, '?step=workbench&lang=en&left=bc1&right=bc5');
    await expect(page.locator('#green-switch')).toBeHidden(); // a built-in map is OpenGL-style
    await bring(page, 'bumps-gl.png', normalMapPng(64));
    await expect(page.locator('#green-guess')).toHaveText(
      /^Looks like OpenGL convention \(green up\), confidence \d+ %: a guess from the map’s slopes\.$/,
    );
    const original = { bc1: await numbers(page, 'bc1'), bc5: await numbers(page, 'bc5') };

    await bring(page, 'bumps-dx.png', directXPng());
    await expect(page.locator('#green-guess')).toHaveText(/^Looks like DirectX convention \(green down\), confidence (\d+) %/);
    const percent = Number(/confidence (\d+) %/.exec((await page.locator('#green-guess').textContent()) ?? '')![1]);
    expect(percent).toBeGreaterThan(50);
    const flip = page.getByLabel('Green points down (DirectX): flip y before encoding');
    await expect(flip).not.toBeChecked();
    await flip.check();
    // Read and encoded again, green turned over: the same texels as the original, so the same figures.
    await expect(page.locator('#work-messages')).toContainText('Now showing bumps-dx.png (64×64).', { timeout: 60_000 });
    await expect
      .poll(async () => ({ bc1: await numbers(page, 'bc1'), bc5: await numbers(page, 'bc5') }), { timeout: 60_000 })
      .toEqual(original);
    // The guess is of the file as it came: still DirectX.
    await expect(page.locator('#green-guess')).toContainText('Looks like DirectX convention');
    await expect(flip).toBeChecked();

    // Kept for that map: another map, then this one again.
    await bring(page, 'bumps-gl.png', normalMapPng(64));
    await expect(flip).not.toBeChecked();
    await bring(page, 'bumps-dx.png', directXPng());
    await expect(flip).toBeChecked();
    // A built-in map again: no switch.
    await page.locator('#map-builtin').selectOption('tiles');
    await expect(page.locator('#green-switch')).toBeHidden();
  });
});
