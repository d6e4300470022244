/**
 * The cluster fit as libsquish chooses (quantisedClusterFit): each split of the block's order
 * judged by its clamped, 565 pair, re-ordered along that pair. Slower than bc1-cluster-fit.ts's
 * closed-form fit, and only a start for `high`'s polish of a block whose worst texel is far off
 * (bc1-worst-texel.ts, polishWorst; bc1-wider-search.ts).
 */
import { EXPAND5, EXPAND6, NEAREST5, NEAREST6 } from './rgb565';

const QUANT_EXPAND = [EXPAND5, EXPAND6, EXPAND5] as const;
const QUANT_NEAREST = [NEAREST5, NEAREST6, NEAREST5] as const;

/** An 8-bit channel value (any real) rounded to the nearest value a 565 field can hold. */
function quantise(v: number, c: number): number {
  const byte = v <= 0 ? 0 : v >= 255 ? 255 : Math.round(v);
  return QUANT_EXPAND[c][QUANT_NEAREST[c][byte]];
}

/** Scratch of quantisedClusterFit: the order, its prefix sums, and the last order tried. */
export interface QuantisedFitScratch {
  order: Uint8Array;
  lastOrder: Uint8Array;
  prefix: Float64Array;
  projections: Float64Array;
}

export function createQuantisedFitScratch(): QuantisedFitScratch {
  return { order: new Uint8Array(16), lastOrder: new Uint8Array(16), prefix: new Float64Array(17 * 3), projections: new Float64Array(16) };
}

/**
 * libsquish's ClusterFit as it chooses: each split's least-squares endpoints are clamped to
 * 0..255 and rounded to 565 before its error is measured (so a fit that would reach past the
 * cube is judged by the pair it can really have), and the texels are re-ordered along the
 * chosen pair's line and fitted again while the order changes and the error falls (at most 8
 * times). `projections` give the first order. Writes the best pair's 8-bit endpoints into `out`
 * (e0 rgb, e1 rgb) and returns its weighted squared RGB error, Infinity when no split fits.
 */
export function quantisedClusterFit(
  texels: Float32Array,
  projections: Float64Array,
  weights: Float64Array,
  fourColour: boolean,
  scratch: QuantisedFitScratch,
  out: Float64Array,
): number {
  const { order, lastOrder, prefix: P } = scratch;
  const a1 = fourColour ? 2 / 3 : 1 / 2,
    a2 = fourColour ? 1 / 3 : 1 / 2;
  const b1 = 1 - a1,
    b2 = 1 - a2;
  let t = projections;
  let bestError = Infinity;
  lastOrder.fill(255);
  for (let iteration = 0; iteration < 8; iteration++) {
    for (let i = 0; i < 16; i++) order[i] = i;
    for (let i = 1; i < 16; i++) {
      const v = order[i];
      let j = i - 1;
      while (j >= 0 && t[order[j]] < t[v]) {
        order[j + 1] = order[j];
        j--;
      }
      order[j + 1] = v;
    }
    let same = true;
    for (let i = 0; i < 16; i++)
      if (order[i] !== lastOrder[i]) {
        same = false;
        break;
      }
    if (same) break;
    lastOrder.set(order);
    for (let c = 0; c < 3; c++) P[c] = 0;
    for (let i = 0; i < 16; i++) {
      for (let c = 0; c < 3; c++) P[3 * (i + 1) + c] = P[3 * i + c] + texels[3 * order[i] + c];
    }
    let iterationError = Infinity;
    let e0r = 0,
      e0g = 0,
      e0b = 0,
      e1r = 0,
      e1g = 0,
      e1b = 0;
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
          if (!(det > 1e-9)) continue;
          let error = 0;
          let q0r = 0,
            q0g = 0,
            q0b = 0,
            q1r = 0,
            q1g = 0,
            q1b = 0;
          for (let c = 0; c < 3; c++) {
            const w = weights[c];
            const x0 = P[3 * i + c] + a1 * (P[3 * j + c] - P[3 * i + c]) + a2 * (P[3 * k + c] - P[3 * j + c]);
            const x1 = P[48 + c] - x0;
            const e0 = quantise((B * x0 - C * x1) / det, c),
              e1 = quantise((A * x1 - C * x0) / det, c);
            error += w * (e0 * e0 * A + e1 * e1 * B + 2 * e0 * e1 * C - 2 * e0 * x0 - 2 * e1 * x1);
            if (c === 0) {
              q0r = e0;
              q1r = e1;
            } else if (c === 1) {
              q0g = e0;
              q1g = e1;
            } else {
              q0b = e0;
              q1b = e1;
            }
          }
          if (error < iterationError) {
            iterationError = error;
            e0r = q0r;
            e0g = q0g;
            e0b = q0b;
            e1r = q1r;
            e1g = q1g;
            e1b = q1b;
          }
        }
      }
    }
    if (!(iterationError < bestError)) break;
    bestError = iterationError;
    out[0] = e0r;
    out[1] = e0g;
    out[2] = e0b;
    out[3] = e1r;
    out[4] = e1g;
    out[5] = e1b;
    // The next order: along the chosen pair's line, in the weighted space.
    const dr = (e0r - e1r) * weights[0],
      dg = (e0g - e1g) * weights[1],
      db = (e0b - e1b) * weights[2];
    t = scratch.projections;
    for (let i = 0; i < 16; i++) t[i] = texels[3 * i] * dr + texels[3 * i + 1] * dg + texels[3 * i + 2] * db;
  }
  return bestError;
}
