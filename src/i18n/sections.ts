/**
 * Every section of the page's texts, joined into the one table, and added to `t()`'s table at
 * import: for the encoder's Worker and Node (tests, scripts), which have no first load to keep
 * small. The page itself imports `table.ts`, which loads the later sections when needed.
 */
import { addTexts, type Entry, type Section } from './i18n';
import { cost } from './strings/cost';
import { distance } from './strings/distance';
import { doctor } from './strings/doctor';
import { exerciseResults } from './strings/exercise-results';
import { files } from './strings/files';
import { models } from './strings/models';
import { profiles } from './strings/profiles';
import { FIRST_SECTIONS } from './first-sections';
import type { LaterSection } from './table';

const LATER: Readonly<Record<LaterSection, Section>> = { cost, distance, doctor, exerciseResults, files, models, profiles };

export const SECTIONS: Readonly<Record<string, Section>> = { ...FIRST_SECTIONS, ...LATER };

function join(sections: Readonly<Record<string, Section>>): Record<string, Entry> {
  const joined: Record<string, Entry> = {};
  for (const [name, section] of Object.entries(sections)) {
    for (const [key, text] of Object.entries(section)) {
      if (key in joined) throw new Error(`The text key "${key}" of section "${name}" is defined twice.`);
      joined[key] = text;
    }
  }
  return joined;
}

export const TABLE: Readonly<Record<string, Entry>> = join(SECTIONS);
for (const [name, section] of Object.entries(SECTIONS)) addTexts(name, section);
