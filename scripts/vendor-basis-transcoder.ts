/**
 * `npm run vendor`: writes src/vendor/basis_transcoder.js, three.js's Basis Universal
 * transcoder script with its embind glue making no code from text, so that the page can run it
 * under its Content Security Policy (scripts/lib/basis-transcoder-patch.ts says what changes
 * and why). The WebAssembly is three.js's own file, unchanged (src/app/basis-transcoder.ts).
 * Fails, writing nothing, when node_modules holds another three.js's transcoder.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { patchBasisTranscoder } from './lib/basis-transcoder-patch';
import { TRANSCODER_DIR } from './lib/basis-transcoder';

export const VENDORED_TRANSCODER = join(import.meta.dirname, '..', 'src', 'vendor', 'basis_transcoder.js');

/** The patched script, made from node_modules' three.js. */
export function vendoredTranscoderText(): string {
  return patchBasisTranscoder(readFileSync(join(TRANSCODER_DIR, 'basis_transcoder.js'), 'utf8'));
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const text = vendoredTranscoderText();
  writeFileSync(VENDORED_TRANSCODER, text);
  console.log(`${VENDORED_TRANSCODER}: ${Buffer.byteLength(text)} bytes`);
}
