/**
 * The lesson's built-in assets (made by `npm run assets`, served from public/assets/), fetched
 * when a scene first needs them: the colour texture at start, each normal map only once an
 * effect reads it. Relative URLs, so the built site works from any sub-path or file host.
 */
import { ASSETS } from './assets/manifest';
import type { NormalMapName } from './scene/scene';
import { readDDS, type DDSImage } from './texture/dds';

async function fetchBytes(name: string): Promise<Uint8Array> {
  const response = await fetch(new URL(`assets/${name}`, document.baseURI));
  if (!response.ok) throw new Error(`Could not load ${name} (HTTP ${response.status}).`);
  return new Uint8Array(await response.arrayBuffer());
}

const NORMAL_MAP_FILES: Readonly<Record<NormalMapName, string>> = {
  bc1: ASSETS.normalBC1,
  'bc1-xy': ASSETS.normalBC1XY,
};

export class LessonAssets {
  private readonly normalMaps = new Map<NormalMapName, DDSImage>();
  private readonly loading = new Map<NormalMapName, Promise<DDSImage>>();
  /** Called when a normal map asked for has arrived, or failed to. */
  onNormalMapSettled: (name: NormalMapName, error: Error | null) => void = () => {};

  private constructor(
    /** The colour texture, flipped for GL (v = 0 at the bottom), like the DDS maps (src/texture/flip.ts). */
    readonly colour: ImageBitmap,
  ) {}

  static async load(): Promise<LessonAssets> {
    const bytes = await fetchBytes(ASSETS.colour);
    const colour = await createImageBitmap(new Blob([bytes as BlobPart], { type: 'image/png' }), {
      imageOrientation: 'flipY',
      premultiplyAlpha: 'none',
      colorSpaceConversion: 'none',
    });
    return new LessonAssets(colour);
  }

  /** The map if it is here; otherwise starts fetching it (once) and returns null. */
  normalMap(name: NormalMapName): DDSImage | null {
    const ready = this.normalMaps.get(name);
    if (ready) return ready;
    void this.ensureNormalMap(name).catch(() => {});
    return null;
  }

  ensureNormalMap(name: NormalMapName): Promise<DDSImage> {
    let pending = this.loading.get(name);
    if (!pending) {
      pending = fetchBytes(NORMAL_MAP_FILES[name]).then(readDDS);
      this.loading.set(name, pending);
      pending.then(
        (image) => {
          this.normalMaps.set(name, image);
          this.onNormalMapSettled(name, null);
        },
        (error: unknown) => {
          this.loading.delete(name); // a later ask may try again
          this.onNormalMapSettled(name, error instanceof Error ? error : new Error(String(error)));
        },
      );
    }
    return pending;
  }
}
