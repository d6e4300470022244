/**
 * A candidate pair's error, as src/texture/codecs/bc1/bc1-block-error.ts measures it for the
 * normal metrics, with the same arithmetic in the same order, so the same sums to the last bit:
 * the pair's palette, its entries as unit normals, each texel's nearest entry by angle, and the
 * objective (Σ chord for the mean; Σ (1 − cos) plus the worst for `worst`; Σ chord plus the
 * worst chord's excess while a block is polished). The mean's loop, the hot one, runs two texels
 * at once in f64x2 lanes: each lane does the scalar loop's operations, and the running total is
 * added texel by texel in order; it is compared with the limit every four texels, not after each
 * (a total at or past the limit only grows, and loses as the scalar one does).
 */
import { state, tx, ty, tz, indices } from './state';
import { EXPAND5, EXPAND6, UNPACK } from './tables';

/** The angle beyond which one texel is far off (45°), and its chord, 2·sin(θ/2), as JavaScript computes them. */
export const WORST_LEVEL: f64 = (45 * Math.PI) / 180;
export const WORST_LEVEL_CHORD: f64 = 2 * Math.sin(WORST_LEVEL / 2);

const palette = new StaticArray<i32>(12);
const entryNormals = new StaticArray<f64>(12);

/** The pair's palette bytes (four entries, r g b each) into out[at..at+11]. */
export function paletteInto(colour0: i32, colour1: i32, out: StaticArray<i32>, at: i32): void {
  const r0 = unchecked(EXPAND5[colour0 >> 11]),
    g0 = unchecked(EXPAND6[(colour0 >> 5) & 63]),
    b0 = unchecked(EXPAND5[colour0 & 31]);
  const r1 = unchecked(EXPAND5[colour1 >> 11]),
    g1 = unchecked(EXPAND6[(colour1 >> 5) & 63]),
    b1 = unchecked(EXPAND5[colour1 & 31]);
  unchecked((out[at] = r0));
  unchecked((out[at + 1] = g0));
  unchecked((out[at + 2] = b0));
  unchecked((out[at + 3] = r1));
  unchecked((out[at + 4] = g1));
  unchecked((out[at + 5] = b1));
  if (colour0 > colour1) {
    unchecked((out[at + 6] = ((2 * r0 + r1) * 43691) >> 17));
    unchecked((out[at + 7] = ((2 * g0 + g1) * 43691) >> 17));
    unchecked((out[at + 8] = ((2 * b0 + b1) * 43691) >> 17));
    unchecked((out[at + 9] = ((r0 + 2 * r1) * 43691) >> 17));
    unchecked((out[at + 10] = ((g0 + 2 * g1) * 43691) >> 17));
    unchecked((out[at + 11] = ((b0 + 2 * b1) * 43691) >> 17));
  } else {
    unchecked((out[at + 6] = (r0 + r1) >> 1));
    unchecked((out[at + 7] = (g0 + g1) >> 1));
    unchecked((out[at + 8] = (b0 + b1) >> 1));
    unchecked((out[at + 9] = 0));
    unchecked((out[at + 10] = 0));
    unchecked((out[at + 11] = 0));
  }
}

function fillPalette(colour0: i32, colour1: i32): void {
  paletteInto(colour0, colour1, palette, 0);
}

/** Entry k's palette bytes as a unit normal, the shader's way, into entryNormals. */
function unpackEntry(k: i32, xy: bool): void {
  const x = unchecked(UNPACK[unchecked(palette[3 * k])]),
    y = unchecked(UNPACK[unchecked(palette[3 * k + 1])]);
  const z = xy ? Math.sqrt(Math.max(0, 1 - x * x - y * y)) : unchecked(UNPACK[unchecked(palette[3 * k + 2])]);
  const length = Math.sqrt(x * x + y * y + z * z);
  const o = 3 * k;
  if (length > 1e-9) {
    const inverse = 1 / length;
    unchecked((entryNormals[o] = x * inverse));
    unchecked((entryNormals[o + 1] = y * inverse));
    unchecked((entryNormals[o + 2] = z * inverse));
  } else {
    unchecked((entryNormals[o] = 0));
    unchecked((entryNormals[o + 1] = 0));
    unchecked((entryNormals[o + 2] = 1));
  }
}

/** The palette's first `entries` entries as unit normals. */
function unpackEntries(entries: i32): void {
  const xy = state.xy;
  for (let k = 0; k < entries; k++) unpackEntry(k, xy);
}

/** The pair's objective, each texel's nearest entry into `indices`; stops once the sum reaches `limit`. */
export function measure(colour0: i32, colour1: i32, limit: f64): f64 {
  fillPalette(colour0, colour1);
  const entries = colour0 == colour1 ? 1 : 4;
  unpackEntries(entries);
  if (entries == 4 && state.worstWeight == 0 && state.polishWeight == 0) return meanOfFour(limit);
  return general(entries, limit);
}

/** The mean objective over four entries: two texels per step, the total added in texel order. */
function meanOfFour(limit: f64): f64 {
  const e0x = f64x2.splat(unchecked(entryNormals[0])),
    e0y = f64x2.splat(unchecked(entryNormals[1])),
    e0z = f64x2.splat(unchecked(entryNormals[2])),
    e1x = f64x2.splat(unchecked(entryNormals[3])),
    e1y = f64x2.splat(unchecked(entryNormals[4])),
    e1z = f64x2.splat(unchecked(entryNormals[5])),
    e2x = f64x2.splat(unchecked(entryNormals[6])),
    e2y = f64x2.splat(unchecked(entryNormals[7])),
    e2z = f64x2.splat(unchecked(entryNormals[8])),
    e3x = f64x2.splat(unchecked(entryNormals[9])),
    e3y = f64x2.splat(unchecked(entryNormals[10])),
    e3z = f64x2.splat(unchecked(entryNormals[11]));
  const two = f64x2.splat(2),
    zero = f64x2.splat(0);
  const px = changetype<usize>(tx),
    py = changetype<usize>(ty),
    pz = changetype<usize>(tz);
  let total: f64 = 0;
  for (let i = 0; i < 16; i += 2) {
    const at = <usize>(i << 3);
    const x = v128.load(px + at),
      y = v128.load(py + at),
      z = v128.load(pz + at);
    let bestDot = f64x2.add(f64x2.add(f64x2.mul(x, e0x), f64x2.mul(y, e0y)), f64x2.mul(z, e0z));
    let best = i64x2.splat(0);
    const d1 = f64x2.add(f64x2.add(f64x2.mul(x, e1x), f64x2.mul(y, e1y)), f64x2.mul(z, e1z));
    let better = f64x2.gt(d1, bestDot);
    bestDot = v128.bitselect(d1, bestDot, better);
    best = v128.bitselect(i64x2.splat(1), best, better);
    const d2 = f64x2.add(f64x2.add(f64x2.mul(x, e2x), f64x2.mul(y, e2y)), f64x2.mul(z, e2z));
    better = f64x2.gt(d2, bestDot);
    bestDot = v128.bitselect(d2, bestDot, better);
    best = v128.bitselect(i64x2.splat(2), best, better);
    const d3 = f64x2.add(f64x2.add(f64x2.mul(x, e3x), f64x2.mul(y, e3y)), f64x2.mul(z, e3z));
    better = f64x2.gt(d3, bestDot);
    bestDot = v128.bitselect(d3, bestDot, better);
    best = v128.bitselect(i64x2.splat(3), best, better);
    // chord > 0 ? chord : 0, as the scalar loop has it (pmax(0, c) is 0 < c ? c : 0).
    const chord = f64x2.sqrt(f64x2.pmax(zero, f64x2.sub(two, f64x2.mul(two, bestDot))));
    unchecked((indices[i] = <i32>i64x2.extract_lane(best, 0)));
    unchecked((indices[i + 1] = <i32>i64x2.extract_lane(best, 1)));
    total += f64x2.extract_lane(chord, 0);
    total += f64x2.extract_lane(chord, 1);
    // Checked every second step: a total at or above the limit only grows, and loses either way.
    if ((i & 2) != 0 && total >= limit) return total;
  }
  return total;
}

/** Any number of entries, and the `worst` and polishing objectives: the scalar loop. */
function general(entries: i32, limit: f64): f64 {
  const mean = state.worstWeight == 0;
  const polish = state.polishWeight;
  let total: f64 = 0;
  let worst: f64 = 0;
  for (let i = 0; i < 16; i++) {
    const x = unchecked(tx[i]),
      y = unchecked(ty[i]),
      z = unchecked(tz[i]);
    let best = 0,
      bestDot = x * unchecked(entryNormals[0]) + y * unchecked(entryNormals[1]) + z * unchecked(entryNormals[2]);
    for (let k = 1; k < entries; k++) {
      const d = x * unchecked(entryNormals[3 * k]) + y * unchecked(entryNormals[3 * k + 1]) + z * unchecked(entryNormals[3 * k + 2]);
      if (d > bestDot) {
        bestDot = d;
        best = k;
      }
    }
    unchecked((indices[i] = best));
    if (polish > 0) {
      const chord = Math.sqrt(Math.max(0, 2 - 2 * bestDot));
      total += chord;
      if (chord > worst) worst = chord;
      const excess = worst > WORST_LEVEL_CHORD ? worst - WORST_LEVEL_CHORD : 0;
      if (total + polish * excess >= limit) return total + polish * excess;
    } else if (mean) {
      total += Math.sqrt(Math.max(0, 2 - 2 * bestDot));
      if (total >= limit) return total;
    } else {
      total += 1 - bestDot;
      if (1 - bestDot > worst) worst = 1 - bestDot;
    }
  }
  if (polish > 0) return total + polish * (worst > WORST_LEVEL_CHORD ? worst - WORST_LEVEL_CHORD : 0);
  return total + state.worstWeight * worst;
}

/** Σ of the exact angles (radians) of a pair with its indices; the largest into state.worstAngle. */
export function exactAngles(colour0: i32, colour1: i32, chosen: StaticArray<i32>): f64 {
  fillPalette(colour0, colour1);
  unpackEntries(4);
  let total: f64 = 0,
    worst: f64 = 0;
  for (let i = 0; i < 16; i++) {
    const k = 3 * unchecked(chosen[i]);
    const d =
      unchecked(tx[i]) * unchecked(entryNormals[k]) +
      unchecked(ty[i]) * unchecked(entryNormals[k + 1]) +
      unchecked(tz[i]) * unchecked(entryNormals[k + 2]);
    const angle = Math.acos(Math.min(1, Math.max(-1, d)));
    total += angle;
    if (angle > worst) worst = angle;
  }
  state.worstAngle = worst;
  return total;
}
