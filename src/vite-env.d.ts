/**
 * Modules the build makes (vite.config.ts, plugin "page-texts"): the first load's texts in one
 * language each, key → text.
 */
declare module 'virtual:page-texts/*' {
  const texts: Readonly<Record<string, Partial<import('./i18n/i18n').Entry>>>;
  export default texts;
}
