import { describe, expect, it } from 'vitest';
import { mat3, mat4, vec3 } from 'gl-matrix';
import { cubeSurface, inverseTranspose3, measureAccuracy, sphereSurface, sampleBilinear, type SourceMap } from '../../src/measure/accuracy';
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

  it('under a non-uniform scale measures against the deformed face’s own orthonormal frame', () => {
    const tilted = flatMap(200, 128, 200); // a normal well off the face normal, toward +T
    const n = [(200 / 255) * 2 - 1, (128 / 255) * 2 - 1, (200 / 255) * 2 - 1];
    const model = mat4.create();
    mat4.scale(model, model, [2, 0.5, 1]);
    mat4.rotateY(model, model, 0.7); // rotate, then scale: the +Z face becomes a parallelogram
    // Independently, with gl-matrix: N through the normal matrix; T (+X on the +Z face) through
    // the model with its N part removed; B = N × T.
    const N = vec3.normalize(vec3.create(), vec3.transformMat3(vec3.create(), [0, 0, 1], mat3.normalFromMat4(mat3.create(), model)));
    const along = vec3.transformMat3(vec3.create(), [1, 0, 0], mat3.fromMat4(mat3.create(), model));
    const T = vec3.normalize(vec3.create(), vec3.scaleAndAdd(vec3.create(), along, N, -vec3.dot(N, along)));
    const B = vec3.cross(vec3.create(), N, T);
    const length = Math.hypot(...n);
    const exact = [0, 1, 2].map((c) => (T[c] * n[0] + B[c] * n[1] + N[c] * n[2]) / length);
    // The lesson's mat3(model) for N as well: off the surface normal.
    const lessonN = vec3.normalize(vec3.create(), vec3.transformMat3(vec3.create(), [0, 0, 1], mat3.fromMat4(mat3.create(), model)));
    const onlyZ = { width: 1, height: 1, data: gbuffer.data.slice(0, 4) };
    const surface = cubeSurface(model);
    expect(measureAccuracy(onlyZ, { width: 1, height: 1, data: [...exact, 1] }, tilted, light, surface).maxAngle).toBeLessThan(1e-4);
    const skew = measureAccuracy(onlyZ, { width: 1, height: 1, data: [...lessonN, 1] }, { ...tilted, rgba: flatMap(128, 128, 255).rgba }, light, surface);
    const expected = (Math.acos(Math.min(1, vec3.dot(lessonN, N))) * 180) / Math.PI;
    expect(expected).toBeGreaterThan(5); // the case is one where the lesson's way is visibly wrong
    expect(skew.maxAngle).toBeCloseTo(expected, 0); // within ½° (the flat map is 128/255, not exactly 0.5)
  });

  it('knows the smooth sphere’s frame at any uv: T along ∂P/∂u, B along ∂P/∂v, right-handed', () => {
    // three.js's SphereGeometry: P(u, v) = (−cos φ sin θ, cos θ, sin φ sin θ), φ = 2πu, θ = π(1 − v).
    const P = (u: number, v: number) => {
      const phi = 2 * Math.PI * u, theta = Math.PI * (1 - v);
      return [-Math.cos(phi) * Math.sin(theta), Math.cos(theta), Math.sin(phi) * Math.sin(theta)];
    };
    const unit = (a: number[]) => a.map((c) => c / Math.hypot(...a));
    const dot = (a: number[], b: number[]) => a.reduce((sum, c, i) => sum + c * b[i], 0);
    const surface = sphereSurface();
    for (const [u, v] of [[0.1, 0.3], [0.37, 0.5], [0.8, 0.9], [0.55, 0.05]]) {
      const { t, b, n } = surface.frameAt(u, v, 0)!;
      const h = 1e-6;
      const du = unit(P(u + h, v).map((c, i) => c - P(u - h, v)[i]));
      const dv = unit(P(u, v + h).map((c, i) => c - P(u, v - h)[i]));
      expect(dot(t, du)).toBeCloseTo(1, 8);
      expect(dot(b, dv)).toBeCloseTo(1, 8);
      expect(dot(n, P(u, v))).toBeCloseTo(1, 12);
      const nxt = [n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2], n[0] * t[1] - n[1] * t[0]];
      expect(dot(nxt, b)).toBeCloseTo(1, 12);
    }
  });

  it('computes the inverse transpose as gl-matrix does, within float32', () => {
    const model = mat4.create();
    mat4.fromTranslation(model, [3, -2, 1]);
    mat4.scale(model, model, [1.1, 0.35, 0.55]);
    mat4.rotateY(model, model, 0.6);
    mat4.rotateX(model, model, -0.45);
    const ours = inverseTranspose3(model); // row-major
    const theirs = mat3.normalFromMat4(mat3.create(), model); // column-major
    for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) expect(ours[3 * r + c]).toBeCloseTo(theirs[3 * c + r], 5);
    expect(() => inverseTranspose3(mat4.fromScaling(mat4.create(), [1, 0, 1]))).toThrow(RangeError);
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
