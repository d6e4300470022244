import { defineConfig } from 'vitest/config';

export default defineConfig({
  // Relative base: dist/ works from any sub-path or static file host.
  base: './',
  // three.js (about 700 kB) is a chunk of its own, loaded only when a sphere or a knot is shown.
  build: { target: 'es2022', sourcemap: true, chunkSizeWarningLimit: 800 },
  preview: { port: 4173, strictPort: true },
  server: { port: 5173 },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
    // Encoding whole maps and 10 000-case property tests take seconds on a 2-core machine.
    testTimeout: 60_000,
  },
});
