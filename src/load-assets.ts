/**
 * Fetches the lesson's built-in assets (made by `npm run assets`, served from public/assets/).
 * Relative URLs, so the built site works from any sub-path or file host.
 */
import { ASSETS } from './assets/manifest';
import type { LessonAssets } from './scene/renderer';
import { readDDS } from './texture/dds';

async function fetchBytes(name: string): Promise<Uint8Array> {
  const url = new URL(`assets/${name}`, document.baseURI);
  const response = await fetch(url);
  if (!response.ok) throw new Error(`Could not load ${name} (HTTP ${response.status}).`);
  return new Uint8Array(await response.arrayBuffer());
}

export async function loadLessonAssets(): Promise<LessonAssets> {
  const [colourBytes, bc1, bc1xy] = await Promise.all([
    fetchBytes(ASSETS.colour),
    fetchBytes(ASSETS.normalBC1),
    fetchBytes(ASSETS.normalBC1XY),
  ]);
  // Flipped here, so v = 0 is the picture's bottom row, as for the DDS maps (src/texture/flip.ts).
  const colour = await createImageBitmap(new Blob([colourBytes as BlobPart], { type: 'image/png' }), {
    imageOrientation: 'flipY',
    premultiplyAlpha: 'none',
    colorSpaceConversion: 'none',
  });
  return { colour, normalMaps: { bc1: readDDS(bc1), 'bc1-xy': readDDS(bc1xy) } };
}
