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
 * 4. `high` only: a local search that moves each endpoint channel one 565 step at a time,
 *    since rounding the real-valued optimum to 565 is not the best 565 pair.
 * A block of one colour gets the exact optimum from per-channel tables instead.
 *
 * The encoder holds its scratch memory, so encoding a block allocates nothing.
 */
import { blocksAcross, readBlock } from './blocks';
import { BC1_BLOCK_BYTES, bc1Palette } from './bc1';
import { clusterFit, createClusterScratch } from './bc1-cluster-fit';
import { bracket565, pack565, EXPAND5, EXPAND6 } from './rgb565';

export type BC1Quality = 'fast' | 'high';

/**
 * What "error" means when the encoder compares candidate blocks:
 * - `rgb`: the weighted squared error of the colour channels (`weights`);
 * - `normal`: the texels are normals; 1 − cos of the angle between each source normal and the
 *   decoded entry after ×2−1 and normalising (≈ angle² / 2), summed, plus the worst texel again;
 * - `normal-xy`: the same, with z rebuilt from x and y as the Z-stripped shader does.
 */
export type BC1Metric = 'rgb' | 'normal' | 'normal-xy';

export interface BC1EncodeOptions {
  /** Effort: `fast` (axis, inset, one refit) or `high` (more refits and a 565 search). */
  quality?: BC1Quality;
  /** Weights of the channels, for the principal axis and the `rgb` metric; [1, 1, 0] ignores blue. */
  weights?: readonly [number, number, number];
  metric?: BC1Metric;
  /** For BC3's colour half, which GPUs always decode in four-colour mode. */
  fourColourOnly?: boolean;
  /** Called every few block rows with the fraction of the image done. */
  onProgress?: (fraction: number) => void;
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
 * The normal metrics add the block's worst texel this many more times: minimising the plain sum
 * lets one texel at a sharp rim go 55° wrong to gain a little everywhere else. Rebuilding z
 * magnifies a steep texel's error by about 1/z, so the Z-stripped metric weighs it more.
 * Measured with `npm run bench:encode` (4 maps, 256²): plain 4 → worst 43° (from 55°) for a 5 %
 * higher mean; Z-stripped 6 → worst 38° (from 52°) for 5 %.
 */
const WORST_WEIGHT: Readonly<Record<Exclude<BC1Metric, 'rgb'>, number>> = { normal: 4, 'normal-xy': 6 };
const ALPHA_FOUR = [1, 0, 2 / 3, 1 / 3];
const ALPHA_THREE = [1, 0, 1 / 2, 0];
/** Masks and one-step increments of the red, green and blue fields of a 565 code. */
const FIELD_MASKS = [0xf800, 0x07e0, 0x001f];
const FIELD_UNITS = [0x0800, 0x0020, 0x0001];

export class BC1BlockEncoder {
  private readonly weights: Float64Array;
  private readonly quality: BC1Quality;
  private readonly metric: BC1Metric;
  private readonly fourColourOnly: boolean;
  private readonly worstWeight: number;
  /** Unit source normals of the block, for the normal metrics. */
  private readonly targets = new Float64Array(48);
  /** Unit normals of the four palette entries, for the normal metrics. */
  private readonly entryNormals = new Float64Array(12);
  private readonly palette = new Int32Array(16);
  private readonly indices = new Uint8Array(16);
  private readonly bestIndices = new Uint8Array(16);
  private readonly e0 = new Float64Array(3);
  /** Texels' positions along the principal axis, and their order along it (for cluster fit). */
  private readonly projections = new Float64Array(16);
  private readonly scratch = createClusterScratch();
  private readonly e1 = new Float64Array(3);
  private bestError = Infinity;
  private bestColour0 = 0;
  private bestColour1 = 0;

  constructor(options: BC1EncodeOptions = {}) {
    const [r, g, b] = options.weights ?? [1, 1, 1];
    this.weights = new Float64Array([r, g, b]);
    this.quality = options.quality ?? 'fast';
    this.metric = options.metric ?? 'rgb';
    this.fourColourOnly = options.fourColourOnly ?? false;
    this.worstWeight = this.metric === 'rgb' ? 0 : WORST_WEIGHT[this.metric];
  }

  /** Encodes 16 RGB texels (48 floats, 0..255) into out[offset..offset+7]. */
  encode(texels: Float32Array, out: Uint8Array, offset: number): void {
    this.bestError = Infinity;
    if (this.metric !== 'rgb') {
      for (let i = 0; i < 16; i++) unpackNormal(texels[3 * i], texels[3 * i + 1], texels[3 * i + 2], this.metric === 'normal-xy', this.targets, 3 * i);
    }
    if (this.isSolid(texels)) {
      this.encodeSolid(texels);
    } else {
      this.principalAxisEndpoints(texels, 1 / 16);
      if (this.quality === 'high') {
        this.fitMode(texels, true, 6);
        if (this.clusterFit(texels, true)) this.fitMode(texels, true, 2);
        if (!this.fourColourOnly) {
          this.principalAxisEndpoints(texels, 0);
          this.fitMode(texels, false, 6);
          if (this.clusterFit(texels, false)) this.fitMode(texels, false, 2);
        }
        this.searchNeighbours(texels);
      } else {
        // `fast` skips the three-colour mode: normal maps almost never gain from it.
        this.fitMode(texels, true, 1);
      }
    }
    this.write(out, offset);
  }

  /** Weighted squared error of the block last encoded. */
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
    single5 ??= singleColourTable(EXPAND5);
    single6 ??= singleColourTable(EXPAND6);
    const r = Math.round(texels[0]);
    const g = Math.round(texels[1]);
    const b = Math.round(texels[2]);
    const c0 = (single5[2 * r] << 11) | (single6[2 * g] << 5) | single5[2 * b];
    const c1 = (single5[2 * r + 1] << 11) | (single6[2 * g + 1] << 5) | single5[2 * b + 1];
    // The colour is the 1/3 point of (c0, c1): index 2 in four-colour mode, or index 3 of the
    // swapped pair; equal codes mean every channel is exact and the mode does not matter.
    this.consider(texels, Math.max(c0, c1), Math.min(c0, c1));
  }

  /**
   * Starts from the endpoints in e0/e1, then refits them by least squares for the indices they
   * give, up to `refits` times, in one block mode. Every pair tried competes for the best.
   */
  private fitMode(texels: Float32Array, fourColour: boolean, refits: number): void {
    let error = this.considerEndpoints(texels, fourColour);
    for (let k = 0; k < refits; k++) {
      if (!this.leastSquares(texels, fourColour)) return;
      const refitted = this.considerEndpoints(texels, fourColour);
      if (!(refitted < error)) return;
      error = refitted;
    }
  }

  /** Ends of the principal axis of the texels, pulled in by `inset` of the range at each end. */
  private principalAxisEndpoints(texels: Float32Array, inset: number): void {
    const w = this.weights;
    let mr = 0, mg = 0, mb = 0;
    for (let i = 0; i < 48; i += 3) {
      mr += texels[i]; mg += texels[i + 1]; mb += texels[i + 2];
    }
    mr /= 16; mg /= 16; mb /= 16;
    // Covariance in the weighted space, where distance is the error the encoder minimises.
    const sr = Math.sqrt(w[0]), sg = Math.sqrt(w[1]), sb = Math.sqrt(w[2]);
    let rr = 0, rg = 0, rb = 0, gg = 0, gb = 0, bb = 0;
    for (let i = 0; i < 48; i += 3) {
      const r = (texels[i] - mr) * sr, g = (texels[i + 1] - mg) * sg, b = (texels[i + 2] - mb) * sb;
      rr += r * r; rg += r * g; rb += r * b; gg += g * g; gb += g * b; bb += b * b;
    }
    // Power iteration, started from the covariance row of largest norm (never orthogonal
    // to the dominant axis unless the texels are all equal).
    let ar = rr, ag = rg, ab = rb;
    if (rg * rg + gg * gg + gb * gb > ar * ar + ag * ag + ab * ab) { ar = rg; ag = gg; ab = gb; }
    if (rb * rb + gb * gb + bb * bb > ar * ar + ag * ag + ab * ab) { ar = rb; ag = gb; ab = bb; }
    for (let k = 0; k < 8; k++) {
      const nr = rr * ar + rg * ag + rb * ab;
      const ng = rg * ar + gg * ag + gb * ab;
      const nb = rb * ar + gb * ag + bb * ab;
      const len = Math.hypot(nr, ng, nb);
      if (!(len > 1e-12)) break;
      ar = nr / len; ag = ng / len; ab = nb / len;
    }
    const len = Math.hypot(ar, ag, ab);
    if (len > 1e-12) { ar /= len; ag /= len; ab /= len; } else { ar = sr; ag = sg; ab = sb; }
    let tMin = Infinity, tMax = -Infinity;
    for (let i = 0; i < 48; i += 3) {
      const t = (texels[i] - mr) * sr * ar + (texels[i + 1] - mg) * sg * ag + (texels[i + 2] - mb) * sb * ab;
      this.projections[i / 3] = t;
      if (t < tMin) tMin = t;
      if (t > tMax) tMax = t;
    }
    const pull = (tMax - tMin) * inset;
    tMin += pull; tMax -= pull;
    // Back from the weighted space; a channel of weight 0 stays at its mean.
    const dr = sr > 0 ? ar / sr : 0, dg = sg > 0 ? ag / sg : 0, db = sb > 0 ? ab / sb : 0;
    this.e0[0] = mr + tMax * dr; this.e0[1] = mg + tMax * dg; this.e0[2] = mb + tMax * db;
    this.e1[0] = mr + tMin * dr; this.e1[1] = mg + tMin * dg; this.e1[2] = mb + tMin * db;
  }

  /**
   * Least-squares endpoints for the indices in `this.indices`: the 2×2 normal equations of
   * Σ‖αᵢ·e0 + (1−αᵢ)·e1 − xᵢ‖², solved per channel. False when the indices leave it singular.
   */
  private leastSquares(texels: Float32Array, fourColour: boolean): boolean {
    const alphaOf = fourColour ? ALPHA_FOUR : ALPHA_THREE;
    const indices = this.indices;
    let aa = 0, bb = 0, ab = 0;
    const x0 = this.e0, x1 = this.e1;
    x0.fill(0); x1.fill(0);
    for (let i = 0; i < 16; i++) {
      if (!fourColour && indices[i] === 3) continue; // black is fixed, not fitted
      const alpha = alphaOf[indices[i]];
      const beta = 1 - alpha;
      aa += alpha * alpha; bb += beta * beta; ab += alpha * beta;
      for (let c = 0; c < 3; c++) {
        x0[c] += alpha * texels[3 * i + c];
        x1[c] += beta * texels[3 * i + c];
      }
    }
    const det = aa * bb - ab * ab;
    if (!(Math.abs(det) > 1e-9)) return false;
    for (let c = 0; c < 3; c++) {
      const p = x0[c], q = x1[c];
      x0[c] = (bb * p - ab * q) / det;
      x1[c] = (aa * q - ab * p) / det;
    }
    return true;
  }

  /** Cluster fit over the order of the last principal axis (see bc1-cluster-fit.ts); endpoints to e0/e1. */
  private clusterFit(texels: Float32Array, fourColour: boolean): boolean {
    return clusterFit(texels, this.projections, this.weights, fourColour, this.e0, this.e1, this.scratch);
  }

  /** Quantises e0/e1 to 565 in the order the mode needs and tries the pair. */
  private considerEndpoints(texels: Float32Array, fourColour: boolean): number {
    let a = pack565(this.e0[0], this.e0[1], this.e0[2]);
    let b = pack565(this.e1[0], this.e1[1], this.e1[2]);
    if (a === b) {
      // Both ends rounded to one code, so the block would be one colour. Bracket the texels'
      // mean with the codes just below and above it instead, which keeps a palette between.
      [a, b] = bracket565((this.e0[0] + this.e1[0]) / 2, (this.e0[1] + this.e1[1]) / 2, (this.e0[2] + this.e1[2]) / 2);
    }
    return fourColour
      ? this.consider(texels, Math.max(a, b), Math.min(a, b))
      : this.consider(texels, Math.min(a, b), Math.max(a, b));
  }

  /** `high`: moves one endpoint channel by one code at a time while the error falls. */
  private searchNeighbours(texels: Float32Array): void {
    for (let round = 0; round < 8; round++) {
      const before = this.bestError;
      for (let end = 0; end < 2; end++) {
        for (let f = 0; f < 3; f++) {
          const mask = FIELD_MASKS[f];
          const unit = FIELD_UNITS[f];
          for (let direction = -1; direction <= 1; direction += 2) {
            const c = end === 0 ? this.bestColour0 : this.bestColour1;
            const field = (c & mask) + direction * unit;
            if (field < 0 || field > mask) continue;
            const moved = (c & ~mask) | field;
            if (end === 0) this.consider(texels, moved, this.bestColour1);
            else this.consider(texels, this.bestColour0, moved);
          }
        }
      }
      if (!(this.bestError < before)) break;
    }
  }

  /**
   * Decodes the pair, gives each texel its nearest entry (into `this.indices`), and keeps the
   * pair as the best if it is. Returns the pair's error.
   */
  private consider(texels: Float32Array, colour0: number, colour1: number): number {
    if (this.fourColourOnly && colour0 < colour1) [colour0, colour1] = [colour1, colour0];
    bc1Palette(colour0, colour1, this.palette, { forceFourColour: this.fourColourOnly });
    const entries = colour0 === colour1 ? 1 : 4;
    const total = this.metric === 'rgb' ? this.assignRGB(texels, entries) : this.assignNormals(entries);
    if (total < this.bestError) {
      this.bestError = total;
      this.bestColour0 = colour0;
      this.bestColour1 = colour1;
      this.bestIndices.set(this.indices);
    }
    return total;
  }

  /** Nearest entry by weighted squared RGB distance; returns the block's total. */
  private assignRGB(texels: Float32Array, entries: number): number {
    const p = this.palette;
    const w = this.weights;
    let total = 0;
    for (let i = 0; i < 16; i++) {
      const r = texels[3 * i], g = texels[3 * i + 1], b = texels[3 * i + 2];
      let best = 0;
      let bestError = Infinity;
      for (let k = 0; k < entries; k++) {
        const dr = p[4 * k] - r, dg = p[4 * k + 1] - g, db = p[4 * k + 2] - b;
        const e = w[0] * dr * dr + w[1] * dg * dg + w[2] * db * db;
        if (e < bestError) { bestError = e; best = k; }
      }
      this.indices[i] = best;
      total += bestError;
    }
    return total;
  }

  /** Entry whose decoded normal is closest in angle; returns Σ (1 − cos) plus WORST_WEIGHT × the worst. */
  private assignNormals(entries: number): number {
    const p = this.palette;
    const e = this.entryNormals;
    const xy = this.metric === 'normal-xy';
    for (let k = 0; k < entries; k++) unpackNormal(p[4 * k], p[4 * k + 1], p[4 * k + 2], xy, e, 3 * k);
    const t = this.targets;
    let total = 0;
    let worst = 0;
    for (let i = 0; i < 16; i++) {
      const x = t[3 * i], y = t[3 * i + 1], z = t[3 * i + 2];
      let best = 0, bestDot = -Infinity;
      for (let k = 0; k < entries; k++) {
        const d = x * e[3 * k] + y * e[3 * k + 1] + z * e[3 * k + 2];
        if (d > bestDot) { bestDot = d; best = k; }
      }
      this.indices[i] = best;
      total += 1 - bestDot;
      if (1 - bestDot > worst) worst = 1 - bestDot;
    }
    return total + this.worstWeight * worst;
  }

  private write(out: Uint8Array, offset: number): void {
    const c0 = this.bestColour0;
    const c1 = this.bestColour1;
    out[offset] = c0 & 255; out[offset + 1] = c0 >> 8;
    out[offset + 2] = c1 & 255; out[offset + 3] = c1 >> 8;
    let bits = 0;
    for (let i = 15; i >= 0; i--) bits = (bits << 2) | this.bestIndices[i];
    out[offset + 4] = bits & 255; out[offset + 5] = (bits >>> 8) & 255;
    out[offset + 6] = (bits >>> 16) & 255; out[offset + 7] = (bits >>> 24) & 255;
  }
}

/**
 * The unit normal an 8-bit texel stands for, as the shader reads it: ×2−1, then normalise, or
 * (`xy`) rebuild z = sqrt(max(0, 1 − x² − y²)) first. A texel with no direction gives +z.
 */
function unpackNormal(r: number, g: number, b: number, xy: boolean, out: Float64Array, o: number): void {
  const x = (r / 255) * 2 - 1;
  const y = (g / 255) * 2 - 1;
  const z = xy ? Math.sqrt(Math.max(0, 1 - x * x - y * y)) : (b / 255) * 2 - 1;
  const length = Math.sqrt(x * x + y * y + z * z);
  if (length > 1e-9) {
    out[o] = x / length; out[o + 1] = y / length; out[o + 2] = z / length;
  } else {
    out[o] = 0; out[o + 1] = 0; out[o + 2] = 1;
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
  const texels = new Float32Array(48);
  for (let by = 0; by < bh; by++) {
    for (let bx = 0; bx < bw; bx++) {
      readBlock(rgba, width, height, bx, by, texels);
      encoder.encode(texels, out, (by * bw + bx) * BC1_BLOCK_BYTES);
    }
    if (options.onProgress && (by % 8 === 7 || by === bh - 1)) options.onProgress((by + 1) / bh);
  }
  return out;
}
