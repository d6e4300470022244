/** Any supported level to RGBA8 on the CPU: for the metrics and for GPUs without the extension. */
import { decodeBC1 } from './bc1';
import { decodeBC3, decodeBC4, decodeBC5 } from './bc4';
import type { TextureFormat } from './formats';

export function decodeToRGBA8(format: TextureFormat, width: number, height: number, data: Uint8Array): Uint8Array {
  switch (format) {
    case 'bc1': return decodeBC1(data, width, height);
    case 'bc3': return decodeBC3(data, width, height);
    case 'bc4': return decodeBC4(data, width, height);
    case 'bc5': return decodeBC5(data, width, height);
    case 'rgba8': return data;
  }
}
