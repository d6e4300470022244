/**
 * `npm run phones`: the profile table of the built-in maps (src/workbench/profile-markdown.ts),
 * from their shipped figures (public/assets/<map>-figures.json, made by `npm run assets`), put
 * in docs/benchmarks/phones.md between <!-- phones:start --> and <!-- phones:end -->; `--check`
 * only says whether the file holds it.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { GENERATED_DOCS, withSection } from './lib/doc-section';
import { PHONE_SECTION, phoneSection } from './lib/phone-section';

const root = join(import.meta.dirname, '..');
const file = GENERATED_DOCS.phones;
const text = readFileSync(join(root, file), 'utf8');
const fresh = withSection(text, PHONE_SECTION, phoneSection(root), file);
if (process.argv.includes('--check')) {
  console.log(
    fresh === text
      ? `${file} holds the profile table of the shipped figures.`
      : `${file} differs from the shipped figures: run npm run phones.`,
  );
  process.exit(fresh === text ? 0 : 1);
}
writeFileSync(join(root, file), fresh);
console.log(`${file}: the profile table written between the markers.`);
