/**
 * The search for a BC1 block's endpoint pair: the best pair so far, and the ways of proposing
 * candidates to beat it.
 *
 * Every candidate ends as one call, consider(colour0, colour1): the pair's block is measured
 * (bc1-block-error.ts) and kept if its error is the smallest yet. The candidates come from
 * real-valued endpoints rounded to 565 (considerEndpoints), which come from:
 * - the principal axis of the texels (BlockAxis, bc1-endpoints.ts), where every block starts;
 * - a least-squares refit of both ends for the indices the best pair gave (fitMode), repeated
 *   while it wins, since the indices and the ends each depend on the other;
 * - the cluster fit's few best splits of the texels' order along the axis (clusterCandidates,
 *   bc1-cluster-fit.ts), for `high`;
 * and, for `high`, from the best pair itself: its neighbours one 565 step away in each channel
 * (searchNeighbours), since rounding the real-valued optimum to 565 is not the best 565 pair.
 * bc1-wider-search.ts adds the polishing search's starts.
 *
 * `high` remembers the pairs it tried in the block (TriedPairs) and skips them: a pair tried
 * before cannot win again, so skipping it leaves the bytes as they were.
 */
import { BlockError } from './bc1-block-error';
import { clusterFit, createClusterScratch } from './bc1-cluster-fit';
import { BlockAxis, leastSquaresEndpoints as leastSquaresEndpoints_ } from './bc1-endpoints';
import type { BC1Quality } from './bc1-options';
import { nearest565 as nearest565_ } from './bc1-pack';
import { TriedPairs } from './bc1-tried-pairs';
import { bracket565 } from './rgb565';

// Module-local handles on the functions called per candidate: a bundler's (or tsx's) live
// import bindings can cost a property read per use.
const nearest565 = nearest565_,
  leastSquaresEndpoints = leastSquaresEndpoints_;

/** Masks and one-step increments of the red, green and blue fields of a 565 code. */
export const FIELD_MASKS = [0xf800, 0x07e0, 0x001f];
export const FIELD_UNITS = [0x0800, 0x0020, 0x0001];
/** How many of the cluster fit's best splits `high` quantises and measures, per mode. */
const CLUSTER_CANDIDATES = 4;

/** A block to go back to: its pair, its error and its indices. */
export interface SavedBlock {
  colour0: number;
  colour1: number;
  error: number;
  readonly indices: Uint8Array;
}

export function createSavedBlock(): SavedBlock {
  return { colour0: 0, colour1: 0, error: Infinity, indices: new Uint8Array(16) };
}

export class PairSearch {
  readonly error: BlockError;
  readonly weights: Float64Array;
  readonly fourColourOnly: boolean;
  private readonly quality: BC1Quality;
  bestError = Infinity;
  bestColour0 = 0;
  bestColour1 = 0;
  readonly bestIndices = new Uint8Array(16);
  /** Real-valued endpoints (0..255 per channel), before considerEndpoints rounds them. */
  readonly e0 = new Float64Array(3);
  readonly e1 = new Float64Array(3);
  /** Texels' positions along the principal axis (for cluster fit). */
  readonly projections = new Float64Array(16);
  readonly axis: BlockAxis;
  /** Per index: Σr, Σg, Σb and the count, for the least-squares refit. */
  readonly indexSums = new Float64Array(16);
  /** The pairs `high` has tried in this block (see TriedPairs). */
  readonly tried = new TriedPairs();
  private readonly scratch = createClusterScratch(CLUSTER_CANDIDATES);

  constructor(error: BlockError, axis: BlockAxis, quality: BC1Quality, fourColourOnly: boolean) {
    this.error = error;
    this.weights = error.weights;
    this.axis = axis;
    this.quality = quality;
    this.fourColourOnly = fourColourOnly;
  }

  /** Forgets the best pair and the pairs tried, for a new block (or a new objective). */
  restart(): void {
    this.bestError = Infinity;
    this.tried.clear();
  }

  save(block: SavedBlock): void {
    block.colour0 = this.bestColour0;
    block.colour1 = this.bestColour1;
    block.error = this.bestError;
    block.indices.set(this.bestIndices);
  }

  restore(block: SavedBlock): void {
    this.bestColour0 = block.colour0;
    this.bestColour1 = block.colour1;
    this.bestError = block.error;
    this.bestIndices.set(block.indices);
  }

  /**
   * Decodes the pair, gives each texel its nearest entry (into the error's `indices`), and keeps
   * the pair as the best if it is. Returns the pair's error; with `earlyOut`, stops (returning
   * at least the best error, with the indices incomplete) once the pair cannot win.
   */
  consider(texels: Float32Array, colour0: number, colour1: number, earlyOut: boolean): number {
    if (this.fourColourOnly && colour0 < colour1) {
      const c = colour0;
      colour0 = colour1;
      colour1 = c;
    }
    if (this.quality === 'high' && this.tried.has((colour0 << 16) | colour1)) return this.bestError;
    const total = this.error.measure(texels, colour0, colour1, earlyOut ? this.bestError : Infinity);
    if (total < this.bestError) {
      this.bestError = total;
      this.bestColour0 = colour0;
      this.bestColour1 = colour1;
      this.bestIndices.set(this.error.indices);
    }
    return total;
  }

  /** Quantises e0/e1 to 565 in the order the mode needs and tries the pair. */
  considerEndpoints(texels: Float32Array, fourColour: boolean, earlyOut: boolean): number {
    let a = nearest565(this.e0[0], this.e0[1], this.e0[2]);
    let b = nearest565(this.e1[0], this.e1[1], this.e1[2]);
    if (a === b) {
      // Both ends rounded to one code, so the block would be one colour. Bracket the texels'
      // mean with the codes just below and above it instead, which keeps a palette between.
      [a, b] = bracket565((this.e0[0] + this.e1[0]) / 2, (this.e0[1] + this.e1[1]) / 2, (this.e0[2] + this.e1[2]) / 2);
    }
    return fourColour
      ? this.consider(texels, Math.max(a, b), Math.min(a, b), earlyOut)
      : this.consider(texels, Math.min(a, b), Math.max(a, b), earlyOut);
  }

  /**
   * Tries the endpoints in e0/e1 in one block mode; if they make the best block so far, refits
   * them by least squares for its indices, up to `refits` times while that keeps winning. A
   * pair that loses is not refitted: measured, its refits seldom win, and `high` tries many.
   */
  fitMode(texels: Float32Array, fourColour: boolean, refits: number): void {
    let before = this.bestError;
    this.considerEndpoints(texels, fourColour, true);
    for (let k = 0; k < refits && this.bestError < before; k++) {
      if (!leastSquaresEndpoints(this.bestIndices, texels, fourColour, this.indexSums, this.e0, this.e1)) return;
      before = this.bestError;
      this.considerEndpoints(texels, fourColour, true);
    }
  }

  /**
   * Cluster fit over the order of the last principal axis (see bc1-cluster-fit.ts): the few
   * splits with the least RGB error are each quantised, measured and refitted, since the
   * split best in RGB is not always the one best in angle.
   */
  clusterCandidates(texels: Float32Array, fourColour: boolean, sameBlock: boolean): void {
    const found = clusterFit(texels, this.projections, this.weights, fourColour, this.scratch, sameBlock);
    const ends = this.scratch.endpoints;
    for (let n = 0; n < found; n++) {
      for (let c = 0; c < 3; c++) {
        this.e0[c] = ends[6 * n + c];
        this.e1[c] = ends[6 * n + 3 + c];
      }
      this.fitMode(texels, fourColour, 2);
    }
  }

  /**
   * `high`: moves endpoint channels one code at a time while the error falls: each channel of
   * each end alone, then each channel of both ends together (which shifts the whole palette).
   */
  searchNeighbours(texels: Float32Array): void {
    for (let round = 0; round < 8; round++) {
      const before = this.bestError;
      for (let f = 0; f < 3; f++) {
        const mask = FIELD_MASKS[f];
        const unit = FIELD_UNITS[f];
        for (let direction = -1; direction <= 1; direction += 2) {
          const c0 = this.bestColour0,
            c1 = this.bestColour1;
          const f0 = (c0 & mask) + direction * unit,
            f1 = (c1 & mask) + direction * unit;
          const in0 = f0 >= 0 && f0 <= mask,
            in1 = f1 >= 0 && f1 <= mask;
          if (in0) this.consider(texels, (c0 & ~mask) | f0, c1, true);
          if (in1) this.consider(texels, c0, (c1 & ~mask) | f1, true);
          if (in0 && in1) this.consider(texels, (c0 & ~mask) | f0, (c1 & ~mask) | f1, true);
        }
      }
      if (!(this.bestError < before)) break;
    }
  }
}
