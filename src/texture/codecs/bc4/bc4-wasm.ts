/**
 * The WebAssembly BC4 encoder (wasm/bc4.ts, compiled with SIMD by `npm run wasm`): the same
 * blocks as the TypeScript one (src/texture/codecs/bc4/bc4-encoder.ts, which stays the oracle and
 * the fallback), several times faster. Instantiated once per thread, synchronously from bytes the
 * bundle carries (a module of 2 KB: the page, a Worker and Node alike). Null where WebAssembly or
 * its SIMD is missing; `encodeBC4Channel` then runs the TypeScript encoder.
 */
import { BC4_WASM } from './bc4-wasm-bytes';

interface Exports {
  memory: WebAssembly.Memory;
  inputOffset(): number;
  outputOffset(width: number): number;
  reserve(width: number): void;
  encodeStrip(width: number, channel: number, high: number): void;
}

let instance: Exports | null | undefined;

function decodeBase64(text: string): Uint8Array<ArrayBuffer> {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

function load(): Exports | null {
  if (instance !== undefined) return instance;
  try {
    const module = new WebAssembly.Module(decodeBase64(BC4_WASM));
    const abort = () => {
      throw new Error('The BC4 WebAssembly encoder stopped.');
    };
    instance = new WebAssembly.Instance(module, { env: { abort } }).exports as unknown as Exports;
  } catch {
    instance = null; // no WebAssembly, or no SIMD: the TypeScript encoder does the work
  }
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
