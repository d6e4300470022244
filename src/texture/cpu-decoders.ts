/**
 * What an upload may need beyond the page's first load: the CPU decoders (for a GPU without a
 * format's extension, and for ETC2 RGB, whose blocks cannot be turned over for GL) and the flip
 * of BC7 mode-6 blocks. src/scene/texture-cache.ts loads this module the first time an upload
 * needs it (src/gl/texture.ts, `needsCPUDecoders`); the DXT1 maps of the first frame never do.
 */
import { flipBC7Mode6Block } from './codecs/bc7/bc7-mode6';
import { blocksAcross } from './blocks';
import { canFlipBlocks } from './flip';

export { decodeToRGBA8 } from './decode';

/** A level of BC7 mode-6 blocks turned upside down for GL (src/texture/codecs/bc7/bc7-mode6.ts says why this is exact). */
export function flipBC7Level(width: number, height: number, data: Uint8Array): Uint8Array {
  if (!canFlipBlocks(height)) throw new RangeError(`A bc7 level ${height} texels high cannot be flipped block by block.`);
  const out = new Uint8Array(data.byteLength);
  const bw = blocksAcross(width),
    bh = blocksAcross(height);
  const rows = Math.min(4, height);
  for (let by = 0; by < bh; by++) {
    for (let bx = 0; bx < bw; bx++) flipBC7Mode6Block(data, (by * bw + bx) * 16, out, ((bh - 1 - by) * bw + bx) * 16, rows);
  }
  return out;
}
