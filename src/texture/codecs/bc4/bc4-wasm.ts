/**
 * The WebAssembly BC4 encoder (wasm/bc4.ts, compiled with SIMD by `npm run wasm`): the same
 * blocks as the TypeScript one (src/texture/codecs/bc4/bc4-encoder.ts, which stays the oracle and
 * the fallback), several times faster. Instantiated once per thread, synchronously from bytes the
 * bundle carries (a module of 2 KB: the page, a Worker and Node alike). Null where WebAssembly or
 * its SIMD is missing; `encodeBC4Channel` then runs the TypeScript encoder.
 */
import { instantiateWasm } from '../wasm-instance';
import { BC4_WASM } from './bc4-wasm-bytes';

interface Exports {
  memory: WebAssembly.Memory;
  inputOffset(): number;
  outputOffset(width: number): number;
  reserve(width: number): void;
  encodeStrip(width: number, channel: number, high: number): void;
}

let instance: Exports | null | undefined;

function load(): Exports | null {
  if (instance === undefined) instance = instantiateWasm<Exports>(BC4_WASM, 'BC4');
  return instance;
}

/** Whether the WebAssembly encoder runs here. */
export function hasBC4Wasm(): boolean {
  return load() !== null;
}

/**
 * One channel of an RGBA image as BC4 blocks, by the WebAssembly encoder: a strip of four rows at
 * a time (the rows past the last one copies of it, as `readBlock` reads them). Null where it cannot run.
 */
export function encodeBC4ChannelWasm(
  rgba: Uint8Array,
  width: number,
  height: number,
  channel: number,
  high: boolean,
  onProgress?: (fraction: number) => void,
): Uint8Array | null {
  const wasm = load();
  if (!wasm) return null;
  const across = Math.ceil(width / 4);
  const down = Math.ceil(height / 4);
  const out = new Uint8Array(across * down * 8);
  wasm.reserve(width);
  const input = wasm.inputOffset();
  const output = wasm.outputOffset(width);
  const row = width * 4;
  for (let by = 0; by < down; by++) {
    const memory = new Uint8Array(wasm.memory.buffer);
    for (let y = 0; y < 4; y++) {
      const sy = Math.min(by * 4 + y, height - 1);
      memory.set(rgba.subarray(sy * row, sy * row + row), input + y * row);
    }
    wasm.encodeStrip(width, channel, high ? 1 : 0);
    out.set(new Uint8Array(wasm.memory.buffer, output, across * 8), by * across * 8);
    if (onProgress && (by % 8 === 7 || by === down - 1)) onProgress((by + 1) / down);
  }
  return out;
}
