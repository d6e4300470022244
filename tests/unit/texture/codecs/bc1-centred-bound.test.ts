/**
 * The bounds the WebAssembly cluster fit's first pass rests on (wasm/bc1/centred.ts), checked
 * against exact arithmetic: a split's score as the TypeScript search computes it (f64, its
 * operations in its order) is within 2⁻³⁶·ΣT² of the real score, and the cheap centred score
 * (whole numbers, f32) within 2⁻¹⁸ of the real centred score, relative; the pass keeps every split
 * within twice both of the fourth best. Each is asserted here with a margin of 8 below the
 * bound, on random blocks and on the blocks that push the roundings hardest (all 0s and 255s,
 * two values, one texel apart, the largest sums). The real scores are ratios of whole numbers
 * below 2⁵³, so f64 holds their numerators and denominators exactly. The centring itself is an
 * identity in whole numbers, asserted exactly. (Measured: the search's error reaches about
 * 2⁻⁵²·ΣT², the cheap score's about 2⁻²² relative, the four f32 roundings' 5·2⁻²⁴ at most.)
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';

const f32 = Math.fround;

interface Split {
  i: number;
  j: number;
  k: number;
}

function splits(fourColour: boolean): Split[] {
  const out: Split[] = [];
  for (let i = 0; i <= 16; i++) for (let j = i; j <= 16; j++) for (let k = j; k <= (fourColour ? 16 : j); k++) out.push({ i, j, k });
  return out;
}

/** The TypeScript search's score of a split (bc1-cluster-fit.ts and wasm/bc1/cluster.ts's exact pass), operation for operation. */
function searchScore(P: number[][], { i, j, k }: Split, fourColour: boolean): number {
  const a1 = fourColour ? 2 / 3 : 1 / 2,
    a2 = fourColour ? 1 / 3 : 1 / 2;
  const b1 = 1 - a1,
    b2 = 1 - a2;
  const n2 = j - i,
    n3 = k - j,
    n1 = 16 - k;
  const A = i + n2 * a1 * a1 + n3 * a2 * a2;
  const B = n1 + n2 * b1 * b1 + n3 * b2 * b2;
  const C = n2 * a1 * b1 + n3 * a2 * b2;
  const det = A * B - C * C;
  const inv = det > 1e-9 ? 1 / det : 0;
  const C2 = 2 * C;
  let score = 0;
  for (let c = 0; c < 3; c++) {
    const p = P[c];
    const Q = (n: number) => a2 * p[n];
    const x0 = fourColour ? p[i] + a1 * (p[j] - p[i]) - Q(j) + Q(k) : p[i] + a1 * (p[j] - p[i]) - Q(j) + Q(j);
    const x1 = p[16] - x0;
    const channel = B * x0 * x0 - C2 * x0 * x1 + A * x1 * x1;
    score = c === 0 ? channel : score + channel;
  }
  return score * inv;
}

/** The real score as numerator / denominator, whole numbers: q = 3 (or 2) times the ends' shares. */
function realScore(P: number[][], { i, j, k }: Split, fourColour: boolean): { N: number; D: number } {
  const q = fourColour ? 3 : 2,
    s1 = fourColour ? 2 : 1,
    s2 = 1;
  const n2 = j - i,
    n3 = k - j,
    n1 = 16 - k;
  const a = i * q * q + n2 * s1 * s1 + n3 * s2 * s2;
  const b = n1 * q * q + n2 * (q - s1) * (q - s1) + n3 * (q - s2) * (q - s2);
  const c = n2 * s1 * (q - s1) + n3 * s2 * (q - s2);
  let N = 0;
  for (const p of P) {
    const x0 = fourColour ? p[i] + p[j] + p[k] : p[i] + p[j];
    const x1 = q * p[16] - x0;
    N += b * x0 * x0 - 2 * c * x0 * x1 + a * x1 * x1;
  }
  return { N, D: a * b - c * c };
}

/** The cheap centred score as centred.ts computes it in f32, and its whole-number sum of squares. */
function cheapScore(P: number[][], { i, j, k }: Split, fourColour: boolean, D: number): { cheap: number; sum: number } {
  const g = f32(fourColour ? 9 / (16 * D) : 1 / (4 * D));
  let s = 0,
    sum = 0;
  for (const p of P) {
    const Y = (n: number) => 16 * p[n] - n * p[16];
    const v = fourColour ? f32(f32(Y(i) + Y(j)) + Y(k)) : f32(Y(i) + Y(j));
    s = f32(s + f32(v * v));
    sum += v * v;
  }
  return { cheap: f32(s * g), sum };
}

/** The worst errors over a block's splits, each against its bound. */
function worstErrors(texels: number[][]): { search: number; cheap: number } {
  // In the search's order (the projections' order is immaterial to the bounds): prefix sums per channel.
  const P = [0, 1, 2].map((c) => {
    const p = [0];
    for (let t = 0; t < 16; t++) p.push(p[t] + texels[t][c]);
    return p;
  });
  const energy = P.reduce((e, p) => e + p[16] * p[16], 0);
  let search = 0,
    cheap = 0;
  for (const fourColour of [true, false])
    for (const split of splits(fourColour)) {
      const { N, D } = realScore(P, split, fourColour);
      if (D === 0) continue; // no fit: scored 0 by both, and the pass keeps it whenever it could matter
      search = Math.max(search, Math.abs(searchScore(P, split, fourColour) - N / D) / Math.max(energy, 1));
      const { cheap: value, sum } = cheapScore(P, split, fourColour, D);
      // The centring: the real score less 16·|mean|² is the centred one, exactly (whole numbers).
      expect(16 * N - D * energy).toBe((fourColour ? 9 : 4) * sum);
      const centred = (fourColour ? 9 * sum : sum) / ((fourColour ? 16 : 4) * D);
      if (centred > 0) cheap = Math.max(cheap, Math.abs(value - centred) / centred);
    }
  return { search, cheap };
}

const SEARCH_BOUND = 2 ** -36;
const CHEAP_BOUND = 2 ** -18;
const MARGIN = 8;

describe('the bounds of the cluster fit’s cheap first pass (wasm/bc1/centred.ts)', () => {
  it('hold with room on the blocks that push the roundings hardest', () => {
    const blocks: number[][][] = [
      Array.from({ length: 16 }, (_, t) => (t % 2 ? [255, 255, 255] : [0, 0, 0])),
      Array.from({ length: 16 }, (_, t) => (t < 15 ? [255, 255, 255] : [254, 255, 255])),
      Array.from({ length: 16 }, (_, t) => (t < 8 ? [255, 0, 255] : [0, 255, 0])),
      Array.from({ length: 16 }, (_, t) => [255 - (t % 2), 254 + (t % 2), 255]),
      Array.from({ length: 16 }, (_, t) => [t * 17, 255 - t * 17, 128]),
      Array.from({ length: 16 }, () => [255, 255, 255]),
    ];
    for (const block of blocks) {
      const { search, cheap } = worstErrors(block);
      expect(search).toBeLessThan(SEARCH_BOUND / MARGIN);
      expect(cheap).toBeLessThan(CHEAP_BOUND / MARGIN);
    }
  });

  it('hold with room on random blocks', () => {
    const byte = fc.integer({ min: 0, max: 255 });
    fc.assert(
      fc.property(fc.array(fc.tuple(byte, byte, byte), { minLength: 16, maxLength: 16 }), (block) => {
        const { search, cheap } = worstErrors(block);
        expect(search).toBeLessThan(SEARCH_BOUND / MARGIN);
        expect(cheap).toBeLessThan(CHEAP_BOUND / MARGIN);
      }),
      { numRuns: 150, seed: 31415 },
    );
  });
});
