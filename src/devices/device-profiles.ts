/**
 * The devices a student's page runs on, as the compressed-texture extensions their WebGL2
 * exposes, and what follows for a normal map: which of the lesson's formats each can sample
 * (which GPU format three.js's KTX2Loader would transcode a Basis Universal file to there is
 * `ktx2LoaderTarget` in basis-targets.ts, apart, so that the page's first load does not carry it).
 *
 * - desktop: S3TC (DXT1/DXT5, with sRGB), RGTC (BC4/BC5), BPTC (BC7), as Windows, macOS and
 *   Linux GPUs expose them. (Chrome and Firefox on Linux also expose ETC2 and ASTC through Mesa,
 *   decoded in software; KTX2Loader ignores them there: see basis-targets.ts.)
 * - android: ETC2/EAC (every OpenGL ES 3.0 GPU) and ASTC LDR (nearly every GPU since 2014).
 * - iphone: ASTC (A8 and later) and ETC2/EAC, as Safari exposes them; PVRTC is left out, the
 *   lesson has no use for it.
 * - core: WebGL2 with no compression extension at all; even ETC2, which OpenGL ES 3.0 requires,
 *   is an extension in WebGL2 (WEBGL_compressed_texture_etc).
 */
import { STORAGES, type TextureFormat } from '../texture/storage';
import { NORMAL_FORMAT_NAMES, NORMAL_FORMATS, type NormalFormat } from '../texture/normal-formats/registry';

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
  desktop: [
    'WEBGL_compressed_texture_s3tc',
    'WEBGL_compressed_texture_s3tc_srgb',
    'EXT_texture_compression_rgtc',
    'EXT_texture_compression_bptc',
  ],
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
  return (STORAGES[format].gl?.extensionName as CompressionExtension | undefined) ?? null;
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

/** Whether a text (a link's `dev=`) names a profile. */
export function isDeviceProfile(value: unknown): value is DeviceProfile {
  return (DEVICE_PROFILES as readonly unknown[]).includes(value);
}

/** The compression extensions a device of the profile lacks: what the lab hides to stand in for it (none for this browser). */
export function hiddenExtensions(profile: DeviceProfile | undefined): ReadonlySet<string> {
  return new Set(profile ? COMPRESSION_EXTENSIONS.filter((name) => !PROFILE_EXTENSIONS[profile].includes(name)) : []);
}
