/**
 * The workbench's unit of work, pure so it runs in a Worker and in Node alike: one normal map
 * in one format — encoded (or given as a DDS file), decoded as the GPU would, and measured
 * against the source.
 */
import { readTextureFile, writeTextureFile } from '../texture/texture-file';
import { decodeToRGBA8 } from '../texture/decode';
import { errorImage } from '../texture/error-ramp';
import { finishBands, type BandPlan, type BandResult } from '../texture/encode-rows';
import { compareNormals, statsOf, TILT_BANDS, type ErrorStats, type TiltBand } from '../texture/normal-error';
import { decodeNormalLevel, encodeNormalMap, unpackNormals, type EncodeQuality, type NormalFormat, type NormalLayout } from '../texture/normal-formats';
import { decodeNormalsRGBA8, type NormalField } from '../texture/normal-map';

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
  const report = compareNormals(source, decodeNormalLevel(level.data, level.width, level.height, format));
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
  return format === 'bc5' || format === 'eac-rg11' ? 'xy-rg' : format === 'bc3' ? 'xy-ag' : 'xyz';
}

/** The source normals of a DDS file someone brings: level 0, decoded, in its format's convention. */
export function normalsFromDDS(bytes: Uint8Array): NormalField {
  const image = readTextureFile(bytes);
  const level = image.levels[0];
  // EAC keeps 11 bits; an RGBA8 copy would round them away.
  if (image.format === 'eac-rg11') return decodeNormalLevel(level.data, level.width, level.height, 'eac-rg');
  const rgba = decodeToRGBA8(image.format, level.width, level.height, level.data);
  return unpackNormals(rgba, level.width, level.height, layoutOfDDSFormat(image.format));
}

/**
 * The same analysis in bands of rows (src/texture/encode-rows.ts), for a pool of Workers that
 * never holds the whole level as floats: each Worker gets a band's RGBA8 rows, decodes them
 * (bandNormals), encodes them (encodeBand) and measures its own level-0 rows (measureBand); the
 * page joins the bands (finishBandAnalysis). The file is encodeNormalMap's, byte for byte; the
 * statistics are compareNormals' (the tilt bands' means summed in another order, so equal to
 * within rounding).
 */
export interface BandMeasure {
  band: number;
  /** Degrees per texel of the band's level-0 rows. */
  perTexel: Float32Array;
  tiltSums: number[];
  tiltCounts: number[];
}

/** A band's source normals from its RGBA8 rows (rows [y0, y1) of the image, width × rows × 4). */
export function bandNormals(rgbaRows: Uint8Array, width: number): Float32Array {
  return decodeNormalsRGBA8(rgbaRows, width, rgbaRows.length / (4 * width), 'rgb').normals;
}

/** Measures a band's level 0 against its source rows. */
export function measureBand(plan: BandPlan, result: BandResult, rows: Float32Array, format: NormalFormat): BandMeasure {
  const [y0, y1] = plan.bands[result.band];
  const field = { width: plan.width, height: y1 - y0, normals: rows };
  const report = compareNormals(field, decodeNormalLevel(result.levels[0], plan.width, y1 - y0, format));
  return {
    band: result.band,
    perTexel: report.perTexel,
    tiltSums: report.byTilt.map((t) => (t.texels > 0 ? t.mean * t.texels : 0)),
    tiltCounts: report.byTilt.map((t) => t.texels),
  };
}

/** Joins the bands' encodes and measures into the variant, as analyseVariant reports it. */
export function finishBandAnalysis(
  plan: BandPlan,
  results: readonly BandResult[],
  measures: readonly BandMeasure[],
  options: { format: NormalFormat; quality: EncodeQuality; encodeMs: number | null },
): VariantResult {
  const image = finishBands(plan, results, { format: options.format, quality: options.quality });
  const perTexel = new Float32Array(plan.width * plan.height);
  const sums = TILT_BANDS.map(() => 0), counts = TILT_BANDS.map(() => 0);
  for (const m of measures) {
    perTexel.set(m.perTexel, plan.bands[m.band][0] * plan.width);
    m.tiltSums.forEach((s, i) => { sums[i] += s; counts[i] += m.tiltCounts[i]; });
  }
  return {
    format: options.format,
    dds: writeTextureFile(image),
    stats: statsOf(perTexel),
    byTilt: TILT_BANDS.map(([from, to], i) => ({ from, to: Math.min(90, to), texels: counts[i], mean: sums[i] / counts[i] })),
    errorImage: errorImage(perTexel),
    encodeMs: options.encodeMs,
    quality: options.quality,
  };
}
