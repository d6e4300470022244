/** Messages between the page and the encoder Worker. Buffers move (transfer), never copy. */
import type { BuiltInMapId } from '../assets/manifest';
import type { Phrase } from '../i18n/phrase';
import type { EncodeQuality, NormalFormat } from '../texture/normal-formats';
import type { ErrorStats, TiltBand } from '../texture/normal-error';

/**
 * The map to work on: an image file (decoded in the Worker), a DDS file, or one of the lesson's
 * built-in maps, made exactly from its generator (the same input `npm run assets` encodes).
 */
export type SourceFile =
  | { kind: 'image' | 'dds'; name: string; bytes: ArrayBuffer }
  | { kind: 'built-in'; id: BuiltInMapId; name: string; width: number; height: number };

export type WorkerRequest =
  | { type: 'load'; id: number; source: SourceFile }
  | { type: 'analyse'; id: number; format: NormalFormat; quality: EncodeQuality; given?: ArrayBuffer };

export type WorkerReply =
  | { type: 'loaded'; id: number; width: number; height: number }
  | { type: 'progress'; id: number; fraction: number }
  | {
      type: 'variant';
      id: number;
      format: NormalFormat;
      dds: ArrayBuffer;
      stats: ErrorStats;
      byTilt: TiltBand[];
      errorImage: ArrayBuffer;
      encodeMs: number | null;
      quality: EncodeQuality | null;
    }
  /** `message` in English; `phrase`, when the Worker knows one, for the page to say in its own language. */
  | { type: 'failed'; id: number; message: string; phrase?: Phrase };
