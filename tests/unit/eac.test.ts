import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { decodeEAC11, decodeEACBlock, decodeEACRG11, eacValue } from '../../src/texture/eac';

const oracle = JSON.parse(readFileSync(new URL('./fixtures/etcpack-oracle.json', import.meta.url), 'utf8')) as { eac: Array<[string, string]> };
const fromHex = (hex: string) => Uint8Array.from(hex.match(/../g) ?? [], (h) => parseInt(h, 16));

describe('EAC R11 / RG11 decoder', () => {
  it('matches Ericsson\'s reference decoder on every R11 block of the fixture (multiplier 0 included)', () => {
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

  it('follows the spec\'s formula: base·8 + 4 + modifier·multiplier·8, clamped to 0..2047', () => {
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
