/**
 * The WebAssembly BC1 encoder for normal maps (wasm/bc1.ts) against the TypeScript one, its
 * oracle: the same bytes for both normal metrics (`normal`, and `normal-xy` for the Z-stripped
 * map), `fast` and `high`, the mean and the worst objectives, on the built-in maps, on the
 * synthetic maps that steer the search (bumps' sharp rims, noise, grazing normals), and on random
 * fields of odd sizes whose normals include the ones that steer it (flat, axis-aligned, grazing,
 * pointing away). Its errors are floating-point sums, so equal bytes here mean the same
 * operations in the same order (see wasm/bc1.ts).
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { builtInNormals } from '../../../../src/assets/built-in';
import { BUILT_IN_MAPS } from '../../../../src/assets/manifest';
import { testMap } from '../../../../src/assets/test-maps';
import { encodeBC1Normals, encodeBC1NormalsScalar, type BC1NormalsOptions } from '../../../../src/texture/codecs/bc1/bc1-encoder';
import { encodeBC1NormalsWasm, hasBC1Wasm } from '../../../../src/texture/codecs/bc1/bc1-wasm';

type Field = { width: number; height: number; normals: Float32Array };

function expectSame(field: Field, options: BC1NormalsOptions, what: string): void {
  const wasm = encodeBC1NormalsWasm(field, options)!;
  const scalar = encodeBC1NormalsScalar(field, options);
  let differing = 0;
  for (let i = 0; i < scalar.length; i++) if (wasm[i] !== scalar[i]) differing++;
  expect(differing, `${what}: bytes that differ`).toBe(0);
  expect(wasm.length).toBe(scalar.length);
}

const METRICS = ['normal', 'normal-xy'] as const;

describe('the WebAssembly BC1 encoder', () => {
  it('runs in Node (WebAssembly with SIMD), and encodeBC1Normals uses it', () => {
    expect(hasBC1Wasm()).toBe(true);
    const field = testMap('bumps', 16);
    const options = { quality: 'high', metric: 'normal' } as const;
    expect(Array.from(encodeBC1Normals(field, options))).toEqual(Array.from(encodeBC1NormalsWasm(field, options)!));
  });

  it('gives the TypeScript encoder’s bytes on the built-in maps, both metrics, fast and high', () => {
    for (const map of BUILT_IN_MAPS) {
      const field = builtInNormals(map.id, 256);
      for (const metric of METRICS)
        for (const quality of ['fast', 'high'] as const) expectSame(field, { metric, quality }, `${map.id} ${metric} ${quality}`);
    }
  });

  it('gives the same bytes on the maps that steer the search, with either objective', () => {
    for (const name of ['bumps', 'noise', 'grazing'] as const) {
      const field = testMap(name, 64);
      for (const metric of METRICS)
        for (const objective of ['mean', 'worst'] as const)
          expectSame(field, { metric, quality: 'high', objective }, `${name} ${metric} ${objective}`);
    }
  });

  it('gives the same bytes on random fields of any size', () => {
    const special = fc.constantFrom([0, 0, 1], [1, 0, 0], [0, -1, 0], [0.999, 0, 0.0447], [0.6, 0.8, 0], [0, 0, -1], [0.3, -0.4, 0.866]);
    const normal = fc.oneof(
      special,
      fc.tuple(
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
      ),
    );
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 13 }),
        fc.integer({ min: 1, max: 9 }),
        fc.constantFrom(...METRICS),
        fc.constantFrom('fast', 'high'),
        fc.constantFrom('mean', 'worst'),
        fc.array(normal, { minLength: 13 * 9, maxLength: 13 * 9 }),
        (width, height, metric, quality, objective, vectors) => {
          const normals = new Float32Array(width * height * 3);
          for (let i = 0; i < width * height; i++) {
            const [x, y, z] = vectors[i];
            const length = Math.hypot(x, y, z) || 1;
            normals.set([x / length, y / length, z / length], 3 * i);
          }
          expectSame({ width, height, normals }, { metric, quality, objective }, `${width}×${height} ${metric} ${quality} ${objective}`);
        },
      ),
      { numRuns: 300, seed: 2718 },
    );
  });

  it('gives the same bytes where many of the cluster fit’s splits tie: blocks of two or three normals, some a byte apart', () => {
    // Texels alike make splits whose scores are equal in real numbers and differ only by rounding;
    // the WebAssembly search keeps every split its cheap first pass cannot rule out, and these are
    // the blocks where that pass has the least room.
    const unit = fc
      .tuple(fc.double({ min: -0.9, max: 0.9, noNaN: true }), fc.double({ min: -0.9, max: 0.9, noNaN: true }))
      .map(([x, y]) => [x, y, Math.sqrt(Math.max(0, 1 - x * x - y * y))] as const);
    const palette = fc.tuple(unit, fc.integer({ min: 0, max: 2 }), fc.double({ min: 0, max: 0.02, noNaN: true }));
    fc.assert(
      fc.property(
        fc.array(palette, { minLength: 16, maxLength: 16 }),
        fc.array(fc.integer({ min: 0, max: 2 }), { minLength: 256, maxLength: 256 }),
        fc.constantFrom(...METRICS),
        (palettes, picks, metric) => {
          const normals = new Float32Array(16 * 16 * 3);
          for (let t = 0; t < 256; t++) {
            const block = ((t >> 6) << 2) | ((t & 15) >> 2);
            const [[x, y], extra, spread] = palettes[block];
            // Entry 0 the base normal, 1 and 2 turned from it by up to `spread` (a byte is about 0.008).
            const pick = Math.min(picks[t], extra);
            const a = x + (pick === 1 ? spread : 0),
              b = y + (pick === 2 ? spread : 0);
            const length = Math.hypot(a, b, Math.sqrt(Math.max(0, 1 - a * a - b * b))) || 1;
            normals.set([a / length, b / length, Math.sqrt(Math.max(0, 1 - a * a - b * b)) / length], 3 * t);
          }
          expectSame({ width: 16, height: 16, normals }, { metric, quality: 'high' }, `ties ${metric}`);
        },
      ),
      { numRuns: 40, seed: 1618 },
    );
  });
});
