/**
 * ETC2 RGBA8 (COMPRESSED_RGBA8_ETC2_EAC) decoded on the CPU: each 16-byte block is an 8-bit EAC
 * alpha block, then an ETC2 RGB block (etc2.ts).
 *
 * Source: Khronos Data Format Specification 1.3, "ETC2 RGBA8" (OpenGL ES 3.0, Appendix C.1,
 * "Format COMPRESSED_RGBA8_ETC2_EAC"). The alpha block is laid out as R11 EAC's (eac.ts: base
 * codeword, multiplier, modifier table, sixteen 3-bit indices column by column) but stays at 8
 * bits: alpha = clamp(base + modifier · multiplier, 0, 255).
 */
import { blocksAcross, forEachTexelInBlock } from '../../blocks';
import { EAC_MODIFIERS } from '../eac/eac';
import { decodeETC2Block } from './etc2';

export const ETC2_RGBA_BLOCK_BYTES = 16;

/** Decodes the 8-bit alpha block at data[offset] into out[0..15], row-major (texel y·4 + x). */
export function decodeETC2AlphaBlock(data: Uint8Array, offset: number, out: Uint8Array): void {
  const base = data[offset];
  const multiplier = data[offset + 1] >> 4;
  const modifiers = EAC_MODIFIERS[data[offset + 1] & 15];
  const high = (data[offset + 2] << 16) | (data[offset + 3] << 8) | data[offset + 4];
  const low = (data[offset + 5] << 16) | (data[offset + 6] << 8) | data[offset + 7];
  for (let k = 0; k < 16; k++) {
    const index = k < 8 ? (high >> (21 - 3 * k)) & 7 : (low >> (21 - 3 * (k - 8))) & 7;
    const value = base + modifiers[index] * multiplier;
    out[(k & 3) * 4 + (k >> 2)] = value < 0 ? 0 : value > 255 ? 255 : value;
  }
}

/** Decodes an ETC2 RGBA8 level to RGBA8. */
export function decodeETC2RGBA(data: Uint8Array, width: number, height: number): Uint8Array {
  const rgba = new Uint8Array(width * height * 4);
  const colour = new Uint8Array(48);
  const alpha = new Uint8Array(16);
  const bw = blocksAcross(width);
  const bh = blocksAcross(height);
  for (let by = 0; by < bh; by++) {
    for (let bx = 0; bx < bw; bx++) {
      const offset = (by * bw + bx) * ETC2_RGBA_BLOCK_BYTES;
      decodeETC2AlphaBlock(data, offset, alpha);
      decodeETC2Block(data, offset + 8, colour);
      forEachTexelInBlock(width, height, bx, by, (texel, pixel) => {
        rgba[4 * pixel] = colour[3 * texel];
        rgba[4 * pixel + 1] = colour[3 * texel + 1];
        rgba[4 * pixel + 2] = colour[3 * texel + 2];
        rgba[4 * pixel + 3] = alpha[texel];
      });
    }
  }
  return rgba;
}
