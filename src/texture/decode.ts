/** Any supported level to RGBA8 on the CPU: for the metrics and for GPUs without the extension. */
import { decodeBC1 } from './codecs/bc1/bc1';
import { decodeBC3, decodeBC4, decodeBC5 } from './codecs/bc4/bc4';
import { decodeEACR11, decodeEACRG11 } from './codecs/eac/eac';
import { decodeBC7Mode6, isBC7Mode6Only } from './codecs/bc7/bc7-mode6';
import { decodeETC2 } from './codecs/etc2/etc2';
import { PhrasedError } from '../i18n/phrase';
import type { TextureFormat } from './storage';

/** A format the lesson reads and uploads compressed, but cannot decode on the CPU (BC7, ASTC). */
export class NoCPUDecoderError extends PhrasedError {
  override readonly name = 'NoCPUDecoderError';
}

const GPU_ONLY: Partial<Record<TextureFormat, string>> = {
  bc7: 'BC7 (EXT_texture_compression_bptc)',
  'astc-4x4': 'ASTC 4×4 (WEBGL_compressed_texture_astc)',
};

/**
 * True when decodeToRGBA8 can decode the format; ASTC needs the GPU, and BC7 too but for levels
 * made of mode-6 blocks only (our encoder's: pass the level's bytes to ask about those).
 */
export function canDecodeOnCPU(format: TextureFormat, data?: Uint8Array): boolean {
  if (format === 'bc7') return data !== undefined && isBC7Mode6Only(data);
  return GPU_ONLY[format] === undefined;
}

/**
 * Decodes one level. EAC comes back rounded to 8 bits per channel (see eac.ts's decodeEAC11
 * for the 11 bits the GPU samples). Throws NoCPUDecoderError for ASTC, and for BC7 with
 * blocks of other modes than 6.
 */
export function decodeToRGBA8(format: TextureFormat, width: number, height: number, data: Uint8Array): Uint8Array {
  switch (format) {
    case 'bc1': return decodeBC1(data, width, height);
    case 'bc3': return decodeBC3(data, width, height);
    case 'bc4': return decodeBC4(data, width, height);
    case 'bc5': return decodeBC5(data, width, height);
    case 'etc2-rgb': return decodeETC2(data, width, height);
    case 'eac-r11': return decodeEACR11(data, width, height);
    case 'eac-rg11': return decodeEACRG11(data, width, height);
    case 'rgba8': return data;
    case 'bc7':
      if (isBC7Mode6Only(data)) return decodeBC7Mode6(data, width, height);
      throw new NoCPUDecoderError({ key: 'file.noCPUDecoder', vars: { format: GPU_ONLY[format]! } });
    case 'astc-4x4':
      throw new NoCPUDecoderError({ key: 'file.noCPUDecoder', vars: { format: GPU_ONLY[format]! } });
  }
}
