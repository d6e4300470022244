/**
 * RGB 5:6:5, the endpoint format of every BC1 block.
 *
 * A 5-bit value q stands for the 8-bit value (q << 3) | (q >> 2): the top bits are
 * repeated in the low bits, so 0 → 0 and 31 → 255 exactly. "Rounding properly" to 565
 * therefore means picking the q whose *expanded* value is nearest, not round(v * 31 / 255)
 * (the two disagree for some inputs) and never v >> 3 (truncation, up to 7 levels off).
 */

/** Expanded 8-bit value of each 5-bit code. */
export const EXPAND5 = new Uint8Array(32);
/** Expanded 8-bit value of each 6-bit code. */
export const EXPAND6 = new Uint8Array(64);
for (let q = 0; q < 32; q++) EXPAND5[q] = (q << 3) | (q >> 2);
for (let q = 0; q < 64; q++) EXPAND6[q] = (q << 2) | (q >> 4);

function nearestTable(expand: Uint8Array): Uint8Array {
  const table = new Uint8Array(256);
  for (let v = 0; v < 256; v++) {
    let best = 0;
    for (let q = 1; q < expand.length; q++) {
      if (Math.abs(expand[q] - v) < Math.abs(expand[best] - v)) best = q;
    }
    table[v] = best;
  }
  return table;
}

/** The 5-bit code whose expansion is nearest to each 8-bit value. */
export const NEAREST5 = nearestTable(EXPAND5);
/** The 6-bit code whose expansion is nearest to each 8-bit value. */
export const NEAREST6 = nearestTable(EXPAND6);

function boundTable(expand: Uint8Array, up: boolean): Uint8Array {
  const table = new Uint8Array(256);
  for (let v = 0; v < 256; v++) {
    let q = up ? expand.length - 1 : 0;
    for (let k = 0; k < expand.length; k++) {
      if (up ? expand[k] >= v && expand[k] < expand[q] : expand[k] <= v && expand[k] > expand[q]) q = k;
    }
    table[v] = q;
  }
  return table;
}

const FLOOR5 = boundTable(EXPAND5, false);
const FLOOR6 = boundTable(EXPAND6, false);
const CEIL5 = boundTable(EXPAND5, true);
const CEIL6 = boundTable(EXPAND6, true);

function clampByte(v: number): number {
  return v <= 0 ? 0 : v >= 255 ? 255 : Math.round(v);
}

/** Packs an RGB colour (0..255, any real numbers) to the nearest 565 code. */
export function pack565(r: number, g: number, b: number): number {
  return (NEAREST5[clampByte(r)] << 11) | (NEAREST6[clampByte(g)] << 5) | NEAREST5[clampByte(b)];
}

/**
 * The 565 codes just below and just above a colour, channel by channel: the pair to try when
 * two endpoints round to the same code although the texels differ.
 */
export function bracket565(r: number, g: number, b: number): [below: number, above: number] {
  const [rr, gg, bb] = [clampByte(r), clampByte(g), clampByte(b)];
  return [(FLOOR5[rr] << 11) | (FLOOR6[gg] << 5) | FLOOR5[bb], (CEIL5[rr] << 11) | (CEIL6[gg] << 5) | CEIL5[bb]];
}

/** Writes the expanded 8-bit RGB of a 565 code into out[offset..offset+2]. */
export function unpack565(code: number, out: Uint8Array | Int32Array | Float32Array, offset = 0): void {
  out[offset] = EXPAND5[(code >> 11) & 31];
  out[offset + 1] = EXPAND6[(code >> 5) & 63];
  out[offset + 2] = EXPAND5[code & 31];
}
