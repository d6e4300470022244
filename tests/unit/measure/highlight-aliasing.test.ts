/**
 * The distant-highlight figures are plain arithmetic on pictures: a block average in linear
 * light, the mean |seen − truth| over wholly covered pixels, and the flicker, how much more a
 * pixel jumps between poses than the truth does.
 */
import { describe, expect, it } from 'vitest';
import { aliasingFigures, downsample, type LinearPicture } from '../../../src/measure/highlight-aliasing';

/** A picture of one grey value per pixel, all covered unless `coverage` says otherwise. */
function picture(values: number[], coverage: number[] = values.map(() => 1)): LinearPicture {
  return {
    width: values.length,
    height: 1,
    rgb: Float32Array.from(values.flatMap((v) => [v, v, v])),
    coverage: Float32Array.from(coverage),
  };
}

describe('downsample', () => {
  it('averages factor × factor blocks of light and of coverage', () => {
    // 4 × 2 RGBA32F, two blocks of 2 × 2: the left all lit at 1, the right half covered at 3.
    const rgba = new Float32Array(4 * 2 * 4);
    const set = (x: number, y: number, v: number, a: number) => rgba.set([v, v / 2, 0, a], 4 * (y * 4 + x));
    for (const [x, y] of [
      [0, 0],
      [1, 0],
      [0, 1],
      [1, 1],
    ])
      set(x, y, 1, 1);
    set(2, 0, 3, 1);
    set(3, 1, 3, 1);
    const out = downsample(rgba, 4, 2, 2);
    expect([out.width, out.height]).toEqual([2, 1]);
    expect(Array.from(out.rgb)).toEqual([1, 0.5, 0, 1.5, 0.75, 0]);
    expect(Array.from(out.coverage)).toEqual([1, 0.5]);
  });

  it('leaves the rows and columns past a whole block out', () => {
    const out = downsample(new Float32Array(5 * 3 * 4).fill(1), 5, 3, 2);
    expect([out.width, out.height, out.coverage.length]).toEqual([2, 1, 2]);
  });
});

describe('aliasingFigures', () => {
  it('the truth against itself: no error, no flicker', () => {
    const truth = [picture([0.2, 0.8]), picture([0.3, 0.7])];
    const figures = aliasingFigures(truth, truth);
    expect(figures.meanError).toBe(0);
    expect(figures.flicker).toBe(0);
    expect(figures.pixels).toBe(2);
    expect(figures.truthMean).toBeCloseTo(0.5, 6);
  });

  it('a steady offset is error and no flicker; a jump the truth does not make is flicker', () => {
    const truth = [picture([0.5, 0.5]), picture([0.5, 0.5]), picture([0.5, 0.5])];
    const offset = aliasingFigures(
      truth.map(() => picture([0.6, 0.6])),
      truth,
    );
    expect(offset.meanError).toBeCloseTo(0.1, 6);
    expect(offset.flicker).toBeCloseTo(0, 6);
    // One pixel blinks 0 → 2 → 0 where the truth stays: |Δ| = 2 on both pairs for that pixel, 0 for the other.
    const blink = aliasingFigures([picture([0, 0.5]), picture([2, 0.5]), picture([0, 0.5])], truth);
    expect(blink.flicker).toBeCloseTo(1, 6);
    expect(blink.meanError).toBeCloseTo((0.5 + 1.5 + 0.5) / 6, 6);
  });

  it('counts only pixels wholly covered in both pictures, and needs one seen picture per truth', () => {
    const truth = [picture([1, 1, 1], [1, 0.5, 1])];
    const seen = [picture([1, 9, 2], [1, 1, 0.5])];
    const figures = aliasingFigures(seen, truth);
    expect(figures.pixels).toBe(1);
    expect(figures.meanError).toBe(0);
    expect(Number.isNaN(figures.flicker)).toBe(true); // one pose: no pair to jump between
    expect(() => aliasingFigures(seen, [...truth, ...truth])).toThrow();
  });
});
