/**
 * The GPU storages of the lesson's textures: how a level's texels sit in memory, as data. A
 * normal-map format (src/texture/normal-formats/) names the storage its blocks are in; where the
 * two are the same thing they have the same name (`etc2`, `eac-rg`, `astc`, …), and a format that
 * stores normals its own way in a storage says how in its suffix (`bc1-xy`, `etc2-xy`, `bc3n`).
 * Files from other tools may hold storages that no normal format uses (`bc3` as colour, `bc4`,
 * `eac-r`).
 *
 * - `bc1`    DXT1: RGB in 4 bits per texel. The course's format.
 * - `bc3`    DXT5: BC1 colour plus a separately coded alpha, 8 bits per texel. For normals,
 *            "DXT5nm" puts x in alpha and y in green, the two best-coded channels.
 * - `bc4`    one channel, 4 bits per texel (RGTC1).
 * - `bc5`    two channels, each coded like BC4 alpha, 8 bits per texel (RGTC2 / ATI2):
 *            x and y of a normal, z rebuilt.
 * - `rgba8`  uncompressed, 32 bits per texel: the truth the others are measured against.
 * - `etc2`   ETC2 RGB, 4 bits per texel: the phones' DXT1 (OpenGL ES 3.0, WebGL's
 *            WEBGL_compressed_texture_etc).
 * - `eac-r`  EAC R11, one 11-bit channel, 4 bits per texel: the phones' BC4.
 * - `eac-rg` EAC RG11, two R11 blocks, 8 bits per texel: the phones' BC5.
 * - `etc2-rgba` ETC2 RGBA8 (EAC alpha block, then an ETC2 RGB block), 8 bits per texel: what
 *            three.js's KTX2Loader transcodes a Basis file with alpha to on phones.
 * - `bc7`    BPTC, 8 bits per texel; decoded on the CPU only when all its blocks are mode 6.
 * - `astc`   ASTC LDR with 4×4 blocks, 8 bits per texel; read from other tools' files
 *            (ARM's astcenc), no CPU decoder here.
 *
 * This module is data only (the page's first load plans with it); the decoders are
 * src/texture/decode.ts, the flips src/texture/flip.ts, the GL upload src/gl/texture.ts.
 */
import { blocksAcross } from './blocks';

export type TextureFormat = 'bc1' | 'bc3' | 'bc4' | 'bc5' | 'rgba8' | 'etc2' | 'etc2-rgba' | 'eac-r' | 'eac-rg' | 'bc7' | 'astc';

/** The WebGL2 extension objects a storage's GL enums live on, by the key src/gl/texture.ts keeps them under. */
export interface GLExtensions {
  s3tc: WEBGL_compressed_texture_s3tc;
  s3tcSrgb: WEBGL_compressed_texture_s3tc_srgb;
  rgtc: EXT_texture_compression_rgtc;
  etc: WEBGL_compressed_texture_etc;
  bptc: EXT_texture_compression_bptc;
  astc: WEBGL_compressed_texture_astc;
}

/** One compressed internal format: the extension object it is on and the enum's name there. */
export type GLInternalFormat = {
  [K in keyof GLExtensions]: { extension: K; internalFormat: keyof GLExtensions[K] & string };
}[keyof GLExtensions];

/** The 8-byte parts a block is made of, each of which turns over by its own rows (src/texture/flip.ts). */
export type BlockPart = 'colour' | 'channel' | 'eac';

export interface StorageDescriptor {
  id: TextureFormat;
  /** Bytes of one 4×4 block, or of one texel for `rgba8`. */
  blockBytes: number;
  /** The GL format of linear data (and of sRGB data, where the storage has one), and the extension that exposes it; null: plain RGBA8. */
  gl: (GLInternalFormat & { extensionName: string; srgb?: GLInternalFormat }) | null;
  /**
   * How a level turns upside down for GL without decoding: `texels` (row by row), `parts` (each
   * 8-byte part of every block by its own rows, block rows reversed), `bc7-mode6` (only when every
   * block is mode 6, with its ends swapped where the anchor needs it), `none` (sub-blocks,
   * partitions and planes would change shape: decoded instead, or uploaded top row first).
   */
  flip: { kind: 'texels' } | { kind: 'parts'; parts: readonly BlockPart[] } | { kind: 'bc7-mode6' } | { kind: 'none' };
  /** Whether src/texture/decode.ts decodes it: always, only when every block is mode 6, or never (the GPU must). */
  cpuDecoder: 'always' | 'bc7-mode6' | 'none';
  /** The name a student reads in "no CPU decoder for …", for a storage the CPU cannot always decode. */
  gpuOnlyName?: string;
  /** Whether DDS has a code for it that tools agree on (else it travels in KTX2). */
  dds: boolean;
}

const s3tc = (internalFormat: keyof WEBGL_compressed_texture_s3tc, srgb: keyof WEBGL_compressed_texture_s3tc_srgb) =>
  ({
    extension: 's3tc',
    internalFormat,
    extensionName: 'WEBGL_compressed_texture_s3tc',
    srgb: { extension: 's3tcSrgb', internalFormat: srgb },
  }) as const;
const rgtc = (internalFormat: keyof EXT_texture_compression_rgtc) =>
  ({ extension: 'rgtc', internalFormat, extensionName: 'EXT_texture_compression_rgtc' }) as const;
const etc = (internalFormat: keyof WEBGL_compressed_texture_etc) =>
  ({ extension: 'etc', internalFormat, extensionName: 'WEBGL_compressed_texture_etc' }) as const;

export const STORAGES: Readonly<Record<TextureFormat, StorageDescriptor>> = {
  rgba8: { id: 'rgba8', blockBytes: 4, gl: null, flip: { kind: 'texels' }, cpuDecoder: 'always', dds: true },
  bc1: {
    id: 'bc1',
    blockBytes: 8,
    gl: s3tc('COMPRESSED_RGB_S3TC_DXT1_EXT', 'COMPRESSED_SRGB_S3TC_DXT1_EXT'),
    flip: { kind: 'parts', parts: ['colour'] },
    cpuDecoder: 'always',
    dds: true,
  },
  bc3: {
    id: 'bc3',
    blockBytes: 16,
    gl: s3tc('COMPRESSED_RGBA_S3TC_DXT5_EXT', 'COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT'),
    flip: { kind: 'parts', parts: ['channel', 'colour'] },
    cpuDecoder: 'always',
    dds: true,
  },
  bc4: {
    id: 'bc4',
    blockBytes: 8,
    gl: rgtc('COMPRESSED_RED_RGTC1_EXT'),
    flip: { kind: 'parts', parts: ['channel'] },
    cpuDecoder: 'always',
    dds: true,
  },
  bc5: {
    id: 'bc5',
    blockBytes: 16,
    gl: rgtc('COMPRESSED_RED_GREEN_RGTC2_EXT'),
    flip: { kind: 'parts', parts: ['channel', 'channel'] },
    cpuDecoder: 'always',
    dds: true,
  },
  etc2: { id: 'etc2', blockBytes: 8, gl: etc('COMPRESSED_RGB8_ETC2'), flip: { kind: 'none' }, cpuDecoder: 'always', dds: false },
  'etc2-rgba': {
    id: 'etc2-rgba',
    blockBytes: 16,
    gl: { ...etc('COMPRESSED_RGBA8_ETC2_EAC'), srgb: { extension: 'etc', internalFormat: 'COMPRESSED_SRGB8_ALPHA8_ETC2_EAC' } },
    flip: { kind: 'none' },
    cpuDecoder: 'always',
    dds: false,
  },
  'eac-r': {
    id: 'eac-r',
    blockBytes: 8,
    gl: etc('COMPRESSED_R11_EAC'),
    flip: { kind: 'parts', parts: ['eac'] },
    cpuDecoder: 'always',
    dds: false,
  },
  'eac-rg': {
    id: 'eac-rg',
    blockBytes: 16,
    gl: etc('COMPRESSED_RG11_EAC'),
    flip: { kind: 'parts', parts: ['eac', 'eac'] },
    cpuDecoder: 'always',
    dds: false,
  },
  bc7: {
    id: 'bc7',
    blockBytes: 16,
    gl: {
      extension: 'bptc',
      internalFormat: 'COMPRESSED_RGBA_BPTC_UNORM_EXT',
      extensionName: 'EXT_texture_compression_bptc',
      srgb: { extension: 'bptc', internalFormat: 'COMPRESSED_SRGB_ALPHA_BPTC_UNORM_EXT' },
    },
    flip: { kind: 'bc7-mode6' },
    cpuDecoder: 'bc7-mode6',
    gpuOnlyName: 'BC7 (EXT_texture_compression_bptc)',
    dds: true,
  },
  astc: {
    id: 'astc',
    blockBytes: 16,
    gl: {
      extension: 'astc',
      internalFormat: 'COMPRESSED_RGBA_ASTC_4x4_KHR',
      extensionName: 'WEBGL_compressed_texture_astc',
      srgb: { extension: 'astc', internalFormat: 'COMPRESSED_SRGB8_ALPHA8_ASTC_4x4_KHR' },
    },
    flip: { kind: 'none' },
    cpuDecoder: 'none',
    gpuOnlyName: 'ASTC 4×4 (WEBGL_compressed_texture_astc)',
    dds: false,
  },
};

/** Bytes of one 4×4 block, or of one texel for `rgba8`. */
export const BYTES_PER_BLOCK: Readonly<Record<Exclude<TextureFormat, 'rgba8'>, number>> = Object.fromEntries(
  Object.values(STORAGES)
    .filter((s) => s.id !== 'rgba8')
    .map((s) => [s.id, s.blockBytes]),
) as Record<Exclude<TextureFormat, 'rgba8'>, number>;

export function isBlockCompressed(format: TextureFormat): format is Exclude<TextureFormat, 'rgba8'> {
  return format !== 'rgba8';
}

/** Bytes of one mip level of the given size. */
export function levelByteLength(format: TextureFormat, width: number, height: number): number {
  if (!isBlockCompressed(format)) return width * height * 4;
  return blocksAcross(width) * blocksAcross(height) * STORAGES[format].blockBytes;
}

/** Sizes of the mip chain from (width, height) down to 1×1 (each side halves, rounding down). */
export function mipChainSizes(width: number, height: number): Array<[number, number]> {
  const sizes: Array<[number, number]> = [[width, height]];
  while (width > 1 || height > 1) {
    width = Math.max(1, width >> 1);
    height = Math.max(1, height >> 1);
    sizes.push([width, height]);
  }
  return sizes;
}
