/**
 * The cluster fit's first pass: which splits can be among the few best, from a score that is
 * cheap and whose error is known, so that only those are scored the TypeScript way (cluster.ts).
 *
 * A split's score is the energy its least-squares pair explains; the palette's weights sum to one,
 * so moving the texels by their mean moves every split's score by the same amount (16·|mean|²)
 * and leaves their order as it was. Centred, the texels sum to zero, x1 = −x0, and the score
 * (B·x0² − 2C·x0·x1 + A·x1²) / det becomes 16·x0² / det, with x0 = (P[i] + P[j] + P[k]) / 3
 * for four colours and (P[i] + P[j]) / 2 for three. In whole numbers — y = 16·texel − T, so that
 * Y[n] = 16·P[n] − n·T — that is g · Σ (Y[i] + Y[j] + Y[k])², g from tables.ts: the sums are exact
 * in f32 (below 2²⁴), and the squares, their sum and the product with g are four roundings of
 * positive numbers, a relative error below 5·2⁻²⁴. The TypeScript score of a split differs from
 * its real value by less than about 3600·2⁻⁵³·ΣT² (T a channel's sum; det ≥ 5/3, all terms
 * bounded by 16·T²). A split is kept when its cheap score is within both bounds of the fourth
 * highest, each taken far wider than that (2⁻¹⁸ relative, 2⁻³⁶·ΣT²): any split that can be among
 * the four best is kept, and its exact score decides, in loop order, as before. Both bounds are
 * checked against exact arithmetic in tests/unit/texture/codecs/bc1-centred-bound.test.ts.
 */
import { FOUR_G32, FOUR_SPLITS, THREE_G32, THREE_SPLITS } from './tables';

/** The centred sums per channel as f32 (whole numbers), NaN in the three spare lanes past the end. */
const Yr = new StaticArray<f32>(20);
const Yg = new StaticArray<f32>(20);
const Yb = new StaticArray<f32>(20);
for (let n = 17; n < 20; n++) {
  Yr[n] = NaN;
  Yg[n] = NaN;
  Yb[n] = NaN;
}
/** Each split's cheap score, in loop order (three spare lanes), and the splits kept. */
const cheap = new StaticArray<f32>(976);
for (let n = FOUR_SPLITS; n < 976; n++) cheap[n] = NaN;
const kept = new StaticArray<i32>(972);
let energy: f64 = 0;

/** 2⁻¹⁷ (twice the relative bound) and 2⁻³⁵ (twice the absolute one). */
const RELATIVE: f64 = 7.62939453125e-6;
const ABSOLUTE: f64 = 2.9103830456733704e-11;

/** The centred sums of the block's prefix sums (17 per channel, whole numbers); `blue`: blue is weighed. */
export function centre(Pr: StaticArray<f64>, Pg: StaticArray<f64>, Pb: StaticArray<f64>, blue: bool): void {
  const Tr = Pr[16],
    Tg = Pg[16],
    Tb = blue ? Pb[16] : 0;
  for (let n = 0; n <= 16; n++) {
    unchecked((Yr[n] = <f32>(16 * unchecked(Pr[n]) - <f64>n * Tr)));
    unchecked((Yg[n] = <f32>(16 * unchecked(Pg[n]) - <f64>n * Tg)));
    unchecked((Yb[n] = blue ? <f32>(16 * unchecked(Pb[n]) - <f64>n * Tb) : 0));
  }
  energy = Tr * Tr + Tg * Tg + Tb * Tb;
}

/**
 * The second pass: the splits whose cheap score is not below the cut, into `kept` in loop order;
 * returns how many. Each lane of `highest` is the highest score of its own splits, so the lowest
 * lane is at most the fourth highest score: the cut is taken from it.
 */
function keep(count: i32, highest: v128): i32 {
  const fourth = <f64>(
    min(
      min(f32x4.extract_lane(highest, 0), f32x4.extract_lane(highest, 1)),
      min(f32x4.extract_lane(highest, 2), f32x4.extract_lane(highest, 3)),
    )
  );
  const cut = fourth - fourth * RELATIVE - energy * ABSOLUTE;
  // Compared in f32: the cut less a margin wider than f32's rounding, so that no score at or above it is left out.
  const limit = f32x4.splat(<f32>(cut - Math.abs(cut) * 9.5367431640625e-7));
  const pC = changetype<usize>(cheap);
  let n = 0;
  // Sixteen at a time (the array is padded with NaN to a multiple of 16 past the four-colour splits).
  for (let o = 0; o < count; o += 16) {
    const p = pC + <usize>(o << 2);
    const any = v128.or(
      v128.or(f32x4.ge(v128.load(p), limit), f32x4.ge(v128.load(p + 16), limit)),
      v128.or(f32x4.ge(v128.load(p + 32), limit), f32x4.ge(v128.load(p + 48), limit)),
    );
    if (!v128.any_true(any)) continue;
    for (let m = o; m < o + 16 && m < count; m++)
      if (<f64>unchecked(cheap[m]) >= cut) {
        unchecked((kept[n] = m));
        n++;
      }
  }
  return n;
}

/** The n-th split that may be among the best (after centredFour or centredThree). */
export function keptSplit(n: i32): i32 {
  return unchecked(kept[n]);
}

/**
 * Four splits' cheap scores, stored at split o: the run's sums (ur, ug, ub) plus the centred sums
 * at byte offset `at`, squared, summed over the channels and weighed by g (the table at `g`).
 */
function fourScores(ur: v128, ug: v128, ub: v128, at: usize, g: usize, o: i32): v128 {
  const vr = f32x4.add(ur, v128.load(changetype<usize>(Yr) + at)),
    vg = f32x4.add(ug, v128.load(changetype<usize>(Yg) + at)),
    vb = f32x4.add(ub, v128.load(changetype<usize>(Yb) + at));
  const s = f32x4.add(f32x4.add(f32x4.mul(vr, vr), f32x4.mul(vg, vg)), f32x4.mul(vb, vb));
  const score = f32x4.mul(s, v128.load(g + <usize>(o << 2)));
  v128.store(changetype<usize>(cheap) + <usize>(o << 2), score);
  return score;
}

/**
 * The four-colour splits (969), four of a run's k at a time: returns how many may be among the
 * best (keptSplit). Blue weighs nothing where its sums are 0 (centre).
 */
export function centredFour(): i32 {
  const pG = changetype<usize>(FOUR_G32);
  let highest = f32x4.splat(-Infinity);
  let o = 0;
  for (let i = 0; i <= 16; i++) {
    for (let j = i; j <= 16; j++) {
      const ur = f32x4.splat(unchecked(Yr[i]) + unchecked(Yr[j])),
        ug = f32x4.splat(unchecked(Yg[i]) + unchecked(Yg[j])),
        ub = f32x4.splat(unchecked(Yb[i]) + unchecked(Yb[j]));
      let k = j;
      for (; k <= 16; k += 4, o += 4) highest = f32x4.pmax(highest, fourScores(ur, ug, ub, <usize>(k << 2), pG, o)); // NaN lanes (past a run's end) left out
      o -= k - 17; // a run's last step wrote past its end (NaN lanes); the next run starts there and overwrites them
    }
  }
  return keep(FOUR_SPLITS, highest);
}

/** The three-colour splits (153, j = k), four of a run's j at a time, as centredFour. */
export function centredThree(): i32 {
  const pG = changetype<usize>(THREE_G32);
  let highest = f32x4.splat(-Infinity);
  let o = 0;
  for (let i = 0; i <= 16; i++) {
    const ur = f32x4.splat(unchecked(Yr[i])),
      ug = f32x4.splat(unchecked(Yg[i])),
      ub = f32x4.splat(unchecked(Yb[i]));
    let j = i;
    for (; j <= 16; j += 4, o += 4) highest = f32x4.pmax(highest, fourScores(ur, ug, ub, <usize>(j << 2), pG, o));
    o -= j - 17;
  }
  return keep(THREE_SPLITS, highest);
}
