/**
 * ETC2's T and H modes: two 444 colours A and B and a distance d (one of 8, ETC_DISTANCE) make
 * four "paint colours", and each texel picks one with its 2-bit index (Khronos Data Format
 * Specification 1.3, "ETC2 compressed texture image formats"):
 * - T: A, B + d, B, B − d (a lone colour and a short line: the T's bar and stem);
 * - H: A + d, A − d, B + d, B − d (two short lines); d's lowest bit is not stored but read from
 *   the order of A and B (1 when A ≥ B as 12-bit numbers), so an H block chooses that order.
 * Unlike ETC1's offsets along (1, 1, 1), A and B may be any two colours, which suits texels that
 * fall in two groups, as a normal map's do on either side of a ridge.
 *
 * The fit: the texels split in two along their principal axis (`high` also a 2-means split from
 * there), each half's mean quantised to a 444 colour, every distance (everyDistance) for T with
 * either colour as A, and for H. `high` then moves one channel of either colour of the best T
 * and the best H one step at a time, with the neighbouring distances, while the score falls.
 * Candidates are scored from the paint colours without decoding; only the winners are packed.
 */
import { ETC_DISTANCE } from './etc2';
import type { ETC2Candidates } from './etc2-candidates';
import { H_FREE, hHighWord, indexWord, T_FREE, tHighWord } from './etc2-pack';
import { clamp255 as clamp255_, extend4 as extend4_, NEAREST4, quantise } from './etc2-quantise';

// Module-local handles on what the paint loops call: a bundler's (or tsx's) live import bindings
// can cost a property read per use (as in bc1-block-error.ts).
const clamp255 = clamp255_,
  extend4 = extend4_;

/** A T or H candidate: two 444 colours, a distance index, and its score. */
interface PairFit {
  a: number[];
  b: number[];
  d: number;
  score: number;
}

type PairScore = (a: number[], b: number[], d: number) => number;

/** The best distance for colours a and b. */
function everyDistance(a: number[], b: number[], score: PairScore): PairFit {
  let best: PairFit = { a, b, d: 0, score: Infinity };
  for (let d = 0; d < 8; d++) {
    const e = score(a, b, d);
    if (e < best.score) best = { a, b, d, score: e };
  }
  return best;
}

const better = (x: PairFit | null, y: PairFit) => (x && x.score <= y.score ? x : y);

export class THModes {
  private readonly c: ETC2Candidates;
  /** The four paint colours, RGB. */
  private readonly colours = new Int32Array(12);
  private readonly paintIndices = new Uint8Array(16);
  private paintScore = Infinity;

  constructor(candidates: ETC2Candidates) {
    this.c = candidates;
  }

  /** Proposes the best T and (or) the best H block. */
  tryTH(t: boolean, h: boolean): void {
    const high = this.c.quality === 'high';
    const split = this.principalSplit();
    const splits = high ? [split, this.kMeansSplit(split)] : [split];
    const scoreT = (a: number[], b: number[], d: number) => this.scoreT(a, b, d);
    const scoreH = (a: number[], b: number[], d: number) => this.scoreH(a, b, d);
    const texels = this.c.texels;
    let bestT: PairFit | null = null,
      bestH: PairFit | null = null;
    for (const groups of splits) {
      const means = [0, 1].map((g) => {
        const m = [0, 0, 0];
        let n = 0;
        for (let i = 0; i < 16; i++)
          if (groups[i] === g) {
            n++;
            for (let c = 0; c < 3; c++) m[c] += texels[3 * i + c];
          }
        return n === 0 ? null : m.map((v) => quantise(NEAREST4, v / n));
      });
      if (!means[0] || !means[1]) continue;
      const [a, b] = means as number[][];
      if (t) {
        bestT = better(bestT, everyDistance(a, b, scoreT));
        bestT = better(bestT, everyDistance(b, a, scoreT));
      }
      if (h) bestH = better(bestH, everyDistance(a, b, scoreH));
    }
    if (bestT) {
      if (high) bestT = this.stepSearch(bestT, scoreT);
      this.packT(bestT.a, bestT.b, bestT.d);
    }
    if (bestH) {
      if (high) bestH = this.stepSearch(bestH, scoreH);
      this.packH(bestH.a, bestH.b, bestH.d);
    }
  }

  /**
   * `high`: moves one 4-bit channel of either colour one step at a time, with the distances
   * next to the current one, while the score falls. Scores come from the paint colours; only
   * the winner is packed and checked by decoding it.
   */
  private stepSearch(start: PairFit, score: PairScore): PairFit {
    let best = start;
    for (let round = 0; round < 4; round++) {
      const from = best;
      for (let k = 0; k < 6; k++) {
        if (this.c.metric === 'normal-xy' && k % 3 === 2) continue;
        for (const step of [-1, 1]) {
          const a = [...from.a],
            b = [...from.b];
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
    const t = this.c.texels,
      w = this.c.weights;
    const mean = [0, 0, 0];
    for (let i = 0; i < 16; i++) for (let c = 0; c < 3; c++) mean[c] += t[3 * i + c] / 16;
    const cov = new Float64Array(9);
    for (let i = 0; i < 16; i++) {
      for (let a = 0; a < 3; a++)
        for (let b = 0; b < 3; b++) {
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
    const t = this.c.texels,
      w = this.c.weights;
    for (let round = 0; round < 4; round++) {
      const means = [
        [0, 0, 0],
        [0, 0, 0],
      ];
      const counts = [0, 0];
      for (let i = 0; i < 16; i++) {
        counts[groups[i]]++;
        for (let c = 0; c < 3; c++) means[groups[i]][c] += t[3 * i + c];
      }
      if (counts[0] === 0 || counts[1] === 0) break;
      for (let g = 0; g < 2; g++) for (let c = 0; c < 3; c++) means[g][c] /= counts[g];
      let changed = false;
      for (let i = 0; i < 16; i++) {
        const d = means.map((m) => w[0] * (t[3 * i] - m[0]) ** 2 + w[1] * (t[3 * i + 1] - m[1]) ** 2 + w[2] * (t[3 * i + 2] - m[2]) ** 2);
        const g = d[1] < d[0] ? 1 : 0;
        if (g !== groups[i]) {
          groups[i] = g;
          changed = true;
        }
      }
      if (!changed) break;
    }
    return groups;
  }

  /** T's paint colours into this.colours: a, b + d, b, b − d. */
  private paintT(a: number[], b: number[], d: number): void {
    const dist = ETC_DISTANCE[d],
      p = this.colours;
    for (let c = 0; c < 3; c++) {
      const bc = extend4(b[c]);
      p[c] = extend4(a[c]);
      p[3 + c] = clamp255(bc + dist);
      p[6 + c] = bc;
      p[9 + c] = clamp255(bc - dist);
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
    const dist = ETC_DISTANCE[d],
      p = this.colours;
    for (let c = 0; c < 3; c++) {
      const ac = extend4(a[c]),
        bc = extend4(b[c]);
      p[c] = clamp255(ac + dist);
      p[3 + c] = clamp255(ac - dist);
      p[6 + c] = clamp255(bc + dist);
      p[9 + c] = clamp255(bc - dist);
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
    this.c.proposeStuffed(tHighWord(a, b, d), lo, T_FREE, 'T');
  }

  private packH(a: number[], b: number[], d: number): void {
    const ordered = this.orderH(a, b, d);
    if (!ordered) return;
    [a, b] = ordered;
    this.paintH(a, b, d);
    const lo = this.assignPaint();
    this.c.proposeStuffed(hHighWord(a, b, d), lo, H_FREE, 'H');
  }

  /** Nearest of the paint colours in this.colours per texel, as the index word (bits 31..0); the score to paintScore. */
  private assignPaint(): number {
    const indices = this.paintIndices,
      c = this.c;
    c.setEntries(this.colours, 4);
    let total = 0,
      worst = 0;
    for (let i = 0; i < 16; i++) {
      let bestE = Infinity;
      for (let k = 0; k < 4; k++) {
        const e = c.entryError(i, k);
        if (e < bestE) {
          bestE = e;
          indices[i] = k;
        }
      }
      total += bestE;
      if (bestE > worst) worst = bestE;
    }
    this.paintScore = total + c.worstWeight * worst;
    return indexWord(indices);
  }
}
