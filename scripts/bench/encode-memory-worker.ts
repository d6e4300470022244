/**
 * One thread of scripts/bench/encode-memory.ts: the page's encoder Worker logic (worker-core.ts) in a
 * worker_thread, sampling its own memory (this thread's JS heap in use plus its ArrayBuffers,
 * which Node counts per thread) wherever the logic may peak, after a full collection (`live`)
 * or as allocated; or, as `whole`, the page's way before the pool: the whole level as float
 * normals and analyseVariant on it.
 */
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import { parentPort, workerData } from 'node:worker_threads';
import { PNG } from 'pngjs';
import { decodeNormalsRGBA8 } from '../../src/texture/normals/normal-map';
import { analyseVariant } from '../../src/workbench/analyse';
import { createEncoderWorker } from '../../src/workbench/worker-core';
import type { WorkerRequest, WorkerSetup } from '../../src/workbench/protocol';

if (!parentPort) throw new Error('encode-memory-worker runs as a worker thread.');
const port = parentPort;
// A full collection on demand, without --expose-gc on the command line: the flag set now, and a
// fresh context made after it has `gc`.
setFlagsFromString('--expose-gc');
const gc = (globalThis as { gc?: () => void }).gc ?? (runInNewContext('gc') as () => void);
const sample = () => {
  const m = process.memoryUsage();
  return m.heapUsed + m.arrayBuffers;
};
let peak = 0;
const { mode, probing } = workerData as { mode: 'page' | 'whole'; probing: 'live' | 'allocated' | 'none' };
/** `live` collects before each sample (what is held), `allocated` does not (garbage included). */
const probe =
  probing === 'none'
    ? undefined
    : () => {
        if (probing === 'live') gc();
        const now = sample();
        if (now > peak) peak = now;
      };

/** The page decodes with createImageBitmap; here pngjs gives the same RGBA8 rows. */
async function decodeImage(bytes: ArrayBuffer) {
  await Promise.resolve();
  const png = PNG.sync.read(Buffer.from(bytes));
  return { width: png.width, height: png.height, rgba: new Uint8Array(png.data.buffer, png.data.byteOffset, png.data.byteLength) };
}

export type MemoryQuery = { type: 'memory'; reset: boolean };
export type WholeRequest = { type: 'whole'; rgba: Uint8Array; width: number; height: number; format: 'bc1'; quality: 'fast' | 'high' };

const handle =
  mode === 'whole'
    ? null
    : createEncoderWorker({
        post: (message, transfer = []) => {
          probe?.();
          port.postMessage(message, transfer as never);
        },
        decodeImage,
        probe,
      });

port.on('message', (message: WorkerRequest | WorkerSetup | MemoryQuery | WholeRequest) => {
  if (message.type === 'memory') {
    // Collect first (twice, a task apart), so that "now" is what is held, not what awaits collection.
    gc();
    setTimeout(() => {
      gc();
      const now = sample();
      port.postMessage({ type: 'memory', now, peak: Math.max(peak, now) });
      if (message.reset) peak = now;
    }, 20);
    return;
  }
  if (message.type === 'whole') {
    const started = performance.now();
    const field = decodeNormalsRGBA8(message.rgba, message.width, message.height, 'rgb');
    probe?.();
    const result = analyseVariant(field, message.format, { quality: message.quality, onProgress: probe });
    probe?.();
    port.postMessage({ type: 'whole-done', ms: performance.now() - started, bytes: result.dds.length });
    return;
  }
  probe?.();
  handle!(message);
});
