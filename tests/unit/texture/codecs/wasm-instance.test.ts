/**
 * Instantiating the WebAssembly encoders (src/texture/codecs/wasm-instance.ts): the committed
 * modules instantiate here with their exports, and where they cannot run (no WebAssembly at all,
 * or bytes this engine refuses, as an engine without SIMD refuses these) the answer is null, so
 * the callers run their TypeScript encoders instead of failing.
 */
import { afterEach, describe, expect, it, vi } from 'vitest';
import { BC1_WASM } from '../../../../src/texture/codecs/bc1/bc1-wasm-bytes';
import { BC4_WASM } from '../../../../src/texture/codecs/bc4/bc4-wasm-bytes';
import { instantiateWasm } from '../../../../src/texture/codecs/wasm-instance';

describe('instantiateWasm', () => {
  afterEach(() => vi.unstubAllGlobals());

  it('instantiates both committed modules with the exports their wrappers call', () => {
    const bc1 = instantiateWasm<Record<string, unknown>>(BC1_WASM, 'BC1')!;
    for (const name of ['memory', 'inputOffset', 'outputOffset', 'reserve', 'configure', 'encodeStrip'])
      expect(bc1[name], name).toBeDefined();
    const bc4 = instantiateWasm<Record<string, unknown>>(BC4_WASM, 'BC4')!;
    for (const name of ['memory', 'inputOffset', 'outputOffset', 'reserve', 'encodeStrip']) expect(bc4[name], name).toBeDefined();
  });

  it('answers null where there is no WebAssembly', () => {
    vi.stubGlobal('WebAssembly', undefined);
    expect(instantiateWasm(BC1_WASM, 'BC1')).toBeNull();
  });

  it('answers null for bytes the engine refuses', () => {
    // A module header followed by a section this engine cannot read.
    expect(instantiateWasm(btoa(String.fromCharCode(0, 97, 115, 109, 1, 0, 0, 0, 0x7b, 0x7b)), 'broken')).toBeNull();
  });
});
