/**
 * Measures every accuracy choice in this browser: its error against the double-precision
 * reference (src/measure/accuracy.ts) and what it costs per fragment, timed by the harness of
 * src/measure/timing.ts (large off-screen target, fixed costs measured and subtracted, variants
 * interleaved, 95 % intervals), with the method of timing and the renderer recorded with every
 * result. Loaded on demand (it is not part of the lesson's first load); it borrows the page's
 * renderer and puts the scene back when it is done.
 */
import { lightDirection } from '../scene/camera';
import type { Renderer } from '../scene/renderer';
import { cubeModel } from '../mesh/scene-meshes';
import { DEFAULT_EFFECTS, type Scene } from '../scene/scene';
import type { MapSet, Variant } from '../workbench/map-set';
import { cubeSurface, measureAccuracy, sphereSurface, type AccuracyResult, type ReferenceSurface, type SourceMap } from './accuracy';
import { planTiming, type RowProbes } from './probes';
import type { Interval } from './stats';
import { MeasureStopped } from './stopped';
import { until } from './until';
import { compareWithThree, type ThreeComparison } from './three-compare';
import { runTiming, TIMING_PRESETS, verdict, type TimingConfig, type TimingPreset, type TimingRun } from './timing';
import { VARIANT_SETS, type CostVariant } from './variants';

export { MeasureStopped } from './stopped';

/** A row's time at one sampling: the probe that timed it and what that says against the reference. */
export interface RowTime {
  probe: string;
  /** Shading ns per fragment (the constant shader's subtracted), with its 95 % interval. */
  nsPerFragment: Interval | null;
  /** Against the reference sampled the same way, with its 95 % interval; null for the reference's own program. */
  ratio: Interval | null;
  /** 'reference': the row is drawn by the reference's very program (per fragment it costs the same). */
  verdict: 'slower' | 'faster' | 'same' | 'unknown' | 'reference';
}

export interface CostResult extends Omit<CostVariant, 'defines' | 'effects'> {
  defines: Record<string, boolean>;
  effects: Record<string, boolean>;
  accuracy: AccuracyResult;
  /** Texture variants: the decoded map's own error against the source, and what encoding it cost. */
  texture: { meanAngle: number; maxAngle: number; encodeMs: number | null; megapixelsPerSecond: number | null; bytes: number } | null;
  /** Magnified, and for texture rows minified too; null when the measurement was asked not to time. */
  time: { magnified: RowTime; minified: RowTime | null } | null;
  /** How every row of this measurement was timed (the same run for all of them); null when not timed. */
  timing: TimingRun | null;
  renderer: string;
  browser: string;
  canvas: { width: number; height: number };
}

export interface MeasureProgress {
  stage: 'maps' | 'accuracy' | 'timing';
  done: number;
  total: number;
}

export interface MeasureOptions {
  /** Which choices (VARIANT_SETS): the cost panel's (default) or the distant highlight's. */
  set?: keyof typeof VARIANT_SETS;
  ids?: readonly string[];
  /** How hard to time (a preset of src/measure/timing.ts, or its fields); false: measure the error only. */
  timing?: TimingPreset | Partial<TimingConfig> | false;
  /** Shorthands over `timing`: its repeats, and its quads per sample. */
  repeats?: number;
  drawsPerSample?: number;
  /** Stops the measurement between steps: it then rejects with MeasureStopped and puts the scene back. */
  signal?: AbortSignal;
  onProgress?: (progress: MeasureProgress) => void;
}

function checkStopped(signal: AbortSignal | undefined): void {
  if (signal?.aborted) throw new MeasureStopped('The measurement was stopped.');
}

/** What a measurement needs of the page (the page's whole handle is src/app/lab.ts). */
export interface MeasureLab {
  renderer: Renderer;
  scene(): Scene;
  setScene(scene: Scene): void;
  maps(): MapSet;
}

type Lab = MeasureLab;

/**
 * The reference's source: the RGBA8 variant's level 0, which holds the map's own 8-bit texels
 * (the built-in map or one someone brought), rows top first.
 */
function sourceMap(variant: Variant): SourceMap {
  const level = variant.image.levels[0];
  return { width: level.width, height: level.height, rgba: level.data };
}

function rendererName(gl: WebGL2RenderingContext): string {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return String(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
}

/** The exact surface each measured mesh stands for. */
function surfaceOf(mesh: CostVariant['mesh']): ReferenceSurface {
  return mesh === 'sphere' ? sphereSurface() : cubeSurface(cubeModel(mesh));
}

function textureCost(variant: Variant): NonNullable<CostResult['texture']> {
  const texels = variant.image.levels.reduce((sum, level) => sum + level.width * level.height, 0);
  const bytes = variant.image.levels.reduce((sum, level) => sum + level.data.byteLength, 0);
  const encodeMs = variant.encodeMs;
  return {
    meanAngle: variant.stats.mean,
    maxAngle: variant.stats.max,
    encodeMs,
    megapixelsPerSecond: encodeMs ? texels / 1e3 / encodeMs : null,
    bytes,
  };
}

/** The variant's map, made first if need be, at the variant's effort. */
async function mapFor(lab: Lab, format: CostVariant['format'], quality: CostVariant['quality'], signal?: AbortSignal): Promise<Variant> {
  const maps = lab.maps();
  // Measured means encoded here: a shipped variant carries no encode time, so it is made again.
  maps.measure(format, quality);
  await until(
    () => (maps.variant(format, quality)?.encodeMs ?? null) !== null || maps.failure(format, quality) !== null,
    `the ${format} map`,
    [maps],
    signal,
  );
  const failure = maps.failure(format, quality);
  if (failure) throw new Error(`The ${format} map could not be made: ${failure}`);
  return maps.variant(format, quality)!;
}

/** Puts the variant's mesh, effects and map (at its effort) on screen and waits for its frame. */
async function showVariant(
  lab: Lab,
  original: Scene,
  variant: Pick<CostVariant, 'format' | 'quality' | 'mesh' | 'effects'>,
  signal?: AbortSignal,
): Promise<Scene> {
  await mapFor(lab, variant.format, variant.quality, signal);
  lab.maps().setQuality(variant.quality); // the renderer draws each format at the set's effort
  const scene: Scene = {
    ...original,
    mesh: variant.mesh,
    effects: { ...DEFAULT_EFFECTS, ...variant.effects },
    maps: { left: variant.format, right: null, divider: 0.5 },
  };
  const before = lab.renderer.stats.frames;
  lab.setScene(scene);
  await until(
    () => lab.renderer.stats.frames > before && !lab.renderer.isWaiting,
    'a frame of the variant',
    [lab.renderer, lab.maps()],
    signal,
  );
  // Nothing may encode while the GPU is timed: on a software renderer the Worker takes its cores.
  await until(() => !lab.maps().busy, 'the encoder to finish', [lab.maps()], signal);
  return scene;
}

/** The same scene in three.js against ours, on the uncompressed map (src/measure/three-compare.ts). */
export async function measureAgainstThree(lab: Lab): Promise<ThreeComparison> {
  const original = lab.scene();
  const quality = lab.maps().quality;
  try {
    const scene = await showVariant(lab, original, { format: 'rgba8', quality: 'high', mesh: 'cube', effects: {} });
    return await compareWithThree(lab.renderer, scene);
  } finally {
    lab.maps().setQuality(quality);
    lab.setScene(original);
  }
}

/** The timing settings an option asks for: a preset by name, or fields over the quick preset. */
export function timingConfig(options: Pick<MeasureOptions, 'timing' | 'repeats' | 'drawsPerSample'>): TimingConfig | null {
  const { timing } = options;
  if (timing === false) return null;
  const chosen: TimingConfig =
    timing === undefined || typeof timing === 'string' ? TIMING_PRESETS[timing ?? 'quick'] : { ...TIMING_PRESETS.quick, ...timing };
  return { ...chosen, repeats: options.repeats ?? chosen.repeats, draws: options.drawsPerSample ?? chosen.draws };
}

function rowTime(run: TimingRun, probes: RowProbes): NonNullable<CostResult['time']> {
  const at = (id: string): RowTime => {
    const probe = run.probes.find((p) => p.id === id)!;
    return {
      probe: id,
      nsPerFragment: probe.nsPerFragment,
      ratio: probe.ratio,
      verdict: probe.reference ? verdict(probe.ratio) : 'reference',
    };
  };
  return { magnified: at(probes.magnified), minified: probes.minified ? at(probes.minified) : null };
}

export async function measureCosts(lab: Lab, options: MeasureOptions = {}): Promise<CostResult[]> {
  const variants = VARIANT_SETS[options.set ?? 'cost'].filter((v) => !options.ids || options.ids.includes(v.id));
  const config = timingConfig(options);
  const original = lab.scene();
  const quality = lab.maps().quality;
  const gl = lab.renderer.gl;
  const { signal, onProgress } = options;
  const measured: Array<Omit<CostResult, 'time' | 'timing'>> = [];
  try {
    const source = sourceMap(await mapFor(lab, 'rgba8', 'high', signal));
    // Every map first, so that no encode runs while anything is timed.
    for (const [i, variant] of variants.entries()) {
      onProgress?.({ stage: 'maps', done: i, total: variants.length });
      await mapFor(lab, variant.format, variant.quality, signal);
    }
    for (const [i, variant] of variants.entries()) {
      checkStopped(signal);
      onProgress?.({ stage: 'accuracy', done: i, total: variants.length });
      const scene = await showVariant(lab, original, variant, signal);
      const level0 = { SAMPLE_LEVEL0: true, ...variant.defines };
      const gbuffer = lab.renderer.offscreen.readFloatFrame({ GBUFFER: true, ...level0 });
      const shaded = lab.renderer.offscreen.readFloatFrame(level0);
      const light = lightDirection([0, 0, 0], scene.view) as unknown as [number, number, number];
      measured.push({
        ...variant,
        defines: { ...variant.defines },
        effects: { ...variant.effects },
        accuracy: measureAccuracy(gbuffer, shaded, source, light, surfaceOf(variant.mesh)),
        texture: variant.kind === 'texture' ? textureCost(lab.maps().variant(variant.format, variant.quality)!) : null,
        renderer: rendererName(gl),
        browser: navigator.userAgent,
        canvas: { width: gbuffer.width, height: gbuffer.height },
      });
    }
  } finally {
    lab.maps().setQuality(quality);
    lab.setScene(original);
  }
  if (!config) return measured.map((row) => ({ ...row, time: null, timing: null }));
  checkStopped(signal);
  // The page's own scene is back; whatever it asks the encoder for is done before the GPU is timed.
  await until(() => !lab.maps().busy, 'the encoder to finish', [lab.maps()], signal);
  const plan = planTiming(variants, config.synthetic);
  // Each format is timed with the lab's `high` map (the harness times the format, not the encoder).
  const mapOf = (format: CostVariant['format']) => (lab.maps().variant(format, 'high') ?? lab.maps().variant(format, 'fast'))!.image;
  onProgress?.({ stage: 'timing', done: 0, total: config.repeats });
  const run = await runTiming(gl, plan, mapOf, config, {
    signal,
    onRepeat: (done, total) => onProgress?.({ stage: 'timing', done, total }),
  });
  return measured.map((row) => ({ ...row, time: rowTime(run, plan.rows.get(row.id)!), timing: run }));
}
