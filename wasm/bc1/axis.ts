/**
 * Endpoint fits in real numbers, as src/texture/codecs/bc1/bc1-endpoints.ts has them: the
 * principal axis of the block's texels by power iteration (kept per block, so that `high` goes
 * on iterating from `fast`'s axis), and the least-squares refit of both ends for a set of indices.
 */
import { state, texels, e0, e1, projections } from './state';

/** The block's mean (3), covariance (6) and power-iteration vector (3). */
const axisState = new StaticArray<f64>(12);
let steps: i32 = 0;
let stopped: bool = false;
/** Per index: Σr, Σg, Σb and the count. */
const sums = new StaticArray<f64>(16);

/** The block's mean and weighted covariance, and the power iteration's start. */
export function startAxis(): void {
  let mr: f64 = 0,
    mg: f64 = 0,
    mb: f64 = 0;
  for (let i = 0; i < 48; i += 3) {
    mr += unchecked(texels[i]);
    mg += unchecked(texels[i + 1]);
    mb += unchecked(texels[i + 2]);
  }
  mr /= 16;
  mg /= 16;
  mb /= 16;
  const sr = state.sr,
    sg = state.sg,
    sb = state.sb;
  let rr: f64 = 0,
    rg: f64 = 0,
    rb: f64 = 0,
    gg: f64 = 0,
    gb: f64 = 0,
    bb: f64 = 0;
  for (let i = 0; i < 48; i += 3) {
    const r = (unchecked(texels[i]) - mr) * sr,
      g = (unchecked(texels[i + 1]) - mg) * sg,
      b = (unchecked(texels[i + 2]) - mb) * sb;
    rr += r * r;
    rg += r * g;
    rb += r * b;
    gg += g * g;
    gb += g * b;
    bb += b * b;
  }
  let ar = rr,
    ag = rg,
    ab = rb;
  if (rg * rg + gg * gg + gb * gb > ar * ar + ag * ag + ab * ab) {
    ar = rg;
    ag = gg;
    ab = gb;
  }
  if (rb * rb + gb * gb + bb * bb > ar * ar + ag * ag + ab * ab) {
    ar = rb;
    ag = gb;
    ab = bb;
  }
  const a = axisState;
  a[0] = mr;
  a[1] = mg;
  a[2] = mb;
  a[3] = rr;
  a[4] = rg;
  a[5] = rb;
  a[6] = gg;
  a[7] = gb;
  a[8] = bb;
  a[9] = ar;
  a[10] = ag;
  a[11] = ab;
  steps = 0;
  stopped = false;
}

/**
 * Ends of the principal axis after `total` power-iteration steps in all, pulled in by `inset` of
 * the range at each end, into e0/e1; the texels' positions along it into `projections`.
 */
export function axisEndpoints(inset: f64, total: i32): void {
  const a = axisState;
  const mr = a[0],
    mg = a[1],
    mb = a[2];
  let ar = a[9],
    ag = a[10],
    ab = a[11];
  if (steps < total && !stopped) {
    const rr = a[3],
      rg = a[4],
      rb = a[5],
      gg = a[6],
      gb = a[7],
      bb = a[8];
    let k = steps;
    for (; k < total; k++) {
      const nr = rr * ar + rg * ag + rb * ab;
      const ng = rg * ar + gg * ag + gb * ab;
      const nb = rb * ar + gb * ag + bb * ab;
      const len = Math.sqrt(nr * nr + ng * ng + nb * nb);
      if (!(len > 1e-12)) {
        stopped = true;
        break;
      }
      ar = nr / len;
      ag = ng / len;
      ab = nb / len;
    }
    steps = k;
    a[9] = ar;
    a[10] = ag;
    a[11] = ab;
  }
  const sr = state.sr,
    sg = state.sg,
    sb = state.sb;
  const len = Math.sqrt(ar * ar + ag * ag + ab * ab);
  if (len > 1e-12) {
    ar /= len;
    ag /= len;
    ab /= len;
  } else {
    ar = sr;
    ag = sg;
    ab = sb;
  }
  let tMin = Infinity,
    tMax = -Infinity;
  const ur = sr * ar,
    ug = sg * ag,
    ub = sb * ab;
  for (let i = 0, n = 0; i < 48; i += 3, n++) {
    const t = (unchecked(texels[i]) - mr) * ur + (unchecked(texels[i + 1]) - mg) * ug + (unchecked(texels[i + 2]) - mb) * ub;
    unchecked((projections[n] = t));
    if (t < tMin) tMin = t;
    if (t > tMax) tMax = t;
  }
  const pull = (tMax - tMin) * inset;
  tMin += pull;
  tMax -= pull;
  const dr = sr > 0 ? ar / sr : 0,
    dg = sg > 0 ? ag / sg : 0,
    db = sb > 0 ? ab / sb : 0;
  e0[0] = mr + tMax * dr;
  e0[1] = mg + tMax * dg;
  e0[2] = mb + tMax * db;
  e1[0] = mr + tMin * dr;
  e1[1] = mg + tMin * dg;
  e1[2] = mb + tMin * db;
}

/** Least-squares endpoints into e0/e1 for the given indices; false when they leave it singular. */
export function leastSquaresEndpoints(chosen: StaticArray<i32>, fourColour: bool): bool {
  for (let n = 0; n < 16; n++) unchecked((sums[n] = 0));
  for (let i = 0; i < 16; i++) {
    const o = 4 * unchecked(chosen[i]);
    unchecked((sums[o] += unchecked(texels[3 * i])));
    unchecked((sums[o + 1] += unchecked(texels[3 * i + 1])));
    unchecked((sums[o + 2] += unchecked(texels[3 * i + 2])));
    unchecked((sums[o + 3] += 1));
  }
  const a2: f64 = fourColour ? 2.0 / 3.0 : 1.0 / 2.0,
    a3: f64 = fourColour ? 1.0 / 3.0 : 0;
  const n0 = sums[3],
    n1 = sums[7],
    n2 = sums[11],
    n3: f64 = fourColour ? sums[15] : 0;
  const aa = n0 + n2 * a2 * a2 + n3 * a3 * a3;
  const bb = n1 + n2 * (1 - a2) * (1 - a2) + n3 * (1 - a3) * (1 - a3);
  const ab = n2 * a2 * (1 - a2) + n3 * a3 * (1 - a3);
  const det = aa * bb - ab * ab;
  if (!(Math.abs(det) > 1e-9)) return false;
  for (let c = 0; c < 3; c++) {
    const s3: f64 = fourColour ? sums[12 + c] : 0;
    const p = sums[c] + a2 * sums[8 + c] + a3 * s3;
    const q = sums[4 + c] + (1 - a2) * sums[8 + c] + (1 - a3) * s3;
    e0[c] = (bb * p - ab * q) / det;
    e1[c] = (aa * q - ab * p) / det;
  }
  return true;
}

/**
 * The axis of a block whose fast start was made elsewhere (pair.ts, two blocks at once): its
 * mean, covariance and vector (12 numbers at from[at..]), the steps made and whether it stopped,
 * so that `high` goes on from there as from startAxis and axisEndpoints.
 */
export function setAxis(from: StaticArray<f64>, at: i32, made: i32, stop: bool): void {
  for (let n = 0; n < 12; n++) axisState[n] = from[at + n];
  steps = made;
  stopped = stop;
}
