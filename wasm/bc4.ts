/**
 * The one-channel block encoder (BC4; each half of BC5; the alpha of BC3) in AssemblyScript,
 * compiled to WebAssembly with SIMD (`npm run wasm`, scripts/build-wasm.ts). The same search as
 * src/texture/codecs/bc4/bc4-encoder.ts, the TypeScript encoder it must match byte for byte (the
 * oracle and the fallback): `fast` tries the block's min and max in the eight-value mode; `high`
 * every pair within SEARCH_RADIUS of them in both modes, then of the range that 0 and 255 leave.
 *
 * The texels are bytes, so every error is an exact integer, here as in TypeScript (whose floats
 * hold these integers exactly): the same comparisons, the same winners. The SIMD part scores four
 * texels at once (i32x4) against each palette entry; a candidate is dropped once its running total
 * reaches the best one's, after every four texels rather than every one: totals only grow, so the
 * same candidates win.
 *
 * Memory: the caller writes a strip of 4 rows (`width` × 4 bytes each, RGBA) at INPUT and reads
 * the strip's blocks (8 bytes each) at OUTPUT.
 */

const SEARCH_RADIUS: i32 = 3;
const NONE: i32 = 0x7fffffff;

let bestError: i32 = NONE;
let bestE0: i32 = 0;
let bestE1: i32 = 0;
const values = new StaticArray<i32>(16);
const palette = new StaticArray<i32>(8);
const indices = new StaticArray<i32>(16);
const bestIndices = new StaticArray<i32>(16);

/** Where the strip's texels go (RGBA, 4 rows) and where its blocks come out. */
const INPUT: usize = 65536;

/** Where the caller writes the strip. */
export function inputOffset(): usize {
  return INPUT;
}
export function outputOffset(width: i32): usize {
  return INPUT + <usize>(width * 16);
}

/** Grows the memory to hold a strip `width` wide and its blocks. */
export function reserve(width: i32): void {
  const needed = outputOffset(width) + <usize>(((width + 3) >> 2) * 8);
  const pages = <i32>((needed + 65535) >> 16);
  const have = memory.size();
  if (pages > have) memory.grow(pages - have);
}

function makePalette(e0: i32, e1: i32): void {
  unchecked((palette[0] = e0));
  unchecked((palette[1] = e1));
  if (e0 > e1) {
    for (let i = 2; i < 8; i++) unchecked((palette[i] = ((8 - i) * e0 + (i - 1) * e1) / 7));
  } else {
    for (let i = 2; i < 6; i++) unchecked((palette[i] = ((6 - i) * e0 + (i - 1) * e1) / 5));
    unchecked((palette[6] = 0));
    unchecked((palette[7] = 255));
  }
}

function consider(e0: i32, e1: i32): void {
  makePalette(e0, e1);
  let total: i32 = 0;
  for (let g = 0; g < 16; g += 4) {
    const v = i32x4(unchecked(values[g]), unchecked(values[g + 1]), unchecked(values[g + 2]), unchecked(values[g + 3]));
    let best = i32x4.splat(NONE);
    let index = i32x4.splat(0);
    for (let k = 0; k < 8; k++) {
      const d = i32x4.sub(i32x4.splat(unchecked(palette[k])), v);
      const dd = i32x4.mul(d, d);
      const better = i32x4.lt_s(dd, best); // strictly less: the first entry wins a tie, as in TypeScript
      best = v128.bitselect(dd, best, better);
      index = v128.bitselect(i32x4.splat(k), index, better);
    }
    unchecked((indices[g] = i32x4.extract_lane(index, 0)));
    unchecked((indices[g + 1] = i32x4.extract_lane(index, 1)));
    unchecked((indices[g + 2] = i32x4.extract_lane(index, 2)));
    unchecked((indices[g + 3] = i32x4.extract_lane(index, 3)));
    total += i32x4.extract_lane(best, 0) + i32x4.extract_lane(best, 1) + i32x4.extract_lane(best, 2) + i32x4.extract_lane(best, 3);
    if (total >= bestError) return;
  }
  bestError = total;
  bestE0 = e0;
  bestE1 = e1;
  for (let i = 0; i < 16; i++) unchecked((bestIndices[i] = indices[i]));
}

function searchAround(lo: i32, hi: i32): void {
  for (let a = hi - SEARCH_RADIUS; a <= hi + SEARCH_RADIUS; a++) {
    for (let b = lo - SEARCH_RADIUS; b <= lo + SEARCH_RADIUS; b++) {
      if (a < 0 || a > 255 || b < 0 || b > 255) continue;
      if (a != b) consider(max(a, b), min(a, b)); // eight values
      consider(min(a, b), max(a, b)); //             six values, plus 0 and 255
    }
  }
}

function encodeBlock(high: bool, out: usize): void {
  let lo: i32 = 255,
    hi: i32 = 0;
  for (let i = 0; i < 16; i++) {
    const v = unchecked(values[i]);
    if (v < lo) lo = v;
    if (v > hi) hi = v;
  }
  bestError = NONE;
  if (hi == lo) {
    consider(lo, lo);
  } else {
    consider(hi, lo);
    if (high) {
      searchAround(lo, hi);
      let innerLo: i32 = 255,
        innerHi: i32 = 0;
      for (let i = 0; i < 16; i++) {
        const v = unchecked(values[i]);
        if (v == 0 || v == 255) continue;
        if (v < innerLo) innerLo = v;
        if (v > innerHi) innerHi = v;
      }
      if (innerLo <= innerHi && (innerLo != lo || innerHi != hi)) searchAround(innerLo, innerHi);
    } else {
      consider(lo, hi);
    }
  }
  store<u8>(out, <u8>bestE0);
  store<u8>(out + 1, <u8>bestE1);
  let lowHalf: u32 = 0,
    highHalf: u32 = 0;
  for (let i = 7; i >= 0; i--) lowHalf = lowHalf * 8 + <u32>unchecked(bestIndices[i]);
  for (let i = 15; i >= 8; i--) highHalf = highHalf * 8 + <u32>unchecked(bestIndices[i]);
  store<u8>(out + 2, <u8>(lowHalf & 255));
  store<u8>(out + 3, <u8>((lowHalf >> 8) & 255));
  store<u8>(out + 4, <u8>((lowHalf >> 16) & 255));
  store<u8>(out + 5, <u8>(highHalf & 255));
  store<u8>(out + 6, <u8>((highHalf >> 8) & 255));
  store<u8>(out + 7, <u8>((highHalf >> 16) & 255));
}

/**
 * Encodes the strip at INPUT (4 rows of `width` RGBA texels, the rows past the image's edge
 * already copies of its last row) to BC4 blocks of `channel`, at outputOffset(width). Columns
 * past the edge repeat the last column, as src/texture/blocks.ts `readBlock` does.
 */
export function encodeStrip(width: i32, channel: i32, high: bool): void {
  const out = outputOffset(width);
  const across = (width + 3) >> 2;
  for (let bx = 0; bx < across; bx++) {
    for (let y = 0; y < 4; y++) {
      for (let x = 0; x < 4; x++) {
        const sx = min(bx * 4 + x, width - 1);
        unchecked((values[y * 4 + x] = <i32>load<u8>(INPUT + <usize>((y * width + sx) * 4 + channel))));
      }
    }
    encodeBlock(high, out + <usize>(bx * 8));
  }
}
