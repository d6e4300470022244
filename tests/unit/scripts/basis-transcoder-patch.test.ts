/**
 * The page's copy of three.js's Basis transcoder (src/vendor/basis_transcoder.js, made by
 * `npm run vendor` from three 0.187's file, scripts/lib/basis-transcoder-patch.ts): it is what
 * the patch makes of node_modules' file now, byte for byte; it uses neither the Function
 * constructor nor eval, where three.js's file does in four places; it runs in a V8 context that
 * refuses code made from strings (as the page's CSP does), where three.js's own file fails with
 * an EvalError; and there it gives three.js's own transcoder's bytes, every level, for the six
 * shipped Basis files on every target the lesson reads, and the same refusals. Another
 * upstream file is refused by its digest.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { loadBasisTranscoder, loadBasisTranscoderWithoutEval, TRANSCODER_DIR } from '../../../scripts/lib/basis-transcoder';
import {
  BasisPatchError,
  CODE_FROM_STRINGS,
  patchBasisTranscoder,
  UPSTREAM_SHA256,
  sha256,
} from '../../../scripts/lib/basis-transcoder-patch';
import { FORBIDDEN } from '../../../scripts/lib/check-markup';
import { ASSET_DIR } from '../../../scripts/make-assets';
import { VENDORED_TRANSCODER, vendoredTranscoderText } from '../../../scripts/vendor-basis-transcoder';
import { BUILT_IN_MAPS, SHIPPED_BASIS_CODECS } from '../../../src/assets/manifest';
import type { BasisTarget } from '../../../src/devices/basis-targets';
import { transcodeBasis } from '../../../src/texture/basis-transcode';

const upstream = readFileSync(join(TRANSCODER_DIR, 'basis_transcoder.js'), 'utf8');
const vendored = readFileSync(VENDORED_TRANSCODER, 'utf8');
const TARGETS: ReadonlyArray<Exclude<BasisTarget, 'pvrtc'>> = ['astc-4x4', 'bc7', 'bc3', 'bc1', 'etc2', 'etc1', 'rgba32'];
const everyUse = (text: string) => [...text.matchAll(new RegExp(CODE_FROM_STRINGS, 'g'))].map((m) => m[0]);

describe('the vendored transcoder script', () => {
  it('is what npm run vendor makes of three 0.187’s file, byte for byte', () => {
    expect(sha256(upstream)).toBe(UPSTREAM_SHA256);
    expect(vendored === vendoredTranscoderText(), 'src/vendor/basis_transcoder.js is stale: npm run vendor').toBe(true);
  });

  it('uses no Function constructor and no eval, where three.js’s file does in four places', () => {
    expect(everyUse(upstream)).toEqual(['instanceof Function', 'Function,', 'return Function', 'Function,']);
    expect(everyUse(vendored)).toEqual([]);
    for (const [pattern, what] of FORBIDDEN) expect(pattern.test(vendored), what).toBe(false);
    expect(/\bnewFunc\b|\bcreateJsInvoker\b|new Function|\bFunction\(/.exec(vendored)?.[0] ?? 'none').toBe('none');
  });

  it('refuses another upstream file by its digest, and names the file to update', () => {
    const other = upstream.replace('function craftInvokerFunction(', 'function craftInvokerFunction (');
    expect(() => patchBasisTranscoder(other)).toThrow(BasisPatchError);
    expect(() => patchBasisTranscoder(other)).toThrow(
      /not three 0\.187's \(SHA-256 [0-9a-f]{64}, expected 8478b5b6.*basis-transcoder-patch\.ts/s,
    );
  });
});

describe('run where code from strings is refused, as under the page’s CSP', async () => {
  const theirs = await loadBasisTranscoder();
  const ours = await loadBasisTranscoderWithoutEval(vendored);

  it('three.js’s own file cannot start there (an EvalError), the vendored one does', async () => {
    await expect(loadBasisTranscoderWithoutEval(upstream)).rejects.toThrow(/Code generation from strings disallowed/);
    expect(typeof ours.KTX2File).toBe('function');
  });

  it.each(BUILT_IN_MAPS.flatMap((map) => SHIPPED_BASIS_CODECS.map((codec) => map.basis[codec])))(
    '%s: three.js’s bytes on every target, every level',
    (name) => {
      const bytes = new Uint8Array(readFileSync(join(ASSET_DIR, name)));
      for (const target of TARGETS) {
        const a = transcodeBasis(theirs, bytes, target).image;
        const b = transcodeBasis(ours, bytes, target).image;
        expect(b.levels.length, target).toBe(10);
        expect([b.format, b.width, b.height], target).toEqual([a.format, a.width, a.height]);
        b.levels.forEach((level, i) =>
          expect(Buffer.compare(Buffer.from(level.data), Buffer.from(a.levels[i].data)), `${target} level ${i}`).toBe(0),
        );
      }
    },
  );

  it('passes strings (their own destructor: freed after each call) as three.js’s does: the key/value data, and no heap growth', () => {
    type Keyed = { hasKey(key: string): boolean; getKeyValueSize(key: string): number; getKeyValue(key: string, dst: Uint8Array): number };
    type Heap = { HEAPU8: Uint8Array };
    const bytes = new Uint8Array(readFileSync(join(ASSET_DIR, BUILT_IN_MAPS[2].basis.etc1s)));
    const keys = (basis: typeof ours) => {
      const file = new basis.KTX2File(bytes) as unknown as Keyed & { delete(): void };
      const size = file.getKeyValueSize('KTXwriter');
      const value = new Uint8Array(size);
      const got = file.getKeyValue('KTXwriter', value);
      const said = [file.hasKey('KTXwriter'), file.hasKey('KTXnone'), size, got, new TextDecoder().decode(value)];
      // 20 000 calls with a 4 kB key: 80 MB of the heap if the strings were not freed.
      const heap = () => (basis as unknown as Heap).HEAPU8.buffer.byteLength;
      const before = heap();
      const long = 'k'.repeat(4096);
      for (let i = 0; i < 20_000; i++) file.hasKey(long);
      file.delete();
      return [...said, heap() - before];
    };
    const theirsSaid = keys(theirs);
    expect(theirsSaid.slice(0, 3)).toEqual([true, false, 21]);
    expect(theirsSaid[4]).toMatch(/^Basis Universal 1\.16/);
    expect(keys(ours)).toEqual(theirsSaid);
    expect(theirsSaid.at(-1)).toBe(0);
  });

  it('refuses what three.js’s refuses, with the same phrase, and goes on transcoding after', () => {
    const bytes = new Uint8Array(readFileSync(join(ASSET_DIR, BUILT_IN_MAPS[0].basis.uastc)));
    const cut = bytes.subarray(0, 4000);
    const refusal = (basis: typeof ours) => {
      try {
        transcodeBasis(basis, cut, 'bc3');
        return 'no refusal';
      } catch (error) {
        return error instanceof Error ? error.message : String(error);
      }
    };
    expect(refusal(ours)).toMatch(/transcoder refuses/);
    expect(refusal(ours)).toBe(refusal(theirs));
    expect(transcodeBasis(ours, bytes, 'bc7').image.levels).toHaveLength(10);
  });
});
