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
 * 5. `high` only, for normals: the worst texel kept in check (WORST_LEVEL, polishWorst), since
 *    a sum of angles will let one texel at a sharp rim go 59° off to serve its fifteen
 *    neighbours a little better, where a squared RGB error (libsquish's) would not.
 * A block of one colour gets the exact optimum from per-channel tables instead.
 *
 * For normal maps the error of a candidate is angular (see BC1Metric and BC1Objective). `high`
 * tries every pair `fast` tries, and keeps `fast`'s block whenever it has the smaller sum of
 * angles, so `high` is never worse than `fast` block by block in the objective but where step 5
 * pays for a lone texel.
 *
 * This file is the search; the real-valued endpoint fits (principal axis, least-squares refit)
 * are in bc1-endpoints.ts, the cluster fits in bc1-cluster-fit.ts, the block's bytes in
 * bc1-pack.ts. The encoder holds its scratch memory, so encoding a block allocates nothing.
 */
import { blocksAcross, readBlock, readNormalBlock, unpackNormal } from './blocks';
import { BC1_BLOCK_BYTES } from './bc1';
import { clusterFit, createClusterScratch, createQuantisedFitScratch, quantisedClusterFit } from './bc1-cluster-fit';
import { BlockAxis, leastSquaresEndpoints as leastSquaresEndpoints_ } from './bc1-endpoints';
import { nearest565 as nearest565_, solidColourPair, writeBC1Block } from './bc1-pack';
import { TriedPairs } from './bc1-tried-pairs';
import { bracket565, EXPAND5 as EXPAND5_, EXPAND6 as EXPAND6_ } from './rgb565';

// Module-local handles on the 565 tables and the functions called per candidate: a bundler's
// (or tsx's) live import bindings can cost a property read per use.
const EXPAND5 = EXPAND5_, EXPAND6 = EXPAND6_;
const nearest565 = nearest565_, leastSquaresEndpoints = leastSquaresEndpoints_;

export type BC1Quality = 'fast' | 'high';

/**
 * What "error" means when the encoder compares candidate blocks:
 * - `rgb`: the weighted squared error of the colour channels (`weights`);
 * - `normal`: the texels are normals; the angle between each source normal and the decoded
 *   entry after ×2−1 and normalising (see BC1Objective for how the angles add up);
 * - `normal-xy`: the same, with z rebuilt from x and y as the Z-stripped shader does.
 */
export type BC1Metric = 'rgb' | 'normal' | 'normal-xy';

/**
 * How the angles of a block's 16 texels add up, for the normal metrics:
 * - `mean` (the default): their sum, so the encoder minimises the mean angular error, which is
 *   what the benchmark and the workbench measure. Each angle θ is taken as the chord
 *   ‖n − n̂‖ = 2·sin(θ/2) = sqrt(2 − 2·cos θ), a square root instead of an arccosine, within
 *   θ²/24 of θ relatively (0.03 % at 5°);
 * - `worst`: Σ (1 − cos θ) plus WORST_WEIGHT times the block's worst texel, which trades a
 *   higher mean for a smaller worst texel at sharp rims (the cost is in `npm run bench:encode`).
 */
export type BC1Objective = 'mean' | 'worst';

export interface BC1EncodeOptions {
  /** Effort: `fast` (axis, inset, one refit) or `high` (cluster fit, more refits, a 565 search). */
  quality?: BC1Quality;
  /** Weights of the channels, for the principal axis and the `rgb` metric; [1, 1, 0] ignores blue. */
  weights?: readonly [number, number, number];
  metric?: BC1Metric;
  objective?: BC1Objective;
  /** For BC3's colour half, which GPUs always decode in four-colour mode. */
  fourColourOnly?: boolean;
  /** Called every few block rows with the fraction of the image done. */
  onProgress?: (fraction: number) => void;
  /**
   * The unit normals the texels were made from (width × height × 3), for the normal metrics:
   * the encoder then aims at them rather than at their 8-bit rounding.
   */
  normals?: Float32Array;
}

/**
 * The `worst` objective adds the block's worst texel this many more times: minimising the plain
 * sum lets one texel at a sharp rim go 55° wrong to gain a little everywhere else. Rebuilding z
 * magnifies a steep texel's error by about 1/z, so the Z-stripped metric weighs it more.
 */
const WORST_WEIGHT: Readonly<Record<Exclude<BC1Metric, 'rgb'>, number>> = { normal: 4, 'normal-xy': 6 };
/** Masks and one-step increments of the red, green and blue fields of a 565 code. */
const FIELD_MASKS = [0xf800, 0x07e0, 0x001f];
const FIELD_UNITS = [0x0800, 0x0020, 0x0001];
/**
 * `high` with the mean objective keeps the worst texel in check (measured on the maps of
 * bench:encode, where these keep it no worse than libsquish's cluster fit for a mean that moves
 * in the third or fourth digit):
 * - a block goes back to `fast`'s when its worst texel is beyond WORST_LEVEL (radians) and beyond
 *   `fast`'s: one texel that far off shows;
 * - it also goes back when `fast`'s worst texel is smaller and `fast`'s sum of angles is at most
 *   FAST_TRADE times that difference larger (on the noise map the search's last hundredths of a
 *   degree of mean pushed single texels to 13.5° where `fast` had 7.5°);
 * - a block whose worst texel is still beyond WORST_LEVEL, alone, is polished (see polishWorst
 *   and OUTLIER): a wider search for the least sum of angles with no texel beyond the level.
 */
const WORST_LEVEL = (45 * Math.PI) / 180;
const FAST_TRADE = 1.5;
/**
 * polishWorst takes only a lone texel far off: the block's worst beyond OUTLIER times the mean of
 * its other fifteen. It keeps the new pair when its sum of angles grew by at most `trade` times
 * the fall of the worst texel's excess over WORST_LEVEL, where `trade` is POLISH_TRADE_SLOPE per
 * unit of that ratio above OUTLIER, at most POLISH_TRADE: a rim texel 59° off beside fifteen at
 * 4° (the bumps map) is worth a lot; a block of steep, unrelated normals, far off everywhere (the
 * rough map of the unit tests), little, or polishing would cost more mean than `high` gains over
 * `fast` there.
 */
const OUTLIER = 3;
const POLISH_TRADE_SLOPE = 8;
const POLISH_TRADE = 32;
/** The polishing search's weight of the worst chord's excess over WORST_LEVEL's chord. */
const POLISH_WEIGHT = 64;
const WORST_LEVEL_CHORD = 2 * Math.sin(WORST_LEVEL / 2);
/** How many of the cluster fit's best splits `high` quantises and measures, per mode. */
const CLUSTER_CANDIDATES = 4;
/** 8-bit channel value → component of the unpacked normal, c / 255 · 2 − 1. */
const UNPACK = Float64Array.from({ length: 256 }, (_, c) => (c / 255) * 2 - 1);

export class BC1BlockEncoder {
  private readonly weights: Float64Array;
  /** Square roots of the weights: the weighted space's scale per channel. */
  private readonly sr: number;
  private readonly sg: number;
  private readonly sb: number;
  private readonly quality: BC1Quality;
  private readonly metric: BC1Metric;
  private readonly objective: BC1Objective;
  private readonly fourColourOnly: boolean;
  private readonly worstWeight: number;
  /**
   * While a block is polished (see polishWorst), POLISH_WEIGHT: the objective is then the sum of
   * chords plus this times the worst chord's excess over WORST_LEVEL_CHORD.
   */
  private polishWeight = 0;
  /** Unit source normals of the block, for the normal metrics. */
  private readonly targets = new Float64Array(48);
  /** The block's texels, for encodeImageBlock, and its normals when it hangs over an edge. */
  private readonly texels = new Float32Array(48);
  private readonly edgeNormals = new Float32Array(48);
  /** Unit normals of the four palette entries, for the normal metrics. */
  private readonly entryNormals = new Float64Array(12);
  private readonly palette = new Int32Array(12);
  private readonly indices = new Uint8Array(16);
  private readonly bestIndices = new Uint8Array(16);
  private readonly fastIndices = new Uint8Array(16);
  /** The mean's block while polishWorst searches, to go back to. */
  private readonly savedIndices = new Uint8Array(16);
  /** Per index: Σr, Σg, Σb and the count, for the least-squares refit. */
  private readonly indexSums = new Float64Array(16);
  private readonly e0 = new Float64Array(3);
  private readonly e1 = new Float64Array(3);
  /** Texels' positions along the principal axis (for cluster fit). */
  private readonly projections = new Float64Array(16);
  private readonly axis: BlockAxis;
  private readonly scratch = createClusterScratch(CLUSTER_CANDIDATES);
  private readonly quantisedScratch = createQuantisedFitScratch();
  private readonly quantisedEnds = new Float64Array(6);
  /** The pairs `high` has tried in this block (see TriedPairs). */
  private readonly tried = new TriedPairs();
  private bestError = Infinity;
  private worstAngle = 0;
  private bestColour0 = 0;
  private bestColour1 = 0;

  constructor(options: BC1EncodeOptions = {}) {
    const [r, g, b] = options.weights ?? [1, 1, 1];
    this.weights = new Float64Array([r, g, b]);
    this.sr = Math.sqrt(r); this.sg = Math.sqrt(g); this.sb = Math.sqrt(b);
    this.axis = new BlockAxis(this.sr, this.sg, this.sb);
    this.quality = options.quality ?? 'fast';
    this.metric = options.metric ?? 'rgb';
    this.objective = options.objective ?? 'mean';
    this.fourColourOnly = options.fourColourOnly ?? false;
    this.worstWeight = this.metric === 'rgb' || this.objective === 'mean' ? 0 : WORST_WEIGHT[this.metric];
  }

  /**
   * Encodes 16 RGB texels (48 floats, 0..255) into out[offset..offset+7]. `normals` (48 floats,
   * unit vectors), for the normal metrics, are the directions the texels stand for; without
   * them the texels are unpacked as the shader would.
   */
  encode(texels: Float32Array, out: Uint8Array, offset: number, normals?: Float32Array): void {
    if (this.metric !== 'rgb') {
      const t = this.targets;
      if (normals) {
        for (let i = 0; i < 48; i++) t[i] = normals[i];
      } else {
        for (let i = 0; i < 16; i++) unpackNormal(texels[3 * i], texels[3 * i + 1], texels[3 * i + 2], this.metric === 'normal-xy', t, 3 * i);
      }
    }
    this.encodeTargets(texels, out, offset);
  }

  /**
   * Encodes block (bx, by) of an RGBA8 image (and of its unit normals, width × height × 3, for
   * the normal metrics) into out[offset..offset+7]: encode() with the block read straight into
   * the encoder's own arrays.
   */
  encodeImageBlock(rgba: Uint8Array, normals: Float32Array | undefined, width: number, height: number, bx: number, by: number, out: Uint8Array, offset: number): void {
    const texels = this.texels;
    if (bx * 4 + 3 >= width || by * 4 + 3 >= height) {
      // A block over the edge (rare): clamped reads.
      readBlock(rgba, width, height, bx, by, texels);
      if (!normals) return this.encode(texels, out, offset);
      readNormalBlock(normals, width, height, bx, by, this.edgeNormals);
      return this.encode(texels, out, offset, this.edgeNormals);
    }
    const t = this.targets;
    const aim = normals !== undefined && this.metric !== 'rgb';
    for (let y = 0; y < 4; y++) {
      const row = (by * 4 + y) * width + bx * 4;
      for (let x = 0, s = 4 * row, n = 3 * row, o = 12 * y; x < 4; x++, s += 4, n += 3, o += 3) {
        texels[o] = rgba[s]; texels[o + 1] = rgba[s + 1]; texels[o + 2] = rgba[s + 2];
        if (aim) { t[o] = normals[n]; t[o + 1] = normals[n + 1]; t[o + 2] = normals[n + 2]; }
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
    const texels = this.texels, t = this.targets;
    const blue = this.metric === 'normal';
    const inside = bx * 4 + 3 < width && by * 4 + 3 < height;
    for (let y = 0, o = 0; y < 4; y++) {
      const sy = inside ? by * 4 + y : Math.min(by * 4 + y, height - 1);
      for (let x = 0; x < 4; x++, o += 3) {
        const n = 3 * (sy * width + (inside ? bx * 4 + x : Math.min(bx * 4 + x, width - 1)));
        const nx = normals[n], ny = normals[n + 1], nz = normals[n + 2];
        t[o] = nx; t[o + 1] = ny; t[o + 2] = nz;
        // toByte as encodeNormalsRGBA8 has it: (v + 0.5) | 0 is Math.round(v) on [0, 255].
        let r = (nx * 0.5 + 0.5) * 255, g = (ny * 0.5 + 0.5) * 255;
        r = r > 0 ? (r < 255 ? r : 255) : 0; g = g > 0 ? (g < 255 ? g : 255) : 0;
        texels[o] = (r + 0.5) | 0; texels[o + 1] = (g + 0.5) | 0;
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

  /** Encodes the texels, with `targets` already holding their normals for the normal metrics. */
  private encodeTargets(texels: Float32Array, out: Uint8Array, offset: number): void {
    this.bestError = Infinity;
    this.tried.clear();
    if (this.isSolid(texels)) {
      this.encodeSolid(texels);
    } else {
      // `fast`: the inset axis and one refit, in four-colour mode (normal maps almost never gain
      // from three colours). `high` starts with exactly these, so it has `fast`'s block to beat.
      this.axis.start(texels);
      this.axis.endpoints(texels, 1 / 16, 3, this.e0, this.e1, this.projections);
      this.fitMode(texels, true, 1);
      if (this.quality === 'high') this.encodeHigh(texels);
    }
    writeBC1Block(out, offset, this.bestColour0, this.bestColour1, this.bestIndices);
  }

  private encodeHigh(texels: Float32Array): void {
    const fast0 = this.bestColour0, fast1 = this.bestColour1, fastError = this.bestError;
    this.fastIndices.set(this.bestIndices);
    leastSquaresEndpoints(this.bestIndices, texels, true, this.indexSums, this.e0, this.e1);
    this.fitMode(texels, true, 5);
    this.axis.endpoints(texels, 1 / 16, 8, this.e0, this.e1, this.projections);
    this.clusterCandidates(texels, true, false);
    if (!this.fourColourOnly) {
      // The same axis (8 steps), so the same projections and order for the cluster fit.
      this.axis.endpoints(texels, 0, 8, this.e0, this.e1, this.projections);
      this.fitMode(texels, false, 6);
      this.clusterCandidates(texels, false, true);
    }
    this.searchNeighbours(texels);
    // The chord is not quite the angle: compare with `fast`'s block in exact angles, so that
    // `high`'s sum of angles is never the larger one; and `fast`'s block comes back where its
    // worst texel is worth it (see WORST_LEVEL).
    if (this.metric !== 'rgb' && this.objective === 'mean' && (fast0 !== this.bestColour0 || fast1 !== this.bestColour1)) {
      const high = this.exactAngles(this.bestColour0, this.bestColour1, this.bestIndices);
      const highWorst = this.worstAngle;
      const fast = this.exactAngles(fast0, fast1, this.fastIndices);
      const fastWorst = this.worstAngle;
      if (fast < high || highWorst > Math.max(WORST_LEVEL, fastWorst) || (highWorst > fastWorst && fast - high <= FAST_TRADE * (highWorst - fastWorst))) {
        this.bestColour0 = fast0;
        this.bestColour1 = fast1;
        this.bestError = fastError;
        this.bestIndices.set(this.fastIndices);
      }
    }
    if (this.metric === 'rgb') return;
    if (this.objective === 'mean') {
      this.polishWorst(texels);
    } else if (this.exactAngles(this.bestColour0, this.bestColour1, this.bestIndices) >= 0 && this.worstAngle > WORST_LEVEL) {
      // The worst-texel objective, where a texel is still beyond the level: the same wider
      // search, on that objective (it can only fall).
      this.widerSearch(texels);
    }
  }

  /**
   * `high`, mean objective: a block whose worst texel is beyond WORST_LEVEL is searched again for
   * the pair with the least sum of angles that keeps every texel within the level (the search's
   * objective: Σ chord + POLISH_WEIGHT × the worst chord's excess over the level's), from wider
   * starts than the mean's search, which only ever moves towards the texels it already serves:
   * the cluster fit as libsquish chooses, on quantised pairs (quantisedClusterFit), the two
   * texels farthest apart, and moves of 8, 4, 2 and 1 codes. On the bumps map, a rim texel 59°
   * off next to eleven flat ones is libsquish's 47° there only because its squared RGB error
   * gives the flat texels 14° each; this search finds 45° for less. Whether the new pair is kept:
   * see OUTLIER.
   */
  private polishWorst(texels: Float32Array): void {
    const sum = this.exactAngles(this.bestColour0, this.bestColour1, this.bestIndices);
    const worst = this.worstAngle;
    if (!(worst > WORST_LEVEL && worst > OUTLIER * (sum - worst) / 15)) return;
    const c0 = this.bestColour0, c1 = this.bestColour1, error = this.bestError;
    this.savedIndices.set(this.bestIndices);
    this.polishWeight = POLISH_WEIGHT;
    this.bestError = Infinity;
    this.tried.clear();
    this.consider(texels, c0, c1, false);
    this.axis.endpoints(texels, 1 / 16, 8, this.e0, this.e1, this.projections);
    this.fitMode(texels, true, 5);
    this.clusterCandidates(texels, true, false);
    if (!this.fourColourOnly) {
      this.axis.endpoints(texels, 0, 8, this.e0, this.e1, this.projections);
      this.fitMode(texels, false, 6);
      this.clusterCandidates(texels, false, true);
    }
    this.widerSearch(texels);
    this.polishWeight = 0;
    const polished = this.exactAngles(this.bestColour0, this.bestColour1, this.bestIndices);
    const excess = Math.max(0, this.worstAngle - WORST_LEVEL);
    // The lonelier the texel, the more the block may pay for it (see POLISH_TRADE).
    const trade = Math.min(POLISH_TRADE, POLISH_TRADE_SLOPE * (worst / ((sum - worst) / 15) - OUTLIER));
    if (this.worstAngle < worst && polished - sum <= trade * (worst - WORST_LEVEL - excess)) {
      // The objective of the mean again, for lastError.
      this.fillPalette(this.bestColour0, this.bestColour1);
      this.bestError = this.assignNormals(this.bestColour0 === this.bestColour1 ? 1 : 4, Infinity);
      return;
    }
    this.bestColour0 = c0; this.bestColour1 = c1; this.bestError = error;
    this.bestIndices.set(this.savedIndices);
  }

  /** The objective of the block last encoded (weighted squared error for `rgb`). */
  get lastError(): number {
    return this.bestError;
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
    const c0 = pair >>> 16, c1 = pair & 0xffff;
    // The colour is the 1/3 point of (c0, c1): index 2 in four-colour mode, or index 3 of the
    // swapped pair; equal codes mean every channel is exact and the mode does not matter.
    this.consider(texels, Math.max(c0, c1), Math.min(c0, c1), false);
  }

  /**
   * Tries the endpoints in e0/e1 in one block mode; if they make the best block so far, refits
   * them by least squares for its indices, up to `refits` times while that keeps winning. A
   * pair that loses is not refitted: measured, its refits seldom win, and `high` tries many.
   */
  private fitMode(texels: Float32Array, fourColour: boolean, refits: number): void {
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
  private clusterCandidates(texels: Float32Array, fourColour: boolean, sameBlock: boolean): void {
    const found = clusterFit(texels, this.projections, this.weights, fourColour, this.scratch, sameBlock);
    const ends = this.scratch.endpoints;
    for (let n = 0; n < found; n++) {
      for (let c = 0; c < 3; c++) { this.e0[c] = ends[6 * n + c]; this.e1[c] = ends[6 * n + 3 + c]; }
      this.fitMode(texels, fourColour, 2);
    }
  }

  /**
   * More starts, for an objective that weighs the worst texel: the cluster fit as libsquish
   * chooses, on quantised pairs, the two texels farthest apart, then moves of 8, 4, 2 and 1
   * codes. Needs the projections of the block's principal axis (BlockAxis.endpoints).
   */
  private widerSearch(texels: Float32Array): void {
    this.quantisedClusterCandidate(texels, true);
    if (!this.fourColourOnly) this.quantisedClusterCandidate(texels, false);
    this.farthestPair(texels);
    this.patternSearch(texels);
  }

  /** The pair libsquish's cluster fit would choose (see quantisedClusterFit), refitted if it wins. */
  private quantisedClusterCandidate(texels: Float32Array, fourColour: boolean): void {
    const ends = this.quantisedEnds;
    if (quantisedClusterFit(texels, this.projections, this.weights, fourColour, this.quantisedScratch, ends) === Infinity) return;
    for (let c = 0; c < 3; c++) { this.e0[c] = ends[c]; this.e1[c] = ends[3 + c]; }
    this.fitMode(texels, fourColour, 2);
  }

  /** The two texels farthest apart (weighted RGB) as the endpoints, in both modes. */
  private farthestPair(texels: Float32Array): void {
    const w = this.weights;
    let far = -1, a = 0, b = 0;
    for (let i = 0; i < 16; i++) {
      for (let j = i + 1; j < 16; j++) {
        const dr = texels[3 * i] - texels[3 * j], dg = texels[3 * i + 1] - texels[3 * j + 1], db = texels[3 * i + 2] - texels[3 * j + 2];
        const d = w[0] * dr * dr + w[1] * dg * dg + w[2] * db * db;
        if (d > far) { far = d; a = i; b = j; }
      }
    }
    for (let c = 0; c < 3; c++) { this.e0[c] = texels[3 * a + c]; this.e1[c] = texels[3 * b + c]; }
    this.considerEndpoints(texels, true, true);
    if (!this.fourColourOnly) this.considerEndpoints(texels, false, true);
  }

  /**
   * searchNeighbours with steps of 8, 4, 2 and 1 codes, and the two ends' channels also moved
   * apart and together: the polishing search's objective has kinks (its worst texel changes) that
   * one-code moves stall at.
   */
  private patternSearch(texels: Float32Array): void {
    for (let step = 8; step >= 1; step >>= 1) {
      for (let round = 0; round < 16; round++) {
        const before = this.bestError;
        for (let f = 0; f < 3; f++) {
          const mask = FIELD_MASKS[f];
          const unit = FIELD_UNITS[f] * step;
          for (let direction = -1; direction <= 1; direction += 2) {
            const c0 = this.bestColour0, c1 = this.bestColour1;
            const up0 = (c0 & mask) + direction * unit, up1 = (c1 & mask) + direction * unit;
            const down0 = (c0 & mask) - direction * unit, down1 = (c1 & mask) - direction * unit;
            const in0 = up0 >= 0 && up0 <= mask, in1 = up1 >= 0 && up1 <= mask;
            if (in0) this.consider(texels, (c0 & ~mask) | up0, c1, true);
            if (in1) this.consider(texels, c0, (c1 & ~mask) | up1, true);
            if (in0 && in1) this.consider(texels, (c0 & ~mask) | up0, (c1 & ~mask) | up1, true);
            if (in0 && down1 >= 0 && down1 <= mask) this.consider(texels, (c0 & ~mask) | up0, (c1 & ~mask) | down1, true);
            if (in1 && down0 >= 0 && down0 <= mask) this.consider(texels, (c0 & ~mask) | down0, (c1 & ~mask) | up1, true);
          }
        }
        if (!(this.bestError < before)) break;
      }
    }
  }

  /** Quantises e0/e1 to 565 in the order the mode needs and tries the pair. */
  private considerEndpoints(texels: Float32Array, fourColour: boolean, earlyOut: boolean): number {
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
   * `high`: moves endpoint channels one code at a time while the error falls: each channel of
   * each end alone, then each channel of both ends together (which shifts the whole palette).
   */
  private searchNeighbours(texels: Float32Array): void {
    for (let round = 0; round < 8; round++) {
      const before = this.bestError;
      for (let f = 0; f < 3; f++) {
        const mask = FIELD_MASKS[f];
        const unit = FIELD_UNITS[f];
        for (let direction = -1; direction <= 1; direction += 2) {
          const c0 = this.bestColour0, c1 = this.bestColour1;
          const f0 = (c0 & mask) + direction * unit, f1 = (c1 & mask) + direction * unit;
          const in0 = f0 >= 0 && f0 <= mask, in1 = f1 >= 0 && f1 <= mask;
          if (in0) this.consider(texels, (c0 & ~mask) | f0, c1, true);
          if (in1) this.consider(texels, c0, (c1 & ~mask) | f1, true);
          if (in0 && in1) this.consider(texels, (c0 & ~mask) | f0, (c1 & ~mask) | f1, true);
        }
      }
      if (!(this.bestError < before)) break;
    }
  }

  /**
   * Decodes the pair, gives each texel its nearest entry (into `this.indices`), and keeps the
   * pair as the best if it is. Returns the pair's error; with `earlyOut`, stops (returning at
   * least the best error, with the indices incomplete) once the pair cannot win.
   */
  private consider(texels: Float32Array, colour0: number, colour1: number, earlyOut: boolean): number {
    if (this.fourColourOnly && colour0 < colour1) { const c = colour0; colour0 = colour1; colour1 = c; }
    if (this.quality === 'high' && this.tried.has((colour0 << 16) | colour1)) return this.bestError;
    this.fillPalette(colour0, colour1);
    const entries = colour0 === colour1 ? 1 : 4;
    const limit = earlyOut ? this.bestError : Infinity;
    const total = this.metric === 'rgb' ? this.assignRGB(texels, entries, limit) : this.assignNormals(entries, limit);
    if (total < this.bestError) {
      this.bestError = total;
      this.bestColour0 = colour0;
      this.bestColour1 = colour1;
      this.bestIndices.set(this.indices);
    }
    return total;
  }

  /** The pair's four RGB entries into `palette`, as bc1Palette decodes them. */
  private fillPalette(colour0: number, colour1: number): void {
    const p = this.palette;
    const r0 = EXPAND5[colour0 >> 11], g0 = EXPAND6[(colour0 >> 5) & 63], b0 = EXPAND5[colour0 & 31];
    const r1 = EXPAND5[colour1 >> 11], g1 = EXPAND6[(colour1 >> 5) & 63], b1 = EXPAND5[colour1 & 31];
    p[0] = r0; p[1] = g0; p[2] = b0; p[3] = r1; p[4] = g1; p[5] = b1;
    if (colour0 > colour1 || this.fourColourOnly) {
      // Truncating divisions, as bc1Palette (and SwiftShader) decode: ⌊n / 3⌋ is
      // (n · 43691) >> 17 for every n below 98 304, and these are at most 765.
      p[6] = ((2 * r0 + r1) * 43691) >> 17; p[7] = ((2 * g0 + g1) * 43691) >> 17; p[8] = ((2 * b0 + b1) * 43691) >> 17;
      p[9] = ((r0 + 2 * r1) * 43691) >> 17; p[10] = ((g0 + 2 * g1) * 43691) >> 17; p[11] = ((b0 + 2 * b1) * 43691) >> 17;
    } else {
      p[6] = (r0 + r1) >> 1; p[7] = (g0 + g1) >> 1; p[8] = (b0 + b1) >> 1;
      p[9] = 0; p[10] = 0; p[11] = 0;
    }
  }

  /** Nearest entry by weighted squared RGB distance; returns the block's total. */
  private assignRGB(texels: Float32Array, entries: number, limit: number): number {
    const p = this.palette;
    const w0 = this.weights[0], w1 = this.weights[1], w2 = this.weights[2];
    let total = 0;
    for (let i = 0; i < 16; i++) {
      const r = texels[3 * i], g = texels[3 * i + 1], b = texels[3 * i + 2];
      let best = 0;
      let bestError = Infinity;
      for (let k = 0; k < entries; k++) {
        const dr = p[3 * k] - r, dg = p[3 * k + 1] - g, db = p[3 * k + 2] - b;
        const e = w0 * dr * dr + w1 * dg * dg + w2 * db * db;
        if (e < bestError) { bestError = e; best = k; }
      }
      this.indices[i] = best;
      total += bestError;
      if (total >= limit) return total;
    }
    return total;
  }

  /** The palette's entries as unit normals, the shader's way, into `entryNormals`. */
  private unpackEntries(entries: number): void {
    const p = this.palette;
    const xy = this.metric === 'normal-xy';
    for (let k = 0; k < entries; k++) {
      const x = UNPACK[p[3 * k]], y = UNPACK[p[3 * k + 1]];
      const z = xy ? Math.sqrt(Math.max(0, 1 - x * x - y * y)) : UNPACK[p[3 * k + 2]];
      const length = Math.sqrt(x * x + y * y + z * z);
      const o = 3 * k;
      if (length > 1e-9) {
        const inverse = 1 / length;
        this.entryNormals[o] = x * inverse; this.entryNormals[o + 1] = y * inverse; this.entryNormals[o + 2] = z * inverse;
      } else {
        this.entryNormals[o] = 0; this.entryNormals[o + 1] = 0; this.entryNormals[o + 2] = 1;
      }
    }
  }

  /**
   * Entry whose decoded normal is closest in angle; returns the block's objective. The hot loop
   * of the encoder: the four entries sit in locals, and the arithmetic is that of one entry at a
   * time in the same order, so the choice and the sum are the same to the last bit.
   */
  private assignNormals(entries: number, limit: number): number {
    this.unpackEntries(entries);
    const e = this.entryNormals;
    const t = this.targets;
    const indices = this.indices;
    if (entries === 4 && this.worstWeight === 0 && this.polishWeight === 0) {
      const e0x = e[0], e0y = e[1], e0z = e[2], e1x = e[3], e1y = e[4], e1z = e[5];
      const e2x = e[6], e2y = e[7], e2z = e[8], e3x = e[9], e3y = e[10], e3z = e[11];
      let total = 0;
      for (let i = 0, o = 0; i < 16; i++, o += 3) {
        const x = t[o], y = t[o + 1], z = t[o + 2];
        let best = 0, bestDot = x * e0x + y * e0y + z * e0z;
        const d1 = x * e1x + y * e1y + z * e1z;
        if (d1 > bestDot) { bestDot = d1; best = 1; }
        const d2 = x * e2x + y * e2y + z * e2z;
        if (d2 > bestDot) { bestDot = d2; best = 2; }
        const d3 = x * e3x + y * e3y + z * e3z;
        if (d3 > bestDot) { bestDot = d3; best = 3; }
        indices[i] = best;
        const chord = 2 - 2 * bestDot;
        total += Math.sqrt(chord > 0 ? chord : 0);
        if (total >= limit) return total;
      }
      return total;
    }
    const mean = this.worstWeight === 0;
    const polish = this.polishWeight;
    let total = 0;
    let worst = 0;
    for (let i = 0; i < 16; i++) {
      const x = t[3 * i], y = t[3 * i + 1], z = t[3 * i + 2];
      let best = 0, bestDot = x * e[0] + y * e[1] + z * e[2];
      for (let k = 1; k < entries; k++) {
        const d = x * e[3 * k] + y * e[3 * k + 1] + z * e[3 * k + 2];
        if (d > bestDot) { bestDot = d; best = k; }
      }
      indices[i] = best;
      if (polish > 0) {
        const chord = Math.sqrt(Math.max(0, 2 - 2 * bestDot));
        total += chord;
        if (chord > worst) worst = chord;
        const excess = worst > WORST_LEVEL_CHORD ? worst - WORST_LEVEL_CHORD : 0;
        if (total + polish * excess >= limit) return total + polish * excess;
      } else if (mean) {
        total += Math.sqrt(Math.max(0, 2 - 2 * bestDot));
        if (total >= limit) return total;
      } else {
        total += 1 - bestDot;
        if (1 - bestDot > worst) worst = 1 - bestDot;
      }
    }
    if (polish > 0) return total + polish * (worst > WORST_LEVEL_CHORD ? worst - WORST_LEVEL_CHORD : 0);
    return total + this.worstWeight * worst;
  }

  /** Σ of the exact angles (radians) of a pair with its indices; the largest to worstAngle. */
  private exactAngles(colour0: number, colour1: number, indices: Uint8Array): number {
    this.fillPalette(colour0, colour1);
    this.unpackEntries(4);
    const e = this.entryNormals, t = this.targets;
    let total = 0, worst = 0;
    for (let i = 0; i < 16; i++) {
      const k = 3 * indices[i];
      const d = t[3 * i] * e[k] + t[3 * i + 1] * e[k + 1] + t[3 * i + 2] * e[k + 2];
      const angle = Math.acos(Math.min(1, Math.max(-1, d)));
      total += angle;
      if (angle > worst) worst = angle;
    }
    this.worstAngle = worst;
    return total;
  }

}

/**
 * Encodes an RGBA8 image (alpha ignored) to BC1. `weights` weigh the squared error per channel:
 * a normal map wants equal weights, a Z-stripped one [1, 1, 0] (its blue is rebuilt, not read).
 */
export function encodeBC1(
  rgba: Uint8Array,
  width: number,
  height: number,
  options: BC1EncodeOptions = {},
): Uint8Array {
  const bw = blocksAcross(width);
  const bh = blocksAcross(height);
  const out = new Uint8Array(bw * bh * BC1_BLOCK_BYTES);
  const encoder = new BC1BlockEncoder(options);
  if (options.normals && options.normals.length !== width * height * 3) {
    throw new RangeError(`encodeBC1: ${options.normals.length / 3} normals for a ${width}×${height} image.`);
  }
  for (let by = 0; by < bh; by++) {
    for (let bx = 0; bx < bw; bx++) encoder.encodeImageBlock(rgba, options.normals, width, height, bx, by, out, (by * bw + bx) * BC1_BLOCK_BYTES);
    if (options.onProgress && (by % 8 === 7 || by === bh - 1)) options.onProgress((by + 1) / bh);
  }
  return out;
}

/**
 * Encodes a field of unit normals to BC1 for a normal metric (`normal`, or `normal-xy` for the
 * Z-stripped map): the bytes encodeBC1 makes from encodeNormalsRGBA8's image of the field (blue
 * zeroed for `normal-xy`), aiming at the normals themselves, without making that image.
 */
export function encodeBC1Normals(
  field: { width: number; height: number; normals: Float32Array },
  options: Omit<BC1EncodeOptions, 'normals' | 'weights' | 'fourColourOnly'> & { metric: Exclude<BC1Metric, 'rgb'> },
): Uint8Array {
  const { width, height, normals } = field;
  if (normals.length !== width * height * 3) {
    throw new RangeError(`encodeBC1Normals: ${normals.length / 3} normals for a ${width}×${height} image.`);
  }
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
