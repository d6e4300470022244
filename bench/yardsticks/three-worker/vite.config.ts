// Builds the Worker yardstick of `npm run bench:startup` into dist-bench/three-worker/, apart from
// the site: the bench serves it beside dist/ so that both fetch the same assets.
import { defineConfig } from 'vite';

export default defineConfig({
  root: import.meta.dirname,
  base: './',
  logLevel: 'warn',
  build: { target: 'es2022', outDir: '../../../dist-bench/three-worker', emptyOutDir: true },
  worker: { format: 'es' },
});
