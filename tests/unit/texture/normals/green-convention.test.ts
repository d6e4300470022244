/**
 * detectGreenConvention tells an OpenGL-style map (green up) from a DirectX-style one by its
 * slopes, and withholds the guess where the slopes cannot tell.
 */
import { describe, expect, it } from 'vitest';
import { testMap } from '../../../../src/assets/test-maps';
import { wavyNormals } from '../../../../src/assets/wavy';
import { detectGreenConvention, flipGreen } from '../../../../src/texture/normals/green-convention';
import { decodeNormalsRGBA8, encodeNormalsRGBA8, type NormalField } from '../../../../src/texture/normals/normal-map';

/** Normals of z = h(u, v) by finite differences, rows top first (v up), OpenGL convention. */
function fromHeight(size: number, h: (u: number, v: number) => number, strength = 1): NormalField {
  const normals = new Float32Array(size * size * 3);
  const e = 1e-3;
  for (let row = 0; row < size; row++) {
    for (let column = 0; column < size; column++) {
      const u = (column + 0.5) / size,
        v = 1 - (row + 0.5) / size;
      const du = (h(u + e, v) - h(u - e, v)) / (2 * e),
        dv = (h(u, v + e) - h(u, v - e)) / (2 * e);
      const x = -strength * du,
        y = -strength * dv,
        length = Math.hypot(x, y, 1);
      normals.set([x / length, y / length, 1 / length], 3 * (row * size + column));
    }
  }
  return { width: size, height: size, normals };
}

/** Through 8 bits, as a file holds it. */
const quantised = (field: NormalField) => decodeNormalsRGBA8(encodeNormalsRGBA8(field), field.width, field.height, 'rgb');

describe('detectGreenConvention', () => {
  it.each([
    ['the wavy map', () => wavyNormals(128, 128)],
    ['sharp-rimmed bumps', () => testMap('bumps', 128)],
    ['high-frequency noise', () => testMap('noise', 128)],
    ['a Gaussian hill', () => fromHeight(64, (u, v) => 0.1 * Math.exp(-((u - 0.4) ** 2 + (v - 0.6) ** 2) * 20))],
  ])('%s: OpenGL as made, DirectX once green is flipped, both through 8 bits', (_, make) => {
    const field = quantised(make());
    const asMade = detectGreenConvention(field);
    expect(asMade.convention).toBe('opengl');
    expect(asMade.confidence).toBeGreaterThan(0.5);
    const flipped = detectGreenConvention(flipGreen(field));
    expect(flipped.convention).toBe('directx');
    expect(flipped.confidence).toBeCloseTo(asMade.confidence, 6);
    expect(flipped.message).toMatch(/Probably DirectX-style.*Flip green/);
  });

  it('withholds the guess where the slopes cannot tell: a flat map, ridges along one axis, h = f(u) + g(v)', () => {
    const flat = fromHeight(32, () => 0);
    const ridges = fromHeight(64, (u) => 0.05 * Math.sin(2 * Math.PI * 3 * u));
    const separable = fromHeight(64, (u, v) => 0.03 * Math.sin(2 * Math.PI * 2 * u) + 0.04 * Math.cos(2 * Math.PI * 3 * v));
    for (const field of [flat, ridges, separable]) {
      const guess = detectGreenConvention(quantised(field));
      expect(guess.convention).toBeNull();
      expect(guess.message).toMatch(/Cannot tell/);
    }
  });

  it('withholds it for normals that are not the slopes of any height (random directions)', () => {
    let seed = 9;
    const random = () => (seed = (seed * 48271) % 2147483647) / 2147483647;
    const normals = new Float32Array(64 * 64 * 3);
    for (let i = 0; i < 64 * 64; i++) {
      const x = (random() - 0.5) * 0.6,
        y = (random() - 0.5) * 0.6,
        length = Math.hypot(x, y, 1);
      normals.set([x / length, y / length, 1 / length], 3 * i);
    }
    expect(detectGreenConvention({ width: 64, height: 64, normals }).convention).toBeNull();
    // The 'grazing' test map turns its normals by a formula, not as the slopes of a surface.
    expect(detectGreenConvention(quantised(testMap('grazing', 128))).convention).toBeNull();
  });

  it('needs at least a 3×3 map to say anything', () => {
    expect(detectGreenConvention(wavyNormals(2, 2))).toMatchObject({ convention: null, texels: 0 });
  });
});
