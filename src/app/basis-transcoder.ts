/**
 * three.js's Basis Universal transcoder in the page, loaded the first time a Basis file is
 * brought and never before: the script is src/vendor/basis_transcoder.js (three 0.187's file,
 * its embind glue rewritten to make no code from text, `npm run vendor`, since the page's CSP,
 * script-src 'self' 'wasm-unsafe-eval', refuses the `new Function` three.js's file makes every
 * bound method with), the WebAssembly three.js's own file, unchanged; both are files of the
 * site (Vite's `?url`). The script runs as a same-origin classic <script> (it defines the global
 * `BASIS`); its WebAssembly is fetched (connect-src 'self') and compiled by Emscripten's loader,
 * which 'wasm-unsafe-eval' allows. KTX2Loader itself runs the script in a Worker made from a
 * blob: URL, which worker-src 'self' forbids; the transcode here is tens of milliseconds on the
 * main thread. A load that fails, or has not finished in LOAD_LIMIT_MS, is said as a
 * PhrasedError (and tried again the next time).
 */
import scriptUrl from '../vendor/basis_transcoder.js?url';
import wasmUrl from 'three/examples/jsm/libs/basis/basis_transcoder.wasm?url';
import { PhrasedError, phraseOf } from '../i18n/phrase';
import type { BasisModule } from '../texture/basis-transcode';

type Factory = (module: Record<string, unknown>) => Promise<unknown>;

/** Long enough for 580 kB on a slow school connection, short enough that a bring never hangs. */
export const LOAD_LIMIT_MS = 30_000;

let loading: Promise<BasisModule> | null = null;

function loadScript(url: string): Promise<Factory> {
  const known = (globalThis as { BASIS?: Factory }).BASIS;
  if (typeof known === 'function') return Promise.resolve(known); // a load that timed out may have finished since
  return new Promise((resolve, reject) => {
    const script = document.createElement('script');
    script.src = url;
    script.async = true;
    script.onload = () => {
      const factory = (globalThis as { BASIS?: Factory }).BASIS;
      if (typeof factory === 'function') resolve(factory);
      else reject(new PhrasedError({ key: 'file.basis.fetch', vars: { url, status: 'BASIS?' } }));
    };
    script.onerror = () => reject(new PhrasedError({ key: 'file.basis.fetch', vars: { url, status: '—' } }));
    document.head.append(script);
  });
}

async function instantiate(): Promise<BasisModule> {
  const [factory, wasm] = await Promise.all([
    loadScript(scriptUrl),
    fetch(wasmUrl).then((response) => {
      if (!response.ok) throw new PhrasedError({ key: 'file.basis.fetch', vars: { url: wasmUrl, status: response.status } });
      return response.arrayBuffer();
    }),
  ]);
  const module: Record<string, unknown> = { wasmBinary: new Uint8Array(wasm) };
  await new Promise<void>((resolve, reject) => {
    module.onRuntimeInitialized = resolve;
    module.onAbort = (reason: unknown) => reject(reason instanceof Error ? reason : new Error(String(reason)));
    factory(module).catch(reject);
  });
  (module.initializeBasis as () => void)();
  return module as unknown as BasisModule;
}

/** The transcoder, instantiated once (a failed or timed-out load is tried again next time). */
export function basisTranscoder(): Promise<BasisModule> {
  loading ??= new Promise<BasisModule>((resolve, reject) => {
    const timer = setTimeout(
      () => reject(new PhrasedError({ key: 'file.basis.timeout', vars: { seconds: LOAD_LIMIT_MS / 1000 } })),
      LOAD_LIMIT_MS,
    );
    instantiate()
      .then(resolve, reject)
      .finally(() => clearTimeout(timer));
  }).catch((error: unknown) => {
    loading = null;
    throw new PhrasedError({ key: 'file.basis.load', vars: { reason: phraseOf(error) } });
  });
  return loading;
}
