/**
 * The timing harness's GL side: draws a probe (src/measure/probes.ts) as `draws` screen-filling
 * quads into an off-screen `size` × `size` target, so that the fragments, not the per-frame
 * fixed costs, are what a timing measures. It owns every GL object it makes (target, quads,
 * programs, textures) and deletes them in dispose(); between two probes it leaves the context
 * as the renderer expects it (default framebuffer, depth test and culling as they were).
 *
 * - Every fragment of every quad is shaded: no depth buffer, no culling, no blending.
 * - The quads carry the lesson's vertex type (a +Z normal, a +X tangent) and are drawn with
 *   identity matrices, so the lab's own shaders run unchanged; uv spans as many texels as the
 *   probe's sampling asks (TEXELS_PER_PIXEL), and each draw of a sample starts at another part
 *   of the texture, so a magnified sample walks across level 0 rather than rereading one corner.
 * - The normal maps are the lab's own variants tiled to 2048² (big-texture.ts), one texture
 *   per probe's `texture` key; the colour texture, which every lab probe samples alike, is the
 *   RGBA8 map itself as sRGB.
 */
import { readOnePixel } from '../gl/gpu-timer';
import { buildProgram, type BuiltProgram } from '../gl/program';
import { GpuMesh } from '../gl/mesh';
import { queryCompressionSupport, uploadColourImage, uploadDDS, uploadR8, type UploadedTexture } from '../gl/texture';
import * as decoders from '../texture/cpu-decoders';
import { LESSON_LAYOUT, VERTEX_ATTRIBUTES } from '../mesh/vertex-layout';
import { composeShader } from '../shader/compose';
import { CHUNKS, CUBE_FRAGMENT, CUBE_VERTEX, type ShaderFile } from '../shader/lesson-shaders';
import type { DDSImage } from '../texture/containers/dds';
import type { NormalFormat } from '../texture/normal-codec';
import { normalLengthMap } from '../texture/normals/length-map';
import { tileImage } from './big-texture';
import { TEXELS_PER_PIXEL, type Probe, type Sampling } from './probes';
import { CONSTANT_FRAGMENT, syntheticFragment } from './shaders';

/** The side the normal maps are tiled to. */
export const BIG_TEXTURE_SIDE = 2048;

export interface BenchTarget {
  /** The off-screen target's side, pixels. */
  size: number;
  /** Quads per sample, each covering the whole target. */
  draws: number;
}

/** Different uv origins a probe's quads take in turn (draw k uses quad k mod this). */
const QUAD_ORIGINS = 16;

/** How a format's big texture reached the GPU (compressed, or decoded on the CPU where the GPU cannot sample it). */
export interface BenchTexture {
  width: number;
  height: number;
  levels: number;
  path: UploadedTexture['path'];
  internalFormat: string;
  gpuBytes: number;
}

const ATTRIBUTES = Object.fromEntries(VERTEX_ATTRIBUTES.map((a) => [a.name, a.location]));
const IDENTITY4 = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
const IDENTITY3 = new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1]);
/** Towards the light, slightly off the quad's normal, so N·L varies with the map. */
const LIGHT = (() => {
  const l = [0.3, 0.5, 0.81];
  const n = Math.hypot(...l);
  return new Float32Array(l.map((c) => c / n));
})();

/** One quad over the whole target, its uv from `origin` across `span` (texture coordinates). */
function quad(origin: [number, number], span: number): Float32Array {
  const corners: Array<[number, number]> = [
    [0, 0],
    [1, 0],
    [1, 1],
    [0, 1],
  ];
  const out = new Float32Array(4 * LESSON_LAYOUT.floats);
  corners.forEach(([x, y], i) => {
    out.set([2 * x - 1, 2 * y - 1, 0, origin[0] + x * span, origin[1] + y * span, 0, 0, 1, 1, 0, 0], i * LESSON_LAYOUT.floats);
  });
  return out;
}
const QUAD_INDICES = new Uint16Array([0, 1, 2, 0, 2, 3]);

export class FragmentBench {
  private readonly programs = new Map<string, BuiltProgram>();
  private readonly maps = new Map<string, UploadedTexture>();
  private readonly quads = new Map<Sampling, GpuMesh[]>();
  private readonly colour: UploadedTexture;
  /** Toksvig's kept length of the big RGBA8 map, for the probes that read it (TOKSVIG); else null. */
  private readonly lengths: UploadedTexture | null = null;
  private readonly framebuffer: WebGLFramebuffer | null;
  private readonly target: WebGLTexture | null;
  readonly textures = new Map<NormalFormat, BenchTexture>();
  private disposed = false;
  /** Quads per sample (the harness may raise it so that the fixed cost stays small). */
  draws: number;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    private readonly options: BenchTarget,
    probes: readonly Probe[],
    /** The lab's variant of a format (any effort: the harness times the format, not the encoder). */
    mapOf: (format: NormalFormat) => DDSImage,
  ) {
    const { size } = options;
    this.draws = options.draws;
    this.target = gl.createTexture();
    this.framebuffer = gl.createFramebuffer();
    try {
      gl.bindTexture(gl.TEXTURE_2D, this.target);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, size, size);
      gl.bindFramebuffer(gl.FRAMEBUFFER, this.framebuffer);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, this.target, 0);
      const complete = gl.checkFramebufferStatus(gl.FRAMEBUFFER) === gl.FRAMEBUFFER_COMPLETE;
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      if (!complete) throw new Error('The timing target is incomplete.');
      const support = queryCompressionSupport(gl);
      const copies = new Map(probes.map((p) => [p.texture, p.format]));
      for (const [key, format] of copies) {
        const image = big(mapOf(format));
        const uploaded = uploadDDS(gl, image, support, decoders);
        this.maps.set(key, uploaded);
        this.textures.set(format, {
          width: image.width,
          height: image.height,
          levels: image.levels.length,
          path: image.format === 'rgba8' ? 'uncompressed' : uploaded.path,
          internalFormat: uploaded.internalFormat,
          gpuBytes: uploaded.gpuBytes,
        });
      }
      if (probes.some((p) => p.defines.TOKSVIG)) this.lengths = uploadR8(gl, normalLengthMap(big(mapOf('rgba8'))));
      const source = mapOf('rgba8').levels[0];
      this.colour = uploadColourImage(gl, new ImageData(new Uint8ClampedArray(source.data), source.width, source.height));
      const side = this.textures.get('rgba8')?.width ?? BIG_TEXTURE_SIDE; // every map is tiled from the same source
      for (const sampling of new Set(probes.map((p) => p.sampling))) {
        const span = (TEXELS_PER_PIXEL[sampling] * size) / side;
        // Draw k starts where draw k − 1's uv ended, across then down, wrapping (REPEAT).
        const tilesAcross = Math.max(1, Math.round(1 / span));
        this.quads.set(
          sampling,
          Array.from({ length: Math.min(QUAD_ORIGINS, tilesAcross * tilesAcross) }, (_, k) => {
            const origin: [number, number] = [(k % tilesAcross) * span, (Math.floor(k / tilesAcross) % tilesAcross) * span];
            return new GpuMesh(gl, quad(origin, span), QUAD_INDICES, LESSON_LAYOUT);
          }),
        );
      }
      for (const probe of probes) this.program(probe);
    } catch (error) {
      this.dispose();
      throw error;
    }
  }

  /** Fragments one sample of a probe shades (none for the empty probe). */
  fragments(probe: Probe): number {
    return probe.kind === 'empty' ? 0 : this.draws * this.options.size * this.options.size;
  }

  /** The probe's draws for one sample, as one call (what a timing query wraps). */
  draw(probe: Probe): void {
    const gl = this.gl;
    const built = this.program(probe);
    const depth = gl.isEnabled(gl.DEPTH_TEST),
      cull = gl.isEnabled(gl.CULL_FACE),
      blend = gl.isEnabled(gl.BLEND);
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.framebuffer);
    gl.viewport(0, 0, this.options.size, this.options.size);
    gl.disable(gl.DEPTH_TEST);
    gl.disable(gl.CULL_FACE);
    gl.disable(gl.BLEND);
    // The empty probe: the same calls, every fragment cut away before it is shaded.
    if (probe.kind === 'empty') {
      gl.enable(gl.SCISSOR_TEST);
      gl.scissor(0, 0, 0, 0);
    } else gl.disable(gl.SCISSOR_TEST);
    gl.useProgram(built.program);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, this.colour.texture);
    gl.activeTexture(gl.TEXTURE1);
    gl.bindTexture(gl.TEXTURE_2D, this.maps.get(probe.texture)?.texture ?? null);
    if (probe.defines.TOKSVIG) {
      gl.activeTexture(gl.TEXTURE2);
      gl.bindTexture(gl.TEXTURE_2D, this.lengths?.texture ?? null);
    }
    const quads = this.quads.get(probe.sampling) ?? [];
    for (let k = 0; k < this.draws; k++) quads[k % quads.length].draw();
    gl.disable(gl.SCISSOR_TEST);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    if (depth) gl.enable(gl.DEPTH_TEST);
    if (cull) gl.enable(gl.CULL_FACE);
    if (blend) gl.enable(gl.BLEND);
  }

  /** Reads one pixel of the target: returns once every draw into it is done (the fallback timer's end point). */
  readBack(): void {
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.framebuffer);
    readOnePixel(gl);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }

  /** Safe to call twice. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    const gl = this.gl;
    for (const built of this.programs.values()) gl.deleteProgram(built.program);
    for (const uploaded of this.maps.values()) gl.deleteTexture(uploaded.texture);
    for (const meshes of this.quads.values()) for (const mesh of meshes) mesh.dispose();
    if (this.colour) gl.deleteTexture(this.colour.texture);
    if (this.lengths) gl.deleteTexture(this.lengths.texture);
    gl.deleteFramebuffer(this.framebuffer);
    gl.deleteTexture(this.target);
    this.programs.clear();
    this.maps.clear();
    this.quads.clear();
  }

  private program(probe: Probe): BuiltProgram {
    const defines = probe.iterations === undefined ? probe.defines : { ...probe.defines, SYNTHETIC_ITERATIONS: probe.iterations };
    const fragment: ShaderFile =
      probe.kind === 'constant' ? CONSTANT_FRAGMENT : probe.kind === 'synthetic' ? syntheticFragment(CUBE_FRAGMENT) : CUBE_FRAGMENT;
    const key = `${fragment.name}\u0000${JSON.stringify(Object.entries(defines).sort())}`;
    const cached = this.programs.get(key);
    if (cached) return cached;
    const gl = this.gl;
    const built = buildProgram(gl, {
      vertex: composeShader({ name: CUBE_VERTEX.name, source: CUBE_VERTEX.source, chunks: CHUNKS, defines: probe.defines }),
      fragment: composeShader({ name: fragment.name, source: fragment.source, chunks: CHUNKS, defines }),
      attributeLocations: ATTRIBUTES,
    });
    this.programs.set(key, built);
    // Constant uniforms, set once: identity matrices, the light, the lesson's ambient and highlight.
    gl.useProgram(built.program);
    const u = built.uniforms;
    gl.uniformMatrix4fv(u.get('u_model') ?? null, false, IDENTITY4);
    gl.uniformMatrix4fv(u.get('u_viewProjection') ?? null, false, IDENTITY4);
    gl.uniformMatrix3fv(u.get('u_normalMatrix') ?? null, false, IDENTITY3);
    gl.uniform3fv(u.get('u_lightDirection') ?? null, LIGHT);
    gl.uniform1f(u.get('u_ambient') ?? null, 0.12);
    gl.uniform3f(u.get('u_cameraPosition') ?? null, 0, 0, 3);
    gl.uniform1f(u.get('u_shininess') ?? null, 32);
    gl.uniform1i(u.get('tex_diffuse') ?? null, 0);
    gl.uniform1i(u.get('tex_normals') ?? null, 1);
    gl.uniform1i(u.get('tex_normalLength') ?? null, 2);
    return built;
  }
}

/** The map tiled to BIG_TEXTURE_SIDE where it tiles in whole blocks; else the map as it is. */
function big(image: DDSImage): DDSImage {
  const factor = Math.round(BIG_TEXTURE_SIDE / Math.max(image.width, image.height));
  if (factor < 2) return image;
  try {
    return tileImage(image, factor);
  } catch {
    return image; // a map someone brought, of a size that does not tile in blocks: timed as it is
  }
}
