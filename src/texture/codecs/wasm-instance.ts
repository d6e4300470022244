/**
 * Instantiating one of the WebAssembly encoders (wasm/*.ts, compiled by `npm run wasm`, their
 * bytes carried in the bundle as base64): synchronously, once per thread, the same way in the
 * page, a Worker, Node and the CLI, with nothing to fetch (the modules are a few KB). Null where
 * WebAssembly or its SIMD is missing; the caller then runs its TypeScript encoder.
 */

function decodeBase64(text: string): Uint8Array<ArrayBuffer> {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

/** A module's exports, or null where it cannot run here. `name` is for the message of an abort. */
export function instantiateWasm<Exports>(base64: string, name: string): Exports | null {
  try {
    const module = new WebAssembly.Module(decodeBase64(base64));
    const abort = () => {
      throw new Error(`The ${name} WebAssembly encoder stopped.`);
    };
    return new WebAssembly.Instance(module, { env: { abort } }).exports as unknown as Exports;
  } catch {
    return null; // no WebAssembly, or no SIMD
  }
}
