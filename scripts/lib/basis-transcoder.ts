/**
 * three.js's Basis Universal transcoder (three/examples/jsm/libs/basis/basis_transcoder.js and
 * .wasm, the very files KTX2Loader runs) instantiated in Node, for the tests: the script is
 * Emscripten's CommonJS-or-global build in a package of ES modules, so a copy named .cjs is
 * required from a temporary folder, and its WebAssembly is handed in as bytes, as KTX2Loader
 * hands it (`{ wasmBinary, onRuntimeInitialized }`, then `initializeBasis()`). The page's copy
 * (src/vendor/basis_transcoder.js, made without code from text) is run as the page runs it: a
 * classic script defining `BASIS`, here in a V8 context that refuses code made from strings as
 * the page's CSP does (`codeGeneration: { strings: false }`; WebAssembly allowed, as
 * 'wasm-unsafe-eval' allows it).
 */
import { copyFileSync, mkdtempSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createContext, runInContext } from 'node:vm';
import type { BasisModule } from '../../src/texture/basis-transcode';

export const TRANSCODER_DIR = join(import.meta.dirname, '..', '..', 'node_modules', 'three', 'examples', 'jsm', 'libs', 'basis');

type Factory = (module: Record<string, unknown>) => Promise<unknown>;
let loading: Promise<BasisModule> | null = null;

const wasmBinary = () => new Uint8Array(readFileSync(join(TRANSCODER_DIR, 'basis_transcoder.wasm')));

/** Runs Emscripten's factory on the transcoder's WebAssembly; rejects when the runtime aborts or throws. */
async function instantiate(factory: Factory): Promise<BasisModule> {
  const module: Record<string, unknown> = { wasmBinary: wasmBinary() };
  await new Promise<void>((resolve, reject) => {
    module.onRuntimeInitialized = resolve;
    module.onAbort = (reason: unknown) => reject(reason instanceof Error ? reason : new Error(String(reason)));
    factory(module).catch(reject);
  });
  (module.initializeBasis as () => void)();
  return module as unknown as BasisModule;
}

/** three.js's own transcoder, with the eval it was built with (once per run). */
export function loadBasisTranscoder(): Promise<BasisModule> {
  loading ??= (() => {
    const copy = join(mkdtempSync(join(tmpdir(), 'nml-basis-transcoder-')), 'basis_transcoder.cjs');
    copyFileSync(join(TRANSCODER_DIR, 'basis_transcoder.js'), copy);
    return instantiate(createRequire(import.meta.url)(copy) as Factory);
  })();
  return loading;
}

/**
 * A transcoder script (its text) run as a classic script in a fresh V8 context where code from
 * strings (eval, new Function) throws an EvalError, as under the page's CSP.
 */
export function loadBasisTranscoderWithoutEval(script: string): Promise<BasisModule> {
  const context = createContext({ TextDecoder, console }, { codeGeneration: { strings: false, wasm: true } });
  runInContext(script, context, { filename: 'basis_transcoder.js' });
  return instantiate(runInContext('BASIS', context) as Factory);
}
