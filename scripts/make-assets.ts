/**
 * `npm run assets`: makes every file the lesson loads, into public/assets/ (src/assets/manifest.ts
 * names them). Deterministic: running it again gives the same bytes (tests/unit/assets/manifest.test.ts
 * checks). Per built-in map: the colour texture, the lossless normal map, each format's texture
 * (DDS, or KTX2 for ETC2/EAC/ASTC) at the shipped effort, and the figures — measured by the
 * workbench's own analyseVariant on the file just made, as the page would measure it. ASTC is
 * made and decoded by ARM's astcenc (scripts/lib/astcenc.ts), which must be installed; without it
 * the script stops and says so. And per map its Basis Universal files (UASTC and ETC1S in KTX2),
 * made by basisu (scripts/lib/basisu.ts, deterministic) from the lossless PNG just made.
 *
 * `npm run assets -- --maps tiles,rock` remakes only those maps' files.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';
import { builtInMapImages } from '../src/assets/built-in';
import { figuresToJSON, type MapFigures, type ShippedVariant } from '../src/assets/figures';
import { BUILT_IN_MAPS, containerOf, SHIPPED_BASIS_CODECS, SHIPPED_QUALITY, type BuiltInMap } from '../src/assets/manifest';
import { ERROR_RAMP_TOP_DEGREES } from '../src/texture/normals/error-ramp';
import { encodeNormalMap, NORMAL_FORMAT_NAMES, type NormalFormat } from '../src/texture/normal-codec';
import { encodeNormalsRGBA8 } from '../src/texture/normals/normal-map';
import { writeTextureFile } from '../src/texture/containers/texture-file';
import { analyseVariant } from '../src/workbench/analyse';
import { AstcencMissing, decodeASTCLevel0, encodeASTCNormalMap } from './lib/astcenc';
import { encodeBasis } from './lib/basisu';
import '../src/i18n/sections'; // every text, for the messages this tool prints

export const ASSET_DIR = join(dirname(fileURLToPath(import.meta.url)), '..', 'public', 'assets');

export function png(rgba: Uint8Array, width: number, height: number): Uint8Array {
  const image = new PNG({ width, height, colorType: 6 });
  image.data = Buffer.from(rgba);
  return PNG.sync.write(image, { colorType: 6, deflateLevel: 9 });
}

/**
 * An error picture as PNG, as small as pngjs makes it: RGB (its alpha is always 255, and a
 * decoder gives it back as 255), zlib's default strategy rather than pngjs's run-length one,
 * and whichever of no or adaptive row filtering comes out smaller (per-texel noise, as these
 * pictures are, packs best unfiltered: about 30 % smaller than pngjs's defaults here).
 */
export function errorPng(rgba: Uint8Array, width: number, height: number): Uint8Array {
  let best: Uint8Array | null = null;
  for (const filterType of [0, -1]) {
    const image = new PNG({ width, height, colorType: 2, inputHasAlpha: true });
    image.data = Buffer.from(rgba);
    const bytes = PNG.sync.write(image, {
      colorType: 2,
      inputColorType: 6,
      inputHasAlpha: true,
      deflateLevel: 9,
      deflateStrategy: 0,
      filterType,
    });
    if (!best || bytes.byteLength < best.byteLength) best = bytes;
  }
  return best!;
}

export interface BuildOptions {
  /** Only these maps (all by default). */
  maps?: readonly BuiltInMap[];
  /**
   * Only these formats (all by default): their textures and error pictures. The figures file
   * is made only when every format is.
   */
  formats?: readonly NormalFormat[];
  /** Whether the Basis Universal files are made (by default; basisu must be there). */
  basis?: boolean;
  /** Hears what is being made, for the command line. */
  onStep?: (what: string) => void;
}

/** Every asset file of the maps asked for, by name, as bytes. */
export function buildAssetFiles(options: BuildOptions = {}): Map<string, Uint8Array> {
  const files = new Map<string, Uint8Array>();
  for (const map of options.maps ?? BUILT_IN_MAPS) {
    options.onStep?.(`${map.id}: normals and colour`);
    const { normals, colour } = builtInMapImages(map.id, map.width);
    files.set(map.normalSource, png(encodeNormalsRGBA8(normals), map.width, map.height));
    files.set(map.colour, png(colour, map.width, map.height));
    if (options.basis ?? true) {
      for (const codec of SHIPPED_BASIS_CODECS) {
        options.onStep?.(`${map.id}: ${codec} (basisu)`);
        files.set(map.basis[codec], encodeBasis(files.get(map.normalSource)!, codec));
      }
    }
    const variants: MapFigures['variants'] = {};
    for (const format of options.formats ?? NORMAL_FORMAT_NAMES) {
      options.onStep?.(`${map.id}: ${format}`);
      // ASTC is astcenc's (scripts/lib/astcenc.ts), measured on astcenc's own decode: the lesson has
      // no ASTC encoder or CPU decoder. Every other format is ours, decoded by our decoders.
      const image = format === 'astc' ? encodeASTCNormalMap(normals) : encodeNormalMap(normals, { format, quality: SHIPPED_QUALITY });
      const file = writeTextureFile(image, containerOf(format));
      const textureName = map.textures[format];
      if (textureName) files.set(textureName, file);
      // Measured on the file just made, as the page measures a file it is given.
      const decoded = format === 'astc' ? decodeASTCLevel0(image) : undefined;
      const result = analyseVariant(normals, format, { quality: SHIPPED_QUALITY, given: file, decoded });
      files.set(map.errorImage[format], errorPng(result.errorImage, map.width, map.height));
      const variant: ShippedVariant = {
        format,
        quality: SHIPPED_QUALITY,
        stats: result.stats,
        byTilt: result.byTilt,
        errorImage: map.errorImage[format],
        encodeMs: null,
      };
      variants[format] = variant;
    }
    if (options.formats) continue;
    const figures: MapFigures = {
      map: map.id,
      width: map.width,
      height: map.height,
      quality: SHIPPED_QUALITY,
      errorRampTopDegrees: ERROR_RAMP_TOP_DEGREES,
      variants,
    };
    files.set(map.figures, new TextEncoder().encode(figuresToJSON(figures)));
  }
  return files;
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  mkdirSync(ASSET_DIR, { recursive: true });
  const started = performance.now();
  let total = 0;
  const mapsArgument = process.argv.indexOf('--maps');
  const names = mapsArgument > 0 ? (process.argv[mapsArgument + 1] ?? '').split(',') : null;
  const maps = names ? BUILT_IN_MAPS.filter((m) => names.includes(m.id)) : BUILT_IN_MAPS;
  if (names && maps.length !== names.length) {
    console.error(`--maps takes a comma-separated list of ${BUILT_IN_MAPS.map((m) => m.id).join(', ')}.`);
    process.exit(1);
  }
  let files: Map<string, Uint8Array>;
  try {
    files = buildAssetFiles({ maps, onStep: (what) => console.log(`… ${what} (${((performance.now() - started) / 1000).toFixed(1)} s)`) });
  } catch (error) {
    if (!(error instanceof AstcencMissing)) throw error;
    console.error(error.message);
    process.exit(1);
  }
  for (const [name, bytes] of files) {
    writeFileSync(join(ASSET_DIR, name), bytes);
    total += bytes.byteLength;
    console.log(`${name.padEnd(28)} ${String(bytes.byteLength).padStart(9)} bytes`);
  }
  console.log(`${files.size} files, ${(total / 1e6).toFixed(2)} MB, done in ${((performance.now() - started) / 1000).toFixed(1)} s`);
}
