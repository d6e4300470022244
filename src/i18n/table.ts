/**
 * The page's texts: the sections the first load needs, added to the table at import, and the
 * ones a room needs only later, each loaded the first time (`loadTexts`): the cost panel's (when
 * it opens or measures), a check's outcome (with the first check or report) and the file
 * readers' refusals (when a map is brought). Every section, joined, is `sections.ts`: the one
 * table the tests hold to both languages, which the Worker and Node use whole.
 */
import { addTexts, retell, type Section } from './i18n';
import { common } from './strings/common';
import { controls } from './strings/controls';
import { exercise } from './strings/exercise';
import { formats } from './strings/formats';
import { lesson } from './strings/lesson';
import { page } from './strings/page';
import { status } from './strings/status';
import { views } from './strings/views';
import { workbench } from './strings/workbench';

/** The sections of the first load. */
export const FIRST_SECTIONS: Readonly<Record<string, Section>> = { common, page, controls, formats, lesson, status, workbench, views, exercise };

for (const [name, section] of Object.entries(FIRST_SECTIONS)) addTexts(name, section);

/** The sections loaded when first needed, by name. */
export const LATER_SECTIONS = {
  cost: () => import('./strings/cost').then((m) => m.cost),
  exerciseResults: () => import('./strings/exercise-results').then((m) => m.exerciseResults),
  files: () => import('./strings/files').then((m) => m.files),
} as const satisfies Record<string, () => Promise<Section>>;

export type LaterSection = keyof typeof LATER_SECTIONS;

const loading = new Map<LaterSection, Promise<void>>();

/**
 * Adds a later section to the table (once) and has every panel say its texts again. Resolves
 * also when the section cannot be fetched (offline before it was ever cached): the page then
 * shows the keys, which says what is missing, rather than stopping.
 */
export function loadTexts(name: LaterSection): Promise<void> {
  let load = loading.get(name);
  if (!load) {
    load = LATER_SECTIONS[name]().then((section) => {
      addTexts(name, section);
      retell();
    }, (error: unknown) => {
      loading.delete(name); // may be tried again
      console.warn(`The texts of ${name} could not be loaded: ${error instanceof Error ? error.message : String(error)}`);
    });
    loading.set(name, load);
  }
  return load;
}
