/**
 * KTX 2.0 files, the container the web ships textures in (glTF's KHR_texture_basisu, three.js's
 * KTX2Loader), read and written with ktx-parse.
 *
 * Layout (Khronos "KTX File Format Specification", version 2.0): a 12-byte identifier, a 68-byte
 * header (vkFormat, typeSize, pixelWidth/Height/Depth, layerCount, faceCount, levelCount,
 * supercompressionScheme, then the offsets and lengths of the Data Format Descriptor, the
 * key/value data and the supercompression global data), a level index of (offset, length,
 * uncompressed length) per level, largest first, then the data. The DFD (Khronos Data Format
 * Specification 1.3, "basic descriptor block") says again, in its own terms, what vkFormat says:
 * the colour model (RGBSDA, BC1A…BC7, ETC2, ASTC), the transfer function, the block size and a
 * sample per plane of bits.
 *
 * The file is untrusted input: this module checks every field and every level's place and size
 * against the byte length before ktx-parse sees the bytes (ktx-parse trusts the header), and
 * a converted copy (RGB8, RG8, R8, BGRA8 → RGBA8) is at most 4 bytes per input byte.
 */
import {
  KHR_DF_CHANNEL_RGBSDA_ALPHA,
  KHR_DF_CHANNEL_RGBSDA_BLUE,
  KHR_DF_CHANNEL_RGBSDA_GREEN,
  KHR_DF_CHANNEL_RGBSDA_RED,
  KHR_DF_KHR_DESCRIPTORTYPE_BASICFORMAT,
  KHR_DF_MODEL_ASTC,
  KHR_DF_MODEL_ETC2,
  KHR_DF_MODEL_RGBSDA,
  KHR_DF_PRIMARIES_BT709,
  KHR_DF_SAMPLE_DATATYPE_LINEAR,
  KHR_DF_TRANSFER_LINEAR,
  KHR_DF_TRANSFER_SRGB,
  KHR_DF_VENDORID_KHRONOS,
  KHR_DF_VERSION,
  KHR_SUPERCOMPRESSION_NONE,
  createDefaultContainer,
  read,
  write,
  type KTX2BasicFormatSample,
  type KTX2Container,
  type KTX2DataFormatDescriptorBasicFormat,
} from 'ktx-parse';
import { asIs, PhrasedError, type Phrase } from '../../i18n/phrase';
import type { DDSImage, DDSLevel } from './dds';
import { levelByteLength, mipChainSizes, type TextureFormat } from '../storage';

/** A KTX2 file the lesson does not read; its phrase says what is wrong in the page's language (src/i18n/strings/files.ts), its message in English. */
export class KTX2Error extends PhrasedError {
  override readonly name = 'KTX2Error';
}

/** Largest side the lesson accepts, as for DDS. */
export const MAX_KTX2_SIDE = 16384;

const IDENTIFIER = [0xab, 0x4b, 0x54, 0x58, 0x20, 0x32, 0x30, 0xbb, 0x0d, 0x0a, 0x1a, 0x0a]; // «KTX 20»\r\n\x1A\n
const HEADER_END = 12 + 68;

/** vkFormat → [format, sRGB]: the formats the lesson reads as they are. */
const VK_FORMATS: Record<number, [TextureFormat, boolean]> = {
  37: ['rgba8', false],
  43: ['rgba8', true], //         R8G8B8A8_UNORM / _SRGB
  131: ['bc1', false],
  132: ['bc1', true], //           BC1_RGB_UNORM_BLOCK / _SRGB
  133: ['bc1', false],
  134: ['bc1', true], //           BC1_RGBA (the lesson ignores alpha)
  137: ['bc3', false],
  138: ['bc3', true], //           BC3
  139: ['bc4', false],
  141: ['bc5', false], //          BC4_UNORM, BC5_UNORM
  145: ['bc7', false],
  146: ['bc7', true], //           BC7
  147: ['etc2', false],
  148: ['etc2', true], // ETC2_R8G8B8
  151: ['etc2-rgba', false],
  152: ['etc2-rgba', true], // ETC2_R8G8B8A8 (EAC alpha)
  153: ['eac-r', false],
  155: ['eac-rg', false], // EAC_R11_UNORM, EAC_R11G11_UNORM
  157: ['astc', false],
  158: ['astc', true], // ASTC_4x4
};

/** Uncompressed vkFormats read by converting to RGBA8: bytes per texel and where R, G, B, A sit (−1: absent). */
const VK_CONVERTED: Record<number, { name: string; size: number; channels: [number, number, number, number]; srgb: boolean }> = {
  9: { name: 'R8_UNORM', size: 1, channels: [0, -1, -1, -1], srgb: false },
  16: { name: 'R8G8_UNORM', size: 2, channels: [0, 1, -1, -1], srgb: false },
  23: { name: 'R8G8B8_UNORM', size: 3, channels: [0, 1, 2, -1], srgb: false },
  29: { name: 'R8G8B8_SRGB', size: 3, channels: [0, 1, 2, -1], srgb: true },
  30: { name: 'B8G8R8_UNORM', size: 3, channels: [2, 1, 0, -1], srgb: false },
  44: { name: 'B8G8R8A8_UNORM', size: 4, channels: [2, 1, 0, 3], srgb: false },
  50: { name: 'B8G8R8A8_SRGB', size: 4, channels: [2, 1, 0, 3], srgb: true },
};

/** vkFormats met in the wild that the lesson does not read, by name, for the message. */
const VK_NAMES: Record<number, string> = {
  0: 'VK_FORMAT_UNDEFINED (Basis Universal: ETC1S or UASTC, which need a transcoder)',
  135: 'BC2',
  136: 'BC2 sRGB',
  140: 'BC4_SNORM (signed)',
  142: 'BC5_SNORM (signed)',
  143: 'BC6H (HDR)',
  144: 'BC6H (HDR)',
  149: 'ETC2 RGB with 1-bit alpha',
  150: 'ETC2 RGB with 1-bit alpha',
  154: 'EAC_R11_SNORM (signed)',
  156: 'EAC_R11G11_SNORM (signed)',
  97: 'R16G16B16A16_SFLOAT',
  109: 'R32G32B32A32_SFLOAT',
};

const SUPERCOMPRESSION_NAMES: Record<number, string> = { 1: 'BasisLZ', 2: 'Zstandard', 3: 'zlib' };

/** What the lesson writes: vkFormat [linear, sRGB]. */
const VK_WRITE: Record<TextureFormat, [number, number]> = {
  rgba8: [37, 43],
  bc1: [131, 132],
  bc3: [137, 138],
  bc4: [139, 139],
  bc5: [141, 141],
  bc7: [145, 146],
  etc2: [147, 148],
  'etc2-rgba': [151, 152],
  'eac-r': [153, 153],
  'eac-rg': [155, 155],
  astc: [157, 158],
};

/** Reads a KTX2 file into the lesson's image (the same shape readDDS returns). Throws KTX2Error. */
export function readKTX2(bytes: Uint8Array): DDSImage {
  if (!(bytes instanceof Uint8Array)) throw new KTX2Error({ key: 'file.ktx2.notBytes' });
  if (bytes.byteLength < HEADER_END || IDENTIFIER.some((b, i) => bytes[i] !== b)) {
    throw new KTX2Error(
      bytes.byteLength < 12 ? { key: 'file.ktx2.short', vars: { bytes: bytes.byteLength } } : { key: 'file.ktx2.identifier' },
    );
  }
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const u32 = (offset: number) => view.getUint32(offset, true);
  const u64 = (offset: number) => u32(offset) + u32(offset + 4) * 2 ** 32;
  const vkFormat = u32(12);
  const [width, height, depth, layers, faces, declaredLevels, scheme] = [20, 24, 28, 32, 36, 40, 44].map(u32);

  const known = VK_FORMATS[vkFormat];
  const converted = VK_CONVERTED[vkFormat];
  if (!known && !converted) {
    const name = VK_NAMES[vkFormat];
    throw new KTX2Error({ key: 'file.ktx2.format', vars: { format: name ? `${vkFormat} (${name})` : vkFormat } });
  }
  if (scheme !== KHR_SUPERCOMPRESSION_NONE) {
    const named: Phrase | string = SUPERCOMPRESSION_NAMES[scheme] ?? { key: 'file.ktx2.scheme', vars: { scheme } };
    throw new KTX2Error({ key: 'file.ktx2.supercompressed', vars: { scheme: named } });
  }
  if (width < 1 || height < 1 || width > MAX_KTX2_SIDE || height > MAX_KTX2_SIDE) {
    throw new KTX2Error({ key: 'file.ktx2.size', vars: { width, height, max: MAX_KTX2_SIDE } });
  }
  if (depth > 0) throw new KTX2Error({ key: 'file.ktx2.volume' });
  if (faces !== 1) throw new KTX2Error(faces === 6 ? { key: 'file.ktx2.cube' } : { key: 'file.ktx2.faces', vars: { faces } });
  if (layers > 1) throw new KTX2Error({ key: 'file.ktx2.array', vars: { layers } });
  const sizes = mipChainSizes(width, height);
  if (declaredLevels === 0 && vkFormat !== 37 && vkFormat !== 43 && !converted) {
    throw new KTX2Error({ key: 'file.ktx2.noLevels' });
  }
  const levelCount = Math.max(1, declaredLevels);
  if (levelCount > sizes.length) {
    throw new KTX2Error({ key: 'file.ktx2.levels', vars: { levels: levelCount, width, height, most: sizes.length } });
  }
  const indexEnd = HEADER_END + 24 * levelCount;
  if (indexEnd > bytes.byteLength) throw new KTX2Error({ key: 'file.ktx2.indexCut' });
  const [dfdOffset, dfdLength, kvdOffset, kvdLength] = [48, 52, 56, 60].map(u32);
  const region = (part: Phrase, offset: number, length: number) => {
    if (offset + length > bytes.byteLength)
      throw new KTX2Error({ key: 'file.ktx2.region', vars: { part, from: offset, to: offset + length, bytes: bytes.byteLength } });
  };
  if (dfdLength < 28 + 16) throw new KTX2Error({ key: 'file.ktx2.dfdShort' });
  region({ key: 'file.ktx2.part.dfd' }, dfdOffset, dfdLength);
  region({ key: 'file.ktx2.part.keyValue' }, kvdOffset, kvdLength);
  if (u64(64) !== 0 || u64(72) !== 0) region({ key: 'file.ktx2.part.supercompression' }, u64(64), u64(72));

  const levels: DDSLevel[] = [];
  for (let i = 0; i < levelCount; i++) {
    const [w, h] = sizes[i];
    const offset = u64(HEADER_END + 24 * i);
    const length = u64(HEADER_END + 24 * i + 8);
    const expected = converted ? w * h * converted.size : levelByteLength(known[0], w, h);
    if (length !== expected)
      throw new KTX2Error({ key: 'file.ktx2.levelLength', vars: { level: i, width: w, height: h, length, expected } });
    if (u64(HEADER_END + 24 * i + 16) !== length) throw new KTX2Error({ key: 'file.ktx2.levelUncompressed', vars: { level: i } });
    region({ key: 'file.ktx2.part.level', vars: { level: i } }, offset, length);
    levels.push({ width: w, height: h, data: bytes.subarray(offset, offset + length) });
  }

  // The header holds together; let ktx-parse read the descriptor and the key/value data.
  let container: KTX2Container;
  try {
    container = read(bytes);
  } catch (error) {
    throw new KTX2Error({ key: 'file.ktx2.parse', vars: { reason: error instanceof Error ? error.message : String(error) } });
  }
  // KTXorientation: "rd" (rows down, the default) or "ru" (rows up: GL's order, as the lesson's
  // ASTC files are written); a file turned left to right is not read.
  const raw = container.keyValue.KTXorientation;
  const orientation =
    typeof raw === 'string' ? raw.replace(/\0+$/, '') : raw instanceof Uint8Array ? new TextDecoder().decode(raw).replace(/\0+$/, '') : '';
  if (
    (orientation.length >= 1 && orientation[0] !== 'r') ||
    (orientation.length >= 2 && orientation[1] !== 'd' && orientation[1] !== 'u')
  ) {
    throw new KTX2Error({ key: 'file.ktx2.orientation', vars: { orientation } });
  }
  const rowsBottomUp = orientation[1] === 'u';
  const dfd = container.dataFormatDescriptor[0];
  if (
    dfd &&
    dfd.descriptorType === KHR_DF_KHR_DESCRIPTORTYPE_BASICFORMAT &&
    dfd.colorModel !== 0 &&
    dfd.colorModel !== expectedModel(vkFormat)
  ) {
    throw new KTX2Error({ key: 'file.ktx2.model', vars: { model: dfd.colorModel, format: vkFormat, expected: expectedModel(vkFormat) } });
  }

  if (converted) {
    return {
      format: 'rgba8',
      width,
      height,
      srgb: converted.srgb,
      levels: levels.map((level) => ({ ...level, data: toRGBA8(level.data, converted.size, converted.channels) })),
      ...(rowsBottomUp ? { rowsBottomUp } : {}),
    };
  }
  return { format: known[0], width, height, levels, srgb: known[1], ...(rowsBottomUp ? { rowsBottomUp } : {}) };
}

function toRGBA8(source: Uint8Array, size: number, channels: readonly number[]): Uint8Array {
  const texels = source.byteLength / size;
  const rgba = new Uint8Array(texels * 4);
  for (let i = 0; i < texels; i++) {
    for (let c = 0; c < 4; c++) rgba[4 * i + c] = channels[c] < 0 ? (c === 3 ? 255 : 0) : source[i * size + channels[c]];
  }
  return rgba;
}

/** KHR_DF_MODEL of a vkFormat: RGBSDA 1, BC1A 128, BC3 130, BC4 131, BC5 132, BC7 134, ETC2 161, ASTC 162. */
function expectedModel(vkFormat: number): number {
  if (vkFormat >= 131 && vkFormat <= 134) return 128;
  if (vkFormat === 137 || vkFormat === 138) return 130;
  if (vkFormat === 139) return 131;
  if (vkFormat === 141) return 132;
  if (vkFormat === 145 || vkFormat === 146) return 134;
  if (vkFormat >= 147 && vkFormat <= 156) return KHR_DF_MODEL_ETC2;
  if (vkFormat === 157 || vkFormat === 158) return KHR_DF_MODEL_ASTC;
  return KHR_DF_MODEL_RGBSDA;
}

/** One sample of a block-compressed format: `bits` bits from `offset`, channel id `channel`. */
function blockSample(channel: number, offset: number, bits: number): KTX2BasicFormatSample {
  return {
    bitOffset: offset,
    bitLength: bits - 1,
    channelType: channel,
    samplePosition: [0, 0, 0, 0],
    sampleLower: 0,
    sampleUpper: 0xffffffff,
  };
}

/**
 * The Data Format Descriptor of each format, after the Khronos Data Format Specification's
 * tables for BC1–BC7 (channel ids: BC1 colour 0; BC3 alpha 15 then colour 0; BC5 red 0, green 1),
 * ETC2 (colour 2; RGBA: alpha 15 then colour 2; EAC red 0, green 1) and ASTC (data 0).
 */
function descriptorFor(format: TextureFormat, srgb: boolean): KTX2DataFormatDescriptorBasicFormat {
  const blocks = format !== 'rgba8';
  const bytes = blocks ? (({ bc1: 8, bc4: 8, etc2: 8, 'eac-r': 8 } as Partial<Record<TextureFormat, number>>)[format] ?? 16) : 4;
  const samples: KTX2BasicFormatSample[] =
    format === 'rgba8'
      ? [KHR_DF_CHANNEL_RGBSDA_RED, KHR_DF_CHANNEL_RGBSDA_GREEN, KHR_DF_CHANNEL_RGBSDA_BLUE, KHR_DF_CHANNEL_RGBSDA_ALPHA].map(
          (channel, i) => ({
            bitOffset: 8 * i,
            bitLength: 7,
            // Alpha is never sRGB-encoded: the spec marks it linear in an sRGB descriptor.
            channelType: channel | (srgb && channel === KHR_DF_CHANNEL_RGBSDA_ALPHA ? KHR_DF_SAMPLE_DATATYPE_LINEAR : 0),
            samplePosition: [0, 0, 0, 0],
            sampleLower: 0,
            sampleUpper: 255,
          }),
        )
      : format === 'bc3'
        ? [blockSample(15, 0, 64), blockSample(0, 64, 64)]
        : format === 'bc5' || format === 'eac-rg'
          ? [blockSample(0, 0, 64), blockSample(1, 64, 64)]
          : format === 'etc2'
            ? [blockSample(2, 0, 64)]
            : format === 'etc2-rgba'
              ? [blockSample(15, 0, 64), blockSample(2, 64, 64)]
              : [blockSample(0, 0, 8 * bytes)];
  return {
    vendorId: KHR_DF_VENDORID_KHRONOS,
    descriptorType: KHR_DF_KHR_DESCRIPTORTYPE_BASICFORMAT,
    versionNumber: KHR_DF_VERSION,
    colorModel: expectedModel(VK_WRITE[format][0]),
    colorPrimaries: KHR_DF_PRIMARIES_BT709,
    transferFunction: srgb ? KHR_DF_TRANSFER_SRGB : KHR_DF_TRANSFER_LINEAR,
    flags: 0,
    texelBlockDimension: blocks ? [3, 3, 0, 0] : [0, 0, 0, 0],
    bytesPlane: [bytes, 0, 0, 0, 0, 0, 0, 0],
    samples,
  };
}

/** Serialises an image as KTX2 (no supercompression, top row first). Throws KTX2Error. */
export function writeKTX2(image: DDSImage): Uint8Array {
  const { format, width, height, levels } = image;
  const sizes = mipChainSizes(width, height);
  if (levels.length < 1 || levels.length > sizes.length) {
    throw new KTX2Error(asIs(`Cannot write ${levels.length} mip levels for a ${width}×${height} texture.`));
  }
  levels.forEach((level, i) => {
    const expected = levelByteLength(format, sizes[i][0], sizes[i][1]);
    if (level.width !== sizes[i][0] || level.height !== sizes[i][1] || level.data.byteLength !== expected) {
      throw new KTX2Error(asIs(`Mip level ${i} should be ${sizes[i][0]}×${sizes[i][1]} in ${expected} bytes.`));
    }
  });
  const srgb = image.srgb && VK_WRITE[format][1] !== VK_WRITE[format][0];
  if (image.srgb && !srgb) throw new KTX2Error(asIs(`${format} has no sRGB variant.`));
  const container = createDefaultContainer();
  container.vkFormat = VK_WRITE[format][srgb ? 1 : 0] as KTX2Container['vkFormat'];
  container.typeSize = 1;
  container.pixelWidth = width;
  container.pixelHeight = height;
  container.pixelDepth = 0;
  container.layerCount = 0;
  container.faceCount = 1;
  container.levelCount = levels.length;
  container.supercompressionScheme = KHR_SUPERCOMPRESSION_NONE;
  container.levels = levels.map((level) => ({ levelData: new Uint8Array(level.data), uncompressedByteLength: level.data.byteLength }));
  container.dataFormatDescriptor = [descriptorFor(format, srgb)];
  container.keyValue = { KTXorientation: image.rowsBottomUp ? 'ru' : 'rd' };
  return write(container);
}
