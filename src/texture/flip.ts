/**
 * Vertical flips, without decoding.
 *
 * Image files (PNG, DDS) store the top row first; OpenGL puts the first row it is given at
 * v = 0, the *bottom* of texture space. Uploading a file as it is therefore turns the picture
 * upside down, and a normal map whose green means "up in the picture" would then light every
 * bump from the wrong side. The lesson flips every image on the way to the GPU, so that
 * v grows upwards in the picture, green = +v = the bitangent, as OpenGL-convention maps expect.
 *
 * Block-compressed data can be flipped without decoding: reverse the order of the block rows
 * and the order of the texel rows inside each block (each row's indices sit in their own bits).
 * That is exact only when the level's height is a multiple of 4 or below 4 (one block row);
 * `canFlipBlocks` says when. EAC (R11, RG11) flips the same way: its base, multiplier and table
 * hold for the whole block, and each texel has its own 3-bit index, stored column by column.
 * BC7 mode 6 (one subset, the only mode our encoder writes) flips too, with its ends swapped
 * when the anchor texel needs it (src/texture/codecs/bc7/bc7-mode6.ts, flipBC7Mode6Block; the page loads
 * that with its CPU decoders, src/texture/cpu-decoders.ts); `canFlipLevel` says whether a BC7
 * level is all mode 6.
 * ETC2 RGB, BC7's other modes and ASTC do not: their sub-blocks, partitions and planar gradients
 * are shapes of the block that turning it over would change. The lesson's ASTC files are encoded
 * from the picture turned over instead (bottom row first, KTXorientation "ru"), so they need no
 * flip (src/gl/texture.ts).
 */
import { isBC7Mode6Only } from './codecs/bc7/bc7-mode6';
import { blocksAcross } from './blocks';
import { STORAGES, type BlockPart, type TextureFormat } from './storage';

export function canFlipBlocks(height: number): boolean {
  return height < 4 || height % 4 === 0;
}

/** Whether this level can be turned over exactly: by flipLevelVertically, or for BC7 by cpu-decoders.ts's flipBC7Level. */
export function canFlipLevel(format: TextureFormat, height: number, data: Uint8Array): boolean {
  const { flip } = STORAGES[format];
  if (flip.kind === 'texels') return true;
  if (flip.kind === 'none') return false;
  if (flip.kind === 'bc7-mode6' && !isBC7Mode6Only(data)) return false;
  return canFlipBlocks(height);
}

/** Reverses rows 0..rows-1 of a BC1 colour block's indices (bytes 4–7, one byte per row). */
function flipColourRows(src: Uint8Array, s: number, dst: Uint8Array, d: number, rows: number): void {
  for (let i = 0; i < 4; i++) dst[d + i] = src[s + i];
  for (let r = 0; r < 4; r++) dst[d + 4 + r] = src[s + 4 + (r < rows ? rows - 1 - r : r)];
}

/** Reverses rows of a BC4-style block: two endpoints, then 4 rows of 12 bits (3 bits × 4 texels). */
function flipChannelRows(src: Uint8Array, s: number, dst: Uint8Array, d: number, rows: number): void {
  dst[d] = src[s];
  dst[d + 1] = src[s + 1];
  // 48 bits as two 24-bit halves, each holding two rows.
  const lo = src[s + 2] | (src[s + 3] << 8) | (src[s + 4] << 16);
  const hi = src[s + 5] | (src[s + 6] << 8) | (src[s + 7] << 16);
  const row = [lo & 0xfff, lo >>> 12, hi & 0xfff, hi >>> 12];
  const out = row.map((_, r) => row[r < rows ? rows - 1 - r : r]);
  const newLo = out[0] | (out[1] << 12);
  const newHi = out[2] | (out[3] << 12);
  dst[d + 2] = newLo & 255;
  dst[d + 3] = (newLo >>> 8) & 255;
  dst[d + 4] = (newLo >>> 16) & 255;
  dst[d + 5] = newHi & 255;
  dst[d + 6] = (newHi >>> 8) & 255;
  dst[d + 7] = (newHi >>> 16) & 255;
}

/**
 * Reverses rows of an EAC R11 block: byte 0 base, byte 1 multiplier and table, then 48 bits of
 * 3-bit indices, big-endian from bit 47 down, texel (x, y) at position 4x + y (column by column).
 */
function flipEACRows(src: Uint8Array, s: number, dst: Uint8Array, d: number, rows: number): void {
  dst[d] = src[s];
  dst[d + 1] = src[s + 1];
  let bits = 0; // 48 bits fit a double exactly
  for (let i = 2; i < 8; i++) bits = bits * 256 + src[s + i];
  const index = (texel: number) => Math.floor(bits / 2 ** (45 - 3 * texel)) % 8;
  let out = 0;
  for (let x = 0; x < 4; x++) {
    for (let y = 0; y < 4; y++) out = out * 8 + index(4 * x + (y < rows ? rows - 1 - y : y));
  }
  for (let i = 7; i >= 2; i--) {
    dst[d + i] = out % 256;
    out = Math.floor(out / 256);
  }
}

const FLIP_PART: Readonly<Record<BlockPart, typeof flipColourRows>> = {
  colour: flipColourRows,
  channel: flipChannelRows,
  eac: flipEACRows,
};

/** A copy of `height` rows of `stride` bytes each, last row first: an uncompressed level turned over. */
export function flipRows(data: Uint8Array, stride: number, height: number): Uint8Array {
  const out = new Uint8Array(data.byteLength);
  for (let y = 0; y < height; y++) out.set(data.subarray(y * stride, (y + 1) * stride), (height - 1 - y) * stride);
  return out;
}

/** Returns a vertically flipped copy of one level. Throws if the blocks cannot be flipped exactly. */
export function flipLevelVertically(format: TextureFormat, width: number, height: number, data: Uint8Array): Uint8Array {
  if (format === 'rgba8') return flipRows(data, width * 4, height);
  const out = new Uint8Array(data.byteLength);
  if (!canFlipBlocks(height)) {
    throw new RangeError(`A ${format} level ${height} texels high cannot be flipped block by block.`);
  }
  const { blockBytes, flip } = STORAGES[format];
  if (flip.kind !== 'parts') throw new RangeError(`${format} blocks cannot be turned over without decoding them.`);
  const bw = blocksAcross(width);
  const bh = blocksAcross(height);
  const rows = Math.min(4, height);
  const parts = flip.parts.map((part) => FLIP_PART[part]);
  for (let by = 0; by < bh; by++) {
    for (let bx = 0; bx < bw; bx++) {
      const s = (by * bw + bx) * blockBytes;
      const d = ((bh - 1 - by) * bw + bx) * blockBytes;
      for (let i = 0; i < parts.length; i++) parts[i](data, s + 8 * i, out, d + 8 * i, rows);
    }
  }
  return out;
}
