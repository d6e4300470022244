/**
 * Toksvig's kept-length textures made in their own Worker (src/app/kept-lengths.ts): the frame
 * waits for one (null) and asks again when it comes; what comes is the texture the page would
 * have made itself; a map is sent once, level 0 only; where the Worker cannot start, answers a
 * failure or dies, the texture is made on the page's thread instead, never missing.
 */
import { describe, expect, it, vi } from 'vitest';
import { KeptLengths } from '../../../src/app/kept-lengths';
import { testMap } from '../../../src/assets/test-maps';
import type { DDSImage } from '../../../src/texture/containers/dds';
import { normalLengthMap } from '../../../src/texture/normals/length-map';
import { encodeNormalsRGBA8 } from '../../../src/texture/normals/normal-map';
import type { LengthReply, LengthRequest } from '../../../src/workbench/length-worker';
import { FakeWorkerFactory, type FakeWorker } from '../fakes/fake-worker';

function rgba8Map(): DDSImage {
  const top = encodeNormalsRGBA8(testMap('bumps', 16));
  const levels = [16, 8, 4, 2, 1].map((side, i) => ({ width: side, height: side, data: i === 0 ? top : new Uint8Array(side * side * 4) }));
  return { format: 'rgba8', width: 16, height: 16, levels, srgb: false };
}

function setUp(start?: () => Worker, limitMs?: number) {
  const factory = new FakeWorkerFactory();
  let made = 0;
  const lengths = new KeptLengths(() => made++, start ?? factory.create, limitMs);
  return { lengths, workers: factory.workers, made: () => made };
}

/** What the Worker script does with a request (src/workbench/length-worker.ts). */
function answer(worker: FakeWorker): void {
  const { id, map } = worker.last<LengthRequest>();
  const image = normalLengthMap(map);
  worker.reply(
    { id, image } satisfies LengthReply,
    image.levels.map((level) => level.data.buffer as ArrayBuffer),
  );
}

describe('kept lengths made off the page’s thread', () => {
  it('waits for the Worker, sends the map once (level 0’s texels only), and gives what the page would have made', () => {
    const { lengths, workers, made } = setUp();
    const map = rgba8Map();
    expect(lengths.of(map)).toBeNull();
    expect(lengths.of(map)).toBeNull(); // asked again while it is made: not sent again
    expect(workers).toHaveLength(1);
    expect(workers[0].received).toHaveLength(1);
    const sent = workers[0].last<LengthRequest>().map;
    expect(sent.levels[0].data).toEqual(map.levels[0].data);
    expect(sent.levels.slice(1).every((level) => level.data.length === 0)).toBe(true);
    expect(sent.levels.map((level) => level.width)).toEqual([16, 8, 4, 2, 1]);
    answer(workers[0]);
    expect(made()).toBe(1);
    const image = lengths.of(map)!;
    expect(image.levels.map((level) => Array.from(level.data))).toEqual(normalLengthMap(map).levels.map((level) => Array.from(level.data)));
    expect(lengths.counts).toEqual({ worker: 1, page: 0 });
    // Another map: the same Worker.
    expect(lengths.of(rgba8Map())).toBeNull();
    expect(workers).toHaveLength(1);
    expect(workers[0].received).toHaveLength(2);
  });

  it('makes it on the page’s thread where the Worker cannot start, answers a failure or dies', async () => {
    const refused = setUp(() => {
      throw new Error('no Workers here');
    });
    const map = rgba8Map();
    expect(refused.lengths.of(map)?.levels).toHaveLength(5);
    expect(refused.lengths.counts).toEqual({ worker: 0, page: 1 });

    const failing = setUp();
    expect(failing.lengths.of(map)).toBeNull();
    failing.workers[0].reply({ id: failing.workers[0].last<LengthRequest>().id, message: 'out of memory' } satisfies LengthReply);
    expect(failing.made()).toBe(1);
    expect(failing.lengths.of(map)?.levels).toHaveLength(5);
    expect(failing.lengths.counts).toEqual({ worker: 0, page: 1 });

    const dying = setUp();
    expect(dying.lengths.of(map)).toBeNull();
    const waited = dying.lengths.whenMade(map);
    const event = dying.workers[0].crash();
    await waited;
    expect(event.defaultPrevented).toBe(true);
    expect(dying.workers[0].terminated).toBe(true);
    expect(dying.lengths.of(map)?.levels).toHaveLength(5);
    expect(dying.lengths.counts).toEqual({ worker: 0, page: 1 });
    // The next map starts a fresh Worker.
    expect(dying.lengths.of(rgba8Map())).toBeNull();
    expect(dying.workers).toHaveLength(2);
  });

  it('gives up on a Worker that does not answer in time; the map sent was a copy of level 0', async () => {
    vi.useFakeTimers();
    try {
      const silent = setUp(undefined, 1000);
      const map = rgba8Map();
      expect(silent.lengths.of(map)).toBeNull();
      const request = silent.workers[0].last<LengthRequest>();
      const waited = silent.lengths.whenMade(map);
      vi.advanceTimersByTime(999);
      expect(silent.made()).toBe(0);
      vi.advanceTimersByTime(1);
      await waited;
      expect(silent.workers[0].terminated).toBe(true);
      expect(silent.lengths.of(map)?.levels).toHaveLength(5);
      expect(silent.lengths.counts).toEqual({ worker: 0, page: 1 });
      // The level-0 texels were moved, not the map's own: the map is whole.
      expect(request.map.levels[0].data).toEqual(map.levels[0].data);
      expect(map.levels[0].data.byteLength).toBe(16 * 16 * 4);
    } finally {
      vi.useRealTimers();
    }
  });
});
