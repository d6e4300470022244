/**
 * Keeping a block's worst texel in check, for `high`, as src/texture/codecs/bc1/bc1-worst-texel.ts
 * has it (the constants and their reasons are there): `fast`'s block comes back where its worst
 * texel is worth it, and a lone texel beyond WORST_LEVEL is polished by a wider search.
 */
import { axisEndpoints } from './axis';
import { exactAngles, measure, WORST_LEVEL } from './error';
import { clusterCandidates, consider, fitMode, restart } from './search';
import { state, bestIndices, fastIndices, savedIndices } from './state';
import { widerSearch } from './wider';

const FAST_TRADE: f64 = 1.5;
const OUTLIER: f64 = 3;
const POLISH_TRADE_SLOPE: f64 = 8;
const POLISH_TRADE: f64 = 32;
const POLISH_WEIGHT: f64 = 64;

function restoreFast(): void {
  state.bestColour0 = state.fastColour0;
  state.bestColour1 = state.fastColour1;
  state.bestError = state.fastError;
  for (let i = 0; i < 16; i++) bestIndices[i] = fastIndices[i];
}

function preferFast(): void {
  const high = exactAngles(state.bestColour0, state.bestColour1, bestIndices);
  const highWorst = state.worstAngle;
  const fastSum = exactAngles(state.fastColour0, state.fastColour1, fastIndices);
  const fastWorst = state.worstAngle;
  if (
    fastSum < high ||
    highWorst > Math.max(WORST_LEVEL, fastWorst) ||
    (highWorst > fastWorst && fastSum - high <= FAST_TRADE * (highWorst - fastWorst))
  ) {
    restoreFast();
  }
}

function polishWorst(): void {
  const sum = exactAngles(state.bestColour0, state.bestColour1, bestIndices);
  const worst = state.worstAngle;
  if (!(worst > WORST_LEVEL && worst > (OUTLIER * (sum - worst)) / 15)) return;
  state.savedColour0 = state.bestColour0;
  state.savedColour1 = state.bestColour1;
  state.savedError = state.bestError;
  for (let i = 0; i < 16; i++) savedIndices[i] = bestIndices[i];
  state.polishWeight = POLISH_WEIGHT;
  restart();
  consider(state.savedColour0, state.savedColour1, false);
  axisEndpoints(1.0 / 16.0, 8);
  fitMode(true, 5);
  clusterCandidates(true, false);
  axisEndpoints(0, 8);
  fitMode(false, 6);
  clusterCandidates(false, true);
  widerSearch();
  state.polishWeight = 0;
  const polished = exactAngles(state.bestColour0, state.bestColour1, bestIndices);
  const excess = Math.max(0, state.worstAngle - WORST_LEVEL);
  const trade = Math.min(POLISH_TRADE, POLISH_TRADE_SLOPE * (worst / ((sum - worst) / 15) - OUTLIER));
  if (state.worstAngle < worst && polished - sum <= trade * (worst - WORST_LEVEL - excess)) {
    state.bestError = measure(state.bestColour0, state.bestColour1, Infinity);
    return;
  }
  state.bestColour0 = state.savedColour0;
  state.bestColour1 = state.savedColour1;
  state.bestError = state.savedError;
  for (let i = 0; i < 16; i++) bestIndices[i] = savedIndices[i];
}

/** `high`'s last step: `fast`'s block may come back and a lone far texel is polished (mean); the wider search for a block beyond the level (worst). */
export function keepInCheck(): void {
  if (state.worstWeight == 0) {
    if (state.fastColour0 != state.bestColour0 || state.fastColour1 != state.bestColour1) preferFast();
    polishWorst();
  } else if (exactAngles(state.bestColour0, state.bestColour1, bestIndices) >= 0 && state.worstAngle > WORST_LEVEL) {
    widerSearch();
  }
}
