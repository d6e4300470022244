/**
 * The .astc file ARM's astcenc reads and writes: a 16-byte header, then the blocks of one image,
 * row by row, top row first (ARM astc-encoder, Docs/FileFormat.md):
 * bytes 0–3 the magic 0x5CA1AB13 (little-endian), 4–6 the block's x, y, z size in texels,
 * 7–9, 10–12 and 13–15 the image's x, y and z size as 24-bit little-endian numbers.
 * The lesson reads 2D, 4×4 blocks (16 bytes each), one mip level: the format astcenc makes with
 * `-cl in.png out.astc 4x4 -medium`.
 */
import { asIs, PhrasedError } from '../../i18n/phrase';
import type { DDSImage } from './dds';
import { levelByteLength } from '../storage';

/** An .astc file the lesson does not read; its phrase says what is wrong in the page's language (src/i18n/strings/files.ts), its message in English. */
export class ASTCFileError extends PhrasedError {
  override readonly name = 'ASTCFileError';
}

export const ASTC_MAGIC = 0x5ca1ab13;
const MAX_SIDE = 16384;

export function isASTCFile(bytes: Uint8Array): boolean {
  return bytes.byteLength >= 4 && bytes[0] === 0x13 && bytes[1] === 0xab && bytes[2] === 0xa1 && bytes[3] === 0x5c;
}

export function readASTCFile(bytes: Uint8Array): DDSImage {
  if (!isASTCFile(bytes)) throw new ASTCFileError({ key: 'file.astc.magic' });
  if (bytes.byteLength < 16) throw new ASTCFileError({ key: 'file.astc.short', vars: { bytes: bytes.byteLength } });
  const [bx, by, bz] = [bytes[4], bytes[5], bytes[6]];
  const side = (o: number) => bytes[o] | (bytes[o + 1] << 8) | (bytes[o + 2] << 16);
  const [width, height, depth] = [side(7), side(10), side(13)];
  if (bx !== 4 || by !== 4 || bz !== 1)
    throw new ASTCFileError({ key: 'file.astc.blocks', vars: { blocks: `${bx}×${by}${bz > 1 ? `×${bz}` : ''}` } });
  if (depth !== 1) throw new ASTCFileError({ key: 'file.astc.slices', vars: { slices: depth } });
  if (width < 1 || height < 1 || width > MAX_SIDE || height > MAX_SIDE)
    throw new ASTCFileError({ key: 'file.astc.size', vars: { width, height, max: MAX_SIDE } });
  const length = levelByteLength('astc', width, height);
  if (bytes.byteLength < 16 + length)
    throw new ASTCFileError({ key: 'file.astc.truncated', vars: { width, height, needed: 16 + length, bytes: bytes.byteLength } });
  return { format: 'astc', width, height, srgb: false, levels: [{ width, height, data: bytes.subarray(16, 16 + length) }] };
}

/** Writes level 0 of an ASTC 4×4 image as an .astc file (the container holds no mips). */
export function writeASTCFile(image: DDSImage): Uint8Array {
  if (image.format !== 'astc') throw new ASTCFileError(asIs(`An .astc file holds ASTC blocks, not ${image.format}.`)); // a programmer's slip
  const level = image.levels[0];
  const out = new Uint8Array(16 + level.data.byteLength);
  out.set([0x13, 0xab, 0xa1, 0x5c, 4, 4, 1]);
  const put = (o: number, v: number) => {
    out[o] = v & 255;
    out[o + 1] = (v >> 8) & 255;
    out[o + 2] = (v >> 16) & 255;
  };
  put(7, level.width);
  put(10, level.height);
  put(13, 1);
  out.set(level.data, 16);
  return out;
}
