/**
 * writeDDS and readDDS round-trip every format the lesson writes (FourCC and DX10 headers, sRGB,
 * BGRA, odd sizes), and a malformed or truncated file is refused only with DDSError.
 */
import { describe, expect, it } from 'vitest';
import { DDSError, MAX_DDS_SIDE, readDDS, writeDDS, type DDSImage } from '../../../../src/texture/containers/dds';
import { levelByteLength, mipChainSizes, type TextureFormat } from '../../../../src/texture/storage';

function sampleImage(format: TextureFormat, width: number, height: number, options: { mips?: boolean; srgb?: boolean } = {}): DDSImage {
  const sizes = options.mips === false ? [[width, height]] : mipChainSizes(width, height);
  let seed = 1;
  const levels = sizes.map(([w, h]) => {
    const data = new Uint8Array(levelByteLength(format, w, h));
    for (let i = 0; i < data.length; i++) data[i] = (seed = (seed * 48271) % 2147483647) & 255;
    return { width: w, height: h, data };
  });
  return { format, width, height, levels, srgb: options.srgb ?? false };
}

function header(bytes: Uint8Array) {
  return new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
}

describe('writeDDS → readDDS', () => {
  it.each(['bc1', 'bc3', 'bc4', 'bc5', 'rgba8'] as const)('round-trips %s with a full mip chain', (format) => {
    const image = sampleImage(format, 64, 32);
    const back = readDDS(writeDDS(image));
    expect(back.format).toBe(format);
    expect([back.width, back.height]).toEqual([64, 32]);
    expect(back.levels.map((l) => [l.width, l.height])).toEqual(image.levels.map((l) => [l.width, l.height]));
    back.levels.forEach((level, i) => expect(level.data).toEqual(image.levels[i].data));
  });

  it('writes the conventional FourCCs: DXT1, DXT5, ATI2', () => {
    const fourCC = (format: TextureFormat) => String.fromCharCode(...writeDDS(sampleImage(format, 8, 8)).subarray(84, 88));
    expect(fourCC('bc1')).toBe('DXT1');
    expect(fourCC('bc3')).toBe('DXT5');
    expect(fourCC('bc5')).toBe('ATI2');
  });

  it('round-trips a DX10 header, BC5_UNORM and sRGB BC1 included', () => {
    const bc5 = writeDDS(sampleImage('bc5', 16, 16), { dx10: true });
    expect(String.fromCharCode(...bc5.subarray(84, 88))).toBe('DX10');
    expect(header(bc5).getUint32(128, true)).toBe(83);
    expect(readDDS(bc5).format).toBe('bc5');
    const srgb = readDDS(writeDDS(sampleImage('bc1', 16, 16, { srgb: true })));
    expect(srgb).toMatchObject({ format: 'bc1', srgb: true });
  });

  it('round-trips a single level and non-square, non-power-of-two sizes', () => {
    const image = sampleImage('bc1', 10, 6, { mips: false });
    const back = readDDS(writeDDS(image));
    expect(back.levels).toHaveLength(1);
    expect(back.levels[0].data).toEqual(image.levels[0].data);
    expect(readDDS(writeDDS(sampleImage('bc1', 10, 6))).levels.map((l) => l.width)).toEqual([10, 5, 2, 1]);
  });

  it('reads 32-bit BGRA files by swapping red and blue', () => {
    const bytes = writeDDS(sampleImage('rgba8', 2, 1, { mips: false }));
    const view = header(bytes);
    view.setUint32(92, 0xff0000, true);
    view.setUint32(100, 0xff, true);
    const [b, g, r, a] = bytes.subarray(128, 132);
    expect(Array.from(readDDS(bytes).levels[0].data.subarray(0, 4))).toEqual([r, g, b, a]);
  });

  it('writes BC7 with a DX10 header (BC7_UNORM, 98) and reads it back as raw blocks', () => {
    const bytes = writeDDS(sampleImage('bc7', 16, 8));
    expect(String.fromCharCode(...bytes.subarray(84, 88))).toBe('DX10');
    expect(header(bytes).getUint32(128, true)).toBe(98);
    const back = readDDS(bytes);
    expect(back).toMatchObject({ format: 'bc7', width: 16, height: 8, srgb: false });
    expect(back.levels[0].data).toEqual(sampleImage('bc7', 16, 8).levels[0].data);
  });

  it('reads ASTC 4×4 by the DXGI code some tools write (134), and refuses to write ETC2, EAC or ASTC as DDS', () => {
    const bytes = writeDDS(sampleImage('bc7', 8, 8), { dx10: true });
    header(bytes).setUint32(128, 134, true);
    expect(readDDS(bytes).format).toBe('astc');
    for (const format of ['etc2', 'eac-r', 'eac-rg', 'astc'] as const) {
      expect(() => writeDDS(sampleImage(format, 8, 8))).toThrow(/no DDS code.*KTX2/);
    }
  });

  it('writes uncompressed texels in BGRA order when asked, masks to match, and reads them back', () => {
    const image = sampleImage('rgba8', 4, 2, { mips: false });
    const bytes = writeDDS(image, { uncompressedOrder: 'bgra' });
    expect([header(bytes).getUint32(92, true), header(bytes).getUint32(100, true)]).toEqual([0xff0000, 0xff]);
    const [r, g, b, a] = image.levels[0].data;
    expect(Array.from(bytes.subarray(128, 132))).toEqual([b, g, r, a]);
    expect(readDDS(bytes).levels[0].data).toEqual(image.levels[0].data);
  });

  it('returns views into the caller’s bytes, not copies', () => {
    const bytes = writeDDS(sampleImage('bc1', 8, 8));
    expect(readDDS(bytes).levels[0].data.buffer).toBe(bytes.buffer);
  });
});

describe('readDDS rejects malformed files with DDSError', () => {
  const valid = () => writeDDS(sampleImage('bc1', 32, 32));
  const mutate = (change: (view: DataView, bytes: Uint8Array) => void) => {
    const bytes = valid();
    change(header(bytes), bytes);
    return bytes;
  };
  const cases: Array<[string, () => Uint8Array, RegExp]> = [
    ['empty', () => new Uint8Array(0), /shorter than the 128-byte header/],
    ['shorter than the header', () => valid().subarray(0, 100), /shorter than the 128-byte header/],
    ['wrong magic', () => mutate((v) => v.setUint32(0, 0x474e5089, true)), /does not start with "DDS "/],
    ['wrong header size', () => mutate((v) => v.setUint32(4, 100, true)), /header size is 100/],
    ['wrong pixel-format size', () => mutate((v) => v.setUint32(76, 0, true)), /pixel-format size/],
    ['zero width', () => mutate((v) => v.setUint32(16, 0, true)), /Unsupported DDS size/],
    [
      'absurd dimensions',
      () =>
        mutate((v) => {
          v.setUint32(12, 0x7fffffff, true);
          v.setUint32(16, 0x7fffffff, true);
        }),
      /each side must be 1 to 16384/,
    ],
    ['too many mip levels', () => mutate((v) => v.setUint32(28, 40, true)), /40 mip levels declared/],
    ['truncated mip chain', () => valid().subarray(0, 128 + 512 + 10), /Truncated DDS: its header needs \d+ bytes, the file has 650/],
    ['size that does not match the data', () => mutate((v) => v.setUint32(16, 64, true)), /Truncated DDS/],
    ['unsupported FourCC', () => mutate((v) => v.setUint32(84, 0x33545844, true)), /Unsupported DDS compression "DXT3"/],
    [
      'unknown DXGI format',
      () => {
        const b = writeDDS(sampleImage('bc5', 8, 8), { dx10: true });
        header(b).setUint32(128, 200, true);
        return b;
      },
      /DXGI format 200;/,
    ],
    ['cut-off DX10 header', () => writeDDS(sampleImage('bc5', 8, 8), { dx10: true }).subarray(0, 135), /DX10 header is cut off/],
    ['cube map', () => mutate((v) => v.setUint32(112, 0x200, true)), /cube maps/],
    [
      '12 bits per texel',
      () =>
        mutate((v) => {
          v.setUint32(80, 0x40, true);
          v.setUint32(88, 12, true);
        }),
      /12 bits per texel/,
    ],
    [
      'no FourCC and no masks',
      () => mutate((v) => v.setUint32(80, 0, true)),
      /neither compressed \(FourCC\) nor described by RGB, luminance or alpha bit masks/,
    ],
    [
      'BC6H (a DXGI format that exists but is not read)',
      () => {
        const b = writeDDS(sampleImage('bc5', 8, 8), { dx10: true });
        header(b).setUint32(128, 95, true);
        return b;
      },
      /DXGI format 95 \(BC6H_UF16\)/,
    ],
    ['DXT3, named', () => mutate((v) => v.setUint32(84, 0x33545844, true)), /"DXT3" \(BC2, explicit 4-bit alpha\)/],
    [
      'BC7 without a DX10 header, named',
      () => mutate((v) => v.setUint32(84, 0x20374342, true)),
      /"BC7 " \(BC7 without a DX10 header, the only thing that names it \(DXGI_FORMAT_BC7_UNORM\); save it with a DX10 header or as KTX2\)/,
    ],
  ];

  it.each(cases)('%s', (_, make, message) => {
    const bytes = make();
    expect(() => readDDS(bytes)).toThrow(DDSError);
    expect(() => readDDS(bytes)).toThrow(message);
  });

  it('rejects every truncation of a valid file, and only with DDSError', () => {
    const bytes = valid();
    for (let length = 0; length < bytes.length; length += 7) {
      expect(() => readDDS(bytes.subarray(0, length))).toThrow(DDSError);
    }
  });

  it('accepts the largest side it promises', () => {
    const bytes = mutate((v) => {
      v.setUint32(12, 4, true);
      v.setUint32(16, MAX_DDS_SIDE, true);
      v.setUint32(28, 1, true);
    });
    const padded = new Uint8Array(128 + levelByteLength('bc1', MAX_DDS_SIDE, 4));
    padded.set(bytes.subarray(0, 128));
    expect(readDDS(padded).width).toBe(MAX_DDS_SIDE);
  });
});
