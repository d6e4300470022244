/**
 * The workbench's Basis Universal Worker: basis_universal's encoder (src/vendor/basis_encoder.js,
 * ktx2-encoder's glue rewritten to make no code from text, and the package's WebAssembly,
 * unchanged) loaded on the first request, then one encode per request
 * (src/workbench/basis-encode.ts). The encoder blocks this Worker while it runs: cancelling is
 * terminating it, and the page starts a new one for the next encode. Both files are the site's
 * own (Vite's `?url`): the script is imported as a module (script-src 'self'; it defines
 * `BASIS` on the Worker's global), the WebAssembly fetched (connect-src 'self') and compiled,
 * which 'wasm-unsafe-eval' allows.
 */
/// <reference lib="webworker" />
import scriptUrl from '../vendor/basis_encoder.js?url';
// The package's exports name no file of dist/basis/: the file is taken by its path.
import wasmUrl from '../../node_modules/ktx2-encoder/dist/basis/basis_encoder.wasm?url';
import { encodeBasisNormalMap, type BasisEncoderModule } from './basis-encode';
import type { BasisReply, BasisRequest } from './protocol';

declare const self: DedicatedWorkerGlobalScope & { BASIS?: (module: Record<string, unknown>) => Promise<Record<string, unknown>> };

let encoder: Promise<BasisEncoderModule> | null = null;

async function load(): Promise<BasisEncoderModule> {
  const [, wasm] = await Promise.all([
    import(/* @vite-ignore */ scriptUrl),
    fetch(wasmUrl).then((response) => {
      if (!response.ok) throw new Error(`${wasmUrl}: HTTP ${response.status}`);
      return response.arrayBuffer();
    }),
  ]);
  if (typeof self.BASIS !== 'function') throw new Error(`${scriptUrl} defined no BASIS.`);
  const module = await self.BASIS({ wasmBinary: new Uint8Array(wasm) });
  (module.initializeBasis as () => void)();
  return module as unknown as BasisEncoderModule;
}

const post = (reply: BasisReply, transfer: Transferable[] = []) => self.postMessage(reply, transfer);

self.onmessage = async (event: MessageEvent<BasisRequest>) => {
  const { rgba, width, height, codec } = event.data;
  let loading = true;
  try {
    encoder ??= load();
    const basis = await encoder.catch((error: unknown) => {
      encoder = null;
      throw error;
    });
    loading = false;
    post({ type: 'basis-stage', stage: 'loaded' });
    const started = performance.now();
    const file = encodeBasisNormalMap(basis, new Uint8Array(rgba), width, height, codec, (stage) => post({ type: 'basis-stage', stage }));
    const encodeMs = performance.now() - started;
    post({ type: 'basis-done', file: file.buffer as ArrayBuffer, encodeMs }, [file.buffer as ArrayBuffer]);
  } catch (error) {
    post({ type: 'basis-failed', message: error instanceof Error ? error.message : String(error), loading });
  }
};
