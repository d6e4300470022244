/**
 * A lesson shader as the student reads it: its template (code, with a marker per comment line:
 * src/shader/shader-comments.ts) with the comments in one language, from the table of texts as
 * loaded (the page's first load has its own language's; Node and the tests import every section
 * through src/i18n/sections.ts).
 */
import { has, t, type Language } from '../i18n/i18n';
import { assembleShader } from '../shader/shader-comments';

export function shaderText(template: string, lang: Language): string {
  return assembleShader(template, (key) => (has(key) ? t(key, undefined, lang) : undefined));
}
