/**
 * The page's copy of basis_universal's encoder glue (src/vendor/basis_encoder.js, made by
 * `npm run vendor` from ktx2-encoder 0.6.0's file, scripts/lib/basis-encoder-patch.ts): it is
 * what the patch makes of node_modules' file now, byte for byte; it neither makes code from
 * text nor holds module syntax, where the package's file makes code with `new Function` in two
 * places; another upstream file is refused by its digest. Run in a V8 context that refuses code
 * from strings (as the page's CSP does), it encodes the built-in wavy map at 256² to UASTC and
 * to ETC1S with the normal-map settings (src/workbench/basis-encode.ts); basisu 1.16 reads the
 * files back (`-unpack`) within the stated angle of the source, the page's transcoder reads them
 * too, and ktx-parse finds what was asked: supercompression, every level, a linear transfer
 * function, the colour and alpha channels.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { read } from 'ktx-parse';
import { describe, expect, it } from 'vitest';
import { ENCODER_DIR, loadBasisEncoderWithoutEval } from '../../../scripts/lib/basis-encoder';
import { ENCODER_UPSTREAM_SHA256, MODULE_SYNTAX, patchBasisEncoder } from '../../../scripts/lib/basis-encoder-patch';
import { loadBasisTranscoderWithoutEval } from '../../../scripts/lib/basis-transcoder';
import { BasisPatchError, CODE_FROM_STRINGS, sha256 } from '../../../scripts/lib/basis-transcoder-patch';
import { basisuBinary, transcodedLevel0 } from '../../../scripts/lib/basisu';
import { FORBIDDEN } from '../../../scripts/lib/check-markup';
import { VENDORED_ENCODER, VENDORED_TRANSCODER, vendoredEncoderText } from '../../../scripts/vendor-basis-transcoder';
import { builtInNormals } from '../../../src/assets/built-in';
import { transcodeBasis } from '../../../src/texture/basis-transcode';
import { unpackNormals } from '../../../src/texture/normal-codec';
import { compareNormals } from '../../../src/texture/normals/normal-error';
import { encodeNormalsRGBA8 } from '../../../src/texture/normals/normal-map';
import { encodeBasisNormalMap, type BasisCodec } from '../../../src/workbench/basis-encode';

const upstream = readFileSync(join(ENCODER_DIR, 'basis_encoder.js'), 'utf8');
const vendored = readFileSync(VENDORED_ENCODER, 'utf8');
const everyUse = (text: string) => [...text.matchAll(new RegExp(CODE_FROM_STRINGS, 'g'))].map((m) => m[0]);
const figures = JSON.parse(readFileSync(join(import.meta.dirname, '..', '..', '..', 'bench', 'results', 'basis-figures.json'), 'utf8')) as {
  maps: Array<{ map: string; codecs: Array<{ codec: BasisCodec; targets: Record<string, { mean: number; max: number }> }> }>;
};

/** basisu 1.16's own figures for the wavy map at 512² (bench/results/basis-figures.json), read back as BC7. */
const basisuWavy = (codec: BasisCodec) => figures.maps.find((m) => m.map === 'wavy')!.codecs.find((c) => c.codec === codec)!.targets.bc7;

/**
 * The bound on level 0's angle: twice basisu's figure at 512². The test encodes the map at 256²
 * (about a second, where 512² UASTC takes three): the same waves over half the texels change
 * twice as fast across a 4×4 block, and a block's error grows with that change, at most about
 * in proportion. A wrong setting is far outside it: x and y swapped, or y lost from alpha, is
 * tens of degrees; the shipped files' figures at 512² and this encoder's agree within 2 %.
 */
const MARGIN = 2;

describe('the vendored encoder script', () => {
  it('is what npm run vendor makes of ktx2-encoder 0.6.0’s file, byte for byte', () => {
    expect(sha256(upstream)).toBe(ENCODER_UPSTREAM_SHA256);
    expect(vendored === vendoredEncoderText(), 'src/vendor/basis_encoder.js is stale: npm run vendor').toBe(true);
  });

  it('makes no code from text and holds no module syntax, where the package’s file uses new Function twice', () => {
    expect(everyUse(upstream)).toEqual(['new Function', 'new Function']);
    expect(MODULE_SYNTAX.test(upstream)).toBe(true);
    expect(everyUse(vendored)).toEqual([]);
    expect(MODULE_SYNTAX.exec(vendored)?.[0] ?? 'none').toBe('none');
    for (const [pattern, what] of FORBIDDEN) expect(pattern.test(vendored), what).toBe(false);
    expect(/\bcreateJsInvoker\b|new Function|\bFunction\(/.exec(vendored)?.[0] ?? 'none').toBe('none');
  });

  it('refuses another upstream file by its digest, and names the file to update', () => {
    const other = upstream.replace('function craftInvokerFunction(', 'function craftInvokerFunction (');
    expect(() => patchBasisEncoder(other)).toThrow(BasisPatchError);
    expect(() => patchBasisEncoder(other)).toThrow(
      /not ktx2-encoder 0\.6\.0's \(SHA-256 [0-9a-f]{64}, expected 059621ec.*basis-encoder-patch\.ts/s,
    );
  });
});

describe.skipIf(basisuBinary() === null)('run where code from strings is refused, as under the page’s CSP', async () => {
  const encoder = await loadBasisEncoderWithoutEval(vendored);
  const transcoder = await loadBasisTranscoderWithoutEval(readFileSync(VENDORED_TRANSCODER, 'utf8'));
  const size = 256;
  const source = builtInNormals('wavy', size);
  const rgba = encodeNormalsRGBA8(source);

  it.each(['uastc', 'etc1s'] as const)('%s: encoded with the normal-map settings, read back within the stated angle', (codec) => {
    const stages: string[] = [];
    const file = encodeBasisNormalMap(encoder, rgba, size, size, codec, (stage) => stages.push(stage));
    expect(stages).toEqual(['source', 'encoded']);

    const ktx = read(file);
    const [dfd] = ktx.dataFormatDescriptor;
    expect(ktx.supercompressionScheme, 'UASTC: zstd (2); ETC1S: BasisLZ (1)').toBe(codec === 'uastc' ? 2 : 1);
    expect(ktx.levels).toHaveLength(9); // 256 down to 1
    expect([ktx.pixelWidth, ktx.pixelHeight]).toEqual([size, size]);
    expect(dfd.transferFunction, 'linear (1), not sRGB (2)').toBe(1);
    // UASTC: one RGBA sample (3); ETC1S: RGB (0) then AAA (15), y in its own slice.
    expect(dfd.colorModel).toBe(codec === 'uastc' ? 166 : 163);
    expect(dfd.samples.map((s) => s.channelType)).toEqual(codec === 'uastc' ? [3] : [0, 15]);

    const { width, height, rgba: unpacked } = transcodedLevel0(file).bc7;
    const { stats } = compareNormals(source, unpackNormals(unpacked, width, height, 'xy-ra'));
    const bound = basisuWavy(codec);
    expect(stats.mean, `mean against ${MARGIN} × basisu's ${bound.mean}° at 512²`).toBeLessThan(MARGIN * bound.mean);
    expect(stats.max, `max against ${MARGIN} × basisu's ${bound.max}° at 512²`).toBeLessThan(MARGIN * bound.max);

    // The page's own reader (three.js's transcoder, the copy that runs under the CSP) takes it, every level.
    expect(transcodeBasis(transcoder, file, 'bc7').image.levels).toHaveLength(9);
  });
});
