/**
 * Every normal format, encoded and decoded as the shader reads it, stays within its angular-error
 * bound and in the order its bits promise (BC5 < DXT5nm < DXT1); the error statistics and the
 * workbench's analysis measure it.
 */
import { describe, expect, it } from 'vitest';
import { testMap } from '../../../src/assets/test-maps';
import { wavyNormals } from '../../../src/assets/wavy';
import { BC1BlockEncoder } from '../../../src/texture/codecs/bc1/bc1-encoder';
import { readBlock } from '../../../src/texture/blocks';
import { channelPalette } from '../../../src/texture/codecs/bc4/bc4';
import { encodeNormalsRGBA8 } from '../../../src/texture/normals/normal-map';
import { BC4BlockEncoder } from '../../../src/texture/codecs/bc4/bc4-encoder';
import { readDDS } from '../../../src/texture/containers/dds';
import { readKTX2 } from '../../../src/texture/containers/ktx2';
import { errorImage, rampColour } from '../../../src/texture/normals/error-ramp';
import { angleBetween, compareNormals, statsOf } from '../../../src/texture/normals/normal-error';
import {
  decodeNormalLevel,
  encodeNormalLevel,
  encodeNormalMap,
  NoEncoderError,
  NORMAL_FORMAT_NAMES,
  NORMAL_FORMATS,
  type NormalFormat,
} from '../../../src/texture/normal-codec';
import { analyseVariant, normalsFromDDS } from '../../../src/workbench/analyse';
import { safeFileName } from '../../../src/ui/workbench-panel';

describe('the BC4 channel block', () => {
  const decode = (bytes: Uint8Array) => {
    const palette = new Int32Array(8);
    channelPalette(bytes, 0, palette);
    return Array.from({ length: 16 }, (_, i) => {
      const bit = 3 * i;
      const pair = bytes[2 + (bit >> 3)] | ((bytes[3 + (bit >> 3)] ?? 0) << 8);
      return palette[(pair >> (bit & 7)) & 7];
    });
  };
  const encode = (values: number[], quality: 'fast' | 'high') => {
    const out = new Uint8Array(8);
    const encoder = new BC4BlockEncoder(quality);
    encoder.encode(Float32Array.from(values), out, 0);
    return { decoded: decode(out), error: encoder.lastError };
  };

  it('encodes a solid block exactly', () => {
    for (const v of [0, 1, 127, 200, 255])
      expect(encode(new Array<number>(16).fill(v), 'fast').decoded).toEqual(new Array<number>(16).fill(v));
  });

  it('encodes eight evenly spaced values exactly (the eight-value palette)', () => {
    const values = Array.from({ length: 16 }, (_, i) => [0, 1, 2, 3, 4, 5, 6, 7][i % 8] * 7 + 100);
    expect(encode(values, 'fast').decoded).toEqual(values);
  });

  it('high effort uses the six-value mode’s exact 0 and 255 when a block touches both extremes', () => {
    const values = Array.from({ length: 16 }, (_, i) => [0, 255, 120, 130][i % 4]);
    const high = encode(values, 'high');
    expect(Math.max(...high.decoded.map((d, i) => Math.abs(d - values[i])))).toBeLessThanOrEqual(2);
    expect(high.error).toBeLessThanOrEqual(encode(values, 'fast').error);
  });
});

describe('every normal format, encoded and decoded as the shader reads it', () => {
  const field = wavyNormals(256, 256);
  // Bounds on the 256² wavy map, level 0 (high effort); measured values in the comments.
  const bounds: Record<Exclude<NormalFormat, 'astc'>, { mean: number; max: number }> = {
    rgba8: { mean: 0.25, max: 0.5 }, //   0.17 / 0.38
    // The BC1 encoder minimises the mean angle (not the worst texel): its worst texel here is 5.05° / 5.08°,
    // libsquish's cluster fit 5.6° on the same map.
    bc1: { mean: 1.3, max: 6 }, //        ~1.1 / ~5.1
    'bc1-xy': { mean: 1.4, max: 6 }, //   ~1.1 / ~5.1
    bc3n: { mean: 0.7, max: 4 }, //       ~0.5 / 3.1
    bc5: { mean: 0.5, max: 3 }, //        ~0.3 / 2.1
    etc2: { mean: 0.55, max: 3 }, //      0.38 / 1.7 (planar mode carries smooth normals)
    'etc2-xy': { mean: 0.7, max: 3.5 }, // 0.50 / 1.9
    'eac-rg': { mean: 0.5, max: 3.2 }, // 0.35 / 2.3
    // Our mode-6 encoder: one line through each block's RGBA, 16 steps, 7-bit ends + p-bit.
    bc7: { mean: 1.0, max: 5 }, //        0.76 / 3.8
  };
  /** Every format the page encodes: all but ASTC, which astcenc makes (scripts/lib/astcenc.ts). */
  const ENCODED = NORMAL_FORMAT_NAMES.filter((format): format is Exclude<NormalFormat, 'astc'> => format !== 'astc');
  it.each(ENCODED)('%s: angular error within its bound', (format) => {
    const decoded = decodeNormalLevel(encodeNormalLevel(field, format, 'high'), 256, 256, format);
    const { stats } = compareNormals(field, decoded);
    expect(stats.mean).toBeLessThan(bounds[format].mean);
    expect(stats.max).toBeLessThan(bounds[format].max);
    expect(Number.isFinite(stats.p99)).toBe(true);
  });

  it('ASTC is refused by the encoder with a message naming astcenc, and by the CPU decoder', () => {
    expect(() => encodeNormalLevel(field, 'astc', 'high')).toThrow(NoEncoderError);
    expect(() => encodeNormalLevel(field, 'astc', 'high')).toThrow(/astcenc/);
    expect(() => decodeNormalLevel(new Uint8Array(256 * 256), 256, 256, 'astc')).toThrow(/no decoder on the CPU/);
  });

  it('orders the formats as their bits promise: BC5 < DXT5nm < DXT1 in mean error', () => {
    const mean = (format: NormalFormat) =>
      compareNormals(field, decodeNormalLevel(encodeNormalLevel(field, format, 'fast'), 256, 256, format)).stats.mean;
    expect(mean('bc5')).toBeLessThan(mean('bc3n'));
    expect(mean('bc3n')).toBeLessThan(mean('bc1'));
  });

  it('high effort is never worse than fast in its own objective, block by block, on a hard map', () => {
    const bumps = testMap('bumps', 64);
    for (const metric of ['normal', 'normal-xy'] as const) {
      const rgba = encodeNormalsRGBA8(bumps, { zeroBlue: metric === 'normal-xy' });
      const fast = new BC1BlockEncoder({ quality: 'fast', metric, weights: metric === 'normal' ? [1, 1, 1] : [1, 1, 0] });
      const high = new BC1BlockEncoder({ quality: 'high', metric, weights: metric === 'normal' ? [1, 1, 1] : [1, 1, 0] });
      const texels = new Float32Array(48);
      const out = new Uint8Array(8);
      for (let by = 0; by < 16; by++) {
        for (let bx = 0; bx < 16; bx++) {
          readBlock(rgba, 64, 64, bx, by, texels);
          fast.encode(texels, out, 0);
          high.encode(texels, out, 0);
          expect(high.lastError).toBeLessThanOrEqual(fast.lastError + 1e-12);
        }
      }
    }
  });

  it('never rebuilds a NaN, even where compression pushes (x, y) outside the unit disk', () => {
    const grazing = testMap('grazing', 64);
    for (const format of ['bc1-xy', 'bc3n', 'bc5', 'etc2-xy', 'eac-rg'] as const) {
      const decoded = decodeNormalLevel(encodeNormalLevel(grazing, format, 'fast'), 64, 64, format);
      expect(decoded.normals.every(Number.isFinite)).toBe(true);
    }
  });

  it('writes DDS files with the format’s own container format and a full mip chain', () => {
    for (const format of NORMAL_FORMAT_NAMES.filter((f) => f !== 'astc')) {
      const image = encodeNormalMap(wavyNormals(32, 32), { format, quality: 'fast' });
      expect(image.format).toBe(NORMAL_FORMATS[format].texture);
      expect(image.levels.map((l) => l.width)).toEqual([32, 16, 8, 4, 2, 1]);
    }
  });

  it('reports progress from 0 to 1 and stops when told to', () => {
    const seen: number[] = [];
    encodeNormalMap(wavyNormals(64, 64), { format: 'bc1', quality: 'fast', onProgress: (f) => void seen.push(f) });
    expect(seen.at(-1)).toBe(1);
    expect(seen.every((f, i) => i === 0 || f >= seen[i - 1])).toBe(true);
    expect(() => encodeNormalMap(wavyNormals(64, 64), { format: 'bc1', onProgress: () => false })).toThrow(/cancelled/);
  });
});

describe('error statistics', () => {
  it('measures angles accurately, tiny ones too', () => {
    expect(angleBetween(1, 0, 0, 0, 1, 0)).toBeCloseTo(90, 10);
    const tiny = 1e-7;
    expect(angleBetween(1, 0, 0, Math.cos(tiny), Math.sin(tiny), 0)).toBeCloseTo((tiny * 180) / Math.PI, 15);
  });

  it('mean, RMS, 99th percentile and max of known values', () => {
    const values = Float32Array.from({ length: 100 }, (_, i) => i + 1);
    const s = statsOf(values);
    expect(s.mean).toBeCloseTo(50.5, 6);
    expect(s.rms).toBeCloseTo(Math.sqrt(3383.5), 4);
    expect(s.p99).toBe(99);
    expect(s.max).toBe(100);
  });

  it('zero error for a map compared with itself, and bands that cover every texel', () => {
    const field = testMap('grazing', 32);
    const report = compareNormals(field, field);
    expect(report.stats.max).toBeLessThan(1e-4);
    expect(report.byTilt.reduce((n, b) => n + b.texels, 0)).toBe(32 * 32);
    expect(report.byTilt.find((b) => b.from === 60)!.texels).toBeGreaterThan(0);
  });
});

describe('the workbench’s analysis', () => {
  it('measures a given DDS without encoding, and an encoded one with its time', () => {
    const field = wavyNormals(64, 64);
    const encoded = analyseVariant(field, 'bc5', { quality: 'fast' });
    expect(encoded.encodeMs).not.toBeNull();
    expect(readDDS(encoded.dds).format).toBe('bc5');
    const again = analyseVariant(field, 'bc5', { quality: 'fast', given: encoded.dds });
    expect(again.encodeMs).toBeNull();
    expect(again.stats).toEqual(encoded.stats);
    expect(again.errorImage.length).toBe(64 * 64 * 4);
  });

  it('measures ETC2 and EAC variants, whose files are KTX2 (DDS has no code for them), and reads them back given', () => {
    const field = wavyNormals(32, 32);
    for (const [format, texture] of [
      ['etc2', 'etc2'],
      ['eac-rg', 'eac-rg'],
    ] as const) {
      const encoded = analyseVariant(field, format, { quality: 'fast' });
      expect(readKTX2(encoded.dds).format).toBe(texture);
      expect(analyseVariant(field, format, { quality: 'fast', given: encoded.dds }).stats).toEqual(encoded.stats);
    }
    // An EAC RG11 file someone brings is read as x and y at 11 bits, z rebuilt: as measured.
    const eac = analyseVariant(field, 'eac-rg', { quality: 'high' });
    expect(compareNormals(field, normalsFromDDS(eac.dds)).stats).toEqual(eac.stats);
  });

  it('rejects a given DDS of another size', () => {
    const other = analyseVariant(wavyNormals(32, 32), 'bc1', { quality: 'fast' }).dds;
    expect(() => analyseVariant(wavyNormals(64, 64), 'bc1', { quality: 'fast', given: other })).toThrow(/32×32/);
  });

  it('reads a BC5 file someone brings as x and y, with z rebuilt', () => {
    const field = wavyNormals(64, 64);
    const dds = analyseVariant(field, 'bc5', { quality: 'high' }).dds;
    expect(compareNormals(field, normalsFromDDS(dds)).stats.mean).toBeLessThan(1);
  });

  it('colours error on one ramp: dark at 0°, bright at the top, clamped above', () => {
    const [r0, g0, b0] = rampColour(0);
    const [r1, g1] = rampColour(1);
    expect(r1 + g1).toBeGreaterThan(r0 + g0 + b0);
    expect(rampColour(7)).toEqual(rampColour(1));
    expect(Array.from(errorImage(Float32Array.from([0, 100])).subarray(4, 7))).toEqual(rampColour(1));
  });

  it('makes download names from file names without anything but word characters', () => {
    expect(safeFileName('my map <img src=x>.png')).toBe('my_map_img_src_x');
    expect(safeFileName('../../etc/passwd')).toBe('passwd');
    expect(safeFileName('.png')).toBe('normal-map');
  });
});
