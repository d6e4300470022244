/**
 * A normal map, from unit normals to a DDS image with its whole mip chain: the job the course
 * did with GIMP's DDS plug-in.
 *
 * Variants:
 * - `bc1`    the normals' RGB in BC1 (DXT1), equal weight on x, y and z;
 * - `bc1-xy` Z-stripped: blue set to 0 before encoding, so all of BC1's precision goes to
 *            x and y, and the error metric ignores blue (the shader rebuilds z from x and y).
 * Each mip level is made from the float normals (averaged, renormalised), then encoded.
 */
import { encodeBC1, type BC1Quality } from './bc1-encoder';
import type { DDSImage } from './dds';
import { encodeNormalsRGBA8, normalMipChain, type NormalField } from './normal-map';

export type NormalMapVariant = 'bc1' | 'bc1-xy';

export interface EncodeNormalMapOptions {
  variant: NormalMapVariant;
  quality?: BC1Quality;
  /** false: level 0 only. */
  mips?: boolean;
}

export function encodeNormalMap(field: NormalField, options: EncodeNormalMapOptions): DDSImage {
  const zeroBlue = options.variant === 'bc1-xy';
  const chain = options.mips === false ? [field] : normalMipChain(field);
  const levels = chain.map((level) => ({
    width: level.width,
    height: level.height,
    data: encodeBC1(encodeNormalsRGBA8(level, { zeroBlue }), level.width, level.height, {
      quality: options.quality ?? 'high',
      weights: zeroBlue ? [1, 1, 0] : [1, 1, 1],
    }),
  }));
  return { format: 'bc1', width: field.width, height: field.height, levels, srgb: false };
}
