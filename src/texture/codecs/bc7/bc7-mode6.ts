/**
 * A small BC7 encoder of our own, mode 6 only, so the lesson has BC7 files to read and upload
 * where no BC7 tool is installed (NVTT 2.0 and ImageMagick 6 have none). Mode 6 is BC7's
 * one-subset RGBA mode: the simplest, and for smooth normals a good one.
 *
 * Block (128 bits, least significant first; Microsoft, "BC7 Format Mode Reference", mode 6):
 * bits 0–6 the mode (0000001: bit 6 set), then 7-bit endpoints R0 R1 G0 G1 B0 B1 A0 A1
 * (bits 7–62), a p-bit per endpoint (bits 63, 64) appended as each channel's lowest bit, then
 * sixteen 4-bit indices (bits 65–127) of which texel 0's, the anchor, has 3 bits: its top bit
 * is 0, so the encoder swaps the endpoints when texel 0 would need index ≥ 8.
 * A texel is ((64 − w)·e0 + w·e1 + 32) >> 6 with w from BC7_WEIGHTS4.
 *
 * There is no CPU decoder of all eight BC7 modes here: the GPU decodes BC7
 * (EXT_texture_compression_bptc). `decodeBC7Mode6Block` decodes only what this encoder writes.
 *
 * A mode-6 block can be turned upside down without decoding (`flipBC7Mode6Block`), which GL's
 * bottom-row-first order needs (src/texture/flip.ts): its two ends hold for the whole block, so
 * reversing the rows of indices is exact, but the texel that lands on the anchor (texel 0) must
 * have an index below 8; when it does not, swapping the ends and turning every index k into
 * 15 − k gives the same texels, since BC7_WEIGHTS4[15 − k] = 64 − BC7_WEIGHTS4[k]. Blocks of the
 * other modes (partitions, rotations, two index sets) are not turned here.
 */
import { blocksAcross, readBlock } from '../../blocks';

export const BC7_WEIGHTS4 = [0, 4, 9, 13, 17, 21, 26, 30, 34, 38, 43, 47, 51, 55, 60, 64] as const;

const interpolate = (a: number, b: number, w: number) => ((64 - w) * a + w * b + 32) >> 6;

/** The 8-bit value of a 7-bit endpoint code with its p-bit. */
const endpoint = (code: number, p: number) => (code << 1) | p;

/** Little-endian bit writer over a 16-byte block. */
function putBits(out: Uint8Array, offset: number, bit: number, count: number, value: number): void {
  for (let i = 0; i < count; i++) {
    if ((value >> i) & 1) out[offset + ((bit + i) >> 3)] |= 1 << ((bit + i) & 7);
  }
}

function getBits(data: Uint8Array, offset: number, bit: number, count: number): number {
  let value = 0;
  for (let i = 0; i < count; i++) value |= ((data[offset + ((bit + i) >> 3)] >> ((bit + i) & 7)) & 1) << i;
  return value;
}

/** Whether a block at data[offset] is mode 6 (its first set bit is bit 6). */
export function isBC7Mode6Block(data: Uint8Array, offset: number): boolean {
  return (data[offset] & 0x7f) === 0x40;
}

/** Whether every block of a level is mode 6: what this file's CPU decoder and flip handle. */
export function isBC7Mode6Only(data: Uint8Array): boolean {
  for (let offset = 0; offset + 16 <= data.byteLength; offset += 16) if (!isBC7Mode6Block(data, offset)) return false;
  return true;
}

/**
 * Writes at out[d] the block at src[s] with rows 0..rows−1 in reverse order (the others stay):
 * the same ends and p-bits, each texel's index moved, ends swapped when the anchor would need a
 * top bit. Throws for any mode but 6.
 */
export function flipBC7Mode6Block(src: Uint8Array, s: number, out: Uint8Array, d: number, rows: number): void {
  if (!isBC7Mode6Block(src, s)) throw new RangeError('Only BC7 mode 6 blocks are turned over here.');
  const indices = new Uint8Array(16);
  let bit = 65;
  for (let i = 0; i < 16; i++) {
    const count = i === 0 ? 3 : 4;
    const y = i >> 2,
      x = i & 3;
    indices[4 * (y < rows ? rows - 1 - y : y) + x] = getBits(src, s, bit, count);
    bit += count;
  }
  const swap = indices[0] >= 8;
  const e = [0, 1].map((end) => [0, 1, 2, 3].map((c) => getBits(src, s, 7 + 14 * c + 7 * end, 7)));
  const p = [getBits(src, s, 63, 1), getBits(src, s, 64, 1)];
  const [a, b] = swap ? [1, 0] : [0, 1];
  out.fill(0, d, d + 16);
  putBits(out, d, 0, 7, 0x40);
  for (let c = 0; c < 4; c++) {
    putBits(out, d, 7 + 14 * c, 7, e[a][c]);
    putBits(out, d, 14 + 14 * c, 7, e[b][c]);
  }
  putBits(out, d, 63, 1, p[a]);
  putBits(out, d, 64, 1, p[b]);
  bit = 65;
  for (let i = 0; i < 16; i++) {
    const count = i === 0 ? 3 : 4;
    putBits(out, d, bit, count, swap ? 15 - indices[i] : indices[i]);
    bit += count;
  }
}

/** Decodes a level of mode-6 blocks to RGBA8, rows top first. Throws for any other mode. */
export function decodeBC7Mode6(data: Uint8Array, width: number, height: number): Uint8Array {
  const bw = blocksAcross(width),
    bh = blocksAcross(height);
  const rgba = new Uint8Array(width * height * 4);
  const texels = new Uint8Array(64);
  for (let by = 0; by < bh; by++) {
    for (let bx = 0; bx < bw; bx++) {
      decodeBC7Mode6Block(data, (by * bw + bx) * 16, texels);
      for (let i = 0; i < 16; i++) {
        const x = 4 * bx + (i & 3),
          y = 4 * by + (i >> 2);
        if (x < width && y < height) rgba.set(texels.subarray(4 * i, 4 * i + 4), 4 * (y * width + x));
      }
    }
  }
  return rgba;
}

/** Decodes a mode-6 block into 16 RGBA texels (64 bytes). Throws for any other mode. */
export function decodeBC7Mode6Block(data: Uint8Array, offset: number, out: Uint8Array): void {
  if ((data[offset] & 0x7f) !== 0x40) throw new RangeError('Only BC7 mode 6 blocks are decoded here.');
  const e = [0, 1].map((end) => [0, 1, 2, 3].map((c) => getBits(data, offset, 7 + 14 * c + 7 * end, 7)));
  const p = [getBits(data, offset, 63, 1), getBits(data, offset, 64, 1)];
  let bit = 65;
  for (let i = 0; i < 16; i++) {
    const count = i === 0 ? 3 : 4;
    const w = BC7_WEIGHTS4[getBits(data, offset, bit, count)];
    bit += count;
    for (let c = 0; c < 4; c++) out[4 * i + c] = interpolate(endpoint(e[0][c], p[0]), endpoint(e[1][c], p[1]), w);
  }
}

/**
 * Encodes 16 RGBA texels (64 floats 0..255, row-major) as a mode-6 block at out[offset]: ends
 * of the principal axis, every p-bit pair, nearest indices, one least-squares refit.
 * Returns the block's squared error.
 */
export function encodeBC7Mode6Block(texels: Float32Array, out: Uint8Array, offset: number): number {
  const mean = [0, 0, 0, 0];
  for (let i = 0; i < 16; i++) for (let c = 0; c < 4; c++) mean[c] += texels[4 * i + c] / 16;
  const cov = new Float64Array(16);
  for (let i = 0; i < 16; i++)
    for (let a = 0; a < 4; a++) for (let b = 0; b < 4; b++) cov[4 * a + b] += (texels[4 * i + a] - mean[a]) * (texels[4 * i + b] - mean[b]);
  let axis = [1, 1, 1, 1];
  for (let k = 0; k < 8; k++) {
    const next = [0, 1, 2, 3].map(
      (a) => cov[4 * a] * axis[0] + cov[4 * a + 1] * axis[1] + cov[4 * a + 2] * axis[2] + cov[4 * a + 3] * axis[3],
    );
    const length = Math.hypot(...next);
    if (!(length > 1e-9)) break;
    axis = next.map((v) => v / length);
  }
  let lo = Infinity,
    hi = -Infinity;
  for (let i = 0; i < 16; i++) {
    let t = 0;
    for (let c = 0; c < 4; c++) t += (texels[4 * i + c] - mean[c]) * axis[c];
    lo = Math.min(lo, t);
    hi = Math.max(hi, t);
  }
  let ends = [mean.map((m, c) => m + lo * axis[c]), mean.map((m, c) => m + hi * axis[c])];
  let best = {
    error: Infinity,
    codes: [
      [0, 0, 0, 0],
      [0, 0, 0, 0],
    ],
    p: [0, 0],
    indices: new Uint8Array(16),
  };
  for (let pass = 0; pass < 2; pass++) {
    for (let p0 = 0; p0 < 2; p0++) {
      for (let p1 = 0; p1 < 2; p1++) {
        const p = [p0, p1];
        const codes = ends.map((end, k) => end.map((v) => Math.min(127, Math.max(0, Math.round((v - p[k]) / 2)))));
        const a = codes[0].map((code) => endpoint(code, p0)),
          b = codes[1].map((code) => endpoint(code, p1));
        const indices = new Uint8Array(16);
        let error = 0;
        for (let i = 0; i < 16; i++) {
          let bestE = Infinity;
          for (let k = 0; k < 16; k++) {
            let e = 0;
            for (let c = 0; c < 4; c++) e += (interpolate(a[c], b[c], BC7_WEIGHTS4[k]) - texels[4 * i + c]) ** 2;
            if (e < bestE) {
              bestE = e;
              indices[i] = k;
            }
          }
          error += bestE;
        }
        if (error < best.error) best = { error, codes, p, indices };
      }
    }
    // Least-squares ends for the indices chosen, then one more round of quantising.
    let aa = 0,
      bb = 0,
      ab = 0;
    const x0 = [0, 0, 0, 0],
      x1 = [0, 0, 0, 0];
    for (let i = 0; i < 16; i++) {
      const w = BC7_WEIGHTS4[best.indices[i]] / 64,
        v = 1 - w;
      aa += v * v;
      bb += w * w;
      ab += v * w;
      for (let c = 0; c < 4; c++) {
        x0[c] += v * texels[4 * i + c];
        x1[c] += w * texels[4 * i + c];
      }
    }
    const det = aa * bb - ab * ab;
    if (!(Math.abs(det) > 1e-9)) break;
    ends = [x0.map((q, c) => (bb * q - ab * x1[c]) / det), x1.map((q, c) => (aa * q - ab * x0[c]) / det)];
  }
  let { codes, p, indices } = best;
  if (indices[0] >= 8) {
    // The anchor's index has no top bit: swap the ends, and every index with them.
    codes = [codes[1], codes[0]];
    p = [p[1], p[0]];
    indices = indices.map((k) => 15 - k);
  }
  out.fill(0, offset, offset + 16);
  putBits(out, offset, 0, 7, 0x40);
  for (let c = 0; c < 4; c++) {
    putBits(out, offset, 7 + 14 * c, 7, codes[0][c]);
    putBits(out, offset, 14 + 14 * c, 7, codes[1][c]);
  }
  putBits(out, offset, 63, 1, p[0]);
  putBits(out, offset, 64, 1, p[1]);
  let bit = 65;
  for (let i = 0; i < 16; i++) {
    const count = i === 0 ? 3 : 4;
    putBits(out, offset, bit, count, indices[i]);
    bit += count;
  }
  return best.error;
}

/** Encodes an RGBA8 image to BC7 (mode 6 throughout). */
export function encodeBC7Mode6(rgba: Uint8Array, width: number, height: number): Uint8Array {
  const bw = blocksAcross(width),
    bh = blocksAcross(height);
  const out = new Uint8Array(bw * bh * 16);
  const texels = new Float32Array(64);
  for (let by = 0; by < bh; by++) {
    for (let bx = 0; bx < bw; bx++) {
      readBlock(rgba, width, height, bx, by, texels, 0, 4);
      encodeBC7Mode6Block(texels, out, (by * bw + bx) * 16);
    }
  }
  return out;
}
