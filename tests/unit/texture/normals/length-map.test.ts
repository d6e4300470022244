/**
 * Toksvig's kept-length texture: one level per level of the map, |n̄| of the footprint's unit
 * normals stored as √(1 − |n̄|) in 8 bits, decoded back within the step that encoding allows.
 */
import { describe, expect, it } from 'vitest';
import type { DDSImage } from '../../../../src/texture/containers/dds';
import { lengthOfStored, normalLengthMap, storedLength } from '../../../../src/texture/normals/length-map';
import { encodeNormalsRGBA8 } from '../../../../src/texture/normals/normal-map';
import { fieldOf, randomField, tilted, type Vector } from './fields';

function rgba8Map(width: number, height: number, vectors: readonly Vector[] | null, seed = 7): DDSImage {
  const field = vectors ? fieldOf(width, height, vectors) : randomField(width, height, seed);
  const levels: DDSImage['levels'] = [];
  for (let w = width, h = height; ; w = Math.max(1, w >> 1), h = Math.max(1, h >> 1)) {
    levels.push({ width: w, height: h, data: new Uint8Array(w * h * 4) });
    if (w === 1 && h === 1) break;
  }
  levels[0] = { ...levels[0], data: new Uint8Array(encodeNormalsRGBA8(field)) };
  return { format: 'rgba8', width, height, levels, srgb: false };
}

describe('the kept length, stored and read back', () => {
  it('1 stores as 0 and reads back as exactly 1; 0 stores as 255 and reads back as 0', () => {
    expect(storedLength(1)).toBe(0);
    expect(lengthOfStored(0)).toBe(1);
    expect(storedLength(0)).toBe(255);
    expect(lengthOfStored(255)).toBe(0);
  });

  it('near 1, where the exponent is most sensitive, the round trip is within 2 × 10⁻⁵; anywhere, within half a step of √(1 − |n̄|)', () => {
    expect(Math.abs(lengthOfStored(storedLength(1 - 1e-5)) - (1 - 1e-5))).toBeLessThan(2e-5);
    for (let length = 0; length <= 1; length += 0.01) {
      const back = Math.sqrt(1 - lengthOfStored(storedLength(length)));
      expect(Math.abs(back - Math.sqrt(1 - length))).toBeLessThanOrEqual(0.5 / 255 + 1e-12);
    }
  });
});

describe('normalLengthMap', () => {
  it("has the map's size and levels; level 0 of unit normals keeps its whole length", () => {
    const map = rgba8Map(8, 4, null);
    const lengths = normalLengthMap(map);
    expect(lengths.levels.map((l) => [l.width, l.height])).toEqual(map.levels.map((l) => [l.width, l.height]));
    // One byte per texel, every level.
    expect(lengths.levels.map((l) => l.data.length)).toEqual(map.levels.map((l) => l.width * l.height));
    // 8-bit normals renormalised are unit to Float32 rounding: stored 0 everywhere.
    expect(Math.max(...lengths.levels[0].data)).toBe(0);
  });

  it('two normals tilted ±30° average to cos 30°: the level above says so', () => {
    const map = rgba8Map(2, 1, [tilted(30), tilted(-30)]);
    const [, top] = normalLengthMap(map).levels;
    expect(top.width).toBe(1);
    expect(top.data).toHaveLength(1);
    const [r] = top.data;
    // The 8-bit source turns each normal by up to ~0.3°: cos 30° to within 0.005.
    expect(Math.abs(lengthOfStored(r) - Math.cos(Math.PI / 6))).toBeLessThan(5e-3);
  });

  it('normals that cancel keep no length; the same normal everywhere keeps all of it', () => {
    const cancel = normalLengthMap(rgba8Map(2, 1, [tilted(80), tilted(-80)])).levels[1].data[0];
    expect(lengthOfStored(cancel)).toBeLessThan(0.2);
    const same = normalLengthMap(rgba8Map(4, 4, Array(16).fill(tilted(20)))).levels;
    for (const level of same) expect(level.data[0]).toBe(0);
  });

  it('refuses a map that is not RGBA8 (compressed blocks are not normals)', () => {
    expect(() => normalLengthMap({ ...rgba8Map(4, 4, null), format: 'bc1' })).toThrow(/RGBA8/);
  });
});
