/**
 * DirectDraw Surface files: the container the lesson's normal maps travel in.
 *
 * Layout: the magic "DDS ", a 124-byte header, for FourCC "DX10" a 20-byte extension header,
 * then every mip level in order, largest first, rows top to bottom. Reference: Microsoft's
 * "Programming Guide for DDS" (DDS_HEADER, DDS_PIXELFORMAT, DDS_HEADER_DXT10).
 *
 * The file is untrusted input. Every size is checked against the byte length before anything
 * is allocated, and the levels returned are views into the caller's bytes.
 */
import { levelByteLength, mipChainSizes, type TextureFormat } from './formats';

export class DDSError extends Error {
  override readonly name = 'DDSError';
}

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
}

/** Largest side the lesson accepts; WebGL2 guarantees only 2048, most GPUs take 16384. */
export const MAX_DDS_SIDE = 16384;

const MAGIC = 0x20534444; // "DDS " little-endian
const HEADER_SIZE = 124;
const PIXEL_FORMAT_SIZE = 32;
const DX10_HEADER_SIZE = 20;

const DDSD_CAPS = 0x1, DDSD_HEIGHT = 0x2, DDSD_WIDTH = 0x4, DDSD_PITCH = 0x8;
const DDSD_PIXELFORMAT = 0x1000, DDSD_MIPMAPCOUNT = 0x20000, DDSD_LINEARSIZE = 0x80000;
const DDPF_ALPHAPIXELS = 0x1, DDPF_FOURCC = 0x4, DDPF_RGB = 0x40;
const DDSCAPS_COMPLEX = 0x8, DDSCAPS_TEXTURE = 0x1000, DDSCAPS_MIPMAP = 0x400000;
const DDSCAPS2_CUBEMAP = 0x200, DDSCAPS2_VOLUME = 0x200000;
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
};

/** The FourCC each format is written with when no DX10 header is asked for. */
const LEGACY_WRITE: Record<TextureFormat, string> = {
  rgba8: 'DX10', // written with masks instead; never looked up
  bc1: 'DXT1',
  bc3: 'DXT5',
  bc4: 'ATI1',
  bc5: 'ATI2',
};

const DXGI_WRITE: Record<TextureFormat, [number, number]> = {
  rgba8: [28, 29],
  bc1: [71, 72],
  bc3: [77, 78],
  bc4: [80, 80],
  bc5: [83, 83],
};

/** Parses a DDS file. Throws DDSError, with a message a student can act on, for anything else. */
export function readDDS(bytes: Uint8Array): DDSImage {
  if (!(bytes instanceof Uint8Array)) throw new DDSError('Not a DDS file: expected bytes.');
  if (bytes.byteLength < 4 + HEADER_SIZE) {
    throw new DDSError(`Not a DDS file: ${bytes.byteLength} bytes is shorter than the 128-byte header.`);
  }
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const u32 = (offset: number) => view.getUint32(offset, true);
  if (u32(0) !== MAGIC) throw new DDSError('Not a DDS file: it does not start with "DDS ".');
  if (u32(4) !== HEADER_SIZE) throw new DDSError(`Broken DDS header: header size is ${u32(4)}, not 124.`);
  const height = u32(12);
  const width = u32(16);
  const declaredMips = u32(28);
  if (u32(76) !== PIXEL_FORMAT_SIZE) {
    throw new DDSError(`Broken DDS header: pixel-format size is ${u32(76)}, not 32.`);
  }
  const pfFlags = u32(80);
  const pfFourCC = u32(84);
  const caps2 = u32(112);
  if (width < 1 || height < 1 || width > MAX_DDS_SIDE || height > MAX_DDS_SIDE) {
    throw new DDSError(`Unsupported DDS size ${width}×${height}: each side must be 1 to ${MAX_DDS_SIDE}.`);
  }
  if (caps2 & (DDSCAPS2_CUBEMAP | DDSCAPS2_VOLUME)) {
    throw new DDSError('Unsupported DDS: cube maps and volume textures are not normal maps.');
  }

  let offset = 4 + HEADER_SIZE;
  let format: TextureFormat;
  let srgb = false;
  let swapRedBlue = false;
  if (pfFlags & DDPF_FOURCC) {
    if (pfFourCC === fourCC('DX10')) {
      if (bytes.byteLength < offset + DX10_HEADER_SIZE) {
        throw new DDSError('Truncated DDS: the DX10 header is cut off.');
      }
      const dxgi = u32(offset);
      const dimension = u32(offset + 4);
      const miscFlag = u32(offset + 8);
      const arraySize = u32(offset + 12);
      const known = DXGI_FORMATS[dxgi];
      if (!known) throw new DDSError(`Unsupported DDS format: DXGI format ${dxgi}.`);
      if (dimension !== DDS_DIMENSION_TEXTURE2D || miscFlag & DDS_RESOURCE_MISC_TEXTURECUBE) {
        throw new DDSError('Unsupported DDS: only plain 2D textures are read.');
      }
      if (arraySize > 1) throw new DDSError(`Unsupported DDS: a texture array of ${arraySize} layers.`);
      [format, srgb] = known;
      offset += DX10_HEADER_SIZE;
    } else {
      const known = LEGACY_FOURCC[pfFourCC];
      if (!known) throw new DDSError(`Unsupported DDS compression "${fourCCText(pfFourCC)}".`);
      format = known;
    }
  } else if (pfFlags & DDPF_RGB && u32(88) === 32) {
    const [r, g, b] = [u32(92), u32(96), u32(100)];
    if (r === 0xff && g === 0xff00 && b === 0xff0000) format = 'rgba8';
    else if (r === 0xff0000 && g === 0xff00 && b === 0xff) { format = 'rgba8'; swapRedBlue = true; }
    else throw new DDSError('Unsupported DDS: 32-bit RGB with an unusual channel layout.');
  } else {
    throw new DDSError('Unsupported DDS pixel format: only DXT1, DXT5, ATI1/ATI2, DX10 and 32-bit RGBA are read.');
  }

  const sizes = mipChainSizes(width, height);
  const levelCount = declaredMips === 0 ? 1 : declaredMips;
  if (levelCount > sizes.length) {
    throw new DDSError(`Broken DDS: ${levelCount} mip levels declared, but ${width}×${height} has at most ${sizes.length}.`);
  }
  let needed = offset;
  for (let i = 0; i < levelCount; i++) needed += levelByteLength(format, sizes[i][0], sizes[i][1]);
  if (needed > bytes.byteLength) {
    throw new DDSError(`Truncated DDS: its header needs ${needed} bytes, the file has ${bytes.byteLength}.`);
  }

  const levels: DDSLevel[] = [];
  for (let i = 0; i < levelCount; i++) {
    const [w, h] = sizes[i];
    const length = levelByteLength(format, w, h);
    let data = bytes.subarray(offset, offset + length);
    if (swapRedBlue) data = swapRB(data);
    levels.push({ width: w, height: h, data });
    offset += length;
  }
  return { format, width, height, levels, srgb };
}

function swapRB(bgra: Uint8Array): Uint8Array {
  const rgba = new Uint8Array(bgra);
  for (let i = 0; i < rgba.length; i += 4) {
    rgba[i] = bgra[i + 2];
    rgba[i + 2] = bgra[i];
  }
  return rgba;
}

export interface WriteDDSOptions {
  /** Write a DX10 extension header (needed for sRGB); legacy FourCC otherwise. */
  dx10?: boolean;
}

/** Serialises an image as DDS. BC5 is written as legacy "ATI2" unless `dx10` asks for BC5_UNORM. */
export function writeDDS(image: DDSImage, options: WriteDDSOptions = {}): Uint8Array {
  const { format, width, height, levels } = image;
  const sizes = mipChainSizes(width, height);
  if (levels.length < 1 || levels.length > sizes.length) {
    throw new DDSError(`Cannot write ${levels.length} mip levels for a ${width}×${height} texture.`);
  }
  levels.forEach((level, i) => {
    const expected = levelByteLength(format, sizes[i][0], sizes[i][1]);
    if (level.width !== sizes[i][0] || level.height !== sizes[i][1] || level.data.byteLength !== expected) {
      throw new DDSError(`Mip level ${i} should be ${sizes[i][0]}×${sizes[i][1]} in ${expected} bytes.`);
    }
  });
  const dx10 = options.dx10 ?? image.srgb;
  const headerBytes = 4 + HEADER_SIZE + (dx10 ? DX10_HEADER_SIZE : 0);
  const total = headerBytes + levels.reduce((sum, level) => sum + level.data.byteLength, 0);
  const bytes = new Uint8Array(total);
  const view = new DataView(bytes.buffer);
  const set = (offset: number, value: number) => view.setUint32(offset, value >>> 0, true);
  const compressed = format !== 'rgba8';
  const mipped = levels.length > 1;

  set(0, MAGIC);
  set(4, HEADER_SIZE);
  set(8, DDSD_CAPS | DDSD_HEIGHT | DDSD_WIDTH | DDSD_PIXELFORMAT |
    (mipped ? DDSD_MIPMAPCOUNT : 0) | (compressed ? DDSD_LINEARSIZE : DDSD_PITCH));
  set(12, height);
  set(16, width);
  set(20, compressed ? levels[0].data.byteLength : width * 4);
  set(28, levels.length);
  set(76, PIXEL_FORMAT_SIZE);
  if (dx10 || compressed) {
    set(80, DDPF_FOURCC);
    set(84, fourCC(dx10 ? 'DX10' : LEGACY_WRITE[format]));
  } else {
    set(80, DDPF_RGB | DDPF_ALPHAPIXELS);
    set(88, 32);
    set(92, 0xff); set(96, 0xff00); set(100, 0xff0000); set(104, 0xff000000);
  }
  set(108, DDSCAPS_TEXTURE | (mipped ? DDSCAPS_COMPLEX | DDSCAPS_MIPMAP : 0));
  if (dx10) {
    const [linear, srgb] = DXGI_WRITE[format];
    set(128, image.srgb ? srgb : linear);
    set(132, DDS_DIMENSION_TEXTURE2D);
    set(136, 0);
    set(140, 1);
    set(144, 0);
  }
  let offset = headerBytes;
  for (const level of levels) {
    bytes.set(level.data, offset);
    offset += level.data.byteLength;
  }
  return bytes;
}
