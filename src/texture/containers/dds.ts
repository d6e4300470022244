/**
 * DirectDraw Surface files: the container the lesson's normal maps travel in.
 *
 * Layout: the magic "DDS ", a 124-byte header, for FourCC "DX10" a 20-byte extension header,
 * then every mip level in order, largest first, rows top to bottom. Reference: Microsoft's
 * "Programming Guide for DDS" (DDS_HEADER, DDS_PIXELFORMAT, DDS_HEADER_DXT10).
 *
 * Uncompressed files are read by their bit masks (DDS_PIXELFORMAT's dwRGBBitCount and the four
 * masks), as the format describes them: 24-bit RGB or BGR (ImageMagick's default), 32-bit with
 * or without alpha in any channel order, 16-bit 565/1555/4444, L8, A8L8, L16, A8. They come back
 * as RGBA8 copies; compressed levels are views into the caller's bytes.
 *
 * The file is untrusted input. Every size is checked against the byte length before anything
 * is allocated; a converted copy is at most 4 bytes per byte of the input (L8 → RGBA8).
 */
import type { Entry } from '../../i18n/i18n';
import { asIs, type Phrase } from '../../i18n/phrase';
import { levelByteLength, mipChainSizes, type TextureFormat } from '../storage';
import {
  DDPF_ALPHA,
  DDPF_ALPHAPIXELS,
  DDPF_FOURCC,
  DDPF_LUMINANCE,
  DDPF_RGB,
  DDPF_YUV,
  DDSError,
  readMaskLayout,
  unpackMasked,
  type MaskLayout,
} from './dds-masks';

export { DDSError } from './dds-masks';

export interface DDSLevel {
  width: number;
  height: number;
  data: Uint8Array;
}

export interface DDSImage {
  format: TextureFormat;
  width: number;
  height: number;
  /** Largest first; levels[0] is width × height. */
  levels: DDSLevel[];
  /** The texels are sRGB-encoded colours (only DX10 headers can say so). */
  srgb: boolean;
  /**
   * The levels' rows run bottom first, GL's order (a KTX2 file's KTXorientation "ru"): uploaded as
   * they are. Absent: top first, as image files store them, and the upload turns them over.
   */
  rowsBottomUp?: boolean;
}

/** Largest side the lesson accepts; WebGL2 guarantees only 2048, most GPUs take 16384. */
export const MAX_DDS_SIDE = 16384;

const MAGIC = 0x20534444; // "DDS " little-endian
const HEADER_SIZE = 124;
const PIXEL_FORMAT_SIZE = 32;
const DX10_HEADER_SIZE = 20;

const DDSD_CAPS = 0x1,
  DDSD_HEIGHT = 0x2,
  DDSD_WIDTH = 0x4,
  DDSD_PITCH = 0x8;
const DDSD_PIXELFORMAT = 0x1000,
  DDSD_MIPMAPCOUNT = 0x20000,
  DDSD_LINEARSIZE = 0x80000;
const DDSCAPS_COMPLEX = 0x8,
  DDSCAPS_TEXTURE = 0x1000,
  DDSCAPS_MIPMAP = 0x400000;
const DDSCAPS2_CUBEMAP = 0x200,
  DDSCAPS2_VOLUME = 0x200000;
const DDS_DIMENSION_TEXTURE2D = 3;
const DDS_RESOURCE_MISC_TEXTURECUBE = 0x4;

function fourCC(code: string): number {
  return code.charCodeAt(0) | (code.charCodeAt(1) << 8) | (code.charCodeAt(2) << 16) | (code.charCodeAt(3) << 24);
}

function fourCCText(value: number): string {
  let text = '';
  for (let i = 0; i < 4; i++) {
    const c = (value >>> (8 * i)) & 255;
    text += c >= 32 && c < 127 ? String.fromCharCode(c) : '?';
  }
  return text;
}

const LEGACY_FOURCC: Record<number, TextureFormat> = {
  [fourCC('DXT1')]: 'bc1',
  [fourCC('DXT5')]: 'bc3',
  [fourCC('ATI1')]: 'bc4',
  [fourCC('BC4U')]: 'bc4',
  [fourCC('ATI2')]: 'bc5',
  [fourCC('BC5U')]: 'bc5',
};

/** DXGI_FORMAT values the lesson reads, with whether they are sRGB. */
const DXGI_FORMATS: Record<number, [TextureFormat, boolean]> = {
  27: ['rgba8', false], // R8G8B8A8_TYPELESS
  28: ['rgba8', false], // R8G8B8A8_UNORM
  29: ['rgba8', true], //  R8G8B8A8_UNORM_SRGB
  70: ['bc1', false], //   BC1_TYPELESS
  71: ['bc1', false], //   BC1_UNORM
  72: ['bc1', true], //    BC1_UNORM_SRGB
  76: ['bc3', false], //   BC3_TYPELESS
  77: ['bc3', false], //   BC3_UNORM
  78: ['bc3', true], //    BC3_UNORM_SRGB
  79: ['bc4', false], //   BC4_TYPELESS
  80: ['bc4', false], //   BC4_UNORM
  82: ['bc5', false], //   BC5_TYPELESS
  83: ['bc5', false], //   BC5_UNORM
  97: ['bc7', false], //   BC7_TYPELESS
  98: ['bc7', false], //   BC7_UNORM
  99: ['bc7', true], //    BC7_UNORM_SRGB
  // ASTC codes that dxgiformat.h carried in early Windows 10 SDKs (later removed) and that some
  // tools still write; nothing else names ASTC in a DDS file.
  133: ['astc', false], // ASTC_4X4_TYPELESS
  134: ['astc', false], // ASTC_4X4_UNORM
  135: ['astc', true], //  ASTC_4X4_UNORM_SRGB
};

/** DXGI formats that exist but that the lesson does not read, by name, for the message. */
const DXGI_NAMES: Record<number, string> = {
  2: 'R32G32B32A32_FLOAT',
  10: 'R16G16B16A16_FLOAT',
  11: 'R16G16B16A16_UNORM',
  24: 'R10G10B10A2_UNORM',
  49: 'R8G8_UNORM',
  61: 'R8_UNORM',
  73: 'BC2_UNORM',
  74: 'BC2_UNORM',
  81: 'BC4_SNORM',
  84: 'BC5_SNORM',
  87: 'B8G8R8A8_UNORM',
  88: 'B8G8R8X8_UNORM',
  94: 'BC6H_TYPELESS',
  95: 'BC6H_UF16',
  96: 'BC6H_SF16',
};

/** The FourCC each format is written with when no DX10 header is asked for (BC7 has none). */
const LEGACY_WRITE: Partial<Record<TextureFormat, string>> = {
  rgba8: 'DX10', // written with masks instead; never looked up
  bc1: 'DXT1',
  bc3: 'DXT5',
  bc4: 'ATI1',
  bc5: 'ATI2',
};

/** DXGI codes [linear, sRGB] written in a DX10 header. ETC2, EAC and ASTC have none: KTX2 it is. */
const DXGI_WRITE: Partial<Record<TextureFormat, [number, number]>> = {
  rgba8: [28, 29],
  bc1: [71, 72],
  bc3: [77, 78],
  bc4: [80, 80],
  bc5: [83, 83],
  bc7: [98, 99],
};

/** Parses a DDS file. Throws DDSError, with a message a student can act on, for anything else. */
export function readDDS(bytes: Uint8Array): DDSImage {
  if (!(bytes instanceof Uint8Array)) throw new DDSError({ key: 'file.dds.notBytes' });
  if (bytes.byteLength < 4 + HEADER_SIZE) {
    throw new DDSError({ key: 'file.dds.short', vars: { bytes: bytes.byteLength } });
  }
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const u32 = (offset: number) => view.getUint32(offset, true);
  if (u32(0) !== MAGIC) throw new DDSError({ key: 'file.dds.magic' });
  if (u32(4) !== HEADER_SIZE) throw new DDSError({ key: 'file.dds.headerSize', vars: { size: u32(4) } });
  const height = u32(12);
  const width = u32(16);
  const declaredMips = u32(28);
  if (u32(76) !== PIXEL_FORMAT_SIZE) {
    throw new DDSError({ key: 'file.dds.pixelFormatSize', vars: { size: u32(76) } });
  }
  const pfFlags = u32(80);
  const pfFourCC = u32(84);
  const caps2 = u32(112);
  if (width < 1 || height < 1 || width > MAX_DDS_SIDE || height > MAX_DDS_SIDE) {
    throw new DDSError({ key: 'file.dds.size', vars: { width, height, max: MAX_DDS_SIDE } });
  }
  if (caps2 & (DDSCAPS2_CUBEMAP | DDSCAPS2_VOLUME)) {
    throw new DDSError({ key: 'file.dds.cube' });
  }

  let offset = 4 + HEADER_SIZE;
  let format: TextureFormat;
  let srgb = false;
  let masked: MaskLayout | null = null;
  if (pfFlags & DDPF_FOURCC) {
    if (pfFourCC === fourCC('DX10')) {
      if (bytes.byteLength < offset + DX10_HEADER_SIZE) {
        throw new DDSError({ key: 'file.dds.dx10Cut' });
      }
      const dxgi = u32(offset);
      const dimension = u32(offset + 4);
      const miscFlag = u32(offset + 8);
      const arraySize = u32(offset + 12);
      const known = DXGI_FORMATS[dxgi];
      if (!known) {
        const name = DXGI_NAMES[dxgi];
        throw new DDSError({ key: 'file.dds.dxgi', vars: { format: name ? `${dxgi} (${name})` : dxgi } });
      }
      if (dimension !== DDS_DIMENSION_TEXTURE2D || miscFlag & DDS_RESOURCE_MISC_TEXTURECUBE) {
        throw new DDSError({ key: 'file.dds.not2D' });
      }
      if (arraySize > 1) throw new DDSError({ key: 'file.dds.array', vars: { layers: arraySize } });
      [format, srgb] = known;
      offset += DX10_HEADER_SIZE;
    } else {
      const known = LEGACY_FOURCC[pfFourCC];
      if (!known) {
        const hint = FOURCC_HINTS[fourCCText(pfFourCC).trim()];
        const said: Phrase | string = hint ? { key: 'file.dds.fourCCHint', vars: { hint } } : '';
        throw new DDSError({ key: 'file.dds.fourCC', vars: { fourCC: fourCCText(pfFourCC), hint: said } });
      }
      format = known;
    }
  } else if (pfFlags & (DDPF_RGB | DDPF_LUMINANCE | DDPF_ALPHA)) {
    if (pfFlags & DDPF_YUV) throw new DDSError({ key: 'file.dds.yuv' });
    masked = readMaskLayout(pfFlags, u32(88), [u32(92), u32(96), u32(100), u32(104)]);
    format = 'rgba8';
  } else {
    throw new DDSError({ key: 'file.dds.pixelFormat', vars: { flags: pfFlags.toString(16) } });
  }

  const sizes = mipChainSizes(width, height);
  const levelCount = declaredMips === 0 ? 1 : declaredMips;
  if (levelCount > sizes.length) {
    throw new DDSError({ key: 'file.dds.levels', vars: { levels: levelCount, width, height, most: sizes.length } });
  }
  const byteLength = (w: number, h: number) => (masked ? w * h * masked.bytesPerTexel : levelByteLength(format, w, h));
  let needed = offset;
  for (let i = 0; i < levelCount; i++) needed += byteLength(sizes[i][0], sizes[i][1]);
  if (needed > bytes.byteLength) {
    throw new DDSError({ key: 'file.dds.truncated', vars: { needed, bytes: bytes.byteLength } });
  }

  const levels: DDSLevel[] = [];
  for (let i = 0; i < levelCount; i++) {
    const [w, h] = sizes[i];
    const length = byteLength(w, h);
    let data = bytes.subarray(offset, offset + length);
    if (masked && !masked.identity) data = unpackMasked(data, masked);
    levels.push({ width: w, height: h, data });
    offset += length;
  }
  return { format, width, height, levels, srgb };
}

/** What tools call the FourCCs the lesson does not read, in both languages. */
const FOURCC_HINTS: Record<string, Entry> = {
  DXT2: { es: 'DXT3 premultiplicado', en: 'premultiplied DXT3' },
  DXT3: { es: 'BC2, alfa explícito de 4 bits', en: 'BC2, explicit 4-bit alpha' },
  DXT4: { es: 'DXT5 premultiplicado', en: 'premultiplied DXT5' },
  RXGB: { es: 'el DXT5 con los canales cambiados de DOOM 3', en: "DOOM 3's swizzled DXT5" },
  ATC: { es: 'Qualcomm ATC', en: 'Qualcomm ATC' },
  ETC: { es: 'ETC1; para ETC usa KTX2', en: 'ETC1; use KTX2 for ETC' },
  ETC2: { es: 'ETC2; para ETC usa KTX2', en: 'ETC2; use KTX2 for ETC' },
  // BC7 has no FourCC of its own: DDS says it only in a DX10 header (DXGI_FORMAT_BC7_UNORM, 98).
  BC7: {
    es: 'BC7 sin cabecera DX10, que es lo único que lo nombra (DXGI_FORMAT_BC7_UNORM); guárdalo con cabecera DX10 o en KTX2',
    en: 'BC7 without a DX10 header, the only thing that names it (DXGI_FORMAT_BC7_UNORM); save it with a DX10 header or as KTX2',
  },
  BC7L: {
    es: 'BC7 sin cabecera DX10, que es lo único que lo nombra (DXGI_FORMAT_BC7_UNORM); guárdalo con cabecera DX10 o en KTX2',
    en: 'BC7 without a DX10 header, the only thing that names it (DXGI_FORMAT_BC7_UNORM); save it with a DX10 header or as KTX2',
  },
  UYVY: { es: 'vídeo YUV', en: 'YUV video' },
  YUY2: { es: 'vídeo YUV', en: 'YUV video' },
};

export interface WriteDDSOptions {
  /** Write a DX10 extension header (needed for sRGB); legacy FourCC otherwise. */
  dx10?: boolean;
  /**
   * Byte order of uncompressed texels: `rgba` (D3DFMT_A8B8G8R8, the default, the bytes as they
   * are) or `bgra` (D3DFMT_A8R8G8B8, what readers that ignore the masks assume, ImageMagick 6
   * among them). Both say so in their masks.
   */
  uncompressedOrder?: 'rgba' | 'bgra';
}

/**
 * Serialises an image as DDS. BC5 is written as legacy "ATI2" unless `dx10` asks for BC5_UNORM.
 * Its errors are a programmer's slip (the encoders hand over whole mip chains), in English only.
 */
export function writeDDS(image: DDSImage, options: WriteDDSOptions = {}): Uint8Array {
  const { format, width, height, levels } = image;
  const sizes = mipChainSizes(width, height);
  if (levels.length < 1 || levels.length > sizes.length) {
    throw new DDSError(asIs(`Cannot write ${levels.length} mip levels for a ${width}×${height} texture.`));
  }
  levels.forEach((level, i) => {
    const expected = levelByteLength(format, sizes[i][0], sizes[i][1]);
    if (level.width !== sizes[i][0] || level.height !== sizes[i][1] || level.data.byteLength !== expected) {
      throw new DDSError(asIs(`Mip level ${i} should be ${sizes[i][0]}×${sizes[i][1]} in ${expected} bytes.`));
    }
  });
  const dxgi = DXGI_WRITE[format];
  if (!dxgi) {
    throw new DDSError(asIs(`${format} has no DDS code that tools agree on; write it as KTX2 instead.`));
  }
  const dx10 = options.dx10 ?? (image.srgb || LEGACY_WRITE[format] === undefined);
  const headerBytes = 4 + HEADER_SIZE + (dx10 ? DX10_HEADER_SIZE : 0);
  const total = headerBytes + levels.reduce((sum, level) => sum + level.data.byteLength, 0);
  const bytes = new Uint8Array(total);
  const view = new DataView(bytes.buffer);
  const set = (offset: number, value: number) => view.setUint32(offset, value >>> 0, true);
  const compressed = format !== 'rgba8';
  const mipped = levels.length > 1;

  set(0, MAGIC);
  set(4, HEADER_SIZE);
  set(
    8,
    DDSD_CAPS | DDSD_HEIGHT | DDSD_WIDTH | DDSD_PIXELFORMAT | (mipped ? DDSD_MIPMAPCOUNT : 0) | (compressed ? DDSD_LINEARSIZE : DDSD_PITCH),
  );
  set(12, height);
  set(16, width);
  set(20, compressed ? levels[0].data.byteLength : width * 4);
  set(28, levels.length);
  set(76, PIXEL_FORMAT_SIZE);
  if (dx10 || compressed) {
    set(80, DDPF_FOURCC);
    set(84, fourCC(dx10 ? 'DX10' : (LEGACY_WRITE[format] ?? 'DX10')));
  } else {
    set(80, DDPF_RGB | DDPF_ALPHAPIXELS);
    set(88, 32);
    const bgra = options.uncompressedOrder === 'bgra';
    set(92, bgra ? 0xff0000 : 0xff);
    set(96, 0xff00);
    set(100, bgra ? 0xff : 0xff0000);
    set(104, 0xff000000);
  }
  set(108, DDSCAPS_TEXTURE | (mipped ? DDSCAPS_COMPLEX | DDSCAPS_MIPMAP : 0));
  if (dx10) {
    const [linear, srgb] = dxgi;
    set(128, image.srgb ? srgb : linear);
    set(132, DDS_DIMENSION_TEXTURE2D);
    set(136, 0);
    set(140, 1);
    set(144, 0);
  }
  let offset = headerBytes;
  const swap = !dx10 && !compressed && options.uncompressedOrder === 'bgra';
  for (const level of levels) {
    bytes.set(level.data, offset);
    if (swap) {
      for (let i = offset; i < offset + level.data.byteLength; i += 4) {
        const red = bytes[i];
        bytes[i] = bytes[i + 2];
        bytes[i + 2] = red;
      }
    }
    offset += level.data.byteLength;
  }
  return bytes;
}
