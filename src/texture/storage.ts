/**
 * The texture formats the lesson stores normal maps in, and what each costs.
 *
 * - `bc1`   DXT1: RGB in 4 bits per texel. The course's format.
 * - `bc3`   DXT5: BC1 colour plus a separately coded alpha, 8 bits per texel. For normals,
 *           "DXT5nm" puts x in alpha and y in green, the two best-coded channels.
 * - `bc4`   one channel, 4 bits per texel (RGTC1).
 * - `bc5`   two channels, each coded like BC4 alpha, 8 bits per texel (RGTC2 / ATI2):
 *           x and y of a normal, z rebuilt.
 * - `rgba8` uncompressed, 32 bits per texel: the truth the others are measured against.
 * - `etc2-rgb` ETC2 RGB, 4 bits per texel: the phones' DXT1 (OpenGL ES 3.0, WebGL's
 *           WEBGL_compressed_texture_etc).
 * - `eac-r11`  EAC R11, one 11-bit channel, 4 bits per texel: the phones' BC4.
 * - `eac-rg11` EAC RG11, two R11 blocks, 8 bits per texel: the phones' BC5.
 * - `bc7`   BPTC, 8 bits per texel; read from other tools' files, no CPU decoder here.
 * - `astc-4x4` ASTC LDR with 4×4 blocks, 8 bits per texel; read from other tools' files
 *           (ARM's astcenc), no CPU decoder here.
 */
import { blocksAcross } from './blocks';

export type TextureFormat = 'bc1' | 'bc3' | 'bc4' | 'bc5' | 'rgba8' | 'etc2-rgb' | 'eac-r11' | 'eac-rg11' | 'bc7' | 'astc-4x4';

/** Bytes of one 4×4 block, or of one texel for `rgba8`. */
export const BYTES_PER_BLOCK: Record<Exclude<TextureFormat, 'rgba8'>, number> = {
  bc1: 8,
  bc3: 16,
  bc4: 8,
  bc5: 16,
  'etc2-rgb': 8,
  'eac-r11': 8,
  'eac-rg11': 16,
  bc7: 16,
  'astc-4x4': 16,
};

export function isBlockCompressed(format: TextureFormat): format is Exclude<TextureFormat, 'rgba8'> {
  return format !== 'rgba8';
}

/** Bytes of one mip level of the given size. */
export function levelByteLength(format: TextureFormat, width: number, height: number): number {
  if (!isBlockCompressed(format)) return width * height * 4;
  return blocksAcross(width) * blocksAcross(height) * BYTES_PER_BLOCK[format];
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
