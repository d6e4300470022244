/**
 * The polishing search of `high`: more starts than the main search, for an objective that
 * weighs a block's worst texel (the `worst` objective, or the polish of bc1-worst-texel.ts).
 *
 * The main search (bc1-pair-search.ts) starts from the principal axis and its refits, so it only
 * ever moves towards the texels the best pair already serves; a texel far off at a rim stays far
 * off. These starts look elsewhere:
 * - the cluster fit as libsquish chooses, judging each split by its quantised, clamped pair and
 *   re-ordering along it (quantisedClusterFit in bc1-cluster-fit.ts);
 * - the two texels farthest apart, as the two ends;
 * - a pattern search: moves of 8, 4, 2 and 1 codes, of one end's channel, of both ends' together,
 *   and of the two ends apart and together, since that objective has kinks (its worst texel
 *   changes from one texel to another) at which one-code moves stall.
 */
import { createQuantisedFitScratch, quantisedClusterFit } from './bc1-quantised-fit';
import { FIELD_MASKS, FIELD_UNITS, type PairSearch } from './bc1-pair-search';

export class WiderSearch {
  private readonly search: PairSearch;
  private readonly quantisedScratch = createQuantisedFitScratch();
  private readonly quantisedEnds = new Float64Array(6);

  constructor(search: PairSearch) {
    this.search = search;
  }

  /**
   * All the starts, each refitted if it wins, then the pattern search from the best. Needs the
   * projections of the block's principal axis (BlockAxis.endpoints).
   */
  run(texels: Float32Array): void {
    this.quantisedClusterCandidate(texels, true);
    if (!this.search.fourColourOnly) this.quantisedClusterCandidate(texels, false);
    this.farthestPair(texels);
    this.patternSearch(texels);
  }

  /** The pair libsquish's cluster fit would choose (see quantisedClusterFit), refitted if it wins. */
  private quantisedClusterCandidate(texels: Float32Array, fourColour: boolean): void {
    const search = this.search,
      ends = this.quantisedEnds;
    if (quantisedClusterFit(texels, search.projections, search.weights, fourColour, this.quantisedScratch, ends) === Infinity) return;
    for (let c = 0; c < 3; c++) {
      search.e0[c] = ends[c];
      search.e1[c] = ends[3 + c];
    }
    search.fitMode(texels, fourColour, 2);
  }

  /** The two texels farthest apart (weighted RGB) as the endpoints, in both modes. */
  private farthestPair(texels: Float32Array): void {
    const search = this.search,
      w = search.weights;
    let far = -1,
      a = 0,
      b = 0;
    for (let i = 0; i < 16; i++) {
      for (let j = i + 1; j < 16; j++) {
        const dr = texels[3 * i] - texels[3 * j],
          dg = texels[3 * i + 1] - texels[3 * j + 1],
          db = texels[3 * i + 2] - texels[3 * j + 2];
        const d = w[0] * dr * dr + w[1] * dg * dg + w[2] * db * db;
        if (d > far) {
          far = d;
          a = i;
          b = j;
        }
      }
    }
    for (let c = 0; c < 3; c++) {
      search.e0[c] = texels[3 * a + c];
      search.e1[c] = texels[3 * b + c];
    }
    search.considerEndpoints(texels, true, true);
    if (!search.fourColourOnly) search.considerEndpoints(texels, false, true);
  }

  /**
   * searchNeighbours with steps of 8, 4, 2 and 1 codes, and the two ends' channels also moved
   * apart and together: the polishing search's objective has kinks (its worst texel changes) that
   * one-code moves stall at.
   */
  private patternSearch(texels: Float32Array): void {
    const search = this.search;
    for (let step = 8; step >= 1; step >>= 1) {
      for (let round = 0; round < 16; round++) {
        const before = search.bestError;
        for (let f = 0; f < 3; f++) {
          const mask = FIELD_MASKS[f];
          const unit = FIELD_UNITS[f] * step;
          for (let direction = -1; direction <= 1; direction += 2) {
            const c0 = search.bestColour0,
              c1 = search.bestColour1;
            const up0 = (c0 & mask) + direction * unit,
              up1 = (c1 & mask) + direction * unit;
            const down0 = (c0 & mask) - direction * unit,
              down1 = (c1 & mask) - direction * unit;
            const in0 = up0 >= 0 && up0 <= mask,
              in1 = up1 >= 0 && up1 <= mask;
            if (in0) search.consider(texels, (c0 & ~mask) | up0, c1, true);
            if (in1) search.consider(texels, c0, (c1 & ~mask) | up1, true);
            if (in0 && in1) search.consider(texels, (c0 & ~mask) | up0, (c1 & ~mask) | up1, true);
            if (in0 && down1 >= 0 && down1 <= mask) search.consider(texels, (c0 & ~mask) | up0, (c1 & ~mask) | down1, true);
            if (in1 && down0 >= 0 && down0 <= mask) search.consider(texels, (c0 & ~mask) | down0, (c1 & ~mask) | up1, true);
          }
        }
        if (!(search.bestError < before)) break;
      }
    }
  }
}
