/**
 * BC1 (DXT1) decodes hand-made blocks as the format says (565 expansion, four- and three-colour
 * modes), encodes solid colours and ramps within stated levels, and keeps the wavy map under 1°
 * mean error.
 */
import { describe, expect, it } from 'vitest';
import { wavyNormals } from '../../../../../src/assets/wavy';
import { bc1Palette, decodeBC1 } from '../../../../../src/texture/codecs/bc1/bc1';
import { BC1BlockEncoder, encodeBC1, type BC1Quality } from '../../../../../src/texture/codecs/bc1/bc1-encoder';
import { decodeNormalsRGBA8, encodeNormalsRGBA8 } from '../../../../../src/texture/normals/normal-map';
import { EXPAND5, EXPAND6, pack565 } from '../../../../../src/texture/codecs/bc1/rgb565';

/** An 8-byte BC1 block from its two codes and 16 indices. */
function block(c0: number, c1: number, indices: number[]): Uint8Array {
  let bits = 0;
  for (let i = 15; i >= 0; i--) bits = (bits << 2) | indices[i];
  return new Uint8Array([c0 & 255, c0 >> 8, c1 & 255, c1 >> 8, bits & 255, (bits >>> 8) & 255, (bits >>> 16) & 255, (bits >>> 24) & 255]);
}

/** A 4×4 RGBA image from 16 RGB texels. */
function image(texels: number[][]): Uint8Array {
  const rgba = new Uint8Array(64);
  texels.forEach((t, i) => rgba.set([...t, 255], 4 * i));
  return rgba;
}

function encodeBlock(texels: number[][], quality: BC1Quality = 'high'): { bytes: Uint8Array; decoded: number[][] } {
  const bytes = encodeBC1(image(texels), 4, 4, { quality });
  const rgba = decodeBC1(bytes, 4, 4);
  return { bytes, decoded: Array.from({ length: 16 }, (_, i) => Array.from(rgba.subarray(4 * i, 4 * i + 3))) };
}

function maxError(a: number[][], b: number[][]): number {
  return Math.max(...a.flatMap((t, i) => t.map((c, k) => Math.abs(c - b[i][k]))));
}

const sequence = Array.from({ length: 16 }, (_, i) => i % 4);

describe('BC1 decoding of hand-made blocks', () => {
  it('expands 565 by repeating the top bits', () => {
    const palette = new Int32Array(16);
    bc1Palette(pack565(123, 125, 123), 0, palette);
    expect(Array.from(palette.subarray(0, 3))).toEqual([123, 125, 123]);
    expect(EXPAND5[31]).toBe(255);
    expect(EXPAND6[63]).toBe(255);
    expect(EXPAND5[15]).toBe(123);
  });

  it('four-colour mode (colour0 > colour1): thirds between the endpoints, truncated', () => {
    const rgba = decodeBC1(block(0xf800, 0x001f, sequence), 4, 4);
    expect(Array.from(rgba.subarray(0, 16))).toEqual([255, 0, 0, 255, 0, 0, 255, 255, 170, 0, 85, 255, 85, 0, 170, 255]);
  });

  it('three-colour mode (colour0 ≤ colour1): midpoint, and index 3 is transparent black', () => {
    const rgba = decodeBC1(block(0x001f, 0xf800, sequence), 4, 4);
    expect(Array.from(rgba.subarray(0, 16))).toEqual([0, 0, 255, 255, 255, 0, 0, 255, 127, 0, 127, 255, 0, 0, 0, 0]);
  });

  it('places texel i = y·4 + x from bits 2i, and clips blocks at the image edge', () => {
    const indices = new Array<number>(16).fill(0);
    indices[4 * 1 + 2] = 1; // texel (2, 1)
    const rgba = decodeBC1(block(0xffff, 0x0000, indices), 3, 2);
    expect(rgba.length).toBe(3 * 2 * 4);
    expect(Array.from(rgba.subarray((1 * 3 + 2) * 4, (1 * 3 + 2) * 4 + 4))).toEqual([0, 0, 0, 255]);
    expect(Array.from(rgba.subarray(0, 4))).toEqual([255, 255, 255, 255]);
  });
});

describe('BC1 encoding', () => {
  it('encodes every solid grey and a spread of solid colours within 1 level per channel', () => {
    for (let v = 0; v < 256; v++) {
      const { decoded } = encodeBlock(new Array<number[]>(16).fill([v, v, v]), 'fast');
      expect(maxError(decoded, new Array<number[]>(16).fill([v, v, v]))).toBeLessThanOrEqual(1);
    }
    for (let k = 0; k < 64; k++) {
      const colour = [(k * 37) % 256, (k * 91 + 13) % 256, (k * 53 + 101) % 256];
      const { decoded } = encodeBlock(new Array<number[]>(16).fill(colour), 'fast');
      expect(maxError(decoded, new Array<number[]>(16).fill(colour))).toBeLessThanOrEqual(1);
    }
  });

  it('encodes a block of two 565-exact colours exactly', () => {
    const a = [EXPAND5[20], EXPAND6[40], EXPAND5[5]];
    const b = [EXPAND5[3], EXPAND6[10], EXPAND5[28]];
    const texels = Array.from({ length: 16 }, (_, i) => ((i * 7) % 3 === 0 ? a : b));
    for (const quality of ['fast', 'high'] as const) {
      expect(maxError(encodeBlock(texels, quality).decoded, texels)).toBe(0);
    }
  });

  it('encodes a full grey ramp within 20 levels RMS, near the 19.0 that four palette entries allow', () => {
    const texels = Array.from({ length: 16 }, (_, i) => [i * 17, i * 17, i * 17]);
    // 16 evenly spaced greys on 4 evenly spaced entries, 4 greys each: the best RMS is
    // sqrt((8.5² + 25.5²) / 2) ≈ 19.0 levels, whatever the encoder.
    for (const quality of ['fast', 'high'] as const) {
      const { decoded } = encodeBlock(texels, quality);
      const rms = Math.sqrt(decoded.flatMap((t, i) => t.map((c, k) => (c - texels[i][k]) ** 2)).reduce((s, x) => s + x, 0) / 48);
      expect(rms).toBeLessThanOrEqual(20);
    }
  });

  it('handles a block whose best endpoints collide in 565, staying within 1 level', () => {
    // 100 and 102 share the 5-bit code 12 (expands to 99) and the 6-bit code 25 (expands to 101).
    const texels = Array.from({ length: 16 }, (_, i) => (i % 2 ? [100, 100, 100] : [102, 102, 102]));
    for (const quality of ['fast', 'high'] as const) {
      const { decoded } = encodeBlock(texels, quality);
      expect(maxError(decoded, texels)).toBeLessThanOrEqual(1);
    }
  });

  it('chooses three-colour mode when its midpoint fits better, and only then', () => {
    const midpointBlock = Array.from(
      { length: 16 },
      (_, i) =>
        [
          [0, 0, 0],
          [255, 255, 255],
          [127, 127, 127],
        ][i % 3],
    );
    const thirdsBlock = Array.from(
      { length: 16 },
      (_, i) =>
        [
          [0, 0, 0],
          [85, 85, 85],
          [170, 170, 170],
          [255, 255, 255],
        ][i % 4],
    );
    const mode = (bytes: Uint8Array) => ((bytes[0] | (bytes[1] << 8)) > (bytes[2] | (bytes[3] << 8)) ? 'four' : 'three');
    const mid = encodeBlock(midpointBlock);
    expect(mode(mid.bytes)).toBe('three');
    expect(maxError(mid.decoded, midpointBlock)).toBeLessThanOrEqual(1);
    const thirds = encodeBlock(thirdsBlock);
    expect(mode(thirds.bytes)).toBe('four');
    expect(maxError(thirds.decoded, thirdsBlock)).toBeLessThanOrEqual(1);
  });

  it('high effort is never worse than fast on the same block', () => {
    const fast = new BC1BlockEncoder({ quality: 'fast' });
    const high = new BC1BlockEncoder({ quality: 'high' });
    const out = new Uint8Array(8);
    let seed = 12345;
    const random = () => ((seed = (seed * 1103515245 + 12345) >>> 0) >>> 8) % 256;
    for (let n = 0; n < 200; n++) {
      const texels = new Float32Array(48);
      const base = [random(), random(), random()];
      for (let i = 0; i < 48; i++) texels[i] = Math.min(255, Math.max(0, base[i % 3] + (random() % 64) - 32));
      fast.encode(texels, out, 0);
      high.encode(texels, out, 0);
      expect(high.lastError).toBeLessThanOrEqual(fast.lastError);
    }
  });
});

describe('BC1 on the wavy normal map', () => {
  const field = wavyNormals(512, 512);
  const angularError = (variant: 'rgb' | 'xy') => {
    const rgba = encodeNormalsRGBA8(field, { zeroBlue: variant === 'xy' });
    const bytes = encodeBC1(rgba, 512, 512, { quality: 'high', weights: variant === 'xy' ? [1, 1, 0] : [1, 1, 1] });
    const decoded = decodeNormalsRGBA8(decodeBC1(bytes, 512, 512), 512, 512, variant).normals;
    let sum = 0;
    let max = 0;
    for (let i = 0; i < 512 * 512; i++) {
      const d =
        field.normals[3 * i] * decoded[3 * i] +
        field.normals[3 * i + 1] * decoded[3 * i + 1] +
        field.normals[3 * i + 2] * decoded[3 * i + 2];
      const degrees = (Math.acos(Math.min(1, d)) * 180) / Math.PI;
      sum += degrees;
      max = Math.max(max, degrees);
    }
    return { mean: sum / (512 * 512), max };
  };

  it('plain BC1: mean angular error below 1°, max below 5°', () => {
    const { mean, max } = angularError('rgb');
    expect(mean).toBeLessThan(1);
    expect(max).toBeLessThan(5);
  });

  it('Z-stripped BC1: mean angular error below 1°, max below 5°', () => {
    const { mean, max } = angularError('xy');
    expect(mean).toBeLessThan(1);
    expect(max).toBeLessThan(5);
  });
});
