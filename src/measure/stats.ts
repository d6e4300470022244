/**
 * The statistics of a timing run, pure: a seeded random order for each repeat, medians, and
 * the bootstrap interval of a time ratio.
 *
 * Why these: timings on a shared machine have outliers (another process takes a core for a
 * moment), so each figure is a median; and drift (clocks, caches, other load) falls on every
 * variant alike when each repeat times them all in a fresh random order and each ratio is taken
 * within one repeat (paired) before the median over repeats. The 95 % interval comes from the
 * percentile bootstrap over repeats (Efron & Tibshirani, *An Introduction to the Bootstrap*,
 * 1993, ch. 13): resample the repeats with replacement, take the median ratio of each resample,
 * and read the 2.5th and 97.5th percentiles of those medians.
 */

/** A figure with its 95 % interval. */
export interface Interval {
  value: number;
  low: number;
  high: number;
}

/** mulberry32: a small seeded generator (uniform in [0, 1)), so a run's resamples can be made again. */
export function seededRandom(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let z = state;
    z = Math.imul(z ^ (z >>> 15), z | 1);
    z ^= z + Math.imul(z ^ (z >>> 7), z | 61);
    return ((z ^ (z >>> 14)) >>> 0) / 4294967296;
  };
}

/** A new array in random order (Fisher–Yates). */
export function shuffled<T>(items: readonly T[], random: () => number): T[] {
  const out = [...items];
  for (let i = out.length - 1; i > 0; i--) {
    const j = Math.floor(random() * (i + 1));
    [out[i], out[j]] = [out[j], out[i]];
  }
  return out;
}

export function median(values: readonly number[]): number {
  if (!values.length) return NaN;
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
}

/** The p-quantile (0…1) of sorted values, interpolated between neighbours. */
export function quantile(sorted: readonly number[], p: number): number {
  if (!sorted.length) return NaN;
  const at = p * (sorted.length - 1);
  const below = Math.floor(at);
  const above = Math.min(sorted.length - 1, below + 1);
  return sorted[below] + (sorted[above] - sorted[below]) * (at - below);
}

export interface BootstrapOptions {
  resamples?: number;
  seed?: number;
}

/**
 * The median of `values` with its 95 % percentile-bootstrap interval over the values (each a
 * repeat). Null when there is nothing to resample.
 */
export function bootstrapMedian(values: readonly number[], options: BootstrapOptions = {}): Interval | null {
  if (!values.length || values.some((v) => !Number.isFinite(v))) return null;
  const random = seededRandom(options.seed ?? 1);
  const resamples = options.resamples ?? 2000;
  const medians = new Array<number>(resamples);
  const pick = new Array<number>(values.length);
  for (let b = 0; b < resamples; b++) {
    for (let i = 0; i < values.length; i++) pick[i] = values[Math.floor(random() * values.length)];
    medians[b] = median(pick);
  }
  medians.sort((a, b) => a - b);
  return { value: median(values), low: quantile(medians, 0.025), high: quantile(medians, 0.975) };
}

/**
 * The time of `sample` against `reference`, repeat by repeat (index r of both is the same
 * repeat): the median of the paired ratios and its bootstrap interval. Null where a reference
 * time is not above zero (after subtracting the fixed cost, noise can leave nothing to divide by).
 */
export function pairedRatio(sample: readonly number[], reference: readonly number[], options: BootstrapOptions = {}): Interval | null {
  if (sample.length !== reference.length) throw new RangeError('A ratio pairs the same repeats: the two lists must be as long.');
  if (reference.some((r) => !(r > 0))) return null;
  return bootstrapMedian(
    sample.map((s, r) => s / reference[r]),
    options,
  );
}

/** "No measurable difference": the interval of a ratio contains 1. */
export function containsOne(interval: Interval): boolean {
  return interval.low <= 1 && interval.high >= 1;
}
