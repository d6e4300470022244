/**
 * Fuzzing the untrusted inputs, seeded so a failure reproduces: DDS and KTX2 files (random bytes
 * and mutations of valid files of every format), share links and stored editor state. Only the
 * typed errors may come out, nothing may hang, and nothing may allocate beyond what the input's
 * length allows.
 */
import fc from 'fast-check';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { decodeShare, encodeShare, ShareError } from '../../../src/editor/share';
import { loadStepText } from '../../../src/editor/storage';
import { DDSError, readDDS, writeDDS, type DDSImage } from '../../../src/texture/containers/dds';
import { levelByteLength, mipChainSizes, type TextureFormat } from '../../../src/texture/storage';
import { KTX2Error, readKTX2, writeKTX2 } from '../../../src/texture/containers/ktx2';

function valid(format: TextureFormat, width: number, height: number, dx10: boolean): Uint8Array {
  const levels = mipChainSizes(width, height).map(([w, h]) => ({
    width: w,
    height: h,
    data: new Uint8Array(levelByteLength(format, w, h)).fill(7),
  }));
  const image: DDSImage = { format, width, height, levels, srgb: false };
  return writeDDS(image, { dx10 });
}

/** An uncompressed DDS of 8×4 texels (one level) described by bit masks. */
function masked(flags: number, bitCount: number, masks: number[]): Uint8Array {
  const bytes = new Uint8Array(128 + (8 * 4 * bitCount) / 8).fill(9);
  const view = new DataView(bytes.buffer);
  [0x20534444, 124, 0x100f, 4, 8, 0, 0, 1].forEach((v, i) => view.setUint32(4 * i, v, true));
  view.setUint32(76, 32, true);
  view.setUint32(80, flags, true);
  view.setUint32(88, bitCount, true);
  masks.forEach((m, i) => view.setUint32(92 + 4 * i, m >>> 0, true));
  return bytes;
}

const seeds = [
  ...(['bc1', 'bc3', 'bc4', 'bc5', 'rgba8', 'bc7'] as const).flatMap((format) => [
    valid(format, 16, 8, format === 'bc7'),
    valid(format, 8, 8, true),
  ]),
  masked(0x40, 24, [0xff0000, 0xff00, 0xff, 0]), //       24-bit BGR
  masked(0x20000, 8, [0xff, 0, 0, 0]), //                 L8
  masked(0x20001, 16, [0xff, 0, 0, 0xff00]), //           A8L8
  masked(0x40, 16, [0xf800, 0x7e0, 0x1f, 0]), //          565
];

/** readDDS may answer only with an image whose levels lie inside the input, or with DDSError. */
function checkRead(bytes: Uint8Array): void {
  let image: DDSImage;
  try {
    image = readDDS(bytes);
  } catch (error) {
    if (!(error instanceof DDSError)) throw error;
    return;
  }
  let total = 0;
  for (const level of image.levels) {
    // Views into the input, or RGBA8 copies of masked texels: at most 4 bytes per input byte (L8).
    expect(level.data.byteLength).toBeLessThanOrEqual(4 * bytes.byteLength);
    total += level.data.byteLength;
  }
  expect(total).toBeLessThanOrEqual(4 * bytes.byteLength);
}

describe('fuzzing readDDS', () => {
  it('50 000 random inputs, some with a real magic and header size', () => {
    fc.assert(
      fc.property(fc.uint8Array({ minLength: 0, maxLength: 512 }), fc.boolean(), (bytes, header) => {
        if (header && bytes.length >= 8) {
          bytes.set([0x44, 0x44, 0x53, 0x20, 124, 0, 0, 0]);
        }
        checkRead(bytes);
      }),
      { numRuns: 50_000, seed: 1 },
    );
  });

  it('60 000 mutations of valid files of every format: flipped bytes, overwritten words, cuts and growth', () => {
    const mutation = fc.record({
      seed: fc.integer({ min: 0, max: seeds.length - 1 }),
      flips: fc.array(fc.record({ at: fc.nat(), value: fc.integer({ min: 0, max: 255 }) }), { maxLength: 8 }),
      word: fc.option(
        fc.record({
          at: fc.integer({ min: 0, max: 147 }),
          value: fc.oneof(fc.constantFrom(0, 1, 0xffffffff, 0x7fffffff, 16384, 16385, 40), fc.nat()),
        }),
      ),
      cut: fc.option(fc.nat()),
      grow: fc.nat({ max: 64 }),
    });
    fc.assert(
      fc.property(mutation, ({ seed, flips, word, cut, grow }) => {
        const source = seeds[seed];
        let bytes = new Uint8Array(source.length + grow);
        bytes.set(source);
        for (const { at, value } of flips) bytes[at % bytes.length] = value;
        if (word && word.at + 4 <= bytes.length) new DataView(bytes.buffer).setUint32(word.at, word.value >>> 0, true);
        if (cut !== null) bytes = bytes.subarray(0, cut % (bytes.length + 1));
        checkRead(bytes);
      }),
      { numRuns: 60_000, seed: 2 },
    );
  });

  it('absurd declared sizes are rejected before anything is allocated', () => {
    const bytes = valid('bc1', 8, 8, false);
    const view = new DataView(bytes.buffer);
    view.setUint32(12, 16384, true);
    view.setUint32(16, 16384, true);
    view.setUint32(28, 15, true);
    const spy = vi.spyOn(globalThis, 'Uint8Array');
    expect(() => readDDS(bytes)).toThrow(DDSError);
    expect(spy).not.toHaveBeenCalled();
    spy.mockRestore();
  });
});

const KTX2_FORMATS: TextureFormat[] = ['rgba8', 'bc1', 'bc3', 'bc4', 'bc5', 'bc7', 'etc2', 'eac-r', 'eac-rg', 'astc'];
const ktx2Seeds = KTX2_FORMATS.map((format) =>
  writeKTX2({
    format,
    width: 16,
    height: 8,
    srgb: false,
    levels: mipChainSizes(16, 8).map(([w, h]) => ({ width: w, height: h, data: new Uint8Array(levelByteLength(format, w, h)).fill(5) })),
  }),
);

/** readKTX2 may answer only with an image whose levels come from inside the input, or with KTX2Error. */
function checkKTX2(bytes: Uint8Array): void {
  let image: DDSImage;
  try {
    image = readKTX2(bytes);
  } catch (error) {
    if (!(error instanceof KTX2Error)) throw error;
    return;
  }
  const total = image.levels.reduce((sum, level) => sum + level.data.byteLength, 0);
  // Views into the input, or RGBA8 copies of R8/RG8/RGB8 texels: at most 4 bytes per input byte.
  expect(total).toBeLessThanOrEqual(4 * bytes.byteLength);
}

describe('fuzzing readKTX2', () => {
  it('30 000 random inputs behind a real identifier', () => {
    const identifier = [0xab, 0x4b, 0x54, 0x58, 0x20, 0x32, 0x30, 0xbb, 0x0d, 0x0a, 0x1a, 0x0a];
    fc.assert(
      fc.property(fc.uint8Array({ minLength: 0, maxLength: 600 }), (bytes) => {
        if (bytes.length >= 12) bytes.set(identifier);
        checkKTX2(bytes);
      }),
      { numRuns: 30_000, seed: 5 },
    );
  });

  it('40 000 mutations of valid files of every format: header words, flipped bytes, cuts and growth', () => {
    const mutation = fc.record({
      seed: fc.integer({ min: 0, max: ktx2Seeds.length - 1 }),
      flips: fc.array(fc.record({ at: fc.nat(), value: fc.integer({ min: 0, max: 255 }) }), { maxLength: 6 }),
      // The header, the level index and the descriptor: where a word changes what is read.
      word: fc.option(
        fc.record({
          at: fc.integer({ min: 12, max: 260 }),
          value: fc.oneof(fc.constantFrom(0, 1, 6, 0xffffffff, 0x7fffffff, 16384, 16385, 40, 147, 155, 157), fc.nat()),
        }),
      ),
      cut: fc.option(fc.nat()),
      grow: fc.nat({ max: 64 }),
    });
    fc.assert(
      fc.property(mutation, ({ seed, flips, word, cut, grow }) => {
        const source = ktx2Seeds[seed];
        let bytes = new Uint8Array(source.length + grow);
        bytes.set(source);
        for (const { at, value } of flips) bytes[at % bytes.length] = value;
        if (word && word.at + 4 <= bytes.length) new DataView(bytes.buffer).setUint32(word.at, word.value >>> 0, true);
        if (cut !== null) bytes = bytes.subarray(0, cut % (bytes.length + 1));
        checkKTX2(bytes);
      }),
      { numRuns: 40_000, seed: 6 },
    );
  });

  it('absurd declared sizes are rejected before anything is allocated', () => {
    const bytes = ktx2Seeds[1].slice();
    const view = new DataView(bytes.buffer);
    view.setUint32(20, 16384, true);
    view.setUint32(24, 16384, true);
    view.setUint32(40, 15, true);
    const spy = vi.spyOn(globalThis, 'Uint8Array');
    expect(() => readKTX2(bytes)).toThrow(KTX2Error);
    expect(spy).not.toHaveBeenCalled();
    spy.mockRestore();
  });
});

describe('fuzzing share links', () => {
  it('20 000 random and mutated hashes: text or ShareError, never anything else', () => {
    const good = encodeShare('void main() { fragColor = vec4(1.0); }');
    const hash = fc.oneof(
      fc.string({ maxLength: 300 }).map((s) => `#${s}`),
      fc.string({ maxLength: 300 }).map((s) => `#src=${s}`),
      fc.array(fc.record({ at: fc.nat(), char: fc.constantFrom('A', '-', '_', '=', '%', '0', '#') }), { maxLength: 6 }).map((edits) => {
        const chars = [...good];
        for (const { at, char } of edits) chars[at % chars.length] = char;
        return `#${chars.join('')}`;
      }),
    );
    fc.assert(
      fc.property(hash, (h) => {
        try {
          const text = decodeShare(h);
          if (text !== null) expect(typeof text).toBe('string');
        } catch (error) {
          expect(error).toBeInstanceOf(ShareError);
        }
      }),
      { numRuns: 20_000, seed: 3 },
    );
  });
});

describe('fuzzing stored editor state', () => {
  afterEach(() => vi.unstubAllGlobals());

  it('10 000 random stored values: a string or null, never a throw', () => {
    let stored: string | null = null;
    vi.stubGlobal('localStorage', { getItem: () => stored, setItem: () => {}, removeItem: () => {} });
    const value = fc.oneof(
      fc.string({ maxLength: 200 }),
      fc.json(),
      fc.anything().map((v) => {
        try {
          return JSON.stringify({ version: 1, text: v }) ?? 'x';
        } catch {
          return 'x';
        }
      }),
      fc.constant(`{"version":1,"text":"${'y'.repeat(600_000)}"}`),
    );
    fc.assert(
      fc.property(value, (raw) => {
        stored = raw;
        const text = loadStepText('tbn');
        expect(text === null || typeof text === 'string').toBe(true);
      }),
      { numRuns: 10_000, seed: 4 },
    );
  });
});
