/**
 * basis_universal's encoder (ktx2-encoder 0.6.0's WebAssembly, unchanged) in Node, for the
 * tests: the page's copy of its glue (src/vendor/basis_encoder.js, made without code from text)
 * run as a classic script defining `BASIS`, in a V8 context that refuses code made from strings
 * as the page's CSP does (the encoder's clock is `performance.now()`; `codeGeneration: { strings: false }`; WebAssembly allowed, as
 * 'wasm-unsafe-eval' allows it). The WebAssembly is handed in as bytes (`wasmBinary`), as the
 * page's Worker hands it, then `initializeBasis()`.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { createContext, runInContext } from 'node:vm';
import type { BasisEncoderModule } from '../../src/workbench/basis-encode';

export const ENCODER_DIR = join(import.meta.dirname, '..', '..', 'node_modules', 'ktx2-encoder', 'dist', 'basis');

type Factory = (module: Record<string, unknown>) => Promise<Record<string, unknown>>;

/** An encoder script (its text) run in a fresh V8 context where eval and new Function throw an EvalError. */
export async function loadBasisEncoderWithoutEval(script: string): Promise<BasisEncoderModule> {
  const context = createContext({ TextDecoder, console, performance }, { codeGeneration: { strings: false, wasm: true } });
  runInContext(script, context, { filename: 'basis_encoder.js' });
  const factory = runInContext('BASIS', context) as Factory;
  const module = await factory({ wasmBinary: new Uint8Array(readFileSync(join(ENCODER_DIR, 'basis_encoder.wasm'))) });
  (module.initializeBasis as () => void)();
  return module as unknown as BasisEncoderModule;
}
