/**
 * The BC1 encoder for normal maps in AssemblyScript, compiled to WebAssembly with SIMD (`npm run
 * wasm`, scripts/build-wasm.ts): the same search as src/texture/codecs/bc1/bc1-encoder.ts's
 * encodeBC1Normals for the `normal` and `normal-xy` metrics, `fast` and `high`, the mean and the
 * worst objectives, which it must match byte for byte (the TypeScript encoder stays the oracle
 * and the fallback). Its parts, in wasm/bc1/, mirror the TypeScript files one for one.
 *
 * The errors are floating-point sums of chords and angles, so "the same bytes" means the same
 * f64 operations in the same order: WebAssembly's arithmetic is IEEE 754's, as JavaScript's, with
 * no fused multiply-add; square roots are exact in both; and AssemblyScript's Math.acos (musl's,
 * from fdlibm) gives V8's results (checked on 2·10⁷ arguments when the port was made; the test
 * compares whole images). The SIMD parts (error.ts, cluster.ts) run the scalar operations in
 * lanes.
 *
 * Memory: the caller writes a strip of 4 rows of unit normals (`width` × 3 f32 each, the rows
 * past the image's edge copies of its last) at INPUT and reads the strip's blocks at OUTPUT.
 */
import { axisEndpoints, leastSquaresEndpoints, startAxis } from './bc1/axis';
import { writeBlock, solidColourPair } from './bc1/pack';
import { clusterCandidates, consider, fitMode, restart, searchNeighbours } from './bc1/search';
import { state, texels, tx, ty, tz, bestIndices, fastIndices } from './bc1/state';
import { keepInCheck } from './bc1/worst';

const INPUT: usize = 65536;

export function inputOffset(): usize {
  return INPUT;
}
export function outputOffset(width: i32): usize {
  return INPUT + <usize>(width * 48);
}

/** Grows the memory to hold a strip `width` wide and its blocks. */
export function reserve(width: i32): void {
  const needed = outputOffset(width) + <usize>(((width + 3) >> 2) * 8);
  const pages = <i32>((needed + 65535) >> 16);
  const have = memory.size();
  if (pages > have) memory.grow(pages - have);
}

/**
 * The options of the image: `xy` for `normal-xy` (weights 1, 1, 0), `high`, and the worst
 * objective's weight of the worst texel (0 for the mean).
 */
export function configure(xy: bool, high: bool, worstWeight: f64): void {
  state.xy = xy;
  state.high = high;
  state.worstWeight = worstWeight;
  state.polishWeight = 0;
  state.w0 = 1;
  state.w1 = 1;
  state.w2 = xy ? 0 : 1;
  state.sr = 1;
  state.sg = 1;
  state.sb = xy ? 0 : 1;
}

function isSolid(): bool {
  const blue = state.w2 != 0;
  const r = texels[0],
    g = texels[1],
    b = texels[2];
  for (let i = 3; i < 48; i += 3) {
    if (texels[i] != r || texels[i + 1] != g || (blue && texels[i + 2] != b)) return false;
  }
  return true;
}

function encodeHigh(): void {
  state.fastColour0 = state.bestColour0;
  state.fastColour1 = state.bestColour1;
  state.fastError = state.bestError;
  for (let i = 0; i < 16; i++) fastIndices[i] = bestIndices[i];
  leastSquaresEndpoints(bestIndices, true);
  fitMode(true, 5);
  axisEndpoints(1.0 / 16.0, 8);
  clusterCandidates(true, false);
  axisEndpoints(0, 8);
  fitMode(false, 6);
  clusterCandidates(false, true);
  searchNeighbours();
  keepInCheck();
}

function encodeBlock(out: usize): void {
  restart();
  if (isSolid()) {
    const pair = solidColourPair(<i32>texels[0], <i32>texels[1], <i32>texels[2]);
    const c0 = pair >>> 16,
      c1 = pair & 0xffff;
    consider(max(c0, c1), min(c0, c1), false);
  } else {
    startAxis();
    axisEndpoints(1.0 / 16.0, 3);
    fitMode(true, 1);
    if (state.high) encodeHigh();
  }
  writeBlock(out, state.bestColour0, state.bestColour1, bestIndices);
}

/** A normal's component as the byte encodeNormalsRGBA8 makes of it. */
function toByte(v: f64): f64 {
  let c = (v * 0.5 + 0.5) * 255;
  c = c > 0 ? (c < 255 ? c : 255) : 0;
  return <f64>(<i32>(c + 0.5));
}

/** Encodes the strip at INPUT to BC1 blocks at outputOffset(width); columns past the edge repeat the last. */
export function encodeStrip(width: i32): void {
  const out = outputOffset(width);
  const across = (width + 3) >> 2;
  const blue = !state.xy;
  for (let bx = 0; bx < across; bx++) {
    for (let y = 0; y < 4; y++) {
      for (let x = 0; x < 4; x++) {
        const sx = min(bx * 4 + x, width - 1);
        const from = INPUT + <usize>((y * width + sx) * 12);
        const nx = <f64>load<f32>(from),
          ny = <f64>load<f32>(from + 4),
          nz = <f64>load<f32>(from + 8);
        const i = y * 4 + x;
        unchecked((tx[i] = nx));
        unchecked((ty[i] = ny));
        unchecked((tz[i] = nz));
        unchecked((texels[3 * i] = toByte(nx)));
        unchecked((texels[3 * i + 1] = toByte(ny)));
        unchecked((texels[3 * i + 2] = blue ? toByte(nz) : 0));
      }
    }
    encodeBlock(out + <usize>(bx * 8));
  }
}
