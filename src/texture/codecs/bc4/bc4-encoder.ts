/**
 * Encoder for the one-channel block (BC4; the alpha of BC3; each half of BC5).
 *
 * `fast`: the block's min and max as endpoints, eight-value mode.
 * `high`: every endpoint pair within a few levels of min and max, in both modes (the six-value
 * mode adds exact 0 and 255, which helps blocks that touch an extreme), keeping the pair with the
 * least squared error. Each try decodes exactly as the GPU does (src/texture/codecs/bc4/bc4.ts).
 */
import { blocksAcross, readBlock } from '../../blocks';
import { channelPalette } from './bc4';
import { encodeBC4ChannelWasm } from './bc4-wasm';

export type BC4Quality = 'fast' | 'high';

const SEARCH_RADIUS = 3;

export class BC4BlockEncoder {
  private readonly palette = new Int32Array(8);
  private readonly scratch = new Uint8Array(8);
  private readonly bestIndices = new Uint8Array(16);
  private readonly indices = new Uint8Array(16);
  private bestError = Infinity;
  private bestE0 = 0;
  private bestE1 = 0;

  constructor(private readonly quality: BC4Quality = 'fast') {}

  get lastError(): number {
    return this.bestError;
  }

  /** Encodes 16 values (0..255) into out[offset..offset+7]. */
  encode(values: Float32Array, out: Uint8Array, offset: number): void {
    let lo = 255,
      hi = 0;
    for (let i = 0; i < 16; i++) {
      if (values[i] < lo) lo = values[i];
      if (values[i] > hi) hi = values[i];
    }
    const min = Math.round(lo),
      max = Math.round(hi);
    this.bestError = Infinity;
    if (max === min) {
      this.consider(values, min, min);
    } else {
      this.consider(values, max, min); // eight-value mode
      if (this.quality === 'high') {
        // Eight values spanning the block, and six spanning it too (with 0 and 255 spare).
        this.searchAround(values, min, max);
        // Six values spanning only what 0 and 255 do not already cover exactly.
        let innerLo = 255,
          innerHi = 0;
        for (let i = 0; i < 16; i++) {
          const v = Math.round(values[i]);
          if (v === 0 || v === 255) continue;
          if (v < innerLo) innerLo = v;
          if (v > innerHi) innerHi = v;
        }
        if (innerLo <= innerHi && (innerLo !== min || innerHi !== max)) this.searchAround(values, innerLo, innerHi);
      } else {
        this.consider(values, min, max);
      }
    }
    out[offset] = this.bestE0;
    out[offset + 1] = this.bestE1;
    // Sixteen 3-bit indices, little-endian, in two 24-bit halves.
    let lowHalf = 0,
      highHalf = 0;
    for (let i = 7; i >= 0; i--) lowHalf = lowHalf * 8 + this.bestIndices[i];
    for (let i = 15; i >= 8; i--) highHalf = highHalf * 8 + this.bestIndices[i];
    out[offset + 2] = lowHalf & 255;
    out[offset + 3] = (lowHalf >>> 8) & 255;
    out[offset + 4] = (lowHalf >>> 16) & 255;
    out[offset + 5] = highHalf & 255;
    out[offset + 6] = (highHalf >>> 8) & 255;
    out[offset + 7] = (highHalf >>> 16) & 255;
  }

  /** Every pair within SEARCH_RADIUS of (lo, hi), in both modes. */
  private searchAround(values: Float32Array, lo: number, hi: number): void {
    for (let a = hi - SEARCH_RADIUS; a <= hi + SEARCH_RADIUS; a++) {
      for (let b = lo - SEARCH_RADIUS; b <= lo + SEARCH_RADIUS; b++) {
        if (a < 0 || a > 255 || b < 0 || b > 255) continue;
        if (a !== b) this.consider(values, Math.max(a, b), Math.min(a, b)); // eight values
        this.consider(values, Math.min(a, b), Math.max(a, b)); //               six values, plus 0 and 255
      }
    }
  }

  private consider(values: Float32Array, e0: number, e1: number): void {
    this.scratch[0] = e0;
    this.scratch[1] = e1;
    channelPalette(this.scratch, 0, this.palette);
    const p = this.palette;
    let total = 0;
    for (let i = 0; i < 16; i++) {
      let best = 0,
        bestError = Infinity;
      for (let k = 0; k < 8; k++) {
        const d = p[k] - values[i];
        if (d * d < bestError) {
          bestError = d * d;
          best = k;
        }
      }
      this.indices[i] = best;
      total += bestError;
      if (total >= this.bestError) return;
    }
    this.bestError = total;
    this.bestE0 = e0;
    this.bestE1 = e1;
    this.bestIndices.set(this.indices);
  }
}

/**
 * Encodes one channel (`channel` of each RGBA texel) of an image to BC4 blocks: by the
 * WebAssembly encoder where it runs (src/texture/codecs/bc4/bc4-wasm.ts, the same bytes), else by
 * `encodeBC4ChannelScalar`.
 */
export function encodeBC4Channel(
  rgba: Uint8Array,
  width: number,
  height: number,
  channel: number,
  quality: BC4Quality = 'fast',
  onProgress?: (fraction: number) => void,
): Uint8Array {
  return (
    encodeBC4ChannelWasm(rgba, width, height, channel, quality === 'high', onProgress) ??
    encodeBC4ChannelScalar(rgba, width, height, channel, quality, onProgress)
  );
}

/** The TypeScript encoder of one channel: the WebAssembly one's oracle and fallback. */
export function encodeBC4ChannelScalar(
  rgba: Uint8Array,
  width: number,
  height: number,
  channel: number,
  quality: BC4Quality = 'fast',
  onProgress?: (fraction: number) => void,
): Uint8Array {
  const bw = blocksAcross(width);
  const bh = blocksAcross(height);
  const out = new Uint8Array(bw * bh * 8);
  const encoder = new BC4BlockEncoder(quality);
  const values = new Float32Array(16);
  for (let by = 0; by < bh; by++) {
    for (let bx = 0; bx < bw; bx++) {
      readBlock(rgba, width, height, bx, by, values, channel, 1);
      encoder.encode(values, out, (by * bw + bx) * 8);
    }
    if (onProgress && (by % 8 === 7 || by === bh - 1)) onProgress((by + 1) / bh);
  }
  return out;
}

/** Interleaves two arrays of 8-byte blocks into 16-byte blocks (first, second, first, …). */
export function interleaveBlocks(first: Uint8Array, second: Uint8Array): Uint8Array {
  const out = new Uint8Array(first.length + second.length);
  for (let b = 0; b < first.length / 8; b++) {
    out.set(first.subarray(8 * b, 8 * b + 8), 16 * b);
    out.set(second.subarray(8 * b, 8 * b + 8), 16 * b + 8);
  }
  return out;
}
