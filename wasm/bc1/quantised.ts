/**
 * The cluster fit as libsquish chooses, as src/texture/codecs/bc1/bc1-quantised-fit.ts has it:
 * each split judged by its clamped, 565-rounded pair, and the texels re-ordered along the chosen
 * pair's line while the order changes and the error falls (at most 8 times). A start of the
 * polishing search only (wider.ts).
 */
import { state, texels, projections } from './state';
import { EXPAND5, EXPAND6, NEAREST5, NEAREST6 } from './tables';

const order = new StaticArray<i32>(16);
const lastOrder = new StaticArray<i32>(16);
const P = new StaticArray<f64>(51);
const own = new StaticArray<f64>(16);
/** The best pair's 8-bit ends (e0 rgb, e1 rgb). */
export const quantisedEnds = new StaticArray<f64>(6);

function quantise(v: f64, c: i32): f64 {
  const byte = v <= 0 ? 0 : v >= 255 ? 255 : <i32>Math.round(v);
  return <f64>(c == 1 ? EXPAND6[NEAREST6[byte]] : EXPAND5[NEAREST5[byte]]);
}

/** The pair libsquish's cluster fit would choose into quantisedEnds; its weighted squared error, Infinity when no split fits. */
export function quantisedClusterFit(fourColour: bool): f64 {
  const a1: f64 = fourColour ? 2.0 / 3.0 : 1.0 / 2.0,
    a2: f64 = fourColour ? 1.0 / 3.0 : 1.0 / 2.0;
  const b1 = 1 - a1,
    b2 = 1 - a2;
  const w0 = state.w0,
    w1 = state.w1,
    w2 = state.w2;
  let t = projections;
  let bestError = Infinity;
  for (let i = 0; i < 16; i++) lastOrder[i] = 255;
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
      if (order[i] != lastOrder[i]) {
        same = false;
        break;
      }
    if (same) break;
    for (let i = 0; i < 16; i++) lastOrder[i] = order[i];
    for (let c = 0; c < 3; c++) P[c] = 0;
    for (let i = 0; i < 16; i++) {
      for (let c = 0; c < 3; c++) P[3 * (i + 1) + c] = P[3 * i + c] + texels[3 * order[i] + c];
    }
    let iterationError = Infinity;
    let e0r: f64 = 0,
      e0g: f64 = 0,
      e0b: f64 = 0,
      e1r: f64 = 0,
      e1g: f64 = 0,
      e1b: f64 = 0;
    for (let i = 0; i <= 16; i++) {
      for (let j = i; j <= 16; j++) {
        for (let k = j; k <= (fourColour ? 16 : j); k++) {
          const n2 = <f64>(j - i),
            n3 = <f64>(k - j),
            n1 = <f64>(16 - k);
          const A = <f64>i + n2 * a1 * a1 + n3 * a2 * a2;
          const B = n1 + n2 * b1 * b1 + n3 * b2 * b2;
          const C = n2 * a1 * b1 + n3 * a2 * b2;
          const det = A * B - C * C;
          if (!(det > 1e-9)) continue;
          let error: f64 = 0;
          let q0r: f64 = 0,
            q0g: f64 = 0,
            q0b: f64 = 0,
            q1r: f64 = 0,
            q1g: f64 = 0,
            q1b: f64 = 0;
          for (let c = 0; c < 3; c++) {
            const w = c == 0 ? w0 : c == 1 ? w1 : w2;
            const x0 =
              unchecked(P[3 * i + c]) +
              a1 * (unchecked(P[3 * j + c]) - unchecked(P[3 * i + c])) +
              a2 * (unchecked(P[3 * k + c]) - unchecked(P[3 * j + c]));
            const x1 = unchecked(P[48 + c]) - x0;
            const q0 = quantise((B * x0 - C * x1) / det, c),
              q1 = quantise((A * x1 - C * x0) / det, c);
            error += w * (q0 * q0 * A + q1 * q1 * B + 2 * q0 * q1 * C - 2 * q0 * x0 - 2 * q1 * x1);
            if (c == 0) {
              q0r = q0;
              q1r = q1;
            } else if (c == 1) {
              q0g = q0;
              q1g = q1;
            } else {
              q0b = q0;
              q1b = q1;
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
    quantisedEnds[0] = e0r;
    quantisedEnds[1] = e0g;
    quantisedEnds[2] = e0b;
    quantisedEnds[3] = e1r;
    quantisedEnds[4] = e1g;
    quantisedEnds[5] = e1b;
    const dr = (e0r - e1r) * w0,
      dg = (e0g - e1g) * w1,
      db = (e0b - e1b) * w2;
    t = own;
    for (let i = 0; i < 16; i++) own[i] = texels[3 * i] * dr + texels[3 * i + 1] * dg + texels[3 * i + 2] * db;
  }
  return bestError;
}
