// ESLint: typescript-eslint's type-checked rules and an import-cycle rule, run by `npm test`
// with zero warnings allowed. The markup check (scripts/lib/check-markup.ts) stays beside it.
import js from '@eslint/js';
import importX, { createNodeResolver } from 'eslint-plugin-import-x';
import globals from 'globals';
import tseslint from 'typescript-eslint';

/** The rooms of src/ by layer (docs/architecture.md): pure ones first, the app last. */
const PURE = ['i18n', 'shader', 'texture', 'mesh', 'lesson', 'assets', 'model', 'doctor'];
const ABOVE_PURE = ['gl', 'scene', 'ui', 'app', 'workbench', 'measure', 'editor', 'exercise'];
const room = (name) => `./src/${name}`;
/** `target` may import none of `from` (scene/scene.ts, the scene as data, and the two pure modules it is made with, are pure: anyone may read them). */
const zone = (target, from, message) => ({
  target: target.map(room),
  from: from.map(room),
  ...(from.includes('scene') ? { except: ['./scene.ts', './levels.ts', './debug-channels.ts'] } : {}),
  message,
});
const LAYERS = [
  zone(PURE, ABOVE_PURE, 'A pure room (no DOM, no GL) imports only pure rooms.'),
  zone(
    ['gl'],
    ABOVE_PURE.filter((name) => name !== 'gl'),
    'gl/ wraps GL objects and imports only pure rooms.',
  ),
  zone(
    ['scene'],
    ['ui', 'app', 'workbench', 'measure', 'editor', 'exercise'],
    'scene/ turns a scene into GL work: it imports gl/ and pure rooms.',
  ),
  zone(
    ['workbench'],
    ['gl', 'scene', 'ui', 'app', 'measure', 'editor', 'exercise'],
    'workbench/ owns the maps and their Workers: it imports pure rooms.',
  ),
  zone(
    ['editor'],
    ['gl', 'scene', 'ui', 'app', 'workbench', 'measure', 'exercise'],
    'editor/ is the editor and its storage: it imports pure rooms.',
  ),
  zone(
    ['measure', 'exercise'],
    ['ui', 'app', 'editor'],
    'measure/ and exercise/ draw through scene/ and gl/; the page (app/) shows what they find.',
  ),
  zone(['offline'], ABOVE_PURE, 'offline/ (the service worker and its file lists) imports only pure rooms: it runs where no page is.'),
  zone(['ui'], ['app'], 'Only app/ knows app/.'),
];

export default tseslint.config(
  {
    ignores: [
      'dist/',
      'dist-bench/',
      'dev-dist/',
      'node_modules/',
      'test-results/',
      'playwright-report/',
      '.cache/',
      'wasm/',
      'src/vendor/',
    ],
  }, // wasm/: AssemblyScript, checked by its own compiler (npm run wasm); src/vendor/: made by npm run vendor
  js.configs.recommended,
  ...tseslint.configs.recommendedTypeChecked,
  {
    languageOptions: {
      parserOptions: { projectService: { allowDefaultProject: ['*.js', 'scripts/lib/*.mjs'] }, tsconfigRootDir: import.meta.dirname },
      globals: { ...globals.browser, ...globals.node },
    },
    plugins: { 'import-x': importX },
    // TypeScript's own files by their extensionless names, as Vite resolves them.
    settings: {
      'import-x/extensions': ['.ts', '.js', '.mjs'],
      'import-x/parsers': { '@typescript-eslint/parser': ['.ts'] },
      'import-x/resolver-next': [createNodeResolver({ extensions: ['.ts', '.js', '.mjs'] })],
    },
    rules: {
      'import-x/no-cycle': ['error', { ignoreExternal: true }],
      // TypeScript checks names itself (and knows the DOM and Node types); see typescript-eslint's FAQ.
      'no-undef': 'off',
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
    },
  },
  {
    // The layers of docs/architecture.md, as rules: a room imports only the rooms below it.
    files: ['src/**/*.ts'],
    rules: {
      'import-x/no-restricted-paths': ['error', { zones: LAYERS }],
    },
  },
  {
    // Panels take data and callbacks: from the rooms that compute or store, the shapes of their
    // data (type imports) and nothing that runs; app/ hands them the rest.
    files: ['src/ui/**/*.ts'],
    rules: {
      '@typescript-eslint/no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              group: ['../measure/*', '../exercise/*', '../editor/*', '../workbench/*', '../app/*'],
              allowTypeImports: true,
              message: 'A panel in ui/ is given data and callbacks: import only types from this room, and let src/app/ pass the rest.',
            },
          ],
        },
      ],
    },
  },
  {
    // Tests patch prototypes in init scripts (keeping the original method to call it) and use
    // Vitest's and Playwright's asymmetric matchers, typed `any` by those libraries.
    files: ['tests/**/*.ts'],
    rules: {
      '@typescript-eslint/unbound-method': 'off',
      '@typescript-eslint/no-unsafe-assignment': 'off',
    },
  },
  {
    // The plain JavaScript files (this config, and scripts/lib/csp.mjs for Vite's config) have no types to check against.
    files: ['**/*.mjs', '**/*.js'],
    ...tseslint.configs.disableTypeChecked,
  },
);
