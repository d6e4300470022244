/**
 * Uncompressed DDS layouts described by bit masks, as GIMP, ImageMagick, NVTT and D3DX write
 * them. Each file is built here from the DDS_PIXELFORMAT fields of Microsoft's "Programming
 * Guide for DDS" (dwFlags, dwRGBBitCount, dwRBitMask…dwABitMask); the expected texels are worked
 * out from the masks by hand, not by the reader.
 */
import { describe, expect, it } from 'vitest';
import { DDSError, readDDS } from '../../../../src/texture/containers/dds';

const DDPF_ALPHAPIXELS = 0x1,
  DDPF_ALPHA = 0x2,
  DDPF_RGB = 0x40,
  DDPF_YUV = 0x200,
  DDPF_LUMINANCE = 0x20000;

/** A one-level DDS of `width`×1 texels with the given pixel format and texel bytes. */
function maskedDDS(
  flags: number,
  bitCount: number,
  masks: [number, number, number, number],
  texels: number[],
  width: number,
  mips = 1,
): Uint8Array {
  const bytes = new Uint8Array(128 + texels.length);
  const view = new DataView(bytes.buffer);
  view.setUint32(0, 0x20534444, true);
  view.setUint32(4, 124, true);
  view.setUint32(8, 0x100f, true);
  view.setUint32(12, 1, true);
  view.setUint32(16, width, true);
  view.setUint32(20, (width * bitCount) / 8, true);
  view.setUint32(28, mips, true);
  view.setUint32(76, 32, true);
  view.setUint32(80, flags, true);
  view.setUint32(88, bitCount, true);
  masks.forEach((m, i) => view.setUint32(92 + 4 * i, m >>> 0, true));
  view.setUint32(108, 0x1000, true);
  bytes.set(texels, 128);
  return bytes;
}

const rgbaOf = (bytes: Uint8Array) => Array.from(readDDS(bytes).levels[0].data);

describe('readDDS: uncompressed layouts by bit mask', () => {
  // Two texels: (10, 20, 30, 40) and (250, 128, 3, 255), written in each layout's byte order.
  it.each([
    [
      '24-bit BGR (ImageMagick, D3DFMT_R8G8B8)',
      DDPF_RGB,
      24,
      [0xff0000, 0xff00, 0xff, 0],
      [30, 20, 10, 3, 128, 250],
      [10, 20, 30, 255, 250, 128, 3, 255],
    ],
    ['24-bit RGB', DDPF_RGB, 24, [0xff, 0xff00, 0xff0000, 0], [10, 20, 30, 250, 128, 3], [10, 20, 30, 255, 250, 128, 3, 255]],
    [
      '32-bit BGRA (D3DFMT_A8R8G8B8)',
      DDPF_RGB | DDPF_ALPHAPIXELS,
      32,
      [0xff0000, 0xff00, 0xff, 0xff000000],
      [30, 20, 10, 40, 3, 128, 250, 255],
      [10, 20, 30, 40, 250, 128, 3, 255],
    ],
    [
      '32-bit BGRX, no alpha (D3DFMT_X8R8G8B8)',
      DDPF_RGB,
      32,
      [0xff0000, 0xff00, 0xff, 0],
      [30, 20, 10, 99, 3, 128, 250, 0],
      [10, 20, 30, 255, 250, 128, 3, 255],
    ],
    [
      '32-bit RGBX (D3DFMT_X8B8G8R8)',
      DDPF_RGB,
      32,
      [0xff, 0xff00, 0xff0000, 0],
      [10, 20, 30, 7, 250, 128, 3, 7],
      [10, 20, 30, 255, 250, 128, 3, 255],
    ],
    [
      '32-bit ARGB, alpha in the low byte',
      DDPF_RGB | DDPF_ALPHAPIXELS,
      32,
      [0xff000000, 0xff0000, 0xff00, 0xff],
      [40, 30, 20, 10, 255, 3, 128, 250],
      [10, 20, 30, 40, 250, 128, 3, 255],
    ],
    ['L8 (luminance)', DDPF_LUMINANCE, 8, [0xff, 0, 0, 0], [10, 250], [10, 10, 10, 255, 250, 250, 250, 255]],
    ['A8L8', DDPF_LUMINANCE | DDPF_ALPHAPIXELS, 16, [0xff, 0, 0, 0xff00], [10, 40, 250, 255], [10, 10, 10, 40, 250, 250, 250, 255]],
    ['A8 (alpha only)', DDPF_ALPHA, 8, [0, 0, 0, 0xff], [40, 255], [0, 0, 0, 40, 0, 0, 0, 255]],
  ] as const)('%s', (_, flags, bitCount, masks, texels, expected) => {
    expect(rgbaOf(maskedDDS(flags, bitCount, [...masks], [...texels], 2))).toEqual(expected);
  });

  it('16-bit layouts scale each field to 8 bits: 565, 1555, 4444, and L16', () => {
    // 565: r = 31, g = 32, b = 1 → 255, round(32·255/63) = 130, round(255/31) = 8.
    const rgb565 = (31 << 11) | (32 << 5) | 1;
    expect(rgbaOf(maskedDDS(DDPF_RGB, 16, [0xf800, 0x7e0, 0x1f, 0], [rgb565 & 255, rgb565 >> 8], 1))).toEqual([255, 130, 8, 255]);
    const argb1555 = (1 << 15) | (16 << 10) | (0 << 5) | 31;
    expect(rgbaOf(maskedDDS(DDPF_RGB | DDPF_ALPHAPIXELS, 16, [0x7c00, 0x3e0, 0x1f, 0x8000], [argb1555 & 255, argb1555 >> 8], 1))).toEqual([
      132, 0, 255, 255,
    ]);
    const argb4444 = (8 << 12) | (15 << 8) | (1 << 4) | 0;
    expect(rgbaOf(maskedDDS(DDPF_RGB | DDPF_ALPHAPIXELS, 16, [0xf00, 0xf0, 0xf, 0xf000], [argb4444 & 255, argb4444 >> 8], 1))).toEqual([
      255, 17, 0, 136,
    ]);
    expect(rgbaOf(maskedDDS(DDPF_LUMINANCE, 16, [0xffff, 0, 0, 0], [0x00, 0x80], 1))).toEqual([128, 128, 128, 255]);
  });

  it("GIMP's odd ones: R3G3B2 in 8 bits and A2R10G10B10 in 32", () => {
    // 332: r = 7, g = 0, b = 1 → 255, 0, 85.
    expect(rgbaOf(maskedDDS(DDPF_RGB, 8, [0xe0, 0x1c, 0x03, 0], [0xe1], 1))).toEqual([255, 0, 85, 255]);
    // 2:10:10:10: a = 2, r = 1023, g = 512, b = 0 → 170, 255, round(512·255/1023) = 128, 0.
    const word = 2 * 2 ** 30 + (1023 << 20) + (512 << 10);
    const bytes = [word & 255, (word >>> 8) & 255, (word >>> 16) & 255, word >>> 24];
    expect(rgbaOf(maskedDDS(DDPF_RGB | DDPF_ALPHAPIXELS, 32, [0x3ff00000, 0xffc00, 0x3ff, 0xc0000000], bytes, 1))).toEqual([
      255, 128, 0, 170,
    ]);
  });

  it('reads a 24-bit mip chain: each level is width × height × 3 bytes, no row padding', () => {
    // 4×1, then 2×1, then 1×1: 12 + 6 + 3 bytes.
    const texels = Array.from({ length: 21 }, (_, i) => i * 10);
    const bytes = maskedDDS(DDPF_RGB, 24, [0xff0000, 0xff00, 0xff, 0], texels, 4, 3);
    const image = readDDS(bytes);
    expect(image.levels.map((l) => [l.width, l.height, l.data.length])).toEqual([
      [4, 1, 16],
      [2, 1, 8],
      [1, 1, 4],
    ]);
    expect(Array.from(image.levels[2].data)).toEqual([200, 190, 180, 255]);
  });

  it('the standard RGBA byte order comes back as a view, other orders as copies', () => {
    const rgba = maskedDDS(DDPF_RGB | DDPF_ALPHAPIXELS, 32, [0xff, 0xff00, 0xff0000, 0xff000000], [1, 2, 3, 4], 1);
    expect(readDDS(rgba).levels[0].data.buffer).toBe(rgba.buffer);
    const bgr = maskedDDS(DDPF_RGB, 24, [0xff0000, 0xff00, 0xff, 0], [1, 2, 3], 1);
    expect(readDDS(bgr).levels[0].data.buffer).not.toBe(bgr.buffer);
  });

  it.each([
    ['a mask wider than the texel', DDPF_RGB, 16, [0xff0000, 0xff00, 0xff, 0], /does not fit in 16 bits/],
    ['a mask with a gap', DDPF_RGB, 32, [0xf0f, 0xf000, 0xff0000, 0], /not one run of bits/],
    ['overlapping masks', DDPF_RGB, 32, [0xff, 0xff, 0xff0000, 0], /overlap/],
    ['an empty green mask', DDPF_RGB, 32, [0xff, 0, 0xff0000, 0], /G mask is empty/],
    ['YUV', DDPF_RGB | DDPF_YUV, 32, [0xff, 0xff00, 0xff0000, 0], /YUV/],
    ['4 bits per texel', DDPF_LUMINANCE, 4, [0xf, 0, 0, 0], /4 bits per texel/],
  ] as const)('rejects %s with DDSError', (_, flags, bitCount, masks, message) => {
    const bytes = maskedDDS(flags, bitCount, [...masks], [0, 0, 0, 0, 0, 0, 0, 0], 2);
    expect(() => readDDS(bytes)).toThrow(DDSError);
    expect(() => readDDS(bytes)).toThrow(message);
  });

  it('rejects a masked file whose levels the bytes cannot hold', () => {
    const bytes = maskedDDS(DDPF_RGB, 24, [0xff0000, 0xff00, 0xff, 0], [1, 2, 3], 4, 1);
    expect(() => readDDS(bytes)).toThrow(/Truncated DDS: its header needs 140 bytes, the file has 131/);
  });
});
