/**
 * The WebAssembly BC1 encoder for normal maps (wasm/bc1.ts and wasm/bc1/, compiled with SIMD by
 * `npm run wasm`): the blocks encodeBC1NormalsScalar (bc1-encoder.ts, the TypeScript encoder that
 * stays the oracle and the fallback) makes, byte for byte, faster. Instantiated once per thread
 * (src/texture/codecs/wasm-instance.ts); null where WebAssembly or its SIMD is missing.
 */
import { instantiateWasm } from '../wasm-instance';
import { WORST_WEIGHT } from './bc1-block-error';
import type { BC1Metric, BC1Objective, BC1Quality } from './bc1-options';
import { BC1_WASM } from './bc1-wasm-bytes';

interface Exports {
  memory: WebAssembly.Memory;
  inputOffset(): number;
  outputOffset(width: number): number;
  reserve(width: number): void;
  configure(xy: number, high: number, worstWeight: number): void;
  encodeStrip(width: number): void;
}

let instance: Exports | null | undefined;

function load(): Exports | null {
  if (instance === undefined) instance = instantiateWasm<Exports>(BC1_WASM, 'BC1');
  return instance;
}

/** Whether the WebAssembly BC1 encoder runs here. */
export function hasBC1Wasm(): boolean {
  return load() !== null;
}

/**
 * A field of unit normals as BC1 blocks for a normal metric, by the WebAssembly encoder: a strip
 * of four rows at a time, copied into its memory (the rows past the last one copies of it, as
 * encodeNormalBlock reads them). Null where it cannot run.
 */
export function encodeBC1NormalsWasm(
  field: { width: number; height: number; normals: Float32Array },
  options: { quality?: BC1Quality; metric: Exclude<BC1Metric, 'rgb'>; objective?: BC1Objective; onProgress?: (fraction: number) => void },
): Uint8Array | null {
  const wasm = load();
  if (!wasm) return null;
  const { width, height, normals } = field;
  const worstWeight = (options.objective ?? 'mean') === 'mean' ? 0 : WORST_WEIGHT[options.metric];
  wasm.configure(options.metric === 'normal-xy' ? 1 : 0, options.quality === 'high' ? 1 : 0, worstWeight);
  wasm.reserve(width);
  const across = Math.ceil(width / 4);
  const down = Math.ceil(height / 4);
  const out = new Uint8Array(across * down * 8);
  const input = wasm.inputOffset();
  const output = wasm.outputOffset(width);
  const row = width * 3;
  for (let by = 0; by < down; by++) {
    const strip = new Float32Array(wasm.memory.buffer, input, 4 * row);
    for (let y = 0; y < 4; y++) {
      const sy = Math.min(by * 4 + y, height - 1);
      strip.set(normals.subarray(sy * row, sy * row + row), y * row);
    }
    wasm.encodeStrip(width);
    out.set(new Uint8Array(wasm.memory.buffer, output, across * 8), by * across * 8);
    if (options.onProgress && (by % 8 === 7 || by === down - 1)) options.onProgress((by + 1) / down);
  }
  return out;
}
