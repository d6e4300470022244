/**
 * Flipping block-compressed levels without decoding equals decoding and then flipping, twice gives
 * the original, and blocks that cannot be turned over exactly (ETC2 RGB, BC7, ASTC) are refused.
 */
import { describe, expect, it } from 'vitest';
import { decodeToRGBA8 } from '../../../src/texture/decode';
import { canFlipBlocks, flipLevelVertically } from '../../../src/texture/flip';
import { levelByteLength, type TextureFormat } from '../../../src/texture/storage';

function randomBytes(length: number, seed: number): Uint8Array {
  const bytes = new Uint8Array(length);
  for (let i = 0; i < length; i++) bytes[i] = (seed = (seed * 1664525 + 1013904223) >>> 0) >>> 24;
  return bytes;
}

describe('flipping block-compressed levels without decoding', () => {
  // Any 8 or 16 bytes are a valid block, so random data exercises every mode and index.
  const sizes: Array<[number, number]> = [
    [8, 8],
    [16, 4],
    [4, 2],
    [2, 1],
    [12, 8],
    [1, 1],
  ];
  for (const format of ['bc1', 'bc3', 'bc4', 'bc5', 'eac-r', 'eac-rg'] as const satisfies readonly TextureFormat[]) {
    it.each(sizes)(`${format} %i×%i: decode(flip(x)) = flip(decode(x))`, (width, height) => {
      const data = randomBytes(levelByteLength(format, width, height), width * 31 + height);
      const flippedThenDecoded = decodeToRGBA8(format, width, height, flipLevelVertically(format, width, height, data));
      const decodedThenFlipped = flipLevelVertically('rgba8', width, height, decodeToRGBA8(format, width, height, data));
      expect(flippedThenDecoded).toEqual(decodedThenFlipped);
    });
  }

  it('flipping twice gives the original bytes', () => {
    const data = randomBytes(levelByteLength('bc5', 16, 16), 9);
    expect(flipLevelVertically('bc5', 16, 16, flipLevelVertically('bc5', 16, 16, data))).toEqual(data);
  });

  it('refuses the blocks it cannot turn over exactly (ETC2 RGB, BC7, ASTC)', () => {
    for (const format of ['etc2', 'bc7', 'astc'] as const) {
      expect(() => flipLevelVertically(format, 4, 4, new Uint8Array(levelByteLength(format, 4, 4)))).toThrow(/cannot be turned over/);
    }
  });

  it('refuses heights that do not split into whole block rows', () => {
    expect(canFlipBlocks(6)).toBe(false);
    expect(canFlipBlocks(2)).toBe(true);
    expect(() => flipLevelVertically('bc1', 8, 6, new Uint8Array(levelByteLength('bc1', 8, 6)))).toThrow(RangeError);
  });
});
