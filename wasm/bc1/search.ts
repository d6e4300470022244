/**
 * The search for a block's endpoint pair, as src/texture/codecs/bc1/bc1-pair-search.ts has it:
 * every candidate ends as consider(colour0, colour1), which measures the pair and keeps it if it
 * is the best yet; real-valued ends are rounded to 565 (considerEndpoints) and refitted by least
 * squares while they win (fitMode); the cluster fit's best splits are each tried
 * (clusterCandidates); and `high` moves the best pair's channels one code at a time
 * (searchNeighbours). `high` skips the pairs it has tried in the block (the same set as
 * bc1-tried-pairs.ts: the same pairs skipped, so the same bytes).
 */
import { leastSquaresEndpoints } from './axis';
import { clusterFit, clusterEnd } from './cluster';
import { measure } from './error';
import { bracket565, nearest565 } from './pack';
import { state, indices, bestIndices, e0, e1 } from './state';

export const FIELD_MASKS: StaticArray<i32> = [0xf800, 0x07e0, 0x001f];
export const FIELD_UNITS: StaticArray<i32> = [0x0800, 0x0020, 0x0001];

const triedKeys = new StaticArray<i32>(512);
const triedStamps = new StaticArray<i32>(512);
let stamp: i32 = 0;
let triedCount: i32 = 0;

/** Whether the pair was tried since the last restart; adds it if not (until 3/4 full). */
export function tried(key: i32): bool {
  for (let slot = <i32>((<u32>(key * <i32>0x9e3779b1)) >> 23); ; slot = (slot + 1) & 511) {
    if (unchecked(triedStamps[slot]) != stamp) {
      if (triedCount < 384) {
        unchecked((triedStamps[slot] = stamp));
        unchecked((triedKeys[slot] = key));
        triedCount++;
      }
      return false;
    }
    if (unchecked(triedKeys[slot]) == key) return true;
  }
  return false; // not reached: the set is never full
}

/** Forgets the best pair and the pairs tried. */
export function restart(): void {
  state.bestError = Infinity;
  stamp++;
  triedCount = 0;
}

/** Measures the pair and keeps it if it is the best so far; with `earlyOut`, stops once it cannot win. */
export function consider(colour0: i32, colour1: i32, earlyOut: bool): void {
  if (state.high && tried((colour0 << 16) | colour1)) return;
  const total = measure(colour0, colour1, earlyOut ? state.bestError : Infinity);
  if (total < state.bestError) {
    state.bestError = total;
    state.bestColour0 = colour0;
    state.bestColour1 = colour1;
    for (let i = 0; i < 16; i++) unchecked((bestIndices[i] = unchecked(indices[i])));
  }
}

/** Rounds e0/e1 to 565 in the order the mode needs and tries the pair. */
export function considerEndpoints(fourColour: bool, earlyOut: bool): void {
  let a = nearest565(e0[0], e0[1], e0[2]);
  let b = nearest565(e1[0], e1[1], e1[2]);
  if (a == b) {
    const pair = bracket565((e0[0] + e1[0]) / 2, (e0[1] + e1[1]) / 2, (e0[2] + e1[2]) / 2);
    a = pair >>> 16;
    b = pair & 0xffff;
  }
  if (fourColour) consider(max(a, b), min(a, b), earlyOut);
  else consider(min(a, b), max(a, b), earlyOut);
}

/** Tries e0/e1 in one mode; while that wins, refits them for the best indices, up to `refits` times. */
export function fitMode(fourColour: bool, refits: i32): void {
  let before = state.bestError;
  considerEndpoints(fourColour, true);
  for (let k = 0; k < refits && state.bestError < before; k++) {
    if (!leastSquaresEndpoints(bestIndices, fourColour)) return;
    before = state.bestError;
    considerEndpoints(fourColour, true);
  }
}

/** The cluster fit's few best splits of the last axis's order, each rounded, measured and refitted. */
export function clusterCandidates(fourColour: bool, sameBlock: bool): void {
  const found = clusterFit(fourColour, sameBlock);
  for (let n = 0; n < found; n++) {
    for (let c = 0; c < 3; c++) {
      e0[c] = clusterEnd(6 * n + c);
      e1[c] = clusterEnd(6 * n + 3 + c);
    }
    fitMode(fourColour, 2);
  }
}

/** `high`: moves each channel of each end, and of both together, one code while the error falls. */
export function searchNeighbours(): void {
  for (let round = 0; round < 8; round++) {
    const before = state.bestError;
    for (let f = 0; f < 3; f++) {
      const mask = FIELD_MASKS[f];
      const unit = FIELD_UNITS[f];
      for (let direction = -1; direction <= 1; direction += 2) {
        const c0 = state.bestColour0,
          c1 = state.bestColour1;
        const f0 = (c0 & mask) + direction * unit,
          f1 = (c1 & mask) + direction * unit;
        const in0 = f0 >= 0 && f0 <= mask,
          in1 = f1 >= 0 && f1 <= mask;
        if (in0) consider((c0 & ~mask) | f0, c1, true);
        if (in1) consider(c0, (c1 & ~mask) | f1, true);
        if (in0 && in1) consider((c0 & ~mask) | f0, (c1 & ~mask) | f1, true);
      }
    }
    if (!(state.bestError < before)) break;
  }
}
