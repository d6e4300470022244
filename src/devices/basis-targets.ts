/**
 * Which GPU format three.js's KTX2Loader would transcode a Basis Universal file (UASTC or ETC1S)
 * to on a device of each profile (src/devices/device-profiles.ts has the profiles). Apart from
 * the profiles, so that only the profile table, loaded on demand, carries it.
 */
import { profileExtensions, type CompressionExtension, type DeviceProfile } from './device-profiles';

export type BasisCodec = 'etc1s' | 'uastc';

/** A GPU format KTX2Loader transcodes to (its TranscoderFormat names, shortened). */
export type BasisTarget = 'astc-4x4' | 'bc7' | 'bc1' | 'bc3' | 'etc1' | 'etc2' | 'pvrtc' | 'rgba32';

/**
 * three.js's KTX2Loader (r187, `FORMAT_OPTIONS`) ranks its targets per codec: for UASTC,
 * ASTC 4×4, then BC7, ETC2, ETC1, BC1/BC3, PVRTC; for ETC1S, ETC1/ETC2, then BC7, BC1/BC3,
 * PVRTC — each only where the device has its extension — and RGBA32 when none fits. (`hasAlpha`
 * picks the second format of a pair: BC3 for BC1, ETC2 for ETC1.) PVRTC needs power-of-two sizes.
 */
const BASIS_OPTIONS: ReadonlyArray<{
  needs: CompressionExtension;
  codecs: readonly BasisCodec[];
  targets: readonly [BasisTarget, BasisTarget] | readonly [BasisTarget];
  etc1s: number;
  uastc: number;
}> = [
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
export function ktx2LoaderTarget(
  profile: DeviceProfile,
  codec: BasisCodec,
  options: { hasAlpha?: boolean; width?: number; height?: number } = {},
): BasisTarget {
  return ktx2LoaderTargetOn(profileExtensions(profile), codec, options);
}

/**
 * The same choice for a GL context's own extensions (the page's, once a Basis file is opened).
 * `desktopLinux`: the browser runs on Linux but not Android (KTX2Loader reads navigator.platform
 * and the user agent), where it drops ASTC, ETC1 and ETC2 from a GPU that claims all four
 * families, as emulated.
 */
export function ktx2LoaderTargetOn(
  extensions: readonly string[],
  codec: BasisCodec,
  options: { hasAlpha?: boolean; width?: number; height?: number; desktopLinux?: boolean } = {},
): BasisTarget {
  const { hasAlpha = false, width = 512, height = 512, desktopLinux = false } = options;
  const has = new Set<string>(extensions);
  const emulated: readonly CompressionExtension[] = [
    'WEBGL_compressed_texture_astc',
    'WEBGL_compressed_texture_etc',
    'EXT_texture_compression_bptc',
    'WEBGL_compressed_texture_s3tc',
  ];
  if (desktopLinux && emulated.every((name) => has.has(name))) {
    for (const name of ['WEBGL_compressed_texture_astc', 'WEBGL_compressed_texture_etc', 'WEBGL_compressed_texture_etc1']) has.delete(name);
  }
  if (has.has('WEBKIT_WEBGL_compressed_texture_pvrtc')) has.add('WEBGL_compressed_texture_pvrtc');
  const powerOfTwo = (n: number) => n <= 2 || (n & (n - 1)) === 0;
  const ranked = BASIS_OPTIONS.filter((option) => option.codecs.includes(codec)).sort((a, b) => a[codec] - b[codec]);
  for (const option of ranked) {
    if (!has.has(option.needs)) continue;
    if (hasAlpha && option.targets.length < 2) continue;
    if (option.targets[0] === 'pvrtc' && !(powerOfTwo(width) && powerOfTwo(height))) continue;
    return option.targets[hasAlpha ? 1 : 0] ?? option.targets[0];
  }
  return 'rgba32';
}
