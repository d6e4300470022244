/**
 * KTX2 read and write. The writer's bytes are checked against the KTX 2.0 specification's
 * layout field by field (not only read back by the same library), and files built here by hand
 * from the specification stand in for other tools' files where none can be made on this machine.
 */
import { read } from 'ktx-parse';
import { describe, expect, it } from 'vitest';
import { readASTCFile, writeASTCFile } from '../../../../src/texture/containers/astc-file';
import { writeDDS, type DDSImage } from '../../../../src/texture/containers/dds';
import { levelByteLength, mipChainSizes, type TextureFormat } from '../../../../src/texture/storage';
import { KTX2Error, readKTX2, writeKTX2 } from '../../../../src/texture/containers/ktx2';
import { readTextureFile, TextureFileError, writeTextureFile } from '../../../../src/texture/containers/texture-file';

const FORMATS: TextureFormat[] = ['rgba8', 'bc1', 'bc3', 'bc4', 'bc5', 'bc7', 'etc2', 'eac-r', 'eac-rg', 'astc'];

function sampleImage(format: TextureFormat, width: number, height: number, options: { mips?: boolean; srgb?: boolean } = {}): DDSImage {
  const sizes = options.mips === false ? [[width, height]] : mipChainSizes(width, height);
  let seed = 5;
  const levels = sizes.map(([w, h]) => {
    const data = new Uint8Array(levelByteLength(format, w, h));
    for (let i = 0; i < data.length; i++) data[i] = (seed = (seed * 48271) % 2147483647) & 255;
    return { width: w, height: h, data };
  });
  return { format, width, height, levels, srgb: options.srgb ?? false };
}

const u32 = (bytes: Uint8Array, offset: number) => new DataView(bytes.buffer, bytes.byteOffset).getUint32(offset, true);

/** A KTX2 file laid out by hand from the specification: header, level index, DFD, KVD, data. */
function handMade(options: {
  vkFormat: number;
  width: number;
  height: number;
  levels: Uint8Array[];
  model?: number;
  blockBytes?: number;
  faces?: number;
  layers?: number;
  depth?: number;
  scheme?: number;
  orientation?: string;
}): Uint8Array {
  const { vkFormat, width, height, levels, model = 1, blockBytes = 4, faces = 1, layers = 0, depth = 0, scheme = 0, orientation } = options;
  const dfd = new Uint8Array(44);
  const dv = new DataView(dfd.buffer);
  dv.setUint32(0, 44, true);
  dv.setUint16(10, 40, true);
  dv.setUint16(8, 2, true);
  dfd[12] = model;
  dfd[13] = 1;
  dfd[14] = 1;
  dfd[20] = blockBytes;
  dv.setUint8(30, 63);
  dv.setUint32(40, 0xffffffff, true);
  const kv: number[] = [];
  if (orientation) {
    const text = [...new TextEncoder().encode('KTXorientation'), 0, ...new TextEncoder().encode(orientation), 0];
    kv.push(text.length & 255, 0, 0, 0, ...text);
    while (kv.length % 4) kv.push(0);
  }
  const indexEnd = 80 + 24 * levels.length;
  const dfdOffset = indexEnd,
    kvdOffset = dfdOffset + dfd.length;
  let dataOffset = kvdOffset + kv.length;
  dataOffset += (16 - (dataOffset % 16)) % 16;
  const total = dataOffset + levels.reduce((s, l) => s + l.length + 16, 0);
  const bytes = new Uint8Array(total);
  const view = new DataView(bytes.buffer);
  bytes.set([0xab, 0x4b, 0x54, 0x58, 0x20, 0x32, 0x30, 0xbb, 0x0d, 0x0a, 0x1a, 0x0a]);
  [vkFormat, 1, width, height, depth, layers, faces, levels.length, scheme, dfdOffset, dfd.length, kvdOffset, kv.length].forEach((v, i) =>
    view.setUint32(12 + 4 * i, v, true),
  );
  let offset = dataOffset;
  levels.forEach((level, i) => {
    view.setUint32(80 + 24 * i, offset, true);
    view.setUint32(88 + 24 * i, level.length, true);
    view.setUint32(96 + 24 * i, level.length, true);
    bytes.set(level, offset);
    offset += level.length + ((16 - (level.length % 16)) % 16);
  });
  bytes.set(dfd, dfdOffset);
  bytes.set(kv, kvdOffset);
  return bytes;
}

describe('writeKTX2 → readKTX2', () => {
  it.each(FORMATS)('round-trips %s with a full mip chain, non-square', (format) => {
    const image = sampleImage(format, 32, 8);
    const back = readKTX2(writeKTX2(image));
    expect(back).toMatchObject({ format, width: 32, height: 8, srgb: false });
    expect(back.levels.map((l) => [l.width, l.height])).toEqual(image.levels.map((l) => [l.width, l.height]));
    back.levels.forEach((level, i) => expect(level.data).toEqual(image.levels[i].data));
  });

  it.each([
    ['rgba8', 37, 1, 4],
    ['bc1', 131, 128, 8],
    ['bc3', 137, 130, 16],
    ['bc4', 139, 131, 8],
    ['bc5', 141, 132, 16],
    ['bc7', 145, 134, 16],
    ['etc2', 147, 161, 8],
    ['eac-r', 153, 161, 8],
    ['eac-rg', 155, 161, 16],
    ['astc', 157, 162, 16],
  ] as const)(
    '%s: vkFormat %i, DFD colour model %i, %i bytes per block, as the specifications list them',
    (format, vkFormat, model, blockBytes) => {
      const bytes = writeKTX2(sampleImage(format, 16, 16));
      expect(Array.from(bytes.subarray(0, 12))).toEqual([0xab, 0x4b, 0x54, 0x58, 0x20, 0x32, 0x30, 0xbb, 0x0d, 0x0a, 0x1a, 0x0a]);
      expect(u32(bytes, 12)).toBe(vkFormat);
      expect(u32(bytes, 16)).toBe(1); // typeSize
      expect([u32(bytes, 20), u32(bytes, 24), u32(bytes, 28), u32(bytes, 32), u32(bytes, 36), u32(bytes, 40), u32(bytes, 44)]).toEqual([
        16, 16, 0, 0, 1, 5, 0,
      ]);
      const dfdOffset = u32(bytes, 48);
      expect(bytes[dfdOffset + 12]).toBe(model);
      expect(bytes[dfdOffset + 14]).toBe(1); // KHR_DF_TRANSFER_LINEAR
      expect(Array.from(bytes.subarray(dfdOffset + 16, dfdOffset + 20))).toEqual(format === 'rgba8' ? [0, 0, 0, 0] : [3, 3, 0, 0]);
      expect(bytes[dfdOffset + 20]).toBe(blockBytes);
      // Each level starts on a multiple of lcm(block bytes, 4) and the smallest comes last in the file.
      const offsets = [0, 1, 2, 3, 4].map((i) => Number(new DataView(bytes.buffer).getBigUint64(80 + 24 * i, true)));
      for (const o of offsets) expect(o % blockBytes).toBe(0);
      expect(offsets[4]).toBeLessThan(offsets[0]);
    },
  );

  it('writes sRGB as the sRGB vkFormat and transfer, and KTXorientation "rd"', () => {
    const bytes = writeKTX2(sampleImage('bc7', 8, 8, { srgb: true }));
    expect(u32(bytes, 12)).toBe(146);
    expect(read(bytes).dataFormatDescriptor[0].transferFunction).toBe(2);
    expect(read(bytes).keyValue.KTXorientation).toBe('rd');
    expect(readKTX2(bytes).srgb).toBe(true);
    expect(() => writeKTX2(sampleImage('bc5', 8, 8, { srgb: true }))).toThrow(/no sRGB variant/);
  });

  it('keeps which way the rows run: KTXorientation "ru" written and read back as rowsBottomUp, "rd" files without it', () => {
    const bytes = writeKTX2({ ...sampleImage('astc', 8, 8), rowsBottomUp: true });
    expect(read(bytes).keyValue.KTXorientation).toBe('ru');
    expect(readKTX2(bytes).rowsBottomUp).toBe(true);
    expect(
      readKTX2(handMade({ vkFormat: 147, width: 4, height: 4, levels: [new Uint8Array(8)], model: 161, blockBytes: 8, orientation: 'ru' }))
        .rowsBottomUp,
    ).toBe(true);
    expect(
      readKTX2(handMade({ vkFormat: 147, width: 4, height: 4, levels: [new Uint8Array(8)], model: 161, blockBytes: 8, orientation: 'rd' }))
        .rowsBottomUp,
    ).toBeUndefined();
  });

  it('reads hand-made files of the uncompressed layouts other tools write: RGB8, RG8, R8, BGRA8', () => {
    const texel = (vkFormat: number, bytes: number[]) =>
      Array.from(
        readKTX2(handMade({ vkFormat, width: 1, height: 1, levels: [Uint8Array.from(bytes)], blockBytes: bytes.length })).levels[0].data,
      );
    expect(texel(23, [10, 20, 30])).toEqual([10, 20, 30, 255]);
    expect(texel(16, [10, 20])).toEqual([10, 20, 0, 255]);
    expect(texel(9, [10])).toEqual([10, 0, 0, 255]);
    expect(texel(44, [30, 20, 10, 40])).toEqual([10, 20, 30, 40]);
  });

  it('reads a hand-made ETC2 file with its levels in the order the specification stores them', () => {
    const level0 = Uint8Array.from({ length: 4 * 8 }, (_, i) => i);
    const level1 = Uint8Array.from({ length: 8 }, (_, i) => 100 + i);
    const level2 = Uint8Array.from({ length: 8 }, (_, i) => 200 + i);
    const image = readKTX2(handMade({ vkFormat: 147, width: 8, height: 8, levels: [level0, level1, level2], model: 161, blockBytes: 8 }));
    expect(image.format).toBe('etc2');
    expect(image.levels.map((l) => Array.from(l.data))).toEqual([Array.from(level0), Array.from(level1), Array.from(level2)]);
  });
});

describe('readKTX2 rejects what it cannot read with KTX2Error, naming it', () => {
  const etc = (overrides: Partial<Parameters<typeof handMade>[0]>) =>
    handMade({ vkFormat: 147, width: 4, height: 4, levels: [new Uint8Array(8)], model: 161, blockBytes: 8, ...overrides });
  const cases: Array<[string, () => Uint8Array, RegExp]> = [
    ['not KTX2', () => new Uint8Array(100), /does not start with the KTX 2.0 identifier/],
    ['too short', () => new Uint8Array(5), /shorter than its identifier/],
    ['Basis Universal', () => etc({ vkFormat: 0 }), /vkFormat 0 \(VK_FORMAT_UNDEFINED \(Basis Universal/],
    ['signed BC5', () => etc({ vkFormat: 142 }), /BC5_SNORM \(signed\)/],
    ['ETC2 with 1-bit alpha', () => etc({ vkFormat: 149 }), /ETC2 RGB with 1-bit alpha/],
    ['Zstandard', () => etc({ scheme: 2 }), /supercompressed with Zstandard/],
    ['a cube map', () => etc({ faces: 6 }), /cube maps/],
    ['an array', () => etc({ layers: 7 }), /texture array of 7 layers/],
    ['a 3D texture', () => etc({ depth: 4 }), /3D texture/],
    ['a level of the wrong size', () => etc({ levels: [new Uint8Array(16)] }), /holds 16 bytes, its format needs 8/],
    ['rows right to left', () => etc({ orientation: 'lu' }), /KTXorientation "lu" does not store rows left to right/],
    ['a DFD that contradicts vkFormat', () => etc({ model: 128 }), /colour model 128, vkFormat 147 means 161/],
    [
      'too many levels',
      () => etc({ levels: [new Uint8Array(8), new Uint8Array(8), new Uint8Array(8), new Uint8Array(8)] }),
      /4 mip levels declared/,
    ],
    ['truncated data', () => etc({}).subarray(0, 140), /past the end/],
  ];
  it.each(cases)('%s', (_, make, message) => {
    const bytes = make();
    expect(() => readKTX2(bytes)).toThrow(KTX2Error);
    expect(() => readKTX2(bytes)).toThrow(message);
  });

  it('every truncation of a valid file throws KTX2Error and nothing else', () => {
    const bytes = writeKTX2(sampleImage('eac-rg', 16, 16));
    for (let length = 0; length < bytes.length; length += 3) expect(() => readKTX2(bytes.subarray(0, length))).toThrow(KTX2Error);
  });
});

describe('readTextureFile and .astc', () => {
  it('tells DDS, KTX2 and .astc apart by their first bytes', () => {
    const bc5 = sampleImage('bc5', 8, 8);
    expect(readTextureFile(writeDDS(bc5)).format).toBe('bc5');
    expect(readTextureFile(writeKTX2(bc5)).format).toBe('bc5');
    const astc = sampleImage('astc', 12, 8, { mips: false });
    const file = writeASTCFile(astc);
    expect(readTextureFile(file).levels[0].data).toEqual(astc.levels[0].data);
    expect(() => readTextureFile(new Uint8Array([0x89, 0x50, 0x4e, 0x47, 0, 0, 0, 0]))).toThrow(TextureFileError);
    const ktx1 = new Uint8Array([0xab, 0x4b, 0x54, 0x58, 0x20, 0x31, 0x31, 0xbb, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0]);
    expect(() => readTextureFile(ktx1)).toThrow(/KTX 1 file/);
  });

  it('writes ETC2, EAC and ASTC as KTX2 by default, the BC formats as DDS', () => {
    expect(String.fromCharCode(...writeTextureFile(sampleImage('bc1', 8, 8)).subarray(0, 4))).toBe('DDS ');
    for (const format of ['etc2', 'eac-rg', 'astc'] as const) expect(writeTextureFile(sampleImage(format, 8, 8))[1]).toBe(0x4b);
  });

  it('rejects .astc files of other block sizes, 3D ones and truncated ones', () => {
    const file = writeASTCFile(sampleImage('astc', 8, 8, { mips: false }));
    const with6 = file.slice();
    with6[4] = 6;
    with6[5] = 6;
    expect(() => readASTCFile(with6)).toThrow(/6×6 blocks/);
    expect(() => readASTCFile(file.subarray(0, 40))).toThrow(/Truncated .astc/);
  });
});
