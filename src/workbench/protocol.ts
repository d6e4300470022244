/** Messages between the page and the encoder Workers. Buffers move (transfer), never copy. */
import type { BuiltInMapId } from '../assets/manifest';
import type { Finding } from '../doctor/finding';
import type { Repairs } from './repairs';
import type { Phrase } from '../i18n/phrase';
import type { EncodeQuality, NormalFormat, NormalLayout } from '../texture/normal-formats/registry';
import type { ErrorStats, TiltBand } from '../texture/normals/normal-error';

/**
 * The map to work on: an image file (decoded in the Worker), a DDS file, or one of the lesson's
 * built-in maps, made exactly from its generator (the same input `npm run assets` encodes).
 */
export type SourceFile =
  /** `flipGreen`: a DirectX-style map, its green (y) turned over before anything is made from it. */
  | { kind: 'image' | 'dds'; name: string; bytes: ArrayBuffer; flipGreen?: boolean; repairs?: Repairs }
  | { kind: 'built-in'; id: BuiltInMapId; name: string; width: number; height: number };

/** From the page: each is answered (progress, then one reply with its id). */
export type WorkerRequest =
  | { type: 'load'; id: number; source: SourceFile }
  | {
      type: 'analyse';
      id: number;
      format: NormalFormat;
      quality: EncodeQuality;
      given?: ArrayBuffer;
      /** Level 0 of `given` as the GPU decoded it (RGBA8, rows top first): ASTC and BC7 files, which the Worker cannot decode. */
      decoded?: ArrayBuffer;
    };

/**
 * From the page, unanswered, first and once per Worker: `helpers` gives the map's Worker a port
 * to each helper Worker it spreads an encode over; `serve` makes a Worker a helper, with its
 * port to the map's Worker.
 */
export type WorkerSetup = { type: 'helpers'; ports: MessagePort[] } | { type: 'serve'; port: MessagePort };

/** The guess of which way a brought map's green points, as the file came (src/texture/normals/green-convention.ts). */
export interface GreenReading {
  /** Null when the slopes do not decide it. */
  convention: 'opengl' | 'directx' | null;
  /** 0 to 1. */
  confidence: number;
}

export type WorkerReply =
  /** `green`: null for a built-in map (OpenGL-style by construction). */
  /** `findings`: what the doctor found in a brought map (null for a built-in map, or a format it has no name for). */
  | { type: 'loaded'; id: number; width: number; height: number; green: GreenReading | null; findings: Finding[] | null }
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

/** A band's rows as they travel (see BandRows in analyse.ts). */
export type BandRowsMessage =
  { kind: 'rgba'; layout: 'rgb' | NormalLayout; bytes: ArrayBuffer } | { kind: 'normals'; normals: ArrayBuffer };

/** From the map's Worker to a helper, on its port: one band of one encode (`job`). */
export interface BandTask {
  type: 'band';
  job: number;
  band: number;
  width: number;
  height: number;
  bandRows: number;
  format: NormalFormat;
  quality: EncodeQuality;
  rows: BandRowsMessage;
}

/** From a helper, on its port. */
export type BandReply =
  | { type: 'band-progress'; job: number; band: number; fraction: number }
  | {
      type: 'band-done';
      job: number;
      band: number;
      levels: ArrayBuffer[];
      next: ArrayBuffer;
      perTexel: ArrayBuffer;
      errorImage: ArrayBuffer;
      tiltSums: number[];
      tiltCounts: number[];
    }
  | { type: 'band-failed'; job: number; band: number; message: string };

/** From the page to the Basis Worker (basis-worker.ts): one encode per Worker at a time. */
export interface BasisRequest {
  type: 'basis-encode';
  rgba: ArrayBuffer;
  width: number;
  height: number;
  codec: 'uastc' | 'etc1s';
}

/**
 * From the Basis Worker: the stages it passes (the encoder loaded, the source handed in; the
 * encoder itself reports nothing while it runs), then the file, or why not.
 */
export type BasisReply =
  | { type: 'basis-stage'; stage: 'loaded' | 'source' | 'encoded' }
  | { type: 'basis-done'; file: ArrayBuffer; encodeMs: number }
  | { type: 'basis-failed'; message: string; loading: boolean };
