/**
 * The devices a student's page runs on, as the compressed-texture extensions their WebGL2
 * exposes, and what follows for a normal map: which of the lesson's formats each can sample, and
 * which GPU format three.js's KTX2Loader would transcode a Basis Universal file to there.
 *
 * - desktop: S3TC (DXT1/DXT5, with sRGB), RGTC (BC4/BC5), BPTC (BC7), as Windows, macOS and
 *   Linux GPUs expose them. (Chrome and Firefox on Linux also expose ETC2 and ASTC through Mesa,
 *   decoded in software; KTX2Loader ignores them there: see `ktx2LoaderTarget`.)
 * - android: ETC2/EAC (every OpenGL ES 3.0 GPU) and ASTC LDR (nearly every GPU since 2014).
 * - iphone: ASTC (A8 and later) and ETC2/EAC, as Safari exposes them; PVRTC is left out, the
 *   lesson has no use for it.
 * - core: WebGL2 with no compression extension at all; even ETC2, which OpenGL ES 3.0 requires,
 *   is an extension in WebGL2 (WEBGL_compressed_texture_etc).
 */
import type { TextureFormat } from './formats';
import { NORMAL_FORMAT_NAMES, NORMAL_FORMATS, type NormalFormat } from './normal-formats';

export type DeviceProfile = 'desktop' | 'android' | 'iphone' | 'core';
export const DEVICE_PROFILES: readonly DeviceProfile[] = ['desktop', 'android', 'iphone', 'core'];

/** The compressed-texture extensions of WebGL2 the lesson knows, by name. */
export const COMPRESSION_EXTENSIONS = [
  'WEBGL_compressed_texture_s3tc',
  'WEBGL_compressed_texture_s3tc_srgb',
  'EXT_texture_compression_rgtc',
  'EXT_texture_compression_bptc',
  'WEBGL_compressed_texture_etc',
  'WEBGL_compressed_texture_etc1',
  'WEBGL_compressed_texture_astc',
  'WEBGL_compressed_texture_pvrtc',
  'WEBKIT_WEBGL_compressed_texture_pvrtc',
] as const;
export type CompressionExtension = (typeof COMPRESSION_EXTENSIONS)[number];

const PROFILE_EXTENSIONS: Readonly<Record<DeviceProfile, readonly CompressionExtension[]>> = {
  desktop: ['WEBGL_compressed_texture_s3tc', 'WEBGL_compressed_texture_s3tc_srgb', 'EXT_texture_compression_rgtc', 'EXT_texture_compression_bptc'],
  android: ['WEBGL_compressed_texture_etc', 'WEBGL_compressed_texture_etc1', 'WEBGL_compressed_texture_astc'],
  iphone: ['WEBGL_compressed_texture_astc', 'WEBGL_compressed_texture_etc'],
  core: [],
};

export function profileExtensions(profile: DeviceProfile): readonly CompressionExtension[] {
  return PROFILE_EXTENSIONS[profile];
}

/** Whether an extension name is one of the compressed-texture extensions a profile decides on. */
export function isCompressionExtension(name: string): name is CompressionExtension {
  return (COMPRESSION_EXTENSIONS as readonly string[]).includes(name);
}

/** The extension a texture format is sampled through; null for RGBA8, which every WebGL2 has. */
export function extensionOf(format: TextureFormat): CompressionExtension | null {
  switch (format) {
    case 'rgba8':
      return null;
    case 'bc1':
    case 'bc3':
      return 'WEBGL_compressed_texture_s3tc';
    case 'bc4':
    case 'bc5':
      return 'EXT_texture_compression_rgtc';
    case 'bc7':
      return 'EXT_texture_compression_bptc';
    case 'etc2-rgb':
    case 'eac-r11':
    case 'eac-rg11':
      return 'WEBGL_compressed_texture_etc';
    case 'astc-4x4':
      return 'WEBGL_compressed_texture_astc';
  }
}

/** Whether a device of the profile samples the texture format itself (else the lab decodes it on the CPU). */
export function samples(profile: DeviceProfile, format: TextureFormat): boolean {
  const extension = extensionOf(format);
  return extension === null || PROFILE_EXTENSIONS[profile].includes(extension);
}

/** The lesson's normal-map formats a device of the profile samples compressed (RGBA8 always). */
export function normalFormatsOn(profile: DeviceProfile): NormalFormat[] {
  return NORMAL_FORMAT_NAMES.filter((format) => samples(profile, NORMAL_FORMATS[format].texture));
}

export type BasisCodec = 'etc1s' | 'uastc';

/** A GPU format KTX2Loader transcodes to (its TranscoderFormat names, shortened). */
export type BasisTarget = 'astc-4x4' | 'bc7' | 'bc1' | 'bc3' | 'etc1' | 'etc2' | 'pvrtc' | 'rgba32';

/**
 * three.js's KTX2Loader (r187, `FORMAT_OPTIONS`) ranks its targets per codec: for UASTC,
 * ASTC 4×4, then BC7, ETC2, ETC1, BC1/BC3, PVRTC; for ETC1S, ETC1/ETC2, then BC7, BC1/BC3,
 * PVRTC — each only where the device has its extension — and RGBA32 when none fits. (`hasAlpha`
 * picks the second format of a pair: BC3 for BC1, ETC2 for ETC1.) PVRTC needs power-of-two sizes.
 */
const BASIS_OPTIONS: ReadonlyArray<{ needs: CompressionExtension; codecs: readonly BasisCodec[]; targets: readonly [BasisTarget, BasisTarget] | readonly [BasisTarget]; etc1s: number; uastc: number }> = [
  { needs: 'WEBGL_compressed_texture_astc', codecs: ['uastc'], targets: ['astc-4x4', 'astc-4x4'], etc1s: Infinity, uastc: 1 },
  { needs: 'EXT_texture_compression_bptc', codecs: ['etc1s', 'uastc'], targets: ['bc7', 'bc7'], etc1s: 3, uastc: 2 },
  { needs: 'WEBGL_compressed_texture_s3tc', codecs: ['etc1s', 'uastc'], targets: ['bc1', 'bc3'], etc1s: 4, uastc: 5 },
  { needs: 'WEBGL_compressed_texture_etc', codecs: ['etc1s', 'uastc'], targets: ['etc1', 'etc2'], etc1s: 1, uastc: 3 },
  { needs: 'WEBGL_compressed_texture_etc1', codecs: ['etc1s', 'uastc'], targets: ['etc1'], etc1s: 2, uastc: 4 },
  { needs: 'WEBGL_compressed_texture_pvrtc', codecs: ['etc1s', 'uastc'], targets: ['pvrtc', 'pvrtc'], etc1s: 5, uastc: 6 },
];

/**
 * What KTX2Loader would transcode a Basis file to on a device of the profile. On desktop Linux
 * (not Android) KTX2Loader also drops ASTC, ETC1 and ETC2 when a GPU claims all of ASTC, ETC2,
 * BPTC and S3TC, since Mesa decodes them in software; the desktop profile never claims them.
 */
export function ktx2LoaderTarget(profile: DeviceProfile, codec: BasisCodec, options: { hasAlpha?: boolean; width?: number; height?: number } = {}): BasisTarget {
  const { hasAlpha = false, width = 512, height = 512 } = options;
  const powerOfTwo = (n: number) => n <= 2 || (n & (n - 1)) === 0;
  const ranked = BASIS_OPTIONS.filter((option) => option.codecs.includes(codec)).sort((a, b) => a[codec] - b[codec]);
  for (const option of ranked) {
    if (!PROFILE_EXTENSIONS[profile].includes(option.needs)) continue;
    if (hasAlpha && option.targets.length < 2) continue;
    if (option.targets[0] === 'pvrtc' && !(powerOfTwo(width) && powerOfTwo(height))) continue;
    return option.targets[hasAlpha ? 1 : 0] ?? option.targets[0];
  }
  return 'rgba32';
}

/** Whether a text (a link's `dev=`) names a profile. */
export function isDeviceProfile(value: unknown): value is DeviceProfile {
  return (DEVICE_PROFILES as readonly unknown[]).includes(value);
}

/** The compression extensions a device of the profile lacks: what the lab hides to stand in for it (none for this browser). */
export function hiddenExtensions(profile: DeviceProfile | undefined): ReadonlySet<string> {
  return new Set(profile ? COMPRESSION_EXTENSIONS.filter((name) => !PROFILE_EXTENSIONS[profile].includes(name)) : []);
}
