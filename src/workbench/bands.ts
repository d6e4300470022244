/**
 * The workbench's analysis (analyse.ts) in bands of rows (src/texture/encode-rows.ts), for a pool
 * of Workers none of which holds the whole level as floats: each band's rows go to a helper as
 * the map came (RGBA8, or normals), which decodes them (normalsOfRows), encodes them
 * (encodeBand) and measures its own level-0 rows (analyseBand); the map's Worker folds each band
 * into the variant as it arrives (BandJoin) and keeps only what the variant is made of: the
 * bands' bytes, the error picture, and the errors' sums and largest values.
 *
 * The file and the error picture are analyseVariant's, byte for byte. The statistics are its
 * too, with sums taken band by band and then added in band order, so the mean, the RMS and the
 * tilt ranges' means are equal to within rounding (and the same whatever the number of
 * helpers); the max and the 99th percentile are exact.
 */
import type { BandPlan, BandResult } from '../texture/encode-rows';
import { encodeBand, finishBands } from '../texture/encode-rows';
import { errorImage } from '../texture/normals/error-ramp';
import { compareNormals, TILT_BANDS, type ErrorStats } from '../texture/normals/normal-error';
import { decodeNormalLevel, unpackNormals, type EncodeQuality, type NormalFormat, type NormalLayout } from '../texture/normal-codec';
import { decodeNormalsRGBA8 } from '../texture/normals/normal-map';
import { writeTextureFile } from '../texture/containers/texture-file';
import type { VariantResult } from './analyse';

/**
 * How a band's rows travel: the map's own texels (RGBA8, and how the map is read: `rgb` as an
 * image is, or a DDS file's layout), or unit normals (a built-in map, an EAC file).
 */
export type BandRows = { kind: 'rgba'; layout: 'rgb' | NormalLayout; bytes: Uint8Array } | { kind: 'normals'; normals: Float32Array };

/** A band's source normals from its rows (width × rows), decoded per texel as the whole map is. */
export function normalsOfRows(rows: BandRows, width: number): Float32Array {
  if (rows.kind === 'normals') return rows.normals;
  const height = rows.bytes.length / (4 * width);
  return rows.layout === 'rgb'
    ? decodeNormalsRGBA8(rows.bytes, width, height, 'rgb').normals
    : unpackNormals(rows.bytes, width, height, rows.layout).normals;
}

/** A band's source normals from its RGBA8 rows (rows [y0, y1) of an image, width × rows × 4). */
export function bandNormals(rgbaRows: Uint8Array, width: number): Float32Array {
  return normalsOfRows({ kind: 'rgba', layout: 'rgb', bytes: rgbaRows }, width);
}

export interface BandMeasure {
  band: number;
  /** Degrees per texel of the band's level-0 rows. */
  perTexel: Float32Array;
  /** The band's part of the error picture (made from perTexel when absent). */
  errorImage?: Uint8Array;
  tiltSums: number[];
  tiltCounts: number[];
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

/** The value of rank `rank` (ascending) among values[0..count), which are left reordered (Hoare's selection). */
function selectInPlace(values: Float32Array, count: number, rank: number): number {
  let lo = 0,
    hi = count - 1;
  while (hi > lo) {
    const pivot = values[(lo + hi) >> 1];
    let i = lo,
      j = hi;
    while (i <= j) {
      while (values[i] < pivot) i++;
      while (values[j] > pivot) j--;
      if (i <= j) {
        const v = values[i];
        values[i] = values[j];
        values[j] = v;
        i++;
        j--;
      }
    }
    if (rank <= j) hi = j;
    else if (rank >= i) lo = i;
    else return values[rank];
  }
  return values[rank];
}

/**
 * The errors of a whole level, fed band by band, as statsOf (src/texture/normals/normal-error.ts)
 * reports them, holding only the largest 1 % (and a little more) instead of every texel: the
 * 99th percentile of n values is the smallest of their n − k largest, k = ⌈0.99·n⌉ − 1 (the
 * rank statsOf reads in the sorted copy). NaN sorts last there, so it counts as the largest.
 */
export class ErrorTally {
  private readonly keep: number;
  private readonly largest: Float32Array;
  private held = 0;
  /** Values at or below this are not among the largest `keep` of those seen. */
  private floor = -Infinity;
  private nans = 0;
  private readonly parts: Array<{ sum: number; squares: number; max: number } | undefined>;

  constructor(
    readonly texels: number,
    bands: number,
  ) {
    this.keep = texels - Math.min(texels - 1, Math.ceil(0.99 * texels) - 1);
    this.largest = new Float32Array(2 * this.keep);
    this.parts = new Array<undefined>(bands).fill(undefined);
  }

  /** Band `band`'s errors, in any order of bands. */
  add(band: number, values: Float32Array): void {
    let sum = 0,
      squares = 0,
      max = 0;
    for (let i = 0; i < values.length; i++) {
      const v = values[i];
      sum += v;
      squares += v * v;
      if (v > max) max = v;
      if (v !== v) this.nans++;
      const key = v !== v ? Infinity : v;
      if (key <= this.floor) continue;
      if (this.held === this.largest.length) this.compact();
      if (key > this.floor) this.largest[this.held++] = key;
    }
    this.parts[band] = { sum, squares, max };
  }

  /** Keeps the largest `keep` values held, and raises the floor to the smallest of them. */
  private compact(): void {
    const values = this.largest,
      keep = this.keep;
    const threshold = selectInPlace(values, this.held, this.held - keep);
    let n = 0;
    for (let i = 0; i < this.held; i++) if (values[i] > threshold) values[n++] = values[i];
    while (n < keep) values[n++] = threshold; // ties at the threshold, as many as needed
    this.held = keep;
    this.floor = threshold;
  }

  stats(): ErrorStats {
    const n = this.texels;
    if (n === 0) return { mean: NaN, rms: NaN, p99: NaN, max: NaN, texels: 0 };
    let sum = 0,
      squares = 0,
      max = 0;
    for (const part of this.parts) {
      if (!part) throw new RangeError('ErrorTally: a band is missing.');
      sum += part.sum;
      squares += part.squares;
      if (part.max > max) max = part.max;
    }
    const p99 = this.nans >= this.keep ? NaN : selectInPlace(this.largest, this.held, this.held - this.keep);
    return { mean: sum / n, rms: Math.sqrt(squares / n), p99, max, texels: n };
  }
}

/**
 * A variant made of bands as they arrive, in any order: their bytes (the file is made once all
 * are in), their part of the error picture (laid in place at once) and their errors (tallied).
 */
export class BandJoin {
  private readonly results: BandResult[] = [];
  private readonly picture: Uint8Array;
  private readonly tally: ErrorTally;
  private readonly tilts: Array<{ sums: number[]; counts: number[] } | undefined>;

  constructor(
    private readonly plan: BandPlan,
    private readonly options: { format: NormalFormat; quality: EncodeQuality },
  ) {
    this.picture = new Uint8Array(plan.width * plan.height * 4);
    this.tally = new ErrorTally(plan.width * plan.height, plan.bands.length);
    this.tilts = new Array<undefined>(plan.bands.length).fill(undefined);
  }

  add(result: BandResult, measure: BandMeasure): void {
    this.results.push(result);
    this.picture.set(measure.errorImage ?? errorImage(measure.perTexel), 4 * this.plan.bands[measure.band][0] * this.plan.width);
    this.tally.add(measure.band, measure.perTexel);
    this.tilts[measure.band] = { sums: measure.tiltSums, counts: measure.tiltCounts };
  }

  /** The variant; `probe` hears where memory peaks (the bands' bytes, joined, and the file). */
  finish(encodeMs: number | null, probe?: () => void): VariantResult {
    const image = finishBands(this.plan, this.results, this.options);
    this.results.length = 0; // the bands' own bytes: the levels hold them joined now
    const dds = writeTextureFile(image);
    probe?.();
    const sums = TILT_BANDS.map(() => 0),
      counts = TILT_BANDS.map(() => 0);
    for (const tilt of this.tilts) {
      if (!tilt) throw new RangeError('BandJoin: a band is missing.');
      tilt.sums.forEach((s, i) => {
        sums[i] += s;
        counts[i] += tilt.counts[i];
      });
    }
    return {
      format: this.options.format,
      dds,
      stats: this.tally.stats(),
      byTilt: TILT_BANDS.map(([from, to], i) => ({ from, to: Math.min(90, to), texels: counts[i], mean: sums[i] / counts[i] })),
      errorImage: this.picture,
      encodeMs,
      quality: this.options.quality,
    };
  }
}

/** Joins the bands' encodes and measures (in any order) into the variant, as analyseVariant reports it. */
export function finishBandAnalysis(
  plan: BandPlan,
  results: readonly BandResult[],
  measures: readonly BandMeasure[],
  options: { format: NormalFormat; quality: EncodeQuality; encodeMs: number | null },
): VariantResult {
  const join = new BandJoin(plan, options);
  const byBand = new Map(measures.map((m) => [m.band, m]));
  for (const result of results) join.add(result, byBand.get(result.band)!);
  return join.finish(options.encodeMs);
}
