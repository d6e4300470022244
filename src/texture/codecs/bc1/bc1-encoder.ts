/**
 * The BC1 block encoder.
 *
 * For each block it tries a few endpoint pairs and keeps the one whose *decoded* block has the
 * smallest weighted squared error:
 * 1. the principal axis of the texels (power iteration on the covariance), ends inset by 1/16
 *    of the range so the extremes fall between palette entries rather than beyond them;
 * 2. a least-squares refit of both endpoints for the indices just chosen (the 2×2 normal
 *    equations of Σ‖αᵢ·e0 + (1−αᵢ)·e1 − xᵢ‖²), repeated while it helps;
 * 3. the same refit in three-colour mode (palette e0, e1, midpoint), kept only when it is better;
 * 4. `high` only: a cluster fit in both modes (bc1-cluster-fit.ts), whose few best splits are
 *    all tried, then a local search that moves endpoint channels one 565 step at a time, since
 *    rounding the real-valued optimum to 565 is not the best 565 pair;
 * 5. `high` only, for normals: the worst texel kept in check (bc1-worst-texel.ts), since a sum
 *    of angles will let one texel at a sharp rim go 59° off to serve its fifteen neighbours a
 *    little better, where a squared RGB error (libsquish's) would not.
 * A block of one colour gets the exact optimum from per-channel tables instead.
 *
 * For normal maps the error of a candidate is angular (see BC1Metric and BC1Objective). `high`
 * tries every pair `fast` tries, and keeps `fast`'s block whenever it has the smaller sum of
 * angles, so `high` is never worse than `fast` block by block in the objective but where step 5
 * pays for a lone texel.
 *
 * This file is the order of the steps and the images' loops. The options are in bc1-options.ts;
 * a candidate's error in bc1-block-error.ts; the best pair and the candidates of steps 1–4 in
 * bc1-pair-search.ts, with the real-valued endpoint fits (principal axis, least-squares refit)
 * in bc1-endpoints.ts and the cluster fits in bc1-cluster-fit.ts; step 5 in bc1-worst-texel.ts,
 * with its wider search in bc1-wider-search.ts; the block's bytes in bc1-pack.ts. The encoder
 * holds its scratch memory, so encoding a block allocates nothing.
 */
import { blocksAcross, readBlock, readNormalBlock, unpackNormal } from '../../blocks';
import { BC1_BLOCK_BYTES } from './bc1';
import { BlockError } from './bc1-block-error';
import { BlockAxis, leastSquaresEndpoints } from './bc1-endpoints';
import type { BC1EncodeOptions, BC1Metric, BC1Quality } from './bc1-options';
import { solidColourPair, writeBC1Block } from './bc1-pack';
import { createSavedBlock, PairSearch } from './bc1-pair-search';
import { encodeBC1NormalsWasm } from './bc1-wasm';
import { WiderSearch } from './bc1-wider-search';
import { WorstTexel } from './bc1-worst-texel';

export type { BC1EncodeOptions, BC1Metric, BC1Objective, BC1Quality } from './bc1-options';

export class BC1BlockEncoder {
  private readonly weights: Float64Array;
  private readonly quality: BC1Quality;
  private readonly metric: BC1Metric;
  private readonly fourColourOnly: boolean;
  /** The block's texels, for encodeImageBlock, and its normals when it hangs over an edge. */
  private readonly texels = new Float32Array(48);
  private readonly edgeNormals = new Float32Array(48);
  private readonly error: BlockError;
  private readonly axis: BlockAxis;
  private readonly search: PairSearch;
  private readonly worstTexel: WorstTexel;
  /** `fast`'s block, which `high` starts from and may go back to. */
  private readonly fast = createSavedBlock();

  constructor(options: BC1EncodeOptions = {}) {
    const [r, g, b] = options.weights ?? [1, 1, 1];
    this.weights = new Float64Array([r, g, b]);
    this.axis = new BlockAxis(Math.sqrt(r), Math.sqrt(g), Math.sqrt(b));
    this.quality = options.quality ?? 'fast';
    this.metric = options.metric ?? 'rgb';
    const objective = options.objective ?? 'mean';
    this.fourColourOnly = options.fourColourOnly ?? false;
    this.error = new BlockError(this.weights, this.metric, objective, this.fourColourOnly);
    this.search = new PairSearch(this.error, this.axis, this.quality, this.fourColourOnly);
    this.worstTexel = new WorstTexel(this.search, new WiderSearch(this.search), objective);
  }

  /**
   * Encodes 16 RGB texels (48 floats, 0..255) into out[offset..offset+7]. `normals` (48 floats,
   * unit vectors), for the normal metrics, are the directions the texels stand for; without
   * them the texels are unpacked as the shader would.
   */
  encode(texels: Float32Array, out: Uint8Array, offset: number, normals?: Float32Array): void {
    if (this.metric !== 'rgb') {
      const t = this.error.targets;
      if (normals) {
        for (let i = 0; i < 48; i++) t[i] = normals[i];
      } else {
        for (let i = 0; i < 16; i++)
          unpackNormal(texels[3 * i], texels[3 * i + 1], texels[3 * i + 2], this.metric === 'normal-xy', t, 3 * i);
      }
    }
    this.encodeTargets(texels, out, offset);
  }

  /**
   * Encodes block (bx, by) of an RGBA8 image (and of its unit normals, width × height × 3, for
   * the normal metrics) into out[offset..offset+7]: encode() with the block read straight into
   * the encoder's own arrays.
   */
  encodeImageBlock(
    rgba: Uint8Array,
    normals: Float32Array | undefined,
    width: number,
    height: number,
    bx: number,
    by: number,
    out: Uint8Array,
    offset: number,
  ): void {
    const texels = this.texels;
    if (bx * 4 + 3 >= width || by * 4 + 3 >= height) {
      // A block over the edge (rare): clamped reads.
      readBlock(rgba, width, height, bx, by, texels);
      if (!normals) return this.encode(texels, out, offset);
      readNormalBlock(normals, width, height, bx, by, this.edgeNormals);
      return this.encode(texels, out, offset, this.edgeNormals);
    }
    const t = this.error.targets;
    const aim = normals !== undefined && this.metric !== 'rgb';
    for (let y = 0; y < 4; y++) {
      const row = (by * 4 + y) * width + bx * 4;
      for (let x = 0, s = 4 * row, n = 3 * row, o = 12 * y; x < 4; x++, s += 4, n += 3, o += 3) {
        texels[o] = rgba[s];
        texels[o + 1] = rgba[s + 1];
        texels[o + 2] = rgba[s + 2];
        if (aim) {
          t[o] = normals[n];
          t[o + 1] = normals[n + 1];
          t[o + 2] = normals[n + 2];
        }
      }
    }
    if (aim) return this.encodeTargets(texels, out, offset);
    this.encode(texels, out, offset);
  }

  /**
   * Encodes block (bx, by) of a field of unit normals (width × height × 3) for a normal metric:
   * the texels are the normals' bytes, made as encodeNormalsRGBA8 makes them (blue 0 for
   * `normal-xy`), so the block is the one encodeImageBlock makes from that image, without the
   * image. Blocks over the edge repeat the last row and column, as readBlock does.
   */
  encodeNormalBlock(normals: Float32Array, width: number, height: number, bx: number, by: number, out: Uint8Array, offset: number): void {
    const texels = this.texels,
      t = this.error.targets;
    const blue = this.metric === 'normal';
    const inside = bx * 4 + 3 < width && by * 4 + 3 < height;
    for (let y = 0, o = 0; y < 4; y++) {
      const sy = inside ? by * 4 + y : Math.min(by * 4 + y, height - 1);
      for (let x = 0; x < 4; x++, o += 3) {
        const n = 3 * (sy * width + (inside ? bx * 4 + x : Math.min(bx * 4 + x, width - 1)));
        const nx = normals[n],
          ny = normals[n + 1],
          nz = normals[n + 2];
        t[o] = nx;
        t[o + 1] = ny;
        t[o + 2] = nz;
        // toByte as encodeNormalsRGBA8 has it: (v + 0.5) | 0 is Math.round(v) on [0, 255].
        let r = (nx * 0.5 + 0.5) * 255,
          g = (ny * 0.5 + 0.5) * 255;
        r = r > 0 ? (r < 255 ? r : 255) : 0;
        g = g > 0 ? (g < 255 ? g : 255) : 0;
        texels[o] = (r + 0.5) | 0;
        texels[o + 1] = (g + 0.5) | 0;
        if (blue) {
          let b = (nz * 0.5 + 0.5) * 255;
          b = b > 0 ? (b < 255 ? b : 255) : 0;
          texels[o + 2] = (b + 0.5) | 0;
        } else {
          texels[o + 2] = 0;
        }
      }
    }
    this.encodeTargets(texels, out, offset);
  }

  /** Encodes the texels, with the error's `targets` holding their normals for the normal metrics. */
  private encodeTargets(texels: Float32Array, out: Uint8Array, offset: number): void {
    const search = this.search;
    search.restart();
    if (this.isSolid(texels)) {
      this.encodeSolid(texels);
    } else {
      // `fast`: the inset axis and one refit, in four-colour mode (normal maps almost never gain
      // from three colours). `high` starts with exactly these, so it has `fast`'s block to beat.
      this.axis.start(texels);
      this.axis.endpoints(texels, 1 / 16, 3, search.e0, search.e1, search.projections);
      search.fitMode(texels, true, 1);
      if (this.quality === 'high') this.encodeHigh(texels);
    }
    writeBC1Block(out, offset, search.bestColour0, search.bestColour1, search.bestIndices);
  }

  private encodeHigh(texels: Float32Array): void {
    const search = this.search;
    search.save(this.fast);
    leastSquaresEndpoints(search.bestIndices, texels, true, search.indexSums, search.e0, search.e1);
    search.fitMode(texels, true, 5);
    this.axis.endpoints(texels, 1 / 16, 8, search.e0, search.e1, search.projections);
    search.clusterCandidates(texels, true, false);
    if (!this.fourColourOnly) {
      // The same axis (8 steps), so the same projections and order for the cluster fit.
      this.axis.endpoints(texels, 0, 8, search.e0, search.e1, search.projections);
      search.fitMode(texels, false, 6);
      search.clusterCandidates(texels, false, true);
    }
    search.searchNeighbours(texels);
    if (this.metric !== 'rgb') this.worstTexel.keepInCheck(texels, this.fast);
  }

  /** The objective of the block last encoded (weighted squared error for `rgb`). */
  get lastError(): number {
    return this.search.bestError;
  }

  private isSolid(texels: Float32Array): boolean {
    const w = this.weights;
    for (let i = 3; i < 48; i += 3) {
      for (let c = 0; c < 3; c++) {
        if (w[c] !== 0 && texels[i + c] !== texels[c]) return false;
      }
    }
    return true;
  }

  private encodeSolid(texels: Float32Array): void {
    const pair = solidColourPair(Math.round(texels[0]), Math.round(texels[1]), Math.round(texels[2]));
    const c0 = pair >>> 16,
      c1 = pair & 0xffff;
    // The colour is the 1/3 point of (c0, c1): index 2 in four-colour mode, or index 3 of the
    // swapped pair; equal codes mean every channel is exact and the mode does not matter.
    this.search.consider(texels, Math.max(c0, c1), Math.min(c0, c1), false);
  }
}

/**
 * Encodes an RGBA8 image (alpha ignored) to BC1. `weights` weigh the squared error per channel:
 * a normal map wants equal weights, a Z-stripped one [1, 1, 0] (its blue is rebuilt, not read).
 */
export function encodeBC1(rgba: Uint8Array, width: number, height: number, options: BC1EncodeOptions = {}): Uint8Array {
  const bw = blocksAcross(width);
  const bh = blocksAcross(height);
  const out = new Uint8Array(bw * bh * BC1_BLOCK_BYTES);
  const encoder = new BC1BlockEncoder(options);
  if (options.normals && options.normals.length !== width * height * 3) {
    throw new RangeError(`encodeBC1: ${options.normals.length / 3} normals for a ${width}×${height} image.`);
  }
  for (let by = 0; by < bh; by++) {
    for (let bx = 0; bx < bw; bx++)
      encoder.encodeImageBlock(rgba, options.normals, width, height, bx, by, out, (by * bw + bx) * BC1_BLOCK_BYTES);
    if (options.onProgress && (by % 8 === 7 || by === bh - 1)) options.onProgress((by + 1) / bh);
  }
  return out;
}

/** What encodeBC1Normals is asked: the options of a normal metric. */
export type BC1NormalsOptions = Omit<BC1EncodeOptions, 'normals' | 'weights' | 'fourColourOnly'> & { metric: Exclude<BC1Metric, 'rgb'> };

/**
 * Encodes a field of unit normals to BC1 for a normal metric (`normal`, or `normal-xy` for the
 * Z-stripped map): the bytes encodeBC1 makes from encodeNormalsRGBA8's image of the field (blue
 * zeroed for `normal-xy`), aiming at the normals themselves, without making that image. By the
 * WebAssembly encoder where it runs (bc1-wasm.ts, the same bytes), else by encodeBC1NormalsScalar.
 */
export function encodeBC1Normals(field: { width: number; height: number; normals: Float32Array }, options: BC1NormalsOptions): Uint8Array {
  checkField(field);
  return encodeBC1NormalsWasm(field, options) ?? encodeBC1NormalsScalar(field, options);
}

function checkField({ width, height, normals }: { width: number; height: number; normals: Float32Array }): void {
  if (normals.length !== width * height * 3) {
    throw new RangeError(`encodeBC1Normals: ${normals.length / 3} normals for a ${width}×${height} image.`);
  }
}

/** encodeBC1Normals by the TypeScript encoder: the WebAssembly one's oracle and fallback. */
export function encodeBC1NormalsScalar(
  field: { width: number; height: number; normals: Float32Array },
  options: BC1NormalsOptions,
): Uint8Array {
  checkField(field);
  const { width, height, normals } = field;
  const bw = blocksAcross(width);
  const bh = blocksAcross(height);
  const out = new Uint8Array(bw * bh * BC1_BLOCK_BYTES);
  const encoder = new BC1BlockEncoder({ ...options, weights: options.metric === 'normal' ? [1, 1, 1] : [1, 1, 0] });
  for (let by = 0; by < bh; by++) {
    for (let bx = 0; bx < bw; bx++) encoder.encodeNormalBlock(normals, width, height, bx, by, out, (by * bw + bx) * BC1_BLOCK_BYTES);
    if (options.onProgress && (by % 8 === 7 || by === bh - 1)) options.onProgress((by + 1) / bh);
  }
  return out;
}
