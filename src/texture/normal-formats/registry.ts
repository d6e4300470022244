/**
 * The lesson's normal-map formats as data: their names, GPU formats, bits and layouts (what the
 * shader does with a texel), apart from their encoders and decoders (src/texture/normal-codec.ts,
 * which says more of each) so that the page's first load, which only names and plans them, does
 * not carry the codecs.
 */
import type { BC1Quality } from '../codecs/bc1/bc1-encoder';
import type { TextureFormat } from '../storage';

export type NormalFormat = 'rgba8' | 'bc1' | 'bc1-xy' | 'bc3n' | 'bc5' | 'etc2' | 'etc2-xy' | 'eac-rg' | 'astc' | 'bc7';
export type EncodeQuality = BC1Quality;

/**
 * Where x and y (and z) sit in the decoded texel, i.e. what the shader does with it. `xy-ra` is ARM's layout for ASTC normal maps (astcenc -normal, swizzle rrrg): x in red (and
 * green and blue), y in alpha, z rebuilt; ASTC's endpoint modes then code one luminance and
 * one alpha channel, the two it codes best.
 */
export type NormalLayout = 'xyz' | 'xy-rg' | 'xy-ag' | 'xy-ra';

export interface NormalFormatInfo {
  label: string;
  texture: TextureFormat;
  bitsPerTexel: number;
  layout: NormalLayout;
}

export const NORMAL_FORMATS: Readonly<Record<NormalFormat, NormalFormatInfo>> = {
  rgba8: { label: 'RGBA8 (uncompressed)', texture: 'rgba8', bitsPerTexel: 32, layout: 'xyz' },
  bc1: { label: 'DXT1 (BC1)', texture: 'bc1', bitsPerTexel: 4, layout: 'xyz' },
  'bc1-xy': { label: 'Z-stripped DXT1', texture: 'bc1', bitsPerTexel: 4, layout: 'xy-rg' },
  bc3n: { label: 'DXT5nm (BC3, x in alpha)', texture: 'bc3', bitsPerTexel: 8, layout: 'xy-ag' },
  bc5: { label: 'BC5 (RGTC2)', texture: 'bc5', bitsPerTexel: 8, layout: 'xy-rg' },
  etc2: { label: 'ETC2 RGB', texture: 'etc2-rgb', bitsPerTexel: 4, layout: 'xyz' },
  'etc2-xy': { label: 'Z-stripped ETC2 RGB', texture: 'etc2-rgb', bitsPerTexel: 4, layout: 'xy-rg' },
  'eac-rg': { label: 'EAC RG11', texture: 'eac-rg11', bitsPerTexel: 8, layout: 'xy-rg' },
  astc: { label: 'ASTC 4×4 (x in RGB, y in alpha)', texture: 'astc-4x4', bitsPerTexel: 8, layout: 'xy-ra' },
  bc7: { label: 'BC7 (BPTC)', texture: 'bc7', bitsPerTexel: 8, layout: 'xyz' },
};

export const NORMAL_FORMAT_NAMES = Object.keys(NORMAL_FORMATS) as NormalFormat[];

/** Formats the page reads from other tools' files but does not make itself (ASTC: ARM's astcenc). */
export const MADE_ELSEWHERE: ReadonlySet<NormalFormat> = new Set<NormalFormat>(['astc']);
