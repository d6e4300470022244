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
 * compares whole images). The SIMD parts run the scalar operations in lanes (error.ts, lanes.ts,
 * pair.ts, solid.ts); the cluster fit's cheap first pass (centred.ts) is f32 of its own, and only
 * picks which splits get the exact score.
 *
 * Memory: the caller writes a strip of 4 rows of unit normals (`width` × 3 f32 each, the rows
 * past the image's edge copies of its last) at inputOffset() and reads the strip's blocks at
 * outputOffset(width), after reserve(width).
 */
import { axisEndpoints, leastSquaresEndpoints, startAxis } from './bc1/axis';
import { writeBlock, solidColourPair } from './bc1/pack';
import { clusterCandidates, consider, fitMode, restart, searchNeighbours } from './bc1/search';
import { state, texels, bestIndices, fastIndices } from './bc1/state';
import { laneB, laneG, laneR, laneX, laneY, laneZ } from './bc1/lanes';
import { fastPair, laneResult, loadLane, writeLane } from './bc1/pair';
import { keepSolid, loadSolid, solidPair } from './bc1/solid';
import { keepInCheck } from './bc1/worst';

/** The strip's normals, then its blocks: a buffer on the heap, above the tables (reserve). */
let input: usize = 0;
let capacity: i32 = 0;

export function inputOffset(): usize {
  return input;
}
export function outputOffset(width: i32): usize {
  return input + <usize>(width * 48);
}

/** Makes room for a strip `width` wide and its blocks (the memory grows as the heap needs). */
export function reserve(width: i32): void {
  const needed = width * 48 + ((width + 3) >> 2) * 8;
  if (needed <= capacity) return;
  input = heap.alloc(<usize>needed);
  capacity = needed;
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

/** Normals' components (two lanes) as the bytes encodeNormalsRGBA8 makes of them. */
function toBytes(v: v128): v128 {
  const c = f64x2.mul(f64x2.add(f64x2.mul(v, f64x2.splat(0.5)), f64x2.splat(0.5)), f64x2.splat(255));
  // c > 0 ? (c < 255 ? c : 255) : 0, then (c + 0.5) | 0, which truncates a number in [0.5, 255.5].
  const clamped = f64x2.pmin(f64x2.splat(255), f64x2.pmax(f64x2.splat(0), c));
  return f64x2.trunc(f64x2.add(clamped, f64x2.splat(0.5)));
}

/** Block bx of the strip into lane n of pair.ts's lanes; columns past the edge repeat the last. */
function readLane(width: i32, bx: i32, n: i32): void {
  const blue = !state.xy;
  for (let y = 0; y < 4; y++) {
    for (let x = 0; x < 4; x += 2) {
      // Two texels of the row at once: their components in the two lanes of a v128.
      const a = input + <usize>((y * width + min(bx * 4 + x, width - 1)) * 12),
        b = input + <usize>((y * width + min(bx * 4 + x + 1, width - 1)) * 12);
      const nx = f64x2(<f64>load<f32>(a), <f64>load<f32>(b)),
        ny = f64x2(<f64>load<f32>(a + 4), <f64>load<f32>(b + 4)),
        nz = f64x2(<f64>load<f32>(a + 8), <f64>load<f32>(b + 8));
      const r = toBytes(nx),
        g = toBytes(ny),
        bl = blue ? toBytes(nz) : f64x2.splat(0);
      const i = y * 4 + x;
      const first = <usize>((2 * i + n) << 3),
        second = <usize>((2 * i + 2 + n) << 3);
      store<f64>(changetype<usize>(laneX) + first, f64x2.extract_lane(nx, 0));
      store<f64>(changetype<usize>(laneX) + second, f64x2.extract_lane(nx, 1));
      store<f64>(changetype<usize>(laneY) + first, f64x2.extract_lane(ny, 0));
      store<f64>(changetype<usize>(laneY) + second, f64x2.extract_lane(ny, 1));
      store<f64>(changetype<usize>(laneZ) + first, f64x2.extract_lane(nz, 0));
      store<f64>(changetype<usize>(laneZ) + second, f64x2.extract_lane(nz, 1));
      store<f64>(changetype<usize>(laneR) + first, f64x2.extract_lane(r, 0));
      store<f64>(changetype<usize>(laneR) + second, f64x2.extract_lane(r, 1));
      store<f64>(changetype<usize>(laneG) + first, f64x2.extract_lane(g, 0));
      store<f64>(changetype<usize>(laneG) + second, f64x2.extract_lane(g, 1));
      store<f64>(changetype<usize>(laneB) + first, f64x2.extract_lane(bl, 0));
      store<f64>(changetype<usize>(laneB) + second, f64x2.extract_lane(bl, 1));
    }
  }
}

/** Whether lane n's block is one colour, as isSolid judges. */
function laneSolid(n: i32): bool {
  const blue = state.w2 != 0;
  const r = laneR[n],
    g = laneG[n],
    b = laneB[n];
  for (let i = 1; i < 16; i++) {
    const o = 2 * i + n;
    if (laneR[o] != r || laneG[o] != g || (blue && laneB[o] != b)) return false;
  }
  return true;
}

/** Lane n's block, as `fast` left it in the lanes, finished (`high`) and written as block bx. */
function finishLane(out: usize, bx: i32, n: i32): void {
  const at = out + <usize>(bx * 8);
  if (!state.high) {
    writeLane(at, n);
    return;
  }
  laneResult(n);
  encodeHigh();
  writeBlock(at, state.bestColour0, state.bestColour1, bestIndices);
}

/**
 * Encodes the strip at inputOffset() to BC1 blocks at outputOffset(width). Blocks are encoded
 * each on its own, so they need not go in order: the strip's blocks of several colours go two at
 * a time through `fast`'s start in lanes (pair.ts), in the mean objective; a block of one colour,
 * one left without a partner at the strip's end, and every block in the worst objective, by the
 * scalar encoder.
 */
export function encodeStrip(width: i32): void {
  const out = outputOffset(width);
  const across = (width + 3) >> 2;
  const lanes = state.worstWeight == 0;
  let waiting = -1; // the block in lane 0 waiting for a partner
  let solidWaiting = -1; // the block of one colour in solid slot 0 waiting for one
  for (let bx = 0; bx < across; bx++) {
    const n = waiting < 0 ? 0 : 1;
    readLane(width, bx, n);
    if (!lanes) {
      loadLane(n);
      encodeBlock(out + <usize>(bx * 8));
    } else if (laneSolid(n)) {
      if (solidWaiting < 0) {
        keepSolid(n, 0);
        solidWaiting = bx;
      } else {
        keepSolid(n, 1);
        solidPair(out + <usize>(solidWaiting * 8), out + <usize>(bx * 8));
        solidWaiting = -1;
      }
    } else if (n == 0) {
      waiting = bx;
    } else {
      fastPair();
      finishLane(out, waiting, 0);
      finishLane(out, bx, 1);
      waiting = -1;
    }
  }
  if (waiting >= 0) {
    loadLane(0);
    encodeBlock(out + <usize>(waiting * 8));
  }
  if (solidWaiting >= 0) {
    loadSolid(0);
    encodeBlock(out + <usize>(solidWaiting * 8));
  }
}
