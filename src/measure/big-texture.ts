/**
 * A big texture for timing a format, made from the map the lesson already has: the map tiled
 * `factor` × `factor` times, each mip level the same tiling of the map's level. Pure.
 *
 * Why tiling is exact: a mip level of a periodic image whose period is a multiple of 2 is the
 * same tiling of the smaller image's mip level (each 2×2 average falls inside one tile), so a
 * 2048² chain made from a 512² map's chain is what a 2048² map of that repeating pattern would
 * have. Block-compressed levels tile block by block (a 4×4 block never straddles two tiles once a
 * tile is at least 4 texels wide), so nothing is encoded again and every format times the bytes
 * its own encoder made. Levels whose tile is under 4 texels are left out: the chain stops at
 * 4 × factor texels (16² for a factor of 4), which a timing never samples (see fragment-bench.ts).
 */
import type { DDSImage, DDSLevel } from '../texture/containers/dds';
import { BYTES_PER_BLOCK, isBlockCompressed, type TextureFormat } from '../texture/storage';

/** Bytes of one tiling unit (a 4×4 block, or an RGBA8 texel) and its side in texels. */
function unitOf(format: TextureFormat): { bytes: number; side: number } {
  return isBlockCompressed(format) ? { bytes: BYTES_PER_BLOCK[format], side: 4 } : { bytes: 4, side: 1 };
}

/** One level tiled `factor` × `factor` times: rows of units (blocks, or texels) copied across and down. */
export function tileLevel(format: TextureFormat, level: DDSLevel, factor: number): DDSLevel {
  const { bytes, side } = unitOf(format);
  if (level.width % side || level.height % side)
    throw new RangeError(`A ${level.width}×${level.height} level of ${format} does not tile in whole blocks.`);
  const across = level.width / side,
    down = level.height / side;
  const row = across * bytes;
  const data = new Uint8Array(row * factor * down * factor);
  for (let y = 0; y < down * factor; y++) {
    const source = level.data.subarray((y % down) * row, ((y % down) + 1) * row);
    for (let x = 0; x < factor; x++) data.set(source, (y * factor + x) * row);
  }
  return { width: level.width * factor, height: level.height * factor, data };
}

/**
 * The image tiled `factor` × `factor` times: level 0 and every level after it down to the last
 * whose sides are whole blocks (4 texels; RGBA8 stops there too, so every format has the same chain).
 */
export function tileImage(image: DDSImage, factor: number): DDSImage {
  const levels: DDSLevel[] = [];
  for (const level of image.levels) {
    if (level.width < 4 || level.height < 4 || level.width % 4 || level.height % 4) break;
    levels.push(tileLevel(image.format, level, factor));
  }
  if (!levels.length) throw new RangeError(`A ${image.width}×${image.height} ${image.format} image cannot be tiled in whole blocks.`);
  return { format: image.format, width: levels[0].width, height: levels[0].height, levels, srgb: image.srgb };
}
