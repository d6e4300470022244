import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { decodeETC2, decodeETC2Block, etc2Mode } from '../../src/texture/etc2';

/** Blocks and their texels from an independent decoder (see the fixture's `source`). */
const oracle = JSON.parse(readFileSync(new URL('./fixtures/etcpack-oracle.json', import.meta.url), 'utf8')) as {
  modes: Record<string, number>;
  etc2: Array<[string, string]>;
};
const fromHex = (hex: string) => Uint8Array.from(hex.match(/../g) ?? [], (h) => parseInt(h, 16));

describe('ETC2 RGB decoder', () => {
  it('matches Ericsson\'s reference decoder exactly on every block of the fixture, all five modes', () => {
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

  it('decodes a hand-built differential block from the spec\'s rules', () => {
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
