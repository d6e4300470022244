/** The README's profile tables from the shipped figures (used by scripts/phone-table.ts and its test). */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { readFigures } from '../../src/assets/figures';
import { BUILT_IN_MAPS } from '../../src/assets/manifest';
import { profileMarkdown } from '../../src/workbench/profile-markdown';

export const README_MARKERS = ['<!-- phones:start -->', '<!-- phones:end -->'] as const;

export function phoneSection(root: string): string[] {
  const maps = BUILT_IN_MAPS.map((map) => ({
    title: map.label.en,
    figures: readFigures(JSON.parse(readFileSync(join(root, 'public', 'assets', map.figures), 'utf8')), { map: map.id }),
  }));
  return profileMarkdown(maps);
}
