/**
 * Proves that every format the registry lists works end to end from its descriptor alone: a
 * unique name, a label in both languages, a define that matches its layout, and a map encoded,
 * written in its container, read back bit for bit, decoded within stated bounds; and that a
 * random block turned over for GL decodes to the block decoded and then turned over.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { wavyNormals } from '../../../../src/assets/wavy';
import { TABLE } from '../../../../src/i18n/sections';
import { flipBC7Level } from '../../../../src/texture/cpu-decoders';
import { NoCPUDecoderError } from '../../../../src/texture/decode';
import { canFlipLevel, flipLevelVertically } from '../../../../src/texture/flip';
import { decodeNormalLevel, encodeNormalLevel, encodeNormalMap, NoEncoderError } from '../../../../src/texture/normal-codec';
import {
  isNormalFormat,
  NORMAL_FORMAT_NAMES,
  NORMAL_FORMATS,
  type NormalFormat,
  type NormalFormatDescriptor,
} from '../../../../src/texture/normal-formats/registry';
import type { NormalField } from '../../../../src/texture/normals/normal-map';
import { compareNormals } from '../../../../src/texture/normals/normal-error';
import { readTextureFile, writeTextureFile } from '../../../../src/texture/containers/texture-file';
import { STORAGES } from '../../../../src/texture/storage';
import { parseViewQuery } from '../../../../src/ui/url-state';

const SIZE = 128;
const field = wavyNormals(SIZE, SIZE);

/**
 * Level 0's angular error, in degrees, on the 128² wavy map at `fast` effort (mean, max): about
 * one and a half times what each format measures here (in the comments), so an encoder that
 * trades a little quality passes and a broken round trip (a wrong layout, storage or decoder:
 * tens of degrees) does not. RGBA8's bound is its 8-bit rounding: under half a step per channel.
 */
const BOUNDS: Record<Exclude<NormalFormat, 'astc'>, { mean: number; max: number }> = {
  rgba8: { mean: 0.3, max: 0.5 }, //     0.17 / 0.37
  bc1: { mean: 3.5, max: 14 }, //        2.18 / 9.28
  'bc1-xy': { mean: 3.5, max: 14 }, //   2.20 / 9.42
  bc3n: { mean: 1.5, max: 6.5 }, //      1.00 / 4.24
  bc5: { mean: 1, max: 4.5 }, //         0.64 / 3.00
  etc2: { mean: 1.5, max: 6 }, //        0.87 / 3.96
  'etc2-xy': { mean: 1.5, max: 6.5 }, // 0.93 / 4.28
  'eac-rg': { mean: 1, max: 4.5 }, //    0.62 / 3.03
  bc7: { mean: 2.5, max: 12 }, //        1.51 / 8.26
};

/** A seeded random integer in [0, n): the same block every run (LCG, Numerical Recipes' constants). */
function randomBelow(n: number, seed: number): number {
  return ((seed * 1664525 + 1013904223) >>> 0) % n;
}

/** The normals of a field with its rows in reverse order: what turning a level over must give. */
function rowsTurned(level: NormalField): Float32Array {
  const out = new Float32Array(level.normals.length);
  const stride = 3 * level.width;
  for (let y = 0; y < level.height; y++) out.set(level.normals.subarray(y * stride, (y + 1) * stride), (level.height - 1 - y) * stride);
  return out;
}

/** The bytes of the 4×4 block (bx, by) of a level, as a level of its own (for RGBA8, the 4×4 texels). */
function blockOf(format: NormalFormatDescriptor, data: Uint8Array, width: number, bx: number, by: number): Uint8Array {
  const { blockBytes } = STORAGES[format.texture];
  if (format.texture === 'rgba8') {
    const out = new Uint8Array(64);
    for (let y = 0; y < 4; y++)
      out.set(data.subarray(4 * ((4 * by + y) * width + 4 * bx), 4 * ((4 * by + y) * width + 4 * bx + 4)), 16 * y);
    return out;
  }
  const offset = (by * (width / 4) + bx) * blockBytes;
  return data.slice(offset, offset + blockBytes);
}

describe('the normal-format registry', () => {
  it('lists every format once, each under its own name, labelled in both languages', () => {
    expect(new Set(NORMAL_FORMAT_NAMES).size).toBe(NORMAL_FORMAT_NAMES.length);
    for (const name of NORMAL_FORMAT_NAMES) {
      const format = NORMAL_FORMATS[name];
      expect(format.id).toBe(name);
      expect(isNormalFormat(name)).toBe(true);
      expect(format.labelKey).toBe(`format.${name}`);
      const label = TABLE[format.labelKey];
      expect(label?.es, format.labelKey).toBeTruthy();
      expect(label?.en, format.labelKey).toBeTruthy();
      if (format.encoder === null) expect(TABLE[`format.noEncoder.${name}`]?.en, name).toBeTruthy();
    }
    expect(isNormalFormat('etc2-rgb')).toBe(false);
  });

  it('gives each layout its define: none for x y z, one per way of rebuilding z', () => {
    const expected = { xyz: null, 'xy-rg': 'Z_FROM_XY', 'xy-ag': 'NORMAL_XY_AG', 'xy-ra': 'NORMAL_XY_RA' } as const;
    for (const name of NORMAL_FORMAT_NAMES) expect(NORMAL_FORMATS[name].define, name).toBe(expected[NORMAL_FORMATS[name].layout]);
  });

  it('gives each format the bits its storage takes', () => {
    for (const name of NORMAL_FORMAT_NAMES) {
      const { texture, bitsPerTexel } = NORMAL_FORMATS[name];
      expect(bitsPerTexel, name).toBe(texture === 'rgba8' ? 32 : (STORAGES[texture].blockBytes * 8) / 16);
    }
  });

  for (const name of NORMAL_FORMAT_NAMES) {
    const format = NORMAL_FORMATS[name];
    if (format.encoder === null) {
      it(`${name}: made by other tools only; the lab refuses to encode it and leaves its decoding to the GPU`, () => {
        expect(() => encodeNormalLevel(field, name)).toThrow(NoEncoderError);
        expect(() => decodeNormalLevel(new Uint8Array(SIZE * SIZE), SIZE, SIZE, name)).toThrow(NoCPUDecoderError);
        expect(canFlipLevel(format.texture, SIZE, new Uint8Array(SIZE * SIZE))).toBe(false);
      });
      it(`${name}: a committed file reads, writes and reads back the same`, () => {
        const image = readTextureFile(
          new Uint8Array(readFileSync(new URL(`../../../../public/assets/tiles-${name}.ktx2`, import.meta.url))),
        );
        expect(image.format).toBe(format.texture);
        const again = readTextureFile(writeTextureFile(image));
        expect(again).toEqual(image);
      });
      continue;
    }
    const bounds = BOUNDS[name as keyof typeof BOUNDS];
    it(`${name}: encode → ${STORAGES[format.texture].dds ? 'DDS' : 'KTX2'} → read → decode, within ${bounds.mean}° mean and ${bounds.max}° at worst`, () => {
      const image = encodeNormalMap(field, { format: name, quality: 'fast' });
      expect(image.format).toBe(format.texture);
      const file = writeTextureFile(image);
      const read = readTextureFile(file);
      expect(read.format).toBe(format.texture);
      expect(read.levels.map((level) => [level.width, level.height])).toEqual(image.levels.map((level) => [level.width, level.height]));
      read.levels.forEach((level, i) => expect(level.data, `level ${i}`).toEqual(image.levels[i].data));
      const { stats } = compareNormals(field, decodeNormalLevel(read.levels[0].data, SIZE, SIZE, name));
      expect(stats.mean).toBeLessThan(bounds.mean);
      expect(stats.max).toBeLessThan(bounds.max);
    });

    it(`${name}: a random block turned over (${STORAGES[format.texture].flip.kind}) is the block decoded, then turned over`, () => {
      const data = encodeNormalLevel(field, name, 'fast');
      const blocks = SIZE / 4;
      // From a seeded random block on, the first whose decoded rows differ: a block of equal rows would pass whatever the flip did.
      const start = randomBelow(blocks * blocks, 7 + name.length);
      const canDecode = STORAGES[format.texture].cpuDecoder !== 'none';
      let block = blockOf(format, data, SIZE, start % blocks, Math.floor(start / blocks));
      for (let k = 0; canDecode && k < blocks * blocks; k++) {
        const index = (start + k) % (blocks * blocks);
        block = blockOf(format, data, SIZE, index % blocks, Math.floor(index / blocks));
        const decoded = decodeNormalLevel(block, 4, 4, name);
        if (!rowsTurned(decoded).every((value, i) => value === decoded.normals[i])) break;
      }
      const flip = STORAGES[format.texture].flip;
      if (flip.kind === 'none') {
        expect(canFlipLevel(format.texture, 4, block)).toBe(false);
        expect(() => flipLevelVertically(format.texture, 4, 4, block)).toThrow(/cannot be turned over/);
        return;
      }
      expect(canFlipLevel(format.texture, 4, block)).toBe(true);
      const turned = flip.kind === 'bc7-mode6' ? flipBC7Level(4, 4, block) : flipLevelVertically(format.texture, 4, 4, block);
      const decoded = decodeNormalLevel(block, 4, 4, name);
      // The same decoder on both sides: only where the rows went may differ, so exactly equal.
      expect(decodeNormalLevel(turned, 4, 4, name).normals).toEqual(rowsTurned(decoded));
      expect(rowsTurned(decoded)).not.toEqual(decoded.normals);
    });
  }
});

describe('the names links have carried', () => {
  // Every value a link's left= and right= could name before the formats became descriptors.
  const OLD_LINK_VALUES = ['rgba8', 'bc1', 'bc1-xy', 'bc3n', 'bc5', 'etc2', 'etc2-xy', 'eac-rg', 'astc', 'bc7'] as const;

  it.each(OLD_LINK_VALUES)('left=%s and right=%s still open that format on both sides, with nothing to say', (value) => {
    const parsed = parseViewQuery(`?step=free&left=${value}&right=${value}`);
    expect(parsed.problems).toEqual([]);
    expect(parsed.maps).toMatchObject({ left: value, right: value });
  });

  it('a storage that is no normal-map format of its own (bc3, bc4, eac-r) is no link value', () => {
    for (const value of ['bc3', 'bc4', 'eac-r'])
      expect(parseViewQuery(`?left=${value}`).problems).toEqual([{ key: 'link.notFormat', vars: { param: 'left' } }]);
  });
});
