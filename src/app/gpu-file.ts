/**
 * An ASTC or BC7 file someone brings (astcenc's .astc, KTX2, a DDS with a DX10 header): the
 * lesson has no CPU decoder for ASTC, nor for BC7 beyond mode 6, so the file is uploaded
 * compressed and decoded by the GPU itself (src/gl/gpu-decode.ts: drawn into an RGBA32F target
 * and read back), and those texels are measured against the map on screen in the Worker, with
 * the same statistics, tilt table and error picture as every other format.
 *
 * Such a file is a variant of a map, not a map of its own: it is measured against the map it was
 * made from, which must be the one on screen (the built-in map's PNG, or a map brought before),
 * so its size must be the map's. Loaded the first time such a file is brought. A Basis Universal
 * KTX2 goes to src/app/basis-file.ts instead, which transcodes it first.
 */
import { PhrasedError, type Phrase } from '../i18n/phrase';
import { decodeTextureOnGPU, toRGBA8TopDown } from '../gl/gpu-decode';
import { uploadDDS } from '../gl/texture';
import type { GpuResources } from '../scene/gpu-resources';
import * as decoders from '../texture/cpu-decoders';
import type { DDSImage } from '../texture/containers/dds';
import type { NormalFormat } from '../texture/normal-formats/registry';
import { readTextureFile } from '../texture/containers/texture-file';
import type { MapSet } from '../workbench/map-set';

/** Whether a texture file is Basis Universal in KTX2 (src/app/basis-file.ts reads those, after this module). */
export { isBasisKTX2 } from '../texture/containers/basis-ktx2';

/** Runs `use` with the renderer's GL objects, or gives null when there is no context. */
export type LendGPU = <T>(use: (gpu: GpuResources) => T) => T | null;

/** The lesson's normal format for a texture file of ASTC or BC7, or null for any other (read the usual way). */
export function gpuOnlyFormat(image: DDSImage): NormalFormat | null {
  return image.format === 'astc' || image.format === 'bc7' ? image.format : null;
}

/**
 * Level 0 as the GPU decodes it, RGBA8 rows top first; throws a phrase when this GPU cannot
 * sample the format or there is no context.
 */
export function decodeOnGPU(lend: LendGPU, image: DDSImage, format: NormalFormat): Uint8Array {
  const decoded = lend((gpu) => {
    const uploaded = uploadDDS(gpu.gl, image, gpu.support, decoders);
    try {
      if (uploaded.path === 'unavailable') return { missing: uploaded.missingExtension ?? '' };
      const floats = decodeTextureOnGPU(gpu.gl, uploaded.texture, image.width, image.height);
      // Read back in the order the texture holds its rows: top first only when it was left so.
      return { rgba: toRGBA8TopDown(floats, image.width, image.height, uploaded.rowsTopDown === true) };
    } finally {
      gpu.gl.deleteTexture(uploaded.texture);
    }
  });
  if (!decoded) throw new PhrasedError({ key: 'file.gpu.noContext' });
  if ('missing' in decoded)
    throw new PhrasedError({
      key: 'file.gpu.unavailable',
      vars: { format: { key: `format.${format}` }, extension: decoded.missing ?? '' },
    });
  return decoded.rgba;
}

/**
 * Whether decoded ASTC texels hold a normal map as astcenc -normal writes it: x in red, green and
 * blue alike, y in alpha. A colour ASTC file (x, y, z in RGB) does not.
 */
export function holdsXYInRGBA(rgba: Uint8Array): boolean {
  let spread = 0;
  for (let i = 0; i < rgba.length; i += 4) spread += Math.abs(rgba[i] - rgba[i + 1]) + Math.abs(rgba[i] - rgba[i + 2]);
  return spread / (rgba.length / 4) < 1; // on average under one level apart
}

/**
 * Reads the file, decodes it on the GPU and measures it as `set`'s variant of its format.
 * Returns what to tell the user, or null when the file is neither ASTC nor BC7. Throws a
 * PhrasedError naming what the file is and why it is not read.
 */
export async function bringGPUFile(
  bytes: Uint8Array,
  name: string,
  set: MapSet,
  lend: LendGPU,
): Promise<{ format: NormalFormat; note: Phrase } | null> {
  const image = readTextureFile(bytes);
  const format = gpuOnlyFormat(image);
  if (!format) return null;
  const label: Phrase = { key: `format.${format}` };
  if (image.srgb) throw new PhrasedError({ key: 'file.gpu.srgb', vars: { format: label } });
  if (image.width !== set.width || image.height !== set.height) {
    throw new PhrasedError({
      key: 'file.gpu.size',
      vars: { format: label, width: image.width, height: image.height, map: set.name, mapWidth: set.width, mapHeight: set.height },
    });
  }
  const rgba = decodeOnGPU(lend, image, format);
  if (format === 'astc' && !holdsXYInRGBA(rgba)) throw new PhrasedError({ key: 'file.gpu.astcColour' });
  await set.addFile(format, bytes, image, rgba);
  return { format, note: { key: 'file.gpu.measured', vars: { name, format: label, map: set.name } } };
}
