/**
 * What a normal-map format is, as data: one module per format in this folder, listed in
 * registry.ts. Data only, so that the page's first load, which names and plans the formats,
 * carries no codec: the encoder a descriptor names is run by src/texture/normal-codec.ts, which
 * the Workers and the CLI load; its storage (GL format and extension, block bytes, flip, CPU
 * decoder) is src/texture/storage.ts.
 */
import type { BC1Quality } from '../codecs/bc1/bc1-encoder';
import type { TextureFormat } from '../storage';

export type EncodeQuality = BC1Quality;

/**
 * Where x and y (and z) sit in the decoded texel, i.e. what the shader does with it. `xy-ra` is
 * ARM's layout for ASTC normal maps (astcenc -normal, swizzle rrrg): x in red (and green and
 * blue), y in alpha, z rebuilt; ASTC's endpoint modes then code one luminance and one alpha
 * channel, the two it codes best.
 */
export type NormalLayout = 'xyz' | 'xy-rg' | 'xy-ag' | 'xy-ra';

/** The fragment shader's define for a layout (shaders/chunks; src/scene/scene.ts `passFor`); `xyz` needs none. */
export type LayoutDefine = 'Z_FROM_XY' | 'NORMAL_XY_AG' | 'NORMAL_XY_RA';

/**
 * The encoder a format's levels are made with (src/texture/normal-codec.ts runs it); the texels it
 * starts from are the normals put where the layout wants them.
 * - `rgba8`: the 8-bit texels themselves.
 * - `bc1`: the BC1 encoder on the float normals, minimising the angle to the decoded (`normal`) or
 *   rebuilt (`normal-xy`) normal.
 * - `bc3n`: x (in alpha) as a BC4 channel, y (in green) as four-colour BC1.
 * - `bc5`: x and y as two BC4 channels.
 * - `etc2`: the ETC2 RGB encoder, by the angle as BC1.
 * - `eac-rg`: x and y as two EAC R11 channels, from the float normals at 11 bits.
 * - `bc7-mode6`: our BC7 mode-6 encoder (src/texture/codecs/bc7/bc7-mode6.ts).
 */
export type NormalEncoder =
  | { codec: 'rgba8' }
  | { codec: 'bc1'; metric: 'normal' | 'normal-xy' }
  | { codec: 'bc3n' }
  | { codec: 'bc5' }
  | { codec: 'etc2'; metric: 'normal' | 'normal-xy' }
  | { codec: 'eac-rg' }
  | { codec: 'bc7-mode6' };

export interface NormalFormatDescriptor<Id extends string = string> {
  /** The one name of the format: in the code, the CLI's --format, the Worker's messages, the URL, the asset files. */
  id: Id;
  /** The GPU storage of its blocks (src/texture/storage.ts: GL format, extension, block bytes, flip, CPU decoder). */
  texture: TextureFormat;
  bitsPerTexel: number;
  layout: NormalLayout;
  /** The shader's define for its layout; null for `xyz`. */
  define: LayoutDefine | null;
  /** Its name on the page, in the i18n table (src/i18n/strings/formats.ts). */
  labelKey: `format.${Id}`;
  /** Its name in English, for the CLI and the generated README tables. */
  label: string;
  /** Its encoder; null: made by other tools only (ASTC: ARM's astcenc), so the page measures what it is given. */
  encoder: NormalEncoder | null;
}
