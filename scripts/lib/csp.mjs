/**
 * The lesson's Content Security Policy: everything from its own origin, no inline script, no
 * eval. The built page carries it in a <meta> tag (so it holds on any static host) and
 * `vite preview` sends it as a header too, with what only a header can say (frame-ancestors).
 *
 * - script-src 'wasm-unsafe-eval': three.js's MikkTSpace port compiles WebAssembly (the
 *   three.js comparison), so does the Basis transcoder (src/vendor/basis_transcoder.js, three.js's
 *   script rewritten to need no eval), and the workbench's Basis encoder (src/vendor/basis_encoder.js,
 *   likewise); it allows WebAssembly compilation and nothing else, not eval.
 * - worker-src 'self': the encoder runs in a module Worker built as its own file; the service
 *   worker is a file of the site too.
 * - style-src 'self': the stylesheet is a file; CodeMirror's styles are constructed stylesheets
 *   (adoptedStyleSheets), which CSP does not govern, and element.style from script is allowed.
 * - img-src 'self' blob: data:: icons and pictures the page draws itself.
 * The dev server (`npm run dev`) goes without it: Vite injects its styles inline there.
 *
 * Plain JavaScript, with its types in csp.d.mts: vite.config.ts imports it, and Vite's native
 * config loader (planned to become its default) needs an import that Node runs as it is.
 */
const DIRECTIVES = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "worker-src 'self'",
  "style-src 'self'",
  "img-src 'self' blob: data:",
  "connect-src 'self'",
  "font-src 'self'",
  "manifest-src 'self'",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
];

/** For the <meta> tag (frame-ancestors is ignored there, so it is left out). */
export const CSP_META = DIRECTIVES.join('; ');

/** For the HTTP header. */
export const CSP_HEADER = [...DIRECTIVES, "frame-ancestors 'none'"].join('; ');
