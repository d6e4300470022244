/**
 * The lesson's built-in assets (made by `npm run assets`, served from public/assets/). Relative
 * URLs, so the built site works from any sub-path or file host.
 */
import { ASSETS } from './assets/manifest';

export async function fetchAsset(name: string): Promise<Uint8Array> {
  const response = await fetch(new URL(`assets/${name}`, document.baseURI));
  if (!response.ok) throw new Error(`Could not load ${name} (HTTP ${response.status}).`);
  return new Uint8Array(await response.arrayBuffer());
}

/** The colour texture, flipped for GL (v = 0 at the bottom), like the DDS maps (src/texture/flip.ts). */
export async function loadColourTexture(): Promise<ImageBitmap> {
  const bytes = await fetchAsset(ASSETS.colour);
  return createImageBitmap(new Blob([bytes as BlobPart], { type: 'image/png' }), {
    imageOrientation: 'flipY',
    premultiplyAlpha: 'none',
    colorSpaceConversion: 'none',
  });
}
