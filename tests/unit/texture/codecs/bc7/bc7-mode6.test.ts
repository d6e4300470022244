/**
 * Our BC7 mode-6 codec decodes a hand-built block by the format reference, reports the error of
 * what it writes, beats DXT1 on the wavy map, and turns its blocks upside down exactly.
 */
import { describe, expect, it } from 'vitest';
import { wavyNormals } from '../../../../../src/assets/wavy';
import {
  BC7_WEIGHTS4,
  decodeBC7Mode6,
  decodeBC7Mode6Block,
  encodeBC7Mode6,
  encodeBC7Mode6Block,
  isBC7Mode6Only,
} from '../../../../../src/texture/codecs/bc7/bc7-mode6';
import { flipBC7Level } from '../../../../../src/texture/cpu-decoders';
import { flipLevelVertically } from '../../../../../src/texture/flip';
import { forEachTexelInBlock } from '../../../../../src/texture/blocks';
import { readKTX2, writeKTX2 } from '../../../../../src/texture/containers/ktx2';
import { compareNormals } from '../../../../../src/texture/normals/normal-error';
import { decodeNormalLevel, encodeNormalLevel, unpackNormals } from '../../../../../src/texture/normal-codec';
import { encodeNormalsRGBA8 } from '../../../../../src/texture/normals/normal-map';

describe('BC7 mode 6 (our own encoder, for BC7 test files)', () => {
  it('decodes a hand-built block by the format reference: mode bits, 7-bit ends with p-bits, 3-bit anchor', () => {
    // R0 = 10, R1 = 100 (7-bit), all other ends 0; p0 = 1, p1 = 0; texel 0 index 0, texel 1 index 15.
    const block = new Uint8Array(16);
    const put = (bit: number, count: number, value: number) => {
      for (let i = 0; i < count; i++) if ((value >> i) & 1) block[(bit + i) >> 3] |= 1 << ((bit + i) & 7);
    };
    put(0, 7, 0x40);
    put(7, 7, 10);
    put(14, 7, 100);
    put(63, 1, 1);
    put(64, 1, 0);
    put(65 + 3, 4, 15);
    const out = new Uint8Array(64);
    decodeBC7Mode6Block(block, 0, out);
    expect(Array.from(out.subarray(0, 4))).toEqual([21, 1, 1, 1]); // (10 << 1) | 1 = 21; p0 = 1 on every channel
    expect(Array.from(out.subarray(4, 8))).toEqual([200, 0, 0, 0]); // w = 64: the second end, 100 << 1
    expect(BC7_WEIGHTS4[15]).toBe(64);
  });

  it('reports the squared error of the block it writes (the anchor rule kept), and is near-exact on a ramp', () => {
    let seed = 11;
    const random = () => (seed = (seed * 48271) % 2147483647) / 2147483647;
    const out = new Uint8Array(16),
      decoded = new Uint8Array(64);
    for (let n = 0; n < 100; n++) {
      const texels = Float32Array.from({ length: 64 }, (_, i) => (i % 4 === 3 ? 255 : Math.round(random() * 255)));
      const error = encodeBC7Mode6Block(texels, out, 0);
      decodeBC7Mode6Block(out, 0, decoded);
      let actual = 0;
      for (let i = 0; i < 64; i++) actual += (decoded[i] - texels[i]) ** 2;
      expect(actual).toBeCloseTo(error, 6);
    }
    const ramp = Float32Array.from({ length: 64 }, (_, i) => (i % 4 === 3 ? 255 : 40 + 10 * (i >> 2) + 3 * (i % 4)));
    encodeBC7Mode6Block(ramp, out, 0);
    decodeBC7Mode6Block(out, 0, decoded);
    for (let i = 0; i < 64; i++) expect(Math.abs(decoded[i] - ramp[i])).toBeLessThanOrEqual(2);
  });

  it('beats DXT1 on the wavy map (one line, but 16 steps and 8-bit ends), and travels through KTX2 as bc7', () => {
    const field = wavyNormals(64, 64);
    const blocks = encodeBC7Mode6(encodeNormalsRGBA8(field), 64, 64);
    const back = readKTX2(
      writeKTX2({ format: 'bc7', width: 64, height: 64, srgb: false, levels: [{ width: 64, height: 64, data: blocks }] }),
    );
    const rgba = new Uint8Array(64 * 64 * 4),
      texels = new Uint8Array(64);
    for (let b = 0; b < 256; b++) {
      decodeBC7Mode6Block(back.levels[0].data, 16 * b, texels);
      forEachTexelInBlock(64, 64, b % 16, b >> 4, (texel, pixel) => rgba.set(texels.subarray(4 * texel, 4 * texel + 4), 4 * pixel));
    }
    const bc1 = compareNormals(field, decodeNormalLevel(encodeNormalLevel(field, 'bc1', 'fast'), 64, 64, 'bc1')).stats.mean;
    expect(compareNormals(field, unpackNormals(rgba, 64, 64, 'xyz')).stats.mean).toBeLessThan(bc1);
  });

  it('turns mode-6 blocks upside down exactly: the decode of the flipped blocks is the decode flipped, anchors swapped where needed', () => {
    // Seeded noise in every channel: indices of all values, so texel 12 (the new anchor) often needs ≥ 8.
    let seed = 7;
    const random = () => ((seed = (seed * 1103515245 + 12345) >>> 0) >>> 8) & 255;
    const rgba = Uint8Array.from({ length: 16 * 16 * 4 }, random);
    const blocks = encodeBC7Mode6(rgba, 16, 16);
    // Texel 12 (bottom-left) becomes the anchor: where its index is 8 or more, the ends must swap.
    const bits = (data: Uint8Array, o: number, bit: number, count: number) => {
      let v = 0;
      for (let i = 0; i < count; i++) v |= ((data[o + ((bit + i) >> 3)] >> ((bit + i) & 7)) & 1) << i;
      return v;
    };
    let swapped = 0;
    for (let b = 0; b < 16; b++) if (bits(blocks, 16 * b, 65 + 3 + 4 * 11, 4) >= 8) swapped++;
    expect(swapped).toBeGreaterThan(0); // the test reaches the swap
    const flipped = flipBC7Level(16, 16, blocks);
    expect(isBC7Mode6Only(flipped)).toBe(true);
    expect(Array.from(decodeBC7Mode6(flipped, 16, 16))).toEqual(
      Array.from(flipLevelVertically('rgba8', 16, 16, decodeBC7Mode6(blocks, 16, 16))),
    );
  });

  it('turns over levels of 2 and 1 rows (one partial block row) as the other formats do', () => {
    for (const height of [1, 2]) {
      const rgba = Uint8Array.from({ length: 8 * height * 4 }, (_, i) => (i * 37) & 255);
      const blocks = encodeBC7Mode6(rgba, 8, height);
      expect(Array.from(decodeBC7Mode6(flipBC7Level(8, height, blocks), 8, height))).toEqual(
        Array.from(flipLevelVertically('rgba8', 8, height, decodeBC7Mode6(blocks, 8, height))),
      );
    }
    expect(() => flipBC7Level(8, 6, new Uint8Array(2 * 2 * 16).fill(0x40))).toThrow(/cannot be flipped/);
  });
});
