/**
 * The encoder CLI's pool of worker_threads gives one thread's bytes at every level, reports
 * progress up to 1, stops when aborted, and gives the same bytes again when kept for another
 * encode.
 */
import { describe, expect, it } from 'vitest';
import { testMap } from '../../../src/assets/test-maps';
import { encodeNormalMap } from '../../../src/texture/normal-codec';
import { encodeOnThreads } from '../../../scripts/lib/encode-pool';

describe('the CLI’s encode over worker_threads', () => {
  it('gives the bytes of one thread, every level, and reports progress up to 1', async () => {
    const field = testMap('noise', 96);
    const seen: number[] = [];
    for (const format of ['bc1', 'bc1-xy', 'bc5'] as const) {
      const one = encodeNormalMap(field, { format, quality: 'fast' });
      const many = await encodeOnThreads(field, { format, quality: 'fast', threads: 2, bandRows: 8, onProgress: (f) => void seen.push(f) });
      expect(many.levels.map((l) => [l.width, l.height])).toEqual(one.levels.map((l) => [l.width, l.height]));
      many.levels.forEach((level, k) =>
        expect(Buffer.from(level.data).equals(Buffer.from(one.levels[k].data)), `${format} level ${k}`).toBe(true),
      );
    }
    expect(Math.max(...seen)).toBe(1);
  }, 120_000);

  it('stops when its signal is aborted', async () => {
    const controller = new AbortController();
    controller.abort();
    await expect(
      encodeOnThreads(testMap('noise', 64), { format: 'bc1', quality: 'fast', threads: 2, signal: controller.signal }),
    ).rejects.toThrow(/cancelled/);
  });
});

describe('a pool of threads kept for several encodes', () => {
  it('gives the same bytes on its second encode as one thread', async () => {
    const { EncodePool } = await import('../../../scripts/lib/encode-pool');
    const pool = new EncodePool(2);
    try {
      for (const name of ['wavy', 'bumps'] as const) {
        const field = testMap(name, 64);
        const many = await encodeOnThreads(field, { format: 'bc1', quality: 'high', pool, bandRows: 8 });
        const one = encodeNormalMap(field, { format: 'bc1', quality: 'high' });
        many.levels.forEach((level, k) => expect(Buffer.from(level.data).equals(Buffer.from(one.levels[k].data))).toBe(true));
      }
    } finally {
      await pool.close();
    }
  }, 120_000);
});
