/**
 * EAC R11 and RG11 (COMPRESSED_R11_EAC, COMPRESSED_RG11_EAC), unsigned: the phones' BC4 and BC5.
 *
 * Source: Khronos Data Format Specification 1.3, "EAC compressed texture image formats"
 * (OpenGL ES 3.0, Appendix C.1, R11 EAC). One channel in 8 bytes, big-endian: bits 63..56 the
 * base codeword, 55..52 the multiplier, 51..48 the modifier table, then sixteen 3-bit indices
 * from bit 47 down, texel by texel *column by column* (a = (0,0), b = (0,1), …).
 * The 11-bit value is clamp(base·8 + 4 + modifier·multiplier·8, 0, 2047), and for multiplier 0
 * clamp(base·8 + 4 + modifier, 0, 2047). GL samples it as value / 2047.
 *
 * RG11 is two such blocks, red then green, 16 bytes. Unlike BC4/BC5's 8-bit palette ends, the
 * result has 11 bits: a normal's x and y come back to about 0.03° rather than 0.2°.
 */
import { blocksAcross, forEachTexelInBlock } from '../../blocks';

export const EAC_R11_BLOCK_BYTES = 8;
export const EAC_RG11_BLOCK_BYTES = 16;

/** The 16 modifier tables, indices 0..7 (Data Format Specification, table "Intensity modifier sets for EAC"). */
export const EAC_MODIFIERS: ReadonlyArray<readonly number[]> = [
  [-3, -6, -9, -15, 2, 5, 8, 14],
  [-3, -7, -10, -13, 2, 6, 9, 12],
  [-2, -5, -8, -13, 1, 4, 7, 12],
  [-2, -4, -6, -13, 1, 3, 5, 12],
  [-3, -6, -8, -12, 2, 5, 7, 11],
  [-3, -7, -9, -11, 2, 6, 8, 10],
  [-4, -7, -8, -11, 3, 6, 7, 10],
  [-3, -5, -8, -11, 2, 4, 7, 10],
  [-2, -6, -8, -10, 1, 5, 7, 9],
  [-2, -5, -8, -10, 1, 4, 7, 9],
  [-2, -4, -8, -10, 1, 3, 7, 9],
  [-2, -5, -7, -10, 1, 4, 6, 9],
  [-3, -4, -7, -10, 2, 3, 6, 9],
  [-1, -2, -3, -10, 0, 1, 2, 9],
  [-4, -6, -8, -9, 3, 5, 7, 8],
  [-3, -5, -7, -9, 2, 4, 6, 8],
];

/** The 11-bit value of one texel: base codeword, multiplier, table, 3-bit index. */
export function eacValue(base: number, multiplier: number, table: number, index: number): number {
  const modifier = EAC_MODIFIERS[table][index];
  const v = base * 8 + 4 + (multiplier === 0 ? modifier : modifier * multiplier * 8);
  return v < 0 ? 0 : v > 2047 ? 2047 : v;
}

/**
 * Decodes the R11 block at data[offset] into out[0..15] (11-bit values, row-major: texel
 * y·4 + x, written at out[outOffset + texel·stride]).
 */
export function decodeEACBlock(data: Uint8Array, offset: number, out: Uint16Array | Int32Array, outOffset = 0, stride = 1): void {
  const base = data[offset];
  const multiplier = data[offset + 1] >> 4;
  const table = data[offset + 1] & 15;
  // 48 index bits as two 24-bit halves (JavaScript bit operations are 32-bit).
  const high = (data[offset + 2] << 16) | (data[offset + 3] << 8) | data[offset + 4];
  const low = (data[offset + 5] << 16) | (data[offset + 6] << 8) | data[offset + 7];
  for (let k = 0; k < 16; k++) {
    // k-th index from the top: texel (x, y) = (k >> 2, k & 3).
    const index = k < 8 ? (high >> (21 - 3 * k)) & 7 : (low >> (21 - 3 * (k - 8))) & 7;
    const texel = (k & 3) * 4 + (k >> 2);
    out[outOffset + texel * stride] = eacValue(base, multiplier, table, index);
  }
}

/**
 * Decodes an R11 (channels 1) or RG11 (channels 2) level to 11-bit values, `channels` per
 * texel, row-major: the precision the GPU samples with.
 */
export function decodeEAC11(data: Uint8Array, width: number, height: number, channels: 1 | 2): Uint16Array {
  const values = new Uint16Array(width * height * channels);
  const block = new Uint16Array(32);
  const bw = blocksAcross(width);
  const bh = blocksAcross(height);
  const blockBytes = 8 * channels;
  for (let by = 0; by < bh; by++) {
    for (let bx = 0; bx < bw; bx++) {
      const offset = (by * bw + bx) * blockBytes;
      for (let c = 0; c < channels; c++) decodeEACBlock(data, offset + 8 * c, block, c, channels);
      forEachTexelInBlock(width, height, bx, by, (texel, pixel) => {
        for (let c = 0; c < channels; c++) values[pixel * channels + c] = block[texel * channels + c];
      });
    }
  }
  return values;
}

/** An 11-bit value to 8 bits, rounding: what an RGBA8 copy of the texture can hold. */
export const eac11To8 = (v: number) => Math.round((v * 255) / 2047);

/** R11 → RGBA8 with the channel in red (green, blue 0, alpha 255), as GL samples R formats. */
export function decodeEACR11(data: Uint8Array, width: number, height: number): Uint8Array {
  const values = decodeEAC11(data, width, height, 1);
  const rgba = new Uint8Array(width * height * 4);
  for (let i = 0; i < width * height; i++) {
    rgba[4 * i] = eac11To8(values[i]);
    rgba[4 * i + 3] = 255;
  }
  return rgba;
}

/** RG11 → RGBA8 with the channels in red and green (blue 0, alpha 255). Loses the 3 low bits. */
export function decodeEACRG11(data: Uint8Array, width: number, height: number): Uint8Array {
  const values = decodeEAC11(data, width, height, 2);
  const rgba = new Uint8Array(width * height * 4);
  for (let i = 0; i < width * height; i++) {
    rgba[4 * i] = eac11To8(values[2 * i]);
    rgba[4 * i + 1] = eac11To8(values[2 * i + 1]);
    rgba[4 * i + 3] = 255;
  }
  return rgba;
}
