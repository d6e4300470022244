/**
 * A Basis Universal file someone brings (KTX2, UASTC or ETC1S, a normal map as glTF ships it:
 * x in the colour, y in alpha), loaded with the first such file. It is read as three.js's
 * KTX2Loader reads it: transcoded by three.js's transcoder (src/app/basis-transcoder.ts, the
 * copy that runs under the page's CSP) to the GPU format KTX2Loader would pick on this context
 * (src/devices/basis-targets.ts, from the extensions the context answers with, a device
 * profile's mask included), every level. That image is drawn as it came out (uploaded
 * compressed, or decoded on the CPU where the lab decodes that storage rather than turn it
 * over: ETC2) in ASTC's place, the lesson's one format whose shader reads x in red and y in
 * alpha (`xy-ra`), and named for what it is ("Basis UASTC → BC7"); level 0 is measured against
 * the map on screen, like a brought ASTC or BC7 file (src/app/gpu-file.ts): decoded on the CPU
 * where the lab can (BC3, ETC2 RGBA, RGBA32), else by the GPU (BC7 mode 5, ASTC). A Basis file
 * is a variant of a map, so its size must be the map's.
 */
import { PhrasedError, type Phrase } from '../i18n/phrase';
import { ktx2LoaderTargetOn } from '../devices/basis-targets';
import { basisFileFacts } from '../texture/containers/basis-ktx2';
import { transcodeBasis, type TranscodedBasis } from '../texture/basis-transcode';
import { writeTextureFile } from '../texture/containers/texture-file';
import { canDecodeOnCPU, decodeToRGBA8 } from '../texture/decode';
import type { NormalFormat } from '../texture/normal-formats/registry';
import type { MapSet } from '../workbench/map-set';
import { basisTranscoder } from './basis-transcoder';
import { decodeOnGPU, type LendGPU } from './gpu-file';

/** The format a Basis file is shown and measured in place of: the lesson's one whose shader reads x in red, y in alpha. */
export const BASIS_SIDE: NormalFormat = 'astc';

const TARGET_NAMES: Readonly<Record<TranscodedBasis['target'], string>> = {
  'astc-4x4': 'ASTC 4×4',
  bc7: 'BC7',
  bc1: 'BC1',
  bc3: 'BC3',
  etc1: 'ETC1',
  etc2: 'ETC2 RGBA',
  pvrtc: 'PVRTC1',
  rgba32: 'RGBA32',
};

/** Whether this browser runs on desktop Linux, where KTX2Loader drops formats Mesa emulates. */
function desktopLinux(): boolean {
  return navigator.platform.includes('Linux') && !navigator.userAgent.includes('Android');
}

/**
 * Reads, transcodes, draws and measures a Basis file as `set`'s xy-ra side. Throws a
 * PhrasedError saying why not (not a Basis file the lab reads, the transcoder refuses it, no
 * target, another size); the maps on screen then stay.
 */
export async function bringBasisFile(
  bytes: Uint8Array,
  name: string,
  set: MapSet,
  lend: LendGPU,
): Promise<{ format: NormalFormat; note: Phrase }> {
  const facts = basisFileFacts(bytes);
  if (!facts) throw new PhrasedError({ key: 'file.basis.model', vars: { model: '?' } });
  if (!facts.hasAlpha) throw new PhrasedError({ key: 'file.basis.noAlpha' });
  const label = `Basis ${facts.codec.toUpperCase()}`;
  if (facts.width !== set.width || facts.height !== set.height) {
    throw new PhrasedError({
      key: 'file.gpu.size',
      vars: { format: label, width: facts.width, height: facts.height, map: set.name, mapWidth: set.width, mapHeight: set.height },
    });
  }
  const extensions = lend((gpu) => gpu.gl.getSupportedExtensions() ?? []);
  if (!extensions) throw new PhrasedError({ key: 'file.gpu.noContext' });
  const target = ktx2LoaderTargetOn(extensions, facts.codec, {
    hasAlpha: true,
    width: facts.width,
    height: facts.height,
    desktopLinux: desktopLinux(),
  });
  const transcoded = transcodeBasis(await basisTranscoder(), bytes, target);
  const { image } = transcoded;
  const level = image.levels[0];
  const rgba = canDecodeOnCPU(image.format, level.data)
    ? decodeToRGBA8(image.format, level.width, level.height, level.data)
    : decodeOnGPU(lend, image, BASIS_SIDE);
  const vars = { codec: facts.codec.toUpperCase(), target: TARGET_NAMES[target] };
  // The Worker measures a plain KTX2 of the transcoded blocks (what the GPU got), on the texels just decoded.
  await set.addFile(BASIS_SIDE, writeTextureFile(image), image, rgba, { key: 'file.basis.label', vars });
  return { format: BASIS_SIDE, note: { key: 'file.basis.measured', vars: { ...vars, name, map: set.name } } };
}
