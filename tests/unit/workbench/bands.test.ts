/**
 * The workbench's analysis in bands of RGBA8 rows, as a pool of Workers runs it, gives
 * analyseVariant's file, error picture and statistics.
 */
import { describe, expect, it } from 'vitest';
import { testMap } from '../../../src/assets/test-maps';
import { encodeBand, planBands } from '../../../src/texture/encode-rows';
import { decodeNormalsRGBA8, encodeNormalsRGBA8 } from '../../../src/texture/normals/normal-map';
import { analyseVariant } from '../../../src/workbench/analyse';
import { bandNormals, finishBandAnalysis, measureBand } from '../../../src/workbench/bands';

describe('the workbench analysis in bands of RGBA8 rows, as a Worker pool would run it', () => {
  it('gives analyseVariant’s file, error picture and statistics', () => {
    const width = 150,
      height = 140;
    const full = encodeNormalsRGBA8(testMap('bumps', 160));
    const rgba = new Uint8Array(width * height * 4);
    for (let y = 0; y < height; y++) rgba.set(full.subarray(4 * y * 160, 4 * (y * 160 + width)), 4 * y * width);
    for (const format of ['bc1', 'bc1-xy', 'bc5'] as const) {
      const whole = analyseVariant(decodeNormalsRGBA8(rgba, width, height, 'rgb'), format, { quality: 'fast' });
      const plan = planBands(width, height, { bandRows: 16 });
      const results = [],
        measures = [];
      for (let b = plan.bands.length - 1; b >= 0; b--) {
        const [y0, y1] = plan.bands[b];
        const rows = bandNormals(rgba.subarray(4 * width * y0, 4 * width * y1), width);
        const result = encodeBand(plan, b, rows, { format, quality: 'fast' });
        results.push(result);
        measures.push(measureBand(plan, result, rows, format));
      }
      const banded = finishBandAnalysis(plan, results, measures, { format, quality: 'fast', encodeMs: null });
      expect(Buffer.from(banded.dds).equals(Buffer.from(whole.dds)), format).toBe(true);
      expect(Buffer.from(banded.errorImage).equals(Buffer.from(whole.errorImage))).toBe(true);
      // Sums by band, then added: the mean and RMS to within rounding; the order statistics exact.
      expect({ ...banded.stats, mean: 0, rms: 0 }).toEqual({ ...whole.stats, mean: 0, rms: 0 });
      expect(banded.stats.mean).toBeCloseTo(whole.stats.mean, 9);
      expect(banded.stats.rms).toBeCloseTo(whole.stats.rms, 9);
      banded.byTilt.forEach((t, i) => {
        expect(t.texels).toBe(whole.byTilt[i].texels);
        if (t.texels > 0) expect(t.mean).toBeCloseTo(whole.byTilt[i].mean, 9);
      });
      expect(
        banded.byTilt.some((t) => t.texels > 0),
        'a tilt band with texels, whose mean is compared',
      ).toBe(true);
    }
  }, 60_000);
});
