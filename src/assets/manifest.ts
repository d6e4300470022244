/**
 * The files `npm run assets` makes, under public/assets/, and the lesson loads: the built-in
 * normal maps as data the page can use. Every name here is a plain file name (no path) under
 * assets/; tests/unit/assets/manifest.test.ts checks that each one is made, committed and reproduced.
 *
 * Per map: its colour texture (sRGB PNG), its lossless normal map (RGBA PNG, the 8-bit encoding
 * of the source normals), for every format of src/texture/normal-codec.ts a texture file at
 * `high` effort with its full mip chain — in the container src/texture/containers/texture-file.ts writes it
 * in: DDS for the BC formats, KTX2 for ETC2 and EAC, which DDS has no agreed code for — and one
 * figures file (src/assets/figures.ts
 * reads it) with each format's error statistics, error by tilt and the name of its error picture.
 *
 * RGBA8 ships no texture (`textures.rgba8` is null): it would be 1.4 MB per map, the largest file by far,
 * and it is nothing but the lossless PNG's texels — level 0 of that DDS equals the PNG's pixels
 * byte for byte; the page makes it, mips included, with
 * `encodeNormalMap(builtInNormals(id), { format: 'rgba8' })` (src/assets/built-in.ts), which
 * gives exactly the bytes a shipped file would hold, in milliseconds once the normals are made.
 * Its figures and error picture are shipped like every other format's.
 *
 * Per map also its Basis Universal files, UASTC and ETC1S in KTX2 as glTF ships normal maps
 * (basisu `-normal_map -separate_rg_to_color_alpha -mipmap`: x in the colour, y in alpha;
 * scripts/lib/basisu.ts), which the page transcodes with three.js's transcoder only when one is
 * opened (src/app/basis-file.ts); the service worker keeps them only once fetched.
 */
import type { Language } from '../i18n/i18n';
import { NORMAL_FORMAT_NAMES, NORMAL_FORMATS, type EncodeQuality, type NormalFormat } from '../texture/normal-formats/registry';
import { defaultContainer, type TextureContainer } from '../texture/containers/kinds';
import type { BasisCodec } from '../devices/basis-targets';

export type BuiltInMapId = 'wavy' | 'tiles' | 'rock';
export const BUILT_IN_MAP_IDS: readonly BuiltInMapId[] = ['wavy', 'tiles', 'rock'];

/** The effort every shipped DDS file and figure is made at. */
export const SHIPPED_QUALITY: EncodeQuality = 'high';

/** Formats whose texture file is not shipped (see above): the page makes them from the normals. */
export const TEXTURE_NOT_SHIPPED: ReadonlySet<NormalFormat> = new Set<NormalFormat>(['rgba8']);

/** The file a format's texture travels in: the one writeTextureFile (and the workbench) writes it in. */
export function containerOf(format: NormalFormat): TextureContainer {
  return defaultContainer(NORMAL_FORMATS[format].texture);
}

export interface BuiltInMap {
  id: BuiltInMapId;
  label: Readonly<Record<Language, string>>;
  /** What the map puts to the formats, one sentence. */
  description: Readonly<Record<Language, string>>;
  width: number;
  height: number;
  /** The colour texture, sRGB PNG. */
  colour: string;
  /** The normal map, lossless: RGBA PNG of the 8-bit encoding (x, y, z as red, green, blue). */
  normalSource: string;
  /**
   * Per format, the texture file (.dds or .ktx2, see containerOf) at SHIPPED_QUALITY with its full
   * mip chain; null where none is shipped.
   */
  textures: Readonly<Record<NormalFormat, string | null>>;
  /** Per format, the error picture (level 0, the error ramp of src/texture/normals/error-ramp.ts), RGBA PNG. */
  errorImage: Readonly<Record<NormalFormat, string>>;
  /** The figures file, JSON (src/assets/figures.ts). */
  figures: string;
  /** Per Basis Universal codec, the KTX2 file basisu makes from the lossless PNG (normal-map options, full mip chain). */
  basis: Readonly<Record<BasisCodec, string>>;
}

/** The Basis Universal codecs a built-in map is shipped in, in the order the files are made. */
export const SHIPPED_BASIS_CODECS: readonly BasisCodec[] = ['uastc', 'etc1s'];

function builtInMap(id: BuiltInMapId, colour: string, label: Record<Language, string>, description: Record<Language, string>): BuiltInMap {
  const perFormat = (name: (format: NormalFormat) => string | null) =>
    Object.fromEntries(NORMAL_FORMAT_NAMES.map((format) => [format, name(format)])) as Record<NormalFormat, string | null>;
  return {
    id,
    label,
    description,
    width: 512,
    height: 512,
    colour,
    normalSource: `${id}-normal.png`,
    textures: perFormat((format) => (TEXTURE_NOT_SHIPPED.has(format) ? null : `${id}-${format}.${containerOf(format)}`)),
    errorImage: perFormat((format) => `${id}-${format}-error.png`) as Record<NormalFormat, string>,
    figures: `${id}-figures.json`,
    basis: { uastc: `${id}-uastc.ktx2`, etc1s: `${id}-etc1s.ktx2` },
  };
}

export const BUILT_IN_MAPS: readonly BuiltInMap[] = [
  builtInMap(
    'wavy',
    'stone-color.png',
    { es: 'Ondas', en: 'Waves' },
    {
      es: 'Tres ondas suaves: el mapa de la práctica.',
      en: 'Three gentle waves: the course’s own map.',
    },
  ),
  builtInMap(
    'tiles',
    'tiles-color.png',
    { es: 'Paneles y remaches', en: 'Panels and rivets' },
    {
      es: 'Paneles metálicos con biseles, juntas y remaches: aristas vivas, donde DXT1 y quitar la Z fallan a la vista.',
      en: 'Metal panels with bevels, seams and rivets: sharp edges, where DXT1 and Z-stripping visibly fail.',
    },
  ),
  builtInMap(
    'rock',
    'rock-color.png',
    { es: 'Roca', en: 'Rock' },
    {
      es: 'Relieve fino de piedra con grietas: cada bloque de 4 × 4 guarda muchas direcciones.',
      en: 'Fine stone relief with cracks: every 4 × 4 block holds many directions.',
    },
  ),
];

export function builtInMapById(id: BuiltInMapId): BuiltInMap {
  const map = BUILT_IN_MAPS.find((m) => m.id === id);
  if (!map) throw new RangeError(`No built-in map is called ${String(id)}.`);
  return map;
}

/** Every file the manifest names, once each. */
export function manifestFiles(): string[] {
  const files = new Set<string>();
  for (const map of BUILT_IN_MAPS) {
    files.add(map.colour);
    files.add(map.normalSource);
    files.add(map.figures);
    for (const format of NORMAL_FORMAT_NAMES) {
      const texture = map.textures[format];
      if (texture) files.add(texture);
      files.add(map.errorImage[format]);
    }
    for (const codec of SHIPPED_BASIS_CODECS) files.add(map.basis[codec]);
  }
  return [...files];
}

/** The names the page used before the manifest above (the wavy map's), kept until it switches over. */
export const ASSETS = {
  /** The wavy normal map, lossless: the source every compressed variant is measured against. */
  normalSource: 'wavy-normal.png',
  /** Stone tiles, sRGB. */
  colour: 'stone-color.png',
  /** The normal map as BC1/DXT1, RGB, full mip chain. */
  normalBC1: 'wavy-bc1.dds',
  /** The Z-stripped normal map (blue zeroed before encoding) as BC1, full mip chain. */
  normalBC1XY: 'wavy-bc1-xy.dds',
} as const;
