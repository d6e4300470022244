/**
 * The error of a candidate BC1 block: how far the block a pair of 565 endpoints decodes to is
 * from the texels it stands for.
 *
 * A pair (colour0, colour1) decodes to a palette of four colours (or three and black, when
 * colour0 ≤ colour1); each texel then takes its nearest palette entry as its 2-bit index, so the
 * pair alone fixes the whole block, and the search only ever compares pairs by this one number:
 * - `rgb`: Σ of the weighted squared RGB distance to the entry;
 * - normals, `mean` objective: Σ of the chords ‖n − n̂‖ between each source normal and its
 *   entry's unit normal, as the shader unpacks it (the chord is 2·sin(θ/2), nearly the angle θ);
 * - normals, `worst` objective: Σ (1 − cos θ) plus worstWeight times the block's worst texel;
 * - while `high` polishes a block (bc1-worst-texel.ts): Σ chord plus polishWeight times the
 *   worst chord's excess over WORST_LEVEL's chord.
 * exactAngles gives the true angles (arccosines) of a block, for the comparisons that decide
 * between whole blocks rather than steer the search.
 *
 * Measuring is the encoder's hot loop (`high` measures a few hundred pairs per block), so a
 * measure may stop early once its running sum reaches a limit (the best error so far): such a
 * pair cannot win, and its indices are then incomplete.
 */
import type { BC1Metric, BC1Objective } from './bc1-options';
import { EXPAND5 as EXPAND5_, EXPAND6 as EXPAND6_ } from './rgb565';

// Module-local handles on the 565 tables: a bundler's (or tsx's) live import bindings can cost a
// property read per use.
const EXPAND5 = EXPAND5_,
  EXPAND6 = EXPAND6_;

/**
 * The `worst` objective adds the block's worst texel this many more times: minimising the plain
 * sum lets one texel at a sharp rim go 55° wrong to gain a little everywhere else. Rebuilding z
 * magnifies a steep texel's error by about 1/z, so the Z-stripped metric weighs it more.
 */
export const WORST_WEIGHT: Readonly<Record<Exclude<BC1Metric, 'rgb'>, number>> = { normal: 4, 'normal-xy': 6 };
/**
 * The angle (radians) beyond which one texel is far off: where `high` with the mean objective
 * keeps the worst texel in check (see bc1-worst-texel.ts), and where the polishing objective
 * starts to weigh it.
 */
export const WORST_LEVEL = (45 * Math.PI) / 180;
const WORST_LEVEL_CHORD = 2 * Math.sin(WORST_LEVEL / 2);
/** 8-bit channel value → component of the unpacked normal, c / 255 · 2 − 1. */
const UNPACK = Float64Array.from({ length: 256 }, (_, c) => (c / 255) * 2 - 1);

export class BlockError {
  readonly weights: Float64Array;
  private readonly metric: BC1Metric;
  private readonly fourColourOnly: boolean;
  private readonly worstWeight: number;
  /**
   * While a block is polished (see polishWorst), POLISH_WEIGHT: the objective is then the sum of
   * chords plus this times the worst chord's excess over WORST_LEVEL_CHORD.
   */
  polishWeight = 0;
  /** Unit source normals of the block, for the normal metrics: the encoder writes them. */
  readonly targets = new Float64Array(48);
  /** Each texel's nearest entry, from the last pair measured. */
  readonly indices = new Uint8Array(16);
  /** The largest exact angle of the block exactAngles last measured. */
  worstAngle = 0;
  /** Unit normals of the four palette entries, for the normal metrics. */
  private readonly entryNormals = new Float64Array(12);
  private readonly palette = new Int32Array(12);

  constructor(weights: Float64Array, metric: BC1Metric, objective: BC1Objective, fourColourOnly: boolean) {
    this.weights = weights;
    this.metric = metric;
    this.fourColourOnly = fourColourOnly;
    this.worstWeight = metric === 'rgb' || objective === 'mean' ? 0 : WORST_WEIGHT[metric];
  }

  /**
   * The pair's error (the metric's, and the objective's), each texel's nearest entry into
   * `indices`; stops once the sum reaches `limit` (returning at least it).
   */
  measure(texels: Float32Array, colour0: number, colour1: number, limit: number): number {
    this.fillPalette(colour0, colour1);
    const entries = colour0 === colour1 ? 1 : 4;
    return this.metric === 'rgb' ? this.assignRGB(texels, entries, limit) : this.assignNormals(entries, limit);
  }

  /** The pair's four RGB entries into `palette`, as bc1Palette decodes them. */
  private fillPalette(colour0: number, colour1: number): void {
    const p = this.palette;
    const r0 = EXPAND5[colour0 >> 11],
      g0 = EXPAND6[(colour0 >> 5) & 63],
      b0 = EXPAND5[colour0 & 31];
    const r1 = EXPAND5[colour1 >> 11],
      g1 = EXPAND6[(colour1 >> 5) & 63],
      b1 = EXPAND5[colour1 & 31];
    p[0] = r0;
    p[1] = g0;
    p[2] = b0;
    p[3] = r1;
    p[4] = g1;
    p[5] = b1;
    if (colour0 > colour1 || this.fourColourOnly) {
      // Truncating divisions, as bc1Palette (and SwiftShader) decode: ⌊n / 3⌋ is
      // (n · 43691) >> 17 for every n below 98 304, and these are at most 765.
      p[6] = ((2 * r0 + r1) * 43691) >> 17;
      p[7] = ((2 * g0 + g1) * 43691) >> 17;
      p[8] = ((2 * b0 + b1) * 43691) >> 17;
      p[9] = ((r0 + 2 * r1) * 43691) >> 17;
      p[10] = ((g0 + 2 * g1) * 43691) >> 17;
      p[11] = ((b0 + 2 * b1) * 43691) >> 17;
    } else {
      p[6] = (r0 + r1) >> 1;
      p[7] = (g0 + g1) >> 1;
      p[8] = (b0 + b1) >> 1;
      p[9] = 0;
      p[10] = 0;
      p[11] = 0;
    }
  }

  /** Nearest entry by weighted squared RGB distance; returns the block's total. */
  private assignRGB(texels: Float32Array, entries: number, limit: number): number {
    const p = this.palette;
    const w0 = this.weights[0],
      w1 = this.weights[1],
      w2 = this.weights[2];
    let total = 0;
    for (let i = 0; i < 16; i++) {
      const r = texels[3 * i],
        g = texels[3 * i + 1],
        b = texels[3 * i + 2];
      let best = 0;
      let bestError = Infinity;
      for (let k = 0; k < entries; k++) {
        const dr = p[3 * k] - r,
          dg = p[3 * k + 1] - g,
          db = p[3 * k + 2] - b;
        const e = w0 * dr * dr + w1 * dg * dg + w2 * db * db;
        if (e < bestError) {
          bestError = e;
          best = k;
        }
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
      const x = UNPACK[p[3 * k]],
        y = UNPACK[p[3 * k + 1]];
      const z = xy ? Math.sqrt(Math.max(0, 1 - x * x - y * y)) : UNPACK[p[3 * k + 2]];
      const length = Math.sqrt(x * x + y * y + z * z);
      const o = 3 * k;
      if (length > 1e-9) {
        const inverse = 1 / length;
        this.entryNormals[o] = x * inverse;
        this.entryNormals[o + 1] = y * inverse;
        this.entryNormals[o + 2] = z * inverse;
      } else {
        this.entryNormals[o] = 0;
        this.entryNormals[o + 1] = 0;
        this.entryNormals[o + 2] = 1;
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
      const e0x = e[0],
        e0y = e[1],
        e0z = e[2],
        e1x = e[3],
        e1y = e[4],
        e1z = e[5];
      const e2x = e[6],
        e2y = e[7],
        e2z = e[8],
        e3x = e[9],
        e3y = e[10],
        e3z = e[11];
      let total = 0;
      for (let i = 0, o = 0; i < 16; i++, o += 3) {
        const x = t[o],
          y = t[o + 1],
          z = t[o + 2];
        let best = 0,
          bestDot = x * e0x + y * e0y + z * e0z;
        const d1 = x * e1x + y * e1y + z * e1z;
        if (d1 > bestDot) {
          bestDot = d1;
          best = 1;
        }
        const d2 = x * e2x + y * e2y + z * e2z;
        if (d2 > bestDot) {
          bestDot = d2;
          best = 2;
        }
        const d3 = x * e3x + y * e3y + z * e3z;
        if (d3 > bestDot) {
          bestDot = d3;
          best = 3;
        }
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
      const x = t[3 * i],
        y = t[3 * i + 1],
        z = t[3 * i + 2];
      let best = 0,
        bestDot = x * e[0] + y * e[1] + z * e[2];
      for (let k = 1; k < entries; k++) {
        const d = x * e[3 * k] + y * e[3 * k + 1] + z * e[3 * k + 2];
        if (d > bestDot) {
          bestDot = d;
          best = k;
        }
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
  exactAngles(colour0: number, colour1: number, indices: Uint8Array): number {
    this.fillPalette(colour0, colour1);
    this.unpackEntries(4);
    const e = this.entryNormals,
      t = this.targets;
    let total = 0,
      worst = 0;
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
