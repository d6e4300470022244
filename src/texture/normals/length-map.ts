/**
 * Toksvig's texture: for every texel of every mip level, how long the mean of the unit normals
 * under it is, |n̄| ≤ 1 (1 where they all agree, shorter where they spread apart). The
 * `averaged-kept-length` chain (src/texture/normals/mip-chains.ts) gives it; the shader
 * (shaders/cube.frag, TOKSVIG) lowers the highlight's exponent by it.
 *
 * Why a texture of its own rather than the map's own length: renormalising throws the length
 * away (the lab's chains do, as most tools do), DXT1's 5:6:5 endpoints do not keep it to the
 * precision the exponent needs, and a two-channel format rebuilds z so that |n| = 1 always
 * (the reason Toksvig fails on such maps: PlayCanvas #4260). One byte per texel at the map's
 * size and levels, uploaded as R8 (src/gl/texture.ts uploadR8): a quarter of an RGBA8 copy.
 *
 * Stored as √(1 − |n̄|) in 8 bits, decoded |n̄| = 1 − stored². Near |n̄| = 1, where a highlight
 * of exponent 256 halves its exponent for 1 − |n̄| = 1/256, plain |n̄| in 8 bits would have one
 * step as large as the whole effect; with the square root the first step is (1/255)² ≈ 1.5 × 10⁻⁵
 * and a step at stored value b is about 2b/255², about 12 % of 1 − |n̄| at 1/256 (b ≈ 16). The
 * GPU filters the stored value, not 1 − |n̄|: between texels and levels the square of the mean
 * is below the mean of the squares, so the filtered 1 − |n̄| comes out a little low.
 */
import type { DDSImage } from '../containers/dds';
import { averagedKeptLengthChain } from './mip-chains';
import { decodeNormalsRGBA8 } from './normal-map';

/** A length |n̄| as the texture stores it, 0…255. */
export function storedLength(length: number): number {
  const lost = Math.min(1, Math.max(0, 1 - length));
  return Math.round(Math.sqrt(lost) * 255);
}

/** The |n̄| a stored byte stands for: what the shader decodes. */
export function lengthOfStored(byte: number): number {
  const s = byte / 255;
  return 1 - s * s;
}

/** One byte per texel (the stored length), every level; rows as the map's (`rowsBottomUp` as its). */
export interface LengthImage {
  width: number;
  height: number;
  levels: Array<{ width: number; height: number; data: Uint8Array }>;
  rowsBottomUp?: true;
}

/**
 * The kept-length texture of an RGBA8 normal map (rows as the map's, level 0 read as unit
 * normals, normalize(rgb × 2 − 1)), with one level per level of `normalMipChain`.
 */
export function normalLengthMap(map: DDSImage): LengthImage {
  if (map.format !== 'rgba8') throw new Error(`The kept length is made from the RGBA8 map, not ${map.format}.`);
  const top = map.levels[0];
  const chain = averagedKeptLengthChain(decodeNormalsRGBA8(top.data, top.width, top.height, 'rgb'));
  const levels = chain.slice(0, Math.max(1, map.levels.length)).map((level) => {
    const texels = level.width * level.height;
    const data = new Uint8Array(texels);
    const n = level.normals;
    for (let i = 0; i < texels; i++) data[i] = storedLength(Math.hypot(n[3 * i], n[3 * i + 1], n[3 * i + 2]));
    return { width: level.width, height: level.height, data };
  });
  return { width: map.width, height: map.height, levels, ...(map.rowsBottomUp ? { rowsBottomUp: true as const } : {}) };
}
