/**
 * The workbench's unit of work, pure so it runs in a Worker and in Node alike: one normal map
 * in one format — encoded (or given as a DDS file), decoded as the GPU would, and measured
 * against the source.
 */
import { readTextureFile, writeTextureFile } from '../texture/containers/texture-file';
import { decodeToRGBA8 } from '../texture/decode';
import { errorImage } from '../texture/normals/error-ramp';
import { compareNormals, type ErrorStats, type TiltBand } from '../texture/normals/normal-error';
import {
  decodeNormalLevel,
  encodeNormalMap,
  NORMAL_FORMATS,
  unpackNormals,
  type EncodeQuality,
  type NormalFormat,
  type NormalLayout,
} from '../texture/normal-codec';
import type { NormalField } from '../texture/normals/normal-map';

export interface VariantResult {
  format: NormalFormat;
  /** The DDS file, as it would be downloaded. */
  dds: Uint8Array;
  stats: ErrorStats;
  byTilt: TiltBand[];
  /** Level 0's per-texel error as the ramp's colours, rows top first. */
  errorImage: Uint8Array;
  /** Milliseconds the encoder took (all levels), or null for a DDS that was given. */
  encodeMs: number | null;
  quality: EncodeQuality | null;
}

export interface AnalyseOptions {
  quality: EncodeQuality;
  /** A DDS file to measure instead of encoding (the lesson's own DXT1 maps). */
  given?: Uint8Array;
  /**
   * Level 0 of `given` as some decoder other than ours made it, RGBA8, rows top first: for
   * formats the lesson cannot decode on the CPU (ASTC: astcenc's `-dl` in `npm run assets`, the
   * GPU's for a file someone brings). Measured in the format's layout, as the shader reads it.
   */
  decoded?: Uint8Array;
  onProgress?: (fraction: number) => boolean | void;
}

export function analyseVariant(source: NormalField, format: NormalFormat, options: AnalyseOptions): VariantResult {
  let dds: Uint8Array;
  let encodeMs: number | null = null;
  if (options.given) {
    dds = options.given;
  } else {
    const started = performance.now();
    const image = encodeNormalMap(source, { format, quality: options.quality, onProgress: options.onProgress });
    encodeMs = performance.now() - started;
    // DDS where it can hold the format; ETC2 and EAC have no DDS code and go in KTX2.
    dds = writeTextureFile(image);
  }
  const level = readTextureFile(dds).levels[0];
  if (level.width !== source.width || level.height !== source.height) {
    throw new RangeError(`The ${format} map is ${level.width}×${level.height}, the source ${source.width}×${source.height}.`);
  }
  if (options.decoded && options.decoded.byteLength !== level.width * level.height * 4) {
    throw new RangeError(
      `The decoded ${format} level holds ${options.decoded.byteLength} bytes, not ${level.width}×${level.height} RGBA8.`,
    );
  }
  const decoded = options.decoded
    ? unpackNormals(options.decoded, level.width, level.height, NORMAL_FORMATS[format].layout)
    : decodeNormalLevel(level.data, level.width, level.height, format);
  const report = compareNormals(source, decoded);
  return {
    format,
    dds,
    stats: report.stats,
    byTilt: report.byTilt,
    errorImage: errorImage(report.perTexel),
    encodeMs,
    quality: options.given ? null : options.quality,
  };
}

/** How a DDS someone brings holds its normals, by its format: the usual convention of each. */
export function layoutOfDDSFormat(format: string): NormalLayout {
  return format === 'bc5' || format === 'eac-rg' ? 'xy-rg' : format === 'bc3' ? 'xy-ag' : format === 'astc' ? 'xy-ra' : 'xyz';
}

/** The source normals of a DDS file someone brings: level 0, decoded, in its format's convention. */
export function normalsFromDDS(bytes: Uint8Array): NormalField {
  const image = readTextureFile(bytes);
  const level = image.levels[0];
  // EAC keeps 11 bits; an RGBA8 copy would round them away.
  if (image.format === 'eac-rg') return decodeNormalLevel(level.data, level.width, level.height, 'eac-rg');
  const rgba = decodeToRGBA8(image.format, level.width, level.height, level.data);
  return unpackNormals(rgba, level.width, level.height, layoutOfDDSFormat(image.format));
}
