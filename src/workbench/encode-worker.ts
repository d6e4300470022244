/**
 * The encoder's Worker: decodes the map someone brought, encodes and measures one format at a
 * time, and reports progress, so even a 4096×4096 map never blocks the page. Cancelling is
 * terminating this Worker; the page starts a fresh one.
 */
/// <reference lib="webworker" />
import { builtInNormals } from '../assets/built-in';
import { PhrasedError } from '../i18n/phrase';
import '../i18n/sections'; // every text: the readers' refusals are worded here
import { decodeNormalsRGBA8, type NormalField } from '../texture/normal-map';
import { analyseVariant, normalsFromDDS } from './analyse';
import type { SourceFile, WorkerReply, WorkerRequest } from './protocol';

declare const self: DedicatedWorkerGlobalScope;

/** Largest side accepted from an image file. */
const MAX_SIDE = 8192;

let source: NormalField | null = null;

function reply(message: WorkerReply, transfer: Transferable[] = []): void {
  self.postMessage(message, transfer);
}

async function decode(file: SourceFile): Promise<NormalField> {
  if (file.kind === 'built-in') return builtInNormals(file.id, file.width);
  if (file.kind === 'dds') return normalsFromDDS(new Uint8Array(file.bytes));
  let bitmap: ImageBitmap;
  try {
    bitmap = await createImageBitmap(new Blob([file.bytes]), { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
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
  const rgba = new Uint8Array(context.getImageData(0, 0, width, height).data.buffer);
  return decodeNormalsRGBA8(rgba, width, height, 'rgb');
}

async function handle(request: WorkerRequest): Promise<void> {
  try {
    if (request.type === 'load') {
      source = await decode(request.source);
      reply({ type: 'loaded', id: request.id, width: source.width, height: source.height });
      return;
    }
    if (!source) throw new PhrasedError({ key: 'workbench.noMap' });
    let lastReport = 0;
    const result = analyseVariant(source, request.format, {
      quality: request.quality,
      given: request.given ? new Uint8Array(request.given) : undefined,
      onProgress: (fraction) => {
        const now = performance.now();
        if (now - lastReport > 50 || fraction === 1) {
          lastReport = now;
          reply({ type: 'progress', id: request.id, fraction });
        }
      },
    });
    const dds = result.dds.slice().buffer;
    const errorImage = result.errorImage.buffer as ArrayBuffer;
    reply(
      { type: 'variant', id: request.id, format: result.format, dds, stats: result.stats, byTilt: result.byTilt, errorImage, encodeMs: result.encodeMs, quality: result.quality },
      [dds, errorImage],
    );
  } catch (error) {
    const phrase = error instanceof PhrasedError ? error.phrase : undefined;
    reply({ type: 'failed', id: request.id, message: error instanceof Error ? error.message : String(error), phrase });
  }
}

// One request at a time, in the order sent: a load must finish before the analyses after it.
let queue = Promise.resolve();
self.onmessage = (event: MessageEvent<WorkerRequest>) => {
  queue = queue.then(() => handle(event.data));
};
