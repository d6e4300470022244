/**
 * The timing run: every probe of a plan (probes.ts), drawn by the fragment bench, `repeats`
 * times, each repeat in a fresh random order, and what the samples say (stats.ts): per probe
 * its time per fragment with the constant shader's subtracted, its ratio to its reference with a
 * 95 % interval, and the harness's own checks (the fixed share, the noise floor, the loop).
 */
import { timeEach, timingMethod, type TimingMethod } from '../gl/gpu-timer';
import type { DDSImage } from '../texture/containers/dds';
import type { NormalFormat } from '../texture/normal-codec';
import { FragmentBench, type BenchTarget, type BenchTexture } from './fragment-bench';
import { REFERENCE_PROBE, type Probe, type TimingPlan } from './probes';
import { bootstrapMedian, containsOne, median, pairedRatio, seededRandom, shuffled, type Interval } from './stats';
import { MeasureStopped } from './stopped';

export interface TimingConfig extends BenchTarget {
  repeats: number;
  /** Loop lengths of the synthetic probes. */
  synthetic: readonly number[];
  /** Seeds the order of every repeat and the bootstrap: the same samples give the same intervals. */
  seed: number;
}

/**
 * test: the browser test of the harness (seconds on SwiftShader); quick: the page's default;
 * full: `npm run bench` and the page's careful measurement.
 */
export const TIMING_PRESETS = {
  test: { size: 128, draws: 2, repeats: 21, synthetic: [64, 256], seed: 1 },
  quick: { size: 128, draws: 2, repeats: 21, synthetic: [16, 64, 256], seed: 1 },
  full: { size: 256, draws: 1, repeats: 61, synthetic: [16, 64, 256], seed: 1 },
} as const satisfies Record<string, TimingConfig>;

export type TimingPreset = keyof typeof TIMING_PRESETS;

export interface ProbeResult extends Probe {
  /** ms per sample, one per repeat (index r is repeat r for every probe). */
  samplesMs: number[];
  fragments: number;
  /** Median ns per fragment, nothing subtracted. */
  grossNsPerFragment: number;
  /** ns per fragment of the shading alone: the constant shader's time subtracted, repeat by repeat. Null for the harness's fixed costs. */
  nsPerFragment: Interval | null;
  /** That shading time against the reference's, paired by repeat. Null without a reference, or where nothing is left to divide by. */
  ratio: Interval | null;
}

export interface TimingRun {
  method: TimingMethod;
  size: number;
  /** Quads per sample: as asked, or raised until the fixed cost was under FIXED_SHARE_TARGET. */
  draws: number;
  drawsAsked: number;
  repeats: number;
  seed: number;
  fragmentsPerSample: number;
  /** Each format's big texture as it reached the GPU. */
  textures: Partial<Record<NormalFormat, BenchTexture>>;
  /** What does not grow with fragments (the empty probe) against the reference's time: under 0.05 is the aim. */
  fixedShare: number;
  /** The constant shader's time (subtracted from every probe) against the reference's. */
  constantShare: number;
  probes: ProbeResult[];
  /** Wall time of the timing, ms. */
  wallMs: number;
}

/** The share of a sample's time that may go to what does not grow with fragments. */
export const FIXED_SHARE_TARGET = 0.05;
/** The most quads per sample the harness raises to. */
const MAX_DRAWS = 64;

function checkStopped(signal?: AbortSignal): void {
  if (signal?.aborted) throw new MeasureStopped('The measurement was stopped.');
}

export interface TimingRunOptions {
  signal?: AbortSignal;
  /** After each repeat: how many are done. */
  onRepeat?: (done: number, total: number) => void;
}

/** Every probe's samples, and beside each the reference's time around it (the mean of the anchors before and after). */
export interface Samples {
  ms: ReadonlyMap<string, readonly number[]>;
  anchors: ReadonlyMap<string, readonly number[]>;
}

/**
 * Times every probe of `plan`; the GL objects it makes are gone when it returns or throws.
 *
 * One repeat is every probe but the reference once, in a fresh random order, with the
 * reference timed between each two and at both ends (R P₁ R P₂ … Pₙ R): each probe is then
 * compared with the reference as it ran a moment before and after, so a change of load on a
 * shared machine falls on both sides of the ratio. It doubles the work, and makes the intervals
 * far narrower than pairing over a whole repeat.
 */
export async function runTiming(
  gl: WebGL2RenderingContext,
  plan: TimingPlan,
  mapOf: (format: NormalFormat) => DDSImage,
  config: TimingConfig,
  options: TimingRunOptions = {},
): Promise<TimingRun> {
  const started = performance.now();
  const bench = new FragmentBench(gl, config, plan.probes, mapOf);
  try {
    const random = seededRandom(config.seed);
    const method = timingMethod(gl);
    const reference = plan.probes.find((p) => p.id === REFERENCE_PROBE)!;
    const others = plan.probes.filter((p) => p !== reference);
    const ms = new Map<string, number[]>(plan.probes.map((p) => [p.id, []]));
    const anchors = new Map<string, number[]>(plan.probes.map((p) => [p.id, []]));
    const timeOptions = { sync: () => bench.readBack() };
    const time = (probes: readonly Probe[]) =>
      timeEach(
        gl,
        probes.map((probe) => () => bench.draw(probe)),
        timeOptions,
      );
    // Warm-up: every program compiled and every texture resident before anything counts.
    await time(plan.probes);
    // Enough fragments that what does not grow with them stays under the target share: more
    // quads per sample while the empty draws take more than that of the reference's time.
    const empty = plan.probes.find((p) => p.kind === 'empty');
    while (empty && bench.draws < MAX_DRAWS) {
      const trial = await time([empty, reference, empty, reference, empty, reference]);
      const share = median([0, 2, 4].map((i) => trial[i].ms / trial[i + 1].ms));
      if (share < FIXED_SHARE_TARGET * 0.8) break;
      bench.draws *= 2;
    }
    let done = 0;
    for (let attempt = 0; done < config.repeats; attempt++) {
      checkStopped(options.signal);
      if (attempt >= 2 * config.repeats)
        throw new Error(`The ${method} timings kept failing: ${done} of ${config.repeats} repeats complete.`);
      const order = shuffled(others, random);
      const sequence = [reference, ...order.flatMap((probe) => [probe, reference])];
      const timings = await time(sequence);
      // A repeat whose queries failed and fell back to the CPU would mix two methods: timed again.
      if (timings.some((t) => t.method !== method)) continue;
      const around = (i: number) => (timings[i - 1].ms + timings[i + 1].ms) / 2;
      order.forEach((probe, k) => {
        ms.get(probe.id)!.push(timings[2 * k + 1].ms);
        anchors.get(probe.id)!.push(around(2 * k + 1));
      });
      const ownTimes = timings.filter((_, i) => i % 2 === 0).map((t) => t.ms);
      ms.get(reference.id)!.push(median(ownTimes));
      anchors.get(reference.id)!.push(median(ownTimes));
      options.onRepeat?.(++done, config.repeats);
    }
    const { size, repeats, seed } = config;
    return summarise(plan, { ms, anchors }, (probe) => bench.fragments(probe), {
      method,
      size,
      draws: bench.draws,
      drawsAsked: config.draws,
      repeats,
      seed,
      textures: Object.fromEntries(bench.textures),
      wallMs: performance.now() - started,
    });
  } finally {
    bench.dispose();
  }
}

/**
 * What the samples say (pure: the unit tests feed it samples of known ratios).
 *
 * Every sample is first taken against the anchors around it (the reference a moment before and
 * after), which carry the load of that moment. The constant shader's share of the reference, c
 * (the median over repeats of its sample against its anchors), is the fixed cost; a probe's
 * shading against the reference's is then, repeat by repeat, (sample ÷ anchors − c) ÷ (1 − c),
 * and its shading time is sample − c × anchors. Using the median c rather than each repeat's own
 * constant sample keeps one slow constant sample (a busy moment) from swallowing a repeat. Each
 * figure is the median over repeats with its bootstrap interval; a ratio to another reference
 * (the formats' RGBA8) divides the two probes' shading repeat by repeat.
 */
export function summarise(
  plan: TimingPlan,
  samples: Samples,
  fragmentsOf: (probe: Probe) => number,
  run: Omit<TimingRun, 'probes' | 'fixedShare' | 'constantShare' | 'fragmentsPerSample'>,
): TimingRun {
  const own = (id: string) => samples.ms.get(id) ?? [];
  const around = (id: string) => samples.anchors.get(id) ?? [];
  const share = (id: string) => median(own(id).map((ms, r) => ms / around(id)[r]));
  const constantShare = share('constant');
  /** Shading against the reference's shading, per repeat. */
  const relative = (id: string) => own(id).map((ms, r) => (ms / around(id)[r] - constantShare) / (1 - constantShare));
  const byId = new Map(plan.probes.map((p) => [p.id, p]));
  const probes = plan.probes.map((probe, index): ProbeResult => {
    const fragments = fragmentsOf(probe);
    const perFragment = (ms: number) => (ms * 1e6) / fragments;
    const shading = probe.kind === 'lab' || probe.kind === 'synthetic';
    const reference = probe.reference ? byId.get(probe.reference) : undefined;
    const net = own(probe.id).map((ms, r) => ms - constantShare * around(probe.id)[r]);
    return {
      ...probe,
      samplesMs: [...own(probe.id)],
      fragments,
      grossNsPerFragment: fragments ? perFragment(median(own(probe.id))) : NaN,
      nsPerFragment: shading ? bootstrapMedian(net.map(perFragment), { seed: run.seed + index }) : null,
      ratio: shading && reference ? pairedRatio(relative(probe.id), relative(reference.id), { seed: run.seed + 1000 + index }) : null,
    };
  });
  const fragmentsPerSample = Math.max(0, ...probes.map((p) => p.fragments));
  return { ...run, fragmentsPerSample, fixedShare: share('empty'), constantShare, probes };
}

/** How a ratio reads: slower, faster, or no measurable difference (its interval contains 1). */
export function verdict(ratio: Interval | null): 'slower' | 'faster' | 'same' | 'unknown' {
  if (!ratio) return 'unknown';
  if (containsOne(ratio)) return 'same';
  return ratio.low > 1 ? 'slower' : 'faster';
}
