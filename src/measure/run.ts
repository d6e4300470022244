/**
 * Measures every accuracy choice in this browser: its error against the double-precision
 * reference (src/measure/accuracy.ts) and its GPU time per frame, medians of several repeats
 * with their spread, the method of timing and the renderer recorded with every result.
 * Loaded on demand (it is not part of the lesson's first load); it borrows the page's renderer
 * and puts the scene back when it is done.
 */
import { ASSETS } from '../assets/manifest';
import { lightDirection } from '../scene/camera';
import type { Renderer } from '../scene/renderer';
import { DEFAULT_EFFECTS, type Scene } from '../scene/scene';
import type { TimingMethod } from '../gl/gpu-timer';
import type { MapSet } from '../workbench/map-set';
import { measureAccuracy, type AccuracyResult, type SourceMap } from './accuracy';
import { compareWithThree, type ThreeComparison } from './three-compare';
import { COST_VARIANTS, type CostVariant } from './variants';

export interface CostResult extends Omit<CostVariant, 'defines'> {
  defines: Record<string, boolean>;
  accuracy: AccuracyResult;
  gpu: { medianMs: number; minMs: number; maxMs: number; samplesMs: number[]; drawsPerSample: number; method: TimingMethod };
  renderer: string;
  browser: string;
  canvas: { width: number; height: number };
}

export interface MeasureOptions {
  ids?: readonly string[];
  repeats?: number;
  drawsPerSample?: number;
}

export interface Lab {
  renderer: Renderer;
  scene(): Scene;
  setScene(scene: Scene): void;
  maps(): MapSet;
}

const pause = (ms: number) => new Promise((resolve) => setTimeout(resolve, ms));

async function sourceMap(): Promise<SourceMap> {
  const response = await fetch(new URL(`assets/${ASSETS.normalSource}`, document.baseURI));
  const bitmap = await createImageBitmap(await response.blob(), { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
  const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
  const context = canvas.getContext('2d')!;
  context.drawImage(bitmap, 0, 0);
  const rgba = new Uint8Array(context.getImageData(0, 0, bitmap.width, bitmap.height).data.buffer);
  return { width: bitmap.width, height: bitmap.height, rgba };
}

function rendererName(gl: WebGL2RenderingContext): string {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return String(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
}

async function until(test: () => boolean, what: string, timeoutMs = 120_000): Promise<void> {
  const started = performance.now();
  while (!test()) {
    if (performance.now() - started > timeoutMs) throw new Error(`Timed out waiting for ${what}.`);
    await pause(50);
  }
}

/** Puts the plain cube with one normal map (made first if need be) on screen and waits for its frame. */
async function showFormat(lab: Lab, original: Scene, format: CostVariant['format']): Promise<Scene> {
  const maps = lab.maps();
  maps.request(format, 'high');
  await until(() => maps.variant(format, 'high') !== null || maps.failure(format, 'high') !== null, `the ${format} map`);
  if (maps.failure(format, 'high')) throw new Error(`The ${format} map could not be made: ${maps.failure(format, 'high')}`);
  const scene: Scene = { ...original, mesh: 'cube', effects: { ...DEFAULT_EFFECTS }, maps: { left: format, right: null, divider: 0.5 } };
  const before = lab.renderer.stats.frames;
  lab.setScene(scene);
  await until(() => lab.renderer.stats.frames > before && !lab.renderer.isWaiting, 'a frame of the variant');
  return scene;
}

/** The same scene in three.js against ours, on the uncompressed map (src/measure/three-compare.ts). */
export async function measureAgainstThree(lab: Lab): Promise<ThreeComparison> {
  const original = lab.scene();
  try {
    const scene = await showFormat(lab, original, 'rgba8');
    return await compareWithThree(lab.renderer, scene);
  } finally {
    lab.setScene(original);
  }
}

export async function measureCosts(lab: Lab, options: MeasureOptions = {}): Promise<CostResult[]> {
  const repeats = options.repeats ?? 5;
  const draws = options.drawsPerSample ?? 20;
  const variants = COST_VARIANTS.filter((v) => !options.ids || options.ids.includes(v.id));
  const original = lab.scene();
  const source = await sourceMap();
  const gl = lab.renderer.gl;
  const results: CostResult[] = [];
  try {
    for (const variant of variants) {
      const scene = await showFormat(lab, original, variant.format);
      const level0 = { SAMPLE_LEVEL0: true, ...variant.defines };
      const gbuffer = lab.renderer.readFloatFrame({ GBUFFER: true, ...level0 });
      const shaded = lab.renderer.readFloatFrame(level0);
      const light = lightDirection([0, 0, 0], scene.view) as unknown as [number, number, number];
      const accuracy = measureAccuracy(gbuffer, shaded, source, light);
      const samples: number[] = [];
      let method: TimingMethod = 'timer-query';
      for (let r = 0; r < repeats; r++) {
        const timing = await lab.renderer.timeVariant(variant.defines, draws);
        samples.push(timing.ms / draws);
        if (timing.method === 'cpu-finish') method = 'cpu-finish';
      }
      const sorted = [...samples].sort((a, b) => a - b);
      results.push({
        ...variant,
        defines: { ...variant.defines },
        accuracy,
        gpu: { medianMs: sorted[Math.floor(sorted.length / 2)], minMs: sorted[0], maxMs: sorted[sorted.length - 1], samplesMs: samples, drawsPerSample: draws, method },
        renderer: rendererName(gl),
        browser: navigator.userAgent,
        canvas: { width: gbuffer.width, height: gbuffer.height },
      });
    }
  } finally {
    lab.setScene(original);
  }
  return results;
}
