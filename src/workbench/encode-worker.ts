/**
 * The encoder's Worker (src/workbench/worker-core.ts has its logic): the map's Worker, which
 * decodes the map someone brought and makes each format from it in bands of rows, or a helper
 * that encodes the bands it is sent, so even a 4096×4096 map never blocks the page. Cancelling
 * is terminating the Workers; the page starts fresh ones.
 */
/// <reference lib="webworker" />
import { PhrasedError } from '../i18n/phrase';
import '../i18n/sections'; // every text: the readers' refusals are worded here
import { createEncoderWorker } from './worker-core';
import type { WorkerRequest, WorkerSetup } from './protocol';

declare const self: DedicatedWorkerGlobalScope;

/** Largest side accepted from an image file. */
const MAX_SIDE = 8192;

async function decodeImage(bytes: ArrayBuffer): Promise<{ width: number; height: number; rgba: Uint8Array }> {
  let bitmap: ImageBitmap;
  try {
    bitmap = await createImageBitmap(new Blob([bytes]), { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
  } catch {
    throw new PhrasedError({ key: 'file.notImage' });
  }
  const { width, height } = bitmap;
  if (width > MAX_SIDE || height > MAX_SIDE) {
    bitmap.close();
    throw new PhrasedError({ key: 'file.imageTooBig', vars: { width, height, max: MAX_SIDE } });
  }
  const canvas = new OffscreenCanvas(width, height);
  const context = canvas.getContext('2d', { willReadFrequently: true });
  if (!context) throw new PhrasedError({ key: 'file.noPixels' });
  context.drawImage(bitmap, 0, 0);
  bitmap.close();
  return { width, height, rgba: new Uint8Array(context.getImageData(0, 0, width, height).data.buffer) };
}

const handle = createEncoderWorker({ post: (message, transfer = []) => self.postMessage(message, transfer), decodeImage });
self.onmessage = (event: MessageEvent<WorkerRequest | WorkerSetup>) => handle(event.data);
