/**
 * The renderer: turns a Scene into GL work, on demand.
 *
 * - Draws one frame per `requestFrame()`, coalesced into the next animation frame; there is no
 *   loop, so an unchanged scene costs nothing. `stats.frames` counts the frames drawn.
 * - Builds one program per set of declared effects (cached by its #define text) and uploads a
 *   texture only when an effect needs it.
 * - Sets the sampler uniforms once per program, right after linking (unit 0 colour, unit 1
 *   normals), and reports any uniform it sets that the program lacks.
 * - Survives context loss: all GL objects are rebuilt from the CPU-side assets and scene.
 */
import { mat4, vec3 } from 'gl-matrix';
import { createContext } from '../gl/context';
import { GpuMesh } from '../gl/mesh';
import { buildProgram, missingUniforms, ShaderCompileError, type BuiltProgram } from '../gl/program';
import { queryCompressionSupport, uploadColourImage, uploadDDS, type CompressionSupport, type UploadedTexture } from '../gl/texture';
import { createCube } from '../mesh/cube';
import { computeFaceFrames } from '../mesh/face-tangents';
import { VERTEX_ATTRIBUTES, interleave } from '../mesh/vertex-layout';
import { composeShader, defineLines } from '../shader/compose';
import { CHUNKS, CUBE_FRAGMENT, CUBE_VERTEX } from '../shader/lesson-shaders';
import type { DDSImage } from '../texture/dds';
import { lightDirection, viewProjection } from './camera';
import { definesFor, normalMapFor, uniformsFor, type NormalMapName, type Scene } from './scene';

/** Where the renderer gets its CPU-side textures; it keeps them, to rebuild after a context loss. */
export interface TextureSource {
  /** The colour texture, already flipped for GL (v = 0 at the bottom). */
  colour: TexImageSource & { width: number; height: number };
  /** The normal map if it is loaded; null while it is on its way (the renderer then waits). */
  normalMap(name: NormalMapName): DDSImage | null;
}

export interface RendererStatus {
  /** How the normal map on screen reached the GPU, or null when no effect needs it. */
  normalMap: UploadedTexture | null;
  /** Uniforms the app sets that the current program does not declare. */
  missingUniforms: string[];
  /** The last program build failure, or null. While set, the last good program keeps drawing. */
  error: ShaderCompileError | null;
  contextLost: boolean;
}

export interface RendererOptions {
  canvas: HTMLCanvasElement;
  assets: TextureSource;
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
const IDENTITY = mat4.create();

function variantKey(scene: Scene): string {
  return defineLines(definesFor(scene.effects)).join('\n');
}

interface GpuState {
  gl: WebGL2RenderingContext;
  support: CompressionSupport;
  mesh: GpuMesh;
  programs: Map<string, BuiltProgram>;
  colour: UploadedTexture;
  normalMaps: Map<NormalMapName, UploadedTexture>;
}

export class Renderer {
  readonly stats: RendererStats = { frames: 0, programBuilds: 0, textureUploads: 0, contextRestores: 0 };
  private gpu: GpuState | null = null;
  private scene: Scene;
  /** The #define text of the scene's effects: the program cache's key. */
  private variantKey: string;
  private pending = 0;
  private lastGood: BuiltProgram | null = null;
  private status: RendererStatus = { normalMap: null, missingUniforms: [], error: null, contextLost: false };
  private readonly context: ReturnType<typeof createContext>;
  private readonly vertices: Float32Array;
  private readonly indices: Uint16Array;
  private readonly viewProjection = mat4.create();
  private readonly light = vec3.create();

  private readonly canvas: HTMLCanvasElement;
  private readonly assets: TextureSource;
  private readonly onStatus: (status: RendererStatus) => void;
  private readonly onFrame: () => void;

  constructor(options: RendererOptions) {
    this.canvas = options.canvas;
    this.assets = options.assets;
    this.onStatus = options.onStatus ?? (() => {});
    this.onFrame = options.onFrame ?? (() => {});
    const scene = options.scene;
    this.scene = scene;
    this.variantKey = variantKey(scene);
    // The lesson's start-up step: per-face N and T from positions and UVs, then one interleaved buffer.
    const cube = createCube();
    const frames = computeFaceFrames(cube);
    this.vertices = interleave({ positions: cube.positions, uvs: cube.uvs, ...frames });
    this.indices = cube.indices;
    this.context = createContext(this.canvas, {
      onLost: () => {
        cancelAnimationFrame(this.pending);
        this.pending = 0;
        this.gpu = null; // every GL object died with the context
        this.lastGood = null;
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

  get currentStatus(): Readonly<RendererStatus> {
    return this.status;
  }

  setScene(scene: Scene): void {
    this.scene = scene;
    this.variantKey = variantKey(scene);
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
    this.releaseGpu();
    this.context.dispose();
  }

  private init(gl: WebGL2RenderingContext): void {
    const colour = uploadColourImage(gl, this.assets.colour);
    this.gpu = {
      gl,
      support: queryCompressionSupport(gl),
      mesh: new GpuMesh(gl, this.vertices, this.indices),
      programs: new Map(),
      colour,
      normalMaps: new Map(),
    };
    this.stats.textureUploads++;
  }

  private releaseGpu(): void {
    const gpu = this.gpu;
    if (!gpu) return;
    gpu.mesh.dispose();
    for (const built of gpu.programs.values()) gpu.gl.deleteProgram(built.program);
    gpu.gl.deleteTexture(gpu.colour.texture);
    for (const texture of gpu.normalMaps.values()) gpu.gl.deleteTexture(texture.texture);
    this.gpu = null;
    this.lastGood = null;
  }

  private report(change: Partial<RendererStatus>): void {
    this.status = { ...this.status, ...change };
    this.onStatus(this.status);
  }

  /** The program for the scene's effects, built and cached on first use. */
  private programFor(gpu: GpuState): BuiltProgram | null {
    let built = gpu.programs.get(this.variantKey);
    if (!built) {
      const defines = definesFor(this.scene.effects);
      const vertex = composeShader({ name: CUBE_VERTEX.name, source: CUBE_VERTEX.source, chunks: CHUNKS, defines });
      const fragment = composeShader({ name: CUBE_FRAGMENT.name, source: CUBE_FRAGMENT.source, chunks: CHUNKS, defines });
      try {
        built = buildProgram(gpu.gl, {
          vertex,
          fragment,
          attributeLocations: Object.fromEntries(VERTEX_ATTRIBUTES.map((a) => [a.name, a.location])),
        });
      } catch (error) {
        if (!(error instanceof ShaderCompileError)) throw error;
        this.report({ error });
        return this.lastGood;
      }
      this.stats.programBuilds++;
      gpu.programs.set(this.variantKey, built);
      // Set once, at start-up of this variant: which texture unit each sampler reads.
      const { gl } = gpu;
      gl.useProgram(built.program);
      const colourSampler = built.uniforms.get('tex_diffuse');
      if (colourSampler) gl.uniform1i(colourSampler, 0);
      const normalSampler = built.uniforms.get('tex_normals');
      if (normalSampler) gl.uniform1i(normalSampler, 1);
    }
    if (built !== this.lastGood) {
      this.lastGood = built;
      this.report({ error: null, missingUniforms: missingUniforms(built, uniformsFor(this.scene.effects)) });
    }
    return built;
  }

  /** The scene's normal map on the GPU; null when it needs none; 'waiting' while it loads. */
  private normalMapTexture(gpu: GpuState): UploadedTexture | null | 'waiting' {
    const which = normalMapFor(this.scene.effects);
    if (!which) return null;
    let texture = gpu.normalMaps.get(which);
    if (!texture) {
      const image = this.assets.normalMap(which);
      if (!image) return 'waiting';
      texture = uploadDDS(gpu.gl, image, gpu.support);
      gpu.normalMaps.set(which, texture);
      this.stats.textureUploads++;
    }
    return texture;
  }

  private draw(): void {
    const gpu = this.gpu;
    if (!gpu || gpu.gl.isContextLost()) return;
    const { gl } = gpu;
    const normalMap = this.normalMapTexture(gpu);
    // Until the map arrives, draw nothing: the canvas keeps showing the last frame.
    // Whoever supplies the map asks for a frame when it lands.
    if (normalMap === 'waiting') return;
    if (normalMap !== this.status.normalMap) this.report({ normalMap });
    this.fitCanvas();
    const built = this.programFor(gpu);

    gl.viewport(0, 0, this.canvas.width, this.canvas.height);
    gl.clearColor(0.07, 0.08, 0.1, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    if (!built) return;
    gl.enable(gl.DEPTH_TEST);
    gl.enable(gl.CULL_FACE);
    gl.useProgram(built.program);

    const { view } = this.scene;
    viewProjection(this.viewProjection, view, this.canvas.width / Math.max(1, this.canvas.height));
    const u = built.uniforms;
    gl.uniformMatrix4fv(u.get('u_model') ?? null, false, IDENTITY);
    gl.uniformMatrix4fv(u.get('u_viewProjection') ?? null, false, this.viewProjection);
    gl.uniform3fv(u.get('u_lightDirection') ?? null, lightDirection(this.light, view));
    gl.uniform1f(u.get('u_ambient') ?? null, AMBIENT);

    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, gpu.colour.texture);
    gl.activeTexture(gl.TEXTURE1);
    gl.bindTexture(gl.TEXTURE_2D, normalMap?.texture ?? null);
    gpu.mesh.draw();
    this.stats.frames++;
    this.onFrame();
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
