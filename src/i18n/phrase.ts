/**
 * Texts said later: a key and its values as data (`Phrase`), turned into words in whatever the
 * page's language is when they are shown. A message the page keeps (a note, a Worker's failure)
 * keeps its phrase, not its words, so it follows a change of language. Importing this module
 * installs the table, so an error's English message is there even where nothing else imported it
 * (the encoder's Worker, Node).
 */
import { language, t, type Entry, type Language } from './i18n';
import './table';

/** A value of a phrase: text or a number as it is, both languages of something (`Entry`), or a phrase of its own. */
export type PhraseValue = string | number | Entry | Phrase;

export interface Phrase {
  readonly key: string;
  readonly vars?: Readonly<Record<string, PhraseValue>>;
}

const isPhrase = (value: PhraseValue): value is Phrase => typeof value === 'object' && 'key' in value;

/** The phrase's words in `lang` (the page's language by default). */
export function say(phrase: Phrase, lang: Language = language()): string {
  if (!phrase.vars) return t(phrase.key, undefined, lang);
  const vars: Record<string, string | number> = {};
  for (const [name, value] of Object.entries(phrase.vars)) {
    vars[name] = typeof value !== 'object' ? value : isPhrase(value) ? say(value, lang) : value[lang];
  }
  return t(phrase.key, vars, lang);
}

/** Text that is not the page's own (a compiler's log, a browser's error) goes into a message as it is. */
export const asIs = (text: string): Phrase => ({ key: 'common.asIs', vars: { text } });

/** An error a student may read: its message is the English text (for logs and tests); the page says its phrase. */
export class PhrasedError extends Error {
  constructor(readonly phrase: Phrase) {
    super(say(phrase, 'en'));
  }
}

/** What an error says, as a phrase: a PhrasedError's own, else its message as it is. */
export function phraseOf(error: unknown): Phrase {
  if (error instanceof PhrasedError) return error.phrase;
  return asIs(error instanceof Error ? error.message : String(error));
}
