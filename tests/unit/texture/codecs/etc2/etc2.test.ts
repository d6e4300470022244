/**
 * The ETC2 RGB decoder matches Ericsson's reference decoder in all five modes; the encoder writes
 * only blocks the decoder reads, fits smooth normals in planar mode, and beats DXT1 on the wavy
 * map.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { testMap } from '../../../../../src/assets/test-maps';
import { wavyNormals } from '../../../../../src/assets/wavy';
import { readBlock } from '../../../../../src/texture/blocks';
import { decodeETC2, decodeETC2Block, etc2Mode } from '../../../../../src/texture/codecs/etc2/etc2';
import { ETC2BlockEncoder } from '../../../../../src/texture/codecs/etc2/etc2-encoder';
import { compareNormals } from '../../../../../src/texture/normals/normal-error';
import { decodeNormalLevel, encodeNormalLevel } from '../../../../../src/texture/normal-codec';
import { encodeNormalsRGBA8 } from '../../../../../src/texture/normals/normal-map';
import { decodeEACRG11 } from '../../../../../src/texture/codecs/eac/eac';
import { eacRG11OracleTexture, etc2OracleTexture, type OracleTexture } from '../../../fixtures/etc-gpu-oracle';

/** Blocks and their texels from an independent decoder (see the fixture's `source`). */
const oracle = JSON.parse(readFileSync(new URL('../../../fixtures/etcpack-oracle.json', import.meta.url), 'utf8')) as {
  modes: Record<string, number>;
  etc2: Array<[string, string]>;
};
const fromHex = (hex: string) => Uint8Array.from(hex.match(/../g) ?? [], (h) => parseInt(h, 16));

describe('ETC2 RGB decoder', () => {
  it("matches Ericsson's reference decoder exactly on every block of the fixture, all five modes", () => {
    const seen = new Map<string, number>();
    const out = new Uint8Array(48);
    for (const [block, expected] of oracle.etc2) {
      const bytes = fromHex(block);
      const mode = decodeETC2Block(bytes, 0, out);
      seen.set(mode, (seen.get(mode) ?? 0) + 1);
      expect([block, Array.from(out)]).toEqual([block, Array.from(fromHex(expected))]);
    }
    // The fixture must exercise every mode, or agreement means little.
    for (const mode of ['individual', 'differential', 'T', 'H', 'planar']) expect(seen.get(mode) ?? 0).toBeGreaterThanOrEqual(100);
  });

  it("decodes a hand-built differential block from the spec's rules", () => {
    // Base 555 = (16, 8, 4), delta (+1, −1, 0); table 2 (9, 29) and 5 (24, 80); no flip.
    const hi = (16 << 27) | (1 << 24) | (8 << 19) | (7 << 16) | (4 << 11) | (0 << 8) | (2 << 5) | (5 << 2) | 0b10;
    // Every texel uses index 01 (+large): lsb bits all 1, msb bits all 0.
    const block = Uint8Array.from([hi >>> 24, (hi >>> 16) & 255, (hi >>> 8) & 255, hi & 255, 0, 0, 0xff, 0xff]);
    expect(etc2Mode(hi >>> 0)).toBe('differential');
    const rgba = decodeETC2(block, 4, 4);
    const e5 = (v: number) => (v << 3) | (v >> 2);
    // Left 2×4: base (16, 8, 4) + 29; right: (17, 7, 4) + 80.
    expect(Array.from(rgba.subarray(0, 4))).toEqual([e5(16) + 29, e5(8) + 29, e5(4) + 29, 255]);
    expect(Array.from(rgba.subarray(12, 16))).toEqual([Math.min(255, e5(17) + 80), e5(7) + 80, e5(4) + 80, 255]);
  });

  it('decodes partial blocks of a 6×2 level without reading outside the texels', () => {
    const data = fromHex(oracle.etc2[10][0] + oracle.etc2[11][0]);
    const rgba = decodeETC2(data, 6, 2);
    const first = fromHex(oracle.etc2[10][1]);
    const second = fromHex(oracle.etc2[11][1]);
    // Row 1, column 5 is texel (1, 1) of the second block.
    expect(Array.from(rgba.subarray((1 * 6 + 5) * 4, (1 * 6 + 5) * 4 + 3))).toEqual(Array.from(second.subarray(3 * 5, 3 * 5 + 3)));
    expect(Array.from(rgba.subarray(0, 3))).toEqual(Array.from(first.subarray(0, 3)));
  });
});

describe('ETC2 RGB encoder', () => {
  let seed = 7;
  const random = () => (seed = (seed * 48271) % 2147483647) / 2147483647;
  const randomBlock = () => Float32Array.from({ length: 48 }, () => Math.round(random() * 255));

  it('reports the error of the block as decodeETC2Block decodes it (rgb metric), in every mode it may choose', () => {
    const seen = new Set<string>();
    const out = new Uint8Array(8);
    const decoded = new Uint8Array(48);
    for (const quality of ['fast', 'high'] as const) {
      const encoder = new ETC2BlockEncoder({ quality });
      for (let n = 0; n < 60; n++) {
        const texels = randomBlock();
        encoder.encode(texels, out, 0);
        const mode = decodeETC2Block(out, 0, decoded);
        expect(mode).toBe(encoder.lastMode);
        seen.add(mode);
        let error = 0;
        for (let i = 0; i < 48; i++) error += (decoded[i] - texels[i]) ** 2;
        expect(error).toBeCloseTo(encoder.lastError, 6);
      }
    }
    expect(seen.size).toBeGreaterThanOrEqual(3);
  });

  it.each(['individual', 'differential', 'T', 'H', 'planar'] as const)(
    'restricted to %s, writes only blocks the decoder reads in that mode',
    (mode) => {
      const encoder = new ETC2BlockEncoder({ quality: 'fast', modes: [mode] });
      const out = new Uint8Array(8);
      for (let n = 0; n < 40; n++) {
        encoder.encode(randomBlock(), out, 0);
        expect(etc2Mode(((out[0] << 24) | (out[1] << 16) | (out[2] << 8) | out[3]) >>> 0)).toBe(mode);
      }
    },
  );

  it('codes a block that is a plane in every channel (what smooth normals are) almost exactly, in planar mode', () => {
    const texels = new Float32Array(48);
    for (let y = 0; y < 4; y++)
      for (let x = 0; x < 4; x++) {
        const i = 3 * (4 * y + x);
        texels[i] = 60 + 12 * x + 4 * y;
        texels[i + 1] = 200 - 8 * y;
        texels[i + 2] = 128 + 3 * x - 5 * y;
      }
    const encoder = new ETC2BlockEncoder({ quality: 'high' });
    const out = new Uint8Array(8);
    encoder.encode(texels, out, 0);
    const decoded = new Uint8Array(48);
    expect(decodeETC2Block(out, 0, decoded)).toBe('planar');
    // 6- and 7-bit corner colours: within 2 levels of 255 per channel.
    for (let i = 0; i < 48; i++) expect(Math.abs(decoded[i] - texels[i])).toBeLessThanOrEqual(2);
  });

  it('high effort is never worse than fast in its own objective, block by block, on a hard map (both normal metrics)', () => {
    const bumps = testMap('bumps', 32);
    for (const metric of ['normal', 'normal-xy'] as const) {
      const rgba = encodeNormalsRGBA8(bumps, { zeroBlue: metric === 'normal-xy' });
      const fast = new ETC2BlockEncoder({ quality: 'fast', metric });
      const high = new ETC2BlockEncoder({ quality: 'high', metric });
      const texels = new Float32Array(48);
      const out = new Uint8Array(8);
      for (let by = 0; by < 8; by++) {
        for (let bx = 0; bx < 8; bx++) {
          readBlock(rgba, 32, 32, bx, by, texels);
          fast.encode(texels, out, 0);
          high.encode(texels, out, 0);
          expect(high.lastError).toBeLessThanOrEqual(fast.lastError + 1e-9);
        }
      }
    }
  });

  it('under the normal metric, beats DXT1 on the wavy map (planar mode fits smooth normals)', () => {
    const field = wavyNormals(64, 64);
    const mean = (format: 'bc1' | 'etc2') =>
      compareNormals(field, decodeNormalLevel(encodeNormalLevel(field, format, 'fast'), 64, 64, format)).stats.mean;
    expect(mean('etc2')).toBeLessThan(mean('bc1'));
  });
});

describe('the GPU oracle textures (for the browser tests)', () => {
  it.each([
    ['ETC2', etc2OracleTexture, (t: OracleTexture) => decodeETC2(t.data, t.width, t.height)],
    ['EAC RG11', eacRG11OracleTexture, (t: OracleTexture) => decodeEACRG11(t.data, t.width, t.height)],
  ] as const)('%s: blocks and expected texels line up (our decoder, which matches the reference, agrees)', (_, make, decode) => {
    const texture = make();
    expect(texture.width % 4).toBe(0);
    expect(texture.data.length).toBe((texture.width / 4) * (texture.height / 4) * (texture.name === 'ETC2 RGB' ? 8 : 16));
    const ours = decode(texture);
    let max = 0;
    for (let i = 0; i < ours.length; i++) max = Math.max(max, Math.abs(ours[i] - texture.expected[i]));
    expect(max).toBe(0);
  });
});
