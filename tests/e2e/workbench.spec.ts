/**
 * The compression workbench: the split view, the numbers and the error view per side, every format
 * measured, a map of your own encoded in the Worker, and the GPU decoding exactly what our decoders
 * decode.
 */
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { decodeToRGBA8 } from '../../src/texture/decode';
import { readDDS } from '../../src/texture/containers/dds';
import { levelByteLength, type TextureFormat } from '../../src/texture/storage';
import { canvasShot, differingFraction, frames, nextFrame, normalMapPng, openLesson, settle } from './helpers';

function half(shot: PNG, side: 'left' | 'right'): PNG {
  const out = new PNG({ width: Math.floor(shot.width / 2) - 4, height: shot.height });
  const x0 = side === 'left' ? 0 : Math.ceil(shot.width / 2) + 4;
  PNG.bitblt(shot, out, x0, 0, out.width, out.height, 0, 0);
  return out;
}

async function measured(page: Page, formats: string[]): Promise<void> {
  for (const format of formats) await expect(page.locator(`#numbers tr[data-format="${format}"]`)).toBeVisible({ timeout: 60_000 });
}

test.describe('the compression workbench', () => {
  test('the split view shows two different halves: DXT1 left, Z-stripped DXT1 right', async ({ page }) => {
    await openLesson(page, '?step=workbench');
    const split = await canvasShot(page);
    await expect(page.locator('#label-left')).toContainText('DXT1 (BC1)');
    await expect(page.locator('#label-right')).toContainText('Z-stripped DXT1');
    const frame = await frames(page);
    await page.getByLabel('Right', { exact: true }).selectOption('bc1');
    await nextFrame(page, frame);
    const single = await canvasShot(page);
    // The left half is DXT1 in both; the right half differs only where the maps do.
    expect(differingFraction(half(split, 'left'), half(single, 'left'))).toBe(0);
    const rightDiff = differingFraction(half(split, 'right'), half(single, 'right'), 0);
    expect(rightDiff).toBeGreaterThan(0.05); // measured: 0.16 (the cube covers about 45 % of the half)
  });

  test('dragging the divider moves the split, and the keyboard moves it too', async ({ page }) => {
    await openLesson(page, '?step=workbench');
    const box = (await page.locator('#view').boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.3, box.y + box.height / 2, { steps: 4 });
    await page.mouse.up();
    await expect.poll(() => page.evaluate(() => window.normalMapLab!.scene().maps.divider)).toBeCloseTo(0.3, 1);
    await page.locator('#divider').focus();
    await page.keyboard.press('ArrowRight');
    await expect(page.locator('#divider')).toHaveAttribute('aria-valuenow', '32');
  });

  test('the numbers, the gain of Z-stripping, the tilt table and the error legend appear', async ({ page }) => {
    await openLesson(page, '?step=workbench');
    await measured(page, ['bc1', 'bc1-xy']);
    const mean = Number((await page.locator('#numbers tr[data-format="bc1"] td').nth(3).innerText()).replace('°', ''));
    expect(mean).toBeGreaterThan(0.2);
    expect(mean).toBeLessThan(1.5);
    await expect(page.locator('#gain')).toContainText(/Z-stripping (raises|lowers) DXT1's mean angular error by \d+\.\d %/);
    await expect(page.locator('#tilt tbody tr')).toHaveCount(3);
    await expect(page.locator('#legend-ticks')).toContainText('≥ 3°');
    await expect(page.locator('#label-left')).toContainText(/mean \d\.\d\d° · max \d\.\d\d°/);
    // Measuring encodes the exact wavy surface in the Worker: byte for byte the committed files.
    const same = await page.evaluate(async () => {
      const maps = window.normalMapLab!.maps();
      const results = [];
      for (const [format, file] of [
        ['bc1', 'wavy-bc1.dds'],
        ['bc1-xy', 'wavy-bc1-xy.dds'],
      ] as const) {
        const committed = new Uint8Array(await (await fetch(`assets/${file}`)).arrayBuffer());
        const measured = maps.variant(format)!.dds;
        results.push(committed.length === measured.length && committed.every((b, i) => b === measured[i]));
      }
      return results;
    });
    expect(same).toEqual([true, true]);
  });

  test('the error view puts the angular error on the cube, per side', async ({ page }) => {
    await openLesson(page, '?step=workbench');
    await measured(page, ['bc1', 'bc1-xy']);
    const lit = await canvasShot(page);
    const frame = await frames(page);
    await page.getByLabel(/Show the angular error/).check();
    await nextFrame(page, frame);
    const error = await canvasShot(page);
    expect(differingFraction(lit, error)).toBeGreaterThan(0.2);
    expect(await page.evaluate(() => window.normalMapLab!.renderer.gl.getError())).toBe(0);
  });

  test('measures every format, BC5 and DXT5nm far below DXT1', async ({ page }) => {
    test.setTimeout(120_000);
    await openLesson(page, '?step=workbench');
    await page.getByRole('button', { name: 'Measure every format' }).click();
    await measured(page, ['bc1', 'bc1-xy', 'bc3n', 'bc5', 'rgba8']);
    const meanOf = async (format: string) =>
      Number((await page.locator(`#numbers tr[data-format="${format}"] td`).nth(3).innerText()).replace('°', ''));
    expect(await meanOf('bc5')).toBeLessThan((await meanOf('bc1')) / 2);
    expect(await meanOf('bc3n')).toBeLessThan((await meanOf('bc1')) / 1.5);
    // Uncompressed, only 8-bit rounding is left: about 0.17° on average.
    expect(await meanOf('rgba8')).toBeLessThan(0.25);
    expect(await meanOf('rgba8')).toBeLessThan(await meanOf('bc5'));
  });

  test('a dropped file that is not an image gives a message and keeps the old maps', async ({ page }) => {
    await openLesson(page, '?step=workbench');
    const before = await canvasShot(page);
    await page.setInputFiles('#map-file', {
      name: 'broken<img src=x onerror=alert(1)>.png',
      mimeType: 'image/png',
      buffer: Buffer.from('this is not a PNG'),
    });
    await expect(page.locator('#work-messages li.error')).toContainText('could not be used');
    await expect(page.locator('#work-messages li.error')).toContainText('<img src=x onerror=alert(1)>');
    await expect(page.locator('#work-messages img')).toHaveCount(0);
    expect(await page.evaluate(() => window.normalMapLab!.maps().name)).toBe('wavy');
    await settle(page);
    expect(differingFraction(before, await canvasShot(page))).toBe(0);
  });

  test('a map of your own replaces the wavy one, and each variant downloads as a DDS', async ({ page }) => {
    await openLesson(page, '?step=workbench');
    const before = await canvasShot(page);
    await page.setInputFiles('#map-file', { name: 'bumps.png', mimeType: 'image/png', buffer: normalMapPng(128) });
    await expect(page.locator('#work-messages')).toContainText('Now showing bumps.png (128×128)', { timeout: 60_000 });
    await settle(page);
    expect(differingFraction(before, await canvasShot(page))).toBeGreaterThan(0.02);
    await measured(page, ['bc1', 'bc1-xy']);
    const downloading = page.waitForEvent('download');
    await page.getByRole('button', { name: 'Download DXT1 (BC1), high effort, as DDS' }).click();
    const download = await downloading;
    expect(download.suggestedFilename()).toBe('bumps-bc1-high.dds');
    const chunks: Buffer[] = [];
    for await (const chunk of await download.createReadStream()) chunks.push(chunk as Buffer);
    const dds = readDDS(new Uint8Array(Buffer.concat(chunks)));
    expect(dds).toMatchObject({ format: 'bc1', width: 128, height: 128 });
    expect(dds.levels).toHaveLength(8);
  });

  test('a large map encodes in the Worker with progress, the page stays usable, and Cancel keeps the old maps', async ({ page }) => {
    await openLesson(page, '?step=workbench');
    await page.getByLabel('Encoder effort').selectOption('high');
    await page.setInputFiles('#map-file', { name: 'big.png', mimeType: 'image/png', buffer: normalMapPng(1024, 'grazing') });
    await expect(page.locator('#work')).toBeVisible({ timeout: 30_000 });
    await expect
      .poll(() => page.locator('#progress').evaluate((p: HTMLProgressElement) => p.value), { timeout: 30_000 })
      .toBeGreaterThan(0);
    // While it encodes, the page still answers: a key press draws a frame.
    const frame = await frames(page);
    await page.locator('#view').focus();
    await page.keyboard.press('ArrowLeft');
    await nextFrame(page, frame);
    await page.getByRole('button', { name: 'Cancel' }).click();
    await expect(page.locator('#work-messages')).toContainText('Cancelled big.png; the previous maps stay.');
    await expect(page.locator('#work')).toBeHidden();
    expect(await page.evaluate(() => window.normalMapLab!.maps().name)).toBe('wavy');
  });
});

test.describe('the GPU decodes exactly what our decoders decode', () => {
  const SIZE = 64;
  for (const [format, channels] of [
    ['bc1', 3],
    ['bc3', 4],
    ['bc4', 1],
    ['bc5', 2],
  ] as Array<[TextureFormat, number]>) {
    test(`${format}: texelFetch of random blocks equals decodeToRGBA8`, async ({ page }) => {
      let seed = format.length * 977;
      const data = Array.from({ length: levelByteLength(format, SIZE, SIZE) }, () => (seed = (seed * 1103515245 + 12345) >>> 0) >>> 24);
      const expected = Array.from(decodeToRGBA8(format, SIZE, SIZE, new Uint8Array(data)));
      await page.goto('./?step=workbench');
      const actual = await page.evaluate(
        ({ format, data, size }) => {
          const canvas = document.createElement('canvas');
          const gl = canvas.getContext('webgl2')!;
          const s3tc = gl.getExtension('WEBGL_compressed_texture_s3tc')!;
          const rgtc = gl.getExtension('EXT_texture_compression_rgtc')!;
          const internal = {
            bc1: s3tc.COMPRESSED_RGB_S3TC_DXT1_EXT,
            bc3: s3tc.COMPRESSED_RGBA_S3TC_DXT5_EXT,
            bc4: rgtc.COMPRESSED_RED_RGTC1_EXT,
            bc5: rgtc.COMPRESSED_RED_GREEN_RGTC2_EXT,
          }[format as 'bc1'];
          const texture = gl.createTexture();
          gl.bindTexture(gl.TEXTURE_2D, texture);
          gl.compressedTexImage2D(gl.TEXTURE_2D, 0, internal, size, size, 0, new Uint8Array(data));
          gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
          const target = gl.createTexture();
          gl.bindTexture(gl.TEXTURE_2D, target);
          gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, size, size);
          const fbo = gl.createFramebuffer();
          gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
          gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, target, 0);
          const shader = (type: number, source: string) => {
            const s = gl.createShader(type)!;
            gl.shaderSource(s, source);
            gl.compileShader(s);
            return s;
          };
          const program = gl.createProgram();
          gl.attachShader(
            program,
            shader(
              gl.VERTEX_SHADER,
              '#version 300 es\nvoid main(){ vec2 p = vec2(gl_VertexID & 1, gl_VertexID >> 1) * 4.0 - 1.0; gl_Position = vec4(p, 0, 1); }',
            ),
          );
          gl.attachShader(
            program,
            shader(
              gl.FRAGMENT_SHADER,
              '#version 300 es\nprecision highp float; uniform sampler2D t; out vec4 o; void main(){ o = texelFetch(t, ivec2(gl_FragCoord.xy), 0); }',
            ),
          );
          gl.linkProgram(program);
          gl.useProgram(program);
          gl.activeTexture(gl.TEXTURE0);
          gl.bindTexture(gl.TEXTURE_2D, texture);
          gl.viewport(0, 0, size, size);
          gl.drawArrays(gl.TRIANGLES, 0, 3);
          const pixels = new Uint8Array(size * size * 4);
          gl.readPixels(0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
          return { pixels: Array.from(pixels), error: gl.getError() };
        },
        { format, data, size: SIZE },
      );
      expect(actual.error).toBe(0);
      let mismatches = 0;
      for (let i = 0; i < SIZE * SIZE; i++) {
        for (let c = 0; c < channels; c++) if (actual.pixels[4 * i + c] !== expected[4 * i + c]) mismatches++;
      }
      expect(mismatches).toBe(0);
    });
  }
});
