/**
 * The pure parts of ASTC and BC7 in the lesson (the GPU-file decode): astcenc's files (bottom row first,
 * measured on its decode), the measure of a decoder's texels, the GPU read-back's rows, and how a
 * brought ASTC file is told from a colour one. The GPU's side is tests/e2e/astc-bc7.spec.ts.
 */
import { describe, expect, it } from 'vitest';
import { gpuOnlyFormat, holdsXYInRGBA } from '../../../src/app/gpu-file';
import { wavyNormals } from '../../../src/assets/wavy';
import { toRGBA8TopDown } from '../../../src/gl/gpu-decode';
import { writeASTCFile } from '../../../src/texture/containers/astc-file';
import { compareNormals } from '../../../src/texture/normals/normal-error';
import { unpackNormals } from '../../../src/texture/normal-codec';
import { encodeNormalsRGBA8, type NormalField } from '../../../src/texture/normals/normal-map';
import { readTextureFile, writeTextureFile } from '../../../src/texture/containers/texture-file';
import { analyseVariant } from '../../../src/workbench/analyse';
import { astcencPath, decodeASTCLevel0, encodeASTCNormalMap } from '../../../scripts/lib/astcenc';

/** The normals as astcenc -normal stores them: x in red, green and blue, y in alpha. */
function rrrg(field: NormalField): Uint8Array {
  const rgba = encodeNormalsRGBA8(field);
  for (let i = 0; i < rgba.length; i += 4) {
    rgba[i + 3] = rgba[i + 1];
    rgba[i + 1] = rgba[i + 2] = rgba[i];
  }
  return rgba;
}

describe('measuring a format on another decoder’s texels', () => {
  const field = wavyNormals(32, 32);
  const file = writeASTCFile({
    format: 'astc',
    width: 32,
    height: 32,
    srgb: false,
    levels: [{ width: 32, height: 32, data: new Uint8Array(64 * 16) }],
  });

  it('reads them in the format’s layout (ASTC: x in RGB, y in alpha, z rebuilt), not the file’s blocks', () => {
    const result = analyseVariant(field, 'astc', { quality: 'high', given: file, decoded: rrrg(field) });
    // Only the 8-bit rounding of x and y, magnified by rebuilding z: well under a degree.
    expect(result.stats.mean).toBeLessThan(0.3);
    expect(result.stats.texels).toBe(32 * 32);
    // The same texels read as x, y, z would be far off: the layout is what is measured.
    expect(compareNormals(field, unpackNormals(rrrg(field), 32, 32, 'xyz')).stats.mean).toBeGreaterThan(10);
  });

  it('refuses texels of another size than the file’s level 0', () => {
    expect(() => analyseVariant(field, 'astc', { quality: 'high', given: file, decoded: new Uint8Array(16 * 16 * 4) })).toThrow(
      /holds 1024 bytes, not 32×32 RGBA8/,
    );
  });
});

describe('the GPU’s read-back', () => {
  it('rounds and clamps to bytes, and turns GL’s bottom-first rows over unless the texture kept the top first', () => {
    const floats = Float32Array.of(0, 0.5, 1, 2, /* row 1: */ -1, 0.2, 0.998, 0.5);
    expect(Array.from(toRGBA8TopDown(floats, 1, 2, true))).toEqual([0, 128, 255, 255, 0, 51, 254, 128]);
    expect(Array.from(toRGBA8TopDown(floats, 1, 2, false))).toEqual([0, 51, 254, 128, 0, 128, 255, 255]);
  });
});

describe('a brought ASTC file', () => {
  it('holds x and y as astcenc -normal writes them, or colour', () => {
    const field = wavyNormals(16, 16);
    expect(holdsXYInRGBA(rrrg(field))).toBe(true);
    expect(holdsXYInRGBA(encodeNormalsRGBA8(field))).toBe(false);
  });

  it('is measured on the GPU when it is ASTC or BC7, read the usual way otherwise', () => {
    const image = (format: 'astc' | 'bc7' | 'bc5') => ({ format, width: 4, height: 4, srgb: false, levels: [] });
    expect([gpuOnlyFormat(image('astc')), gpuOnlyFormat(image('bc7')), gpuOnlyFormat(image('bc5'))]).toEqual(['astc', 'bc7', null]);
  });
});

describe.skipIf(!astcencPath())('astcenc’s ASTC files (needs astcenc)', () => {
  const field = wavyNormals(64, 64);
  const image = encodeASTCNormalMap(field);

  it('are made bottom row first, with every mip level, and say so in KTX2 (KTXorientation "ru")', () => {
    expect(image).toMatchObject({ format: 'astc', rowsBottomUp: true });
    expect(image.levels.map((level) => level.width)).toEqual([64, 32, 16, 8, 4, 2, 1]);
    expect(readTextureFile(writeTextureFile(image)).rowsBottomUp).toBe(true);
  });

  it('decode, through astcenc, to the source top row first: turned over, they would light another surface', () => {
    const decoded = decodeASTCLevel0(image);
    expect(compareNormals(field, unpackNormals(decoded, 64, 64, 'xy-ra')).stats.mean).toBeLessThan(1); // 0.55° here
    const upsideDown = decodeASTCLevel0({ ...image, rowsBottomUp: undefined });
    expect(compareNormals(field, unpackNormals(upsideDown, 64, 64, 'xy-ra')).stats.mean).toBeGreaterThan(5);
  });
});
