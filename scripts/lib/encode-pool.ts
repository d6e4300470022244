/**
 * The CLI's encode over every core: the bands of src/texture/encode-rows.ts handed to a pool
 * of worker_threads, joined in order, so the bytes are those of one thread (tested in
 * tests/unit/scripts/encode-pool.test.ts). The source normals sit in one SharedArrayBuffer that every
 * thread reads; each band's result comes back transferred.
 */
import { availableParallelism } from 'node:os';
import { Worker } from 'node:worker_threads';
import type { BC1Objective } from '../../src/texture/codecs/bc1/bc1-encoder';
import type { DDSImage } from '../../src/texture/containers/dds';
import { finishBands, planBands, type BandResult } from '../../src/texture/encode-rows';
import type { EncodeQuality, NormalFormat } from '../../src/texture/normal-codec';
import type { NormalField } from '../../src/texture/normals/normal-map';
import '../../src/i18n/sections'; // every text, for the messages this tool prints

export interface PoolEncodeOptions {
  format: NormalFormat;
  quality?: EncodeQuality;
  objective?: BC1Objective;
  mips?: boolean;
  /** Threads; default every core the machine reports, at most 16. */
  threads?: number;
  /** Level-0 rows per band (default 64, fewer when that leaves a thread idle). */
  bandRows?: number;
  onProgress?: (fraction: number) => void;
  signal?: AbortSignal;
  /** Threads already started (for several encodes in a row); else started and closed here. */
  pool?: EncodePool;
}

/** Started worker_threads, kept for several encodes: starting one costs tsx's compile of it. */
export class EncodePool {
  readonly workers: Worker[];
  constructor(threads = defaultThreads()) {
    this.workers = Array.from({ length: Math.max(1, Math.floor(threads)) }, () => new Worker(WORKER_SOURCE, { eval: true }));
  }

  async close(): Promise<void> {
    await Promise.all(this.workers.map((w) => w.terminate()));
  }
}

export interface BandTask {
  width: number;
  height: number;
  mips: boolean;
  bandRows: number;
  band: number;
  format: NormalFormat;
  quality: EncodeQuality;
  objective: BC1Objective;
  normals: Float32Array;
}

/**
 * Each thread registers tsx's loader before importing its module, so it runs this TypeScript as
 * `npm run encode` itself does (a worker does not inherit the parent's loader hooks).
 */
const WORKER_SOURCE = `import('tsx/esm/api').then((tsx) => { tsx.register(); return import(${JSON.stringify(new URL('./encode-pool-worker.ts', import.meta.url).href)}); })`;

export function defaultThreads(): number {
  return Math.max(1, Math.min(16, availableParallelism()));
}

/**
 * Rows per band for `threads` threads: `bandRows` (default 64), halved (to 16 at the least) until
 * every thread gets four, for an even finish. Not to 8: a band of 8 rows makes only levels 0 and
 * 1, and the rest of the chain falls to the stitch, one thread after the last band (about 7 % of
 * one thread's time at 512²), which costs more than the uneven finish of fewer bands saves
 * (docs/benchmarks/multi-core.md: at 16 threads, 512² DXT1 `high` replays at 5.4–5.9× with 8-row
 * bands and 7.1–8.2× with 16-row ones).
 */
export function poolBandRows(height: number, threads: number, bandRows = 64): number {
  let rows = bandRows;
  while (rows > 16 && Math.ceil(height / rows) < 4 * threads) rows >>= 1;
  return rows;
}

/** Encodes on `threads` worker_threads; resolves to the same image encodeNormalMap gives. */
export async function encodeOnThreads(field: NormalField, options: PoolEncodeOptions): Promise<DDSImage> {
  const threads = Math.max(1, Math.floor(options.threads ?? options.pool?.workers.length ?? defaultThreads()));
  const plan = planBands(field.width, field.height, {
    mips: options.mips,
    bandRows: poolBandRows(field.height, threads, options.bandRows),
  });
  const shared = new Float32Array(new SharedArrayBuffer(field.normals.byteLength));
  shared.set(field.normals);
  const quality = options.quality ?? 'high';
  const objective = options.objective ?? 'mean';
  const results: BandResult[] = [];
  const progress = new Float64Array(plan.bands.length);
  const report = () => {
    let done = 0;
    plan.bands.forEach(([y0, y1], b) => (done += progress[b] * (y1 - y0)));
    options.onProgress?.(done / field.height);
  };
  let next = 0;
  const pool = options.pool ?? new EncodePool(threads);
  const listeners: Array<() => void> = [];
  try {
    await new Promise<void>((resolve, reject) => {
      let running = 0;
      const abort = () => reject(new Error('Encoding was cancelled.'));
      if (options.signal?.aborted) return abort();
      options.signal?.addEventListener('abort', abort, { once: true });
      const feed = (worker: Worker) => {
        if (next >= plan.bands.length) {
          if (--running === 0) resolve();
          return;
        }
        const band = next++;
        const task: BandTask = {
          width: field.width,
          height: field.height,
          mips: options.mips !== false,
          bandRows: plan.bandRows,
          band,
          format: options.format,
          quality,
          objective,
          normals: shared,
        };
        worker.postMessage(task);
      };
      for (const worker of pool.workers.slice(0, Math.min(threads, plan.bands.length))) {
        running++;
        const onMessage = (message: { type: 'progress'; band: number; fraction: number } | { type: 'done'; result: BandResult }) => {
          if (message.type === 'progress') {
            progress[message.band] = message.fraction;
            report();
            return;
          }
          progress[message.result.band] = 1;
          report();
          results.push(message.result);
          feed(worker);
        };
        worker.on('message', onMessage);
        worker.on('error', reject);
        listeners.push(() => {
          worker.off('message', onMessage);
          worker.off('error', reject);
        });
        feed(worker);
      }
    });
  } finally {
    listeners.forEach((remove) => remove());
    if (!options.pool) await pool.close();
  }
  return finishBands(plan, results, { format: options.format, quality, objective });
}
