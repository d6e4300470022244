/**
 * The built-in maps' figures, shipped with the site so the page shows them without encoding
 * anything: per format, what src/workbench/analyse.ts's `analyseVariant` measures (the error
 * statistics, the error by tilt and the error picture, here the name of its PNG), at the
 * shipped effort. `encodeMs` is null: a time measured at build time, on another machine, would
 * mislead; the page measures it when asked.
 *
 * `figuresToJSON` writes the file (`npm run assets`); `readFigures` reads it back from whatever
 * JSON.parse gave, trusting nothing: every field is checked, and anything amiss is a
 * FiguresError that says where. JSON has no NaN: a tilt band with no texels has the mean null in
 * the file and NaN once read, as compareNormals gives it.
 */
import type { ErrorStats, TiltBand } from '../texture/normals/normal-error';
import { TILT_BANDS } from '../texture/normals/normal-error';
import { NORMAL_FORMAT_NAMES, type EncodeQuality, type NormalFormat } from '../texture/normal-formats/registry';
import { BUILT_IN_MAP_IDS, type BuiltInMapId } from './manifest';

export const FIGURES_KIND = 'normal-map-lab/figures';
export const FIGURES_VERSION = 1;

/** One format's shipped measurement: a VariantResult without the DDS bytes and the timing. */
export interface ShippedVariant {
  format: NormalFormat;
  quality: EncodeQuality;
  stats: ErrorStats;
  byTilt: TiltBand[];
  /** File name (under assets/) of level 0's error picture, RGBA PNG, rows top first. */
  errorImage: string;
  encodeMs: null;
}

export interface MapFigures {
  map: BuiltInMapId;
  width: number;
  height: number;
  quality: EncodeQuality;
  /** The error ramp's top, degrees, that the pictures were drawn with (src/texture/normals/error-ramp.ts). */
  errorRampTopDegrees: number;
  /** Formats the file measures (a file made before a format existed lacks it). */
  variants: Partial<Record<NormalFormat, ShippedVariant>>;
}

export class FiguresError extends Error {
  override readonly name = 'FiguresError';
  constructor(
    readonly path: string,
    problem: string,
  ) {
    super(`The figures file is not valid: ${path} ${problem}.`);
  }
}

/** The file's text: two-space indented JSON, keys in a fixed order, so it is reproducible. */
export function figuresToJSON(figures: MapFigures): string {
  const formats: Record<string, unknown> = {};
  for (const format of NORMAL_FORMAT_NAMES) {
    const v = figures.variants[format];
    if (!v) continue;
    formats[format] = {
      quality: v.quality,
      stats: { mean: v.stats.mean, rms: v.stats.rms, p99: v.stats.p99, max: v.stats.max, texels: v.stats.texels },
      byTilt: v.byTilt.map((b) => ({ from: b.from, to: b.to, texels: b.texels, mean: b.texels > 0 ? b.mean : null })),
      errorImage: v.errorImage,
      encodeMs: null,
    };
  }
  const file = {
    kind: FIGURES_KIND,
    version: FIGURES_VERSION,
    map: figures.map,
    width: figures.width,
    height: figures.height,
    quality: figures.quality,
    errorRampTopDegrees: figures.errorRampTopDegrees,
    formats,
  };
  return `${JSON.stringify(file, null, 2)}\n`;
}

const isRecord = (value: unknown): value is Record<string, unknown> => typeof value === 'object' && value !== null && !Array.isArray(value);

function record(value: unknown, path: string): Record<string, unknown> {
  if (!isRecord(value)) throw new FiguresError(path, 'should be an object');
  return value;
}

function finite(value: unknown, path: string, min = -Infinity): number {
  if (typeof value !== 'number' || !Number.isFinite(value) || value < min) {
    throw new FiguresError(path, min > -Infinity ? `should be a finite number ≥ ${min}` : 'should be a finite number');
  }
  return value;
}

function count(value: unknown, path: string, max = Number.MAX_SAFE_INTEGER): number {
  if (typeof value !== 'number' || !Number.isInteger(value) || value < 0 || value > max) {
    throw new FiguresError(path, `should be a whole number from 0 to ${max}`);
  }
  return value;
}

function oneOf<T extends string>(value: unknown, allowed: readonly T[], path: string): T {
  if (typeof value !== 'string' || !(allowed as readonly string[]).includes(value)) {
    throw new FiguresError(path, `should be one of ${allowed.join(', ')}`);
  }
  return value as T;
}

const QUALITIES: readonly EncodeQuality[] = ['fast', 'high'];
/** A plain file name under assets/: nothing the page could be led elsewhere with. */
const PNG_NAME = /^[a-z0-9][a-z0-9-]*\.png$/;

function readStats(value: unknown, path: string, texels: number): ErrorStats {
  const s = record(value, path);
  const stats = {
    mean: finite(s.mean, `${path}.mean`, 0),
    rms: finite(s.rms, `${path}.rms`, 0),
    p99: finite(s.p99, `${path}.p99`, 0),
    max: finite(s.max, `${path}.max`, 0),
    texels: count(s.texels, `${path}.texels`),
  };
  if (stats.texels !== texels) throw new FiguresError(`${path}.texels`, `should be width × height = ${texels}`);
  // Ordering every set of non-negative angles obeys (mean ≤ rms by Cauchy–Schwarz); a small slack for rounding.
  const slack = 1e-9 * Math.max(1, stats.max);
  if (stats.mean > stats.rms + slack || stats.rms > stats.max + slack || stats.p99 > stats.max + slack) {
    throw new FiguresError(path, 'should have mean ≤ rms ≤ max and p99 ≤ max');
  }
  return stats;
}

function readBands(value: unknown, path: string, texels: number): TiltBand[] {
  if (!Array.isArray(value) || value.length !== TILT_BANDS.length) {
    throw new FiguresError(path, `should be a list of ${TILT_BANDS.length} tilt bands`);
  }
  let total = 0;
  const bands = value.map((item, i): TiltBand => {
    const at = `${path}[${i}]`;
    const b = record(item, at);
    const [from, to] = [TILT_BANDS[i][0], Math.min(90, TILT_BANDS[i][1])];
    if (b.from !== from || b.to !== to) throw new FiguresError(at, `should be the band from ${from}° to ${to}°`);
    const bandTexels = count(b.texels, `${at}.texels`, texels);
    total += bandTexels;
    if (bandTexels === 0) {
      if (b.mean !== null) throw new FiguresError(`${at}.mean`, 'should be null for a band with no texels');
      return { from, to, texels: 0, mean: NaN };
    }
    return { from, to, texels: bandTexels, mean: finite(b.mean, `${at}.mean`, 0) };
  });
  if (total > texels) throw new FiguresError(path, `should hold at most the map's ${texels} texels, not ${total}`);
  return bands;
}

function readVariant(value: unknown, format: NormalFormat, path: string, texels: number): ShippedVariant {
  const v = record(value, path);
  if (v.encodeMs !== null) throw new FiguresError(`${path}.encodeMs`, 'should be null (a time is measured by the page)');
  if (typeof v.errorImage !== 'string' || !PNG_NAME.test(v.errorImage)) {
    throw new FiguresError(`${path}.errorImage`, 'should be a plain .png file name');
  }
  return {
    format,
    quality: oneOf(v.quality, QUALITIES, `${path}.quality`),
    stats: readStats(v.stats, `${path}.stats`, texels),
    byTilt: readBands(v.byTilt, `${path}.byTilt`, texels),
    errorImage: v.errorImage,
    encodeMs: null,
  };
}

/**
 * A parsed figures file (JSON.parse's result, of any shape) to typed figures, or a FiguresError.
 * `expected.map`: the map the file should be of (a file swapped for another map's is an error).
 */
export function readFigures(value: unknown, expected: { map?: BuiltInMapId } = {}): MapFigures {
  const file = record(value, 'the file');
  if (file.kind !== FIGURES_KIND) throw new FiguresError('kind', `should be "${FIGURES_KIND}"`);
  if (file.version !== FIGURES_VERSION) throw new FiguresError('version', `should be ${FIGURES_VERSION}`);
  const map = oneOf(file.map, BUILT_IN_MAP_IDS, 'map');
  if (expected.map && map !== expected.map) throw new FiguresError('map', `should be "${expected.map}", not "${map}"`);
  const width = count(file.width, 'width', 16384);
  const height = count(file.height, 'height', 16384);
  if (width === 0 || height === 0) throw new FiguresError('width', 'and height should not be 0');
  const quality = oneOf(file.quality, QUALITIES, 'quality');
  const errorRampTopDegrees = finite(file.errorRampTopDegrees, 'errorRampTopDegrees', Number.MIN_VALUE);
  const formats = record(file.formats, 'formats');
  const variants: Partial<Record<NormalFormat, ShippedVariant>> = {};
  for (const [key, entry] of Object.entries(formats)) {
    const format = oneOf(key, NORMAL_FORMAT_NAMES, `formats.${key}: the format`);
    const variant = readVariant(entry, format, `formats.${key}`, width * height);
    if (variant.quality !== quality) throw new FiguresError(`formats.${key}.quality`, `should be the file's quality, ${quality}`);
    variants[format] = variant;
  }
  return { map, width, height, quality, errorRampTopDegrees, variants };
}
