/**
 * Keeping a BC1 block's worst texel in check, for `high` on normal maps.
 *
 * A sum of angles (the `mean` objective) will let one texel at a sharp rim go 59° off to serve
 * its fifteen neighbours a little better; a squared RGB error (libsquish's) would not, since it
 * grows with the square of a texel's error. One texel that far off shows, so after its search
 * `high` trades some of the mean back for the worst texel, in two steps:
 * 1. it goes back to `fast`'s block where that one's worst texel is worth it (preferFast);
 * 2. a block whose worst texel is still beyond WORST_LEVEL, alone, is searched again for the
 *    least sum of angles with no texel beyond the level (polishWorst), and the new pair is kept
 *    only when it costs the block's sum little enough (see OUTLIER).
 * With the `worst` objective the worst texel is in the objective already; a block still beyond
 * the level gets the same wider search (bc1-wider-search.ts), on that objective.
 *
 * These comparisons between whole blocks are in exact angles (BlockError.exactAngles), not in the
 * search's chords.
 */
import { WORST_LEVEL } from './bc1-block-error';
import type { BC1Objective } from './bc1-options';
import { createSavedBlock, type PairSearch, type SavedBlock } from './bc1-pair-search';
import type { WiderSearch } from './bc1-wider-search';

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

export class WorstTexel {
  private readonly search: PairSearch;
  private readonly wider: WiderSearch;
  private readonly objective: BC1Objective;
  /** The mean's block while polishWorst searches, to go back to. */
  private readonly saved = createSavedBlock();

  constructor(search: PairSearch, wider: WiderSearch, objective: BC1Objective) {
    this.search = search;
    this.wider = wider;
    this.objective = objective;
  }

  /**
   * `high`'s last step for the normal metrics, after its search: `fast`'s block (`fast`) may come
   * back, and a lone texel far off is polished (mean objective); a block beyond WORST_LEVEL gets
   * the wider search (worst objective, where it can only lower the objective).
   */
  keepInCheck(texels: Float32Array, fast: SavedBlock): void {
    const search = this.search;
    if (this.objective === 'mean') {
      if (fast.colour0 !== search.bestColour0 || fast.colour1 !== search.bestColour1) this.preferFast(fast);
      this.polishWorst(texels);
    } else if (
      search.error.exactAngles(search.bestColour0, search.bestColour1, search.bestIndices) >= 0 &&
      search.error.worstAngle > WORST_LEVEL
    ) {
      this.wider.run(texels);
    }
  }

  /**
   * The chord is not quite the angle: compare with `fast`'s block in exact angles, so that
   * `high`'s sum of angles is never the larger one; and `fast`'s block comes back where its
   * worst texel is worth it (see FAST_TRADE).
   */
  private preferFast(fast: SavedBlock): void {
    const search = this.search,
      error = search.error;
    const high = error.exactAngles(search.bestColour0, search.bestColour1, search.bestIndices);
    const highWorst = error.worstAngle;
    const fastSum = error.exactAngles(fast.colour0, fast.colour1, fast.indices);
    const fastWorst = error.worstAngle;
    if (
      fastSum < high ||
      highWorst > Math.max(WORST_LEVEL, fastWorst) ||
      (highWorst > fastWorst && fastSum - high <= FAST_TRADE * (highWorst - fastWorst))
    ) {
      search.restore(fast);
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
    const search = this.search,
      error = search.error;
    const sum = error.exactAngles(search.bestColour0, search.bestColour1, search.bestIndices);
    const worst = error.worstAngle;
    if (!(worst > WORST_LEVEL && worst > (OUTLIER * (sum - worst)) / 15)) return;
    const saved = this.saved;
    search.save(saved);
    error.polishWeight = POLISH_WEIGHT;
    search.restart();
    search.consider(texels, saved.colour0, saved.colour1, false);
    search.axis.endpoints(texels, 1 / 16, 8, search.e0, search.e1, search.projections);
    search.fitMode(texels, true, 5);
    search.clusterCandidates(texels, true, false);
    if (!search.fourColourOnly) {
      search.axis.endpoints(texels, 0, 8, search.e0, search.e1, search.projections);
      search.fitMode(texels, false, 6);
      search.clusterCandidates(texels, false, true);
    }
    this.wider.run(texels);
    error.polishWeight = 0;
    const polished = error.exactAngles(search.bestColour0, search.bestColour1, search.bestIndices);
    const excess = Math.max(0, error.worstAngle - WORST_LEVEL);
    // The lonelier the texel, the more the block may pay for it (see POLISH_TRADE).
    const trade = Math.min(POLISH_TRADE, POLISH_TRADE_SLOPE * (worst / ((sum - worst) / 15) - OUTLIER));
    if (error.worstAngle < worst && polished - sum <= trade * (worst - WORST_LEVEL - excess)) {
      // The objective of the mean again, for lastError.
      search.bestError = error.measure(texels, search.bestColour0, search.bestColour1, Infinity);
      return;
    }
    search.restore(saved);
  }
}
