/**
 * ASTC 4×4 and BC7 in the page: the built-in maps' files (astcenc's ASTC, encoded from
 * the picture turned over so that its blocks are in GL's order; our mode-6 BC7, whose blocks the
 * lab turns over) go to the GPU compressed; the GPU's decode of what the page uploaded is
 * astcenc's own decode of the committed file, and the bytes our mode-6 decoder gives; the lab's
 * shader rebuilds z from x in RGB and y in alpha; an ASTC file someone brings is decoded by the
 * GPU and measured; a file of 6×6 blocks is refused by name and the maps stay. The map's Basis
 * Universal UASTC file, brought, is transcoded under the page's CSP by three.js's transcoder (the
 * copy without eval) and gives basisu's figures, named for what it is; a transcoder that does not
 * arrive, and a file it refuses, are said, and the maps stay; the file is one row of the figures
 * table; the map's own ETC1S file, from the workbench, gives basisu's figures. The map encoded in
 * the page by basis_universal's encoder (a small brought map, UASTC, with its stages) is measured
 * and saved; Cancel during an ETC1S encode keeps those maps.
 */
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { delimiter, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { expect, test } from '@playwright/test';
import { PNG } from 'pngjs';
import { decodeBC7Mode6 } from '../../src/texture/codecs/bc7/bc7-mode6';
import { flipLevelVertically } from '../../src/texture/flip';
import { readTextureFile } from '../../src/texture/containers/texture-file';
import { canvasShot, differingFraction, normalMapPng, openLesson, settle } from './helpers';
import { uploadedTexels } from './uploaded-texels';

const ASSETS = fileURLToPath(new URL('../../public/assets/', import.meta.url));
const view = '?step=workbench&yaw=-30&pitch=20&dist=5&laz=-40&lel=35&fx=diffuse,normalMap,specular&lang=en&map=tiles';
const hasAstcenc = (process.env.PATH ?? '').split(delimiter).some((dir) => dir && existsSync(join(dir, 'astcenc')));

function largestDifference(a: ArrayLike<number>, b: ArrayLike<number>): number {
  expect(a.length).toBe(b.length);
  let most = 0;
  for (let i = 0; i < a.length; i++) most = Math.max(most, Math.abs(a[i] - b[i]));
  return most;
}

/** astcenc's own decode (`-dl`, no swizzle) of level 0 of an ASTC image, rows as the file stores them. */
function astcencDecode(data: Uint8Array, width: number, height: number, dir: string): Uint8Array {
  const header = Uint8Array.of(0x13, 0xab, 0xa1, 0x5c, 4, 4, 1, width & 255, width >> 8, 0, height & 255, height >> 8, 0, 1, 0, 0);
  writeFileSync(join(dir, 'level.astc'), Buffer.concat([header, data]));
  execFileSync('astcenc', ['-dl', join(dir, 'level.astc'), join(dir, 'level.png'), '-silent']);
  return new Uint8Array(PNG.sync.read(readFileSync(join(dir, 'level.png'))).data);
}

test.describe('ASTC 4×4 and BC7 on the cube', () => {
  test('the built-in map’s ASTC and BC7 sides go to the GPU compressed, and the page says so', async ({ page }) => {
    await openLesson(page, `${view}&left=astc&right=bc7`);
    const status = await page.evaluate(() => window.normalMapLab!.renderer.currentStatus.normalMaps);
    expect(status[0]).toMatchObject({ path: 'compressed', internalFormat: 'COMPRESSED_RGBA_ASTC_4x4_KHR' });
    expect(status[1]).toMatchObject({ path: 'compressed', internalFormat: 'COMPRESSED_RGBA_BPTC_UNORM_EXT' });
    // In GL's order already (ASTC) or turned over block by block (BC7): neither is left top row first.
    expect(status.map((s) => s?.rowsTopDown ?? false)).toEqual([false, false]);
    await expect(page.locator('#status')).toContainText(
      'Left: ASTC 4×4 (x in RGB, y in alpha) uploaded compressed with compressedTexImage2D as COMPRESSED_RGBA_ASTC_4x4_KHR',
    );
    await expect(page.locator('#status')).toContainText(
      'Right: BC7 (BPTC) uploaded compressed with compressedTexImage2D as COMPRESSED_RGBA_BPTC_UNORM_EXT',
    );
    expect(await page.evaluate(() => window.normalMapLab!.renderer.gl.getError())).toBe(0);
  });

  test('the GPU’s decode of the uploaded ASTC is astcenc’s decode of the committed file; BC7’s is our mode-6 decode, turned over', async ({
    page,
  }) => {
    test.skip(!hasAstcenc, 'astcenc is not installed (apt-get install astcenc)');
    await openLesson(page, `${view}&left=astc&right=bc7`);
    const astc = await uploadedTexels(page, 'astc');
    const file = readTextureFile(new Uint8Array(readFileSync(join(ASSETS, 'tiles-astc.ktx2'))));
    expect(file.rowsBottomUp).toBe(true); // row 0 of the file is the picture's bottom row: GL's row 0
    const expected = astcencDecode(file.levels[0].data, 512, 512, mkdtempSync(join(tmpdir(), 'nml-astc-e2e-')));
    // Both decode ASTC LDR to 8 bits exactly as the specification says (tests/e2e/gpu-decoders.spec.ts: 0 apart).
    expect(largestDifference(astc.rgba, expected)).toBeLessThanOrEqual(0);

    const bc7 = await uploadedTexels(page, 'bc7');
    const dds = readTextureFile(new Uint8Array(readFileSync(join(ASSETS, 'tiles-bc7.dds'))));
    const ours = flipLevelVertically('rgba8', 512, 512, decodeBC7Mode6(dds.levels[0].data, 512, 512));
    expect(largestDifference(bc7.rgba, ours)).toBe(0);
  });

  test('x in RGB and y in alpha, z rebuilt: the ASTC cube is the RGBA8 cube within what ASTC loses', async ({ page }) => {
    await openLesson(page, `${view}&left=rgba8`);
    const reference = await canvasShot(page);
    await openLesson(page, `${view}&left=astc`);
    const astc = await canvasShot(page);
    await openLesson(page, `${view}&left=bc7`);
    const bc7 = await canvasShot(page);
    // Measured here (SwiftShader, tiles): ASTC 0 %, BC7 0.04 % of pixels beyond pixelmatch's 0.1.
    // Without the xy-ra rebuild (x, x, x read as a normal) ASTC differs in 12.5 % of them.
    expect(differingFraction(reference, astc)).toBeLessThan(0.01);
    expect(differingFraction(reference, bc7)).toBeLessThan(0.01);
  });

  test('a GPU without ASTC or BPTC: ASTC is not available and the page says why, BC7 (all mode 6) is decoded on the CPU, the other side keeps its map', async ({
    page,
  }) => {
    // As a desktop GPU without ASTC would answer, and one without BPTC (a phone): before the page's scripts run.
    await page.addInitScript(() => {
      const prototype = WebGL2RenderingContext.prototype as unknown as { getExtension(name: string): unknown };
      const getExtension = prototype.getExtension;
      prototype.getExtension = function (this: WebGL2RenderingContext, name: string) {
        return name === 'WEBGL_compressed_texture_astc' || name === 'EXT_texture_compression_bptc' ? null : getExtension.call(this, name);
      };
    });
    await openLesson(page, `${view}&left=astc&right=bc1`);
    const status = await page.evaluate(() => window.normalMapLab!.renderer.currentStatus.normalMaps);
    expect(status[0]).toMatchObject({ path: 'unavailable', missingExtension: 'WEBGL_compressed_texture_astc' });
    expect(status[1]).toMatchObject({ path: 'compressed', internalFormat: 'COMPRESSED_RGB_S3TC_DXT1_EXT' });
    await expect(page.locator('#status')).toContainText(
      'Left: ASTC 4×4 (x in RGB, y in alpha) is not available on this device: its GPU does not sample it (WEBGL_compressed_texture_astc is missing) and the lesson has no CPU decoder for it.',
    );
    // The DXT1 side is drawn as ever: the same pixels as on a page where ASTC is there.
    const withoutASTC = await canvasShot(page);
    await openLesson(page, `${view}&left=bc7&right=bc1`);
    expect((await page.evaluate(() => window.normalMapLab!.renderer.currentStatus.normalMaps))[0]).toMatchObject({
      path: 'cpu-decoded',
      internalFormat: 'RGBA8',
      decodedBecause: 'no-extension',
    });
    expect(await page.evaluate(() => window.normalMapLab!.renderer.gl.getError())).toBe(0);
    const context = await page
      .context()
      .browser()!
      .newContext({ viewport: { width: 1100, height: 800 }, deviceScaleFactor: 1, serviceWorkers: 'block' });
    const full = await context.newPage();
    await openLesson(full, `${view}&left=astc&right=bc1`);
    const withASTC = await canvasShot(full);
    await context.close();
    const half = (png: PNG, from: number) => {
      const out = new PNG({ width: png.width / 2, height: png.height });
      PNG.bitblt(png, out, from, 0, png.width / 2, png.height, 0, 0);
      return out;
    };
    expect(differingFraction(half(withoutASTC, withoutASTC.width / 2), half(withASTC, withASTC.width / 2))).toBe(0);
  });

  test('the lesson’s own ASTC (KTX2) and BC7 (DDS) files, brought back: the GPU’s decode gives the shipped figures', async ({ page }) => {
    await openLesson(page, `${view}&left=bc1&right=rgba8`);
    const shipped = (
      JSON.parse(readFileSync(join(ASSETS, 'tiles-figures.json'), 'utf8')) as { formats: Record<string, { stats: Record<string, number> }> }
    ).formats;
    for (const [name, format, label] of [
      ['tiles-astc.ktx2', 'astc', 'ASTC 4×4 (x in RGB, y in alpha)'],
      ['tiles-bc7.dds', 'bc7', 'BC7 (BPTC)'],
    ] as const) {
      await page.setInputFiles('#map-file', { name, mimeType: 'application/octet-stream', buffer: readFileSync(join(ASSETS, name)) });
      await expect(page.locator('#work-messages')).toContainText(`${name} is now the ${label} side of tiles`, { timeout: 60_000 });
      const stats = await page.evaluate((format) => window.normalMapLab!.maps().variant(format)!.stats, format);
      // The shipped figures came from astcenc's decode (ASTC) and our mode-6 decoder (BC7); the
      // GPU decodes both to the same bytes, so the figures are the same to rounding.
      for (const key of ['mean', 'rms', 'p99', 'max'] as const)
        expect(Math.abs(stats[key] - shipped[format].stats[key]), `${format} ${key}`).toBeLessThan(1e-9);
      const status = await page.evaluate(() => window.normalMapLab!.renderer.currentStatus.normalMaps);
      expect(status[1]).toMatchObject({ path: 'compressed' });
      expect(status[1]?.rowsTopDown ?? false).toBe(false); // in GL's order (ASTC) or turned over (BC7 mode 6)
    }
    // A Basis file: three.js's transcoder (the page's copy without eval, src/vendor/), loaded only
    // now, under the page's CSP (the preview server's header), transcodes it to the target
    // KTX2Loader picks on this context; the figures are bench/results/basis-figures.json's, which
    // basisu's own transcoder and decoders gave (tests/unit/texture/basis-transcode.test.ts: the same blocks).
    const started = Date.now();
    const transcoderLoaded = () =>
      page.evaluate(() => performance.getEntriesByType('resource').some((e) => e.name.includes('basis_transcoder')));
    expect(await transcoderLoaded()).toBe(false);
    await page.evaluate(() => {
      const seen: string[] = [];
      document.addEventListener('securitypolicyviolation', (e) => seen.push(`${e.violatedDirective} ${e.blockedURI}`));
      (window as unknown as { cspViolations: string[] }).cspViolations = seen;
    });
    const bring = (name: string, buffer: Buffer) => page.setInputFiles('#map-file', { name, mimeType: 'application/octet-stream', buffer });
    const uastc = readFileSync(join(ASSETS, 'tiles-uastc.ktx2'));
    // The transcoder's script not arriving ends the bring with a message, the maps stay; the next bring loads it.
    await page.route(/basis_transcoder[^/]*\.js$/, (route) => route.fulfill({ status: 404 }));
    await bring('tiles-uastc.ktx2', uastc);
    await expect(page.locator('#work-messages li.error')).toContainText(
      'tiles-uastc.ktx2 could not be used: three.js’s Basis transcoder could not be loaded: the file',
    );
    expect(await page.evaluate(() => window.normalMapLab!.maps().variant('astc')!.label)).toBeUndefined();
    await page.unroute(/basis_transcoder[^/]*\.js$/);
    await bring('tiles-uastc.ktx2', uastc);
    const said = page.locator('#work-messages li', { hasText: 'tiles-uastc.ktx2 (Basis UASTC) was transcoded to' });
    await expect(said).toContainText('shown in ASTC’s place (x in RGB, y in alpha, as the shader reads it) and measured against tiles');
    const shownIn = /transcoded to (.+?), as KTX2Loader/.exec((await said.textContent()) ?? '')![1];
    const TARGETS: Record<string, string> = { 'ASTC 4×4': 'astc-4x4', BC7: 'bc7', BC3: 'bc3', 'ETC2 RGBA': 'etc2' };
    const target = TARGETS[shownIn];
    const stats = await page.evaluate(() => window.normalMapLab!.maps().variant('astc')!.stats);
    const figures = (
      JSON.parse(readFileSync(fileURLToPath(new URL('../../bench/results/basis-figures.json', import.meta.url)), 'utf8')) as {
        maps: Array<{ map: string; codecs: Array<{ codec: string; targets: Record<string, { mean: number; max: number }> }> }>;
      }
    ).maps.find((m) => m.map === 'tiles')!.codecs;
    const expected = figures.find((c) => c.codec === 'uastc')!.targets[target];
    // The figures are rounded to 1e-6°.
    expect(Math.abs(stats.mean - expected.mean), `uastc → ${target} mean`).toBeLessThan(2e-6);
    expect(Math.abs(stats.max - expected.max), `uastc → ${target} max`).toBeLessThan(2e-6);
    // Shown: the right side is it, named for what it is, with its figure; drawn from its own blocks.
    expect(await page.evaluate(() => window.normalMapLab!.scene().maps.right)).toBe('astc');
    await expect(page.locator('#label-right')).toContainText(`Basis UASTC → ${shownIn} (x in RGB, y in alpha)`);
    await expect(page.locator('#label-right')).toContainText(`mean ${stats.mean.toFixed(2)}°`);
    const status = await page.evaluate(() => window.normalMapLab!.renderer.currentStatus.normalMaps);
    expect(status[1]).toMatchObject({ path: 'compressed' });
    await expect(page.locator('#status')).toContainText(`Right: Basis UASTC → ${shownIn} (x in RGB, y in alpha) uploaded compressed as`);
    // One row in the figures table, its effort its file's (the file stands at either effort).
    const rows = page.locator('#numbers tbody tr[data-format="astc"]');
    await expect(rows).toHaveCount(1);
    await expect(rows.locator('td').first()).toHaveText('from its file');
    // A Basis file the transcoder refuses (cut short): said so, and the last good image stays.
    await bring('cut.ktx2', uastc.subarray(0, 4000));
    await expect(page.locator('#work-messages li.error')).toContainText('cut.ktx2 could not be used: three.js’s Basis transcoder refuses');
    expect(await page.evaluate(() => window.normalMapLab!.maps().variant('astc')!.label)).toMatchObject({ key: 'file.basis.label' });
    // The built-in map's own ETC1S file (basisu's, shipped with the lesson), measured from the
    // workbench as a brought one is, with basisu's figures; the button is a built-in map's only.
    await page.selectOption('#basis-codec', 'etc1s');
    await expect(page.locator('#basis-shipped')).toHaveAccessibleName(/ETC1S file of tiles that basisu/);
    await page.click('#basis-shipped');
    const fromBasisu = page.locator('#work-messages li', { hasText: 'tiles-etc1s.ktx2 (Basis ETC1S) was transcoded to' });
    await expect(fromBasisu).toContainText('measured against tiles');
    const etc1sTarget = TARGETS[/transcoded to (.+?), as KTX2Loader/.exec((await fromBasisu.textContent()) ?? '')![1]];
    const etc1s = await page.evaluate(() => window.normalMapLab!.maps().variant('astc')!.stats);
    const etc1sExpected = figures.find((c) => c.codec === 'etc1s')!.targets[etc1sTarget];
    expect(Math.abs(etc1s.mean - etc1sExpected.mean), `etc1s → ${etc1sTarget} mean`).toBeLessThan(2e-6);
    await expect(page.locator('#label-right')).toContainText('Basis ETC1S →');
    console.log(`Basis file in the page (a failed load, a bring, a refusal, the shipped ETC1S): ${Date.now() - started} ms`);
    // A map encoded here by basis_universal's encoder (src/vendor/basis_encoder.js, its own Worker,
    // under the CSP): a small one brought first (512² UASTC takes 5 to 20 s on this machine's
    // SwiftShader runs). UASTC, with its stages on the work line, read back and measured as a
    // brought file is; UASTC's 8 bits beat DXT1's 4 on the same map (the unit test compares the
    // encoder's files with basisu's figures).
    const encodeStarted = Date.now();
    await bring('bumps.png', normalMapPng(128));
    await expect(page.locator('#work-messages')).toContainText('Now showing bumps.png (128×128)', { timeout: 30_000 });
    expect(await page.evaluate(() => performance.getEntriesByType('resource').some((e) => e.name.includes('basis_encoder')))).toBe(false);
    await page.selectOption('#basis-codec', 'uastc');
    await page.click('#basis-encode');
    await expect(page.locator('#work-label')).toContainText('Basis UASTC:');
    const done = page.locator('#work-messages li', { hasText: 'Basis UASTC of bumps.png:' });
    await expect(done).toContainText(/KiB in the file \(\d\.\d\d bits\/texel with every level\), encoded in \d+\.\d s\./, {
      timeout: 30_000,
    });
    await expect(done).toContainText(`bumps.png (Basis UASTC) was transcoded to ${shownIn}`);
    const [encoded, dxt1] = await page.evaluate(() => [
      window.normalMapLab!.maps().variant('astc')!.stats,
      window.normalMapLab!.maps().variant('bc1')!.stats,
    ]);
    expect(encoded.mean).toBeLessThan(dxt1.mean);
    await expect(page.locator('#label-right')).toContainText(`Basis UASTC → ${shownIn}`);
    await expect(page.locator('#label-right')).toContainText(`mean ${encoded.mean.toFixed(2)}°`);
    const download = page.waitForEvent('download');
    await page.click('#basis-save');
    expect((await download).suggestedFilename()).toBe('bumps-basis-uastc.ktx2');
    const uastcEncodeMs = Date.now() - encodeStarted;
    // Cancel during an ETC1S encode: its Worker is stopped, said so, and the UASTC maps stay.
    await page.selectOption('#basis-codec', 'etc1s');
    await page.click('#basis-encode');
    await expect(page.locator('#work-label')).toContainText('Basis ETC1S:');
    await page.click('#cancel');
    await expect(page.locator('#work-messages')).toContainText('Cancelled the Basis ETC1S encode; the previous maps stay.');
    await expect(page.locator('#work')).toBeHidden();
    expect(await page.evaluate(() => window.normalMapLab!.maps().variant('astc')!.stats.mean)).toBe(encoded.mean);
    expect(await page.evaluate(() => window.normalMapLab!.scene().maps.right)).toBe('astc');
    expect(await page.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations)).toEqual([]);
    console.log(
      `Basis encodes in the page: a 128² map brought, UASTC encoded, measured, saved ${uastcEncodeMs} ms; with the ETC1S cancel ${Date.now() - encodeStarted} ms`,
    );
  });

  test('a PNG brought while a side shows ASTC is adopted; that side shows RGBA8, and the page says it has no ASTC encoder', async ({
    page,
  }) => {
    await openLesson(page, `${view}&left=bc1&right=astc`);
    await page.setInputFiles('#map-file', { name: 'bumps.png', mimeType: 'image/png', buffer: normalMapPng(128) });
    await expect(page.locator('#work-messages')).toContainText('Now showing bumps.png (128×128)', { timeout: 60_000 });
    await expect(page.locator('#work-messages')).toContainText(
      'of bumps.png: The page has no ASTC encoder; ASTC maps are made by ARM’s astcenc',
    );
    expect(await page.evaluate(() => window.normalMapLab!.scene().maps)).toMatchObject({ left: 'bc1', right: 'rgba8' });
  });

  test('an .astc file of 6×6 blocks is refused by name, and the maps on screen stay', async ({ page }) => {
    await openLesson(page, `${view}&left=astc&right=bc7`);
    const before = await canvasShot(page);
    let bytes: Buffer;
    if (hasAstcenc) {
      const dir = mkdtempSync(join(tmpdir(), 'nml-astc6-'));
      execFileSync('astcenc', ['-cl', join(ASSETS, 'tiles-normal.png'), join(dir, 'six.astc'), '6x6', '-fast', '-normal', '-silent']);
      bytes = readFileSync(join(dir, 'six.astc'));
    } else {
      bytes = Buffer.from(Uint8Array.of(0x13, 0xab, 0xa1, 0x5c, 6, 6, 1, 0, 2, 0, 0, 2, 0, 1, 0, 0, ...new Uint8Array(86 * 86 * 16)));
    }
    expect(bytes[4]).toBe(6);
    await page.setInputFiles('#map-file', { name: 'six.astc', mimeType: 'application/octet-stream', buffer: bytes });
    await expect(page.locator('#work-messages li.error')).toContainText(
      'six.astc could not be used: Unsupported .astc file: 6×6 blocks; the lesson reads ASTC 4×4. The previous maps stay.',
    );
    expect(await page.evaluate(() => window.normalMapLab!.maps().name)).toBe('tiles');
    await settle(page);
    expect(differingFraction(before, await canvasShot(page))).toBe(0);
  });

  test('an ASTC file astcenc made of the map on screen: uploaded compressed as it is, decoded by the GPU, measured', async ({ page }) => {
    test.skip(!hasAstcenc, 'astcenc is not installed (apt-get install astcenc)');
    const dir = mkdtempSync(join(tmpdir(), 'nml-astc-bring-'));
    execFileSync('astcenc', ['-cl', join(ASSETS, 'tiles-normal.png'), join(dir, 'tiles.astc'), '4x4', '-medium', '-normal', '-silent']);
    await openLesson(page, `${view}&left=bc1&right=astc`);
    const shippedSide = await canvasShot(page);
    await page.setInputFiles('#map-file', {
      name: 'tiles.astc',
      mimeType: 'application/octet-stream',
      buffer: readFileSync(join(dir, 'tiles.astc')),
    });
    await expect(page.locator('#work-messages')).toContainText('tiles.astc is now the ASTC 4×4 (x in RGB, y in alpha) side of tiles', {
      timeout: 60_000,
    });
    await settle(page);
    const status = await page.evaluate(() => window.normalMapLab!.renderer.currentStatus.normalMaps);
    // astcenc's .astc holds the top row first and its blocks cannot be turned over: it stays so, read at 1 − v.
    expect(status[1]).toMatchObject({ path: 'compressed', internalFormat: 'COMPRESSED_RGBA_ASTC_4x4_KHR', rowsTopDown: true });
    await expect(page.locator('#status')).toContainText('the lab’s shader reads it at (u, 1 − v)');
    // Drawn the right way up: the same surface as the shipped ASTC (the same encoder on the same
    // texels, turned over): 0.2 % of pixels apart here. Read at v instead, every bump is lit from
    // the wrong side: 5.8 %.
    expect(differingFraction(shippedSide, await canvasShot(page))).toBeLessThan(0.01);
    // Its figures, from the GPU's decode, beside the shipped ones from astcenc's own decode.
    const figures = await page.evaluate(() => window.normalMapLab!.maps().variant('astc')!.stats);
    const shipped = (
      JSON.parse(readFileSync(join(ASSETS, 'tiles-figures.json'), 'utf8')) as { formats: { astc: { stats: { mean: number } } } }
    ).formats.astc.stats;
    expect(figures.texels).toBe(512 * 512);
    // 0.3043° against 0.3040° here.
    expect(Math.abs(figures.mean - shipped.mean)).toBeLessThan(0.05);
  });
});
