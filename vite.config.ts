import type { Plugin } from 'vite';
import { defineConfig } from 'vitest/config';
// @ts-expect-error: a plain .mjs module shared with the tests
import { CSP_HEADER, CSP_META } from './scripts/csp.mjs';

/** Puts the Content Security Policy into the built page, first thing in <head>. */
function contentSecurityPolicy(): Plugin {
  return {
    name: 'normal-map-lab:csp',
    apply: 'build',
    transformIndexHtml: () => [{ tag: 'meta', attrs: { 'http-equiv': 'Content-Security-Policy', content: CSP_META }, injectTo: 'head-prepend' }],
  };
}

export default defineConfig({
  // Relative base: dist/ works from any sub-path or static file host.
  base: './',
  plugins: [contentSecurityPolicy()],
  // three.js (about 700 kB) is a chunk of its own, loaded only when a sphere or a knot is shown.
  build: { target: 'es2022', sourcemap: true, chunkSizeWarningLimit: 800 },
  preview: { port: 4173, strictPort: true, headers: { 'Content-Security-Policy': CSP_HEADER } },
  server: { port: 5173 },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
    // Encoding whole maps and 10 000-case property tests take seconds on a 2-core machine.
    testTimeout: 60_000,
  },
});
