/**
 * The workbench's encode over helper Workers gives one thread's file, picture and statistics with
 * any number of helpers, cancels and fails as one, and ErrorTally gives statsOf's numbers from
 * bands.
 */
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { builtInNormals } from '../../../src/assets/built-in';
import { testMap } from '../../../src/assets/test-maps';
import { writeDDS } from '../../../src/texture/containers/dds';
import { statsOf } from '../../../src/texture/normals/normal-error';
import { encodeNormalMap, type EncodeQuality, type NormalFormat } from '../../../src/texture/normal-codec';
import { decodeNormalsRGBA8, encodeNormalsRGBA8 } from '../../../src/texture/normals/normal-map';
import { analyseVariant, normalsFromDDS, type VariantResult } from '../../../src/workbench/analyse';
import { ErrorTally } from '../../../src/workbench/bands';
import { EncodeCancelled } from '../../../src/texture/encode-cancelled';
import { EncoderClient, helperCount, type WorkerSource } from '../../../src/workbench/encoder-client';
import type { SourceFile, WorkerRequest, WorkerSetup } from '../../../src/workbench/protocol';
import { planFor } from '../../../src/workbench/worker-core';
import { FakeWorkerFactory } from '../fakes/fake-worker';
import { LoopbackWorkerFactory } from '../fakes/loopback-worker';

const settle = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

/** A source the client can load, from a fixed file. */
const sourceOf = (file: SourceFile): WorkerSource => ({ key: {}, file: () => Promise.resolve(file) });

/** A 150×140 image file (sides not multiples of 4, so bands end inside blocks at the bottom). */
function bumpsPNG(): { file: SourceFile; rgba: Uint8Array; width: number; height: number } {
  const width = 150,
    height = 140;
  const full = encodeNormalsRGBA8(testMap('bumps', 160));
  const png = new PNG({ width, height });
  for (let y = 0; y < height; y++) png.data.set(full.subarray(4 * y * 160, 4 * (y * 160 + width)), 4 * y * width);
  const bytes = new Uint8Array(PNG.sync.write(png));
  return { file: { kind: 'image', name: 'bumps.png', bytes: bytes.buffer }, rgba: new Uint8Array(png.data), width, height };
}

/** The same map, one thread, the whole level as floats: what the page made before the pool. */
const oneThread = (normals: ReturnType<typeof decodeNormalsRGBA8>, format: NormalFormat, quality: EncodeQuality) =>
  analyseVariant(normals, format, { quality });

function expectSameVariant(pooled: VariantResult, single: VariantResult, what: string): void {
  expect(Buffer.from(pooled.dds).equals(Buffer.from(single.dds)), `${what}: the file`).toBe(true);
  expect(Buffer.from(pooled.errorImage).equals(Buffer.from(single.errorImage)), `${what}: the error picture`).toBe(true);
  // Sums by band, then added: the mean and RMS to within rounding; the order statistics exact.
  expect({ ...pooled.stats, mean: 0, rms: 0 }, what).toEqual({ ...single.stats, mean: 0, rms: 0 });
  expect(pooled.stats.mean).toBeCloseTo(single.stats.mean, 9);
  expect(pooled.stats.rms).toBeCloseTo(single.stats.rms, 9);
  pooled.byTilt.forEach((t, i) => {
    expect(t.texels).toBe(single.byTilt[i].texels);
    if (t.texels > 0) expect(t.mean).toBeCloseTo(single.byTilt[i].mean, 9); // summed by band, then added
  });
  expect(
    pooled.byTilt.some((t) => t.texels > 0),
    `${what}: a tilt band with texels, whose mean is compared`,
  ).toBe(true);
}

describe('the workbench’s encode over helper Workers', () => {
  it('gives one thread’s file, error picture and statistics, with 0, 1 and 3 helpers, from an image, a DDS and a built-in map', async () => {
    const image = bumpsPNG();
    const imageNormals = decodeNormalsRGBA8(image.rgba, image.width, image.height, 'rgb');
    // A DDS someone brings: its RGBA8 rows travel, decoded by the file's layout (BC5: x and y).
    const bc5 = writeDDS(encodeNormalMap(testMap('noise', 96), { format: 'bc5', quality: 'fast' }));
    const wavy = builtInNormals('wavy', 96);
    const cases: Array<{
      name: string;
      file: SourceFile;
      source: ReturnType<typeof decodeNormalsRGBA8>;
      jobs: Array<[NormalFormat, EncodeQuality]>;
    }> = [
      {
        name: 'image',
        file: image.file,
        source: imageNormals,
        jobs: [
          ['bc1', 'high'],
          ['bc1-xy', 'fast'],
          ['bc5', 'fast'],
          ['etc2', 'fast'],
        ],
      },
      {
        name: 'dds',
        file: { kind: 'dds', name: 'noise.dds', bytes: bc5.slice().buffer },
        source: normalsFromDDS(bc5),
        jobs: [
          ['bc1', 'fast'],
          ['eac-rg', 'fast'],
        ],
      },
      {
        name: 'built-in',
        file: { kind: 'built-in', id: 'wavy', name: 'wavy', width: 96, height: 96 },
        source: wavy,
        jobs: [
          ['bc1', 'high'],
          ['bc3n', 'fast'],
        ],
      },
    ];
    for (const helpers of [0, 1, 3]) {
      const factory = new LoopbackWorkerFactory();
      const client = new EncoderClient(factory.create, { helpers });
      for (const { name, file, source, jobs } of cases) {
        const from = sourceOf(file);
        for (const [format, quality] of jobs) {
          const pooled = await client.analyse(from, format, quality);
          expectSameVariant(pooled, oneThread(source, format, quality), `${name} ${format} ${quality}, ${helpers} helpers`);
          expect(pooled.encodeMs).toBeGreaterThan(0);
        }
      }
      expect(factory.workers).toHaveLength(1 + helpers);
      // The helpers did the bands: the map's Worker was sent no band (bands go on ports).
      expect(factory.workers[0].received.filter((t) => t === 'helpers')).toHaveLength(helpers > 0 ? 1 : 0);
      client.cancel();
    }
  }, 120_000);

  it('reports progress that only grows and ends at 1', async () => {
    const factory = new LoopbackWorkerFactory();
    const client = new EncoderClient(factory.create, { helpers: 2 });
    const seen: number[] = [];
    await client.analyse(sourceOf(bumpsPNG().file), 'bc1', 'high', { onProgress: (f) => seen.push(f) });
    expect(seen.some((f) => f > 0 && f < 1)).toBe(true); // reports come at most every 50 ms
    expect(seen.every((f, i) => i === 0 || f >= seen[i - 1])).toBe(true);
    expect(seen[seen.length - 1]).toBe(1);
    client.cancel();
  }, 60_000);

  it('cancel stops every Worker mid-encode; the next request starts fresh ones and gives the same bytes', async () => {
    const factory = new LoopbackWorkerFactory();
    const client = new EncoderClient(factory.create, { helpers: 2 });
    const source = sourceOf(bumpsPNG().file);
    let cancelled = false;
    const running = client.analyse(source, 'bc1', 'high', {
      onProgress: () => {
        if (!cancelled) {
          cancelled = true;
          client.cancel();
        }
      },
    });
    await expect(running).rejects.toBeInstanceOf(EncodeCancelled);
    expect(factory.workers).toHaveLength(3);
    expect(factory.live).toHaveLength(0);
    const again = await client.analyse(source, 'bc1', 'high');
    expect(factory.workers).toHaveLength(6);
    const image = bumpsPNG();
    expectSameVariant(again, oneThread(decodeNormalsRGBA8(image.rgba, image.width, image.height, 'rgb'), 'bc1', 'high'), 'after a cancel');
    client.cancel();
  }, 60_000);

  it('a helper that dies fails the request with the encoder’s message, and stops the others', async () => {
    const factory = new LoopbackWorkerFactory();
    const client = new EncoderClient(factory.create, { helpers: 2 });
    let crashed = false;
    const running = client.analyse(sourceOf(bumpsPNG().file), 'bc1', 'high', {
      onProgress: () => {
        if (crashed) return;
        crashed = true;
        const event = {
          message: 'Uncaught RangeError: Array buffer allocation failed',
          defaultPrevented: false,
          preventDefault() {
            this.defaultPrevented = true;
          },
        };
        factory.workers[2].onerror?.(event as unknown as ErrorEvent);
      },
    });
    await expect(running).rejects.toThrow(/encoder stopped unexpectedly/);
    expect(factory.live).toHaveLength(0);
  }, 60_000);
});

describe('the client starts the helpers with the map’s Worker', () => {
  it('gives the map’s Worker a port to each helper before anything else, and each helper its own', async () => {
    const workers = new FakeWorkerFactory();
    const client = new EncoderClient(workers.create, { helpers: 2 });
    void client.load(sourceOf({ kind: 'built-in', id: 'wavy', name: 'wavy', width: 8, height: 8 })).catch(() => {});
    await settle();
    expect(workers.workers).toHaveLength(3);
    const [map, ...helpers] = workers.workers;
    const first = map.received[0] as WorkerSetup,
      second = map.received[1] as WorkerRequest;
    expect(first.type).toBe('helpers');
    expect(first.type === 'helpers' && first.ports.length).toBe(2);
    expect(second.type).toBe('load');
    for (const helper of helpers) expect((helper.received as WorkerSetup[]).map((m) => m.type)).toEqual(['serve']);
    expect(client.workers).toBe(3);
    client.cancel();
    expect(workers.workers.every((w) => w.terminated)).toBe(true);
    expect(client.workers).toBe(0);
  });

  it('starts one helper per logical processor, up to 8, and none on one', () => {
    expect([undefined, 1, 2, 3, 8, 64].map(helperCount)).toEqual([0, 0, 2, 3, 8, 8]);
  });

  it('plans four bands per helper where the map allows, so they finish together', () => {
    expect(planFor(512, 512, 2).bands).toHaveLength(8);
    expect(planFor(4096, 4096, 8).bands).toHaveLength(64);
    expect(planFor(64, 64, 8).bandRows).toBe(8); // never under 8 rows
  });
});

describe('ErrorTally', () => {
  it('gives statsOf’s numbers from bands in any order, holding about 2 % of the values: ties, NaN and one band included', () => {
    let seed = 7;
    const random = () => (seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31;
    for (const [n, bands] of [
      [1, 1],
      [2, 2],
      [99, 3],
      [100, 1],
      [101, 4],
      [1000, 7],
      [40_000, 13],
    ] as const) {
      const values = Float32Array.from({ length: n }, () => Math.round(random() * 50) / 4);
      if (n > 100) values[3] = NaN;
      const expected = statsOf(values);
      const tally = new ErrorTally(n, bands);
      const cuts = Array.from({ length: bands + 1 }, (_, b) => Math.round((b * n) / bands));
      for (let b = bands - 1; b >= 0; b--) tally.add(b, values.subarray(cuts[b], cuts[b + 1]));
      const stats = tally.stats();
      expect({ ...stats, mean: 0, rms: 0 }, `${n} values`).toEqual({ ...expected, mean: 0, rms: 0 });
      if (Number.isNaN(expected.mean)) expect(stats.mean).toBeNaN();
      else expect(stats.mean).toBeCloseTo(expected.mean, 9);
    }
  });

  it('the 99th percentile of texels that all err alike, and of one texel', () => {
    const tally = new ErrorTally(500, 2);
    tally.add(0, new Float32Array(250).fill(1.5));
    tally.add(1, new Float32Array(250).fill(1.5));
    expect(tally.stats().p99).toBe(1.5);
    const one = new ErrorTally(1, 1);
    one.add(0, Float32Array.of(4));
    expect(one.stats()).toEqual({ mean: 4, rms: 4, p99: 4, max: 4, texels: 1 });
  });
});
