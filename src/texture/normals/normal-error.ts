/**
 * How wrong a decoded normal map is: per texel, the angle between the normal the shader would
 * get and the source normal, and the statistics of those angles.
 */
import type { NormalField } from './normal-map';

export interface ErrorStats {
  /** Degrees. */
  mean: number;
  rms: number;
  p99: number;
  max: number;
  texels: number;
}

export interface TiltBand {
  /** Tilt of the source normal from the surface normal, degrees: [from, to). */
  from: number;
  to: number;
  texels: number;
  /** Mean angular error in the band, degrees (NaN when the band is empty). */
  mean: number;
}

export interface NormalErrorReport {
  stats: ErrorStats;
  /** The error per tilt range: Z-stripping wins on gentle slopes and loses near grazing. */
  byTilt: TiltBand[];
  /** Degrees per texel, rows as in the field. */
  perTexel: Float32Array;
}

export const TILT_BANDS: ReadonlyArray<readonly [number, number]> = [
  [0, 15],
  [15, 30],
  [30, 45],
  [45, 60],
  [60, 90.0001],
];

const DEG = 180 / Math.PI;

/** Angle in degrees between unit vectors, accurate also for tiny angles (atan2 of |a×b| and a·b). */
export function angleBetween(ax: number, ay: number, az: number, bx: number, by: number, bz: number): number {
  const cx = ay * bz - az * by,
    cy = az * bx - ax * bz,
    cz = ax * by - ay * bx;
  return Math.atan2(Math.hypot(cx, cy, cz), ax * bx + ay * by + az * bz) * DEG;
}

export function statsOf(values: Float32Array): ErrorStats {
  const n = values.length;
  if (n === 0) return { mean: NaN, rms: NaN, p99: NaN, max: NaN, texels: 0 };
  let sum = 0,
    squares = 0,
    max = 0;
  for (let i = 0; i < n; i++) {
    sum += values[i];
    squares += values[i] * values[i];
    if (values[i] > max) max = values[i];
  }
  const sorted = Float32Array.from(values).sort();
  const p99 = sorted[Math.min(n - 1, Math.ceil(0.99 * n) - 1)];
  return { mean: sum / n, rms: Math.sqrt(squares / n), p99, max, texels: n };
}

export function compareNormals(source: NormalField, decoded: NormalField): NormalErrorReport {
  if (source.width !== decoded.width || source.height !== decoded.height) {
    throw new RangeError(`Cannot compare a ${source.width}×${source.height} map with a ${decoded.width}×${decoded.height} one.`);
  }
  const n = source.width * source.height;
  const s = source.normals,
    d = decoded.normals;
  const perTexel = new Float32Array(n);
  const bandSums = TILT_BANDS.map(() => 0);
  const bandCounts = TILT_BANDS.map(() => 0);
  for (let i = 0; i < n; i++) {
    const error = angleBetween(s[3 * i], s[3 * i + 1], s[3 * i + 2], d[3 * i], d[3 * i + 1], d[3 * i + 2]);
    perTexel[i] = error;
    const tilt = angleBetween(s[3 * i], s[3 * i + 1], s[3 * i + 2], 0, 0, 1);
    const band = TILT_BANDS.findIndex(([from, to]) => tilt >= from && tilt < to);
    if (band >= 0) {
      bandSums[band] += error;
      bandCounts[band]++;
    }
  }
  return {
    stats: statsOf(perTexel),
    byTilt: TILT_BANDS.map(([from, to], i) => ({ from, to: Math.min(90, to), texels: bandCounts[i], mean: bandSums[i] / bandCounts[i] })),
    perTexel,
  };
}
