/**
 * ETC2's two ETC1 modes: the block as two sub-blocks of 8 texels (2×4 side by side, or 4×2
 * stacked with the flip bit), each a base colour and one of 8 intensity tables; every texel is
 * its sub-block's base plus one of the table's four offsets, added to R, G and B alike.
 * Individual mode codes both bases in 444; differential codes the first in 555 and the second
 * as a signed 333 delta from it, finer but only for bases close together (Khronos Data Format
 * Specification 1.3, "ETC2 compressed texture image formats"; etc2.ts).
 *
 * The fit, for each flip: each sub-block's mean colour as the base, every table. `high` then
 * moves each base channel one step at a time while it helps (with the neighbouring tables), and
 * where the two differential bases drift too far apart for the delta, pulls each in turn
 * towards the other and fits again. `high` also keeps `fast`'s pairs in the race, since a
 * sub-block's own score is not the block's (the worst texel counts once per block).
 */
import { ETC_INTENSITY } from './etc2';
import type { ETC2Candidates } from './etc2-candidates';
import { etc1HighWord, indexWord } from './etc2-pack';
import { clamp255 as clamp255_, extend4 as extend4_, extend5 as extend5_, NEAREST4, NEAREST5, quantise } from './etc2-quantise';

// Module-local handles on what the score loops call: a bundler's (or tsx's) live import bindings
// can cost a property read per use (as in bc1-block-error.ts).
const clamp255 = clamp255_,
  extend4 = extend4_,
  extend5 = extend5_;

/** Sub-block texels (row-major indices y·4 + x): [flip][sub-block] → 8 texels. */
const SUB_BLOCKS: number[][][] = [0, 1].map((flip) =>
  [0, 1].map((sub) => {
    const texels: number[] = [];
    for (let y = 0; y < 4; y++) for (let x = 0; x < 4; x++) if ((flip ? y >= 2 : x >= 2) === (sub === 1)) texels.push(4 * y + x);
    return texels;
  }),
);

interface SubFit {
  base: [number, number, number]; // quantised codes (4- or 5-bit)
  table: number;
  score: number;
}

export class SubBlockModes {
  private readonly c: ETC2Candidates;
  /** The four colours of a sub-block's palette, RGB. */
  private readonly colours = new Int32Array(12);

  constructor(candidates: ETC2Candidates) {
    this.c = candidates;
  }

  /** Proposes the individual and (or) differential blocks of both flips. */
  tryETC1(individual: boolean, differential: boolean): void {
    const high = this.c.quality === 'high';
    const indices = new Uint8Array(16);
    for (let flip = 0; flip < 2; flip++) {
      const [first, second] = SUB_BLOCKS[flip];
      if (individual) {
        // `high` keeps fast's pair too: a sub-block's own score is not the block's (the worst texel).
        if (high)
          this.packETC1(
            false,
            flip,
            this.fitSubBlock(first, 4, undefined, false),
            this.fitSubBlock(second, 4, undefined, false),
            first,
            second,
            indices,
          );
        const a = this.fitSubBlock(first, 4);
        const b = this.fitSubBlock(second, 4);
        this.packETC1(false, flip, a, b, first, second, indices);
      }
      if (differential) {
        const a = this.fitSubBlock(first, 5);
        const b = this.fitSubBlock(second, 5);
        const fits = (x: SubFit, y: SubFit) => [0, 1, 2].every((c) => y.base[c] - x.base[c] >= -4 && y.base[c] - x.base[c] <= 3);
        if (high) {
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

  /** Sum + worst-weighted error of one sub-block with base (8-bit) and table; indices to `indices`. */
  private subBlockScore(texels: readonly number[], r: number, g: number, b: number, table: number, indices?: Uint8Array): number {
    const [small, large] = ETC_INTENSITY[table];
    const colours = this.colours,
      c = this.c;
    for (let k = 0; k < 4; k++) {
      const m = k === 0 ? small : k === 1 ? large : k === 2 ? -small : -large;
      colours[3 * k] = clamp255(r + m);
      colours[3 * k + 1] = clamp255(g + m);
      colours[3 * k + 2] = clamp255(b + m);
    }
    c.setEntries(colours, 4);
    let total = 0,
      worst = 0;
    for (const i of texels) {
      let bestE = Infinity,
        bestK = 0;
      for (let k = 0; k < 4; k++) {
        const e = c.entryError(i, k);
        if (e < bestE) {
          bestE = e;
          bestK = k;
        }
      }
      if (indices) indices[i] = bestK;
      total += bestE;
      if (bestE > worst) worst = bestE;
    }
    return total + c.worstWeight * worst;
  }

  /** The best table and base code for a sub-block, at 4 or 5 bits per channel. */
  private fitSubBlock(texels: readonly number[], bits: 4 | 5, start?: readonly number[], search = this.c.quality === 'high'): SubFit {
    const extend = bits === 4 ? extend4 : extend5;
    const table = bits === 4 ? NEAREST4 : NEAREST5;
    const base: [number, number, number] = [0, 0, 0];
    if (start) {
      base[0] = start[0];
      base[1] = start[1];
      base[2] = start[2];
    } else {
      for (let c = 0; c < 3; c++) {
        let sum = 0;
        for (const i of texels) sum += this.c.texels[3 * i + c];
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
        if (this.c.metric === 'normal-xy' && c === 2) continue;
        for (const step of [-1, 1]) {
          const base: [number, number, number] = [...fit.base];
          base[c] += step;
          if (base[c] < 0 || base[c] > max) continue;
          const around = fit.table;
          for (let t = Math.max(0, around - 1); t <= Math.min(7, around + 1); t++) {
            const score = this.subBlockScore(texels, extend(base[0]), extend(base[1]), extend(base[2]), t);
            if (score < fit.score) {
              fit = { base, table: t, score };
              improved = true;
            }
          }
        }
      }
      if (!improved) break;
    }
    return fit;
  }

  private packETC1(
    differential: boolean,
    flip: number,
    a: SubFit,
    b: SubFit,
    first: readonly number[],
    second: readonly number[],
    indices: Uint8Array,
  ): void {
    const extend = differential ? extend5 : extend4;
    this.subBlockScore(first, extend(a.base[0]), extend(a.base[1]), extend(a.base[2]), a.table, indices);
    this.subBlockScore(second, extend(b.base[0]), extend(b.base[1]), extend(b.base[2]), b.table, indices);
    this.c.propose(etc1HighWord(differential, flip, a.base, a.table, b.base, b.table), indexWord(indices));
  }
}
