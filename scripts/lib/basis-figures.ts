/**
 * Basis Universal on the built-in maps (used by scripts/basis-figures.ts and its test): each map's
 * lossless PNG (public/assets/<map>-normal.png) encoded by basisu as UASTC and as ETC1S with the
 * normal-map options (scripts/lib/basisu.ts), and level 0 of every target three.js's KTX2Loader
 * can transcode it to, as basisu's own transcoder gives it, measured against the map's float
 * normals exactly as the lesson's formats are (x in red, y in alpha, z rebuilt: the `xy-ra`
 * layout; src/texture/normals/normal-error.ts). Bits per texel count the whole file (every
 * level, the supercompression included) over every level's texels.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { builtInNormals } from '../../src/assets/built-in';
import { BUILT_IN_MAPS, type BuiltInMapId } from '../../src/assets/manifest';
import { unpackNormals } from '../../src/texture/normal-codec';
import { compareNormals } from '../../src/texture/normals/normal-error';
import { mipLevelSizes } from '../../src/texture/normals/mip-chains';
import { ASSET_DIR } from '../make-assets';
import { encodeBasis, transcodedLevel0, UNPACKED_TARGETS, type BasisCodec, type UnpackedTarget } from './basisu';

export const BASIS_FIGURES_FILE = 'bench/results/basis-figures.json';
export const BASIS_SECTION = 'basis-figures';
export const BASIS_CODECS: readonly BasisCodec[] = ['uastc', 'etc1s'];

export interface TargetFigures {
  mean: number;
  rms: number;
  max: number;
}

export interface CodecFigures {
  codec: BasisCodec;
  bytes: number;
  bitsPerTexel: number;
  targets: Record<UnpackedTarget, TargetFigures>;
}

export interface MapBasisFigures {
  map: BuiltInMapId;
  title: string;
  codecs: CodecFigures[];
}

export function measureMapBasis(id: BuiltInMapId): MapBasisFigures {
  const map = BUILT_IN_MAPS.find((m) => m.id === id)!;
  const png = new Uint8Array(readFileSync(join(ASSET_DIR, map.normalSource)));
  const source = builtInNormals(map.id, map.width);
  const texels = mipLevelSizes(map.width, map.height).reduce((sum, { width, height }) => sum + width * height, 0);
  const codecs = BASIS_CODECS.map((codec): CodecFigures => {
    const file = encodeBasis(png, codec);
    const levels = transcodedLevel0(file);
    const targets = Object.fromEntries(
      (Object.keys(UNPACKED_TARGETS) as UnpackedTarget[]).map((target) => {
        const { width, height, rgba } = levels[target];
        const { stats } = compareNormals(source, unpackNormals(rgba, width, height, 'xy-ra'));
        return [target, { mean: stats.mean, rms: stats.rms, max: stats.max }];
      }),
    ) as Record<UnpackedTarget, TargetFigures>;
    return { codec, bytes: file.byteLength, bitsPerTexel: (8 * file.byteLength) / texels, targets };
  });
  return { map: map.id, title: map.label.en, codecs };
}

export function measureBasisFigures(): MapBasisFigures[] {
  return BUILT_IN_MAPS.map((map) => measureMapBasis(map.id));
}

const rounded = (value: number) => Math.round(value * 1e6) / 1e6 || 0;

export function basisFiguresJSON(maps: readonly MapBasisFigures[]): string {
  const document = {
    about:
      'Basis Universal (basisu 1.16, -normal_map -separate_rg_to_color_alpha -mipmap, KTX2) on the built-in maps: level 0 transcoded by basisu to each target three.js KTX2Loader can pick, against the float source normals (x in red, y in alpha, z rebuilt). Degrees. Made by npm run basis.',
    maps: maps.map(({ map, codecs }) => ({
      map,
      codecs: codecs.map(({ codec, bytes, bitsPerTexel, targets }) => ({
        codec,
        bytes,
        bitsPerTexel: rounded(bitsPerTexel),
        targets: Object.fromEntries(
          Object.entries(targets).map(([target, f]) => [target, { mean: rounded(f.mean), rms: rounded(f.rms), max: rounded(f.max) }]),
        ),
      })),
    })),
  };
  return `${JSON.stringify(document, null, 1).replace(/\{\n\s+("mean"[^{}]*?)\n\s+\}/g, (_, inner: string) => `{ ${inner.replace(/\n\s+/g, ' ')} }`)}\n`;
}

const TARGET_NAMES: Record<UnpackedTarget, string> = {
  'astc-4x4': 'ASTC 4×4',
  bc7: 'BC7',
  bc3: 'BC3 (DXT5)',
  etc2: 'ETC2 RGBA',
  pvrtc: 'PVRTC1 4 bpp',
};

/** The table of docs/benchmarks/phones.md: per map and codec, its size and each target's mean (max) angle. */
export function basisSection(maps: readonly MapBasisFigures[]): string[] {
  const targets = Object.keys(UNPACKED_TARGETS) as UnpackedTarget[];
  return [
    `| map | codec | file bytes | bits / texel | ${targets.map((t) => `→ ${TARGET_NAMES[t]}: mean ° (max °)`).join(' | ')} |`,
    `|---|---|---:|---:|${targets.map(() => '---:').join('|')}|`,
    ...maps.flatMap(({ title, codecs }) =>
      codecs.map(
        (c) =>
          `| ${title} | ${c.codec === 'uastc' ? 'UASTC (zstd)' : 'ETC1S (BasisLZ)'} | ${c.bytes} | ${c.bitsPerTexel.toFixed(2)} | ${targets
            .map((t) => `${c.targets[t].mean.toFixed(3)} (${c.targets[t].max.toFixed(2)})`)
            .join(' | ')} |`,
      ),
    ),
  ];
}
