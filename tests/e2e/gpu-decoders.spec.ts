/**
 * The GPU's decoders of the phone and modern formats, against references we did not write:
 * SwiftShader's ETC2 and EAC RG11 against Ericsson's etcpack decoder (the fixture's texels),
 * its ASTC 4×4 against astcenc's own decode (when astcenc is installed), and its BC7 against
 * the blocks our mode-6 encoder meant. Each texture is drawn texel for texel (texelFetch at
 * gl_FragCoord) into an RGBA8 framebuffer and read back.
 */
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { delimiter, join } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { wavyNormals } from '../../src/assets/wavy';
import { decodeBC7Mode6Block, encodeBC7Mode6 } from '../../src/texture/codecs/bc7/bc7-mode6';
import { encodeNormalsRGBA8 } from '../../src/texture/normals/normal-map';
import { eacRG11OracleTexture, etc2OracleTexture, type OracleTexture } from '../unit/fixtures/etc-gpu-oracle';

const EXTENSIONS: Record<number, string> = {
  0x9274: 'WEBGL_compressed_texture_etc',
  0x9272: 'WEBGL_compressed_texture_etc',
  0x93b0: 'WEBGL_compressed_texture_astc',
  0x8e8c: 'EXT_texture_compression_bptc',
};

/** Uploads, draws and reads back one texture in a blank page; null when the extension is missing. */
async function decodeOnGPU(page: Page, texture: OracleTexture): Promise<number[] | null> {
  await page.setContent('<canvas id="c"></canvas>');
  return page.evaluate(
    ({ width, height, data, internalFormat, extension }) => {
      const canvas = document.getElementById('c') as HTMLCanvasElement;
      canvas.width = width;
      canvas.height = height;
      const gl = canvas.getContext('webgl2', { antialias: false });
      if (!gl || !gl.getExtension(extension)) return null;
      gl.bindTexture(gl.TEXTURE_2D, gl.createTexture());
      gl.compressedTexImage2D(gl.TEXTURE_2D, 0, internalFormat, width, height, 0, new Uint8Array(data));
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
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
          '#version 300 es\nvoid main() { vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)); gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }',
        ),
      );
      gl.attachShader(
        program,
        shader(
          gl.FRAGMENT_SHADER,
          '#version 300 es\nprecision highp float; uniform sampler2D map; out vec4 colour; void main() { colour = texelFetch(map, ivec2(gl_FragCoord.xy), 0); }',
        ),
      );
      gl.linkProgram(program);
      gl.useProgram(program);
      gl.viewport(0, 0, width, height);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      const pixels = new Uint8Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
      if (gl.getError() !== gl.NO_ERROR) throw new Error('GL error while decoding');
      return Array.from(pixels);
    },
    {
      width: texture.width,
      height: texture.height,
      data: Array.from(texture.data),
      internalFormat: texture.internalFormat,
      extension: EXTENSIONS[texture.internalFormat],
    },
  );
}

function expectWithin(texture: OracleTexture, pixels: number[] | null): void {
  expect(pixels, `${EXTENSIONS[texture.internalFormat]} is missing`).not.toBeNull();
  let max = 0;
  for (let i = 0; i < texture.expected.length; i++) max = Math.max(max, Math.abs((pixels as number[])[i] - texture.expected[i]));
  expect(max).toBeLessThanOrEqual(texture.tolerance);
}

test.describe('the GPU’s decoders against references we did not write', () => {
  test('ETC2 RGB: SwiftShader decodes every fixture block (all five modes) exactly as etcpack does', async ({ page }) => {
    const texture = etc2OracleTexture();
    expectWithin(texture, await decodeOnGPU(page, texture));
  });

  test('EAC RG11: SwiftShader decodes every fixture block as etcpack does, to 1 level in 8 bits', async ({ page }) => {
    const texture = eacRG11OracleTexture();
    expectWithin(texture, await decodeOnGPU(page, texture));
  });

  test('BC7: SwiftShader decodes our mode-6 blocks as the format reference says', async ({ page }) => {
    const blocks = encodeBC7Mode6(encodeNormalsRGBA8(wavyNormals(64, 64)), 64, 64);
    const expected = new Uint8Array(64 * 64 * 4);
    const texels = new Uint8Array(64);
    for (let b = 0; b < 256; b++) {
      decodeBC7Mode6Block(blocks, 16 * b, texels);
      for (let i = 0; i < 16; i++)
        expected.set(texels.subarray(4 * i, 4 * i + 4), 4 * ((4 * (b >> 4) + (i >> 2)) * 64 + 4 * (b % 16) + (i & 3)));
    }
    const texture: OracleTexture = {
      name: 'BC7',
      internalFormat: 0x8e8c,
      glName: 'COMPRESSED_RGBA_BPTC_UNORM_EXT',
      width: 64,
      height: 64,
      data: blocks,
      expected,
      tolerance: 0,
    };
    expectWithin(texture, await decodeOnGPU(page, texture));
  });

  const hasAstcenc = (process.env.PATH ?? '').split(delimiter).some((dir) => existsSync(join(dir, 'astcenc')));
  test("ASTC 4×4: SwiftShader decodes astcenc's file exactly as astcenc does", async ({ page }) => {
    test.skip(!hasAstcenc, 'astcenc is not installed (apt-get install astcenc)');
    const dir = mkdtempSync(join(tmpdir(), 'nml-astc-'));
    const png = new PNG({ width: 64, height: 64 });
    png.data = Buffer.from(encodeNormalsRGBA8(wavyNormals(64, 64)));
    writeFileSync(join(dir, 'in.png'), PNG.sync.write(png));
    execFileSync('astcenc', ['-cl', join(dir, 'in.png'), join(dir, 'a.astc'), '4x4', '-medium', '-silent']);
    execFileSync('astcenc', ['-dl', join(dir, 'a.astc'), join(dir, 'a.png'), '-silent']);
    const decoded = PNG.sync.read(readFileSync(join(dir, 'a.png')));
    const texture: OracleTexture = {
      name: 'ASTC',
      internalFormat: 0x93b0,
      glName: 'COMPRESSED_RGBA_ASTC_4x4_KHR',
      width: 64,
      height: 64,
      data: new Uint8Array(readFileSync(join(dir, 'a.astc')).subarray(16)),
      expected: new Uint8Array(decoded.data),
      tolerance: 0,
    };
    expectWithin(texture, await decodeOnGPU(page, texture));
  });
});
