/**
 * The renderer: turns a Scene into GL work, on demand.
 *
 * - Draws one frame per `requestFrame()`, coalesced into the next animation frame; there is no
 *   loop, so an unchanged scene costs nothing. `stats.frames` counts the frames drawn.
 * - Draws the passes the scene plans (one, or two for the split view), each scissored to its
 *   strip, with a program built for exactly its #defines (cached by their text) and only the
 *   textures it reads, uploaded the first time a pass needs them.
 * - Sets the sampler uniforms once per program, right after linking (unit 0 colour, unit 1
 *   normals, unit 2 error), and reports any uniform it sets that the program lacks.
 * - Waits, drawing nothing, while a texture a pass needs (the colour texture included) is still
 *   on its way: the canvas keeps its last frame. Programs build before then: the first frame
 *   does not wait for the textures to be compiled for.
 * - Survives context loss: all GL objects are rebuilt from the CPU-side source and scene.
 * - Stands in for the scene's device (`scene.device`): its context hides the compression
 *   extensions that device lacks (`maskExtensions`, from before the first query, so also after a
 *   restore), and a change of device queries the support again and uploads the maps anew.
 * - Draws, and only draws: a measurement asks for a frame of its own with `frame({ defines })`
 *   (src/measure/), which never changes what the next ordinary frame draws.
 */
import { fitCanvas } from '../gl/canvas';
import { createContext, maskExtensions } from '../gl/context';
import { hiddenExtensions, type DeviceProfile } from '../devices/device-profiles';
import { readColourRegion, readFloatTarget } from '../gl/float-target';
import { CUBE_FRAGMENT, type ShaderFile } from '../shader/lesson-shaders';
import { createDrawScratch, drawFrame, planFrame, type Frame, type FrameOptions, type FramePlan, type Ready } from './frame';
import { GpuResources } from './gpu-resources';
import type { ProgramEntry, ProgramLookup } from './program-cache';
import { sameStatus, statusOf, type CompileAnswer, type RendererStatus } from './renderer-status';
import type { TextureSource } from './texture-source';
import type { Scene } from './scene';

export type { RGBAImage } from '../texture/rgba-image';
export type { TextureSource } from './texture-source';
export type { CompileAnswer, RendererStatus } from './renderer-status';
export type { Frame, FrameOptions } from './frame';

export interface RendererOptions {
  canvas: HTMLCanvasElement;
  source: TextureSource;
  scene: Scene;
  /** Called whenever what the page should say changes (texture path, warnings, errors, loss). */
  onStatus?: (status: RendererStatus) => void;
  /** Called after each frame is drawn. */
  onFrame?: () => void;
}

export interface RendererStats {
  frames: number;
  programBuilds: number;
  textureUploads: number;
  contextRestores: number;
}

/** Dispatches 'frame' after each frame it draws (the page's own hooks are the options' callbacks). */
export class Renderer extends EventTarget {
  readonly stats: RendererStats = { frames: 0, programBuilds: 0, textureUploads: 0, contextRestores: 0 };
  private gpu: GpuResources | null = null;
  private scene: Scene;
  private plan: FramePlan = { passes: [], keys: [], reference: null };
  private source: TextureSource;
  private pending = 0;
  /** The task that reads, once a frame is drawn, the warnings of the programs it drew with. */
  private logsTimer = 0;
  /** The last drawn frame's programs and textures, for that task. */
  private logsOf: Ready | null = null;
  private waiting = false;
  private status: RendererStatus = { normalMaps: [], missingUniforms: [], error: null, fallback: false, warnings: [], samplerClashes: [], lastBuildMs: null, contextLost: false };
  /** The device the context stands in for, and the extensions it hides for it. */
  private device: DeviceProfile | undefined;
  private hidden: ReadonlySet<string>;
  private fragment: ShaderFile = CUBE_FRAGMENT;
  /** What draws while `fragment` does not build and nothing of it built before: the step's own shader. */
  private fallback: ShaderFile | undefined = undefined;
  private readonly canvas: HTMLCanvasElement;
  private readonly onStatus: (status: RendererStatus) => void;
  private readonly onFrame: () => void;
  private readonly context: ReturnType<typeof createContext>;
  private readonly scratch = createDrawScratch();

  constructor(options: RendererOptions) {
    super();
    this.canvas = options.canvas;
    this.source = options.source;
    this.onStatus = options.onStatus ?? (() => {});
    this.onFrame = options.onFrame ?? (() => {});
    this.scene = options.scene;
    this.device = options.scene.device;
    this.hidden = hiddenExtensions(this.device);
    this.status = { ...this.status, device: this.device };
    this.plan = this.planFor(null);
    // The drawing buffer at its final size before the context exists: resizing it later makes
    // the browser allocate every buffer (multisampled ones included) a second time.
    fitCanvas(this.canvas);
    this.context = createContext(this.canvas, {
      onLost: () => {
        cancelAnimationFrame(this.pending);
        this.pending = 0;
        this.gpu = null; // every GL object died with the context
        this.report({ contextLost: true });
      },
      onRestored: (gl) => {
        this.stats.contextRestores++;
        this.init(gl);
        this.report({ contextLost: false });
        this.requestFrame();
      },
    });
    // Before anything asks: the support queried at start and after every restore goes through the mask.
    maskExtensions(this.context.gl, () => this.hidden);
    this.init(this.context.gl);
    this.requestFrame();
  }

  get gl(): WebGL2RenderingContext {
    return this.context.gl;
  }

  /** True while the last frame asked for could not be drawn for want of a texture or a mesh. */
  get isWaiting(): boolean {
    return this.waiting;
  }

  get currentStatus(): Readonly<RendererStatus> {
    return this.status;
  }

  setScene(scene: Scene): void {
    this.scene = scene;
    if (scene.device !== this.device) {
      this.device = scene.device;
      this.hidden = hiddenExtensions(this.device);
      this.gpu?.querySupport();
      // Said with the next frame's textures, which are uploaded anew for this device.
      this.status = { ...this.status, device: this.device };
    }
    this.plan = this.planFor(null);
    this.requestFrame();
  }

  /**
   * The fragment shader to draw with (the editor's text); the vertex shader stays the lesson's.
   * `fallback` (the step's own shader) draws while `fragment` does not build and nothing of it
   * built before. Builds what the current passes need at once and answers for this very text;
   * null when there is no GL context (the answer then comes with the status once it is back).
   */
  setFragment(fragment: ShaderFile, fallback?: ShaderFile): CompileAnswer | null {
    this.fragment = fragment;
    this.fallback = fallback;
    this.plan = this.planFor(null);
    this.requestFrame();
    const gpu = this.gpu;
    if (!gpu || gpu.gl.isContextLost()) return null;
    const lookups = this.lookups(gpu, this.plan);
    const built = lookups.map((lookup) => lookup.entry).filter((entry): entry is ProgramEntry => entry !== null);
    const error = lookups.find((lookup) => lookup.error)?.error ?? null;
    return {
      error,
      warnings: error ? [] : built.flatMap((entry) => entry.logs.warnings()),
      buildMs: built.reduce((sum, entry) => sum + entry.buildMs, 0),
      fallback: lookups.some((lookup) => lookup.fallback),
    };
  }

  /**
   * As `setFragment`, without waiting for the programs: they start compiling now and the frame
   * that needs them finishes them (the first picture, drawn before the page has its panels).
   */
  useFragment(fragment: ShaderFile, fallback?: ShaderFile): void {
    this.fragment = fragment;
    this.fallback = fallback;
    this.plan = this.planFor(null);
    this.prepare(fragment); // the fallback is built only if this does not build
    this.requestFrame();
  }

  /**
   * Starts compiling the programs the current passes need with `fragment`, and returns at once:
   * they build in the GPU process while the page goes on, and the lookup that needs them then
   * waits only for what is left.
   */
  private prepare(fragment: ShaderFile): void {
    const gpu = this.gpu;
    if (!gpu || gpu.gl.isContextLost()) return;
    for (const pass of [...this.plan.passes, ...(this.plan.reference?.passes ?? [])]) gpu.programs.prepare(pass, fragment);
    gpu.gl.flush(); // hands the commands to the GPU process now, not at the next query
  }

  /** Switches to other textures (a map the user brought): the old ones leave the GPU. */
  setSource(source: TextureSource): void {
    this.source = source;
    this.gpu?.textures.clear();
    this.gpu?.setColour(source.colour);
    this.requestFrame();
  }

  /** Asks for one frame; several requests before it is drawn make one frame. */
  requestFrame(): void {
    if (this.pending || !this.gpu) return;
    this.pending = requestAnimationFrame(() => {
      this.pending = 0;
      this.draw();
    });
  }

  /**
   * A frame of the current scene with extra defines, for the measurements (src/measure/): it
   * builds what it needs now and throws if a texture or mesh is still on its way. Nothing of it
   * outlives the call: the next ordinary frame draws the scene as it is.
   */
  frame(options: FrameOptions = {}): Frame {
    const gpu = this.gpu;
    if (!gpu) throw new Error('No GL context.');
    const scene = options.maps ? { ...this.scene, maps: options.maps } : this.scene;
    const plan = planFrame(scene, this.fragment, options.defines ?? null, options.differenceView ?? false);
    const ready = this.ready(gpu, plan);
    if (!ready || !complete(ready)) throw new Error('The scene is not ready to draw.');
    fitCanvas(this.canvas);
    const { width, height } = this.canvas;
    return { gl: gpu.gl, width, height, draw: () => void drawFrame(gpu, plan, ready, { view: this.scene.view, shininess: this.scene.shininess, width, height, transparent: options.transparent ?? false }, this.scratch) };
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

  /**
   * Lends this context's GL objects (programs, textures, meshes) and the CPU-side source for the
   * length of `use`, for a check that draws poses of its own into its own targets (the exercise,
   * src/exercise/check-runner.ts); the canvas and the next ordinary frame are untouched. Null
   * when there is no context (lost, and not yet given back).
   */
  lend<T>(use: (gpu: GpuResources, source: TextureSource) => T): T | null {
    const gpu = this.gpu;
    if (!gpu || gpu.gl.isContextLost()) return null;
    try {
      return use(gpu, this.source);
    } finally {
      this.stats.programBuilds = gpu.programs.builds;
    }
  }

  dispose(): void {
    cancelAnimationFrame(this.pending);
    this.pending = 0;
    clearTimeout(this.logsTimer);
    this.gpu?.dispose();
    this.gpu = null;
    this.context.dispose();
  }

  /**
   * One rectangle of a frame of the scene drawn with another choice of maps (or defines), into a
   * framebuffer of the canvas's size, never the canvas: RGBA8 rows bottom first, as the canvas shows them.
   */
  readRegion(rect: { x: number; y: number; width: number; height: number }, options: FrameOptions = {}): Uint8Array {
    const frame = this.frame(options);
    return readColourRegion(frame.gl, frame, rect, frame.draw);
  }

  /** What an ordinary frame draws: the scene as the canvas shows it, the difference view included. */
  private planFor(extra: Readonly<Record<string, boolean>> | null): FramePlan {
    return planFrame(this.scene, this.fragment, extra, true);
  }

  private init(gl: WebGL2RenderingContext): void {
    this.gpu = new GpuResources(gl, this.source.colour, () => this.stats.textureUploads++, () => this.requestFrame());
  }

  private report(change: Partial<RendererStatus>): void {
    this.status = { ...this.status, ...change };
    this.onStatus(this.status);
  }

  private lookups(gpu: GpuResources, plan: Pick<FramePlan, 'passes' | 'keys'>): ProgramLookup[] {
    const lookups = plan.passes.map((pass, i) => gpu.programs.get(pass, this.fragment, plan.keys[i], this.fallback));
    this.stats.programBuilds = gpu.programs.builds;
    return lookups;
  }

  /**
   * Everything a frame of `plan` needs, or null while a texture or a mesh is on its way (the
   * difference view's uncompressed map included: until it is made, the last frame stays).
   */
  private ready(gpu: GpuResources, plan: FramePlan): Ready | null {
    const items = this.source.items(this.scene.mesh);
    const colourMissing = !gpu.colour && plan.passes.some((pass) => pass.reads.colour);
    if (!items || colourMissing) return null;
    const readyFor = (part: Pick<FramePlan, 'passes' | 'keys'>): Ready | null => {
      const textures = gpu.textures.forPasses(part.passes, this.source);
      if (!textures) return null;
      const lookups = this.lookups(gpu, part);
      const programs = lookups.map((lookup) => lookup.entry).filter((entry): entry is ProgramEntry => entry !== null);
      return { textures, items, lookups, programs };
    };
    const ready = readyFor(plan);
    if (!ready || !plan.reference || gpu.failed) return ready;
    const difference = gpu.difference(() => this.requestFrame());
    const reference = readyFor(plan.reference);
    return reference && difference ? { ...ready, reference: { ...reference, difference } } : null;
  }

  private draw(): void {
    const gpu = this.gpu;
    if (!gpu || gpu.gl.isContextLost()) return;
    const ready = this.ready(gpu, this.plan);
    this.waiting = ready === null;
    if (!ready) return; // keep the last frame until the source brings what is missing
    const next = statusOf(this.plan.passes, ready.lookups, ready.textures, this.status);
    if (!sameStatus(next, this.status)) this.report(next);
    // Nothing that builds, not even the step's own shader: draw nothing, keep the last frame.
    if (!complete(ready)) return;
    fitCanvas(this.canvas);
    const difference = drawFrame(gpu, this.plan, ready, { view: this.scene.view, shininess: this.scene.shininess, width: this.canvas.width, height: this.canvas.height, transparent: false }, this.scratch);
    // Not over the difference view: it shows what differs between two frames, and lines drawn on it would read as differences.
    if (this.scene.effects.overlay && !difference) gpu.overlay.draw(ready.items, this.scene.overlay, this.scratch.viewProjection, this.scene.effects.normalMatrix);
    this.stats.frames++;
    this.onFrame();
    this.dispatchEvent(new Event('frame'));
    this.readLogsAfter(ready);
  }

  /**
   * The warnings of the programs a frame drew with, read in a task after it (the frame did not
   * wait for them: each log is a question to the GPU process) and said with the status. A frame
   * already asked for says them itself.
   */
  private readLogsAfter(ready: Ready): void {
    this.logsOf = ready; // the last frame's programs, whichever frame the task follows
    const gpu = this.gpu;
    if (!gpu || this.logsTimer || ready.programs.every((entry) => entry.logs.known !== null)) return;
    this.logsTimer = window.setTimeout(() => {
      this.logsTimer = 0;
      const last = this.logsOf;
      this.logsOf = null;
      // A context lost (or lost and given back) since: those programs and their shaders are gone.
      if (!last || this.gpu !== gpu || gpu.gl.isContextLost()) return;
      const warnings = last.lookups.flatMap((lookup) => lookup.entry?.logs.warnings() ?? []);
      if (!this.pending && !sameStatus({ ...this.status, warnings }, this.status)) this.report({ warnings });
    });
  }
}

/** Whether every pass of a frame (and of its reference frame) has a program to draw with. */
function complete(ready: Ready): boolean {
  return ready.programs.length === ready.lookups.length && (!ready.reference || complete(ready.reference));
}
