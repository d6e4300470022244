/**
 * The mip chains through each format: the committed bench/results/mip-format-figures.json and
 * its tables in docs/benchmarks/mip-chains.md list every built-in map, format, chain and level,
 * and hold what `npm run mip-figures` measures now; remeasured here for the uncompressed map and
 * BC5 of one map (the whole file takes half a minute of encoding). And the chain option does
 * what it says: level 0 is the source's encoding whatever the chain, and the levels differ.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { GENERATED_DOCS, sectionOf } from '../../../scripts/lib/doc-section';
import {
  chainsFor,
  MIP_FORMAT_FIGURES_FILE,
  MIP_FORMAT_SECTION,
  MIP_FORMATS,
  measureMapFormats,
  mipFormatFiguresJSON,
  mipFormatSection,
  type MapFormatFigures,
} from '../../../scripts/lib/mip-format-figures';
import { BUILT_IN_MAPS } from '../../../src/assets/manifest';

const root = join(import.meta.dirname, '..', '..', '..');
type Committed = { maps: Array<{ map: string; rows: Array<{ format: string; chain: string; levels: Array<Record<string, number>> }> }> };
const committed = JSON.parse(readFileSync(join(root, MIP_FORMAT_FIGURES_FILE), 'utf8')) as Committed;

describe('the committed figures of the chains through each format', () => {
  it('list every built-in map, every format with its chains, every level', () => {
    expect(committed.maps.map((m) => m.map)).toEqual(BUILT_IN_MAPS.map((m) => m.id));
    for (const { rows } of committed.maps) {
      expect(rows.map((r) => `${r.format}/${r.chain}`)).toEqual(MIP_FORMATS.flatMap((f) => chainsFor(f).map((c) => `${f}/${c}`)));
      for (const row of rows) expect(row.levels.map((l) => l.level)).toEqual([0, 1, 2, 3, 4, 5, 6, 7, 8, 9]);
    }
  });

  const fresh = measureMapFormats('wavy', ['rgba8', 'bc5']);
  it('hold what the encoders and the reference give now (the uncompressed map and BC5 of the wavy map, to 1e-6)', () => {
    const rows = JSON.parse(mipFormatFiguresJSON([fresh])) as Committed;
    const shipped = committed.maps.find((m) => m.map === 'wavy')!.rows.filter((r) => r.format === 'rgba8' || r.format === 'bc5');
    expect(rows.maps[0].rows.map((r) => `${r.format}/${r.chain}`)).toEqual(shipped.map((r) => `${r.format}/${r.chain}`));
    rows.maps[0].rows.forEach((row, i) =>
      row.levels.forEach((level, k) => {
        for (const key of Object.keys(level))
          expect(Math.abs(level[key] - shipped[i].levels[k][key]), `${row.format}/${row.chain} ${k} ${key}`).toBeLessThanOrEqual(1.01e-6);
      }),
    );
  });

  it(`${GENERATED_DOCS.mips} holds their tables`, () => {
    const section = sectionOf(readFileSync(join(root, GENERATED_DOCS.mips), 'utf8'), MIP_FORMAT_SECTION);
    const maps: MapFormatFigures[] = committed.maps.map((m) => ({
      map: m.map as MapFormatFigures['map'],
      title: BUILT_IN_MAPS.find((b) => b.id === m.map)!.label.en,
      rows: m.rows.map((r) => ({
        format: r.format,
        chain: r.chain,
        levels: r.levels.map((l) => ({ ...l, width: 0, height: 0 })),
      })) as MapFormatFigures['rows'],
    }));
    expect(section).toBe(`\n${mipFormatSection(maps).join('\n')}\n`);
  });

  it('the chain option changes the levels, never level 0', () => {
    const byChain = Object.fromEntries(fresh.rows.filter((r) => r.format === 'bc5').map((r) => [r.chain, r.levels]));
    expect(byChain['from-source'][0].meanError).toBe(byChain['averaged-renormalised'][0].meanError);
    expect(byChain['xy-filtered'][0].meanError).toBe(byChain['averaged-renormalised'][0].meanError);
    // Somewhere down the chain the three differ (the figures above: levels 5 to 7 of the wavy map).
    const differs = (a: string, b: string) => byChain[a].some((level, k) => level.meanError !== byChain[b][k].meanError);
    expect(differs('from-source', 'averaged-renormalised')).toBe(true);
    expect(differs('xy-filtered', 'from-source')).toBe(true);
  });
});
