/**
 * Cluster fit for BC1 (after libsquish's ClusterFit): with the 16 texels ordered along the
 * block's principal axis, every split of that order into the palette's runs is a candidate set
 * of indices; each split has a closed-form least-squares endpoint pair and error, from prefix
 * sums. Four-colour runs e0, 2/3, 1/3, e1: 969 splits; three-colour runs e0, 1/2, e1: 153.
 */

export interface ClusterScratch {
  order: Uint8Array;
  prefix: Float64Array;
}

export function createClusterScratch(): ClusterScratch {
  return { order: new Uint8Array(16), prefix: new Float64Array(17 * 3) };
}

/**
 * The best split's real-valued endpoints into e0 and e1. `projections` are the texels'
 * positions along the principal axis; `weights` the channels' weights. False if no split has a
 * solvable fit (all texels equal).
 */
export function clusterFit(
  texels: Float32Array,
  projections: Float64Array,
  weights: Float64Array,
  fourColour: boolean,
  e0: Float64Array,
  e1: Float64Array,
  scratch: ClusterScratch,
): boolean {
  const order = scratch.order;
  for (let i = 0; i < 16; i++) order[i] = i;
  const t = projections;
  // Insertion sort, largest projection first: the e0 end comes first.
  for (let i = 1; i < 16; i++) {
    const v = order[i];
    let j = i - 1;
    while (j >= 0 && t[order[j]] < t[v]) { order[j + 1] = order[j]; j--; }
    order[j + 1] = v;
  }
  const P = scratch.prefix;
  for (let c = 0; c < 3; c++) P[c] = 0;
  for (let i = 0; i < 16; i++) {
    for (let c = 0; c < 3; c++) P[3 * (i + 1) + c] = P[3 * i + c] + texels[3 * order[i] + c];
  }
  const w = weights;
  let bestScore = -Infinity;
  let found = false;
  // A run [a, b) of the order has sum P[b] − P[a] and b − a texels.
  const tryRuns = (i: number, j: number, k: number, alphaMid1: number, alphaMid2: number) => {
    const n0 = i, n2 = j - i, n3 = k - j, n1 = 16 - k;
    const a1 = alphaMid1, a2 = alphaMid2;
    const A = n0 + n2 * a1 * a1 + n3 * a2 * a2;
    const B = n1 + n2 * (1 - a1) * (1 - a1) + n3 * (1 - a2) * (1 - a2);
    const C = n2 * a1 * (1 - a1) + n3 * a2 * (1 - a2);
    const det = A * B - C * C;
    if (!(det > 1e-9)) return;
    let score = 0;
    for (let c = 0; c < 3; c++) {
      if (w[c] === 0) continue;
      const s0 = P[3 * i + c], s2 = P[3 * j + c] - P[3 * i + c], s3 = P[3 * k + c] - P[3 * j + c], s1 = P[48 + c] - P[3 * k + c];
      const x0 = s0 + a1 * s2 + a2 * s3;
      const x1 = s1 + (1 - a1) * s2 + (1 - a2) * s3;
      const e0 = (B * x0 - C * x1) / det;
      const e1 = (A * x1 - C * x0) / det;
      // At the least-squares optimum the error is Σx² − e0·x0 − e1·x1: maximise e0·x0 + e1·x1.
      score += w[c] * (e0 * x0 + e1 * x1);
    }
    if (score > bestScore) {
      bestScore = score;
      found = true;
      for (let c = 0; c < 3; c++) {
        const s0 = P[3 * i + c], s2 = P[3 * j + c] - P[3 * i + c], s3 = P[3 * k + c] - P[3 * j + c], s1 = P[48 + c] - P[3 * k + c];
        const x0 = s0 + a1 * s2 + a2 * s3;
        const x1 = s1 + (1 - a1) * s2 + (1 - a2) * s3;
        e0[c] = (B * x0 - C * x1) / det;
        e1[c] = (A * x1 - C * x0) / det;
      }
    }
  };
  if (fourColour) {
    for (let i = 0; i <= 16; i++) for (let j = i; j <= 16; j++) for (let k = j; k <= 16; k++) tryRuns(i, j, k, 2 / 3, 1 / 3);
  } else {
    for (let i = 0; i <= 16; i++) for (let j = i; j <= 16; j++) tryRuns(i, j, j, 1 / 2, 1 / 2);
  }
  return found;
}
