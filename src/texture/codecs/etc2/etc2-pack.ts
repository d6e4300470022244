/**
 * The bits of an ETC2 RGB block (Khronos Data Format Specification 1.3, "ETC2 compressed texture
 * image formats"; the modes are summed up in etc2.ts).
 *
 * A block is one big-endian 64-bit number, handled here as two 32-bit words: the high word
 * (block bits 63..32) holds the colours, the tables or distance and the mode; the low word
 * (bits 31..0) the texels' 2-bit indices, column by column. This file lays out each mode's high
 * word from the codes its fit chose, and the index word from the indices.
 *
 * T, H and planar have no mode bits of their own: they are differential blocks whose base plus
 * delta overflows in red (T), green (H) or blue (planar). Each layout leaves a few bits unused
 * (the *_FREE lists), and stuffedWord sets some of them so that the overflow that names the mode
 * happens, and the others do not.
 */
import { etc2Mode, type ETC2Mode } from './etc2';

/** Unused bits (of the high word, 0..31 = block bits 32..63) of each mode. */
export const T_FREE = [31, 30, 29, 26];
export const H_FREE = [31, 23, 22, 21, 18];
export const PLANAR_FREE = [31, 23, 15, 14, 13, 10];

/** 2-bit indices (msb·2 + lsb, row-major texels) to the index word: texel (x, y) at bit 4x + y. */
export function indexWord(indices: Uint8Array): number {
  let lo = 0;
  for (let i = 0; i < 16; i++) {
    const bit = 4 * (i & 3) + (i >> 2);
    lo |= ((indices[i] >> 1) << (16 + bit)) | ((indices[i] & 1) << bit);
  }
  return lo >>> 0;
}

/** The block's eight bytes from its high and low words (unsigned), big-endian. */
export function writeBlockWords(out: Uint8Array, hi: number, lo: number): void {
  out[0] = hi >>> 24;
  out[1] = (hi >>> 16) & 255;
  out[2] = (hi >>> 8) & 255;
  out[3] = hi & 255;
  out[4] = lo >>> 24;
  out[5] = (lo >>> 16) & 255;
  out[6] = (lo >>> 8) & 255;
  out[7] = lo & 255;
}

/**
 * The high word `hi` with those of its unused bits (`free`) set that make the decoder read
 * `mode`, trying every combination in turn; −1 when none does.
 */
export function stuffedWord(hi: number, free: readonly number[], mode: ETC2Mode): number {
  for (let combo = 0; combo < 1 << free.length; combo++) {
    let word = hi;
    for (let k = 0; k < free.length; k++) if ((combo >> k) & 1) word |= 1 << free[k];
    if (etc2Mode(word >>> 0) === mode) return word >>> 0;
  }
  return -1;
}

/**
 * Individual (two 444 bases) or differential (a 555 base and the 333 delta to the second) high
 * word: the bases' codes, each sub-block's intensity table, and the flip bit.
 */
export function etc1HighWord(
  differential: boolean,
  flip: number,
  a: readonly number[],
  tableA: number,
  b: readonly number[],
  tableB: number,
): number {
  let hi: number;
  if (differential) {
    const d = [0, 1, 2].map((c) => (b[c] - a[c]) & 7);
    hi = (a[0] << 27) | (d[0] << 24) | (a[1] << 19) | (d[1] << 16) | (a[2] << 11) | (d[2] << 8) | 2;
  } else {
    hi = (a[0] << 28) | (b[0] << 24) | (a[1] << 20) | (b[1] << 16) | (a[2] << 12) | (b[2] << 8);
  }
  hi |= (tableA << 5) | (tableB << 2) | flip;
  return hi >>> 0;
}

/** Planar's high word, its free bits clear: O's 676 code, and H's red. */
export function planarHighWord(codes: Int32Array): number {
  const [ro, go, bo, rh] = codes;
  const hi =
    (ro << 25) |
    ((go >> 6) << 24) |
    ((go & 63) << 17) |
    ((bo >> 5) << 16) |
    (((bo >> 3) & 3) << 11) |
    ((bo & 7) << 7) |
    ((rh >> 1) << 2) |
    2 |
    (rh & 1);
  return hi >>> 0;
}

/** Planar's low word (it has no indices): the rest of H, and V. */
export function planarLowWord(codes: Int32Array): number {
  const [, , , , gh, bh, rv, gv, bv] = codes;
  const lo = (gh << 25) | (bh << 19) | (rv << 13) | (gv << 6) | bv;
  return lo >>> 0;
}

/** T's high word, its free bits clear: colours A and B (444) and the 3-bit distance index d. */
export function tHighWord(a: readonly number[], b: readonly number[], d: number): number {
  const hi =
    ((a[0] >> 2) << 27) |
    ((a[0] & 3) << 24) |
    (a[1] << 20) |
    (a[2] << 16) |
    (b[0] << 12) |
    (b[1] << 8) |
    (b[2] << 4) |
    ((d >> 1) << 2) |
    2 |
    (d & 1);
  return hi >>> 0;
}

/** H's high word, its free bits clear: A and B (444) in the order that gives d's lowest bit, and d's two others. */
export function hHighWord(a: readonly number[], b: readonly number[], d: number): number {
  const hi =
    (a[0] << 27) |
    ((a[1] >> 1) << 24) |
    ((a[1] & 1) << 20) |
    ((a[2] >> 3) << 19) |
    ((a[2] & 7) << 15) |
    (b[0] << 11) |
    (b[1] << 7) |
    (b[2] << 3) |
    ((d >> 2) << 2) |
    2 |
    ((d >> 1) & 1);
  return hi >>> 0;
}
