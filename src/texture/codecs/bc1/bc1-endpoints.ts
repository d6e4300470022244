/**
 * Endpoint fits of a BC1 block, in real numbers before they are rounded to 565: the principal
 * axis of the texels (where `fast` and `high` start) and the least-squares refit of both ends for
 * a set of indices (which every search step repeats while it wins).
 */

/**
 * The principal axis of a block's texels by power iteration, in the space weighted by the
 * channels' weights (sr, sg, sb are their square roots). Kept per block, so that `high` goes on
 * iterating from `fast`'s axis instead of anew.
 */
export class BlockAxis {
  /** The block's mean (3), covariance (6) and power-iteration vector (3). */
  private readonly state = new Float64Array(12);
  private steps = 0;
  private stopped = false;
  private readonly sr: number;
  private readonly sg: number;
  private readonly sb: number;

  constructor(sr: number, sg: number, sb: number) {
    this.sr = sr;
    this.sg = sg;
    this.sb = sb;
  }

  /**
   * The block's mean and weighted covariance, and the start of the power iteration: the
   * covariance row of largest norm (never orthogonal to the dominant axis unless the texels are
   * all equal).
   */
  start(texels: Float32Array): void {
    let mr = 0,
      mg = 0,
      mb = 0;
    for (let i = 0; i < 48; i += 3) {
      mr += texels[i];
      mg += texels[i + 1];
      mb += texels[i + 2];
    }
    mr /= 16;
    mg /= 16;
    mb /= 16;
    // Covariance in the weighted space, where distance is the error the encoder minimises.
    const sr = this.sr,
      sg = this.sg,
      sb = this.sb;
    let rr = 0,
      rg = 0,
      rb = 0,
      gg = 0,
      gb = 0,
      bb = 0;
    for (let i = 0; i < 48; i += 3) {
      const r = (texels[i] - mr) * sr,
        g = (texels[i + 1] - mg) * sg,
        b = (texels[i + 2] - mb) * sb;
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
    const a = this.state;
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
    this.steps = 0;
    this.stopped = false;
  }

  /**
   * Ends of the principal axis of the texels, pulled in by `inset` of the range at each end,
   * after `steps` of power iteration in all (three already give the axis within a degree or
   * two; `high` refines it for its cluster fit). Needs start() for this block first. Writes the
   * ends into e0/e1 and the texels' positions along the axis into `projections`.
   */
  endpoints(texels: Float32Array, inset: number, steps: number, e0: Float64Array, e1: Float64Array, projections: Float64Array): void {
    const a = this.state;
    const mr = a[0],
      mg = a[1],
      mb = a[2];
    let ar = a[9],
      ag = a[10],
      ab = a[11];
    if (this.steps < steps && !this.stopped) {
      const rr = a[3],
        rg = a[4],
        rb = a[5],
        gg = a[6],
        gb = a[7],
        bb = a[8];
      let k = this.steps;
      for (; k < steps; k++) {
        const nr = rr * ar + rg * ag + rb * ab;
        const ng = rg * ar + gg * ag + gb * ab;
        const nb = rb * ar + gb * ag + bb * ab;
        const len = Math.sqrt(nr * nr + ng * ng + nb * nb);
        if (!(len > 1e-12)) {
          this.stopped = true;
          break;
        }
        ar = nr / len;
        ag = ng / len;
        ab = nb / len;
      }
      this.steps = k;
      a[9] = ar;
      a[10] = ag;
      a[11] = ab;
    }
    const sr = this.sr,
      sg = this.sg,
      sb = this.sb;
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
      const t = (texels[i] - mr) * ur + (texels[i + 1] - mg) * ug + (texels[i + 2] - mb) * ub;
      projections[n] = t;
      if (t < tMin) tMin = t;
      if (t > tMax) tMax = t;
    }
    const pull = (tMax - tMin) * inset;
    tMin += pull;
    tMax -= pull;
    // Back from the weighted space; a channel of weight 0 stays at its mean.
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
}

/**
 * Least-squares endpoints into x0/x1 for the given indices: the 2×2 normal equations of
 * Σ‖αᵢ·e0 + (1−αᵢ)·e1 − xᵢ‖², solved per channel. False when the indices leave it singular. `sums`: 16 numbers of scratch.
 */
export function leastSquaresEndpoints(
  indices: Uint8Array,
  texels: Float32Array,
  fourColour: boolean,
  sums: Float64Array,
  x0: Float64Array,
  x1: Float64Array,
): boolean {
  // Sums and counts per index first; the normal equations are then a few products of them.
  sums.fill(0);
  for (let i = 0; i < 16; i++) {
    const o = 4 * indices[i];
    sums[o] += texels[3 * i];
    sums[o + 1] += texels[3 * i + 1];
    sums[o + 2] += texels[3 * i + 2];
    sums[o + 3]++;
  }
  // α per index: 1, 0, 2/3, 1/3 (four colours) or 1, 0, 1/2 and black, which is fixed (three).
  const a2 = fourColour ? 2 / 3 : 1 / 2,
    a3 = fourColour ? 1 / 3 : 0;
  const n0 = sums[3],
    n1 = sums[7],
    n2 = sums[11],
    n3 = fourColour ? sums[15] : 0;
  const aa = n0 + n2 * a2 * a2 + n3 * a3 * a3;
  const bb = n1 + n2 * (1 - a2) * (1 - a2) + n3 * (1 - a3) * (1 - a3);
  const ab = n2 * a2 * (1 - a2) + n3 * a3 * (1 - a3);
  const det = aa * bb - ab * ab;
  if (!(Math.abs(det) > 1e-9)) return false;
  for (let c = 0; c < 3; c++) {
    const s3 = fourColour ? sums[12 + c] : 0;
    const p = sums[c] + a2 * sums[8 + c] + a3 * s3;
    const q = sums[4 + c] + (1 - a2) * sums[8 + c] + (1 - a3) * s3;
    x0[c] = (bb * p - ab * q) / det;
    x1[c] = (aa * q - ab * p) / det;
  }
  return true;
}
