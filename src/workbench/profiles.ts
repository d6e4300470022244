/**
 * The profile table's numbers, pure: for a map, per device profile, the lesson's formats that
 * device samples natively (src/devices/device-profiles.ts), each with its size on the GPU and
 * its error; the one the numbers favour; and what three.js's KTX2Loader would transcode a Basis
 * file to there, and whether that is the same GPU format.
 *
 * The rule the numbers follow (the table's caption says it):
 * - **smallest** (★): among the compressed formats the device samples, those with the fewest
 *   bits per texel; of them, the lowest mean angular error. Null while none of that class is measured.
 * - **best** (◆): the lowest mean angular error among all compressed formats it samples.
 * RGBA8 is listed (every device samples it) but never favoured: it is the reference the errors
 * are measured against. Ties go to the first in NORMAL_FORMAT_NAMES.
 * KTX2Loader's UASTC pick is set against ◆ (UASTC is Basis's high-quality codec), its ETC1S pick
 * against ★ (ETC1S is its small one).
 *
 * The formats come from the data (NORMAL_FORMAT_NAMES through `normalFormatsOn`): a format added
 * there appears here without a change.
 */
import { ktx2LoaderTarget, type BasisCodec, type BasisTarget } from '../devices/basis-targets';
import { DEVICE_PROFILES, normalFormatsOn, type DeviceProfile } from '../devices/device-profiles';
import { levelByteLength, mipChainSizes, type TextureFormat } from '../texture/storage';
import { MADE_ELSEWHERE, NORMAL_FORMAT_NAMES, NORMAL_FORMATS, type NormalFormat } from '../texture/normal-formats/registry';
import type { BuiltInMapId } from '../assets/manifest';
import { basisFiguresOf, type BasisFigures } from './basis-figures';
import type { MapSet } from './map-set';

/** A format's angular error on the map, degrees. */
export interface FormatFigures {
  mean: number;
  max: number;
}

export interface ProfileFormat {
  format: NormalFormat;
  /** Bytes on the GPU with the whole mip chain. */
  gpuBytes: number;
  bitsPerTexel: number;
  /** Null while not measured. */
  figures: FormatFigures | null;
}

export interface BasisPick {
  target: BasisTarget;
  /** The map's Basis file of this codec transcoded to `target`: its error (a built-in map's shipped figures), or null. */
  figures: BasisFigures | null;
  /** The format the pick is set against (★ for ETC1S, ◆ for UASTC), or null while there is none. */
  against: NormalFormat | null;
  /** Whether the pick is the same GPU format as `against`. */
  agrees: boolean;
}

export interface ProfileRow {
  profile: DeviceProfile;
  formats: ProfileFormat[];
  smallest: NormalFormat | null;
  best: NormalFormat | null;
  basis: Record<BasisCodec, BasisPick>;
}

/**
 * The lesson's storage (src/texture/storage.ts) each KTX2Loader target is, where the lesson has it. The keys are
 * three.js's target names, not the lesson's: its `etc1` blocks are ETC2 RGB blocks (our `etc2`); its `etc2` is ETC2
 * RGBA, which the lesson has not, nor PVRTC.
 */
export const TARGET_TEXTURE: Readonly<Record<BasisTarget, TextureFormat | null>> = {
  'astc-4x4': 'astc',
  bc7: 'bc7',
  bc1: 'bc1',
  bc3: 'bc3',
  etc1: 'etc2',
  etc2: null,
  pvrtc: null,
  rgba32: 'rgba8',
};

/** Bytes a format takes on the GPU for a map of this size, every mip level down to 1×1. */
export function gpuBytesOf(format: NormalFormat, width: number, height: number): number {
  const texture = NORMAL_FORMATS[format].texture;
  return mipChainSizes(width, height).reduce((sum, [w, h]) => sum + levelByteLength(texture, w, h), 0);
}

const isCompressed = (format: NormalFormat) => NORMAL_FORMATS[format].texture !== 'rgba8';

/** The lowest mean among `formats` that are measured (the first on a tie), or null. */
function lowestMean(formats: readonly ProfileFormat[]): NormalFormat | null {
  let chosen: ProfileFormat | null = null;
  for (const entry of formats) if (entry.figures && (!chosen || entry.figures.mean < chosen.figures!.mean)) chosen = entry;
  return chosen?.format ?? null;
}

/** What the numbers favour among a device's formats (the rule in this module's comment). */
export function favoured(formats: readonly ProfileFormat[]): { smallest: NormalFormat | null; best: NormalFormat | null } {
  const compressed = formats.filter((entry) => isCompressed(entry.format));
  if (compressed.length === 0) return { smallest: null, best: null };
  const fewest = Math.min(...compressed.map((entry) => entry.bitsPerTexel));
  return { smallest: lowestMean(compressed.filter((entry) => entry.bitsPerTexel === fewest)), best: lowestMean(compressed) };
}

/** Whether a KTX2Loader target is the same GPU format as a lesson's format. */
export function sameGpuFormat(target: BasisTarget, format: NormalFormat | null): boolean {
  return format !== null && TARGET_TEXTURE[target] === NORMAL_FORMATS[format].texture;
}

/**
 * One row per profile for a map of `width` × `height` whose figures `figuresOf` reads (null: not
 * measured), and its Basis files' `basisFiguresOf` (none: not measured). KTX2Loader's pick is
 * for a file with alpha: a Basis normal map keeps y there (basisu -separate_rg_to_color_alpha,
 * as glTF's KHR_texture_basisu files do), so it gets BC3 where DXT1 would do for colour, and
 * ETC2 RGBA where ETC1 would.
 */
export function profileRows(map: {
  width: number;
  height: number;
  figuresOf: (format: NormalFormat) => FormatFigures | null;
  basisFiguresOf?: (codec: BasisCodec, target: BasisTarget) => BasisFigures | null;
}): ProfileRow[] {
  return DEVICE_PROFILES.map((profile) => {
    const formats = normalFormatsOn(profile).map((format): ProfileFormat => ({
      format,
      gpuBytes: gpuBytesOf(format, map.width, map.height),
      bitsPerTexel: NORMAL_FORMATS[format].bitsPerTexel,
      figures: map.figuresOf(format),
    }));
    const { smallest, best } = favoured(formats);
    const pick = (codec: BasisCodec, against: NormalFormat | null): BasisPick => {
      const target = ktx2LoaderTarget(profile, codec, { hasAlpha: true, width: map.width, height: map.height });
      return { target, figures: map.basisFiguresOf?.(codec, target) ?? null, against, agrees: sameGpuFormat(target, against) };
    };
    return { profile, formats, smallest, best, basis: { uastc: pick('uastc', best), etc1s: pick('etc1s', smallest) } };
  });
}

/**
 * A format's error figures at the set's effort, without making anything: its variant's once
 * made, else a built-in map's shipped figures; null otherwise.
 */
export function figuresOf(set: MapSet, format: NormalFormat): FormatFigures | null {
  const variant = set.variant(format);
  if (variant) return variant.stats;
  const shipped = set.shipped?.figures;
  return shipped?.quality === set.quality ? (shipped.variants[format]?.stats ?? null) : null;
}

/** Formats no figure is had for yet, that measuring could bring (those that failed, and those the page does not make, left out). */
export function missingFormats(set: MapSet): NormalFormat[] {
  return NORMAL_FORMAT_NAMES.filter((format) => !figuresOf(set, format) && !set.failure(format) && !MADE_ELSEWHERE.has(format));
}

/** What the profile table shows for a map set, as data: its rows, and what is still to measure. */
export interface ProfileTable {
  rows: ProfileRow[];
  /** Formats without figures that measuring could bring. */
  missing: NormalFormat[];
  /** Whether every one of them is being made already. */
  allPending: boolean;
  /** A built-in map's id (its figures are the shipped ones), or null for a map someone brought. */
  builtIn: BuiltInMapId | null;
  /** The brought map's file name (the user's text). */
  name: string;
  quality: MapSet['quality'];
}

export function profileTableOf(set: MapSet): ProfileTable {
  const missing = missingFormats(set);
  const builtIn = set.shipped ? set.shipped.figures.map : null;
  return {
    rows: profileRows({
      width: set.width,
      height: set.height,
      figuresOf: (format) => figuresOf(set, format),
      basisFiguresOf: builtIn ? (codec, target) => basisFiguresOf(builtIn, codec, target) : undefined,
    }),
    missing,
    allPending: missing.every((format) => set.isPending(format)),
    builtIn,
    name: set.name,
    quality: set.quality,
  };
}
