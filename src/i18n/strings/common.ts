/** Texts shared by several rooms: the language names and units. */
import type { Section } from '../i18n';

export const common: Section = {
  'language.es': { es: 'Español', en: 'Español' },
  'language.en': { es: 'English', en: 'English' },
  'unit.degrees': { es: '{value}°', en: '{value}°' },
};
