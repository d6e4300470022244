/**
 * Two blocks in the two lanes of f64x2 (block A in lane 0, B in lane 1): their texels and target
 * normals, texel by texel, and the measure of a pair for each at once, each lane with the scalar
 * measure's operations in its order (error.ts), run to its end (a losing pair is dropped either
 * way; the scalar measure's early stop only saves time). pair.ts starts `fast` on two blocks of
 * several colours this way; solid.ts encodes two blocks of one colour.
 */
import { entriesOf } from './error';

/** The two blocks' texels and target normals, texel by texel, block A in lane 0 and B in lane 1. */
export const laneR = new StaticArray<f64>(32);
export const laneG = new StaticArray<f64>(32);
export const laneB = new StaticArray<f64>(32);
export const laneX = new StaticArray<f64>(32);
export const laneY = new StaticArray<f64>(32);
export const laneZ = new StaticArray<f64>(32);

/** Scratch: each lane's four entry normals, and its indices from the last measure. */
const entries = new StaticArray<f64>(24);
export const idx = new StaticArray<i32>(32);
/** Each lane's total from the last measure. */
export const totals = new StaticArray<f64>(2);

function at(a: StaticArray<f64>, i: i32): v128 {
  return v128.load(changetype<usize>(a) + <usize>(i << 4));
}

/** Both pairs measured to the end against the targets X, Y, Z (two lanes each): each lane's total into totals[lane], its indices into idx[16 · lane + i]. */
export function measureBoth(a0: i32, a1: i32, b0: i32, b1: i32, X: StaticArray<f64>, Y: StaticArray<f64>, Z: StaticArray<f64>): void {
  entriesOf(a0, a1, entries, 0);
  entriesOf(b0, b1, entries, 12);
  const e = changetype<usize>(entries);
  // f64x2(A's component, B's component) for each of the 12.
  const e0x = f64x2(load<f64>(e), load<f64>(e + 96)),
    e0y = f64x2(load<f64>(e + 8), load<f64>(e + 104)),
    e0z = f64x2(load<f64>(e + 16), load<f64>(e + 112)),
    e1x = f64x2(load<f64>(e + 24), load<f64>(e + 120)),
    e1y = f64x2(load<f64>(e + 32), load<f64>(e + 128)),
    e1z = f64x2(load<f64>(e + 40), load<f64>(e + 136)),
    e2x = f64x2(load<f64>(e + 48), load<f64>(e + 144)),
    e2y = f64x2(load<f64>(e + 56), load<f64>(e + 152)),
    e2z = f64x2(load<f64>(e + 64), load<f64>(e + 160)),
    e3x = f64x2(load<f64>(e + 72), load<f64>(e + 168)),
    e3y = f64x2(load<f64>(e + 80), load<f64>(e + 176)),
    e3z = f64x2(load<f64>(e + 88), load<f64>(e + 184));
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
