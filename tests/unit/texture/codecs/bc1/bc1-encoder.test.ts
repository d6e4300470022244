/**
 * BC1 at high effort is never worse than fast in the mean angular error the benchmark measures, and
 * its worst texel is no worse than libsquish's cluster fit (dxt-js).
 */
import { createRequire } from 'node:module';
import { describe, expect, it } from 'vitest';
import { testMap, type TestMapName } from '../../../../../src/assets/test-maps';
import { BC1BlockEncoder } from '../../../../../src/texture/codecs/bc1/bc1-encoder';
import { decodeBC1 } from '../../../../../src/texture/codecs/bc1/bc1';
import { unpackNormal } from '../../../../../src/texture/blocks';
import { angleBetween, compareNormals } from '../../../../../src/texture/normals/normal-error';
import { decodeNormalLevel, encodeNormalLevel } from '../../../../../src/texture/normal-codec';
import { encodeNormalsRGBA8, type NormalField } from '../../../../../src/texture/normals/normal-map';

const dxt = createRequire(import.meta.url)('dxt-js') as {
  compress(data: Uint8Array, w: number, h: number, flags: number): Uint8Array;
  flags: Record<string, number>;
};

/**
 * The fixed set: the four synthetic maps of bench:encode at 128², and a seeded "real-like" map
 * of steep, unrelated normals (every block holds many directions, as on the stone and rock
 * maps from Debian's cube2-data that the benchmark measures).
 */
function roughMap(size: number, seed: number): NormalField {
  let s = seed;
  const random = () => (s = (s * 1103515245 + 12345) >>> 0) / 2 ** 32;
  const normals = new Float32Array(size * size * 3);
  for (let i = 0; i < size * size; i++) {
    const tilt = Math.acos(1 - random() * 0.6),
      turn = random() * 2 * Math.PI;
    normals[3 * i] = Math.sin(tilt) * Math.cos(turn);
    normals[3 * i + 1] = Math.sin(tilt) * Math.sin(turn);
    normals[3 * i + 2] = Math.cos(tilt);
  }
  return { width: size, height: size, normals };
}

/** The 16 texels as the shader unpacks them. */
function unpacked(texels: Float32Array, metric: 'normal' | 'normal-xy'): Float64Array {
  const out = new Float64Array(48);
  for (let i = 0; i < 16; i++) unpackNormal(texels[3 * i], texels[3 * i + 1], texels[3 * i + 2], metric === 'normal-xy', out, 3 * i);
  return out;
}

/** The largest angle (degrees) between a decoded BC1 block and the normals it aims at. */
function worstAngle(block: Uint8Array, aim: ArrayLike<number>, metric: 'normal' | 'normal-xy'): number {
  const rgba = decodeBC1(block, 4, 4);
  const n = new Float64Array(3);
  let worst = 0;
  for (let i = 0; i < 16; i++) {
    unpackNormal(rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2], metric === 'normal-xy', n, 0);
    worst = Math.max(worst, angleBetween(aim[3 * i], aim[3 * i + 1], aim[3 * i + 2], n[0], n[1], n[2]));
  }
  return worst;
}

const maps: Array<[string, NormalField]> = [
  ...(['wavy', 'bumps', 'noise', 'grazing'] as TestMapName[]).map((name): [string, NormalField] => [name, testMap(name, 128)]),
  ['rough', roughMap(64, 7)],
];

const meanError = (field: NormalField, format: 'bc1' | 'bc1-xy', quality: 'fast' | 'high', objective: 'mean' | 'worst' = 'mean') =>
  compareNormals(
    field,
    decodeNormalLevel(encodeNormalLevel(field, format, quality, undefined, objective), field.width, field.height, format),
  ).stats;

describe('BC1 high against fast, in the mean angular error the benchmark measures', () => {
  it.each(maps)(
    '%s: high ≤ fast, plain and Z-stripped',
    (_, field) => {
      for (const format of ['bc1', 'bc1-xy'] as const) {
        const fast = meanError(field, format, 'fast');
        const high = meanError(field, format, 'high');
        expect(high.mean, format).toBeLessThanOrEqual(fast.mean);
      }
    },
    60_000,
  );

  it('high is at least 2 % better than fast on the wavy and noise maps (it searches, not just keeps fast’s block)', () => {
    for (const field of [testMap('wavy', 128), testMap('noise', 128)]) {
      expect(meanError(field, 'bc1', 'high').mean).toBeLessThan(0.98 * meanError(field, 'bc1', 'fast').mean);
    }
  }, 60_000);

  it('on the bumps map of bench:encode (256²), high’s worst texel is no worse than libsquish cluster fit’s (dxt-js), for a mean still ≤ fast’s', () => {
    const field = testMap('bumps', 256);
    for (const format of ['bc1', 'bc1-xy'] as const) {
      const rgba = encodeNormalsRGBA8(field, { zeroBlue: format === 'bc1-xy' });
      const flags = dxt.flags.DXT1 | dxt.flags.ColourMetricUniform | dxt.flags.ColourClusterFit;
      // dxt-js hands back a view into memory it has freed: copy at once.
      const squish = compareNormals(field, decodeNormalLevel(new Uint8Array(dxt.compress(rgba, 256, 256, flags)), 256, 256, format)).stats;
      const high = meanError(field, format, 'high');
      expect(high.max, format).toBeLessThanOrEqual(squish.max);
      expect(high.mean, format).toBeLessThanOrEqual(meanError(field, format, 'fast').mean);
    }
  }, 60_000);

  it('--metric worst trades mean for the worst texel on the sharp-rimmed bumps', () => {
    const field = testMap('bumps', 128);
    const mean = meanError(field, 'bc1', 'high', 'mean');
    const worst = meanError(field, 'bc1', 'high', 'worst');
    expect(worst.max).toBeLessThan(mean.max);
    expect(worst.mean).toBeGreaterThan(mean.mean);
  }, 60_000);

  it('block by block, high’s objective never exceeds fast’s, but where it polished a lone texel past 45°', () => {
    const field = roughMap(16, 3);
    const texels = new Float32Array(48),
      normals = new Float32Array(48),
      fastOut = new Uint8Array(8),
      highOut = new Uint8Array(8);
    let polished = 0;
    for (const metric of ['normal', 'normal-xy'] as const) {
      const options = { metric, weights: metric === 'normal' ? ([1, 1, 1] as const) : ([1, 1, 0] as const) };
      const fast = new BC1BlockEncoder({ ...options, quality: 'fast' }),
        high = new BC1BlockEncoder({ ...options, quality: 'high' });
      for (let b = 0; b < 16; b++) {
        for (let i = 0; i < 16; i++) {
          const p = 3 * (b * 16 + i);
          for (let c = 0; c < 3; c++) {
            normals[3 * i + c] = field.normals[p + c];
            texels[3 * i + c] = metric === 'normal-xy' && c === 2 ? 0 : Math.round((field.normals[p + c] * 0.5 + 0.5) * 255);
          }
        }
        for (const targets of [normals, undefined]) {
          fast.encode(texels, fastOut, 0, targets);
          high.encode(texels, highOut, 0, targets);
          if (high.lastError <= fast.lastError) continue;
          // Polished: the worst texel was past 45° and is now lower than fast's.
          polished++;
          const aim = targets ?? unpacked(texels, metric);
          const fastWorst = worstAngle(fastOut, aim, metric),
            highWorst = worstAngle(highOut, aim, metric);
          expect(fastWorst).toBeGreaterThan(45);
          expect(highWorst).toBeLessThan(fastWorst);
        }
      }
    }
    // Most blocks are left to the mean.
    expect(polished).toBeLessThan(8);
  });
});
