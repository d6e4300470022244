/**
 * The ETC2 RGB block encoder (format and modes: see etc2.ts).
 *
 * Per block it builds one candidate of each mode family and keeps the one whose *decoded* block
 * (decoded by decodeETC2Block itself, so the encoder cannot disagree with the decoder) has the
 * smallest error:
 * - individual and differential (ETC1): for each flip, each sub-block's mean colour as the base,
 *   every intensity table; `high` then moves each base channel one step at a time while it helps
 *   and, where the two differential bases are too far apart, pulls one towards the other;
 * - planar: the least-squares plane through the texels, channel by channel, rounded to 676;
 *   `high` moves each of its nine values one step at a time while it helps;
 * - T and H: the texels split in two along their principal axis, each half's mean a 444 colour,
 *   every distance (`high` also a 2-means split, then a one-step search on both colours of the
 *   best T and the best H, with the neighbouring distances).
 *
 * What "error" means follows the BC1 encoder (bc1-block-error.ts): `rgb` is the weighted squared
 * colour error; `normal` is 1 − cos of the angle between the source normal and the decoded
 * texel after ×2−1 and normalising; `normal-xy` rebuilds z from x and y first, as the Z-stripped
 * shader does, so blue is free. The normal metrics add the block's worst texel again
 * (WORST_WEIGHT), so one rim texel is not sacrificed to the average.
 */
import { blocksAcross, readBlock, readNormalBlock, unpackNormal } from './blocks';
import { decodeETC2Block, ETC2_BLOCK_BYTES, ETC_DISTANCE, ETC_INTENSITY, etc2Mode, type ETC2Mode } from './etc2';

export type ETC2Quality = 'fast' | 'high';
export type ETC2Metric = 'rgb' | 'normal' | 'normal-xy';

export interface ETC2EncodeOptions {
  quality?: ETC2Quality;
  metric?: ETC2Metric;
  /** Channel weights for the `rgb` metric and for the principal axis; [1, 1, 0] ignores blue. */
  weights?: readonly [number, number, number];
  /** Modes the encoder may use (all by default); for tests and for measuring what each gives. */
  modes?: readonly ETC2Mode[];
  /**
   * The source normals (xyz floats per texel of the image) for the normal metrics to aim at,
   * instead of the normals the 8-bit texels stand for.
   */
  normals?: Float32Array;
  onProgress?: (fraction: number) => void;
}

/** As in bc1-block-error.ts: the worst texel counts this many more times under the normal metrics. */
const WORST_WEIGHT: Readonly<Record<ETC2Metric, number>> = { rgb: 0, normal: 4, 'normal-xy': 6 };
const ALL_MODES: readonly ETC2Mode[] = ['individual', 'differential', 'T', 'H', 'planar'];

const clamp255 = (v: number) => (v < 0 ? 0 : v > 255 ? 255 : v);
const extend4 = (v: number) => v * 17;
const extend5 = (v: number) => (v << 3) | (v >> 2);
const extend6 = (v: number) => (v << 2) | (v >> 4);
const extend7 = (v: number) => (v << 1) | (v >> 6);
const nearest = (bits: number, extend: (q: number) => number) => {
  const table = new Uint8Array(256);
  for (let v = 0; v < 256; v++) {
    let best = 0;
    for (let q = 1; q < 1 << bits; q++) if (Math.abs(extend(q) - v) < Math.abs(extend(best) - v)) best = q;
    table[v] = best;
  }
  return table;
};
const NEAREST4 = nearest(4, extend4);
const NEAREST5 = nearest(5, extend5);
const NEAREST6 = nearest(6, extend6);
const NEAREST7 = nearest(7, extend7);
const quantise = (table: Uint8Array, v: number) => table[clamp255(Math.round(v))];

/** Sub-block texels (row-major indices y·4 + x): [flip][sub-block] → 8 texels. */
const SUB_BLOCKS: number[][][] = [0, 1].map((flip) => [0, 1].map((sub) => {
  const texels: number[] = [];
  for (let y = 0; y < 4; y++) for (let x = 0; x < 4; x++) if ((flip ? y >= 2 : x >= 2) === (sub === 1)) texels.push(4 * y + x);
  return texels;
}));

interface SubFit {
  base: [number, number, number]; // quantised codes (4- or 5-bit)
  table: number;
  score: number;
}

export class ETC2BlockEncoder {
  private readonly quality: ETC2Quality;
  private readonly metric: ETC2Metric;
  private readonly weights: readonly [number, number, number];
  private readonly worstWeight: number;
  private readonly modes: ReadonlySet<ETC2Mode>;
  private readonly targets = new Float64Array(48);
  private readonly texels = new Float64Array(48);
  private readonly candidate = new Uint8Array(8);
  private readonly best = new Uint8Array(8);
  private readonly decoded = new Int32Array(48);
  private readonly entries = new Float64Array(12);
  private readonly paintIndices = new Uint8Array(16);
  private paintScore = Infinity;
  private readonly colours = new Int32Array(12);
  private bestError = Infinity;
  private bestMode: ETC2Mode = 'individual';

  constructor(options: ETC2EncodeOptions = {}) {
    this.quality = options.quality ?? 'fast';
    this.metric = options.metric ?? 'rgb';
    this.weights = options.weights ?? (this.metric === 'normal-xy' ? [1, 1, 0] : [1, 1, 1]);
    this.worstWeight = WORST_WEIGHT[this.metric];
    this.modes = new Set(options.modes ?? ALL_MODES);
  }

  /** Error of the block last encoded (the metric's sum plus the worst-texel term). */
  get lastError(): number {
    return this.bestError;
  }

  /** Mode of the block last encoded. */
  get lastMode(): ETC2Mode {
    return this.bestMode;
  }

  /**
   * Encodes 16 RGB texels (48 floats, 0..255, row-major) into out[offset..offset+7]; `normals`
   * (48 floats, unit xyz) are the targets of the normal metrics when given.
   */
  encode(texels: Float32Array, out: Uint8Array, offset: number, normals?: Float32Array): void {
    for (let i = 0; i < 48; i++) this.texels[i] = texels[i];
    if (normals) {
      for (let i = 0; i < 48; i++) this.targets[i] = normals[i];
    } else if (this.metric !== 'rgb') {
      for (let i = 0; i < 16; i++) unpackNormal(texels[3 * i], texels[3 * i + 1], texels[3 * i + 2], this.metric === 'normal-xy', this.targets, 3 * i);
    }
    this.bestError = Infinity;
    if (this.modes.has('individual') || this.modes.has('differential')) this.tryETC1();
    if (this.modes.has('planar')) this.tryPlanar();
    if (this.modes.has('T') || this.modes.has('H')) this.tryTH();
    out.set(this.best, offset);
  }

  // ---- the error of one texel and of a decoded block -------------------------------------------

  private texelError(i: number, r: number, g: number, b: number): number {
    if (this.metric === 'rgb') {
      const t = this.texels, w = this.weights;
      const dr = r - t[3 * i], dg = g - t[3 * i + 1], db = b - t[3 * i + 2];
      return w[0] * dr * dr + w[1] * dg * dg + w[2] * db * db;
    }
    const x = (r / 255) * 2 - 1, y = (g / 255) * 2 - 1;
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
  private setEntries(colours: ArrayLike<number>, count: number): void {
    const e = this.entries;
    if (this.metric === 'rgb') {
      for (let k = 0; k < 3 * count; k++) e[k] = colours[k];
      return;
    }
    for (let k = 0; k < count; k++) unpackNormal(colours[3 * k], colours[3 * k + 1], colours[3 * k + 2], this.metric === 'normal-xy', e, 3 * k);
  }

  /** Error of texel i against prepared entry k. */
  private entryError(i: number, k: number): number {
    const e = this.entries;
    if (this.metric === 'rgb') {
      const t = this.texels, w = this.weights;
      const dr = e[3 * k] - t[3 * i], dg = e[3 * k + 1] - t[3 * i + 1], db = e[3 * k + 2] - t[3 * i + 2];
      return w[0] * dr * dr + w[1] * dg * dg + w[2] * db * db;
    }
    const t = this.targets;
    return 1 - (e[3 * k] * t[3 * i] + e[3 * k + 1] * t[3 * i + 1] + e[3 * k + 2] * t[3 * i + 2]);
  }

  /** Decodes the candidate block, scores it, and keeps it if it is the best so far. */
  private consider(): number {
    const mode = decodeETC2Block(this.candidate, 0, this.decoded);
    const d = this.decoded;
    let total = 0, worst = 0;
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

  // ---- individual and differential ------------------------------------------------------------

  /** Sum + worst-weighted error of one sub-block with base (8-bit) and table; indices to `indices`. */
  private subBlockScore(texels: readonly number[], r: number, g: number, b: number, table: number, indices?: Uint8Array): number {
    const [small, large] = ETC_INTENSITY[table];
    const colours = this.colours;
    for (let k = 0; k < 4; k++) {
      const m = k === 0 ? small : k === 1 ? large : k === 2 ? -small : -large;
      colours[3 * k] = clamp255(r + m); colours[3 * k + 1] = clamp255(g + m); colours[3 * k + 2] = clamp255(b + m);
    }
    this.setEntries(colours, 4);
    let total = 0, worst = 0;
    for (const i of texels) {
      let bestE = Infinity, bestK = 0;
      for (let k = 0; k < 4; k++) {
        const e = this.entryError(i, k);
        if (e < bestE) { bestE = e; bestK = k; }
      }
      if (indices) indices[i] = bestK;
      total += bestE;
      if (bestE > worst) worst = bestE;
    }
    return total + this.worstWeight * worst;
  }

  /** The best table and base code for a sub-block, at 4 or 5 bits per channel. */
  private fitSubBlock(texels: readonly number[], bits: 4 | 5, start?: readonly number[], search = this.quality === 'high'): SubFit {
    const extend = bits === 4 ? extend4 : extend5;
    const table = bits === 4 ? NEAREST4 : NEAREST5;
    const base: [number, number, number] = [0, 0, 0];
    if (start) {
      base[0] = start[0]; base[1] = start[1]; base[2] = start[2];
    } else {
      for (let c = 0; c < 3; c++) {
        let sum = 0;
        for (const i of texels) sum += this.texels[3 * i + c];
        base[c] = quantise(table, sum / texels.length);
      }
    }
    let best: SubFit = { base: [...base], table: 0, score: Infinity };
    for (let t = 0; t < 8; t++) {
      const score = this.subBlockScore(texels, extend(base[0]), extend(base[1]), extend(base[2]), t);
      if (score < best.score) best = { base: [...base], table: t, score };
    }
    if (search) best = this.searchSubBlock(texels, bits, best);
    return best;
  }

  /** `high`: one code step per channel at a time, with the neighbouring tables, while the score falls. */
  private searchSubBlock(texels: readonly number[], bits: 4 | 5, fit: SubFit): SubFit {
    const extend = bits === 4 ? extend4 : extend5;
    const max = (1 << bits) - 1;
    for (let round = 0; round < 6; round++) {
      let improved = false;
      for (let c = 0; c < 3; c++) {
        if (this.metric === 'normal-xy' && c === 2) continue;
        for (const step of [-1, 1]) {
          const base: [number, number, number] = [...fit.base];
          base[c] += step;
          if (base[c] < 0 || base[c] > max) continue;
          const around = fit.table;
          for (let t = Math.max(0, around - 1); t <= Math.min(7, around + 1); t++) {
            const score = this.subBlockScore(texels, extend(base[0]), extend(base[1]), extend(base[2]), t);
            if (score < fit.score) { fit = { base, table: t, score }; improved = true; }
          }
        }
      }
      if (!improved) break;
    }
    return fit;
  }

  private tryETC1(): void {
    const indices = new Uint8Array(16);
    for (let flip = 0; flip < 2; flip++) {
      const [first, second] = SUB_BLOCKS[flip];
      if (this.modes.has('individual')) {
        // `high` keeps fast's pair too: a sub-block's own score is not the block's (the worst texel).
        if (this.quality === 'high') this.packETC1(false, flip, this.fitSubBlock(first, 4, undefined, false), this.fitSubBlock(second, 4, undefined, false), first, second, indices);
        const a = this.fitSubBlock(first, 4);
        const b = this.fitSubBlock(second, 4);
        this.packETC1(false, flip, a, b, first, second, indices);
      }
      if (this.modes.has('differential')) {
        const a = this.fitSubBlock(first, 5);
        const b = this.fitSubBlock(second, 5);
        const fits = (x: SubFit, y: SubFit) => [0, 1, 2].every((c) => y.base[c] - x.base[c] >= -4 && y.base[c] - x.base[c] <= 3);
        if (this.quality === 'high') {
          // The searched bases may drift too far apart for the delta; keep fast's pair in the race.
          const a0 = this.fitSubBlock(first, 5, undefined, false);
          const b0 = this.fitSubBlock(second, 5, undefined, false);
          if (fits(a0, b0)) this.packETC1(true, flip, a0, b0, first, second, indices);
        }
        if (fits(a, b)) {
          this.packETC1(true, flip, a, b, first, second, indices);
        } else {
          // Too far apart for a 3-bit delta: pull each in turn towards the other and refit.
          const towards = (x: SubFit, y: SubFit) => [0, 1, 2].map((c) => Math.min(x.base[c] + 3, Math.max(x.base[c] - 4, y.base[c])));
          const b2 = this.fitSubBlock(second, 5, towards(a, b));
          if (fits(a, b2)) this.packETC1(true, flip, a, b2, first, second, indices);
          const back = [0, 1, 2].map((c) => Math.min(b.base[c] + 4, Math.max(b.base[c] - 3, a.base[c])));
          const a2 = this.fitSubBlock(first, 5, back);
          if (fits(a2, b)) this.packETC1(true, flip, a2, b, first, second, indices);
        }
      }
    }
  }

  private packETC1(differential: boolean, flip: number, a: SubFit, b: SubFit, first: readonly number[], second: readonly number[], indices: Uint8Array): void {
    const extend = differential ? extend5 : extend4;
    this.subBlockScore(first, extend(a.base[0]), extend(a.base[1]), extend(a.base[2]), a.table, indices);
    this.subBlockScore(second, extend(b.base[0]), extend(b.base[1]), extend(b.base[2]), b.table, indices);
    let hi: number;
    if (differential) {
      const d = [0, 1, 2].map((c) => (b.base[c] - a.base[c]) & 7);
      hi = (a.base[0] << 27) | (d[0] << 24) | (a.base[1] << 19) | (d[1] << 16) | (a.base[2] << 11) | (d[2] << 8) | 2;
    } else {
      hi = (a.base[0] << 28) | (b.base[0] << 24) | (a.base[1] << 20) | (b.base[1] << 16) | (a.base[2] << 12) | (b.base[2] << 8);
    }
    hi |= (a.table << 5) | (b.table << 2) | flip;
    this.writeCandidate(hi >>> 0, indexWord(indices));
    this.consider();
  }

  // ---- planar -----------------------------------------------------------------------------------

  private tryPlanar(): void {
    // Least squares of v ≈ a + bx·(x − 1.5) + by·(y − 1.5) over the 4×4 grid (Σ(x − 1.5)² = 20).
    const codes = new Int32Array(9); // O r g b, H r g b, V r g b
    for (let c = 0; c < 3; c++) {
      let mean = 0, sx = 0, sy = 0;
      for (let i = 0; i < 16; i++) {
        const v = this.texels[3 * i + c];
        mean += v / 16;
        sx += ((i & 3) - 1.5) * v;
        sy += ((i >> 2) - 1.5) * v;
      }
      const bx = sx / 20, by = sy / 20;
      const o = mean - 1.5 * bx - 1.5 * by;
      const table = c === 1 ? NEAREST7 : NEAREST6;
      codes[c] = quantise(table, o);
      codes[3 + c] = quantise(table, o + 4 * bx);
      codes[6 + c] = quantise(table, o + 4 * by);
    }
    if (this.quality === 'high') {
      // Scored from the plane's texels directly; only the result is packed and decoded.
      let error = this.planarScore(codes);
      for (let round = 0; round < 8; round++) {
        let improved = false;
        for (let k = 0; k < 9; k++) {
          if (this.metric === 'normal-xy' && k % 3 === 2) continue;
          const max = k % 3 === 1 ? 127 : 63;
          for (const step of [-1, 1]) {
            const was = codes[k];
            if (was + step < 0 || was + step > max) continue;
            codes[k] = was + step;
            const e = this.planarScore(codes);
            if (e < error) { error = e; improved = true; } else codes[k] = was;
          }
        }
        if (!improved) break;
      }
    }
    this.packPlanar(codes);
  }

  /** The error of the planar block with these codes, as decodeETC2Block would decode it. */
  private planarScore(codes: Int32Array): number {
    const o = [extend6(codes[0]), extend7(codes[1]), extend6(codes[2])];
    const h = [extend6(codes[3]), extend7(codes[4]), extend6(codes[5])];
    const v = [extend6(codes[6]), extend7(codes[7]), extend6(codes[8])];
    let total = 0, worst = 0;
    for (let i = 0; i < 16; i++) {
      const x = i & 3, y = i >> 2;
      const r = clamp255((x * (h[0] - o[0]) + y * (v[0] - o[0]) + 4 * o[0] + 2) >> 2);
      const g = clamp255((x * (h[1] - o[1]) + y * (v[1] - o[1]) + 4 * o[1] + 2) >> 2);
      const b = clamp255((x * (h[2] - o[2]) + y * (v[2] - o[2]) + 4 * o[2] + 2) >> 2);
      const e = this.texelError(i, r, g, b);
      total += e;
      if (e > worst) worst = e;
    }
    return total + this.worstWeight * worst;
  }

  private packPlanar(codes: Int32Array): number {
    const [ro, go, bo, rh, gh, bh, rv, gv, bv] = codes;
    const hi = (ro << 25) | ((go >> 6) << 24) | ((go & 63) << 17) | ((bo >> 5) << 16) | (((bo >> 3) & 3) << 11) |
      ((bo & 7) << 7) | ((rh >> 1) << 2) | 2 | (rh & 1);
    const lo = (gh << 25) | (bh << 19) | (rv << 13) | (gv << 6) | bv;
    return this.writeStuffed(hi >>> 0, lo >>> 0, PLANAR_FREE, 'planar') ? this.consider() : Infinity;
  }

  // ---- T and H ----------------------------------------------------------------------------------

  private tryTH(): void {
    const split = this.principalSplit();
    const splits = this.quality === 'high' ? [split, this.kMeansSplit(split)] : [split];
    const scoreT = (a: number[], b: number[], d: number) => this.scoreT(a, b, d);
    const scoreH = (a: number[], b: number[], d: number) => this.scoreH(a, b, d);
    let bestT: PairFit | null = null, bestH: PairFit | null = null;
    for (const groups of splits) {
      const means = [0, 1].map((g) => {
        const m = [0, 0, 0];
        let n = 0;
        for (let i = 0; i < 16; i++) if (groups[i] === g) { n++; for (let c = 0; c < 3; c++) m[c] += this.texels[3 * i + c]; }
        return n === 0 ? null : m.map((v) => quantise(NEAREST4, v / n));
      });
      if (!means[0] || !means[1]) continue;
      const [a, b] = means as number[][];
      if (this.modes.has('T')) {
        bestT = better(bestT, everyDistance(a, b, scoreT));
        bestT = better(bestT, everyDistance(b, a, scoreT));
      }
      if (this.modes.has('H')) bestH = better(bestH, everyDistance(a, b, scoreH));
    }
    if (bestT) {
      if (this.quality === 'high') bestT = this.stepSearch(bestT, scoreT);
      this.packT(bestT.a, bestT.b, bestT.d);
    }
    if (bestH) {
      if (this.quality === 'high') bestH = this.stepSearch(bestH, scoreH);
      this.packH(bestH.a, bestH.b, bestH.d);
    }
  }

  /**
   * `high`: moves one 4-bit channel of either colour one step at a time, with the distances
   * next to the current one, while the score falls. Scores come from the paint colours; only
   * the winner is packed and checked by decoding it.
   */
  private stepSearch(start: PairFit, score: (a: number[], b: number[], d: number) => number): PairFit {
    let best = start;
    for (let round = 0; round < 4; round++) {
      const from = best;
      for (let k = 0; k < 6; k++) {
        if (this.metric === 'normal-xy' && k % 3 === 2) continue;
        for (const step of [-1, 1]) {
          const a = [...from.a], b = [...from.b];
          const colour = k < 3 ? a : b;
          colour[k % 3] += step;
          if (colour[k % 3] < 0 || colour[k % 3] > 15) continue;
          for (let d = Math.max(0, from.d - 1); d <= Math.min(7, from.d + 1); d++) {
            const e = score(a, b, d);
            if (e < best.score) best = { a, b, d, score: e };
          }
        }
      }
      if (best === from) break;
    }
    return best;
  }

  /** Texels on either side of the mean along the principal axis (group 0 or 1). */
  private principalSplit(): Uint8Array {
    const t = this.texels, w = this.weights;
    const mean = [0, 0, 0];
    for (let i = 0; i < 16; i++) for (let c = 0; c < 3; c++) mean[c] += t[3 * i + c] / 16;
    const cov = new Float64Array(9);
    for (let i = 0; i < 16; i++) {
      for (let a = 0; a < 3; a++) for (let b = 0; b < 3; b++) {
        cov[3 * a + b] += Math.sqrt(w[a] * w[b]) * (t[3 * i + a] - mean[a]) * (t[3 * i + b] - mean[b]);
      }
    }
    let axis = [1, 1, 1];
    for (let k = 0; k < 8; k++) {
      const next = [0, 1, 2].map((a) => cov[3 * a] * axis[0] + cov[3 * a + 1] * axis[1] + cov[3 * a + 2] * axis[2]);
      const length = Math.hypot(...next);
      if (!(length > 1e-12)) break;
      axis = next.map((v) => v / length);
    }
    const groups = new Uint8Array(16);
    for (let i = 0; i < 16; i++) {
      let p = 0;
      for (let c = 0; c < 3; c++) p += (t[3 * i + c] - mean[c]) * axis[c] * Math.sqrt(w[c]);
      groups[i] = p > 0 ? 1 : 0;
    }
    return groups;
  }

  /** A few rounds of 2-means from a split. */
  private kMeansSplit(start: Uint8Array): Uint8Array {
    const groups = new Uint8Array(start);
    const t = this.texels, w = this.weights;
    for (let round = 0; round < 4; round++) {
      const means = [[0, 0, 0], [0, 0, 0]];
      const counts = [0, 0];
      for (let i = 0; i < 16; i++) { counts[groups[i]]++; for (let c = 0; c < 3; c++) means[groups[i]][c] += t[3 * i + c]; }
      if (counts[0] === 0 || counts[1] === 0) break;
      for (let g = 0; g < 2; g++) for (let c = 0; c < 3; c++) means[g][c] /= counts[g];
      let changed = false;
      for (let i = 0; i < 16; i++) {
        const d = means.map((m) => w[0] * (t[3 * i] - m[0]) ** 2 + w[1] * (t[3 * i + 1] - m[1]) ** 2 + w[2] * (t[3 * i + 2] - m[2]) ** 2);
        const g = d[1] < d[0] ? 1 : 0;
        if (g !== groups[i]) { groups[i] = g; changed = true; }
      }
      if (!changed) break;
    }
    return groups;
  }

  /** T's paint colours into this.colours: a, b + d, b, b − d. */
  private paintT(a: number[], b: number[], d: number): void {
    const dist = ETC_DISTANCE[d], p = this.colours;
    for (let c = 0; c < 3; c++) {
      const bc = extend4(b[c]);
      p[c] = extend4(a[c]); p[3 + c] = clamp255(bc + dist); p[6 + c] = bc; p[9 + c] = clamp255(bc - dist);
    }
  }

  /** H's colours in the order that gives distance d, or null when no order does (a = b, d even). */
  private orderH(a: number[], b: number[], d: number): [number[], number[]] | null {
    const key = (c: number[]) => (c[0] << 8) | (c[1] << 4) | c[2];
    // d's lowest bit is read from the order of the colours: 1 when a ≥ b.
    if ((d & 1) === (key(a) >= key(b) ? 1 : 0)) return [a, b];
    return key(a) === key(b) ? null : [b, a];
  }

  /** H's paint colours into this.colours: a + d, a − d, b + d, b − d. */
  private paintH(a: number[], b: number[], d: number): void {
    const dist = ETC_DISTANCE[d], p = this.colours;
    for (let c = 0; c < 3; c++) {
      const ac = extend4(a[c]), bc = extend4(b[c]);
      p[c] = clamp255(ac + dist); p[3 + c] = clamp255(ac - dist); p[6 + c] = clamp255(bc + dist); p[9 + c] = clamp255(bc - dist);
    }
  }

  private scoreT(a: number[], b: number[], d: number): number {
    this.paintT(a, b, d);
    this.assignPaint();
    return this.paintScore;
  }

  private scoreH(a: number[], b: number[], d: number): number {
    const ordered = this.orderH(a, b, d);
    if (!ordered) return Infinity;
    this.paintH(ordered[0], ordered[1], d);
    this.assignPaint();
    return this.paintScore;
  }

  private packT(a: number[], b: number[], d: number): void {
    this.paintT(a, b, d);
    const lo = this.assignPaint();
    const hi = ((a[0] >> 2) << 27) | ((a[0] & 3) << 24) | (a[1] << 20) | (a[2] << 16) | (b[0] << 12) | (b[1] << 8) | (b[2] << 4) | ((d >> 1) << 2) | 2 | (d & 1);
    if (this.writeStuffed(hi >>> 0, lo, T_FREE, 'T')) this.consider();
  }

  private packH(a: number[], b: number[], d: number): void {
    const ordered = this.orderH(a, b, d);
    if (!ordered) return;
    [a, b] = ordered;
    this.paintH(a, b, d);
    const lo = this.assignPaint();
    const hi = (a[0] << 27) | ((a[1] >> 1) << 24) | ((a[1] & 1) << 20) | ((a[2] >> 3) << 19) | ((a[2] & 7) << 15) |
      (b[0] << 11) | (b[1] << 7) | (b[2] << 3) | ((d >> 2) << 2) | 2 | ((d >> 1) & 1);
    if (this.writeStuffed(hi >>> 0, lo, H_FREE, 'H')) this.consider();
  }

  /** Nearest of the paint colours in this.colours per texel, as the index word (bits 31..0); the score to paintScore. */
  private assignPaint(): number {
    const indices = this.paintIndices;
    this.setEntries(this.colours, 4);
    let total = 0, worst = 0;
    for (let i = 0; i < 16; i++) {
      let bestE = Infinity;
      for (let k = 0; k < 4; k++) {
        const e = this.entryError(i, k);
        if (e < bestE) { bestE = e; indices[i] = k; }
      }
      total += bestE;
      if (bestE > worst) worst = bestE;
    }
    this.paintScore = total + this.worstWeight * worst;
    return indexWord(indices);
  }

  // ---- bits -------------------------------------------------------------------------------------

  private writeCandidate(hi: number, lo: number): void {
    const c = this.candidate;
    c[0] = hi >>> 24; c[1] = (hi >>> 16) & 255; c[2] = (hi >>> 8) & 255; c[3] = hi & 255;
    c[4] = lo >>> 24; c[5] = (lo >>> 16) & 255; c[6] = (lo >>> 8) & 255; c[7] = lo & 255;
  }

  /**
   * T, H and planar live in the bits a differential block would overflow with. Sets the mode's
   * unused bits (`free`, bit numbers of the high word) so that the decoder reads `mode`.
   */
  private writeStuffed(hi: number, lo: number, free: readonly number[], mode: ETC2Mode): boolean {
    for (let combo = 0; combo < 1 << free.length; combo++) {
      let word = hi;
      for (let k = 0; k < free.length; k++) if ((combo >> k) & 1) word |= 1 << free[k];
      if (etc2Mode(word >>> 0) === mode) {
        this.writeCandidate(word >>> 0, lo);
        return true;
      }
    }
    return false;
  }
}

/** A T or H candidate: two 444 colours, a distance index, and its score. */
interface PairFit {
  a: number[];
  b: number[];
  d: number;
  score: number;
}

function everyDistance(a: number[], b: number[], score: (a: number[], b: number[], d: number) => number): PairFit {
  let best: PairFit = { a, b, d: 0, score: Infinity };
  for (let d = 0; d < 8; d++) {
    const e = score(a, b, d);
    if (e < best.score) best = { a, b, d, score: e };
  }
  return best;
}

const better = (x: PairFit | null, y: PairFit) => (x && x.score <= y.score ? x : y);

/** Unused bits (of the high word, 0..31 = block bits 32..63) of each mode. */
const T_FREE = [31, 30, 29, 26];
const H_FREE = [31, 23, 22, 21, 18];
const PLANAR_FREE = [31, 23, 15, 14, 13, 10];

/** 2-bit indices (msb·2 + lsb, row-major texels) to the index word: texel (x, y) at bit 4x + y. */
function indexWord(indices: Uint8Array): number {
  let lo = 0;
  for (let i = 0; i < 16; i++) {
    const bit = 4 * (i & 3) + (i >> 2);
    lo |= ((indices[i] >> 1) << (16 + bit)) | ((indices[i] & 1) << bit);
  }
  return lo >>> 0;
}

/** Encodes an RGBA8 image (alpha ignored) to ETC2 RGB blocks. */
export function encodeETC2(rgba: Uint8Array, width: number, height: number, options: ETC2EncodeOptions = {}): Uint8Array {
  const bw = blocksAcross(width);
  const bh = blocksAcross(height);
  const out = new Uint8Array(bw * bh * ETC2_BLOCK_BYTES);
  const encoder = new ETC2BlockEncoder(options);
  const texels = new Float32Array(48);
  const normals = options.normals && options.metric && options.metric !== 'rgb' ? new Float32Array(48) : undefined;
  for (let by = 0; by < bh; by++) {
    for (let bx = 0; bx < bw; bx++) {
      readBlock(rgba, width, height, bx, by, texels);
      if (normals && options.normals) readNormalBlock(options.normals, width, height, bx, by, normals);
      encoder.encode(texels, out, (by * bw + bx) * ETC2_BLOCK_BYTES, normals);
    }
    if (options.onProgress && (by % 8 === 7 || by === bh - 1)) options.onProgress((by + 1) / bh);
  }
  return out;
}
