/**
 * three.js's Basis Universal transcoder (three/examples/jsm/libs/basis/basis_transcoder.js and
 * .wasm, the very files KTX2Loader and the page run) instantiated in Node, for the tests: the
 * script is Emscripten's CommonJS-or-global build in a package of ES modules, so a copy named
 * .cjs is required from a temporary folder, and its WebAssembly is handed in as bytes, as
 * KTX2Loader hands it (`{ wasmBinary, onRuntimeInitialized }`, then `initializeBasis()`).
 */
import { copyFileSync, mkdtempSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { BasisModule } from '../../src/texture/basis-transcode';

export const TRANSCODER_DIR = join(import.meta.dirname, '..', '..', 'node_modules', 'three', 'examples', 'jsm', 'libs', 'basis');

type Factory = (module: Record<string, unknown>) => unknown;
let loading: Promise<BasisModule> | null = null;

export function loadBasisTranscoder(): Promise<BasisModule> {
  loading ??= (async () => {
    const copy = join(mkdtempSync(join(tmpdir(), 'nml-basis-transcoder-')), 'basis_transcoder.cjs');
    copyFileSync(join(TRANSCODER_DIR, 'basis_transcoder.js'), copy);
    const factory = createRequire(import.meta.url)(copy) as Factory;
    const wasmBinary = new Uint8Array(readFileSync(join(TRANSCODER_DIR, 'basis_transcoder.wasm')));
    const module: Record<string, unknown> = { wasmBinary };
    await new Promise<void>((resolve) => {
      module.onRuntimeInitialized = resolve;
      factory(module);
    });
    (module.initializeBasis as () => void)();
    return module as unknown as BasisModule;
  })();
  return loading;
}
