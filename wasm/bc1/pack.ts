/**
 * 565 codes and a block's bytes, as src/texture/codecs/bc1/bc1-pack.ts and rgb565.ts make them:
 * the nearest code to a colour, the codes just below and above it, the pair that makes a solid
 * colour, and the eight bytes.
 */
import { CEIL5, CEIL6, FLOOR5, FLOOR6, NEAREST5, NEAREST6, SINGLE5, SINGLE6 } from './tables';

/** A channel (any real) clamped and rounded to a byte; NaN to 0, as the TypeScript table read gives. */
function clampByte(v: f64): i32 {
  return v <= 0 ? 0 : v >= 255 ? 255 : <i32>Math.round(v);
}

/** The nearest 565 code to a colour (0..255, any reals). */
export function nearest565(r: f64, g: f64, b: f64): i32 {
  return (unchecked(NEAREST5[clampByte(r)]) << 11) | (unchecked(NEAREST6[clampByte(g)]) << 5) | unchecked(NEAREST5[clampByte(b)]);
}

/** The 565 codes just below and just above a colour: below << 16 | above. */
export function bracket565(r: f64, g: f64, b: f64): i32 {
  const rr = clampByte(r),
    gg = clampByte(g),
    bb = clampByte(b);
  const below = (FLOOR5[rr] << 11) | (FLOOR6[gg] << 5) | FLOOR5[bb];
  const above = (CEIL5[rr] << 11) | (CEIL6[gg] << 5) | CEIL5[bb];
  return (below << 16) | above;
}

/** The pair whose 1/3 point is the colour, or nearest to it: c0 << 16 | c1. */
export function solidColourPair(r: i32, g: i32, b: i32): i32 {
  const c0 = (SINGLE5[2 * r] << 11) | (SINGLE6[2 * g] << 5) | SINGLE5[2 * b];
  const c1 = (SINGLE5[2 * r + 1] << 11) | (SINGLE6[2 * g + 1] << 5) | SINGLE5[2 * b + 1];
  return (c0 << 16) | c1;
}

/** A block's eight bytes at `out`. */
export function writeBlock(out: usize, colour0: i32, colour1: i32, chosen: StaticArray<i32>): void {
  store<u8>(out, <u8>(colour0 & 255));
  store<u8>(out + 1, <u8>(colour0 >> 8));
  store<u8>(out + 2, <u8>(colour1 & 255));
  store<u8>(out + 3, <u8>(colour1 >> 8));
  let bits: u32 = 0;
  for (let i = 15; i >= 0; i--) bits = (bits << 2) | (<u32>unchecked(chosen[i]));
  store<u32>(out + 4, bits);
}
