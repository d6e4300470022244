/**
 * Our KTX2 files as another reader sees them: three.js's KTX2Loader (r187), the loader a web
 * page ships normal maps through, reads each file the lesson writes — the shipped ones and one
 * per format written here — and hands the GPU the same levels, sizes and bytes our reader does.
 * Where it refuses a file, the refusal is the fact a student needs: three.js r187 maps ETC2 RGB
 * only in its sRGB form (VK_FORMAT_ETC2_R8G8B8_SRGB_BLOCK), which would bend every normal, so
 * an ETC2 normal map reaches three.js as EAC RG11 instead (docs/benchmarks/phones.md, "KTX2 in other tools").
 */
import { readFileSync } from 'node:fs';
import * as THREE from 'three';
import { KTX2Loader } from 'three/examples/jsm/loaders/KTX2Loader.js';
import { describe, expect, it } from 'vitest';
import type { DDSImage } from '../../../../src/texture/containers/dds';
import { levelByteLength, mipChainSizes, type TextureFormat } from '../../../../src/texture/storage';
import { readKTX2, writeKTX2 } from '../../../../src/texture/containers/ktx2';

/** The three.js format constant each of the lesson's formats should arrive as (UNORM, not sRGB). */
const THREE_FORMAT: Partial<Record<TextureFormat, number>> = {
  rgba8: THREE.RGBAFormat,
  bc1: THREE.RGB_S3TC_DXT1_Format,
  bc3: THREE.RGBA_S3TC_DXT5_Format,
  bc4: THREE.RED_RGTC1_Format,
  bc5: THREE.RED_GREEN_RGTC2_Format,
  bc7: THREE.RGBA_BPTC_Format,
  'eac-r': THREE.R11_EAC_Format,
  'eac-rg': THREE.RG11_EAC_Format,
  astc: THREE.RGBA_ASTC_4x4_Format,
};

function loader(): KTX2Loader {
  const ktx2 = new KTX2Loader();
  // What detectSupport(renderer) would find on a desktop with every extension; a file that needs
  // no transcoder (not Basis) is read the same whatever the device has.
  ktx2.workerConfig = {
    astcSupported: true,
    astcHDRSupported: false,
    etc1Supported: true,
    etc2Supported: true,
    dxtSupported: true,
    bptcSupported: true,
    pvrtcSupported: false,
  };
  return ktx2;
}

function threeRead(bytes: Uint8Array): Promise<THREE.CompressedTexture | THREE.DataTexture> {
  return new Promise((resolve, reject) => {
    const copy = bytes.slice().buffer;
    loader().parse(copy, (texture) => resolve(texture), reject);
  });
}

function sample(format: TextureFormat, width: number, height: number): DDSImage {
  let seed = 11;
  const levels = mipChainSizes(width, height).map(([w, h]) => {
    const data = new Uint8Array(levelByteLength(format, w, h));
    for (let i = 0; i < data.length; i++) data[i] = (seed = (seed * 48271) % 2147483647) & 255;
    return { width: w, height: h, data };
  });
  return { format, width, height, levels, srgb: false };
}

/** Levels as three.js keeps them: a compressed texture's mipmaps, or a data texture's own image and mipmaps. */
function threeLevels(texture: THREE.CompressedTexture | THREE.DataTexture): Array<{ width: number; height: number; data: Uint8Array }> {
  const mipmaps = (texture.mipmaps ?? []) as Array<{ width: number; height: number; data: ArrayBufferView }>;
  return mipmaps.map((m) => ({
    width: m.width,
    height: m.height,
    data: new Uint8Array(m.data.buffer, m.data.byteOffset, m.data.byteLength),
  }));
}

describe('three.js’s KTX2Loader reads the KTX2 files the lesson writes', () => {
  for (const [format, expected] of Object.entries(THREE_FORMAT) as Array<[TextureFormat, number]>) {
    it(`${format}: the same format (linear), sizes and bytes of every level`, async () => {
      const image = sample(format, 64, 32);
      const file = writeKTX2(image);
      const texture = await threeRead(file);
      expect(texture.format).toBe(expected);
      expect(texture.colorSpace).not.toBe(THREE.SRGBColorSpace);
      expect(texture.image.width).toBe(64);
      expect(texture.image.height).toBe(32);
      const levels = threeLevels(texture);
      expect(levels.length).toBe(image.levels.length);
      // Both readers hand out the file's rows as stored (KTX2 is top row first; the lab flips for GL when it uploads).
      const ours = readKTX2(file);
      levels.forEach((level, i) => {
        expect([level.width, level.height]).toEqual([ours.levels[i].width, ours.levels[i].height]);
        expect(Buffer.from(level.data).equals(Buffer.from(ours.levels[i].data)), `level ${i}`).toBe(true);
      });
    });
  }

  it('etc2-rgb: refused by r187, which maps ETC2 RGB only as sRGB (a normal map must not be sRGB-decoded)', async () => {
    const file = writeKTX2(sample('etc2', 16, 16));
    await expect(threeRead(file)).rejects.toThrow(/Unsupported vkFormat: 147/);
    // And our file says linear, as a normal map must: vkFormat 147, ETC2_R8G8B8_UNORM_BLOCK.
    expect(new DataView(file.buffer, file.byteOffset).getUint32(12, true)).toBe(147);
  });

  for (const name of ['wavy-eac-rg.ktx2', 'tiles-eac-rg.ktx2', 'rock-eac-rg.ktx2']) {
    it(`the shipped ${name} opens in three.js as RG11 EAC with its whole mip chain`, async () => {
      const bytes = new Uint8Array(readFileSync(new URL(`../../../../public/assets/${name}`, import.meta.url)));
      const texture = await threeRead(bytes);
      const ours = readKTX2(bytes);
      expect(texture.format).toBe(THREE.RG11_EAC_Format);
      expect(threeLevels(texture).map((l) => [l.width, l.height])).toEqual(ours.levels.map((l) => [l.width, l.height]));
    });
  }
});
