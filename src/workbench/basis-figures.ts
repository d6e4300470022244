/**
 * The Basis Universal figures of the built-in maps (bench/results/basis-figures.json, made by
 * `npm run basis` with basisu itself; scripts/lib/basis-figures.ts says how), for the profile
 * table: a Basis file's error at level 0 once transcoded to a KTX2Loader target. Only the
 * targets a normal map's file (y in alpha) can be given are measured: ASTC 4×4, BC7, BC3, ETC2
 * RGBA and PVRTC; a brought map's Basis figures are not made yet.
 */
import shipped from '../../bench/results/basis-figures.json';
import type { BuiltInMapId } from '../assets/manifest';
import type { BasisCodec, BasisTarget } from '../devices/basis-targets';

export interface BasisFigures {
  mean: number;
  max: number;
  /** The whole file's bits per texel (every level, the supercompression included). */
  fileBitsPerTexel: number;
}

interface Shipped {
  maps: ReadonlyArray<{
    map: string;
    codecs: ReadonlyArray<{ codec: string; bitsPerTexel: number; targets: Readonly<Record<string, { mean: number; max: number }>> }>;
  }>;
}

/** The shipped figure of `map`'s `codec` file transcoded to `target`, or null where none was measured. */
export function basisFiguresOf(map: BuiltInMapId, codec: BasisCodec, target: BasisTarget): BasisFigures | null {
  const entry = (shipped as Shipped).maps.find((m) => m.map === map)?.codecs.find((c) => c.codec === codec);
  const figures = entry?.targets[target];
  return entry && figures ? { mean: figures.mean, max: figures.max, fileBitsPerTexel: entry.bitsPerTexel } : null;
}
