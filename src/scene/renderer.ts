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
 * - Waits, drawing nothing, while a texture a pass needs is still on its way: the canvas keeps
 *   its last frame.
 * - Survives context loss: all GL objects are rebuilt from the CPU-side source and scene.
 */
import { mat3, mat4, vec3 } from 'gl-matrix';
import { createContext } from '../gl/context';
import { readFloatTarget } from '../gl/float-target';
import { timeDraws, type Timing } from '../gl/gpu-timer';
import { missingUniforms, type ShaderCompileError } from '../gl/program';
import { queryCompressionSupport, uploadColourImage, type CompressionSupport, type UploadedTexture } from '../gl/texture';
import { defineLines } from '../shader/compose';
import type { Diagnostic } from '../shader/info-log';
import { CUBE_FRAGMENT, type ShaderFile } from '../shader/lesson-shaders';
import { samplerClashes } from '../shader/uniforms';
import type { DDSImage } from '../texture/dds';
import type { NormalFormat } from '../texture/normal-formats';
import { lightDirection, viewProjection } from './camera';
import { GeometryCache } from './geometry-cache';
import { normalMatrixOf, type DrawItem, type MeshName } from './meshes';
import { ProgramCache, type ProgramEntry } from './program-cache';
import { TextureCache, type PassTextures } from './texture-cache';
import { planPasses, type Pass, type Scene } from './scene';

export interface RGBAImage {
  width: number;
  height: number;
  /** Rows top to bottom, like the files; the renderer flips on upload. */
  rgba: Uint8Array;
}

/** Where the renderer gets its CPU-side textures; it keeps them, to rebuild after a context loss. */
export interface TextureSource {
  /** The colour texture, already flipped for GL (v = 0 at the bottom). */
  colour: TexImageSource & { width: number; height: number };
  /** A normal map, or null while it is on its way (whoever brings it then asks for a frame). */
  normalMap(format: NormalFormat): DDSImage | null;
  /** The per-texel error of a normal map as a colour ramp, or null while it is on its way. */
  errorImage(format: NormalFormat): RGBAImage | null;
  /** What a mesh name draws, or null while it is being built (three.js loads on demand). */
  items(mesh: MeshName): readonly DrawItem[] | null;
}

export interface RendererStatus {
  /** How each pass's normal map reached the GPU, in pass order; null for a pass that reads none. */
  normalMaps: Array<UploadedTexture | null>;
  /** Uniforms the app sets that the programs do not declare. */
  missingUniforms: string[];
  /** Why the current shader does not build, or null. Meanwhile the last good program keeps drawing. */
  error: ShaderCompileError | null;
  /** True while the step's own shader draws in place of a text that does not build (nothing of it built before). */
  fallback: boolean;
  /** Compiler warnings of the programs drawing now. */
  warnings: Diagnostic[];
  /** Active samplers that read the same texture unit: [sampler, sampler, unit]. */
  samplerClashes: Array<[string, string, number]>;
  /** Compile + link time of the last program built, ms. */
  lastBuildMs: number | null;
  contextLost: boolean;
}

/** The answer to one compile request, for that very text. */
export interface CompileAnswer {
  error: ShaderCompileError | null;
  warnings: Diagnostic[];
  /** Compile + link time when something was built just now; null when every program came from the cache. */
  buildMs: number | null;
  /** True when the step's own shader draws in place of this text. */
  fallback: boolean;
}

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

const AMBIENT = 0.12;
const UNIT = { colour: 0, normals: 1, error: 2 } as const;

interface PlannedPass extends Pass {
  /** The #define text: the program cache's key. */
  key: string;
}

interface GpuState {
  gl: WebGL2RenderingContext;
  support: CompressionSupport;
  geometries: GeometryCache;
  programs: ProgramCache;
  colour: UploadedTexture;
  textures: TextureCache;
}

export class Renderer {
  readonly stats: RendererStats = { frames: 0, programBuilds: 0, textureUploads: 0, contextRestores: 0 };
  private gpu: GpuState | null = null;
  private scene: Scene;
  private passes: PlannedPass[] = [];
  /** Each pass's program-cache key for the current fragment shader. */
  private programKeys: string[] = [];
  private source: TextureSource;
  private pending = 0;
  private waiting = false;
  private status: RendererStatus = { normalMaps: [], missingUniforms: [], error: null, fallback: false, warnings: [], samplerClashes: [], lastBuildMs: null, contextLost: false };
  private fragment: ShaderFile = CUBE_FRAGMENT;
  /** What draws while `fragment` does not build and nothing of it built before: the step's own shader. */
  private fallback: ShaderFile | undefined = undefined;
  /** Set while readFloatFrame draws: the defines every pass gets (FLOAT_TARGET and the measurement's). */
  private floatTarget: Readonly<Record<string, boolean>> | null = null;
  private readonly canvas: HTMLCanvasElement;
  private readonly onStatus: (status: RendererStatus) => void;
  private readonly onFrame: () => void;
  private readonly context: ReturnType<typeof createContext>;
  private readonly viewProjection = mat4.create();
  private readonly normalMatrix = mat3.create();
  private readonly light = vec3.create();

  constructor(options: RendererOptions) {
    this.canvas = options.canvas;
    this.source = options.source;
    this.onStatus = options.onStatus ?? (() => {});
    this.onFrame = options.onFrame ?? (() => {});
    this.scene = options.scene;
    this.replan();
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
    this.init(this.context.gl);
    this.requestFrame();
  }

  get gl(): WebGL2RenderingContext {
    return this.context.gl;
  }

  /** True while the last frame asked for could not be drawn for want of a texture. */
  get isWaiting(): boolean {
    return this.waiting;
  }

  get currentStatus(): Readonly<RendererStatus> {
    return this.status;
  }

  setScene(scene: Scene): void {
    this.scene = scene;
    this.replan();
    this.requestFrame();
  }

  private replan(): void {
    this.passes = plan(this.scene, this.floatTarget);
    this.programKeys = this.passes.map((pass) => ProgramCache.keyOf(pass, this.fragment));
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
    this.replan();
    this.requestFrame();
    const gpu = this.gpu;
    if (!gpu || gpu.gl.isContextLost()) return null;
    const lookups = this.passes.map((pass, i) => gpu.programs.get(pass, this.fragment, this.programKeys[i], this.fallback));
    const built = lookups.map((lookup) => lookup.entry).filter((entry): entry is ProgramEntry => entry !== null);
    const error = lookups.find((lookup) => lookup.error)?.error ?? null;
    return {
      error,
      warnings: error ? [] : built.flatMap((entry) => entry.warnings),
      buildMs: lookups.find((lookup) => lookup.fresh)?.entry?.buildMs ?? null,
      fallback: lookups.some((lookup) => lookup.fallback),
    };
  }

  /** Switches to other textures (a map the user brought): the old ones leave the GPU. */
  setSource(source: TextureSource): void {
    this.source = source;
    const gpu = this.gpu;
    if (gpu) {
      gpu.textures.clear();
    }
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

  dispose(): void {
    cancelAnimationFrame(this.pending);
    this.pending = 0;
    const gpu = this.gpu;
    if (gpu) {
      gpu.geometries.dispose();
      gpu.programs.dispose();
      gpu.gl.deleteTexture(gpu.colour.texture);
      gpu.textures.clear();
      this.gpu = null;
    }
    this.context.dispose();
  }

  private init(gl: WebGL2RenderingContext): void {
    const support = queryCompressionSupport(gl);
    this.gpu = {
      gl,
      support,
      geometries: new GeometryCache(gl),
      programs: new ProgramCache(gl, [['tex_diffuse', UNIT.colour], ['tex_normals', UNIT.normals], ['tex_error', UNIT.error]]),
      colour: uploadColourImage(gl, this.source.colour),
      textures: new TextureCache(gl, support, () => this.stats.textureUploads++),
    };
    this.stats.textureUploads++;
  }

  private report(change: Partial<RendererStatus>): void {
    this.status = { ...this.status, ...change };
    this.onStatus(this.status);
  }

  /** Every texture the passes read (see TextureCache); null while one is still on its way. */
  private texturesFor(gpu: GpuState): PassTextures[] | null {
    return gpu.textures.forPasses(this.passes, this.source);
  }

  private draw(): void {
    const gpu = this.gpu;
    if (!gpu || gpu.gl.isContextLost()) return;
    const textures = this.texturesFor(gpu);
    const items = this.source.items(this.scene.mesh);
    this.waiting = textures === null || items === null;
    if (!textures || !items) return; // keep the last frame until the source brings what is missing
    const lookups = this.passes.map((pass, i) => gpu.programs.get(pass, this.fragment, this.programKeys[i], this.fallback));
    const programs = lookups.map((lookup) => lookup.entry);
    const fresh = lookups.find((lookup) => lookup.fresh)?.entry;
    this.stats.programBuilds = gpu.programs.builds;
    const next: RendererStatus = {
      normalMaps: textures.map((t) => t.normalMap),
      missingUniforms: [...new Set(this.passes.flatMap((pass, i) => (programs[i] ? missingUniforms(programs[i], pass.uniforms) : [])))],
      error: lookups.find((lookup) => lookup.error)?.error ?? null,
      fallback: lookups.some((lookup) => lookup.fallback),
      warnings: programs.flatMap((entry) => entry?.warnings ?? []),
      samplerClashes: programs.flatMap((entry) => (entry ? samplerClashes(entry.samplerUnits) : [])),
      lastBuildMs: fresh ? fresh.buildMs : this.status.lastBuildMs,
      contextLost: false,
    };
    if (!sameStatus(next, this.status)) this.report(next);
    // Nothing that builds, not even an earlier version: draw nothing, keep the last frame.
    if (programs.some((entry) => !entry)) return;

    this.fitCanvas();
    this.render(gpu, textures, items, programs as ProgramEntry[], this.canvas.width, this.canvas.height);
    if (this.scene.effects.overlay) this.drawOverlay(gpu, items);
    this.stats.frames++;
    this.onFrame();
  }

  /** Draws every pass into the bound framebuffer. */
  private render(gpu: GpuState, textures: PassTextures[], items: readonly DrawItem[], programs: ProgramEntry[], width: number, height: number): void {
    const { gl } = gpu;
    gl.viewport(0, 0, width, height);
    gl.disable(gl.SCISSOR_TEST);
    // A measurement's float target clears to zero, alpha 0: background no shaded pixel can be mistaken for.
    if (this.floatTarget) gl.clearColor(0, 0, 0, 0);
    else gl.clearColor(0.07, 0.08, 0.1, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.enable(gl.DEPTH_TEST);
    gl.enable(gl.CULL_FACE);
    gl.enable(gl.SCISSOR_TEST);
    const { view } = this.scene;
    viewProjection(this.viewProjection, view, width / Math.max(1, height));
    lightDirection(this.light, view);
    this.passes.forEach((pass, i) => {
      const built = programs[i];
      const x0 = Math.round(pass.from * width);
      const x1 = Math.round(pass.to * width);
      gl.scissor(x0, 0, x1 - x0, height);
      gl.useProgram(built.program);
      const u = built.uniforms;
      gl.uniformMatrix4fv(u.get('u_viewProjection') ?? null, false, this.viewProjection);
      gl.uniform3fv(u.get('u_lightDirection') ?? null, this.light);
      gl.uniform1f(u.get('u_ambient') ?? null, AMBIENT);
      if (pass.reads.colour) this.bind(UNIT.colour, gpu.colour.texture);
      if (pass.reads.normalMap) this.bind(UNIT.normals, textures[i].normalMap?.texture ?? null);
      if (pass.reads.errorImage) this.bind(UNIT.error, textures[i].errorImage?.texture ?? null);
      for (const item of items) {
        gl.uniformMatrix4fv(u.get('u_model') ?? null, false, item.model);
        const normal = u.get('u_normalMatrix');
        if (normal) gl.uniformMatrix3fv(normal, false, normalMatrixOf(this.normalMatrix, item.model));
        gpu.geometries.mesh(item.geometry).draw();
      }
    });
    gl.disable(gl.SCISSOR_TEST);
  }

  /** A function that draws the current plan now, for the measurements; throws if something is still on its way. */
  private frameNow(gpu: GpuState): { frame: () => void; width: number; height: number } {
    const textures = this.texturesFor(gpu);
    const items = this.source.items(this.scene.mesh);
    const programs = this.passes.map((pass, i) => gpu.programs.get(pass, this.fragment, this.programKeys[i], this.fallback).entry);
    if (!textures || !items || programs.some((p) => !p)) throw new Error('The scene is not ready to draw.');
    this.fitCanvas();
    const { width, height } = this.canvas;
    return { frame: () => this.render(gpu, textures, items, programs as ProgramEntry[], width, height), width, height };
  }

  /**
   * Renders the scene once into an RGBA32F target and reads it back: per pixel the shaded
   * normal (xyz) and the diffuse term (w), unclamped (the FLOAT_TARGET variant). The stability
   * check: every value must be finite. The background reads (0, 0, 0, 0). Needs EXT_color_buffer_float.
   */
  readFloatFrame(extraDefines: Readonly<Record<string, boolean>> = {}): { width: number; height: number; data: Float32Array } {
    const gpu = this.gpu;
    if (!gpu) throw new Error('No GL context.');
    const { gl } = gpu;
    this.floatTarget = { FLOAT_TARGET: true, ...extraDefines };
    this.replan();
    try {
      const { frame, width, height } = this.frameNow(gpu);
      const data = readFloatTarget(gl, width, height, frame);
      return { width, height, data };
    } finally {
      this.floatTarget = null;
      this.replan();
    }
  }

  /**
   * GPU time of `draws` frames of the scene drawn with extra defines (an accuracy variant),
   * into the canvas's framebuffer; the next ordinary frame redraws it.
   */
  async timeVariant(extraDefines: Readonly<Record<string, boolean>>, draws: number): Promise<Timing> {
    const gpu = this.gpu;
    if (!gpu) throw new Error('No GL context.');
    // The variant's plan holds only while its draws are issued (synchronously); the wait for
    // the query's result happens after the scene is back to normal.
    const restore = () => {
      this.floatTarget = null;
      this.replan();
    };
    this.floatTarget = { ...extraDefines };
    this.replan();
    try {
      const { frame } = this.frameNow(gpu);
      frame(); // warm-up: uploads, compilation, caches
      return await timeDraws(gpu.gl, () => {
        for (let i = 0; i < draws; i++) frame();
        restore();
      });
    } finally {
      restore();
      this.requestFrame();
    }
  }

  /** Draws a frame now, outside the animation frame (for timing). */
  drawNow(): void {
    this.draw();
  }

  /** Draws a frame now and reads the canvas back in the same task (the buffer is not preserved). */
  readCanvasPixels(): Uint8Array {
    this.draw();
    const gl = this.gl;
    const pixels = new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4);
    gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    return pixels;
  }

  /** The tangent frames over the whole canvas, transformed the way the mesh's shader does. */
  private drawOverlay(gpu: GpuState, items: readonly DrawItem[]): void {
    const { gl } = gpu;
    const { at, length, onTop } = this.scene.overlay;
    const overlay = gpu.geometries.overlayProgram();
    const u = overlay.uniforms;
    gl.useProgram(overlay.program);
    gl.uniformMatrix4fv(u.get('u_viewProjection') ?? null, false, this.viewProjection);
    gl.uniform1f(u.get('u_length') ?? null, length);
    if (onTop) gl.disable(gl.DEPTH_TEST);
    for (const item of items) {
      gl.uniformMatrix4fv(u.get('u_model') ?? null, false, item.model);
      const normal = this.scene.effects.normalMatrix ? normalMatrixOf(this.normalMatrix, item.model) : mat3.fromMat4(this.normalMatrix, item.model);
      gl.uniformMatrix3fv(u.get('u_normalMatrix') ?? null, false, normal);
      gpu.geometries.overlay(item.geometry, at).draw();
    }
    gl.enable(gl.DEPTH_TEST);
  }

  private bind(unit: number, texture: WebGLTexture | null): void {
    const gl = this.gl;
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, texture);
  }

  /** Matches the drawing buffer to the canvas's CSS size × devicePixelRatio. */
  private fitCanvas(): void {
    const ratio = window.devicePixelRatio || 1;
    const width = Math.max(1, Math.round(this.canvas.clientWidth * ratio));
    const height = Math.max(1, Math.round(this.canvas.clientHeight * ratio));
    if (this.canvas.width !== width) this.canvas.width = width;
    if (this.canvas.height !== height) this.canvas.height = height;
  }
}

function plan(scene: Scene, extra: Readonly<Record<string, boolean>> | null = null): PlannedPass[] {
  return planPasses(scene).map((pass) => {
    const defines = extra ? { ...pass.defines, ...extra } : pass.defines;
    return { ...pass, defines, key: defineLines(defines).join('\n') };
  });
}

/** Warnings compared by what they say, not by count: another cached program may warn as often about something else. */
const warningText = (warnings: readonly Diagnostic[]) => warnings.map((w) => `${w.at?.file ?? ''}:${w.at?.line ?? ''}:${w.message}`).join('\n');

function sameStatus(a: RendererStatus, b: RendererStatus): boolean {
  return a.error === b.error && a.fallback === b.fallback && a.contextLost === b.contextLost && a.lastBuildMs === b.lastBuildMs &&
    warningText(a.warnings) === warningText(b.warnings) && a.samplerClashes.join('|') === b.samplerClashes.join('|') &&
    a.normalMaps.length === b.normalMaps.length && a.normalMaps.every((t, i) => t === b.normalMaps[i]) &&
    a.missingUniforms.join('\n') === b.missingUniforms.join('\n');
}
