/**
 * The uncompressed pixel formats of a DDS file, read by their bit masks (DDS_PIXELFORMAT's
 * dwFlags, dwRGBBitCount and the four masks): which bits of a texel are red, green, blue and
 * alpha, checked before anything is read, and a level converted to RGBA8. Also the error every
 * part of the DDS reader throws. Reference: Microsoft's "Programming Guide for DDS".
 */
import { PhrasedError } from '../../i18n/phrase';

/** A DDS file the lesson does not read; its phrase says what is wrong in the page's language (src/i18n/strings/files.ts), its message in English. */
export class DDSError extends PhrasedError {
  override readonly name = 'DDSError';
}

/** DDS_PIXELFORMAT's dwFlags. */
export const DDPF_ALPHAPIXELS = 0x1,
  DDPF_ALPHA = 0x2,
  DDPF_FOURCC = 0x4,
  DDPF_RGB = 0x40,
  DDPF_YUV = 0x200,
  DDPF_LUMINANCE = 0x20000;

/** An uncompressed layout: per channel R, G, B, A its shift and bit width (width 0: absent). */
export interface MaskLayout {
  bytesPerTexel: number;
  shifts: number[];
  widths: number[];
  luminance: boolean;
  /** Exactly RGBA8 in byte order: the level can be handed out as a view. */
  identity: boolean;
}

/** Validates the bit masks of an uncompressed pixel format. Throws DDSError naming what is wrong. */
export function readMaskLayout(flags: number, bitCount: number, masks: number[]): MaskLayout {
  if (![8, 16, 24, 32].includes(bitCount)) {
    throw new DDSError({ key: 'file.dds.bitCount', vars: { bits: bitCount } });
  }
  const luminance = (flags & DDPF_LUMINANCE) !== 0;
  const hasColour = (flags & (DDPF_RGB | DDPF_LUMINANCE)) !== 0;
  const hasAlpha = (flags & (DDPF_ALPHAPIXELS | DDPF_ALPHA)) !== 0;
  const use = [hasColour, hasColour && !luminance, hasColour && !luminance, hasAlpha];
  const limit = bitCount === 32 ? 0xffffffff : 2 ** bitCount - 1;
  const shifts: number[] = [],
    widths: number[] = [];
  let seen = 0;
  for (let c = 0; c < 4; c++) {
    const mask = use[c] ? masks[c] >>> 0 : 0;
    if (mask === 0) {
      if (use[c] && c < 3) throw new DDSError({ key: 'file.dds.emptyMask', vars: { channel: 'RGB'[c] } });
      shifts.push(0);
      widths.push(0);
      continue;
    }
    if (mask > limit) throw new DDSError({ key: 'file.dds.maskTooWide', vars: { mask: mask.toString(16), bits: bitCount } });
    let shift = 0;
    while (((mask >>> shift) & 1) === 0) shift++;
    let width = 0;
    while (shift + width < 32 && ((mask >>> (shift + width)) & 1) === 1) width++;
    if (shift + width < 32 && mask >>> (shift + width) !== 0)
      throw new DDSError({ key: 'file.dds.maskRuns', vars: { mask: mask.toString(16) } });
    if ((seen & mask) !== 0) throw new DDSError({ key: 'file.dds.masksOverlap' });
    seen |= mask;
    shifts.push(shift);
    widths.push(width);
  }
  const identity = bitCount === 32 && !luminance && widths.every((w, c) => w === 8 && shifts[c] === 8 * c);
  return { bytesPerTexel: bitCount / 8, shifts, widths, luminance, identity };
}

/** Converts a level of masked texels (little-endian words) to RGBA8. Absent alpha reads 255. */
export function unpackMasked(source: Uint8Array, layout: MaskLayout): Uint8Array {
  const { bytesPerTexel: size, shifts, widths, luminance } = layout;
  const texels = source.byteLength / size;
  const rgba = new Uint8Array(texels * 4);
  const scale = widths.map((w) => (w === 0 ? 0 : 255 / (2 ** w - 1)));
  for (let i = 0; i < texels; i++) {
    const o = i * size;
    let word = source[o];
    if (size > 1) word += source[o + 1] * 256;
    if (size > 2) word += source[o + 2] * 65536;
    if (size > 3) word += source[o + 3] * 16777216;
    for (let c = 0; c < 4; c++) {
      const value = widths[c] === 0 ? (c === 3 ? 255 : 0) : Math.round((Math.floor(word / 2 ** shifts[c]) % 2 ** widths[c]) * scale[c]);
      rgba[4 * i + c] = value;
    }
    if (luminance) rgba[4 * i + 1] = rgba[4 * i + 2] = rgba[4 * i];
  }
  return rgba;
}
