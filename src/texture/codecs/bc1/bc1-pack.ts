/**
 * Packing a BC1 block: the nearest 565 code to a colour, the endpoint pair that makes a solid
 * colour, and the block's eight bytes (colour0, colour1 little-endian, then 2-bit indices, texel
 * 0 in the lowest bits).
 */
import { EXPAND5, EXPAND6, NEAREST5 as NEAREST5_, NEAREST6 as NEAREST6_ } from './rgb565';

// Module-local handles on the 565 tables: a bundler's (or tsx's) live import bindings can cost a
// property read per use, and these are read on every candidate.
const NEAREST5 = NEAREST5_,
  NEAREST6 = NEAREST6_;

/** The nearest 565 code to a colour (0..255, any reals): pack565 from rgb565.ts, inlined. */
export function nearest565(r: number, g: number, b: number): number {
  const rr = r <= 0 ? 0 : r >= 255 ? 255 : Math.round(r);
  const gg = g <= 0 ? 0 : g >= 255 ? 255 : Math.round(g);
  const bb = b <= 0 ? 0 : b >= 255 ? 255 : Math.round(b);
  return (NEAREST5[rr] << 11) | (NEAREST6[gg] << 5) | NEAREST5[bb];
}

/** For each 8-bit target, the endpoint codes (e0, e1) whose 1/3 point decodes nearest to it. */
function singleColourTable(expand: Uint8Array): Uint8Array {
  const table = new Uint8Array(512);
  for (let v = 0; v < 256; v++) {
    let bestError = Infinity;
    for (let e0 = 0; e0 < expand.length; e0++) {
      for (let e1 = 0; e1 < expand.length; e1++) {
        const error = Math.abs(Math.trunc((2 * expand[e0] + expand[e1]) / 3) - v);
        if (error < bestError) {
          bestError = error;
          table[2 * v] = e0;
          table[2 * v + 1] = e1;
        }
      }
    }
  }
  return table;
}

let single5: Uint8Array | undefined;
let single6: Uint8Array | undefined;

/**
 * The endpoint pair whose 1/3 point is an 8-bit colour, or the nearest to it, per channel from
 * tables made on first use: (c0, c1) as c0 << 16 | c1. The colour is index 2 in four-colour
 * mode, or index 3 of the swapped pair; equal codes mean every channel is exact.
 */
export function solidColourPair(r: number, g: number, b: number): number {
  single5 ??= singleColourTable(EXPAND5);
  single6 ??= singleColourTable(EXPAND6);
  const c0 = (single5[2 * r] << 11) | (single6[2 * g] << 5) | single5[2 * b];
  const c1 = (single5[2 * r + 1] << 11) | (single6[2 * g + 1] << 5) | single5[2 * b + 1];
  return (c0 << 16) | c1;
}

/** Writes a block's eight bytes into out[offset..offset+7]. */
export function writeBC1Block(out: Uint8Array, offset: number, colour0: number, colour1: number, indices: Uint8Array): void {
  out[offset] = colour0 & 255;
  out[offset + 1] = colour0 >> 8;
  out[offset + 2] = colour1 & 255;
  out[offset + 3] = colour1 >> 8;
  let bits = 0;
  for (let i = 15; i >= 0; i--) bits = (bits << 2) | indices[i];
  out[offset + 4] = bits & 255;
  out[offset + 5] = (bits >>> 8) & 255;
  out[offset + 6] = (bits >>> 16) & 255;
  out[offset + 7] = (bits >>> 24) & 255;
}
