/**
 * ETC2's planar mode: no indices at all, but three colours, O at texel (0, 0), H at (4, 0) and
 * V at (0, 4), each 676 (6 bits of red and blue, 7 of green); every texel is the plane through
 * them, O + x·(H − O)/4 + y·(V − O)/4, rounded (Khronos Data Format Specification 1.3, "ETC2
 * compressed texture image formats"). A smooth normal map is nearly such a plane in every
 * channel over 4×4 texels, which is why this mode, new in ETC2, serves normals best.
 *
 * The fit: the least-squares plane through the texels, channel by channel, its three corners
 * rounded to 676. `high` then moves each of the nine codes one step at a time while it helps,
 * scoring from the plane's texels directly; only the result is packed and decoded.
 */
import type { ETC2Candidates } from './etc2-candidates';
import { PLANAR_FREE, planarHighWord, planarLowWord } from './etc2-pack';
import { clamp255 as clamp255_, extend6 as extend6_, extend7 as extend7_, NEAREST6, NEAREST7, quantise } from './etc2-quantise';

// Module-local handles on what planarScore calls: a bundler's (or tsx's) live import bindings can
// cost a property read per use (as in bc1-block-error.ts).
const clamp255 = clamp255_,
  extend6 = extend6_,
  extend7 = extend7_;

/** Proposes the planar block. */
export function tryPlanar(c: ETC2Candidates): void {
  // Least squares of v ≈ a + bx·(x − 1.5) + by·(y − 1.5) over the 4×4 grid (Σ(x − 1.5)² = 20).
  const codes = new Int32Array(9); // O r g b, H r g b, V r g b
  for (let ch = 0; ch < 3; ch++) {
    let mean = 0,
      sx = 0,
      sy = 0;
    for (let i = 0; i < 16; i++) {
      const v = c.texels[3 * i + ch];
      mean += v / 16;
      sx += ((i & 3) - 1.5) * v;
      sy += ((i >> 2) - 1.5) * v;
    }
    const bx = sx / 20,
      by = sy / 20;
    const o = mean - 1.5 * bx - 1.5 * by;
    const table = ch === 1 ? NEAREST7 : NEAREST6;
    codes[ch] = quantise(table, o);
    codes[3 + ch] = quantise(table, o + 4 * bx);
    codes[6 + ch] = quantise(table, o + 4 * by);
  }
  if (c.quality === 'high') {
    // Scored from the plane's texels directly; only the result is packed and decoded.
    let error = planarScore(c, codes);
    for (let round = 0; round < 8; round++) {
      let improved = false;
      for (let k = 0; k < 9; k++) {
        if (c.metric === 'normal-xy' && k % 3 === 2) continue;
        const max = k % 3 === 1 ? 127 : 63;
        for (const step of [-1, 1]) {
          const was = codes[k];
          if (was + step < 0 || was + step > max) continue;
          codes[k] = was + step;
          const e = planarScore(c, codes);
          if (e < error) {
            error = e;
            improved = true;
          } else codes[k] = was;
        }
      }
      if (!improved) break;
    }
  }
  c.proposeStuffed(planarHighWord(codes), planarLowWord(codes), PLANAR_FREE, 'planar');
}

/** The error of the planar block with these codes, as decodeETC2Block would decode it. */
function planarScore(c: ETC2Candidates, codes: Int32Array): number {
  const o = [extend6(codes[0]), extend7(codes[1]), extend6(codes[2])];
  const h = [extend6(codes[3]), extend7(codes[4]), extend6(codes[5])];
  const v = [extend6(codes[6]), extend7(codes[7]), extend6(codes[8])];
  let total = 0,
    worst = 0;
  for (let i = 0; i < 16; i++) {
    const x = i & 3,
      y = i >> 2;
    const r = clamp255((x * (h[0] - o[0]) + y * (v[0] - o[0]) + 4 * o[0] + 2) >> 2);
    const g = clamp255((x * (h[1] - o[1]) + y * (v[1] - o[1]) + 4 * o[1] + 2) >> 2);
    const b = clamp255((x * (h[2] - o[2]) + y * (v[2] - o[2]) + 4 * o[2] + 2) >> 2);
    const e = c.texelError(i, r, g, b);
    total += e;
    if (e > worst) worst = e;
  }
  return total + c.worstWeight * worst;
}
