/** Any supported level to RGBA8 on the CPU: for the metrics and for GPUs without the extension. */
import { decodeBC1 } from './bc1';
import { decodeBC3, decodeBC4, decodeBC5 } from './bc4';
import { decodeEACR11, decodeEACRG11 } from './eac';
import { decodeETC2 } from './etc2';
import { PhrasedError } from '../i18n/phrase';
import type { TextureFormat } from './formats';

/** A format the lesson reads and uploads compressed, but cannot decode on the CPU (BC7, ASTC). */
export class NoCPUDecoderError extends PhrasedError {
  override readonly name = 'NoCPUDecoderError';
}

const GPU_ONLY: Partial<Record<TextureFormat, string>> = {
  bc7: 'BC7 (EXT_texture_compression_bptc)',
  'astc-4x4': 'ASTC 4×4 (WEBGL_compressed_texture_astc)',
};

/** True when decodeToRGBA8 can decode the format; BC7 and ASTC need the GPU. */
export function canDecodeOnCPU(format: TextureFormat): boolean {
  return GPU_ONLY[format] === undefined;
}

/**
 * Decodes one level. EAC comes back rounded to 8 bits per channel (see eac.ts's decodeEAC11
 * for the 11 bits the GPU samples). Throws NoCPUDecoderError for BC7 and ASTC.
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
    case 'astc-4x4':
      throw new NoCPUDecoderError({ key: 'file.noCPUDecoder', vars: { format: GPU_ONLY[format]! } });
  }
}
