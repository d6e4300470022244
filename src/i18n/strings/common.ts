/** Texts shared by several rooms: the language names and units. */
import type { Section } from '../i18n';

export const common: Section = {
  'language.es': { es: 'Español', en: 'Español' },
  'language.en': { es: 'English', en: 'English' },
  'unit.degrees': { es: '{value}°', en: '{value}°' },
  'unit.kib': { es: '{value} KiB', en: '{value} KiB' },
  'unit.mb': { es: '{value} MB', en: '{value} MB' },
  'unit.ms': { es: '{value} ms', en: '{value} ms' },
  'unit.percent': { es: '{value} %', en: '{value} %' },
  /** Text that is not the page's own (a compiler's log, a browser's error), as it is (src/i18n/phrase.ts). */
  'common.asIs': { es: '{text}', en: '{text}' },
};
