/**
 * Quantising colours to ETC2's codes and back.
 *
 * ETC2 stores colour channels in 4, 5, 6 or 7 bits (444 and 555 bases, 676 planar corners) and
 * the decoder widens a code to 8 bits by bit replication: the code's top bits repeat in the new
 * low bits, so 0 stays 0 and the largest code becomes 255 (Khronos Data Format Specification
 * 1.3, "ETC2 compressed texture image formats"). extend4 is ×17 because 4-bit replication is
 * q << 4 | q. These are the decoder's own formulas (etc2.ts), so a code the encoder chooses
 * means to it what it means to the GPU.
 *
 * The other way, the nearest code to an 8-bit value, is a table per bit count: 256 entries, each
 * the code whose widened value is closest (the smaller code on a tie).
 */

export const clamp255 = (v: number) => (v < 0 ? 0 : v > 255 ? 255 : v);
export const extend4 = (v: number) => v * 17;
export const extend5 = (v: number) => (v << 3) | (v >> 2);
export const extend6 = (v: number) => (v << 2) | (v >> 4);
export const extend7 = (v: number) => (v << 1) | (v >> 6);

/** For each 8-bit value, the `bits`-bit code whose widened value is nearest. */
function nearestCodes(bits: number, extend: (q: number) => number): Uint8Array {
  const table = new Uint8Array(256);
  for (let v = 0; v < 256; v++) {
    let best = 0;
    for (let q = 1; q < 1 << bits; q++) if (Math.abs(extend(q) - v) < Math.abs(extend(best) - v)) best = q;
    table[v] = best;
  }
  return table;
}

export const NEAREST4 = nearestCodes(4, extend4);
export const NEAREST5 = nearestCodes(5, extend5);
export const NEAREST6 = nearestCodes(6, extend6);
export const NEAREST7 = nearestCodes(7, extend7);

/** The nearest code to a real channel value (rounded, clamped to 0..255 first) by its table. */
export const quantise = (table: Uint8Array, v: number) => table[clamp255(Math.round(v))];
