/**
 * The normal maps and error pictures on the GPU, one texture per format, each remembered with
 * the CPU image it came from: when the source hands over a new image for a format (a map
 * measured at another effort, a map the user brought), the old texture is deleted and the new
 * one uploaded. Nothing is uploaded that no pass reads.
 *
 * A normal map is also remembered with the compression support it was uploaded under: when that
 * changes (another device profile hides other extensions), the same image is uploaded again, as
 * compressed blocks or decoded on the CPU, whichever the support now allows.
 * The CPU decoders (a GPU without a format's extension, ETC2 RGB always) and BC7's flip are not
 * part of the first load: the first upload that needs them loads src/texture/cpu-decoders.ts and
 * waits for it as for a map on its way (forPasses gives null, `onLoaded` asks for a frame).
 */
import {
  needsCPUDecoders,
  uploadDDS,
  uploadR8,
  uploadRGBA,
  type CompressionSupport,
  type CPUDecoders,
  type UploadedTexture,
} from '../gl/texture';
import type { DDSImage } from '../texture/containers/dds';
import type { NormalFormat } from '../texture/normal-formats/registry';
import { normalLengthMap } from '../texture/normals/length-map';
import { REFERENCE_FORMAT, type Pass } from './scene';
import type { TextureSource } from './texture-source';

export interface PassTextures {
  normalMap: UploadedTexture | null;
  errorImage: UploadedTexture | null;
  /** Toksvig's kept length (src/texture/normals/length-map.ts), made from the RGBA8 map, for a pass that reads it; else absent. */
  normalLength?: UploadedTexture | null;
}

export class TextureCache {
  private readonly normalMaps = new Map<NormalFormat, { image: DDSImage; how: CompressionSupport | null; texture: UploadedTexture }>();
  private readonly errorImages = new Map<NormalFormat, { image: Uint8Array; how: CompressionSupport | null; texture: UploadedTexture }>();
  /** The one kept-length texture, keyed by the RGBA8 map it was made from (a new map, a new texture). */
  private readonly lengths = new Map<NormalFormat, { image: DDSImage; how: CompressionSupport | null; texture: UploadedTexture }>();
  private decoders: CPUDecoders | null = null;
  private decodersLoad: Promise<void> | null = null;
  /** Why the decoders' module could not be loaded; the next upload that needs them throws it. */
  private decodersFailed: Error | null = null;

  constructor(
    private readonly gl: WebGL2RenderingContext,
    private support: CompressionSupport,
    private readonly onUpload: () => void = () => {},
    /** The CPU decoders have come (or failed to): draw again. */
    private readonly onLoaded: () => void = () => {},
  ) {}

  /** The support from now on (queried again after a change of device profile): normal maps uploaded under another are uploaded anew when next read. */
  setSupport(support: CompressionSupport): void {
    this.support = support;
  }

  /** Settles once the CPU decoders are loaded, for whoever waits on them (the tests); starts the load. */
  loadDecoders(): Promise<void> {
    this.decodersLoad ??= import('../texture/cpu-decoders').then(
      (module) => {
        this.decoders = module;
        this.onLoaded();
      },
      (error: unknown) => {
        this.decodersFailed = error instanceof Error ? error : new Error(String(error));
        this.onLoaded();
      },
    );
    return this.decodersLoad;
  }

  /** Every texture the passes read, uploading what is new; null while one is still on its way. */
  forPasses(passes: readonly Pass[], source: TextureSource): PassTextures[] | null {
    const out: PassTextures[] = [];
    for (const pass of passes) {
      let normalMap: UploadedTexture | null = null;
      let errorImage: UploadedTexture | null = null;
      if (pass.format && pass.reads.normalMap) {
        const image = source.normalMap(pass.format);
        if (!image) return null;
        const support = this.support;
        const entry = this.normalMaps.get(pass.format);
        if ((entry?.image !== image || entry.how !== support) && !this.decoders && needsCPUDecoders(image, support)) {
          if (this.decodersFailed) throw this.decodersFailed;
          void this.loadDecoders();
          return null;
        }
        normalMap = this.cached(this.normalMaps, pass.format, image, support, () => uploadDDS(this.gl, image, support, this.decoders));
      }
      if (pass.format && pass.reads.errorImage) {
        const image = source.errorImage(pass.format);
        if (!image) return null;
        // RGBA8 whatever the support: no need to upload it again when that changes.
        errorImage = this.cached(this.errorImages, pass.format, image.rgba, null, () => uploadRGBA(this.gl, image, { nearest: true }));
      }
      if (pass.reads.normalLength) {
        const image = source.normalMap(REFERENCE_FORMAT);
        if (!image) return null;
        // Made once per map: by the source where it can (off this thread; null until it comes), else here.
        const fresh = this.lengths.get(REFERENCE_FORMAT)?.image !== image;
        const lengthMap = !fresh ? null : source.normalLength ? source.normalLength(image) : normalLengthMap(image);
        if (fresh && !lengthMap) return null;
        const normalLength = this.cached(this.lengths, REFERENCE_FORMAT, image, null, () => uploadR8(this.gl, lengthMap!));
        out.push({ normalMap, errorImage, normalLength });
      } else out.push({ normalMap, errorImage });
    }
    return out;
  }

  /** Deletes every texture (a new source); safe to call twice. */
  clear(): void {
    for (const entry of [...this.normalMaps.values(), ...this.errorImages.values(), ...this.lengths.values()])
      this.gl.deleteTexture(entry.texture.texture);
    this.normalMaps.clear();
    this.errorImages.clear();
    this.lengths.clear();
  }

  /** The texture made from `image` under `how`, uploading it (and dropping the one it replaces) if either is new. */
  private cached<T>(
    cache: Map<NormalFormat, { image: T; how: CompressionSupport | null; texture: UploadedTexture }>,
    format: NormalFormat,
    image: T,
    how: CompressionSupport | null,
    upload: () => UploadedTexture,
  ): UploadedTexture {
    const entry = cache.get(format);
    if (entry?.image === image && entry.how === how) return entry.texture;
    // Upload first: if it throws, the cache still holds a live texture, never a deleted one.
    const texture = upload();
    if (entry) this.gl.deleteTexture(entry.texture.texture);
    cache.set(format, { image, how, texture });
    this.onUpload();
    return texture;
  }
}
