/**
 * The EAC R11/RG11 decoder matches Ericsson's reference decoder and the specification's example;
 * the encoder codes solid blocks exactly and reports the error the decoder will see.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { decodeEAC11, decodeEACBlock, decodeEACRG11, eacValue } from '../../../../../src/texture/codecs/eac/eac';
import { EACBlockEncoder, encodeEACChannel } from '../../../../../src/texture/codecs/eac/eac-encoder';

const oracle = JSON.parse(readFileSync(new URL('../../../fixtures/etcpack-oracle.json', import.meta.url), 'utf8')) as {
  eac: Array<[string, string]>;
};
const fromHex = (hex: string) => Uint8Array.from(hex.match(/../g) ?? [], (h) => parseInt(h, 16));

describe('EAC R11 / RG11 decoder', () => {
  it("matches Ericsson's reference decoder on every R11 block of the fixture (multiplier 0 included)", () => {
    const out = new Uint16Array(16);
    let zeroMultiplier = 0;
    for (const [block, expected] of oracle.eac) {
      const bytes = fromHex(block);
      if (bytes[1] >> 4 === 0) zeroMultiplier++;
      decodeEACBlock(bytes, 0, out);
      const want = Array.from({ length: 16 }, (_, i) => parseInt(expected.slice(3 * i, 3 * i + 3), 16));
      expect([block, Array.from(out)]).toEqual([block, want]);
    }
    expect(zeroMultiplier).toBeGreaterThan(20);
  });

  it("follows the spec's formula: base·8 + 4 + modifier·multiplier·8, clamped to 0..2047", () => {
    expect(eacValue(128, 1, 0, 3)).toBe(128 * 8 + 4 - 15 * 8);
    expect(eacValue(255, 15, 0, 7)).toBe(2047);
    expect(eacValue(0, 15, 0, 3)).toBe(0);
    expect(eacValue(100, 0, 13, 4)).toBe(804); // multiplier 0: modifier unscaled (0 here)
  });

  it('RG11 keeps red and green apart and column-major index order', () => {
    // Red: base 10, multiplier 1, table 0, every index 0 except texel (1, 0), the 5th index (k = 4).
    const red = Uint8Array.from([10, 0x10, 0, 0, 0, 0, 0, 0]);
    red[2 + Math.floor((3 * 4) / 8)] |= 0b111 << (8 - 3 - ((3 * 4) % 8)); // index 7 at bits 47 − 12 .. 45 − 12
    const green = Uint8Array.from([200, 0x20, 0, 0, 0, 0, 0, 0]);
    const values = decodeEAC11(Uint8Array.from([...red, ...green]), 4, 4, 2);
    expect(values[2 * 1]).toBe(10 * 8 + 4 + 14 * 8); // texel (x 1, y 0)
    expect(values[0]).toBe(10 * 8 + 4 - 3 * 8);
    expect(values[2 * 4]).toBe(10 * 8 + 4 - 3 * 8); // texel (0, 1) is index k = 1, still 0
    expect(values[1]).toBe(200 * 8 + 4 - 3 * 16);
    const rgba = decodeEACRG11(Uint8Array.from([...red, ...green]), 4, 4);
    expect(Array.from(rgba.subarray(0, 4))).toEqual([Math.round((60 * 255) / 2047), Math.round((1556 * 255) / 2047), 0, 255]);
  });
});

describe('EAC R11 encoder', () => {
  let seed = 3;
  const random = () => (seed = (seed * 48271) % 2147483647) / 2147483647;

  it('codes a solid block exactly (high) or within 1 of 2047 (fast)', () => {
    const out = new Uint8Array(8);
    const values = new Uint16Array(16);
    for (const v of [0, 1, 4, 7, 1000, 1023, 2040, 2047]) {
      for (const quality of ['fast', 'high'] as const) {
        new EACBlockEncoder(quality).encode(new Float32Array(16).fill(v), out, 0);
        decodeEACBlock(out, 0, values);
        for (const d of values) expect(Math.abs(d - v)).toBeLessThanOrEqual(quality === 'high' ? 0 : 1);
      }
    }
  });

  it('reports the squared error of the block as decodeEACBlock decodes it, and high ≤ fast block by block', () => {
    const out = new Uint8Array(8);
    const decoded = new Uint16Array(16);
    const fast = new EACBlockEncoder('fast');
    const high = new EACBlockEncoder('high');
    for (let n = 0; n < 200; n++) {
      // Mixed blocks: narrow ramps, wide spreads, and values at the ends of the range.
      const centre = random() * 2047,
        spread = [4, 60, 600, 2047][n % 4];
      const values = Float32Array.from({ length: 16 }, () => Math.min(2047, Math.max(0, centre + (random() - 0.5) * spread)));
      for (const encoder of [fast, high]) {
        encoder.encode(values, out, 0);
        decodeEACBlock(out, 0, decoded);
        let error = 0;
        for (let i = 0; i < 16; i++) error += (decoded[i] - values[i]) ** 2;
        expect(error).toBeCloseTo(encoder.lastError, 3);
      }
      expect(high.lastError).toBeLessThanOrEqual(fast.lastError + 1e-9);
    }
  });

  it('encodeEACChannel reads the right channel of interleaved values and pads partial blocks', () => {
    // A 5×3 image, two channels: red = 100·x, green = 2000 − 300·y.
    const width = 5,
      height = 3;
    const values = new Float32Array(width * height * 2);
    for (let y = 0; y < height; y++)
      for (let x = 0; x < width; x++) {
        values[2 * (y * width + x)] = 100 * x;
        values[2 * (y * width + x) + 1] = 2000 - 300 * y;
      }
    const green = encodeEACChannel(values, width, height, { channel: 1, channels: 2, quality: 'high' });
    expect(green.length).toBe(2 * 8);
    const decoded = decodeEAC11(green, width, height, 1);
    for (let y = 0; y < height; y++)
      for (let x = 0; x < width; x++) expect(Math.abs(decoded[y * width + x] - (2000 - 300 * y))).toBeLessThan(40);
  });
});
