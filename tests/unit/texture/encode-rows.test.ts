/**
 * An encode in bands of rows, finished in any order, gives encodeNormalMap's bytes at every level
 * and size, and refuses a wrong-sized row or a missing band with typed errors.
 */
import { describe, expect, it } from 'vitest';
import { testMap } from '../../../src/assets/test-maps';
import { wavyNormals } from '../../../src/assets/wavy';
import { encodeBand, encodeBands, finishBands, planBands, rowsOfField, type BandResult } from '../../../src/texture/encode-rows';
import { encodeNormalMap, type NormalFormat } from '../../../src/texture/normal-codec';
import type { NormalField } from '../../../src/texture/normals/normal-map';

/** A crop of a test map: odd sizes make the clamped edges and short last bands. */
function crop(field: NormalField, width: number, height: number): NormalField {
  const normals = new Float32Array(width * height * 3);
  for (let y = 0; y < height; y++) normals.set(field.normals.subarray(3 * y * field.width, 3 * (y * field.width + width)), 3 * y * width);
  return { width, height, normals };
}

const sizes: Array<[number, number]> = [
  [1, 1],
  [5, 3],
  [64, 64],
  [130, 67],
  [37, 129],
  [96, 200],
];
const formats: NormalFormat[] = ['bc1', 'bc1-xy', 'bc3n', 'bc5', 'rgba8'];

describe('an encode in bands', () => {
  it.each(sizes)('%i×%i: bands of 8, 16 and 64 rows give encodeNormalMap’s bytes, every level', (width, height) => {
    const source = crop(testMap('bumps', 256), width, height);
    for (const format of formats) {
      const whole = encodeNormalMap(source, { format, quality: 'fast' });
      for (const bandRows of [8, 16, 64]) {
        const banded = encodeBands(rowsOfField(source), { format, quality: 'fast', bandRows });
        expect(banded.levels.map((l) => [l.width, l.height])).toEqual(whole.levels.map((l) => [l.width, l.height]));
        banded.levels.forEach((level, k) =>
          expect(Buffer.from(level.data).equals(Buffer.from(whole.levels[k].data)), `${format} level ${k}, bands of ${bandRows}`).toBe(
            true,
          ),
        );
      }
    }
  });

  it('gives the same bytes at high effort, bands finished in any order, and without mips', () => {
    const source = crop(wavyNormals(160, 160), 150, 140);
    const whole = encodeNormalMap(source, { format: 'bc1', quality: 'high' });
    const plan = planBands(150, 140, { bandRows: 16 });
    expect(plan.bands.length).toBe(9);
    const results: BandResult[] = plan.bands.map(([y0, y1], b) =>
      encodeBand(plan, b, source.normals.subarray(3 * 150 * y0, 3 * 150 * y1), { format: 'bc1', quality: 'high' }),
    );
    const image = finishBands(plan, results.reverse(), { format: 'bc1', quality: 'high' });
    image.levels.forEach((level, k) => expect(Buffer.from(level.data).equals(Buffer.from(whole.levels[k].data))).toBe(true));
    const single = encodeBands(rowsOfField(source), { format: 'bc1-xy', quality: 'fast', mips: false, bandRows: 8 });
    expect(single.levels).toHaveLength(1);
    expect(
      Buffer.from(single.levels[0].data).equals(
        Buffer.from(encodeNormalMap(source, { format: 'bc1-xy', quality: 'fast', mips: false }).levels[0].data),
      ),
    ).toBe(true);
  });

  it('rejects rows of the wrong size and a missing band with typed errors', () => {
    const plan = planBands(16, 32, { bandRows: 8 });
    expect(() => encodeBand(plan, 0, new Float32Array(3), { format: 'bc1' })).toThrow(RangeError);
    const one = encodeBand(plan, 0, new Float32Array(16 * 8 * 3).fill(0.5), { format: 'bc1', quality: 'fast' });
    expect(() => finishBands(plan, [one], { format: 'bc1' })).toThrow(/4 bands planned, 1 given/);
    expect(() => planBands(0, 4)).toThrow(RangeError);
  });
});
