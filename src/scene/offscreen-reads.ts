/**
 * Frames of the renderer's scene drawn off screen, never into the canvas, for whoever measures
 * or magnifies: the loupe (`readRegion`, and its numbers, `readPixel`), the measurements (`frame`, `readFloatFrame`), the
 * exercise's check and the decode of a GPU file (`lend`). Each builds what it needs now and
 * leaves nothing behind: the next ordinary frame draws the scene as it is.
 */
import { fitCanvas } from '../gl/canvas';
import { readColourRegion, readFloatTarget } from '../gl/float-target';
import {
  createDrawScratch,
  drawFrame,
  drawTargetOf,
  planFrame,
  type DrawTarget,
  type Frame,
  type FrameOptions,
  type FramePlan,
  type Ready,
} from './frame';
import { complete, readyFor, type RendererState } from './frame-ready';
import type { GpuResources } from './gpu-resources';
import type { DebugChannel, MapChoice } from './scene';
import type { TextureSource } from './texture-source';

export class OffscreenReads {
  private readonly scratch = createDrawScratch();

  constructor(private readonly state: RendererState) {}

  /**
   * A frame of the current scene with extra defines (or other maps, or a debug channel), ready
   * to draw into whatever framebuffer is bound; throws if a texture or mesh is still on its way.
   */
  frame(options: FrameOptions = {}): Frame {
    const { gpu, plan, ready, target } = this.prepare(options);
    return { gl: gpu.gl, width: target.width, height: target.height, draw: () => void drawFrame(gpu, plan, ready, target, this.scratch) };
  }

  /**
   * Debug channels' values at one pixel of the frame (x from the left, y from the bottom of the
   * drawing buffer), unclamped: each probe (a channel, drawn with a choice of maps) draws only
   * that pixel, into its own cell of one row of RGBA32F cells, and the row is read back at once.
   * Four floats per probe: the value (a scalar in x) and 1 where the mesh is, 0 where it is not.
   * One tiny target and one read: cheap enough for every move of the loupe. Throws while a
   * probe's texture or mesh is on its way. Needs EXT_color_buffer_float.
   */
  readPixel(pixel: { x: number; y: number }, probes: ReadonlyArray<{ channel: DebugChannel; maps?: MapChoice }>): Float32Array {
    const frames = probes.map(({ channel, maps }) =>
      this.prepare({ defines: { FLOAT_TARGET: true }, maps, debug: channel, transparent: true }),
    );
    if (!frames.length) return new Float32Array(0);
    const draw = () =>
      frames.forEach(({ gpu, plan, ready, target }, cell) =>
        drawFrame(gpu, plan, ready, { ...target, pixel: { ...pixel, cell } }, this.scratch),
      );
    return readFloatTarget(frames[0].gpu.gl, frames.length, 1, draw);
  }

  private prepare(options: FrameOptions): { gpu: GpuResources; plan: FramePlan; ready: Ready; target: DrawTarget } {
    const { state } = this;
    const gpu = state.gpu();
    if (!gpu) throw new Error('No GL context.');
    const current = state.scene();
    const scene = {
      ...current,
      ...(options.maps ? { maps: options.maps } : {}),
      ...(options.effects ? { effects: { ...current.effects, ...options.effects } } : {}),
      ...(options.view ? { view: options.view } : {}),
      debug: options.debug ?? null,
    };
    const plan = planFrame(scene, state.fragment(), options.defines ?? null, options.differenceView ?? false);
    const ready = readyFor(state, gpu, plan);
    if (!ready || !complete(ready)) throw new Error('The scene is not ready to draw.');
    fitCanvas(state.canvas);
    const { width, height } = options.size ?? state.canvas;
    const target = drawTargetOf(scene, width, height, options.transparent ?? false);
    return { gpu, plan, ready, target };
  }

  /**
   * Renders the scene once into an RGBA32F target and reads it back: per pixel the shaded
   * normal (xyz) and the diffuse term (w), unclamped (the FLOAT_TARGET variant). The stability
   * check: every value must be finite. The background reads (0, 0, 0, 0). Needs EXT_color_buffer_float.
   */
  readFloatFrame(extraDefines: Readonly<Record<string, boolean>> = {}): { width: number; height: number; data: Float32Array } {
    const frame = this.frame({ defines: { FLOAT_TARGET: true, ...extraDefines }, transparent: true });
    return { width: frame.width, height: frame.height, data: readFloatTarget(frame.gl, frame.width, frame.height, frame.draw) };
  }

  /** A whole frame drawn with `options` into RGBA32F (rows bottom first): what the shader wrote, unclamped. Needs EXT_color_buffer_float. */
  readFloat(options: FrameOptions): Float32Array {
    const frame = this.frame(options);
    return readFloatTarget(frame.gl, frame.width, frame.height, frame.draw);
  }

  /**
   * One rectangle of a frame of the scene drawn with another choice of maps (or defines), into a
   * framebuffer of the canvas's size: RGBA8 rows bottom first, as the canvas shows them.
   */
  readRegion(rect: { x: number; y: number; width: number; height: number }, options: FrameOptions = {}): Uint8Array {
    const frame = this.frame(options);
    return readColourRegion(frame.gl, frame, rect, frame.draw);
  }

  /**
   * Lends the context's GL objects (programs, textures, meshes) and the CPU-side source for the
   * length of `use`, for a check that draws poses of its own into its own targets (the exercise,
   * src/exercise/check-runner.ts). Null when there is no context (lost, and not yet given back).
   */
  lend<T>(use: (gpu: GpuResources, source: TextureSource) => T): T | null {
    const { state } = this;
    const gpu = state.gpu();
    if (!gpu || gpu.gl.isContextLost()) return null;
    return use(gpu, state.source());
  }
}
