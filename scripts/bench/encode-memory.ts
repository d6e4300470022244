/**
 * `npx tsx scripts/bench/encode-memory.ts`: the workbench's encode of a large map with the
 * page's own code (EncoderClient, worker-core.ts) on worker_threads in place of Workers: how
 * much memory each Worker holds at most, against the page's way before the pool (the whole
 * level as float normals, analyseVariant), and the wall time with and without helpers.
 *
 * Memory is what each thread samples of itself, process.memoryUsage() heapUsed + arrayBuffers
 * (Node counts both per thread), at every message and wherever the logic may peak (every few
 * block rows of a band, as bands arrive, in the join): allocated, so garbage not yet collected
 * counts too. A browser's Worker holds the same arrays (performance.measureUserAgentSpecificMemory
 * is not available headless).
 *   SIDE=4096 HELPERS=2 QUALITY=fast RUNS=3 npx tsx scripts/bench/encode-memory.ts
 */
import { availableParallelism, loadavg } from 'node:os';
import { fileURLToPath } from 'node:url';
import { Worker } from 'node:worker_threads';
import { PNG } from 'pngjs';
import { testMap } from '../../src/assets/test-maps';
import { encodeNormalsRGBA8 } from '../../src/texture/normals/normal-map';
import { EncoderClient } from '../../src/workbench/encoder-client';
import type { SourceFile } from '../../src/workbench/protocol';
import { loadRealMaps } from './encode-real-maps';

const WORKER_SOURCE = `import('tsx/esm/api').then((tsx) => { tsx.register(); return import(${JSON.stringify(new URL('./encode-memory-worker.ts', import.meta.url).href)}); })`;
const MB = 2 ** 20;

type Memory = { now: number; peak: number };
/** How the threads sample their memory: after a collection, as allocated, or not at all (timing). */
type Probing = 'live' | 'allocated' | 'none';

/** A worker_thread that looks like a Worker to EncoderClient, and answers memory queries. */
class ThreadWorker {
  onmessage: ((event: { data: unknown }) => void) | null = null;
  onerror: ((event: { message: string; preventDefault(): void }) => void) | null = null;
  private readonly thread: Worker;
  private waiting: Array<(m: Memory) => void> = [];

  constructor(mode: 'page' | 'whole', probing: Probing) {
    this.thread = new Worker(WORKER_SOURCE, { eval: true, workerData: { mode, probing } });
    this.thread.on('message', (data: { type: string } & Memory) => {
      if (data.type === 'memory') this.waiting.shift()?.(data);
      else this.onmessage?.({ data });
    });
    this.thread.on('error', (error) => this.onerror?.({ message: error.message, preventDefault() {} }));
  }

  postMessage(message: unknown, transfer: Transferable[] = []): void {
    this.thread.postMessage(message, transfer as never);
  }

  /** What the thread holds now (after a collection) and its peak since the last reset. */
  memory(reset = false): Promise<Memory> {
    return new Promise((resolve) => {
      this.waiting.push(resolve);
      this.thread.postMessage({ type: 'memory', reset });
    });
  }

  /** Resolves with the first message of `type`. */
  next<T>(type: string): Promise<T> {
    return new Promise((resolve) => {
      const listener = (data: { type: string }) => {
        if (data.type === type) {
          this.thread.off('message', listener);
          resolve(data as T);
        }
      };
      this.thread.on('message', listener);
    });
  }

  terminate(): void {
    void this.thread.terminate();
  }
}

/** A real map tiled to side × side (else the noise map), as RGBA8. */
function tiledMap(side: number): { rgba: Uint8Array; name: string } {
  const real = loadRealMaps(false);
  const tile = 'missing' in real ? { name: 'noise', rgba: encodeNormalsRGBA8(testMap('noise', 256)), size: 256 } : real[0];
  const t = tile.size;
  const rgba = new Uint8Array(side * side * 4);
  for (let y = 0; y < side; y++) {
    for (let x = 0; x < side; x += t)
      rgba.set(tile.rgba.subarray(4 * (y % t) * t, 4 * ((y % t) * t + Math.min(t, side - x))), 4 * (y * side + x));
  }
  return { rgba, name: tile.name };
}

/** Peaks of one way of sampling, MB. */
export interface MemoryPeaks {
  /** The map's Worker: with the map loaded, and its peak while encoding and joining. */
  mapWorker: { loaded: number; peak: number };
  /** Each helper's peak above what it held idle. */
  helpers: number[];
  /** The page's way before the pool (one Worker, the whole level as floats): its peak above what it held with the map's RGBA8 given. */
  wholeLevel: number;
}

export interface PageMemoryResult {
  map: string;
  side: number;
  format: 'bc1';
  quality: 'fast' | 'high';
  helpers: number;
  inputMB: number;
  outputMB: { dds: number; errorPicture: number };
  /** After a full collection at every sample (what is held), and as allocated (garbage not yet collected included). */
  liveMB: MemoryPeaks;
  allocatedMB: MemoryPeaks;
  /** Wall seconds of the encode (map loaded, threads started), each run, alternating. */
  seconds: { pool: number[]; oneWorker: number[]; wholeLevel: number[] };
  /** One Worker's time over the pool's, per run, and the control's ratio measured beside it. */
  speedUps: number[];
  controls: number[];
  speedUp: number;
  loadAverage: number[];
  how: string;
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/**
 * A control for any speed-up on this machine: plain arithmetic on one worker_thread, then split
 * over `count`, wall-time ratio. It shows how much of the other cores the machine's other work
 * leaves free at that moment (2.0 on an idle 2-core machine).
 */
export async function parallelControl(count: number, runs = 1): Promise<number[]> {
  const source = `const { parentPort } = require('node:worker_threads'); parentPort.on('message', (n) => { let s = 0; for (let i = 0; i < n; i++) s += Math.sqrt(i); parentPort.postMessage(s); });`;
  const workers = Array.from({ length: count }, () => new Worker(source, { eval: true }));
  const run = async (threads: number) => {
    const t = performance.now();
    await Promise.all(
      workers.slice(0, threads).map(
        (w) =>
          new Promise((resolve) => {
            w.once('message', resolve);
            w.postMessage(3e8 / threads);
          }),
      ),
    );
    return performance.now() - t;
  };
  const ratios: number[] = [];
  for (let r = 0; r < runs; r++) ratios.push((await run(1)) / (await run(count)));
  await Promise.all(workers.map((w) => w.terminate()));
  return ratios;
}

/** Encodes the map with `helpers` helpers; returns what each thread held and its time. */
async function pooled(file: SourceFile, helpers: number, quality: 'fast' | 'high', probing: Probing) {
  const threads: ThreadWorker[] = [];
  const client = new EncoderClient(
    () => {
      const t = new ThreadWorker('page', probing);
      threads.push(t);
      return t as unknown as globalThis.Worker;
    },
    { helpers },
  );
  const source = { key: {}, file: () => Promise.resolve(file) };
  await client.load(source);
  // Every thread answers once its module has loaded: the encode below starts on threads ready.
  const idle = await Promise.all(threads.map((t) => t.memory(true)));
  const started = performance.now();
  const result = await client.analyse(source, 'bc1', quality);
  const seconds = (performance.now() - started) / 1000;
  const peaks = await Promise.all(threads.map((t) => t.memory()));
  client.cancel();
  return {
    seconds,
    result,
    loaded: idle[0].now / MB,
    mapPeak: peaks[0].peak / MB,
    helperPeaks: peaks.slice(1).map((p, i) => (p.peak - idle[i + 1].now) / MB),
  };
}

/** The page's way before the pool, in one thread: peak above what it held, and its time. */
async function wholeLevel(rgba: Uint8Array, side: number, quality: 'fast' | 'high', probing: Probing) {
  const thread = new ThreadWorker('whole', probing);
  const copy = rgba.slice();
  const before = await thread.memory(true);
  const done = thread.next<{ ms: number }>('whole-done');
  thread.postMessage({ type: 'whole', rgba: copy, width: side, height: side, format: 'bc1', quality }, [copy.buffer]);
  const { ms } = await done;
  const after = await thread.memory();
  thread.terminate();
  return { peak: (after.peak - before.now) / MB, seconds: ms / 1000 };
}

export async function measurePageMemory(
  options: { side?: number; helpers?: number; quality?: 'fast' | 'high'; runs?: number; log?: (line: string) => void } = {},
): Promise<PageMemoryResult> {
  const side = options.side ?? 4096,
    quality = options.quality ?? 'fast',
    runs = options.runs ?? 3;
  const helpers = options.helpers ?? Math.min(8, availableParallelism());
  const log = options.log ?? (() => {});
  const { rgba, name } = tiledMap(side);
  const png = new PNG({ width: side, height: side, deflateLevel: 1 });
  png.data = Buffer.from(rgba.buffer, rgba.byteOffset, rgba.byteLength);
  const bytes = new Uint8Array(PNG.sync.write(png));
  const file: SourceFile = { kind: 'image', name: `${name}.png`, bytes: bytes.buffer };
  const loads = [loadavg()[0]];
  const peaks = async (probing: Probing): Promise<{ peaks: MemoryPeaks; dds: number; picture: number }> => {
    log(
      `memory (${probing}): ${name} tiled to ${side}², DXT1 ${quality} with mips, the page's Workers on worker_threads (${helpers} helpers), then one Worker with the whole level …`,
    );
    const run = await pooled(file, helpers, quality, probing);
    const whole = await wholeLevel(rgba, side, quality, probing);
    return {
      peaks: { mapWorker: { loaded: run.loaded, peak: run.mapPeak }, helpers: run.helperPeaks, wholeLevel: whole.peak },
      dds: run.result.dds.byteLength,
      picture: run.result.errorImage.byteLength,
    };
  };
  const live = await peaks('live');
  const allocated = await peaks('allocated');
  const seconds = { pool: [] as number[], oneWorker: [] as number[], wholeLevel: [] as number[] };
  const controls: number[] = [];
  for (let r = 0; r < runs; r++) {
    log(`time ${r + 1}/${runs}: ${helpers} helpers, none, the whole level, the control …`);
    seconds.pool.push((await pooled(file, helpers, quality, 'none')).seconds);
    seconds.oneWorker.push((await pooled(file, 0, quality, 'none')).seconds);
    seconds.wholeLevel.push((await wholeLevel(rgba, side, quality, 'none')).seconds);
    controls.push(...(await parallelControl(Math.max(1, helpers))));
    loads.push(loadavg()[0]);
  }
  const speedUps = seconds.oneWorker.map((s, r) => s / seconds.pool[r]);
  return {
    map: `${name}, tiled`,
    side,
    format: 'bc1',
    quality,
    helpers,
    inputMB: rgba.byteLength / MB,
    outputMB: { dds: live.dds / MB, errorPicture: live.picture / MB },
    liveMB: live.peaks,
    allocatedMB: allocated.peaks,
    seconds,
    speedUps,
    controls,
    speedUp: median(speedUps),
    loadAverage: loads,
    how: 'process.memoryUsage() heapUsed + arrayBuffers of each worker_thread running the page’s Worker code, sampled at every message and while bands encode, arrive and join; live: after a full collection at each sample',
  };
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const result = await measurePageMemory({
    side: Number(process.env.SIDE ?? 4096),
    helpers: process.env.HELPERS ? Number(process.env.HELPERS) : undefined,
    quality: (process.env.QUALITY ?? 'fast') as 'fast' | 'high',
    runs: Number(process.env.RUNS ?? 3),
    log: console.log,
  });
  console.log(JSON.stringify(result, null, 1));
}
