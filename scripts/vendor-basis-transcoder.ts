/**
 * `npm run vendor`: writes src/vendor/basis_transcoder.js, three.js's Basis Universal
 * transcoder script, and src/vendor/basis_encoder.js, basis_universal's encoder glue as
 * ktx2-encoder ships it, each with its embind glue making no code from text, so that the page
 * can run them under its Content Security Policy (scripts/lib/basis-transcoder-patch.ts and
 * scripts/lib/basis-encoder-patch.ts say what changes and why). The WebAssembly files are the
 * packages' own, unchanged (src/app/basis-transcoder.ts, src/workbench/basis-worker.ts).
 * Fails, writing nothing, when node_modules holds another three.js's transcoder or another
 * ktx2-encoder's encoder.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { ENCODER_DIR } from './lib/basis-encoder';
import { patchBasisEncoder } from './lib/basis-encoder-patch';
import { patchBasisTranscoder } from './lib/basis-transcoder-patch';
import { TRANSCODER_DIR } from './lib/basis-transcoder';

export const VENDORED_TRANSCODER = join(import.meta.dirname, '..', 'src', 'vendor', 'basis_transcoder.js');
export const VENDORED_ENCODER = join(import.meta.dirname, '..', 'src', 'vendor', 'basis_encoder.js');

/** The patched transcoder script, made from node_modules' three.js. */
export function vendoredTranscoderText(): string {
  return patchBasisTranscoder(readFileSync(join(TRANSCODER_DIR, 'basis_transcoder.js'), 'utf8'));
}

/** The patched encoder script, made from node_modules' ktx2-encoder. */
export function vendoredEncoderText(): string {
  return patchBasisEncoder(readFileSync(join(ENCODER_DIR, 'basis_encoder.js'), 'utf8'));
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  const files: Array<[string, string]> = [
    [VENDORED_TRANSCODER, vendoredTranscoderText()],
    [VENDORED_ENCODER, vendoredEncoderText()],
  ];
  for (const [path, text] of files) {
    writeFileSync(path, text);
    console.log(`${path}: ${Buffer.byteLength(text)} bytes`);
  }
}
