/**
 * BC1 (DXT1): 4×4 texels in 8 bytes — two 565 endpoints and sixteen 2-bit indices.
 *
 * Block layout (little-endian): bytes 0–1 colour0, bytes 2–3 colour1, bytes 4–7 the indices,
 * texel i = y * 4 + x in bits 2i..2i+1. The order of the endpoints picks the mode:
 * - colour0 > colour1: four colours, c2 = (2·c0 + c1) / 3 and c3 = (c0 + 2·c1) / 3;
 * - colour0 ≤ colour1: three colours, c2 = (c0 + c1) / 2, and index 3 is black
 *   (transparent black in the RGBA variant).
 * The divisions truncate, as SwiftShader does; the D3D spec lets hardware differ by a few
 * levels here, so an encoder must not lean on the exact rounding.
 */
import { blocksAcross, forEachTexelInBlock } from '../../blocks';
import { unpack565 } from './rgb565';

export const BC1_BLOCK_BYTES = 8;

/**
 * Fills `out` with the four RGBA palette entries of a block (16 values).
 * Returns true in four-colour mode. BC3's colour half is always four-colour (`forceFourColour`).
 */
export function bc1Palette(colour0: number, colour1: number, out: Int32Array, options?: { forceFourColour?: boolean }): boolean {
  unpack565(colour0, out, 0);
  unpack565(colour1, out, 4);
  out[3] = out[7] = out[11] = out[15] = 255;
  const fourColour = colour0 > colour1 || options?.forceFourColour === true;
  for (let c = 0; c < 3; c++) {
    const a = out[c];
    const b = out[4 + c];
    if (fourColour) {
      out[8 + c] = Math.trunc((2 * a + b) / 3);
      out[12 + c] = Math.trunc((a + 2 * b) / 3);
    } else {
      out[8 + c] = (a + b) >> 1;
      out[12 + c] = 0;
    }
  }
  if (!fourColour) out[15] = 0;
  return fourColour;
}

/** Decodes a BC1 level to RGBA8. In three-colour mode index 3 decodes to transparent black. */
export function decodeBC1(data: Uint8Array, width: number, height: number): Uint8Array {
  const rgba = new Uint8Array(width * height * 4);
  const palette = new Int32Array(16);
  const bw = blocksAcross(width);
  const bh = blocksAcross(height);
  for (let by = 0; by < bh; by++) {
    for (let bx = 0; bx < bw; bx++) {
      const o = (by * bw + bx) * BC1_BLOCK_BYTES;
      bc1Palette(data[o] | (data[o + 1] << 8), data[o + 2] | (data[o + 3] << 8), palette);
      const bits = (data[o + 4] | (data[o + 5] << 8) | (data[o + 6] << 16) | (data[o + 7] << 24)) >>> 0;
      forEachTexelInBlock(width, height, bx, by, (texel, pixel) => {
        const p = ((bits >>> (2 * texel)) & 3) * 4;
        rgba.set(palette.subarray(p, p + 4), pixel * 4);
      });
    }
  }
  return rgba;
}
