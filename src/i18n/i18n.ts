/**
 * The page's language: one table of keys, each with its Spanish (the course's language) and its
 * English text. `t(key, vars)` gives the text in the current language, with `{name}` filled in
 * from `vars`. Pure: no DOM (the markup is translated by `ui/translate-dom.ts`).
 *
 * Each room keeps its strings in a section of its own under `i18n/strings/`; `table.ts` joins the
 * sections into the one table and refuses a key defined twice.
 */
export type Language = 'es' | 'en';
export const LANGUAGES: readonly Language[] = ['es', 'en'];

/** One text in both languages. Placeholders are `{name}` and must be the same in both. */
export interface Entry {
  es: string;
  en: string;
}

export type Section = Readonly<Record<string, Entry>>;

export type Vars = Readonly<Record<string, string | number>>;

let current: Language = 'en';
/** What is loaded so far: the page loads its first texts in one language (i18n/table.ts). */
let table: Readonly<Record<string, Partial<Entry>>> = {};
const listeners = new Set<(language: Language) => void>();

/**
 * Adds texts to the table: a section in both languages, or the first load's in one
 * (i18n/table.ts). A key's text in a language may be given once only (the same text again is
 * no change).
 */
export function addTexts(name: string, section: Readonly<Record<string, Partial<Entry>>>): void {
  const next: Record<string, Partial<Entry>> = { ...table };
  for (const [key, text] of Object.entries(section)) {
    const had = next[key];
    for (const lang of LANGUAGES) {
      if (had?.[lang] !== undefined && text[lang] !== undefined && had[lang] !== text[lang])
        throw new Error(`The text key "${key}" of section "${name}" is defined twice.`);
    }
    next[key] = { ...had, ...text };
  }
  table = next;
}

/** Whether the table has the key yet (a section loaded later may bring it). */
export function has(key: string): boolean {
  return key in table;
}

/** Every language listener is told again, as after a change of language: texts have arrived, panels say theirs again. */
export function retell(): void {
  for (const listener of listeners) listener(current);
}

export function language(): Language {
  return current;
}

export function setLanguage(next: Language): void {
  if (next === current) return;
  current = next;
  for (const listener of listeners) listener(next);
}

/** Called after every change of language; returns the unsubscribe. */
export function onLanguage(listener: (language: Language) => void): () => void {
  listeners.add(listener);
  return () => listeners.delete(listener);
}

/** Fills `{name}` from vars; an unknown placeholder stays as written, so a slip shows on screen. */
export function fill(text: string, vars?: Vars): string {
  if (!vars) return text;
  return text.replace(/\{(\w+)\}/g, (whole, name: string) => (name in vars ? String(vars[name]) : whole));
}

/**
 * The text of `key` in the current language (or in `lang`; where only the other language is
 * loaded, as for an error's English message on a Spanish page, that one). An unknown key shows
 * as itself.
 */
export function t(key: string, vars?: Vars, lang: Language = current): string {
  const entry = table[key];
  const text = entry?.[lang] ?? entry?.en ?? entry?.es;
  return text === undefined ? key : fill(text, vars);
}

/** The placeholders a text uses, sorted (for the table's test). */
export function placeholders(text: string): string[] {
  return [...text.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();
}

/** Numbers as the language writes them: 3.25 in English, 3,25 in Spanish. */
export function num(value: number, digits: number, lang: Language = current): string {
  const text = value.toFixed(digits);
  return lang === 'es' ? text.replace('.', ',') : text;
}
