import { readdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { tsImport } from 'tsx/esm/api';
import type { Plugin } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';
import { defineConfig } from 'vitest/config';
import type { ManifestTransform } from 'workbox-build';
import { CSP_HEADER, CSP_META } from './scripts/lib/csp.mjs';
import type { ManifestFile } from './src/offline/lesson-files';

/** Puts the Content Security Policy into the built page, first thing in <head>. */
function contentSecurityPolicy(): Plugin {
  return {
    name: 'normal-map-lab:csp',
    apply: 'build',
    transformIndexHtml: () => [
      { tag: 'meta', attrs: { 'http-equiv': 'Content-Security-Policy', content: CSP_META }, injectTo: 'head-prepend' },
    ],
  };
}

/**
 * The first load's texts in one language each: `virtual:page-texts/es` and `…/en` hold, for
 * every key of src/i18n/first-sections.ts, that language's text. The page loads the one it
 * speaks (src/i18n/table.ts), so it never carries the other half of the table. The sections
 * stay written side by side in both languages; only what the browser fetches is split.
 */
function pageTexts(): Plugin {
  const prefix = 'virtual:page-texts/';
  const sections = fileURLToPath(new URL('./src/i18n/first-sections.ts', import.meta.url));
  const strings = fileURLToPath(new URL('./src/i18n/strings/', import.meta.url));
  const textSources = () => [
    sections,
    ...readdirSync(strings)
      .filter((name) => name.endsWith('.ts'))
      .map((name) => join(strings, name)),
  ];
  return {
    name: 'normal-map-lab:page-texts',
    resolveId: (id) => (id.startsWith(prefix) ? `\0${id}` : null),
    async load(id) {
      if (!id.startsWith(`\0${prefix}`)) return null;
      const lang = id.slice(prefix.length + 1);
      if (lang !== 'es' && lang !== 'en') throw new Error(`No texts in "${lang}".`);
      // A fresh read each time (tsImport does not cache): the dev server picks up an edited text.
      const { FIRST_SECTIONS } = (await tsImport(
        `${sections}?t=${Date.now()}`,
        import.meta.url,
      )) as typeof import('./src/i18n/first-sections');
      const texts: Record<string, { es?: string; en?: string }> = {};
      for (const section of Object.values(FIRST_SECTIONS)) {
        for (const [key, entry] of Object.entries(section)) texts[key] = { [lang]: entry[lang] };
      }
      // Watch the files the texts come from, one by one: the dev server treats each watched path
      // as an import of this module (an edit reloads the page with the new text), and a folder
      // is no import it can resolve (it answered every page with its error overlay).
      for (const file of textSources()) this.addWatchFile(file);
      return `export default ${JSON.stringify(texts)};`;
    },
  };
}

/**
 * The service worker's list of the built site's files (src/offline/lesson-files.ts,
 * `ManifestFile`): each with its size, and whether it waits until it is used (`later`) or is
 * installed with the page (src/offline/first-view.ts). A first-view pattern that matches no file
 * stops the build.
 */
const lessonFiles: ManifestTransform = async (entries) => {
  const firstView = fileURLToPath(new URL('./src/offline/first-view.ts', import.meta.url));
  const { FIRST_VIEW_FILES, isFirstView } = (await tsImport(firstView, import.meta.url)) as typeof import('./src/offline/first-view');
  const unmatched = FIRST_VIEW_FILES.filter((pattern) => !entries.some((entry) => pattern.test(entry.url)));
  if (unmatched.length > 0) throw new Error(`src/offline/first-view.ts: no built file matches ${unmatched.join(', ')}`);
  const manifest = entries.map(
    (entry) => ({ url: entry.url, revision: entry.revision, bytes: entry.size, later: !isFirstView(entry.url) }) satisfies ManifestFile,
  );
  return { manifest: manifest as unknown as typeof entries, warnings: [] };
};

export default defineConfig({
  // Relative base: dist/ works from any sub-path or static file host.
  base: './',
  plugins: [
    contentSecurityPolicy(),
    pageTexts(),
    // Offline without paying for it up front (classrooms have bad Wi-Fi, phones pay for data): a
    // service worker of the lesson's own (src/offline/sw.ts) installs the first view's files and
    // keeps every other file the first time it is used; the page can ask for the rest at once.
    // Registered from src/app/offline.ts.
    VitePWA({
      strategies: 'injectManifest',
      srcDir: 'src/offline',
      filename: 'sw.ts',
      injectRegister: null,
      registerType: 'prompt',
      manifest: {
        name: 'Normal Map Lab',
        short_name: 'Normal Map Lab',
        description: 'See, edit and measure tangent-space normal mapping on the lesson’s cube.',
        lang: 'en',
        background_color: '#111317',
        theme_color: '#111317',
        display: 'standalone',
        icons: [{ src: 'favicon.svg', sizes: 'any', type: 'image/svg+xml' }],
      },
      injectManifest: {
        // The whole built site, every map in every format and every error picture: "the lesson".
        globPatterns: ['**/*.{html,js,css,svg,wasm,webmanifest}', 'assets/*.{dds,ktx2,json,png}'],
        // The Basis Universal files (about 1 MB) are for a student's own three.js page: this one reads
        // a Basis file only when one is brought from the student's disk (the transcoder, about
        // 0.6 MB, is in the lesson), never fetches these, so the lesson does not carry them.
        globIgnores: ['assets/*-uastc.ktx2', 'assets/*-etc1s.ktx2'],
        // The workbench's Basis Universal encoder (its WebAssembly, 3.3 MB) is part of the lesson: past Workbox's 2 MiB default.
        maximumFileSizeToCacheInBytes: 4 * 1024 * 1024,
        // Only Vite's chunks carry a hash in their names; the maps (public/assets/) are kept by revision.
        dontCacheBustURLsMatching: /^assets\/.+\.(?:js|css)$/,
        manifestTransforms: [lessonFiles],
        rollupFormat: 'iife',
      },
    }),
  ],
  // The encoder's Worker imports the texts' loader too (it then holds every section: i18n/sections.ts).
  worker: { format: 'es', plugins: () => [pageTexts()] },
  // three.js (about 700 kB) is a chunk of its own, loaded only when a sphere or a knot is shown.
  build: { target: 'es2022', sourcemap: true, chunkSizeWarningLimit: 800 },
  preview: { port: 4173, strictPort: true, headers: { 'Content-Security-Policy': CSP_HEADER } },
  server: { port: 5173 },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    // Every section of the page's texts (the page loads some of them later; Node has them all).
    setupFiles: ['tests/unit/setup.ts'],
    environment: 'node',
    // Encoding whole maps and 10 000-case property tests take seconds on a 2-core machine.
    testTimeout: 60_000,
  },
});
