/**
 * The cluster fit, as src/texture/codecs/bc1/bc1-cluster-fit.ts has it for the normal maps'
 * weights (1, 1, 1, or 1, 1, 0 for the Z-stripped map): with the texels in order along the
 * principal axis, every split into the palette's runs has a closed-form least-squares pair and
 * score, from prefix sums; the few best splits' real-valued ends are handed back, best first.
 *
 * Every split is first scored cheaply (centred.ts: whole numbers, f32x4, with a bound on its
 * error); only the splits that bound cannot rule out are scored with the TypeScript score's
 * operations in its order, in loop order, and kept as the TypeScript search keeps them (the top
 * four, ties to the earlier), so the same splits are kept.
 */
import { centre, centredFour, centredThree, keptSplit } from './centred';
import { state, texels, projections } from './state';
import { FOUR_A, FOUR_B, FOUR_C2, FOUR_IJK, FOUR_INV, THREE_A, THREE_B, THREE_C2, THREE_IJK, THREE_INV } from './tables';

/** How many of the best splits `high` tries per mode. */
export const CLUSTER_CANDIDATES: i32 = 4;

const order = new StaticArray<i32>(16);
/** Prefix sums per channel (17 each, and a spare) and a2 times them. */
const Pr = new StaticArray<f64>(18);
const Pg = new StaticArray<f64>(18);
const Pb = new StaticArray<f64>(18);
const Qr = new StaticArray<f64>(18);
const Qg = new StaticArray<f64>(18);
const Qb = new StaticArray<f64>(18);
const scores = new StaticArray<f64>(CLUSTER_CANDIDATES);
const splits = new StaticArray<i32>(3 * CLUSTER_CANDIDATES);
const ends = new StaticArray<f64>(6 * CLUSTER_CANDIDATES);
const pendingScores = new StaticArray<f64>(1);
const pendingK = new StaticArray<i32>(1);
/** A real-valued end of a split found (6 per split: e0 rgb, e1 rgb). */
export function clusterEnd(n: i32): f64 {
  return ends[n];
}

/** Keeps the run's pending splits that are among the best, in order; returns the lowest kept score. */
function keepPending(pending: i32, i: i32, j: i32): f64 {
  const last = CLUSTER_CANDIDATES - 1;
  for (let n = 0; n < pending; n++) {
    const score = unchecked(pendingScores[n]);
    if (!(score > unchecked(scores[last]))) continue;
    let t = last;
    while (t > 0 && unchecked(scores[t - 1]) < score) {
      unchecked((scores[t] = scores[t - 1]));
      unchecked((splits[3 * t] = splits[3 * t - 3]));
      unchecked((splits[3 * t + 1] = splits[3 * t - 2]));
      unchecked((splits[3 * t + 2] = splits[3 * t - 1]));
      t--;
    }
    unchecked((scores[t] = score));
    unchecked((splits[3 * t] = i));
    unchecked((splits[3 * t + 1] = j));
    unchecked((splits[3 * t + 2] = pendingK[n]));
  }
  return unchecked(scores[last]);
}

function channelScore(B: f64, C2: f64, A: f64, x0: f64, x1: f64): f64 {
  return B * x0 * x0 - C2 * x0 * x1 + A * x1 * x1;
}

/** Loads one split's exact score, as the TypeScript search computes it, and keeps it if it is among the best. */
function exactFour<Blue>(o: i32): void {
  const a1: f64 = 2.0 / 3.0;
  const ijk = unchecked(FOUR_IJK[o]);
  const i = ijk & 255,
    j = (ijk >> 8) & 255,
    k = ijk >> 16;
  const A = unchecked(FOUR_A[o]),
    B = unchecked(FOUR_B[o]),
    C2 = unchecked(FOUR_C2[o]);
  const x0r = unchecked(Pr[i]) + a1 * (unchecked(Pr[j]) - unchecked(Pr[i])) - unchecked(Qr[j]) + unchecked(Qr[k]),
    x0g = unchecked(Pg[i]) + a1 * (unchecked(Pg[j]) - unchecked(Pg[i])) - unchecked(Qg[j]) + unchecked(Qg[k]);
  let score = channelScore(B, C2, A, x0r, Pr[16] - x0r) + channelScore(B, C2, A, x0g, Pg[16] - x0g);
  if (isFloat<Blue>()) {
    const x0b = unchecked(Pb[i]) + a1 * (unchecked(Pb[j]) - unchecked(Pb[i])) - unchecked(Qb[j]) + unchecked(Qb[k]);
    score += channelScore(B, C2, A, x0b, Pb[16] - x0b);
  }
  score *= unchecked(FOUR_INV[o]);
  if (score > unchecked(scores[CLUSTER_CANDIDATES - 1])) {
    unchecked((pendingScores[0] = score));
    unchecked((pendingK[0] = k));
    keepPending(1, i, j);
  }
}

/** The three-colour counterpart of exactFour (j = k). */
function exactThree<Blue>(o: i32): void {
  const a1: f64 = 1.0 / 2.0;
  const ijk = unchecked(THREE_IJK[o]);
  const i = ijk & 255,
    j = (ijk >> 8) & 255;
  const A = unchecked(THREE_A[o]),
    B = unchecked(THREE_B[o]),
    C2 = unchecked(THREE_C2[o]);
  const x0r = unchecked(Pr[i]) + a1 * (unchecked(Pr[j]) - unchecked(Pr[i])) - unchecked(Qr[j]) + unchecked(Qr[j]),
    x0g = unchecked(Pg[i]) + a1 * (unchecked(Pg[j]) - unchecked(Pg[i])) - unchecked(Qg[j]) + unchecked(Qg[j]);
  let score = channelScore(B, C2, A, x0r, Pr[16] - x0r) + channelScore(B, C2, A, x0g, Pg[16] - x0g);
  if (isFloat<Blue>()) {
    const x0b = unchecked(Pb[i]) + a1 * (unchecked(Pb[j]) - unchecked(Pb[i])) - unchecked(Qb[j]) + unchecked(Qb[j]);
    score += channelScore(B, C2, A, x0b, Pb[16] - x0b);
  }
  score *= unchecked(THREE_INV[o]);
  if (score > unchecked(scores[CLUSTER_CANDIDATES - 1])) {
    unchecked((pendingScores[0] = score));
    unchecked((pendingK[0] = j));
    keepPending(1, i, j);
  }
}

/** The four-colour splits (969): the few the first pass keeps (centred.ts), scored exactly in loop order. */
function searchFour<Blue>(): void {
  const count = centredFour();
  for (let n = 0; n < count; n++) exactFour<Blue>(keptSplit(n));
}

/** The three-colour splits (153, j = k), as searchFour. */
function searchThree<Blue>(): void {
  const count = centredThree();
  for (let n = 0; n < count; n++) exactThree<Blue>(keptSplit(n));
}

/**
 * The best splits' real-valued ends (clusterEnd), best first; returns how many. `sameBlock`: the
 * texels and projections are the last call's, so its order and prefix sums still hold.
 */
export function clusterFit(fourColour: bool, sameBlock: bool): i32 {
  if (!sameBlock) {
    for (let i = 0; i < 16; i++) unchecked((order[i] = i));
    // Insertion sort, largest projection first.
    for (let i = 1; i < 16; i++) {
      const v = unchecked(order[i]);
      let j = i - 1;
      while (j >= 0 && unchecked(projections[unchecked(order[j])]) < unchecked(projections[v])) {
        unchecked((order[j + 1] = order[j]));
        j--;
      }
      unchecked((order[j + 1] = v));
    }
    Pr[0] = 0;
    Pg[0] = 0;
    Pb[0] = 0;
    for (let i = 0; i < 16; i++) {
      const t = 3 * unchecked(order[i]);
      unchecked((Pr[i + 1] = Pr[i] + texels[t]));
      unchecked((Pg[i + 1] = Pg[i] + texels[t + 1]));
      unchecked((Pb[i + 1] = Pb[i] + texels[t + 2]));
    }
    centre(Pr, Pg, Pb, state.w2 != 0);
  }
  for (let n = 0; n < CLUSTER_CANDIDATES; n++) scores[n] = -Infinity;
  const a1: f64 = fourColour ? 2.0 / 3.0 : 1.0 / 2.0,
    a2: f64 = fourColour ? 1.0 / 3.0 : 1.0 / 2.0;
  for (let n = 0; n <= 16; n++) {
    unchecked((Qr[n] = a2 * Pr[n]));
    unchecked((Qg[n] = a2 * Pg[n]));
    unchecked((Qb[n] = a2 * Pb[n]));
  }
  const blue = state.w2 != 0;
  if (fourColour) {
    if (blue) searchFour<f64>();
    else searchFour<i32>();
  } else if (blue) searchThree<f64>();
  else searchThree<i32>();
  const b1 = 1 - a1,
    b2 = 1 - a2;
  let found = 0;
  for (; found < CLUSTER_CANDIDATES && scores[found] > -Infinity; found++) {
    const i = splits[3 * found],
      j = splits[3 * found + 1],
      k = splits[3 * found + 2];
    const n2 = <f64>(j - i),
      n3 = <f64>(k - j),
      n1 = <f64>(16 - k);
    const A = <f64>i + n2 * a1 * a1 + n3 * a2 * a2;
    const B = n1 + n2 * b1 * b1 + n3 * b2 * b2;
    const C = n2 * a1 * b1 + n3 * a2 * b2;
    const det = A * B - C * C;
    if (!(det > 1e-9)) break;
    for (let c = 0; c < 3; c++) {
      const P = c == 0 ? Pr : c == 1 ? Pg : Pb;
      const x0 = P[i] + a1 * (P[j] - P[i]) + a2 * (P[k] - P[j]);
      const x1 = P[16] - x0;
      ends[6 * found + c] = (B * x0 - C * x1) / det;
      ends[6 * found + 3 + c] = (A * x1 - C * x0) / det;
    }
  }
  return found;
}
