/**
 * `npm run phones`: the profile table of the built-in maps (src/workbench/profile-markdown.ts),
 * from their shipped figures (public/assets/<map>-figures.json, made by `npm run assets`), put
 * in README.md between <!-- phones:start --> and <!-- phones:end -->; `--check` only says
 * whether the README holds it.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { phoneSection, README_MARKERS } from './lib/phone-section';

const root = join(import.meta.dirname, '..');
const readme = readFileSync(join(root, 'README.md'), 'utf8');
const [start, end] = README_MARKERS;
const a = readme.indexOf(start), b = readme.indexOf(end);
if (a < 0 || b < a) throw new Error(`README.md has no ${start} … ${end} markers.`);
const fresh = `${readme.slice(0, a + start.length)}\n${phoneSection(root).join('\n')}\n${readme.slice(b)}`;
if (process.argv.includes('--check')) {
  console.log(fresh === readme ? 'README.md holds the profile table of the shipped figures.' : 'README.md differs from the shipped figures: run npm run phones.');
  process.exit(fresh === readme ? 0 : 1);
}
writeFileSync(join(root, 'README.md'), fresh);
console.log('README.md: the profile table written between the markers.');
