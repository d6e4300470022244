/** The profile tables of docs/benchmarks/phones.md from the shipped figures (used by scripts/phone-table.ts and its test). */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { readFigures } from '../../src/assets/figures';
import { BUILT_IN_MAPS } from '../../src/assets/manifest';
import { profileMarkdown } from '../../src/workbench/profile-markdown';

/** The name of the section's markers, `<!-- phones:start -->` and `<!-- phones:end -->`. */
export const PHONE_SECTION = 'phones';

export function phoneSection(root: string): string[] {
  const maps = BUILT_IN_MAPS.map((map) => ({
    title: map.label.en,
    figures: readFigures(JSON.parse(readFileSync(join(root, 'public', 'assets', map.figures), 'utf8')), { map: map.id }),
  }));
  return profileMarkdown(maps);
}
