import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { ASSET_DIR, buildAssetFiles } from '../../scripts/make-assets';
import { ASSETS } from '../../src/assets/manifest';
import { wavyNormalAt, wavyNormals } from '../../src/assets/wavy';
import { readDDS } from '../../src/texture/dds';
import { normalMipChain } from '../../src/texture/normal-map';

describe('the committed assets', () => {
  const built = buildAssetFiles();

  it.each(Object.values(ASSETS))('%s is reproduced byte for byte by `npm run assets`', (name) => {
    const committed = new Uint8Array(readFileSync(join(ASSET_DIR, name)));
    const fresh = built.get(name)!;
    expect(fresh.byteLength).toBe(committed.byteLength);
    expect(Buffer.compare(Buffer.from(fresh), Buffer.from(committed))).toBe(0);
  });

  it('the DDS maps are BC1 with a full mip chain down to 1×1', () => {
    for (const name of [ASSETS.normalBC1, ASSETS.normalBC1XY]) {
      const image = readDDS(built.get(name)!);
      expect(image).toMatchObject({ format: 'bc1', width: 512, height: 512 });
      expect(image.levels).toHaveLength(10);
      expect(image.levels.at(-1)).toMatchObject({ width: 1, height: 1 });
    }
  });
});

describe('the wavy normal map', () => {
  const field = wavyNormals(64, 64);

  it('is made of unit normals that face out of the surface, tilted up to about 45°', () => {
    let maxTilt = 0;
    for (let i = 0; i < 64 * 64; i++) {
      const [x, y, z] = field.normals.subarray(3 * i, 3 * i + 3);
      expect(Math.abs(Math.hypot(x, y, z) - 1)).toBeLessThan(1e-6);
      expect(z).toBeGreaterThan(0);
      maxTilt = Math.max(maxTilt, (Math.acos(z) * 180) / Math.PI);
    }
    expect(maxTilt).toBeGreaterThan(30);
    expect(maxTilt).toBeLessThan(60);
  });

  it('tiles: whole-number wave frequencies repeat every 1 in u and in v', () => {
    const a: number[] = [], b: number[] = [], c: number[] = [];
    for (const [u, v] of [[0.1, 0.2], [0.77, 0.05], [0.5, 0.99]]) {
      wavyNormalAt(u, v, a);
      wavyNormalAt(u + 1, v, b);
      wavyNormalAt(u, v - 1, c);
      for (let k = 0; k < 3; k++) {
        expect(b[k]).toBeCloseTo(a[k], 9);
        expect(c[k]).toBeCloseTo(a[k], 9);
      }
    }
  });

  it('stores green as +v: up in the picture, where the top row is v ≈ 1', () => {
    // Row 0 of the field is v = 1 − 0.5/64; its normal must be the surface's normal there.
    const expected: number[] = [];
    wavyNormalAt(0.5 / 64, 1 - 0.5 / 64, expected);
    for (let k = 0; k < 3; k++) expect(field.normals[k]).toBeCloseTo(expected[k], 6);
  });

  it('mip levels stay unit length (averaged, then renormalised)', () => {
    for (const level of normalMipChain(field)) {
      for (let i = 0; i < level.width * level.height; i++) {
        expect(Math.abs(Math.hypot(...level.normals.subarray(3 * i, 3 * i + 3)) - 1)).toBeLessThan(1e-6);
      }
    }
  });
});
