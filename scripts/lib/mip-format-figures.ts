/**
 * The mip chains through each format the workbench makes (used by scripts/mip-figures.ts and its
 * test): per built-in map, format and chain, every level encoded as `encodeNormalMap` makes it
 * (`chain` option, `high` effort), decoded on the CPU to the normals the shader reads, and
 * measured against the exact filtered normal of the source (src/texture/normals/mip-reference.ts):
 * the mean and worst angle per level, and the tilt lost. What a format adds to a chain's own error
 * (scripts/lib/mip-figures.ts) shows level by level.
 *
 * The chains: averaged and renormalised (the lab's), filtered from the source, and for the formats
 * that store x and y only, x and y filtered as channels (the shader's rebuilt z then differs from
 * the filtered one). The length kept is left out: a format's decoded normal is renormalised by
 * the shader, and the lab keeps Toksvig's length in a texture of its own.
 */
import { builtInNormals } from '../../src/assets/built-in';
import { BUILT_IN_MAPS, type BuiltInMapId } from '../../src/assets/manifest';
import { decodeNormalLevel, encodeNormalMap, NORMAL_FORMATS, type NormalFormat } from '../../src/texture/normal-codec';
import type { MipChainId } from '../../src/texture/normals/mip-chains';
import { chainFigures, mipReference, type MipLevelFigures } from '../../src/texture/normals/mip-reference';

/** The committed file, from the repository's root, and its section's markers in docs/benchmarks/mip-chains.md. */
export const MIP_FORMAT_FIGURES_FILE = 'bench/results/mip-format-figures.json';
export const MIP_FORMAT_SECTION = 'mip-format-figures';

/** The formats measured: the uncompressed one, the lesson's two, and the two-channel one that fixes DXT1's blocks. */
export const MIP_FORMATS: readonly NormalFormat[] = ['rgba8', 'bc1', 'bc1-xy', 'bc5'];

/** The chains a format is built with: the three above for x-and-y formats, the first two for the others. */
export function chainsFor(format: NormalFormat): MipChainId[] {
  return NORMAL_FORMATS[format].layout === 'xyz'
    ? ['averaged-renormalised', 'from-source']
    : ['averaged-renormalised', 'from-source', 'xy-filtered'];
}

export interface FormatChainFigures {
  format: NormalFormat;
  chain: MipChainId;
  levels: Array<Pick<MipLevelFigures, 'level' | 'width' | 'height' | 'meanError' | 'maxError' | 'tiltLost'>>;
}

export interface MapFormatFigures {
  map: BuiltInMapId;
  title: string;
  rows: FormatChainFigures[];
}

/** One map's formats and chains, measured now (`only`: a subset of MIP_FORMATS). */
export function measureMapFormats(id: BuiltInMapId, only: readonly NormalFormat[] = MIP_FORMATS): MapFormatFigures {
  const map = BUILT_IN_MAPS.find((m) => m.id === id)!;
  const source = builtInNormals(map.id, map.width);
  const reference = mipReference(source);
  const rows = only.flatMap((format) =>
    chainsFor(format).map((chain) => {
      const image = encodeNormalMap(source, { format, quality: 'high', chain });
      const decoded = image.levels.map((level) => decodeNormalLevel(level.data, level.width, level.height, format));
      const levels = chainFigures(decoded, reference).map(({ level, width, height, meanError, maxError, tiltLost }) => ({
        level,
        width,
        height,
        meanError,
        maxError,
        tiltLost,
      }));
      return { format, chain, levels };
    }),
  );
  return { map: map.id, title: map.label.en, rows };
}

export function measureMipFormatFigures(): MapFormatFigures[] {
  return BUILT_IN_MAPS.map((map) => measureMapFormats(map.id));
}

const rounded = (value: number) => Math.round(value * 1e6) / 1e6 || 0;

/** The committed file's content: the figures rounded to 1e-6, each level's row on one line. */
export function mipFormatFiguresJSON(maps: readonly MapFormatFigures[]): string {
  const document = {
    about:
      'Mip chains of the built-in maps through each format (encodeNormalMap with its chain option, high effort, decoded on the CPU), per level, against the exact box-filtered normal of the source. Degrees. Made by npm run mip-figures.',
    maps: maps.map(({ map, rows }) => ({
      map,
      rows: rows.map(({ format, chain, levels }) => ({
        format,
        chain,
        levels: levels.map((row) => ({
          level: row.level,
          meanError: rounded(row.meanError),
          maxError: rounded(row.maxError),
          tiltLost: rounded(row.tiltLost),
        })),
      })),
    })),
  };
  const text = JSON.stringify(document, null, 1);
  return `${text.replace(/\{\n\s+("level"[^{}]*?)\n\s+\}/g, (_, inner: string) => `{ ${inner.replace(/\n\s+/g, ' ')} }`)}\n`;
}

const CHAIN_NAMES: Record<MipChainId, string> = {
  'averaged-renormalised': 'averaged',
  'averaged-kept-length': 'length kept',
  'from-source': 'from source',
  'xy-filtered': 'x, y filtered',
  'xy-renormalised': 'x, y renormalised',
};

/** The tables of docs/benchmarks/mip-chains.md: per map, mean ° per level, one column per format and chain. */
export function mipFormatSection(maps: readonly MapFormatFigures[]): string[] {
  const lines: string[] = [];
  for (const { title, rows } of maps) {
    lines.push(
      `**${title}**: mean ° per level against the reference direction, each format made with each chain (\`high\`).`,
      '',
      `| level | ${rows.map((r) => `${r.format}, ${CHAIN_NAMES[r.chain]}`).join(' | ')} |`,
      `|---:|${rows.map(() => '---:').join('|')}|`,
    );
    rows[0].levels.forEach((row, k) => lines.push(`| ${row.level} | ${rows.map((r) => r.levels[k].meanError.toFixed(3)).join(' | ')} |`));
    lines.push('');
  }
  return lines.slice(0, -1);
}
