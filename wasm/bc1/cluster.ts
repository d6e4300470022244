/**
 * The cluster fit, as src/texture/codecs/bc1/bc1-cluster-fit.ts has it for the normal maps'
 * weights (1, 1, 1, or 1, 1, 0 for the Z-stripped map): with the texels in order along the
 * principal axis, every split into the palette's runs has a closed-form least-squares pair and
 * score, from prefix sums; the few best splits' real-valued ends are handed back, best first.
 *
 * The four-colour search scores two splits at once (k and k + 1 of one run, in f64x2 lanes),
 * each lane with the scalar score's operations in its order; a run's splits that beat the lowest
 * kept score are noted in order and kept after the run, as the TypeScript search does, so the
 * same splits are kept.
 */
import { state, texels, projections } from './state';
import { FOUR_A, FOUR_B, FOUR_C2, FOUR_INV, THREE_A, THREE_B, THREE_C2, THREE_INV } from './tables';

/** How many of the best splits `high` tries per mode. */
export const CLUSTER_CANDIDATES: i32 = 4;

const order = new StaticArray<i32>(16);
/** Prefix sums per channel (17 each, one spare for the paired loads) and a2 times them. */
const Pr = new StaticArray<f64>(18);
const Pg = new StaticArray<f64>(18);
const Pb = new StaticArray<f64>(18);
const Qr = new StaticArray<f64>(18);
const Qg = new StaticArray<f64>(18);
const Qb = new StaticArray<f64>(18);
const scores = new StaticArray<f64>(CLUSTER_CANDIDATES);
const splits = new StaticArray<i32>(3 * CLUSTER_CANDIDATES);
const ends = new StaticArray<f64>(6 * CLUSTER_CANDIDATES);
const pendingScores = new StaticArray<f64>(17);
const pendingK = new StaticArray<i32>(17);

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

function channelScore2(B: v128, C2: v128, A: v128, x0: v128, x1: v128): v128 {
  return f64x2.add(f64x2.sub(f64x2.mul(f64x2.mul(B, x0), x0), f64x2.mul(f64x2.mul(C2, x0), x1)), f64x2.mul(f64x2.mul(A, x1), x1));
}

/** The four-colour splits (969): two of a run's k at a time. The type argument picks the variant at compile time: f64 weighs blue, i32 leaves it out. */
function searchFour<Blue>(): void {
  const blue = isFloat<Blue>();
  const a1: f64 = 2.0 / 3.0;
  const Tr = Pr[16],
    Tg = Pg[16],
    Tb = Pb[16];
  const pA = changetype<usize>(FOUR_A),
    pB = changetype<usize>(FOUR_B),
    pC = changetype<usize>(FOUR_C2),
    pI = changetype<usize>(FOUR_INV);
  const qr = changetype<usize>(Qr),
    qg = changetype<usize>(Qg),
    qb = changetype<usize>(Qb);
  const tr2 = f64x2.splat(Tr),
    tg2 = f64x2.splat(Tg),
    tb2 = f64x2.splat(Tb);
  let threshold = scores[CLUSTER_CANDIDATES - 1];
  let o = 0;
  for (let i = 0; i <= 16; i++) {
    for (let j = i; j <= 16; j++) {
      const ur = unchecked(Pr[i]) + a1 * (unchecked(Pr[j]) - unchecked(Pr[i])) - unchecked(Qr[j]);
      const ug = unchecked(Pg[i]) + a1 * (unchecked(Pg[j]) - unchecked(Pg[i])) - unchecked(Qg[j]);
      const ub = unchecked(Pb[i]) + a1 * (unchecked(Pb[j]) - unchecked(Pb[i])) - unchecked(Qb[j]);
      const ur2 = f64x2.splat(ur),
        ug2 = f64x2.splat(ug),
        ub2 = f64x2.splat(ub);
      const limit = f64x2.splat(threshold);
      let pending = 0;
      let k = j;
      for (; k < 16; k += 2, o += 2) {
        const at = <usize>(o << 3),
          kt = <usize>(k << 3);
        const A = v128.load(pA + at),
          B = v128.load(pB + at),
          C2 = v128.load(pC + at);
        const x0r = f64x2.add(ur2, v128.load(qr + kt)),
          x0g = f64x2.add(ug2, v128.load(qg + kt));
        let score = f64x2.add(channelScore2(B, C2, A, x0r, f64x2.sub(tr2, x0r)), channelScore2(B, C2, A, x0g, f64x2.sub(tg2, x0g)));
        if (blue) {
          const x0b = f64x2.add(ub2, v128.load(qb + kt));
          score = f64x2.add(score, channelScore2(B, C2, A, x0b, f64x2.sub(tb2, x0b)));
        }
        score = f64x2.mul(score, v128.load(pI + at));
        const above = f64x2.gt(score, limit);
        if (v128.any_true(above)) {
          if (i64x2.extract_lane(above, 0) != 0) {
            unchecked((pendingScores[pending] = f64x2.extract_lane(score, 0)));
            unchecked((pendingK[pending] = k));
            pending++;
          }
          if (i64x2.extract_lane(above, 1) != 0) {
            unchecked((pendingScores[pending] = f64x2.extract_lane(score, 1)));
            unchecked((pendingK[pending] = k + 1));
            pending++;
          }
        }
      }
      if (k == 16) {
        // The run's last split, alone.
        const A = unchecked(FOUR_A[o]),
          B = unchecked(FOUR_B[o]),
          C2 = unchecked(FOUR_C2[o]);
        const x0r = ur + unchecked(Qr[16]),
          x0g = ug + unchecked(Qg[16]);
        let score = channelScore(B, C2, A, x0r, Tr - x0r) + channelScore(B, C2, A, x0g, Tg - x0g);
        if (blue) {
          const x0b = ub + unchecked(Qb[16]);
          score += channelScore(B, C2, A, x0b, Tb - x0b);
        }
        score *= unchecked(FOUR_INV[o]);
        if (score > threshold) {
          unchecked((pendingScores[pending] = score));
          unchecked((pendingK[pending] = 16));
          pending++;
        }
        o++;
      }
      if (pending > 0) threshold = keepPending(pending, i, j);
    }
  }
}

/** The three-colour splits (153, j = k): one at a time (paired in lanes, they were no faster). */
function searchThree(blue: bool): void {
  const a1: f64 = 1.0 / 2.0;
  const Tr = Pr[16],
    Tg = Pg[16],
    Tb = Pb[16];
  let threshold = scores[CLUSTER_CANDIDATES - 1];
  let o = 0;
  for (let i = 0; i <= 16; i++) {
    for (let j = i; j <= 16; j++, o++) {
      const A = unchecked(THREE_A[o]),
        B = unchecked(THREE_B[o]),
        C2 = unchecked(THREE_C2[o]);
      const x0r = unchecked(Pr[i]) + a1 * (unchecked(Pr[j]) - unchecked(Pr[i])) - unchecked(Qr[j]) + unchecked(Qr[j]),
        x0g = unchecked(Pg[i]) + a1 * (unchecked(Pg[j]) - unchecked(Pg[i])) - unchecked(Qg[j]) + unchecked(Qg[j]);
      let score = channelScore(B, C2, A, x0r, Tr - x0r) + channelScore(B, C2, A, x0g, Tg - x0g);
      if (blue) {
        const x0b = unchecked(Pb[i]) + a1 * (unchecked(Pb[j]) - unchecked(Pb[i])) - unchecked(Qb[j]) + unchecked(Qb[j]);
        score += channelScore(B, C2, A, x0b, Tb - x0b);
      }
      score *= unchecked(THREE_INV[o]);
      if (score > threshold) {
        unchecked((pendingScores[0] = score));
        unchecked((pendingK[0] = j));
        threshold = keepPending(1, i, j);
      }
    }
  }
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
  } else searchThree(blue);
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
