/**
 * The distant-highlight section quotes the shipped results: the length a level keeps from
 * bench/results/mip-figures.json (`npm run mip-figures`), the flicker, the error and the time
 * from bench/results/highlight-results.json (`npm run bench`). Each figure equals its file's to
 * the decimals shown, each "falls" is a fall in the file, and both languages print every figure.
 * A new run with other numbers fails this test until the text is made true again.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { num } from '../../../src/i18n/i18n';
import '../../../src/i18n/sections';
import { DISTANCE_FIGURES, distanceParagraphs, toksvigExponent } from '../../../src/lesson/distance';
import { DISTANT_HIGHLIGHT } from '../../../src/measure/highlight-aliasing';

const f = DISTANCE_FIGURES;
const mips = JSON.parse(readFileSync('bench/results/mip-figures.json', 'utf8')) as {
  maps: Array<{ map: string; levels: Array<{ level: number; referenceLengthLost: number }> }>;
};
const highlight = JSON.parse(readFileSync('bench/results/highlight-results.json', 'utf8')) as {
  meta: { renderer: string };
  setup: typeof DISTANT_HIGHLIGHT;
  figures: Record<string, { meanError: number; flicker: number; truthMean: number }>;
  time: Array<{ id: keyof typeof f.time; time: { magnified: { ratio: { value: number; low: number; high: number } } } }>;
};

function expectShown(claimed: number, shipped: number, digits: number): void {
  expect(Math.abs(claimed - shipped)).toBeLessThanOrEqual(0.5 * 10 ** -digits + 1e-12);
}

describe('the distant-highlight section quotes the shipped results', () => {
  it('the length lost at levels 4 and 5 of its map, in %, to 2 decimals', () => {
    const map = mips.maps.find((m) => m.map === f.map)!;
    for (const level of [4, 5] as const)
      expectShown(f.lengthLost[level], 100 * map.levels.find((l) => l.level === level)!.referenceLengthLost, 2);
  });

  it('the shipped run measured this map at this exponent, with the setup the lab measures today', () => {
    expect(highlight.setup).toEqual(DISTANT_HIGHLIGHT);
    expect(highlight.setup.query).toContain(`map=${f.map}`);
    expect(highlight.setup.query).toContain(`shin=${f.shininess}`);
    expect(highlight.meta.renderer).toContain(f.renderer);
  });

  it('flicker and mean error per map and case, as a % of the truth’s light, to 1 decimal; Toksvig lowers both on every map it names', () => {
    const share = (name: string, figure: 'flicker' | 'meanError') =>
      (100 * highlight.figures[name][figure]) / highlight.figures[name].truthMean;
    for (const [name, claimed] of Object.entries(f.flicker)) expectShown(claimed, share(name, 'flicker'), 1);
    for (const [name, claimed] of Object.entries(f.meanError)) expectShown(claimed, share(name, 'meanError'), 1);
    for (const format of ['rgba8', 'bc1', 'bc5']) {
      expect(share(`${format}/toksvig`, 'flicker')).toBeLessThan(share(`${format}/off`, 'flicker'));
      expect(share(`${format}/toksvig`, 'meanError')).toBeLessThan(share(`${format}/off`, 'meanError'));
    }
    expect(share('rgba8/geometric', 'flicker')).toBeLessThan(share('rgba8/off', 'flicker'));
    // The text says the geometric method raises the mean error on the uncompressed map: it does.
    expect(share('rgba8/geometric', 'meanError')).toBeGreaterThan(share('rgba8/off', 'meanError'));
  });

  it('each time ratio and its interval, to 2 decimals', () => {
    for (const row of highlight.time) {
      const claimed = f.time[row.id];
      const { value, low, high } = row.time.magnified.ratio;
      expectShown(claimed.value, value, 2);
      expectShown(claimed.low, low, 2);
      expectShown(claimed.high, high, 2);
    }
    expect(highlight.time.map((r) => r.id).sort()).toEqual(Object.keys(f.time).sort());
  });

  it('both languages print every figure, and the exponents Toksvig gives', () => {
    for (const lang of ['es', 'en'] as const) {
      const text = distanceParagraphs(lang).join(' ');
      expect(text).not.toMatch(/\{|distance\./); // every placeholder filled, every key found
      for (const value of [f.lengthLost[4], f.lengthLost[5]]) expect(text).toContain(num(value, 2, lang));
      for (const value of [...Object.values(f.flicker), ...Object.values(f.meanError)]) expect(text).toContain(num(value, 1, lang));
      for (const ratio of Object.values(f.time)) expect(text).toContain(num(ratio.value, 2, lang));
      for (const level of [4, 5] as const)
        expect(text).toContain(num(toksvigExponent(f.shininess, 1 - f.lengthLost[level] / 100), 0, lang));
    }
  });
});

describe('toksvigExponent', () => {
  it('keeps the exponent for a whole length, lowers it as the length shrinks, and gives Toksvig’s closed form', () => {
    expect(toksvigExponent(256, 1)).toBe(256);
    expect(toksvigExponent(256, 0.99)).toBeLessThan(toksvigExponent(256, 0.999));
    // s' = s·ft, ft = |n| / (|n| + s(1 − |n|)): for |n| = 0.9, s = 10, ft = 0.9 / 1.9.
    expect(toksvigExponent(10, 0.9)).toBeCloseTo((10 * 0.9) / 1.9, 12);
  });
});
