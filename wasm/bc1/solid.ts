/**
 * Blocks of one colour, two at a time, as bc1.ts's encodeBlock encodes each (encodeSolid: the pair
 * whose 1/3 point is the colour, or nearest to it, measured for the block's targets; `high` does
 * nothing more to such a block), the two measures in lanes (lanes.ts).
 */
import { idx, laneB, laneG, laneR, laneX, laneY, laneZ, measureBoth } from './lanes';
import { solidColourPair, writeBlock } from './pack';
import { texels, tx, ty, tz } from './state';

/** The waiting blocks' targets, by lane, and their colours (r, g, b each). */
const solidX = new StaticArray<f64>(32);
const solidY = new StaticArray<f64>(32);
const solidZ = new StaticArray<f64>(32);
const solidColour = new StaticArray<i32>(6);
const laneIndices = new StaticArray<i32>(16);

/** Lane n's block (of one colour) into solid slot m. */
export function keepSolid(n: i32, m: i32): void {
  for (let i = 0; i < 16; i++) {
    unchecked((solidX[2 * i + m] = laneX[2 * i + n]));
    unchecked((solidY[2 * i + m] = laneY[2 * i + n]));
    unchecked((solidZ[2 * i + m] = laneZ[2 * i + n]));
  }
  solidColour[3 * m] = <i32>laneR[n];
  solidColour[3 * m + 1] = <i32>laneG[n];
  solidColour[3 * m + 2] = <i32>laneB[n];
}

/** Solid slot m's block into the scalar encoder's texels and targets. */
export function loadSolid(m: i32): void {
  for (let i = 0; i < 16; i++) {
    unchecked((texels[3 * i] = <f64>solidColour[3 * m]));
    unchecked((texels[3 * i + 1] = <f64>solidColour[3 * m + 1]));
    unchecked((texels[3 * i + 2] = <f64>solidColour[3 * m + 2]));
    unchecked((tx[i] = solidX[2 * i + m]));
    unchecked((ty[i] = solidY[2 * i + m]));
    unchecked((tz[i] = solidZ[2 * i + m]));
  }
}

/** The two solid slots' blocks, encoded as encodeSolid encodes each, written at outA and outB. */
export function solidPair(outA: usize, outB: usize): void {
  const a = solidColourPair(solidColour[0], solidColour[1], solidColour[2]),
    b = solidColourPair(solidColour[3], solidColour[4], solidColour[5]);
  const a0 = max(a >>> 16, a & 0xffff),
    a1 = min(a >>> 16, a & 0xffff),
    b0 = max(b >>> 16, b & 0xffff),
    b1 = min(b >>> 16, b & 0xffff);
  measureBoth(a0, a1, b0, b1, solidX, solidY, solidZ);
  for (let i = 0; i < 16; i++) unchecked((laneIndices[i] = idx[i]));
  writeBlock(outA, a0, a1, laneIndices);
  for (let i = 0; i < 16; i++) unchecked((laneIndices[i] = idx[16 + i]));
  writeBlock(outB, b0, b1, laneIndices);
}
