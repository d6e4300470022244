/**
 * `fast`'s start for two blocks at once, one in each f64x2 lane: the principal axis (3 steps),
 * its inset ends, the first pair, the least-squares refit and its pair — bc1.ts's encodeBlock for
 * a block that is not one colour, in the mean objective. Each lane does the scalar code's
 * operations in its order (the sums over texels are the same sums, texel by texel), so each
 * block's pair, indices and error are the scalar ones; what differs is only that both are done by
 * the same instructions, and that a measure runs to its end rather than stopping once it cannot
 * win (a pair that loses is dropped either way; the early stop only saves time).
 *
 * Afterwards, for `high`, laneResult() hands a block's state to the scalar search as if it had
 * made it itself.
 */
import { setAxis } from './axis';
import { idx, laneB, laneG, laneR, laneX, laneY, laneZ, measureBoth, totals } from './lanes';
import { bracket565 } from './pack';
import { NEAREST5, NEAREST6 } from './tables';
import { restart, tried } from './search';
import { state, texels, tx, ty, tz, bestIndices, e0, e1 } from './state';

function lane(v: v128, n: i32): f64 {
  return n == 0 ? f64x2.extract_lane(v, 0) : f64x2.extract_lane(v, 1);
}

function at(a: StaticArray<f64>, i: i32): v128 {
  return v128.load(changetype<usize>(a) + <usize>(i << 4));
}

/** Per lane: the best pair, its error and indices, the pairs tried, the ends, the axis. */
const bestError = new StaticArray<f64>(2);
const bestC0 = new StaticArray<i32>(2);
const bestC1 = new StaticArray<i32>(2);
const bestIdx = new StaticArray<i32>(32);
const firstPair = new StaticArray<i32>(2);
const secondPair = new StaticArray<i32>(2);
const refitted = new StaticArray<bool>(2);
const ends = new StaticArray<f64>(12);
const axes = new StaticArray<f64>(24);
const axisSteps = new StaticArray<i32>(2);
const axisStopped = new StaticArray<bool>(2);
/** Scratch: each lane's per-index sums. */
const sums = new StaticArray<f64>(32);

/** clampByte for both lanes: v ≤ 0 → 0, v ≥ 255 → 255, else Math.round(v) (ceil(v), less 1 where ceil(v) − 0.5 > v). */
function bytes(v: v128): v128 {
  const up = f64x2.ceil(v);
  const rounded = v128.bitselect(up, f64x2.sub(up, f64x2.splat(1)), f64x2.le(f64x2.sub(up, f64x2.splat(0.5)), v));
  const high = v128.bitselect(f64x2.splat(255), rounded, f64x2.ge(v, f64x2.splat(255)));
  return i32x4.trunc_sat_f64x2_s_zero(v128.bitselect(f64x2.splat(0), high, f64x2.le(v, f64x2.splat(0))));
}

const codes = new StaticArray<i32>(2);

/** nearest565 of both lanes' colour into codes[0], codes[1]. */
function nearestBoth(r: v128, g: v128, b: v128): void {
  const rr = bytes(r),
    gg = bytes(g),
    bb = bytes(b);
  unchecked(
    (codes[0] =
      (unchecked(NEAREST5[i32x4.extract_lane(rr, 0)]) << 11) |
      (unchecked(NEAREST6[i32x4.extract_lane(gg, 0)]) << 5) |
      unchecked(NEAREST5[i32x4.extract_lane(bb, 0)])),
  );
  unchecked(
    (codes[1] =
      (unchecked(NEAREST5[i32x4.extract_lane(rr, 1)]) << 11) |
      (unchecked(NEAREST6[i32x4.extract_lane(gg, 1)]) << 5) |
      unchecked(NEAREST5[i32x4.extract_lane(bb, 1)])),
  );
}

const pairs = new StaticArray<i32>(2);

/** considerEndpoints' pair for each lane's ends (four-colour order), as c0 << 16 | c1, into pairs. */
function pairsOf(e0r: v128, e0g: v128, e0b: v128, e1r: v128, e1g: v128, e1b: v128): void {
  nearestBoth(e0r, e0g, e0b);
  const a0 = codes[0],
    a1 = codes[1];
  nearestBoth(e1r, e1g, e1b);
  for (let n = 0; n < 2; n++) {
    let a = n == 0 ? a0 : a1;
    let b = codes[n];
    if (a == b) {
      const pair = bracket565((lane(e0r, n) + lane(e1r, n)) / 2, (lane(e0g, n) + lane(e1g, n)) / 2, (lane(e0b, n) + lane(e1b, n)) / 2);
      a = pair >>> 16;
      b = pair & 0xffff;
    }
    unchecked((pairs[n] = (max(a, b) << 16) | min(a, b)));
  }
}

/** Keeps lane n's measure if it beats the lane's best. */
function keep(n: i32, pair: i32): void {
  const total = unchecked(totals[n]);
  if (!(total < unchecked(bestError[n]))) return;
  unchecked((bestError[n] = total));
  unchecked((bestC0[n] = pair >>> 16));
  unchecked((bestC1[n] = pair & 0xffff));
  for (let i = 0; i < 16; i++) unchecked((bestIdx[16 * n + i] = idx[16 * n + i]));
}

/** Per lane, leastSquaresEndpoints' sums for the lane's best indices. */
function indexSums(n: i32): void {
  const s = 16 * n;
  for (let k = 0; k < 16; k++) unchecked((sums[s + k] = 0));
  for (let i = 0; i < 16; i++) {
    const o = s + 4 * unchecked(bestIdx[16 * n + i]);
    unchecked((sums[o] += laneR[2 * i + n]));
    unchecked((sums[o + 1] += laneG[2 * i + n]));
    unchecked((sums[o + 2] += laneB[2 * i + n]));
    unchecked((sums[o + 3] += 1));
  }
}

/** x·x + y·y + z·z, lane by lane. */
function norm(x: v128, y: v128, z: v128): v128 {
  return f64x2.add(f64x2.add(f64x2.mul(x, x), f64x2.mul(y, y)), f64x2.mul(z, z));
}

function sum2(k: i32): v128 {
  return f64x2(unchecked(sums[k]), unchecked(sums[16 + k]));
}

/** leastSquaresEndpoints' end (e0 if `first`, else e1) in channel c, four colours, lane by lane. */
function refitEnd(c: i32, first: bool, aa: v128, bb: v128, ab: v128, det: v128): v128 {
  const a2 = f64x2.splat(2.0 / 3.0),
    a3 = f64x2.splat(1.0 / 3.0),
    one = f64x2.splat(1);
  const p = f64x2.add(f64x2.add(sum2(c), f64x2.mul(a2, sum2(8 + c))), f64x2.mul(a3, sum2(12 + c)));
  const q = f64x2.add(f64x2.add(sum2(4 + c), f64x2.mul(f64x2.sub(one, a2), sum2(8 + c))), f64x2.mul(f64x2.sub(one, a3), sum2(12 + c)));
  return first
    ? f64x2.div(f64x2.sub(f64x2.mul(bb, p), f64x2.mul(ab, q)), det)
    : f64x2.div(f64x2.sub(f64x2.mul(aa, q), f64x2.mul(ab, p)), det);
}

/** `fast` for blocks A and B (lanes 0 and 1); laneResult() then gives each. */
export function fastPair(): void {
  const sr = f64x2.splat(state.sr),
    sg = f64x2.splat(state.sg),
    sb = f64x2.splat(state.sb);
  const zero = f64x2.splat(0);
  // startAxis: mean and weighted covariance.
  let mr = zero,
    mg = zero,
    mb = zero;
  for (let i = 0; i < 16; i++) {
    mr = f64x2.add(mr, at(laneR, i));
    mg = f64x2.add(mg, at(laneG, i));
    mb = f64x2.add(mb, at(laneB, i));
  }
  const sixteen = f64x2.splat(16);
  mr = f64x2.div(mr, sixteen);
  mg = f64x2.div(mg, sixteen);
  mb = f64x2.div(mb, sixteen);
  let rr = zero,
    rg = zero,
    rb = zero,
    gg = zero,
    gb = zero,
    bb = zero;
  for (let i = 0; i < 16; i++) {
    const r = f64x2.mul(f64x2.sub(at(laneR, i), mr), sr),
      g = f64x2.mul(f64x2.sub(at(laneG, i), mg), sg),
      b = f64x2.mul(f64x2.sub(at(laneB, i), mb), sb);
    rr = f64x2.add(rr, f64x2.mul(r, r));
    rg = f64x2.add(rg, f64x2.mul(r, g));
    rb = f64x2.add(rb, f64x2.mul(r, b));
    gg = f64x2.add(gg, f64x2.mul(g, g));
    gb = f64x2.add(gb, f64x2.mul(g, b));
    bb = f64x2.add(bb, f64x2.mul(b, b));
  }
  let ar = rr,
    ag = rg,
    ab = rb;
  let pick = f64x2.gt(norm(rg, gg, gb), norm(ar, ag, ab));
  ar = v128.bitselect(rg, ar, pick);
  ag = v128.bitselect(gg, ag, pick);
  ab = v128.bitselect(gb, ab, pick);
  pick = f64x2.gt(norm(rb, gb, bb), norm(ar, ag, ab));
  ar = v128.bitselect(rb, ar, pick);
  ag = v128.bitselect(gb, ag, pick);
  ab = v128.bitselect(bb, ab, pick);
  // axisEndpoints(1/16, 3): three steps of power iteration, a lane frozen where it stops.
  const tiny = f64x2.splat(1e-12);
  let going = i64x2.splat(-1);
  let made = i64x2.splat(3);
  for (let k = 0; k < 3; k++) {
    const nr = f64x2.add(f64x2.add(f64x2.mul(rr, ar), f64x2.mul(rg, ag)), f64x2.mul(rb, ab));
    const ng = f64x2.add(f64x2.add(f64x2.mul(rg, ar), f64x2.mul(gg, ag)), f64x2.mul(gb, ab));
    const nb = f64x2.add(f64x2.add(f64x2.mul(rb, ar), f64x2.mul(gb, ag)), f64x2.mul(bb, ab));
    const len = f64x2.sqrt(norm(nr, ng, nb));
    const ok = v128.and(going, f64x2.gt(len, tiny));
    made = v128.bitselect(made, i64x2.splat(k), v128.or(ok, v128.not(going)));
    ar = v128.bitselect(f64x2.div(nr, len), ar, ok);
    ag = v128.bitselect(f64x2.div(ng, len), ag, ok);
    ab = v128.bitselect(f64x2.div(nb, len), ab, ok);
    going = ok;
  }
  for (let n = 0; n < 2 && state.high; n++) {
    const a = 12 * n;
    axes[a] = lane(mr, n);
    axes[a + 1] = lane(mg, n);
    axes[a + 2] = lane(mb, n);
    axes[a + 3] = lane(rr, n);
    axes[a + 4] = lane(rg, n);
    axes[a + 5] = lane(rb, n);
    axes[a + 6] = lane(gg, n);
    axes[a + 7] = lane(gb, n);
    axes[a + 8] = lane(bb, n);
    axes[a + 9] = lane(ar, n);
    axes[a + 10] = lane(ag, n);
    axes[a + 11] = lane(ab, n);
    axisSteps[n] = <i32>(n == 0 ? i64x2.extract_lane(made, 0) : i64x2.extract_lane(made, 1));
    axisStopped[n] = (n == 0 ? i64x2.extract_lane(going, 0) : i64x2.extract_lane(going, 1)) == 0;
  }
  const len = f64x2.sqrt(norm(ar, ag, ab));
  const unit = f64x2.gt(len, tiny);
  ar = v128.bitselect(f64x2.div(ar, len), sr, unit);
  ag = v128.bitselect(f64x2.div(ag, len), sg, unit);
  ab = v128.bitselect(f64x2.div(ab, len), sb, unit);
  let tMin = f64x2.splat(Infinity),
    tMax = f64x2.splat(-Infinity);
  const ur = f64x2.mul(sr, ar),
    ug = f64x2.mul(sg, ag),
    ub = f64x2.mul(sb, ab);
  for (let i = 0; i < 16; i++) {
    const t = f64x2.add(
      f64x2.add(f64x2.mul(f64x2.sub(at(laneR, i), mr), ur), f64x2.mul(f64x2.sub(at(laneG, i), mg), ug)),
      f64x2.mul(f64x2.sub(at(laneB, i), mb), ub),
    );
    tMin = f64x2.pmin(tMin, t);
    tMax = f64x2.pmax(tMax, t);
  }
  const pull = f64x2.mul(f64x2.sub(tMax, tMin), f64x2.splat(1.0 / 16.0));
  tMin = f64x2.add(tMin, pull);
  tMax = f64x2.sub(tMax, pull);
  const dr = state.sr > 0 ? f64x2.div(ar, sr) : zero,
    dg = state.sg > 0 ? f64x2.div(ag, sg) : zero,
    db = state.sb > 0 ? f64x2.div(ab, sb) : zero;
  let e0r = f64x2.add(mr, f64x2.mul(tMax, dr)),
    e0g = f64x2.add(mg, f64x2.mul(tMax, dg)),
    e0b = f64x2.add(mb, f64x2.mul(tMax, db)),
    e1r = f64x2.add(mr, f64x2.mul(tMin, dr)),
    e1g = f64x2.add(mg, f64x2.mul(tMin, dg)),
    e1b = f64x2.add(mb, f64x2.mul(tMin, db));
  // fitMode(four colours, 1 refit): the first pair…
  unchecked((bestError[0] = Infinity));
  unchecked((bestError[1] = Infinity));
  pairsOf(e0r, e0g, e0b, e1r, e1g, e1b);
  const a = pairs[0],
    b = pairs[1];
  unchecked((firstPair[0] = a));
  unchecked((firstPair[1] = b));
  measureBoth(a >>> 16, a & 0xffff, b >>> 16, b & 0xffff, laneX, laneY, laneZ);
  keep(0, a);
  keep(1, b);
  // …then, in each lane where it won (it does unless its error is not a number), the refit.
  indexSums(0);
  indexSums(1);
  const a2 = f64x2.splat(2.0 / 3.0),
    a3 = f64x2.splat(1.0 / 3.0),
    one = f64x2.splat(1);
  const n0 = sum2(3),
    n1 = sum2(7),
    n2 = sum2(11),
    n3 = sum2(15);
  const aa = f64x2.add(f64x2.add(n0, f64x2.mul(f64x2.mul(n2, a2), a2)), f64x2.mul(f64x2.mul(n3, a3), a3));
  const b2 = f64x2.sub(one, a2),
    b3 = f64x2.sub(one, a3);
  const bbb = f64x2.add(f64x2.add(n1, f64x2.mul(f64x2.mul(n2, b2), b2)), f64x2.mul(f64x2.mul(n3, b3), b3));
  const abb = f64x2.add(f64x2.mul(f64x2.mul(n2, a2), b2), f64x2.mul(f64x2.mul(n3, a3), b3));
  const det = f64x2.sub(f64x2.mul(aa, bbb), f64x2.mul(abb, abb));
  const solvable = f64x2.gt(f64x2.abs(det), f64x2.splat(1e-9));
  const refit = v128.and(solvable, f64x2.lt(f64x2(bestError[0], bestError[1]), f64x2.splat(Infinity)));
  e0r = v128.bitselect(refitEnd(0, true, aa, bbb, abb, det), e0r, refit);
  e0g = v128.bitselect(refitEnd(1, true, aa, bbb, abb, det), e0g, refit);
  e0b = v128.bitselect(refitEnd(2, true, aa, bbb, abb, det), e0b, refit);
  e1r = v128.bitselect(refitEnd(0, false, aa, bbb, abb, det), e1r, refit);
  e1g = v128.bitselect(refitEnd(1, false, aa, bbb, abb, det), e1g, refit);
  e1b = v128.bitselect(refitEnd(2, false, aa, bbb, abb, det), e1b, refit);
  refitted[0] = i64x2.extract_lane(refit, 0) != 0;
  refitted[1] = i64x2.extract_lane(refit, 1) != 0;
  pairsOf(e0r, e0g, e0b, e1r, e1g, e1b);
  const c = pairs[0],
    d = pairs[1];
  unchecked((secondPair[0] = c));
  unchecked((secondPair[1] = d));
  // A lane whose refit rounds to its first pair would measure the same sum again, which cannot
  // win: only a lane with another pair is measured (both, if either has one).
  const other0 = refitted[0] && c != a,
    other1 = refitted[1] && d != b;
  if (other0 || other1) {
    measureBoth(c >>> 16, c & 0xffff, d >>> 16, d & 0xffff, laneX, laneY, laneZ);
    if (other0) keep(0, c);
    if (other1) keep(1, d);
  }
  for (let n = 0; n < 2; n++) {
    ends[6 * n] = lane(e0r, n);
    ends[6 * n + 1] = lane(e0g, n);
    ends[6 * n + 2] = lane(e0b, n);
    ends[6 * n + 3] = lane(e1r, n);
    ends[6 * n + 4] = lane(e1g, n);
    ends[6 * n + 5] = lane(e1b, n);
  }
}

/** Lane n's block into the scalar encoder's texels and targets. */
export function loadLane(n: i32): void {
  for (let i = 0; i < 16; i++) {
    const o = 2 * i + n;
    unchecked((texels[3 * i] = laneR[o]));
    unchecked((texels[3 * i + 1] = laneG[o]));
    unchecked((texels[3 * i + 2] = laneB[o]));
    unchecked((tx[i] = laneX[o]));
    unchecked((ty[i] = laneY[o]));
    unchecked((tz[i] = laneZ[o]));
  }
}

/**
 * Lane n's result as the scalar encoder's state after `fast` (its best pair, error, indices, ends,
 * axis, and, for `high`, the pairs it tried), with its block loaded (loadLane).
 */
export function laneResult(n: i32): void {
  loadLane(n);
  restart();
  if (state.high) {
    tried(firstPair[n]);
    if (refitted[n]) tried(secondPair[n]);
  }
  state.bestError = bestError[n];
  state.bestColour0 = bestC0[n];
  state.bestColour1 = bestC1[n];
  for (let i = 0; i < 16; i++) unchecked((bestIndices[i] = bestIdx[16 * n + i]));
  for (let c = 0; c < 3; c++) {
    e0[c] = ends[6 * n + c];
    e1[c] = ends[6 * n + 3 + c];
  }
  setAxis(axes, 12 * n, axisSteps[n], axisStopped[n]);
}

/** Lane n's block as `fast` leaves it, written at `out` (writeBlock's bytes). */
export function writeLane(out: usize, n: i32): void {
  const c0 = unchecked(bestC0[n]),
    c1 = unchecked(bestC1[n]);
  store<u8>(out, <u8>(c0 & 255));
  store<u8>(out + 1, <u8>(c0 >> 8));
  store<u8>(out + 2, <u8>(c1 & 255));
  store<u8>(out + 3, <u8>(c1 >> 8));
  let bits: u32 = 0;
  for (let i = 15; i >= 0; i--) bits = (bits << 2) | (<u32>unchecked(bestIdx[16 * n + i]));
  store<u32>(out + 4, bits);
}
