/**
 * Basis Universal in KTX2 (KHR_texture_basisu): what such a file says it holds, read from its
 * header and Data Format Descriptor before any transcoder sees it.
 *
 * A Basis KTX2 file has vkFormat 0 (VK_FORMAT_UNDEFINED: its blocks are no GPU format until
 * transcoded) and says its codec twice: in the DFD's colour model (KHR_DF_MODEL_ETC1S 163,
 * KHR_DF_MODEL_UASTC 166) and in the supercompression scheme that goes with it (ETC1S: BasisLZ,
 * 1; UASTC: none, 0, or Zstandard, 2). Whether it has alpha is the DFD's samples: ETC1S has a
 * second slice (channel AAA, 15), UASTC's one sample is RGBA (3) or RRRG (5). A normal map in
 * Basis (basisu `-normal_map -separate_rg_to_color_alpha`, as glTF ships it) keeps x in the colour
 * and y in alpha, so it always has alpha. Everything else of the file (levels, sizes) is the
 * transcoder's to check (src/texture/basis-transcode.ts).
 */
import { KTX2Error } from './ktx2';
import type { BasisCodec } from '../../devices/basis-targets';

export interface BasisFileFacts {
  codec: BasisCodec;
  width: number;
  height: number;
  levels: number;
  /** Whether the DFD says it has an alpha channel (where a normal map's y goes). */
  hasAlpha: boolean;
}

const IDENTIFIER = [0xab, 0x4b, 0x54, 0x58, 0x20, 0x32, 0x30, 0xbb, 0x0d, 0x0a, 0x1a, 0x0a];
export const KHR_DF_MODEL_ETC1S = 163;
export const KHR_DF_MODEL_UASTC = 166;
const SCHEMES: Readonly<Record<BasisCodec, readonly number[]>> = { etc1s: [1], uastc: [0, 2] };
const SCHEME_NAMES: Readonly<Record<number, string>> = { 0: 'none', 1: 'BasisLZ', 2: 'Zstandard', 3: 'zlib' };

/** Whether the bytes are a KTX2 file with vkFormat 0, the mark of Basis Universal (cheap: the header only). */
export function isBasisKTX2(bytes: Uint8Array): boolean {
  if (bytes.byteLength < 80 || IDENTIFIER.some((b, i) => bytes[i] !== b)) return false;
  return new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength).getUint32(12, true) === 0;
}

/** What a Basis KTX2 file holds; null for any other file. Throws KTX2Error when it has vkFormat 0 but is no Basis file the lab reads. */
export function basisFileFacts(bytes: Uint8Array): BasisFileFacts | null {
  if (!isBasisKTX2(bytes)) return null;
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const u32 = (offset: number) => view.getUint32(offset, true);
  const [width, height, , , , levels, scheme] = [20, 24, 28, 32, 36, 40, 44].map(u32);
  const [dfdOffset, dfdLength] = [48, 52].map(u32);
  // The total size word, then the basic block's 24-byte head (the colour model is its 9th byte) and its samples.
  if (dfdLength < 4 + 24 + 16 || dfdOffset + dfdLength > bytes.byteLength) throw new KTX2Error({ key: 'file.ktx2.dfdShort' });
  const block = dfdOffset + 4;
  const model = bytes[block + 8];
  const codec: BasisCodec | null = model === KHR_DF_MODEL_ETC1S ? 'etc1s' : model === KHR_DF_MODEL_UASTC ? 'uastc' : null;
  if (!codec) throw new KTX2Error({ key: 'file.basis.model', vars: { model } });
  if (!SCHEMES[codec].includes(scheme)) {
    throw new KTX2Error({
      key: 'file.basis.scheme',
      vars: {
        codec: codec.toUpperCase(),
        scheme: SCHEME_NAMES[scheme] ?? String(scheme),
        expected: SCHEMES[codec].map((s) => SCHEME_NAMES[s]).join(' / '),
      },
    });
  }
  const blockSize = view.getUint16(block + 6, true);
  const samples = Math.max(0, Math.floor((Math.min(blockSize, dfdLength - 4) - 24) / 16));
  const channel = (i: number) => bytes[block + 24 + 16 * i + 3] & 15;
  const hasAlpha = codec === 'etc1s' ? samples >= 2 && channel(1) === 15 : samples >= 1 && (channel(0) === 3 || channel(0) === 5);
  return { codec, width, height, levels: Math.max(1, levels), hasAlpha };
}
