/**
 * Every GL object the renderer draws with, for one context: meshes, the overlay, programs, the
 * colour texture and the normal maps. Made together when a context is had (or given back after
 * a loss), freed together; dispose() is safe to call twice.
 */
import { queryCompressionSupport, uploadColourImage, type CompressionSupport, type UploadedTexture } from '../gl/texture';
import type { DifferenceView } from './difference-view';
import { GeometryCache } from './geometry-cache';
import { OverlayRenderer } from './overlay';
import { ProgramCache } from './program-cache';
import { TextureCache } from './texture-cache';
import type { ColourImage } from './texture-source';

/**
 * The texture unit each sampler reads, set once on every program right after it links. The
 * difference view's two frames sit on units of their own, which no cube shader reads.
 */
export const UNITS = { colour: 0, normals: 1, error: 2, shown: 3, reference: 4, lengths: 5 } as const;

export class GpuResources {
  /** What the context samples compressed, as its extensions answer now (a device profile may hide some). */
  support: CompressionSupport;
  readonly geometries: GeometryCache;
  readonly overlay: OverlayRenderer;
  readonly programs: ProgramCache;
  readonly textures: TextureCache;
  private colourTexture: UploadedTexture | null = null;
  private colourImage: ColourImage | null = null;
  /** Why the difference view's code could not be loaded, if it could not. */
  failed: Error | null = null;
  private differenceView: DifferenceView | null = null;
  private differenceLoad: Promise<void> | null = null;
  private disposed = false;
  private readonly anisotropic: EXT_texture_filter_anisotropic | null;
  /** The most anisotropic filtering the context allows; 0 without EXT_texture_filter_anisotropic. */
  readonly maxAnisotropy: number;

  /** `onLoaded`: code a frame waited for has come (the CPU decoders): draw again. */
  constructor(
    readonly gl: WebGL2RenderingContext,
    colour: ColourImage | null,
    private readonly onUpload: () => void,
    onLoaded: () => void = () => {},
  ) {
    this.support = queryCompressionSupport(gl);
    this.anisotropic = gl.getExtension('EXT_texture_filter_anisotropic');
    this.maxAnisotropy = this.anisotropic ? (gl.getParameter(this.anisotropic.MAX_TEXTURE_MAX_ANISOTROPY_EXT) as number) : 0;
    this.geometries = new GeometryCache(gl);
    this.overlay = new OverlayRenderer(gl, this.geometries);
    this.programs = new ProgramCache(gl, [
      ['tex_diffuse', UNITS.colour],
      ['tex_normals', UNITS.normals],
      ['tex_error', UNITS.error],
      ['tex_normalLength', UNITS.lengths],
    ]);
    this.textures = new TextureCache(gl, this.support, onUpload, () => {
      if (!this.disposed) onLoaded();
    });
    this.setColour(colour);
  }

  /**
   * Asks the context again which compression extensions it has (after a change of device
   * profile); the normal maps are uploaded again, the way that support allows, when next drawn.
   */
  querySupport(): void {
    this.support = queryCompressionSupport(this.gl);
    this.textures.setSupport(this.support);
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

  /**
   * The difference view's targets and program, made the first time the view is drawn; null while
   * its code is still loading (it is not part of the first load), and `loaded` is called once it
   * has come. Should it fail to load, `failed` is set and the view is drawn without it.
   */
  difference(loaded: () => void): DifferenceView | null {
    if (this.differenceView || this.failed) return this.differenceView;
    this.differenceLoad ??= import('./difference-view').then(
      ({ DifferenceView }) => {
        if (this.disposed) return;
        this.differenceView = new DifferenceView(this.gl, { shown: UNITS.shown, reference: UNITS.reference });
        loaded();
      },
      (error: unknown) => {
        this.failed = error instanceof Error ? error : new Error(String(error));
        loaded();
      },
    );
    return null;
  }

  /** Sets the bound texture's anisotropic filtering (1: off), within the context's maximum; nothing without the extension. */
  filterAnisotropic(degree: number): void {
    if (!this.anisotropic) return;
    const value = Math.max(1, Math.min(this.maxAnisotropy, degree));
    this.gl.texParameterf(this.gl.TEXTURE_2D, this.anisotropic.TEXTURE_MAX_ANISOTROPY_EXT, value);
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
    this.differenceView?.dispose();
    this.differenceView = null;
    this.disposed = true;
    if (this.colourTexture) this.gl.deleteTexture(this.colourTexture.texture);
    this.colourTexture = null;
    this.colourImage = null;
  }
}
