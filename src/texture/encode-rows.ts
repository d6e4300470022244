/**
 * An encode split into bands of rows, so that it can be spread over Workers (or worker_threads)
 * and streamed: a band is a run of level-0 rows; it makes its own part of every mip level it
 * covers whole, and hands the rest of the chain on as a few rows of normals.
 *
 * Why this is exact: level k+1 row y is the average of level k rows 2y and 2y+1 (see
 * downsampleNormals; rows past the end are clamped, which happens only on a level of height 1),
 * so it depends on level-0 rows [y·2ᵏ⁺¹, (y+1)·2ᵏ⁺¹) alone. A band of H = 4·2ᴷ rows therefore
 * holds whole block rows of levels 0..K (H/2ᵏ rows each, a multiple of 4), and two rows of level
 * K+1. Every 4×4 block is encoded on its own, and a band's block rows are contiguous in a level's
 * bytes, so the bands' bytes laid end to end are the level's bytes, bit for bit. The levels past
 * K (at most 1/4ᴷ⁺¹ of the texels) are made from the bands' rows of level K+1 in one place.
 *
 * Memory: a band needs its own rows of normals (and their mips), not the image's.
 */
import type { BC1Objective } from './codecs/bc1/bc1-encoder';
import type { DDSImage } from './containers/dds';
import { EncodeCancelled } from './encode-cancelled';
import { encodeNormalLevel, NORMAL_FORMATS, type EncodeQuality, type NormalFormat } from './normal-codec';
import { normalMipChain, type NormalField } from './normals/normal-map';

export interface BandPlan {
  width: number;
  height: number;
  /** Size of every level of the chain, level 0 first. */
  levels: ReadonlyArray<{ width: number; height: number }>;
  /** Level-0 rows per band, 4·2ᴷ. */
  bandRows: number;
  /** The deepest level the bands make themselves (K, or the last level if that is less). */
  bandLevels: number;
  /** [first, end) level-0 rows of each band. */
  bands: ReadonlyArray<readonly [number, number]>;
}

/**
 * Plans the bands of an encode. `bandRows` (rounded up to 4·2ᴷ) trades memory per band against
 * the share of the chain left to one thread; 64 rows leave 1/1024 of the texels.
 */
export function planBands(width: number, height: number, options: { mips?: boolean; bandRows?: number } = {}): BandPlan {
  if (!(width >= 1 && height >= 1 && Number.isInteger(width) && Number.isInteger(height))) {
    throw new RangeError(`planBands: a ${width}×${height} image has no bands.`);
  }
  const levels = [{ width, height }];
  if (options.mips !== false) {
    while (levels[levels.length - 1].width > 1 || levels[levels.length - 1].height > 1) {
      const last = levels[levels.length - 1];
      levels.push({ width: Math.max(1, last.width >> 1), height: Math.max(1, last.height >> 1) });
    }
  }
  let k = 0;
  while (4 << k < (options.bandRows ?? 64)) k++;
  const bandRows = 4 << k;
  const bands: Array<readonly [number, number]> = [];
  for (let y = 0; y < height; y += bandRows) bands.push([y, Math.min(height, y + bandRows)]);
  return { width, height, levels, bandRows, bandLevels: Math.min(k, levels.length - 1), bands };
}

/** What one band makes: its bytes of levels 0..bandLevels, and its rows of the next level. */
export interface BandResult {
  band: number;
  levels: Uint8Array[];
  /** Its rows of level bandLevels + 1 (normals), when the chain goes on; else empty. */
  next: Float32Array;
}

export interface BandEncodeOptions {
  format: NormalFormat;
  quality?: EncodeQuality;
  objective?: BC1Objective;
  /** Hears the fraction of this band done. */
  onProgress?: (fraction: number) => void;
}

/** Global rows [first, end) of level k that band `b` covers. */
function bandRowsOf(plan: BandPlan, b: number, k: number): [number, number] {
  const [y0, y1] = plan.bands[b];
  const h = plan.levels[k].height;
  if (plan.bands.length === 1) return [0, h];
  return [Math.min(h, y0 >> k), Math.min(h, y1 === plan.height ? h : y1 >> k)];
}

/**
 * The next level's rows [first, end) from a level's rows starting at global row `from`: the
 * arithmetic of downsampleNormals exactly, on a band.
 */
function downsampleRows(level: NormalField, from: number, levelHeight: number, width: number, first: number, end: number): NormalField {
  const src = level.normals,
    sw = level.width;
  const out = new Float32Array(width * (end - first) * 3);
  for (let y = first; y < end; y++) {
    for (let x = 0; x < width; x++) {
      let sx = 0,
        sy = 0,
        sz = 0;
      for (let dy = 0; dy < 2; dy++) {
        const py = Math.min(2 * y + dy, levelHeight - 1) - from;
        for (let dx = 0; dx < 2; dx++) {
          const px = Math.min(2 * x + dx, sw - 1);
          const i = 3 * (py * sw + px);
          sx += src[i];
          sy += src[i + 1];
          sz += src[i + 2];
        }
      }
      const length = Math.hypot(sx, sy, sz);
      const o = 3 * ((y - first) * width + x);
      if (length > 1e-12) {
        out[o] = sx / length;
        out[o + 1] = sy / length;
        out[o + 2] = sz / length;
      } else {
        out[o + 2] = 1;
      }
    }
  }
  return { width, height: end - first, normals: out };
}

/**
 * Encodes band `b`, given its level-0 rows as normals (plan.width × rows × 3, from row
 * plan.bands[b][0]). Pure: a Worker can run it on the rows it was sent.
 */
export function encodeBand(plan: BandPlan, b: number, rows: Float32Array, options: BandEncodeOptions): BandResult {
  const [y0, y1] = plan.bands[b];
  if (rows.length !== plan.width * (y1 - y0) * 3) {
    throw new RangeError(`encodeBand: band ${b} has ${y1 - y0} rows of ${plan.width}; got ${rows.length / 3} normals.`);
  }
  const quality = options.quality ?? 'high';
  let level: NormalField = { width: plan.width, height: y1 - y0, normals: rows };
  const levels: Uint8Array[] = [];
  // Level k holds about 4⁻ᵏ of the band's texels: progress by texels.
  const weights = Array.from({ length: plan.bandLevels + 1 }, (_, k) => 4 ** -k);
  const total = weights.reduce((s, w) => s + w, 0);
  let done = 0;
  for (let k = 0; k <= plan.bandLevels; k++) {
    // The last band can hold no row of a level (a band of one row has none of the next).
    levels.push(
      level.height === 0
        ? new Uint8Array(0)
        : encodeNormalLevel(
            level,
            options.format,
            quality,
            (f) => options.onProgress?.((done + f * weights[k]) / total),
            options.objective,
          ),
    );
    done += weights[k];
    if (k < plan.levels.length - 1) {
      const [from] = bandRowsOf(plan, b, k);
      const [first, end] = bandRowsOf(plan, b, k + 1);
      level = downsampleRows(level, from, plan.levels[k].height, plan.levels[k + 1].width, first, end);
    }
  }
  const next = plan.bandLevels < plan.levels.length - 1 ? level.normals : new Float32Array(0);
  options.onProgress?.(1);
  return { band: b, levels, next };
}

/**
 * Joins the bands (in any order) into the whole DDS image, encoding the levels past the bands'
 * from their rows; the bytes are those of encodeNormalMap on one thread.
 */
export function finishBands(plan: BandPlan, results: readonly BandResult[], options: BandEncodeOptions): DDSImage {
  const byBand = [...results].sort((a, b) => a.band - b.band);
  if (byBand.length !== plan.bands.length || byBand.some((r, i) => r.band !== i)) {
    throw new RangeError(`finishBands: ${plan.bands.length} bands planned, ${results.length} given.`);
  }
  const quality = options.quality ?? 'high';
  const levels: DDSImage['levels'] = [];
  for (let k = 0; k <= plan.bandLevels; k++) {
    const parts = byBand.map((r) => r.levels[k]);
    const data = new Uint8Array(parts.reduce((s, p) => s + p.length, 0));
    let offset = 0;
    for (const part of parts) {
      data.set(part, offset);
      offset += part.length;
    }
    levels.push({ ...plan.levels[k], data });
  }
  if (plan.bandLevels < plan.levels.length - 1) {
    const size = plan.levels[plan.bandLevels + 1];
    const normals = new Float32Array(size.width * size.height * 3);
    let offset = 0;
    for (const r of byBand) {
      normals.set(r.next, offset);
      offset += r.next.length;
    }
    const rest = normalMipChain({ width: size.width, height: size.height, normals });
    for (const level of rest)
      levels.push({
        width: level.width,
        height: level.height,
        data: encodeNormalLevel(level, options.format, quality, undefined, options.objective),
      });
  }
  return { format: NORMAL_FORMATS[options.format].texture, width: plan.width, height: plan.height, levels, srgb: false };
}

/** A source of level-0 normals by rows, so that no one holds the whole level as floats. */
export interface NormalRows {
  width: number;
  height: number;
  /** Rows [first, end) as unit normals, width × rows × 3. */
  read(first: number, end: number): Float32Array;
}

/** Rows of a normal field (views, no copy). */
export function rowsOfField(field: NormalField): NormalRows {
  return {
    width: field.width,
    height: field.height,
    read: (first, end) => field.normals.subarray(3 * field.width * first, 3 * field.width * end),
  };
}

/**
 * The whole encode on this thread, band after band: the same bytes as encodeNormalMap, holding
 * one band of normals at a time. `onProgress` returning false stops it (EncodeCancelled).
 */
export function encodeBands(
  source: NormalRows,
  options: BandEncodeOptions & { mips?: boolean; bandRows?: number; shouldStop?: () => boolean },
): DDSImage {
  const plan = planBands(source.width, source.height, options);
  const results: BandResult[] = [];
  for (let b = 0; b < plan.bands.length; b++) {
    const [y0, y1] = plan.bands[b];
    results.push(
      encodeBand(plan, b, source.read(y0, y1), {
        ...options,
        onProgress: (f) => options.onProgress?.((y0 + f * (y1 - y0)) / plan.height),
      }),
    );
    if (options.shouldStop?.()) throw new EncodeCancelled('Encoding was cancelled.');
  }
  return finishBands(plan, results, options);
}
