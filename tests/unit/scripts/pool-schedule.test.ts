/**
 * The replay of the encode pools' policy (bands in order, each to the thread free first) is a
 * list schedule: never faster than the total over the threads nor than the slowest band, never
 * slower than Graham's bound for any list schedule; it waits for no thread where the greedy
 * rule would not (a long first band leaves the short ones to the other thread, where handing
 * them round in turn would not); and the page's map's Worker, being one thread, bounds the page's pool.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { scheduleInOrder, schedulePage } from '../../../scripts/lib/pool-schedule';

const sum = (xs: readonly number[]) => xs.reduce((s, x) => s + x, 0);
const bandsArb = fc.array(fc.double({ min: 0.01, max: 100, noNaN: true }), { minLength: 1, maxLength: 80 });
const EPS = 1e-9;

describe('the command line’s pool, replayed', () => {
  it('takes no less than the total over the threads or the slowest band, and no more than Graham’s bound', () => {
    fc.assert(
      fc.property(bandsArb, fc.integer({ min: 1, max: 16 }), (bands, threads) => {
        const { wall } = scheduleInOrder({ bands, message: 0, before: 0, after: 0 }, threads);
        const n = Math.min(threads, bands.length);
        const max = Math.max(...bands);
        expect(wall).toBeGreaterThanOrEqual(Math.max(sum(bands) / n, max) - EPS);
        expect(wall).toBeLessThanOrEqual(sum(bands) / n + (1 - 1 / n) * max + EPS);
      }),
    );
  });

  it('hands the bands out in order, each when a thread is free', () => {
    fc.assert(
      fc.property(bandsArb, fc.integer({ min: 1, max: 16 }), (bands, threads) => {
        const { starts, threadOf } = scheduleInOrder({ bands, message: 0, before: 0, after: 0 }, threads);
        for (let b = 1; b < bands.length; b++) expect(starts[b]).toBeGreaterThanOrEqual(starts[b - 1]);
        // A thread runs one band at a time.
        const last = new Map<number, number>();
        bands.forEach((cost, b) => {
          expect(starts[b]).toBeGreaterThanOrEqual((last.get(threadOf[b]) ?? 0) - EPS);
          last.set(threadOf[b], starts[b] + cost);
        });
      }),
    );
  });

  it('gives the short bands to the thread not held by the long one', () => {
    // Greedy: 5 on one thread, the five 1s on the other: 5. In turn: 5 + 1 + 1 on one: 7.
    expect(scheduleInOrder({ bands: [5, 1, 1, 1, 1, 1], message: 0, before: 0, after: 0 }, 2).wall).toBe(5);
  });

  it('adds the copy before, the stitch after, and a message each way per band', () => {
    const bands = new Array<number>(12).fill(3);
    expect(scheduleInOrder({ bands, message: 0.5, before: 2, after: 7 }, 4).wall).toBeCloseTo(2 + 3 * (3 + 1) + 7, 9);
    expect(scheduleInOrder({ bands, message: 0.5, before: 2, after: 7 }, 1).wall).toBeCloseTo(2 + 12 * (3 + 1) + 7, 9);
    // More threads than bands: the spare ones take none.
    expect(scheduleInOrder({ bands: [4, 4], message: 0, before: 0, after: 0 }, 16).wall).toBe(4);
  });
});

describe('the page’s pool, replayed', () => {
  it('is the command line’s schedule when its map’s Worker costs nothing per band', () => {
    fc.assert(
      fc.property(bandsArb, fc.integer({ min: 1, max: 8 }), fc.double({ min: 0, max: 1, noNaN: true }), (bands, helpers, message) => {
        const zero = bands.map(() => 0);
        const page = schedulePage({ bands, message, before: 0, after: 0, send: zero, join: zero }, helpers);
        expect(page.wall).toBeCloseTo(scheduleInOrder({ bands, message, before: 0, after: 0 }, helpers).wall, 9);
      }),
    );
  });

  it('waits for its map’s Worker, which folds one band in at a time', () => {
    // Bands 0 and 1 back at 1; folding them in takes to 11 and 21, bands 2 and 3 go out then
    // and are back at 12 and 22, folded in by 31 and 41.
    const costs = { bands: [1, 1, 1, 1], message: 0, before: 0, after: 0, send: [0, 0, 0, 0], join: [10, 10, 10, 10] };
    expect(schedulePage(costs, 2).wall).toBe(41);
    fc.assert(
      fc.property(bandsArb, fc.integer({ min: 1, max: 8 }), (bands, helpers) => {
        const join = bands.map((b) => b / 3);
        const { wall } = schedulePage({ bands, message: 0, before: 0, after: 5, send: join, join }, helpers);
        expect(wall).toBeGreaterThanOrEqual(2 * sum(join) + 5 - EPS);
        expect(wall).toBeGreaterThanOrEqual(Math.max(...bands) + 5 - EPS);
      }),
    );
  });

  it('with no helpers, makes and folds in every band on its map’s Worker', () => {
    const costs = { bands: [2, 3, 4], message: 1, before: 0, after: 6, send: [9, 9, 9], join: [1, 1, 1] };
    expect(schedulePage(costs, 0).wall).toBe(3 * 9 + 2 + 3 + 4 + 3 + 6);
  });
});
