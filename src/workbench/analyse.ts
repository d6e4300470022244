/**
 * The workbench's unit of work, pure so it runs in a Worker and in Node alike: one normal map
 * in one format — encoded (or given as a DDS file), decoded as the GPU would, and measured
 * against the source.
 */
import { readTextureFile, writeTextureFile } from '../texture/texture-file';
import { decodeToRGBA8 } from '../texture/decode';
import { errorImage } from '../texture/error-ramp';
import { encodeBand, finishBands, type BandPlan, type BandResult } from '../texture/encode-rows';
import { compareNormals, TILT_BANDS, type ErrorStats, type TiltBand } from '../texture/normal-error';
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
 * never holds the whole level as floats: each band's rows go to a Worker as they came (RGBA8,
 * or normals), which decodes them (normalsOfRows), encodes them (encodeBand) and measures its
 * own level-0 rows (analyseBand); the map's Worker joins the bands (finishBandAnalysis). The
 * file is encodeNormalMap's, byte for byte, and so are the error picture and the statistics;
 * the tilt ranges' means are summed in another order, so equal to within rounding.
 */
export interface BandMeasure {
  band: number;
  /** Degrees per texel of the band's level-0 rows. */
  perTexel: Float32Array;
  /** The band's part of the error picture (made from perTexel when absent). */
  errorImage?: Uint8Array;
  tiltSums: number[];
  tiltCounts: number[];
}

/**
 * How a band's rows travel: the map's own texels (RGBA8, and how the map is read: `rgb` as an
 * image is, or a DDS file's layout), or unit normals (a built-in map, an EAC file).
 */
export type BandRows =
  | { kind: 'rgba'; layout: 'rgb' | NormalLayout; bytes: Uint8Array }
  | { kind: 'normals'; normals: Float32Array };

/** A band's source normals from its rows (width × rows), decoded per texel as the whole map is. */
export function normalsOfRows(rows: BandRows, width: number): Float32Array {
  if (rows.kind === 'normals') return rows.normals;
  const height = rows.bytes.length / (4 * width);
  return rows.layout === 'rgb' ? decodeNormalsRGBA8(rows.bytes, width, height, 'rgb').normals : unpackNormals(rows.bytes, width, height, rows.layout).normals;
}

/** A band's source normals from its RGBA8 rows (rows [y0, y1) of the image, width × rows × 4). */
export function bandNormals(rgbaRows: Uint8Array, width: number): Float32Array {
  return normalsOfRows({ kind: 'rgba', layout: 'rgb', bytes: rgbaRows }, width);
}

/** Measures a band's level 0 against its source rows. */
export function measureBand(plan: BandPlan, result: BandResult, rows: Float32Array, format: NormalFormat): BandMeasure {
  const [y0, y1] = plan.bands[result.band];
  const field = { width: plan.width, height: y1 - y0, normals: rows };
  const report = compareNormals(field, decodeNormalLevel(result.levels[0], plan.width, y1 - y0, format));
  return {
    band: result.band,
    perTexel: report.perTexel,
    errorImage: errorImage(report.perTexel),
    tiltSums: report.byTilt.map((t) => (t.texels > 0 ? t.mean * t.texels : 0)),
    tiltCounts: report.byTilt.map((t) => t.texels),
  };
}

/** One band's whole job in a helper Worker: decode its rows, encode them, measure level 0. */
export function analyseBand(
  plan: BandPlan,
  band: number,
  rows: BandRows,
  options: { format: NormalFormat; quality: EncodeQuality; onProgress?: (fraction: number) => void },
): { result: BandResult; measure: BandMeasure } {
  const normals = normalsOfRows(rows, plan.width);
  const result = encodeBand(plan, band, normals, options);
  return { result, measure: measureBand(plan, result, normals, options.format) };
}

/**
 * Mean, rms, p99 and max as statsOf (src/texture/normal-error.ts) gives them, with the p99 found
 * in place (a quickselect) instead of in a sorted copy: `values` is left reordered. For the
 * joined per-texel errors of a whole map, whose copy would be as large as the map's RGBA8.
 */
export function statsInPlace(values: Float32Array): ErrorStats {
  const n = values.length;
  if (n === 0) return { mean: NaN, rms: NaN, p99: NaN, max: NaN, texels: 0 };
  let sum = 0, squares = 0, max = 0;
  for (let i = 0; i < n; i++) {
    sum += values[i];
    squares += values[i] * values[i];
    if (values[i] > max) max = values[i];
  }
  // A sorted Float32Array puts NaN last: move them there, then select among the rest.
  let numbers = n;
  for (let i = n - 1; i >= 0; i--) {
    if (values[i] !== values[i]) { numbers--; values[i] = values[numbers]; values[numbers] = NaN; }
  }
  const rank = Math.min(n - 1, Math.ceil(0.99 * n) - 1);
  return { mean: sum / n, rms: Math.sqrt(squares / n), p99: rank < numbers ? selectInPlace(values, numbers, rank) : NaN, max, texels: n };
}

/** The value of rank `rank` among values[0..count) (Hoare's selection, middle pivot). */
function selectInPlace(values: Float32Array, count: number, rank: number): number {
  let lo = 0, hi = count - 1;
  while (hi > lo) {
    const pivot = values[(lo + hi) >> 1];
    let i = lo, j = hi;
    while (i <= j) {
      while (values[i] < pivot) i++;
      while (values[j] > pivot) j--;
      if (i <= j) { const v = values[i]; values[i] = values[j]; values[j] = v; i++; j--; }
    }
    if (rank <= j) hi = j;
    else if (rank >= i) lo = i;
    else return values[rank];
  }
  return values[rank];
}

/**
 * Joins the bands' encodes and measures into the variant, as analyseVariant reports it. The
 * bands' error pictures are laid end to end; the per-texel errors are joined for the
 * statistics and then reordered (statsInPlace).
 */
export function finishBandAnalysis(
  plan: BandPlan,
  results: readonly BandResult[],
  measures: readonly BandMeasure[],
  options: { format: NormalFormat; quality: EncodeQuality; encodeMs: number | null; probe?: () => void },
): VariantResult {
  const image = finishBands(plan, results, { format: options.format, quality: options.quality });
  const dds = writeTextureFile(image);
  options.probe?.(); // the bands' bytes, the levels joined and the file: the peak of the join
  const perTexel = new Float32Array(plan.width * plan.height);
  const picture = new Uint8Array(plan.width * plan.height * 4);
  const sums = TILT_BANDS.map(() => 0), counts = TILT_BANDS.map(() => 0);
  for (const m of [...measures].sort((a, b) => a.band - b.band)) {
    const offset = plan.bands[m.band][0] * plan.width;
    perTexel.set(m.perTexel, offset);
    picture.set(m.errorImage ?? errorImage(m.perTexel), 4 * offset);
    m.tiltSums.forEach((s, i) => { sums[i] += s; counts[i] += m.tiltCounts[i]; });
  }
  options.probe?.();
  return {
    format: options.format,
    dds,
    stats: statsInPlace(perTexel),
    byTilt: TILT_BANDS.map(([from, to], i) => ({ from, to: Math.min(90, to), texels: counts[i], mean: sums[i] / counts[i] })),
    errorImage: picture,
    encodeMs: options.encodeMs,
    quality: options.quality,
  };
}
