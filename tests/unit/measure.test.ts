import { describe, expect, it } from 'vitest';
import { measureAccuracy, sampleBilinear, type SourceMap } from '../../src/measure/accuracy';
import { costPlotSVG, paretoFront } from '../../src/measure/plot';

/** A 4×4 map of one normal everywhere. */
function flatMap(r: number, g: number, b: number): SourceMap {
  const rgba = new Uint8Array(64);
  for (let i = 0; i < 16; i++) rgba.set([r, g, b, 255], 4 * i);
  return { width: 4, height: 4, rgba };
}

describe('the accuracy measurement', () => {
  // One pixel on the +Z face (face code 1) at uv (0.5, 0.5), one on the +X face (code 4), one background.
  const gbuffer = { width: 3, height: 1, data: [0.5, 0.5, 1, 1, 0.25, 0.75, 4, 1, 0, 0, 0, 0] };
  const map = flatMap(128, 128, 255); // ≈ (0, 0, 1): the face normal itself
  const light: [number, number, number] = [0, 0, 1];
  const exact = (() => {
    const n = [(128 / 255) * 2 - 1, (128 / 255) * 2 - 1, 1];
    const l = Math.hypot(...n);
    // +Z face: T = +X, B = +Y, N = +Z. +X face: T = −Z, B = +Y, N = +X.
    return { z: [n[0] / l, n[1] / l, n[2] / l], x: [n[2] / l, n[1] / l, -n[0] / l] };
  })();

  it('finds zero error for a variant that shades exactly the reference normal', () => {
    const shaded = { width: 3, height: 1, data: [...exact.z, 1, ...exact.x, 0, 0, 0, 0, 0] };
    const result = measureAccuracy(gbuffer, shaded, map, light);
    expect(result.pixels).toBe(2);
    expect(result.meanAngle).toBeLessThan(1e-6);
    expect(result.maxAngle).toBeLessThan(1e-6);
  });

  it('finds the angle of a variant that tilts the normal', () => {
    const tilt = (3 * Math.PI) / 180;
    const off = [Math.sin(tilt), 0, Math.cos(tilt)]; // 3° from +Z, toward +X
    const result = measureAccuracy(gbuffer, { width: 3, height: 1, data: [...off, 1, ...exact.x, 0, 0, 0, 0, 0] }, map, light);
    expect(result.maxAngle).toBeGreaterThan(2.5);
    expect(result.maxAngle).toBeLessThan(3.5);
  });

  it('sees a normal that is too short in the diffuse error, not in the angle', () => {
    const onlyZ = { width: 1, height: 1, data: gbuffer.data.slice(0, 4) };
    const result = measureAccuracy(onlyZ, { width: 1, height: 1, data: [...exact.z.map((c) => 0.9 * c), 1] }, map, light);
    expect(result.maxAngle).toBeLessThan(1e-6);
    expect(result.maxDiffuseError).toBeCloseTo(0.1 * exact.z[2], 6);
  });

  it('samples bilinearly between texel centres, wrapping at the edges', () => {
    const rgba = new Uint8Array(16);
    rgba.set([255, 0, 0, 255], 0); // top-left texel of a 2×2 map: x = +1
    rgba.set([0, 0, 0, 255], 4);
    rgba.set([0, 0, 0, 255], 8);
    rgba.set([0, 0, 0, 255], 12);
    const out = [0, 0, 0];
    sampleBilinear({ width: 2, height: 2, rgba }, 0.25, 0.75, out); // the centre of the top-left texel (v up)
    expect(out[0]).toBeCloseTo(1, 10);
    sampleBilinear({ width: 2, height: 2, rgba }, 0.5, 0.75, out); // halfway to its neighbour
    expect(out[0]).toBeCloseTo(0, 10);
    sampleBilinear({ width: 2, height: 2, rgba }, 1.25, 1.75, out); // REPEAT
    expect(out[0]).toBeCloseTo(1, 10);
  });
});

describe('the cost plot', () => {
  const points = [
    { id: 'fast-bad', label: 'fast but wrong', ms: 1, error: 2 },
    { id: 'slow-good', label: 'slow but right', ms: 3, error: 0.1 },
    { id: 'dominated', label: 'slow and wrong', ms: 3, error: 2 },
    { id: 'middle', label: 'in between', ms: 2, error: 1 },
  ];

  it('marks the Pareto front: nothing else is both faster and more accurate', () => {
    expect([...paretoFront(points)].sort()).toEqual(['fast-bad', 'middle', 'slow-good']);
  });

  it('draws every point, labels as text, and escapes them', () => {
    const svg = costPlotSVG([...points, { id: '<x>', label: '<script>', ms: 1.5, error: 1.5 }], { title: 't', xLabel: 'x', yLabel: 'y' });
    expect(svg.startsWith('<svg')).toBe(true);
    expect(svg.match(/<circle/g)).toHaveLength(5);
    expect(svg).not.toContain('<script>');
    expect(svg).toContain('&#60;script&#62;');
  });
});
