/**
 * The BC1 encoder's tables, made once when the module starts, by the same arithmetic as
 * src/texture/codecs/bc1/rgb565.ts, bc1-pack.ts, bc1-block-error.ts and bc1-cluster-fit.ts make
 * theirs (so every entry is the same number): the 565 expansions and nearest codes, the codes just
 * below and above a byte, the single-colour pairs, the shader's unpacking of a byte, and the
 * cluster fit's per-split normal-equation terms.
 */

/** Expanded 8-bit value of each 5-bit and 6-bit code. */
export const EXPAND5 = new StaticArray<i32>(32);
export const EXPAND6 = new StaticArray<i32>(64);
for (let q = 0; q < 32; q++) EXPAND5[q] = (q << 3) | (q >> 2);
for (let q = 0; q < 64; q++) EXPAND6[q] = (q << 2) | (q >> 4);

function nearestTable(expand: StaticArray<i32>, out: StaticArray<i32>): void {
  for (let v = 0; v < 256; v++) {
    let best = 0;
    for (let q = 1; q < expand.length; q++) {
      if (abs(expand[q] - v) < abs(expand[best] - v)) best = q;
    }
    out[v] = best;
  }
}

/** The code whose expansion is nearest to each byte. */
export const NEAREST5 = new StaticArray<i32>(256);
export const NEAREST6 = new StaticArray<i32>(256);
nearestTable(EXPAND5, NEAREST5);
nearestTable(EXPAND6, NEAREST6);

function boundTable(expand: StaticArray<i32>, up: bool, out: StaticArray<i32>): void {
  for (let v = 0; v < 256; v++) {
    let q = up ? expand.length - 1 : 0;
    for (let k = 0; k < expand.length; k++) {
      if (up ? expand[k] >= v && expand[k] < expand[q] : expand[k] <= v && expand[k] > expand[q]) q = k;
    }
    out[v] = q;
  }
}

/** The codes just below and just above each byte. */
export const FLOOR5 = new StaticArray<i32>(256);
export const FLOOR6 = new StaticArray<i32>(256);
export const CEIL5 = new StaticArray<i32>(256);
export const CEIL6 = new StaticArray<i32>(256);
boundTable(EXPAND5, false, FLOOR5);
boundTable(EXPAND6, false, FLOOR6);
boundTable(EXPAND5, true, CEIL5);
boundTable(EXPAND6, true, CEIL6);

function singleColourTable(expand: StaticArray<i32>, out: StaticArray<i32>): void {
  for (let v = 0; v < 256; v++) {
    let bestError = i32.MAX_VALUE;
    for (let e0 = 0; e0 < expand.length; e0++) {
      for (let e1 = 0; e1 < expand.length; e1++) {
        const error = abs((2 * expand[e0] + expand[e1]) / 3 - v);
        if (error < bestError) {
          bestError = error;
          out[2 * v] = e0;
          out[2 * v + 1] = e1;
        }
      }
    }
  }
}

/** For each byte, the endpoint codes (e0, e1) whose 1/3 point decodes nearest to it. */
export const SINGLE5 = new StaticArray<i32>(512);
export const SINGLE6 = new StaticArray<i32>(512);
singleColourTable(EXPAND5, SINGLE5);
singleColourTable(EXPAND6, SINGLE6);

/** A byte as a component of the unpacked normal, c / 255 · 2 − 1. */
export const UNPACK = new StaticArray<f64>(256);
for (let c = 0; c < 256; c++) UNPACK[c] = (<f64>c / 255) * 2 - 1;

/**
 * The cluster fit's splits (i, j, k), in its loop order, as four columns: A, B, 2C and 1/det (0
 * where no fit is solvable). FOUR_*: the 969 four-colour splits; THREE_*: the 153 three-colour
 * ones (j = k).
 */
export const FOUR_SPLITS = 969;
export const THREE_SPLITS = 153;
export const FOUR_A = new StaticArray<f64>(FOUR_SPLITS + 1);
export const FOUR_B = new StaticArray<f64>(FOUR_SPLITS + 1);
export const FOUR_C2 = new StaticArray<f64>(FOUR_SPLITS + 1);
export const FOUR_INV = new StaticArray<f64>(FOUR_SPLITS + 1);
export const THREE_A = new StaticArray<f64>(THREE_SPLITS + 1);
export const THREE_B = new StaticArray<f64>(THREE_SPLITS + 1);
export const THREE_C2 = new StaticArray<f64>(THREE_SPLITS + 1);
export const THREE_INV = new StaticArray<f64>(THREE_SPLITS + 1);

function splitTable(fourColour: bool, tA: StaticArray<f64>, tB: StaticArray<f64>, tC2: StaticArray<f64>, tInv: StaticArray<f64>): void {
  const a1: f64 = fourColour ? 2.0 / 3.0 : 1.0 / 2.0,
    a2: f64 = fourColour ? 1.0 / 3.0 : 1.0 / 2.0;
  const b1 = 1 - a1,
    b2 = 1 - a2;
  let o = 0;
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
        tA[o] = A;
        tB[o] = B;
        tC2[o] = 2 * C;
        tInv[o] = det > 1e-9 ? 1 / det : 0;
        o++;
      }
    }
  }
}
splitTable(true, FOUR_A, FOUR_B, FOUR_C2, FOUR_INV);
splitTable(false, THREE_A, THREE_B, THREE_C2, THREE_INV);

/**
 * The cluster fit's splits for its cheap first pass (centred.ts; cluster.ts scores the kept ones): each split's (i, j, k)
 * packed as i | j << 8 | k << 16, and the weight (f32) that turns the centred sums into its score (centred.ts),
 * 9 / (16 · 81·det) for four colours and 1 / (4 · 16·det) for three (81·det and 16·det are
 * whole numbers: A, B and C are ninths, or quarters); 0 where no fit is solvable.
 */
export const FOUR_IJK = new StaticArray<i32>(FOUR_SPLITS + 1);
export const FOUR_G32 = new StaticArray<f32>(FOUR_SPLITS + 3);
export const THREE_IJK = new StaticArray<i32>(THREE_SPLITS + 1);
export const THREE_G32 = new StaticArray<f32>(THREE_SPLITS + 3);

function centredTable(fourColour: bool, ijk: StaticArray<i32>, g: StaticArray<f32>): void {
  // In whole numbers: thirds (or halves) of each texel's share in e0, q = 3 or 2.
  const q = fourColour ? 3 : 2;
  const share1 = fourColour ? 2 : 1,
    share2 = 1;
  let o = 0;
  for (let i = 0; i <= 16; i++) {
    for (let j = i; j <= 16; j++) {
      for (let k = j; k <= (fourColour ? 16 : j); k++) {
        const n2 = j - i,
          n3 = k - j,
          n1 = 16 - k;
        // q²·A, q²·B, q²·C, whole numbers, and q⁴·det.
        const A = i * q * q + n2 * share1 * share1 + n3 * share2 * share2;
        const B = n1 * q * q + n2 * (q - share1) * (q - share1) + n3 * (q - share2) * (q - share2);
        const C = n2 * share1 * (q - share1) + n3 * share2 * (q - share2);
        const det = <i64>A * <i64>B - <i64>C * <i64>C;
        ijk[o] = i | (j << 8) | (k << 16);
        g[o] = det > 0 ? <f32>(fourColour ? 9.0 / (16.0 * <f64>det) : 1.0 / (4.0 * <f64>det)) : 0;
        o++;
      }
    }
  }
}
centredTable(true, FOUR_IJK, FOUR_G32);
centredTable(false, THREE_IJK, THREE_G32);
