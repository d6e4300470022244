/**
 * The lesson's built-in assets (made by `npm run assets`, served from public/assets/). Relative
 * URLs, so the built site works from any sub-path or file host.
 */
import { ASSETS } from './assets/manifest';
import { PhrasedError } from './i18n/phrase';
import { NOT_OFFLINE_HEADER } from './offline/lesson-files';

/** Files the service worker said this device does not hold, while the network is gone; and who is told. */
const notOffline: string[] = [];
let tellNotOffline: ((name: string) => void) | null = null;

/** `listener` hears of every file of the lesson that could not come offline, those before it too (the page says so once it is built). */
export function onNotOffline(listener: (name: string) => void): void {
  tellNotOffline = listener;
  for (const name of notOffline.splice(0)) listener(name);
}

export async function fetchAsset(name: string): Promise<Uint8Array> {
  const response = await fetch(new URL(`assets/${name}`, document.baseURI));
  // The service worker's answer for a file of the lesson this device has never fetched, with the network gone.
  if (response.headers.has(NOT_OFFLINE_HEADER)) {
    if (tellNotOffline) tellNotOffline(name);
    else notOffline.push(name);
    throw new PhrasedError({ key: 'offline.notYet', vars: { name } });
  }
  if (!response.ok) throw new PhrasedError({ key: 'page.assetFailed', vars: { name, status: response.status } });
  return new Uint8Array(await response.arrayBuffer());
}

/** A colour texture, flipped for GL (v = 0 at the bottom), like the DDS maps (src/texture/flip.ts). */
export async function loadColourTexture(name: string = ASSETS.colour): Promise<ImageBitmap> {
  const bytes = await fetchAsset(name);
  return createImageBitmap(new Blob([bytes as BlobPart], { type: 'image/png' }), {
    imageOrientation: 'flipY',
    premultiplyAlpha: 'none',
    colorSpaceConversion: 'none',
  });
}

/** An RGBA PNG's pixels exactly as stored, rows top first (no colour conversion, no premultiplication). */
export async function fetchPixels(name: string): Promise<Uint8Array> {
  const bitmap = await createImageBitmap(new Blob([(await fetchAsset(name)) as BlobPart], { type: 'image/png' }), {
    premultiplyAlpha: 'none',
    colorSpaceConversion: 'none',
  });
  const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
  const context = canvas.getContext('2d', { willReadFrequently: true });
  if (!context) throw new PhrasedError({ key: 'page.assetNoPixels', vars: { name } });
  context.drawImage(bitmap, 0, 0);
  bitmap.close();
  return new Uint8Array(context.getImageData(0, 0, canvas.width, canvas.height).data.buffer);
}
