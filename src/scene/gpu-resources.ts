/**
 * Every GL object the renderer draws with, for one context: meshes, the overlay, programs, the
 * colour texture and the normal maps. Made together when a context is had (or given back after
 * a loss), freed together; dispose() is safe to call twice.
 */
import { queryCompressionSupport, uploadColourImage, type CompressionSupport, type UploadedTexture } from '../gl/texture';
import { GeometryCache } from './geometry-cache';
import { OverlayRenderer } from './overlay-renderer';
import { ProgramCache } from './program-cache';
import { TextureCache } from './texture-cache';
import type { ColourImage } from './texture-source';

/** The texture unit each sampler reads, set once on every program right after it links. */
export const UNITS = { colour: 0, normals: 1, error: 2 } as const;

export class GpuResources {
  readonly support: CompressionSupport;
  readonly geometries: GeometryCache;
  readonly overlay: OverlayRenderer;
  readonly programs: ProgramCache;
  readonly textures: TextureCache;
  private colourTexture: UploadedTexture | null = null;
  private colourImage: ColourImage | null = null;

  constructor(readonly gl: WebGL2RenderingContext, colour: ColourImage | null, private readonly onUpload: () => void) {
    this.support = queryCompressionSupport(gl);
    this.geometries = new GeometryCache(gl);
    this.overlay = new OverlayRenderer(gl, this.geometries);
    this.programs = new ProgramCache(gl, [['tex_diffuse', UNITS.colour], ['tex_normals', UNITS.normals], ['tex_error', UNITS.error]]);
    this.textures = new TextureCache(gl, this.support, onUpload);
    this.setColour(colour);
  }

  /** The colour texture on the GPU; null until the source has one. */
  get colour(): UploadedTexture | null {
    return this.colourTexture;
  }

  /** Another map's colour texture: uploaded once, the old one deleted after (null: the old one stays). */
  setColour(colour: ColourImage | null): void {
    if (!colour || colour === this.colourImage) return;
    const texture = uploadColourImage(this.gl, colour);
    if (this.colourTexture) this.gl.deleteTexture(this.colourTexture.texture);
    this.colourTexture = texture;
    this.colourImage = colour;
    this.onUpload();
  }

  bind(unit: keyof typeof UNITS, texture: WebGLTexture | null): void {
    this.gl.activeTexture(this.gl.TEXTURE0 + UNITS[unit]);
    this.gl.bindTexture(this.gl.TEXTURE_2D, texture);
  }

  dispose(): void {
    this.geometries.dispose();
    this.overlay.dispose();
    this.programs.dispose();
    this.textures.clear();
    if (this.colourTexture) this.gl.deleteTexture(this.colourTexture.texture);
    this.colourTexture = null;
    this.colourImage = null;
  }
}
