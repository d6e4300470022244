// Vitest's setup: every section of the page's texts in the table (src/i18n/sections.ts).
import '../../src/i18n/sections';
