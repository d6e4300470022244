/**
 * Which file a texture travels in, told by its first bytes and chosen by its format: small, so
 * the page can know a container without loading the readers (src/texture/containers/texture-file.ts).
 */
import { STORAGES, type TextureFormat } from '../storage';

export type TextureContainer = 'dds' | 'ktx2';

/** The container the first bytes announce, or null. */
export function sniffContainer(bytes: Uint8Array): TextureContainer | null {
  if (bytes.byteLength >= 4 && bytes[0] === 0x44 && bytes[1] === 0x44 && bytes[2] === 0x53 && bytes[3] === 0x20) return 'dds';
  if (
    bytes.byteLength >= 12 &&
    bytes[0] === 0xab &&
    bytes[1] === 0x4b &&
    bytes[2] === 0x54 &&
    bytes[3] === 0x58 &&
    bytes[4] === 0x20 &&
    bytes[5] === 0x32 &&
    bytes[6] === 0x30 &&
    bytes[7] === 0xbb
  )
    return 'ktx2';
  return null;
}

/** DDS has no code for ETC2, EAC or ASTC that tools agree on: those go in KTX2. */
export function canWriteDDS(format: TextureFormat): boolean {
  return STORAGES[format].dds;
}

/** The container to save a format in when nobody asked: DDS where it can hold it, else KTX2. */
export function defaultContainer(format: TextureFormat): TextureContainer {
  return canWriteDDS(format) ? 'dds' : 'ktx2';
}
