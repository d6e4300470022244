/**
 * The WebAssembly BC4 encoder (wasm/bc4.ts) against the TypeScript one, its oracle: the same bytes
 * for every quality and channel, on the built-in maps' BC5 texels, on random images of odd sizes
 * (edges read as `readBlock` reads them) and on the blocks that steer the search (flat, two values,
 * touching 0 and 255); and the committed modules (this one and wasm/bc1.ts) are what their sources
 * compile to now.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bytesModule, compile, WASM_MODULES } from '../../../../scripts/build-wasm';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { builtInNormals } from '../../../../src/assets/built-in';
import { BUILT_IN_MAPS } from '../../../../src/assets/manifest';
import { encodeBC4ChannelScalar } from '../../../../src/texture/codecs/bc4/bc4-encoder';
import { encodeBC4ChannelWasm, hasBC4Wasm } from '../../../../src/texture/codecs/bc4/bc4-wasm';
import { encodeNormalsRGBA8 } from '../../../../src/texture/normals/normal-map';

const root = join(import.meta.dirname, '..', '..', '..', '..');
const both = (rgba: Uint8Array, width: number, height: number, channel: number, high: boolean) => ({
  wasm: encodeBC4ChannelWasm(rgba, width, height, channel, high),
  scalar: encodeBC4ChannelScalar(rgba, width, height, channel, high ? 'high' : 'fast'),
});

describe('the WebAssembly BC4 encoder', () => {
  it('runs in Node (WebAssembly with SIMD)', () => {
    expect(hasBC4Wasm()).toBe(true);
  });

  it('gives the TypeScript encoder’s bytes on the built-in maps’ x and y, fast and high', () => {
    for (const map of BUILT_IN_MAPS) {
      const rgba = encodeNormalsRGBA8(builtInNormals(map.id, map.width), { zeroBlue: true });
      for (const high of [false, true])
        for (const channel of [0, 1]) {
          const { wasm, scalar } = both(rgba, map.width, map.height, channel, high);
          expect(Buffer.from(wasm!).equals(Buffer.from(scalar)), `${map.id} channel ${channel} ${high ? 'high' : 'fast'}`).toBe(true);
        }
    }
  });

  it('gives the same bytes on random images of any size, and on the blocks that steer the search', () => {
    const special = fc.constantFrom(0, 1, 2, 127, 128, 253, 254, 255);
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 19 }),
        fc.integer({ min: 1, max: 13 }),
        fc.boolean(),
        fc.integer({ min: 0, max: 3 }),
        fc.array(fc.oneof(fc.integer({ min: 0, max: 255 }), special), { minLength: 19 * 13 * 4, maxLength: 19 * 13 * 4 }),
        (width, height, high, channel, texels) => {
          const rgba = Uint8Array.from(texels.slice(0, width * height * 4));
          const { wasm, scalar } = both(rgba, width, height, channel, high);
          expect(Array.from(wasm!)).toEqual(Array.from(scalar));
        },
      ),
      { numRuns: 300, seed: 4242 },
    );
  });

  it('every committed module (BC4’s and BC1’s) is what its source compiles to now (npm run wasm)', async () => {
    for (const { source, bytes, name } of WASM_MODULES)
      expect(readFileSync(join(root, bytes), 'utf8')).toBe(bytesModule(name, source, await compile(source)));
  });
});
