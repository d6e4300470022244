/**
 * Judging ETC2 candidate blocks: the error of a texel, of a palette entry, and of a whole block,
 * and the best block so far.
 *
 * Every mode's fit (etc2-sub-blocks.ts, etc2-planar.ts, etc2-th-modes.ts) proposes finished
 * blocks; `consider` decodes each with decodeETC2Block itself, so the encoder cannot disagree
 * with the decoder, and keeps the one with the smallest error. The fits also score their inner
 * choices (a table, a distance, a step of a code) without decoding, from the same texelError
 * and entryError.
 *
 * What "error" means follows the BC1 encoder (bc1-block-error.ts): `rgb` is the weighted squared
 * colour error; `normal` is 1 − cos of the angle between the source normal and the decoded
 * texel after ×2−1 and normalising; `normal-xy` rebuilds z from x and y first, as the Z-stripped
 * shader does, so blue is free. The normal metrics add the block's worst texel again
 * (WORST_WEIGHT), so one rim texel is not sacrificed to the average.
 */
import { unpackNormal } from '../../blocks';
import { decodeETC2Block, type ETC2Mode } from './etc2';
import { stuffedWord, writeBlockWords } from './etc2-pack';

export type ETC2Quality = 'fast' | 'high';
export type ETC2Metric = 'rgb' | 'normal' | 'normal-xy';

/** As in bc1-block-error.ts: the worst texel counts this many more times under the normal metrics. */
const WORST_WEIGHT: Readonly<Record<ETC2Metric, number>> = { rgb: 0, normal: 4, 'normal-xy': 6 };

/** One block's texels and targets, the candidate being judged, and the best block so far. */
export class ETC2Candidates {
  readonly quality: ETC2Quality;
  readonly metric: ETC2Metric;
  readonly weights: readonly [number, number, number];
  readonly worstWeight: number;
  /** The block's 16 texels, RGB 0..255, row-major. */
  readonly texels = new Float64Array(48);
  /** Under the normal metrics, the unit normals the texels aim at. */
  private readonly targets = new Float64Array(48);
  private readonly candidate = new Uint8Array(8);
  readonly best = new Uint8Array(8);
  private readonly decoded = new Int32Array(48);
  private readonly entries = new Float64Array(12);
  bestError = Infinity;
  bestMode: ETC2Mode = 'individual';

  constructor(quality: ETC2Quality, metric: ETC2Metric, weights: readonly [number, number, number]) {
    this.quality = quality;
    this.metric = metric;
    this.weights = weights;
    this.worstWeight = WORST_WEIGHT[metric];
  }

  /** Starts a block: its 48 texel floats and, when given, its source normals; no best yet. */
  start(texels: Float32Array, normals?: Float32Array): void {
    for (let i = 0; i < 48; i++) this.texels[i] = texels[i];
    if (normals) {
      for (let i = 0; i < 48; i++) this.targets[i] = normals[i];
    } else if (this.metric !== 'rgb') {
      for (let i = 0; i < 16; i++)
        unpackNormal(texels[3 * i], texels[3 * i + 1], texels[3 * i + 2], this.metric === 'normal-xy', this.targets, 3 * i);
    }
    this.bestError = Infinity;
  }

  texelError(i: number, r: number, g: number, b: number): number {
    if (this.metric === 'rgb') {
      const t = this.texels,
        w = this.weights;
      const dr = r - t[3 * i],
        dg = g - t[3 * i + 1],
        db = b - t[3 * i + 2];
      return w[0] * dr * dr + w[1] * dg * dg + w[2] * db * db;
    }
    const x = (r / 255) * 2 - 1,
      y = (g / 255) * 2 - 1;
    const z = this.metric === 'normal-xy' ? Math.sqrt(Math.max(0, 1 - x * x - y * y)) : (b / 255) * 2 - 1;
    const length = Math.sqrt(x * x + y * y + z * z);
    const t = this.targets;
    if (!(length > 1e-9)) return 1 - t[3 * i + 2];
    return 1 - (x * t[3 * i] + y * t[3 * i + 1] + z * t[3 * i + 2]) / length;
  }

  /**
   * Prepares up to four palette entries (RGB, 0..255) for entryError: under the normal metrics
   * each entry's unit normal is computed once here rather than once per texel.
   */
  setEntries(colours: ArrayLike<number>, count: number): void {
    const e = this.entries;
    if (this.metric === 'rgb') {
      for (let k = 0; k < 3 * count; k++) e[k] = colours[k];
      return;
    }
    for (let k = 0; k < count; k++)
      unpackNormal(colours[3 * k], colours[3 * k + 1], colours[3 * k + 2], this.metric === 'normal-xy', e, 3 * k);
  }

  /** Error of texel i against prepared entry k. */
  entryError(i: number, k: number): number {
    const e = this.entries;
    if (this.metric === 'rgb') {
      const t = this.texels,
        w = this.weights;
      const dr = e[3 * k] - t[3 * i],
        dg = e[3 * k + 1] - t[3 * i + 1],
        db = e[3 * k + 2] - t[3 * i + 2];
      return w[0] * dr * dr + w[1] * dg * dg + w[2] * db * db;
    }
    const t = this.targets;
    return 1 - (e[3 * k] * t[3 * i] + e[3 * k + 1] * t[3 * i + 1] + e[3 * k + 2] * t[3 * i + 2]);
  }

  /** Judges the block with these words (see etc2-pack.ts); its error. */
  propose(hi: number, lo: number): number {
    writeBlockWords(this.candidate, hi, lo);
    return this.consider();
  }

  /**
   * T, H and planar live in the bits a differential block would overflow with: judges the block
   * whose high word is `hi` with the unused bits `free` set so that the decoder reads `mode`, if
   * any setting does (Infinity if none).
   */
  proposeStuffed(hi: number, lo: number, free: readonly number[], mode: ETC2Mode): number {
    const word = stuffedWord(hi, free, mode);
    return word < 0 ? Infinity : this.propose(word, lo);
  }

  /** Decodes the candidate block, scores it, and keeps it if it is the best so far. */
  private consider(): number {
    const mode = decodeETC2Block(this.candidate, 0, this.decoded);
    const d = this.decoded;
    let total = 0,
      worst = 0;
    for (let i = 0; i < 16; i++) {
      const e = this.texelError(i, d[3 * i], d[3 * i + 1], d[3 * i + 2]);
      total += e;
      if (e > worst) worst = e;
    }
    const error = total + this.worstWeight * worst;
    if (error < this.bestError) {
      this.bestError = error;
      this.bestMode = mode;
      this.best.set(this.candidate);
    }
    return error;
  }
}
