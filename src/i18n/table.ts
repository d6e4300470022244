/**
 * The page's texts, loaded by need: the first load's in the page's language only (one module per
 * language, made from `first-sections.ts` by the build: `loadLanguage`), and the sections a room
 * needs only later, in both languages, the first time they are needed (`loadTexts`): the cost
 * panel's (when it opens or measures), a check's outcome (with the first check or report) and the
 * file readers' refusals (when a map is brought), the device profiles' (when a device is
 * chosen, the profile table opens or a map is brought), the doctor's (when a map is brought), the distant
 * highlight's (when its section opens). Every section, joined, is `sections.ts`: the one
 * table the tests hold to both languages, which the Worker and Node use whole.
 */
import { addTexts, retell, type Entry, type Language, type Section } from './i18n';

const LANGUAGE_TEXTS: Readonly<Record<Language, () => Promise<{ default: Readonly<Record<string, Partial<Entry>>> }>>> = {
  es: () => import('virtual:page-texts/es'),
  en: () => import('virtual:page-texts/en'),
};

const languages = new Map<Language, Promise<void>>();

/**
 * Adds the first load's texts in `lang` (once). Resolves also when they cannot be fetched: the
 * markup keeps its English and the rest shows keys, which says what is missing, rather than
 * the page stopping.
 */
export function loadLanguage(lang: Language): Promise<void> {
  let load = languages.get(lang);
  if (!load) {
    load = LANGUAGE_TEXTS[lang]().then(
      (module) => addTexts(`first load (${lang})`, module.default),
      (error: unknown) => {
        languages.delete(lang);
        console.warn(`The page's texts in ${lang} could not be loaded: ${error instanceof Error ? error.message : String(error)}`);
      },
    );
    languages.set(lang, load);
  }
  return load;
}

/** The sections loaded when first needed, by name. */
export const LATER_SECTIONS = {
  cost: () => import('./strings/cost').then((m) => m.cost),
  distance: () => import('./strings/distance').then((m) => m.distance),
  doctor: () => import('./strings/doctor').then((m) => m.doctor),
  exerciseResults: () => import('./strings/exercise-results').then((m) => m.exerciseResults),
  files: () => import('./strings/files').then((m) => m.files),
  models: () => import('./strings/models').then((m) => m.models),
  profiles: () => import('./strings/profiles').then((m) => m.profiles),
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
    load = LATER_SECTIONS[name]().then(
      (section) => {
        addTexts(name, section);
        retell();
      },
      (error: unknown) => {
        loading.delete(name); // may be tried again
        console.warn(`The texts of ${name} could not be loaded: ${error instanceof Error ? error.message : String(error)}`);
      },
    );
    loading.set(name, load);
  }
  return load;
}
