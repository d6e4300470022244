/**
 * Cluster fit for BC1 (after libsquish's ClusterFit): with the 16 texels ordered along the
 * block's principal axis, every split of that order into the palette's runs is a candidate set
 * of indices; each split has a closed-form least-squares endpoint pair and error, from prefix
 * sums. Four-colour runs e0, 2/3, 1/3, e1: 969 splits; three-colour runs e0, 1/2, e1: 153.
 *
 * The least-squares error is in RGB, while a normal map is judged by angle, so the fit hands
 * back its few best splits rather than one (rgbcx in bc7enc_rdo likewise measures several
 * candidate index sets exactly rather than trusting the first).
 *
 * The fit as libsquish chooses, on quantised pairs, is bc1-quantised-fit.ts.
 */

export interface ClusterScratch {
  order: Uint8Array;
  prefix: Float64Array;
  /** Best splits so far: their scores (highest first) and (i, j, k). */
  scores: Float64Array;
  splits: Int32Array;
  /** The endpoints of the splits found: 6 floats each (e0 rgb, e1 rgb). */
  endpoints: Float64Array;
  /** a2 times the prefix sums, for the search. */
  scaled: Float64Array;
  /** Splits of one run of k that beat the lowest kept score, for keepPending. */
  pendingScores: Float64Array;
  pendingK: Int32Array;
}

export function createClusterScratch(candidates = 1): ClusterScratch {
  return {
    order: new Uint8Array(16),
    prefix: new Float64Array(17 * 3),
    scores: new Float64Array(candidates),
    splits: new Int32Array(3 * candidates),
    endpoints: new Float64Array(6 * candidates),
    scaled: new Float64Array(17 * 3),
    pendingScores: new Float64Array(17),
    pendingK: new Int32Array(17),
  };
}

/**
 * Per split (i, j, k): prefix offsets 3i, 3j, 3k and the split's normal-equation terms A, B,
 * 2C and 1/det, which depend only on the run lengths — precomputed once, as rgbcx does, so the
 * search over splits is a few multiply-adds each. Splits with no solvable fit are left out.
 */
function splitTable(fourColour: boolean): Float64Array {
  const a1 = fourColour ? 2 / 3 : 1 / 2,
    a2 = fourColour ? 1 / 3 : 1 / 2;
  const b1 = 1 - a1,
    b2 = 1 - a2;
  const rows: number[] = [];
  // Three-colour mode is the four-colour split with its two middle runs merged (j = k). The
  // order is the search's loop order; a split with no solvable fit gets 1/det = 0 (score 0).
  for (let i = 0; i <= 16; i++) {
    for (let j = i; j <= 16; j++) {
      for (let k = j; k <= (fourColour ? 16 : j); k++) {
        const n2 = j - i,
          n3 = k - j,
          n1 = 16 - k;
        const A = i + n2 * a1 * a1 + n3 * a2 * a2;
        const B = n1 + n2 * b1 * b1 + n3 * b2 * b2;
        const C = n2 * a1 * b1 + n3 * a2 * b2;
        const det = A * B - C * C;
        rows.push(A, B, 2 * C, det > 1e-9 ? 1 / det : 0);
      }
    }
  }
  return Float64Array.from(rows);
}

const FOUR = splitTable(true);
const THREE = splitTable(false);

/**
 * Keeps the splits (i, j, k) of the search's pending list that are among the best, in the order
 * they were scored, as if each had been kept the moment it was scored: the search only notes a
 * split that beats the lowest kept score, and comes here after each run of k, which keeps its
 * innermost loop short of registers. Returns the lowest score now kept.
 */
function keepPending(scratch: ClusterScratch, pending: number, i: number, j: number): number {
  const scores = scratch.scores,
    splits = scratch.splits,
    last = scores.length - 1;
  for (let n = 0; n < pending; n++) {
    const score = scratch.pendingScores[n];
    if (!(score > scores[last])) continue;
    let t = last;
    while (t > 0 && scores[t - 1] < score) {
      scores[t] = scores[t - 1];
      splits[3 * t] = splits[3 * t - 3];
      splits[3 * t + 1] = splits[3 * t - 2];
      splits[3 * t + 2] = splits[3 * t - 1];
      t--;
    }
    scores[t] = score;
    splits[3 * t] = i;
    splits[3 * t + 1] = j;
    splits[3 * t + 2] = scratch.pendingK[n];
  }
  return scores[last];
}

/**
 * Scores every split with unit weights (a plain normal map), from the prefix sums P and
 * Q = a2·P in the scratch.
 *
 * x0 = Σ α x = P[i] + a1·(P[j] − P[i]) + a2·(P[k] − P[j]) = u + a2·P[k], per channel, and
 * x1 = Σ (1 − α) x = Σx − x0. At the least-squares optimum the error is Σx² − e0·x0 − e1·x1,
 * so the split to keep maximises e0·x0 + e1·x1 = (B·x0² − 2C·x0·x1 + A·x1²) / det.
 */
function searchSplitsRGB(scratch: ClusterScratch, fourColour: boolean): void {
  const P = scratch.prefix,
    Q = scratch.scaled;
  const table = fourColour ? FOUR : THREE;
  const a1 = fourColour ? 2 / 3 : 1 / 2;
  const Tr = P[48],
    Tg = P[49],
    Tb = P[50];
  const pendingScores = scratch.pendingScores,
    pendingK = scratch.pendingK;
  let threshold = scratch.scores[scratch.scores.length - 1];
  let o = 0;
  for (let i = 0; i <= 16; i++) {
    const ir = 3 * i;
    for (let j = i; j <= 16; j++) {
      const jr = 3 * j;
      const ur = P[ir] + a1 * (P[jr] - P[ir]) - Q[jr];
      const ug = P[ir + 1] + a1 * (P[jr + 1] - P[ir + 1]) - Q[jr + 1];
      const ub = P[ir + 2] + a1 * (P[jr + 2] - P[ir + 2]) - Q[jr + 2];
      const kEnd = fourColour ? 16 : j;
      let pending = 0;
      for (let k = j, kr = jr; k <= kEnd; k++, kr += 3, o += 4) {
        const A = table[o],
          B = table[o + 1],
          C2 = table[o + 2];
        const x0r = ur + Q[kr],
          x0g = ug + Q[kr + 1],
          x0b = ub + Q[kr + 2];
        const x1r = Tr - x0r,
          x1g = Tg - x0g,
          x1b = Tb - x0b;
        const score =
          (B * x0r * x0r -
            C2 * x0r * x1r +
            A * x1r * x1r +
            (B * x0g * x0g - C2 * x0g * x1g + A * x1g * x1g) +
            (B * x0b * x0b - C2 * x0b * x1b + A * x1b * x1b)) *
          table[o + 3];
        if (score > threshold) {
          pendingScores[pending] = score;
          pendingK[pending] = k;
          pending++;
        }
      }
      if (pending > 0) threshold = keepPending(scratch, pending, i, j);
    }
  }
}

/** searchSplitsRGB without blue, for the Z-stripped map (weights 1, 1, 0). */
function searchSplitsRG(scratch: ClusterScratch, fourColour: boolean): void {
  const P = scratch.prefix,
    Q = scratch.scaled;
  const table = fourColour ? FOUR : THREE;
  const a1 = fourColour ? 2 / 3 : 1 / 2;
  const Tr = P[48],
    Tg = P[49];
  const pendingScores = scratch.pendingScores,
    pendingK = scratch.pendingK;
  let threshold = scratch.scores[scratch.scores.length - 1];
  let o = 0;
  for (let i = 0; i <= 16; i++) {
    const ir = 3 * i;
    for (let j = i; j <= 16; j++) {
      const jr = 3 * j;
      const ur = P[ir] + a1 * (P[jr] - P[ir]) - Q[jr];
      const ug = P[ir + 1] + a1 * (P[jr + 1] - P[ir + 1]) - Q[jr + 1];
      const kEnd = fourColour ? 16 : j;
      let pending = 0;
      for (let k = j, kr = jr; k <= kEnd; k++, kr += 3, o += 4) {
        const A = table[o],
          B = table[o + 1],
          C2 = table[o + 2];
        const x0r = ur + Q[kr],
          x0g = ug + Q[kr + 1];
        const x1r = Tr - x0r,
          x1g = Tg - x0g;
        const score = (B * x0r * x0r - C2 * x0r * x1r + A * x1r * x1r + (B * x0g * x0g - C2 * x0g * x1g + A * x1g * x1g)) * table[o + 3];
        if (score > threshold) {
          pendingScores[pending] = score;
          pendingK[pending] = k;
          pending++;
        }
      }
      if (pending > 0) threshold = keepPending(scratch, pending, i, j);
    }
  }
}

/** searchSplitsRGB for any weights (BC3's colour half weighs green alone). */
function searchWeightedSplits(scratch: ClusterScratch, fourColour: boolean, w0: number, w1: number, w2: number): void {
  const P = scratch.prefix,
    Q = scratch.scaled;
  const table = fourColour ? FOUR : THREE;
  const a1 = fourColour ? 2 / 3 : 1 / 2;
  const Tr = P[48],
    Tg = P[49],
    Tb = P[50];
  const pendingScores = scratch.pendingScores,
    pendingK = scratch.pendingK;
  let threshold = scratch.scores[scratch.scores.length - 1];
  let o = 0;
  for (let i = 0; i <= 16; i++) {
    const ir = 3 * i;
    for (let j = i; j <= 16; j++) {
      const jr = 3 * j;
      const ur = P[ir] + a1 * (P[jr] - P[ir]) - Q[jr];
      const ug = P[ir + 1] + a1 * (P[jr + 1] - P[ir + 1]) - Q[jr + 1];
      const ub = P[ir + 2] + a1 * (P[jr + 2] - P[ir + 2]) - Q[jr + 2];
      const kEnd = fourColour ? 16 : j;
      let pending = 0;
      for (let k = j, kr = jr; k <= kEnd; k++, kr += 3, o += 4) {
        const A = table[o],
          B = table[o + 1],
          C2 = table[o + 2];
        const x0r = ur + Q[kr],
          x0g = ug + Q[kr + 1],
          x0b = ub + Q[kr + 2];
        const x1r = Tr - x0r,
          x1g = Tg - x0g,
          x1b = Tb - x0b;
        const score =
          (w0 * (B * x0r * x0r - C2 * x0r * x1r + A * x1r * x1r) +
            w1 * (B * x0g * x0g - C2 * x0g * x1g + A * x1g * x1g) +
            w2 * (B * x0b * x0b - C2 * x0b * x1b + A * x1b * x1b)) *
          table[o + 3];
        if (score > threshold) {
          pendingScores[pending] = score;
          pendingK[pending] = k;
          pending++;
        }
      }
      if (pending > 0) threshold = keepPending(scratch, pending, i, j);
    }
  }
}

/**
 * The best splits' real-valued endpoints into `scratch.endpoints`, best first; returns how many
 * (at most the scratch's capacity; 0 if no split has a solvable fit, as when all texels are
 * equal). `projections` are the texels' positions along the principal axis; `weights` the
 * channels' weights. `sameBlock` skips the sort when the texels and projections are those of the
 * last call (`high` fits the same order in both modes).
 */
export function clusterFit(
  texels: Float32Array,
  projections: Float64Array,
  weights: Float64Array,
  fourColour: boolean,
  scratch: ClusterScratch,
  /** The texels and projections of the last call: its order and prefix sums still hold. */
  sameBlock = false,
): number {
  const P = scratch.prefix;
  if (!sameBlock) {
    const order = scratch.order;
    for (let i = 0; i < 16; i++) order[i] = i;
    const t = projections;
    // Insertion sort, largest projection first: the e0 end comes first.
    for (let i = 1; i < 16; i++) {
      const v = order[i];
      let j = i - 1;
      while (j >= 0 && t[order[j]] < t[v]) {
        order[j + 1] = order[j];
        j--;
      }
      order[j + 1] = v;
    }
    for (let c = 0; c < 3; c++) P[c] = 0;
    for (let i = 0; i < 16; i++) {
      for (let c = 0; c < 3; c++) P[3 * (i + 1) + c] = P[3 * i + c] + texels[3 * order[i] + c];
    }
  }
  const w0 = weights[0],
    w1 = weights[1],
    w2 = weights[2];
  const scores = scratch.scores,
    splits = scratch.splits,
    capacity = scores.length;
  scores.fill(-Infinity);
  const a1 = fourColour ? 2 / 3 : 1 / 2,
    a2 = fourColour ? 1 / 3 : 1 / 2;
  const Q = scratch.scaled;
  for (let n = 0; n < 51; n++) Q[n] = a2 * P[n];
  // The normal metrics weigh the channels 1, 1, 1 or 1, 1, 0: a product by 1 is exact and a
  // channel of weight 0 adds ±0, so leaving them out gives the same scores to the last bit.
  if (w0 === 1 && w1 === 1 && w2 === 1) searchSplitsRGB(scratch, fourColour);
  else if (w0 === 1 && w1 === 1 && w2 === 0) searchSplitsRG(scratch, fourColour);
  else searchWeightedSplits(scratch, fourColour, w0, w1, w2);
  const b1 = 1 - a1,
    b2 = 1 - a2;
  let found = 0;
  const E = scratch.endpoints;
  for (; found < capacity && scores[found] > -Infinity; found++) {
    const i = splits[3 * found],
      j = splits[3 * found + 1],
      k = splits[3 * found + 2];
    const n2 = j - i,
      n3 = k - j,
      n1 = 16 - k;
    const A = i + n2 * a1 * a1 + n3 * a2 * a2;
    const B = n1 + n2 * b1 * b1 + n3 * b2 * b2;
    const C = n2 * a1 * b1 + n3 * a2 * b2;
    const det = A * B - C * C;
    if (!(det > 1e-9)) break; // only unsolvable splits are left (all texels alike)
    for (let c = 0; c < 3; c++) {
      const x0 = P[3 * i + c] + a1 * (P[3 * j + c] - P[3 * i + c]) + a2 * (P[3 * k + c] - P[3 * j + c]);
      const x1 = P[48 + c] - x0;
      E[6 * found + c] = (B * x0 - C * x1) / det;
      E[6 * found + 3 + c] = (A * x1 - C * x0) / det;
    }
  }
  return found;
}
