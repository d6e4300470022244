/**
 * `npm run mip-figures`: measures every mip chain of src/texture/normals/mip-chains.ts on the
 * built-in maps (scripts/lib/mip-figures.ts), and the chains through each format the workbench
 * makes (scripts/lib/mip-format-figures.ts), and writes bench/results/mip-figures.json,
 * bench/results/mip-format-figures.json and the tables of docs/benchmarks/mip-chains.md between
 * their markers; `--check` only says whether they hold what it measures now.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { GENERATED_DOCS, withSection, writeOrCheck } from './lib/doc-section';
import { MIP_FIGURES_FILE, MIP_SECTION, measureMipFigures, mipFiguresJSON, mipSection } from './lib/mip-figures';
import {
  MIP_FORMAT_FIGURES_FILE,
  MIP_FORMAT_SECTION,
  measureMipFormatFigures,
  mipFormatFiguresJSON,
  mipFormatSection,
} from './lib/mip-format-figures';

const root = join(import.meta.dirname, '..');
const started = performance.now();
const maps = measureMipFigures();
const formats = measureMipFormatFigures();
const seconds = (performance.now() - started) / 1000;

const doc = GENERATED_DOCS.mips;
const docText = readFileSync(join(root, doc), 'utf8');
const fresh: Record<string, string> = {
  [MIP_FIGURES_FILE]: mipFiguresJSON(maps),
  [MIP_FORMAT_FIGURES_FILE]: mipFormatFiguresJSON(formats),
  [doc]: withSection(withSection(docText, MIP_SECTION, mipSection(maps), doc), MIP_FORMAT_SECTION, mipFormatSection(formats), doc),
};
const stale = writeOrCheck(root, fresh, 'npm run mip-figures');
console.log(
  `${maps.length} maps measured in ${seconds.toFixed(1)} s (making their normals and encoding every format included); ${stale.length ? `wrote ${stale.join(', ')}` : 'nothing changed'}.`,
);
