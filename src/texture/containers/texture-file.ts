/**
 * A texture file of any container the lesson knows, told apart by its first bytes: DDS
 * (desktop tools, the course's C++ projects), KTX2 (the web, glTF, phones) or astcenc's .astc.
 * All read into the same image shape (format, size, levels largest first, sRGB flag).
 */
import { ASTCFileError, isASTCFile, readASTCFile } from './astc-file';
import { DDSError, readDDS, writeDDS, type DDSImage } from './dds';
import { PhrasedError } from '../../i18n/phrase';
import { defaultContainer, sniffContainer, type TextureContainer } from './kinds';
import { KTX2Error, readKTX2, writeKTX2 } from './ktx2';

export { canWriteDDS, defaultContainer, sniffContainer, type TextureContainer } from './kinds';

/** Neither container, or too short to tell; its phrase says so in the page's language. */
export class TextureFileError extends PhrasedError {
  override readonly name = 'TextureFileError';
}

/** Reads a DDS or KTX2 file. Throws DDSError, KTX2Error or TextureFileError, each with a message a student can act on. */
export function readTextureFile(bytes: Uint8Array): DDSImage {
  const container = sniffContainer(bytes);
  if (container === 'dds') return readDDS(bytes);
  if (container === 'ktx2') return readKTX2(bytes);
  if (isASTCFile(bytes)) return readASTCFile(bytes);
  if (bytes.byteLength >= 12 && bytes[0] === 0xab && bytes[1] === 0x4b && bytes[2] === 0x54 && bytes[3] === 0x58 && bytes[5] === 0x31) {
    throw new TextureFileError({ key: 'file.ktx1' });
  }
  throw new TextureFileError({ key: 'file.unknown' });
}

export function writeTextureFile(image: DDSImage, container: TextureContainer = defaultContainer(image.format)): Uint8Array {
  return container === 'dds' ? writeDDS(image) : writeKTX2(image);
}

export const isTextureFileError = (error: unknown): error is DDSError | KTX2Error | ASTCFileError | TextureFileError =>
  error instanceof DDSError || error instanceof KTX2Error || error instanceof ASTCFileError || error instanceof TextureFileError;
