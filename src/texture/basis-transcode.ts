/**
 * A Basis Universal KTX2 file transcoded to a GPU format by three.js's own transcoder
 * (three/examples/jsm/libs/basis/basis_transcoder.js and .wasm, Binomial's Emscripten build, as
 * KTX2Loader runs it), into the lesson's image: every level, top row first, in the storage of
 * the target (src/texture/storage.ts). Pure: the transcoder's module is handed in, instantiated
 * by whoever has its bytes (the page: src/app/basis-transcoder.ts; Node: the tests).
 *
 * The targets are KTX2Loader's (src/devices/basis-targets.ts), called as it calls them
 * (`transcodeImage(dst, level, 0, 0, format, 0, -1, -1)`); its BC7 is mode 5 (`BC7_M5`).
 * PVRTC, which the lesson has no storage for, is refused.
 */
import { PhrasedError } from '../i18n/phrase';
import type { BasisCodec, BasisTarget } from '../devices/basis-targets';
import type { DDSImage, DDSLevel } from './containers/dds';
import { levelByteLength, mipChainSizes, type TextureFormat } from './storage';

/** The part of the transcoder's KTX2File the lesson calls (embind: every object is deleted by hand). */
export interface BasisKTX2File {
  isValid(): boolean;
  isUASTC(): boolean;
  isETC1S(): boolean;
  getWidth(): number;
  getHeight(): number;
  getLevels(): number;
  getLayers(): number;
  getFaces(): number;
  getHasAlpha(): boolean;
  startTranscoding(): boolean;
  getImageTranscodedSizeInBytes(level: number, layer: number, face: number, format: number): number;
  transcodeImage(
    dst: Uint8Array,
    level: number,
    layer: number,
    face: number,
    format: number,
    getAlphaForOpaqueFormats: number,
    channel0: number,
    channel1: number,
  ): number;
  close(): void;
  delete(): void;
}

/** The transcoder's module once instantiated and `initializeBasis()` called. */
export interface BasisModule {
  KTX2File: new (bytes: Uint8Array) => BasisKTX2File;
}

/** KTX2Loader's TranscoderFormat numbers for each target, with and without alpha. */
const TRANSCODER_FORMAT: Readonly<Record<Exclude<BasisTarget, 'pvrtc'>, number>> = {
  etc1: 0,
  etc2: 1, // ETC2 RGBA (EAC alpha); ETC1 is its alpha-less pick
  bc1: 2,
  bc3: 3,
  bc7: 7, // BC7_M5
  'astc-4x4': 10,
  rgba32: 13,
};

/** The lesson's storage of each target (ETC1 is ETC2 RGB without its extra modes). */
export const BASIS_TARGET_STORAGE: Readonly<Record<Exclude<BasisTarget, 'pvrtc'>, TextureFormat>> = {
  etc1: 'etc2',
  etc2: 'etc2-rgba',
  bc1: 'bc1',
  bc3: 'bc3',
  bc7: 'bc7',
  'astc-4x4': 'astc',
  rgba32: 'rgba8',
};

export interface TranscodedBasis {
  codec: BasisCodec;
  target: BasisTarget;
  hasAlpha: boolean;
  image: DDSImage;
}

/**
 * Transcodes every level of a Basis KTX2 file to `target`. Throws a PhrasedError when the
 * transcoder refuses the file (not valid, or a step fails) or the target is one the lesson
 * has no storage for.
 */
export function transcodeBasis(basis: BasisModule, bytes: Uint8Array, target: BasisTarget): TranscodedBasis {
  if (target === 'pvrtc') throw new PhrasedError({ key: 'file.basis.noTarget', vars: { target: 'PVRTC1' } });
  const file = new basis.KTX2File(new Uint8Array(bytes));
  try {
    const refused = (step: string) => new PhrasedError({ key: 'file.basis.refused', vars: { step } });
    if (!file.isValid()) throw refused('isValid');
    if (!file.isUASTC() && !file.isETC1S()) throw refused('isUASTC / isETC1S');
    const width = file.getWidth();
    const height = file.getHeight();
    const levelCount = Math.max(1, file.getLevels());
    if (file.getFaces() > 1 || file.getLayers() > 1) throw refused('getFaces / getLayers');
    const sizes = mipChainSizes(width, height);
    if (levelCount > sizes.length) throw refused('getLevels');
    if (!file.startTranscoding()) throw refused('startTranscoding');
    const storage = BASIS_TARGET_STORAGE[target];
    const format = TRANSCODER_FORMAT[target];
    const levels: DDSLevel[] = [];
    for (let level = 0; level < levelCount; level++) {
      const [w, h] = sizes[level];
      const length = file.getImageTranscodedSizeInBytes(level, 0, 0, format);
      if (length !== levelByteLength(storage, w, h)) throw refused(`getImageTranscodedSizeInBytes (level ${level})`);
      const data = new Uint8Array(length);
      if (!file.transcodeImage(data, level, 0, 0, format, 0, -1, -1)) throw refused(`transcodeImage (level ${level})`);
      levels.push({ width: w, height: h, data });
    }
    return {
      codec: file.isUASTC() ? 'uastc' : 'etc1s',
      target,
      hasAlpha: file.getHasAlpha(),
      image: { format: storage, width, height, srgb: false, levels },
    };
  } finally {
    file.close();
    file.delete();
  }
}
