/**
 * Shared plumbing of the 4×4 block formats (BC1, BC3, BC4, BC5): block counts, byte sizes and
 * moving texels between an RGBA8 image and a 16-texel block.
 *
 * Images are RGBA8, row-major, first row first. Blocks that hang over the right or bottom edge
 * (a 2×2 mip level, a 6-pixel-wide image) repeat the last row and column, so the padding never
 * pulls the encoder away from the texels that are really there.
 */

/** Blocks along one axis: ceil(size / 4), at least 1. */
export function blocksAcross(size: number): number {
  return Math.max(1, Math.ceil(size / 4));
}

/**
 * Copies the 4×4 block at block (bx, by) into `out` as 16 × `channels` floats (texel-major),
 * taking `channels` bytes starting at channel `first` of each RGBA texel.
 */
export function readBlock(
  rgba: Uint8Array,
  width: number,
  height: number,
  bx: number,
  by: number,
  out: Float32Array,
  first = 0,
  channels = 3,
): void {
  for (let y = 0; y < 4; y++) {
    const sy = Math.min(by * 4 + y, height - 1);
    for (let x = 0; x < 4; x++) {
      const sx = Math.min(bx * 4 + x, width - 1);
      const src = (sy * width + sx) * 4 + first;
      const dst = (y * 4 + x) * channels;
      for (let c = 0; c < channels; c++) out[dst + c] = rgba[src + c];
    }
  }
}

/** Visits each texel of block (bx, by) that lies inside the image, with its index 0..15. */
export function forEachTexelInBlock(
  width: number,
  height: number,
  bx: number,
  by: number,
  visit: (texel: number, pixelIndex: number) => void,
): void {
  for (let y = 0; y < 4; y++) {
    const py = by * 4 + y;
    if (py >= height) break;
    for (let x = 0; x < 4; x++) {
      const px = bx * 4 + x;
      if (px >= width) break;
      visit(y * 4 + x, py * width + px);
    }
  }
}

/**
 * Copies the unit normals of block (bx, by) of a width × height × 3 field into `out` (48
 * floats), repeating the last row and column as readBlock does.
 */
export function readNormalBlock(normals: Float32Array, width: number, height: number, bx: number, by: number, out: Float32Array): void {
  for (let y = 0; y < 4; y++) {
    const sy = Math.min(by * 4 + y, height - 1);
    for (let x = 0; x < 4; x++) {
      const src = 3 * (sy * width + Math.min(bx * 4 + x, width - 1));
      const dst = 3 * (y * 4 + x);
      out[dst] = normals[src];
      out[dst + 1] = normals[src + 1];
      out[dst + 2] = normals[src + 2];
    }
  }
}

/**
 * The unit normal an 8-bit texel stands for, as the shader reads it: ×2−1, then normalise, or
 * (`xy`) rebuild z = sqrt(max(0, 1 − x² − y²)) first. A texel with no direction gives +z.
 */
export function unpackNormal(r: number, g: number, b: number, xy: boolean, out: Float64Array, o: number): void {
  const x = (r / 255) * 2 - 1;
  const y = (g / 255) * 2 - 1;
  const z = xy ? Math.sqrt(Math.max(0, 1 - x * x - y * y)) : (b / 255) * 2 - 1;
  const length = Math.sqrt(x * x + y * y + z * z);
  if (length > 1e-9) {
    out[o] = x / length;
    out[o + 1] = y / length;
    out[o + 2] = z / length;
  } else {
    out[o] = 0;
    out[o + 1] = 0;
    out[o + 2] = 1;
  }
}
