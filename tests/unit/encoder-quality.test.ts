import { describe, expect, it } from 'vitest';
import { testMap, type TestMapName } from '../../src/assets/test-maps';
import { BC1BlockEncoder } from '../../src/texture/bc1-encoder';
import { compareNormals } from '../../src/texture/normal-error';
import { decodeNormalLevel, encodeNormalLevel } from '../../src/texture/normal-formats';
import type { NormalField } from '../../src/texture/normal-map';

/**
 * The fixed set: the four synthetic maps of bench:encode at 128², and a seeded "real-like" map
 * of steep, unrelated normals (every block holds many directions, as on the stone and rock
 * maps from Debian's cube2-data that the benchmark measures).
 */
function roughMap(size: number, seed: number): NormalField {
  let s = seed;
  const random = () => ((s = (s * 1103515245 + 12345) >>> 0) / 2 ** 32);
  const normals = new Float32Array(size * size * 3);
  for (let i = 0; i < size * size; i++) {
    const tilt = Math.acos(1 - random() * 0.6), turn = random() * 2 * Math.PI;
    normals[3 * i] = Math.sin(tilt) * Math.cos(turn);
    normals[3 * i + 1] = Math.sin(tilt) * Math.sin(turn);
    normals[3 * i + 2] = Math.cos(tilt);
  }
  return { width: size, height: size, normals };
}

const maps: Array<[string, NormalField]> = [
  ...(['wavy', 'bumps', 'noise', 'grazing'] as TestMapName[]).map((name): [string, NormalField] => [name, testMap(name, 128)]),
  ['rough', roughMap(64, 7)],
];

const meanError = (field: NormalField, format: 'bc1' | 'bc1-xy', quality: 'fast' | 'high', objective: 'mean' | 'worst' = 'mean') =>
  compareNormals(field, decodeNormalLevel(encodeNormalLevel(field, format, quality, undefined, objective), field.width, field.height, format)).stats;

describe('BC1 high against fast, in the mean angular error the benchmark measures', () => {
  it.each(maps)('%s: high ≤ fast, plain and Z-stripped', (_, field) => {
    for (const format of ['bc1', 'bc1-xy'] as const) {
      const fast = meanError(field, format, 'fast');
      const high = meanError(field, format, 'high');
      expect(high.mean, format).toBeLessThanOrEqual(fast.mean);
    }
  }, 60_000);

  it('high is at least 2 % better than fast on the wavy and noise maps (it searches, not just keeps fast’s block)', () => {
    for (const field of [testMap('wavy', 128), testMap('noise', 128)]) {
      expect(meanError(field, 'bc1', 'high').mean).toBeLessThan(0.98 * meanError(field, 'bc1', 'fast').mean);
    }
  }, 60_000);

  it('--metric worst trades mean for the worst texel on the sharp-rimmed bumps', () => {
    const field = testMap('bumps', 128);
    const mean = meanError(field, 'bc1', 'high', 'mean');
    const worst = meanError(field, 'bc1', 'high', 'worst');
    expect(worst.max).toBeLessThan(mean.max);
    expect(worst.mean).toBeGreaterThan(mean.mean);
  }, 60_000);

  it('block by block, high’s objective never exceeds fast’s, with or without float targets', () => {
    const field = roughMap(16, 3);
    const texels = new Float32Array(48), normals = new Float32Array(48), out = new Uint8Array(8);
    for (const metric of ['normal', 'normal-xy'] as const) {
      const options = { metric, weights: metric === 'normal' ? [1, 1, 1] as const : [1, 1, 0] as const };
      const fast = new BC1BlockEncoder({ ...options, quality: 'fast' }), high = new BC1BlockEncoder({ ...options, quality: 'high' });
      for (let b = 0; b < 16; b++) {
        for (let i = 0; i < 16; i++) {
          const p = 3 * (b * 16 + i);
          for (let c = 0; c < 3; c++) {
            normals[3 * i + c] = field.normals[p + c];
            texels[3 * i + c] = metric === 'normal-xy' && c === 2 ? 0 : Math.round((field.normals[p + c] * 0.5 + 0.5) * 255);
          }
        }
        for (const targets of [normals, undefined]) {
          fast.encode(texels, out, 0, targets);
          high.encode(texels, out, 0, targets);
          expect(high.lastError).toBeLessThanOrEqual(fast.lastError);
        }
      }
    }
  });
});
