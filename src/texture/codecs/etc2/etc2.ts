/**
 * ETC2 RGB (COMPRESSED_RGB8_ETC2): 4×4 texels in 8 bytes, the phones' answer to DXT1.
 *
 * Source: Khronos Data Format Specification 1.3, "ETC2 compressed texture image formats"
 * (the same text as the OpenGL ES 3.0 specification, Appendix C.1). The block is one 64-bit
 * big-endian number; bits 63..32 carry the colours and the mode, bits 31..0 the texel indices.
 * Texel (x, y) has index bit i = 4x + y (column by column): its low bit at bit i, its high bit
 * at bit 16 + i.
 *
 * Five modes, told apart by the "diff" bit 33 and by deliberate overflows:
 * - individual (diff = 0): two sub-blocks (2×4 side by side, or with the flip bit 4×2 stacked),
 *   each a 444 base colour plus one of 8 intensity tables, each texel base + one of 4 offsets
 *   added to all of R, G and B;
 * - differential (diff = 1): the same with a 555 base and a 333 signed delta for sub-block 2;
 * - T (red + delta overflows 0..31): colour A, and colour B with B ± d: four paint colours;
 * - H (green overflows): colours A ± d and B ± d, d's lowest bit from the order of A and B;
 * - planar (blue overflows): three 676 colours O, H, V and a plane through them, no indices.
 * ETC1 offsets move a texel only along (1, 1, 1), which is why normal maps, whose texels vary
 * in x and y, suffer in the two ETC1 modes and gain most from planar, T and H.
 */
import { blocksAcross, forEachTexelInBlock } from '../../blocks';

export const ETC2_BLOCK_BYTES = 8;

/** ETC1/ETC2 intensity modifier tables: [small, large]; the four offsets are +s, +l, −s, −l. */
export const ETC_INTENSITY: ReadonlyArray<readonly [number, number]> = [
  [2, 8],
  [5, 17],
  [9, 29],
  [13, 42],
  [18, 60],
  [24, 80],
  [33, 106],
  [47, 183],
];

/** Texel offset for pixel-index value (msb·2 + lsb): 00 → +s, 01 → +l, 10 → −s, 11 → −l. */
export function etcModifier(table: number, index: number): number {
  const [small, large] = ETC_INTENSITY[table];
  return index === 0 ? small : index === 1 ? large : index === 2 ? -small : -large;
}

/** T and H mode distances. */
export const ETC_DISTANCE = [3, 6, 11, 16, 23, 32, 41, 64] as const;

export type ETC2Mode = 'individual' | 'differential' | 'T' | 'H' | 'planar';

const clamp255 = (v: number) => (v < 0 ? 0 : v > 255 ? 255 : v);
const extend4 = (v: number) => v * 17;
const extend5 = (v: number) => (v << 3) | (v >> 2);
const extend6 = (v: number) => (v << 2) | (v >> 4);
const extend7 = (v: number) => (v << 1) | (v >> 6);

/** Bits of the high word (bits 63..32 of the block) from `top` down, `count` of them. */
function bits(hi: number, top: number, count: number): number {
  return (hi >>> (top - 32 - count + 1)) & ((1 << count) - 1);
}

/** Sign-extends a 3-bit delta. */
function delta3(v: number): number {
  return v >= 4 ? v - 8 : v;
}

/** The mode of the block whose high word (bytes 0–3, big-endian) is `hi`. */
export function etc2Mode(hi: number): ETC2Mode {
  if (!((hi >>> 1) & 1)) return 'individual';
  const r = bits(hi, 63, 5) + delta3(bits(hi, 58, 3));
  if (r < 0 || r > 31) return 'T';
  const g = bits(hi, 55, 5) + delta3(bits(hi, 50, 3));
  if (g < 0 || g > 31) return 'H';
  const b = bits(hi, 47, 5) + delta3(bits(hi, 42, 3));
  if (b < 0 || b > 31) return 'planar';
  return 'differential';
}

/**
 * Decodes one block at data[offset] into `out` (16 texels × RGB, row-major: texel y·4 + x,
 * 48 bytes). Returns the block's mode.
 */
export function decodeETC2Block(data: Uint8Array, offset: number, out: Uint8Array | Int32Array): ETC2Mode {
  const hi = ((data[offset] << 24) | (data[offset + 1] << 16) | (data[offset + 2] << 8) | data[offset + 3]) >>> 0;
  const lo = ((data[offset + 4] << 24) | (data[offset + 5] << 16) | (data[offset + 6] << 8) | data[offset + 7]) >>> 0;
  const mode = etc2Mode(hi);
  const index = (x: number, y: number) => {
    const i = 4 * x + y;
    return (((lo >>> (16 + i)) & 1) << 1) | ((lo >>> i) & 1);
  };
  if (mode === 'planar') {
    const ro = extend6(bits(hi, 62, 6));
    const go = extend7((bits(hi, 56, 1) << 6) | bits(hi, 54, 6));
    const bo = extend6((bits(hi, 48, 1) << 5) | (bits(hi, 44, 2) << 3) | bits(hi, 41, 3));
    const rh = extend6((bits(hi, 38, 5) << 1) | (hi & 1));
    const gh = extend7(lo >>> 25);
    const bh = extend6((lo >>> 19) & 63);
    const rv = extend6((lo >>> 13) & 63);
    const gv = extend7((lo >>> 6) & 127);
    const bv = extend6(lo & 63);
    for (let y = 0; y < 4; y++) {
      for (let x = 0; x < 4; x++) {
        const o = 3 * (4 * y + x);
        out[o] = clamp255((x * (rh - ro) + y * (rv - ro) + 4 * ro + 2) >> 2);
        out[o + 1] = clamp255((x * (gh - go) + y * (gv - go) + 4 * go + 2) >> 2);
        out[o + 2] = clamp255((x * (bh - bo) + y * (bv - bo) + 4 * bo + 2) >> 2);
      }
    }
    return mode;
  }
  if (mode === 'T' || mode === 'H') {
    const paint = new Int32Array(12);
    let a: number[], b: number[], d: number;
    if (mode === 'T') {
      a = [extend4((bits(hi, 60, 2) << 2) | bits(hi, 57, 2)), extend4(bits(hi, 55, 4)), extend4(bits(hi, 51, 4))];
      b = [extend4(bits(hi, 47, 4)), extend4(bits(hi, 43, 4)), extend4(bits(hi, 39, 4))];
      d = ETC_DISTANCE[(bits(hi, 35, 2) << 1) | (hi & 1)];
      for (let c = 0; c < 3; c++) {
        paint[c] = a[c];
        paint[3 + c] = clamp255(b[c] + d);
        paint[6 + c] = b[c];
        paint[9 + c] = clamp255(b[c] - d);
      }
    } else {
      const a4 = [bits(hi, 62, 4), (bits(hi, 58, 3) << 1) | bits(hi, 52, 1), (bits(hi, 51, 1) << 3) | bits(hi, 49, 3)];
      const b4 = [bits(hi, 46, 4), bits(hi, 42, 4), bits(hi, 38, 4)];
      // The distance's lowest bit is not stored: it is 1 when colour A, as a 12-bit number, is ≥ B.
      const order = ((a4[0] << 8) | (a4[1] << 4) | a4[2]) >= ((b4[0] << 8) | (b4[1] << 4) | b4[2]) ? 1 : 0;
      d = ETC_DISTANCE[(bits(hi, 34, 1) << 2) | ((hi & 1) << 1) | order];
      a = a4.map(extend4);
      b = b4.map(extend4);
      for (let c = 0; c < 3; c++) {
        paint[c] = clamp255(a[c] + d);
        paint[3 + c] = clamp255(a[c] - d);
        paint[6 + c] = clamp255(b[c] + d);
        paint[9 + c] = clamp255(b[c] - d);
      }
    }
    for (let y = 0; y < 4; y++) {
      for (let x = 0; x < 4; x++) {
        const p = 3 * index(x, y);
        const o = 3 * (4 * y + x);
        out[o] = paint[p];
        out[o + 1] = paint[p + 1];
        out[o + 2] = paint[p + 2];
      }
    }
    return mode;
  }
  // Individual or differential: two sub-blocks.
  const base = [
    [0, 0, 0],
    [0, 0, 0],
  ];
  if (mode === 'individual') {
    for (let c = 0; c < 3; c++) {
      base[0][c] = extend4(bits(hi, 63 - 8 * c, 4));
      base[1][c] = extend4(bits(hi, 59 - 8 * c, 4));
    }
  } else {
    for (let c = 0; c < 3; c++) {
      const first = bits(hi, 63 - 8 * c, 5);
      base[0][c] = extend5(first);
      base[1][c] = extend5(first + delta3(bits(hi, 58 - 8 * c, 3)));
    }
  }
  const tables = [bits(hi, 39, 3), bits(hi, 36, 3)];
  const flip = hi & 1;
  for (let y = 0; y < 4; y++) {
    for (let x = 0; x < 4; x++) {
      const sub = flip ? (y >= 2 ? 1 : 0) : x >= 2 ? 1 : 0;
      const m = etcModifier(tables[sub], index(x, y));
      const o = 3 * (4 * y + x);
      for (let c = 0; c < 3; c++) out[o + c] = clamp255(base[sub][c] + m);
    }
  }
  return mode;
}

/** Decodes an ETC2 RGB level to RGBA8 (alpha 255). */
export function decodeETC2(data: Uint8Array, width: number, height: number): Uint8Array {
  const rgba = new Uint8Array(width * height * 4);
  const block = new Uint8Array(48);
  const bw = blocksAcross(width);
  const bh = blocksAcross(height);
  for (let by = 0; by < bh; by++) {
    for (let bx = 0; bx < bw; bx++) {
      decodeETC2Block(data, (by * bw + bx) * ETC2_BLOCK_BYTES, block);
      forEachTexelInBlock(width, height, bx, by, (texel, pixel) => {
        rgba[4 * pixel] = block[3 * texel];
        rgba[4 * pixel + 1] = block[3 * texel + 1];
        rgba[4 * pixel + 2] = block[3 * texel + 2];
        rgba[4 * pixel + 3] = 255;
      });
    }
  }
  return rgba;
}
