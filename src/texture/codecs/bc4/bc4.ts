/**
 * The one-channel block of BC4, also the alpha half of BC3 and each half of BC5.
 *
 * 8 bytes: two 8-bit endpoints, then sixteen 3-bit indices (texel i in bits 3i of the 48-bit
 * little-endian number in bytes 2–7). e0 > e1: eight values, e0, e1 and six steps between;
 * otherwise six values, four steps between, then 0 and 255.
 * Divisions truncate, as SwiftShader's decoder does.
 */
import { blocksAcross, forEachTexelInBlock } from '../../blocks';
import { bc1Palette } from '../bc1/bc1';

/** Fills `out` (8 values) with the palette of a channel block at data[offset]. */
export function channelPalette(data: Uint8Array, offset: number, out: Int32Array): void {
  const e0 = data[offset];
  const e1 = data[offset + 1];
  out[0] = e0;
  out[1] = e1;
  if (e0 > e1) {
    for (let i = 2; i < 8; i++) out[i] = Math.trunc(((8 - i) * e0 + (i - 1) * e1) / 7);
  } else {
    for (let i = 2; i < 6; i++) out[i] = Math.trunc(((6 - i) * e0 + (i - 1) * e1) / 5);
    out[6] = 0;
    out[7] = 255;
  }
}

/** 3-bit index of texel `texel` in the channel block at data[offset]. */
export function channelIndex(data: Uint8Array, offset: number, texel: number): number {
  const bit = 3 * texel;
  const byte = offset + 2 + (bit >> 3);
  const pair = data[byte] | ((data[byte + 1] ?? 0) << 8);
  return (pair >> (bit & 7)) & 7;
}

type Writer = (rgba: Uint8Array, pixel: number, data: Uint8Array, offset: number, texel: number, palettes: Int32Array[]) => void;

function decodeBlocks(
  data: Uint8Array,
  width: number,
  height: number,
  blockBytes: number,
  prepare: (offset: number, palettes: Int32Array[]) => void,
  write: Writer,
  fill: readonly number[],
): Uint8Array {
  const rgba = new Uint8Array(width * height * 4);
  for (let i = 0; i < rgba.length; i += 4) rgba.set(fill, i);
  const palettes = [new Int32Array(16), new Int32Array(8), new Int32Array(8)];
  const bw = blocksAcross(width);
  const bh = blocksAcross(height);
  for (let by = 0; by < bh; by++) {
    for (let bx = 0; bx < bw; bx++) {
      const offset = (by * bw + bx) * blockBytes;
      prepare(offset, palettes);
      forEachTexelInBlock(width, height, bx, by, (texel, pixel) => write(rgba, pixel * 4, data, offset, texel, palettes));
    }
  }
  return rgba;
}

/** BC4 → RGBA8 with the channel in red (green and blue 0, alpha 255), as GL samples RED formats. */
export function decodeBC4(data: Uint8Array, width: number, height: number): Uint8Array {
  return decodeBlocks(
    data,
    width,
    height,
    8,
    (offset, [, red]) => channelPalette(data, offset, red),
    (rgba, p, d, offset, texel, [, red]) => {
      rgba[p] = red[channelIndex(d, offset, texel)];
    },
    [0, 0, 0, 255],
  );
}

/** BC5 → RGBA8 with the two channels in red and green (blue 0, alpha 255). */
export function decodeBC5(data: Uint8Array, width: number, height: number): Uint8Array {
  return decodeBlocks(
    data,
    width,
    height,
    16,
    (offset, [, red, green]) => {
      channelPalette(data, offset, red);
      channelPalette(data, offset + 8, green);
    },
    (rgba, p, d, offset, texel, [, red, green]) => {
      rgba[p] = red[channelIndex(d, offset, texel)];
      rgba[p + 1] = green[channelIndex(d, offset + 8, texel)];
    },
    [0, 0, 0, 255],
  );
}

/** BC3 → RGBA8: alpha from the channel block, colour from a BC1 block always in four-colour mode. */
export function decodeBC3(data: Uint8Array, width: number, height: number): Uint8Array {
  return decodeBlocks(
    data,
    width,
    height,
    16,
    (offset, [colour, alpha]) => {
      channelPalette(data, offset, alpha);
      const c0 = data[offset + 8] | (data[offset + 9] << 8);
      const c1 = data[offset + 10] | (data[offset + 11] << 8);
      bc1Palette(c0, c1, colour, { forceFourColour: true });
    },
    (rgba, p, d, offset, texel, [colour, alpha]) => {
      const index = (d[offset + 12 + (texel >> 2)] >> (2 * (texel & 3))) & 3;
      rgba[p] = colour[4 * index];
      rgba[p + 1] = colour[4 * index + 1];
      rgba[p + 2] = colour[4 * index + 2];
      rgba[p + 3] = alpha[channelIndex(d, offset, texel)];
    },
    [0, 0, 0, 255],
  );
}
