/** Any supported level to RGBA8 on the CPU: for the metrics and for GPUs without the extension. */
import { decodeBC1 } from './codecs/bc1/bc1';
import { decodeBC3, decodeBC4, decodeBC5 } from './codecs/bc4/bc4';
import { decodeEACR11, decodeEACRG11 } from './codecs/eac/eac';
import { decodeBC7Mode6, isBC7Mode6Only } from './codecs/bc7/bc7-mode6';
import { decodeETC2 } from './codecs/etc2/etc2';
import { decodeETC2RGBA } from './codecs/etc2/etc2-rgba';
import { PhrasedError } from '../i18n/phrase';
import { STORAGES, type TextureFormat } from './storage';

/** A format the lesson reads and uploads compressed, but cannot decode on the CPU (BC7, ASTC). */
export class NoCPUDecoderError extends PhrasedError {
  override readonly name = 'NoCPUDecoderError';
}

type Decoder = (data: Uint8Array, width: number, height: number) => Uint8Array;

/** Each storage's CPU decoder to RGBA8; null where only the GPU decodes it. */
const DECODERS: Readonly<Record<TextureFormat, Decoder | null>> = {
  rgba8: (data) => data,
  bc1: decodeBC1,
  bc3: decodeBC3,
  bc4: decodeBC4,
  bc5: decodeBC5,
  etc2: decodeETC2,
  'etc2-rgba': decodeETC2RGBA,
  'eac-r': decodeEACR11,
  'eac-rg': decodeEACRG11,
  bc7: decodeBC7Mode6,
  astc: null,
};

/**
 * True when decodeToRGBA8 can decode the format; ASTC needs the GPU, and BC7 too but for levels
 * made of mode-6 blocks only (our encoder's: pass the level's bytes to ask about those).
 */
export function canDecodeOnCPU(format: TextureFormat, data?: Uint8Array): boolean {
  const { cpuDecoder } = STORAGES[format];
  if (cpuDecoder === 'bc7-mode6') return data !== undefined && isBC7Mode6Only(data);
  return cpuDecoder === 'always';
}

/**
 * Decodes one level. EAC comes back rounded to 8 bits per channel (see eac.ts's decodeEAC11
 * for the 11 bits the GPU samples). Throws NoCPUDecoderError for ASTC, and for BC7 with
 * blocks of other modes than 6.
 */
export function decodeToRGBA8(format: TextureFormat, width: number, height: number, data: Uint8Array): Uint8Array {
  const decode = DECODERS[format];
  if (!decode || !canDecodeOnCPU(format, data))
    throw new NoCPUDecoderError({ key: 'file.noCPUDecoder', vars: { format: STORAGES[format].gpuOnlyName ?? format } });
  return decode(data, width, height);
}
