import { readdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { tsImport } from 'tsx/esm/api';
import type { Plugin } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';
import { defineConfig } from 'vitest/config';
import { CSP_HEADER, CSP_META } from './scripts/lib/csp.mjs';

/** Puts the Content Security Policy into the built page, first thing in <head>. */
function contentSecurityPolicy(): Plugin {
  return {
    name: 'normal-map-lab:csp',
    apply: 'build',
    transformIndexHtml: () => [{ tag: 'meta', attrs: { 'http-equiv': 'Content-Security-Policy', content: CSP_META }, injectTo: 'head-prepend' }],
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
  const textSources = () => [sections, ...readdirSync(strings).filter((name) => name.endsWith('.ts')).map((name) => join(strings, name))];
  return {
    name: 'normal-map-lab:page-texts',
    resolveId: (id) => (id.startsWith(prefix) ? `\0${id}` : null),
    async load(id) {
      if (!id.startsWith(`\0${prefix}`)) return null;
      const lang = id.slice(prefix.length + 1);
      if (lang !== 'es' && lang !== 'en') throw new Error(`No texts in "${lang}".`);
      // A fresh read each time (tsImport does not cache): the dev server picks up an edited text.
      const { FIRST_SECTIONS } = (await tsImport(`${sections}?t=${Date.now()}`, import.meta.url)) as typeof import('./src/i18n/first-sections');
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

export default defineConfig({
  // Relative base: dist/ works from any sub-path or static file host.
  base: './',
  plugins: [
    contentSecurityPolicy(),
    pageTexts(),
    // Offline after the first visit (classrooms have bad Wi-Fi): a Workbox service worker that
    // precaches the whole built site, maps and lazy chunks included. Registered from src/main.ts.
    VitePWA({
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
      workbox: {
        // The site and every map's textures and figures; the error pictures (8.9 MB of per-texel
        // noise) are cached the first time a view shows them instead.
        globPatterns: ['**/*.{html,js,css,svg,wasm,webmanifest}', 'assets/*.{dds,ktx2,json}', 'assets/*-{color,normal}.png'],
        runtimeCaching: [{ urlPattern: /\/assets\/[\w-]+-error\.png$/, handler: 'CacheFirst', options: { cacheName: 'error-pictures' } }],
        // three.js's chunk is about 700 kB; nothing else comes near the limit.
        maximumFileSizeToCacheInBytes: 4 * 1024 * 1024,
        // ?step=…&lang=… and share links are the same page: answer every navigation with it.
        navigateFallback: 'index.html',
        cleanupOutdatedCaches: true,
        // The first visit is controlled at once; a later version waits for the tabs to close.
        clientsClaim: true,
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
