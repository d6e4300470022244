/**
 * Two blocks in the two lanes of f64x2 (block A in lane 0, B in lane 1): their texels and target
 * normals, texel by texel, and the measure of a pair for each at once, each lane with the scalar
 * measure's operations in its order (error.ts), run to its end (a losing pair is dropped either
 * way; the scalar measure's early stop only saves time). pair.ts starts `fast` on two blocks of
 * several colours this way; solid.ts encodes two blocks of one colour.
 */
import { paletteInto } from './error';
import { state } from './state';
import { UNPACK } from './tables';

/** The two blocks' texels and target normals, texel by texel, block A in lane 0 and B in lane 1. */
export const laneR = new StaticArray<f64>(32);
export const laneG = new StaticArray<f64>(32);
export const laneB = new StaticArray<f64>(32);
export const laneX = new StaticArray<f64>(32);
export const laneY = new StaticArray<f64>(32);
export const laneZ = new StaticArray<f64>(32);

/** Scratch: both pairs' palettes (lane A's 12 bytes, then B's), and their entries as unit normals, entry k's component c at lanes 2·(3k + c) and 2·(3k + c) + 1. */
const palettes = new StaticArray<i32>(24);
const entries = new StaticArray<f64>(24);
export const idx = new StaticArray<i32>(32);
/** Each lane's total from the last measure. */
export const totals = new StaticArray<f64>(2);

function at(a: StaticArray<f64>, i: i32): v128 {
  return v128.load(changetype<usize>(a) + <usize>(i << 4));
}

function byte(lane: i32, n: i32): f64 {
  return unchecked(UNPACK[unchecked(palettes[12 * lane + n])]);
}

/**
 * Both pairs' four entries as unit normals, as error.ts's unpackEntry makes each, lane by lane
 * (a lane's operations are the scalar ones in their order); a pair of equal codes has one entry,
 * which then stands in all four places (the nearest of four equal entries is the first).
 */
function entriesBoth(a0: i32, a1: i32, b0: i32, b1: i32): void {
  paletteInto(a0, a1, palettes, 0);
  paletteInto(b0, b1, palettes, 12);
  const xy = state.xy;
  const e = changetype<usize>(entries);
  const zero = f64x2.splat(0),
    one = f64x2.splat(1),
    tiny = f64x2.splat(1e-9);
  for (let k = 0; k < 4; k++) {
    const x = f64x2(byte(0, 3 * k), byte(1, 3 * k)),
      y = f64x2(byte(0, 3 * k + 1), byte(1, 3 * k + 1));
    const z = xy
      ? f64x2.sqrt(f64x2.pmax(zero, f64x2.sub(f64x2.sub(one, f64x2.mul(x, x)), f64x2.mul(y, y))))
      : f64x2(byte(0, 3 * k + 2), byte(1, 3 * k + 2));
    const length = f64x2.sqrt(f64x2.add(f64x2.add(f64x2.mul(x, x), f64x2.mul(y, y)), f64x2.mul(z, z)));
    const inverse = f64x2.div(one, length);
    const unit = f64x2.gt(length, tiny);
    const o = e + <usize>(k * 48);
    v128.store(o, v128.bitselect(f64x2.mul(x, inverse), zero, unit));
    v128.store(o + 16, v128.bitselect(f64x2.mul(y, inverse), zero, unit));
    v128.store(o + 32, v128.bitselect(f64x2.mul(z, inverse), one, unit));
  }
  if (a0 == a1) for (let n = 6; n < 24; n += 2) unchecked((entries[n] = entries[n % 6]));
  if (b0 == b1) for (let n = 7; n < 24; n += 2) unchecked((entries[n] = entries[(n % 6) | 1]));
}

/** Both pairs measured to the end against the targets X, Y, Z (two lanes each): each lane's total into totals[lane], its indices into idx[16 · lane + i]. */
export function measureBoth(a0: i32, a1: i32, b0: i32, b1: i32, X: StaticArray<f64>, Y: StaticArray<f64>, Z: StaticArray<f64>): void {
  entriesBoth(a0, a1, b0, b1);
  const e0x = at(entries, 0),
    e0y = at(entries, 1),
    e0z = at(entries, 2),
    e1x = at(entries, 3),
    e1y = at(entries, 4),
    e1z = at(entries, 5),
    e2x = at(entries, 6),
    e2y = at(entries, 7),
    e2z = at(entries, 8),
    e3x = at(entries, 9),
    e3y = at(entries, 10),
    e3z = at(entries, 11);
  const two = f64x2.splat(2),
    zero = f64x2.splat(0);
  let total = zero;
  for (let i = 0; i < 16; i++) {
    const x = at(X, i),
      y = at(Y, i),
      z = at(Z, i);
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
    total = f64x2.add(total, f64x2.sqrt(f64x2.pmax(zero, f64x2.sub(two, f64x2.mul(two, bestDot)))));
    unchecked((idx[i] = <i32>i64x2.extract_lane(best, 0)));
    unchecked((idx[16 + i] = <i32>i64x2.extract_lane(best, 1)));
  }
  unchecked((totals[0] = f64x2.extract_lane(total, 0)));
  unchecked((totals[1] = f64x2.extract_lane(total, 1)));
}
