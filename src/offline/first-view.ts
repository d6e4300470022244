/**
 * What the service worker (src/offline/sw.ts) installs with the page: the code the lesson's
 * address runs, the page's texts and what its opening view draws. Everything else — the other
 * maps and formats, the error pictures, three.js, the cost panel's code — is cached the first
 * time it is used, or all at once when the student asks for the whole lesson offline. The names
 * are the built site's files; vite.config.ts marks them, and a pattern that matches no file
 * fails the build, so a renamed chunk cannot silently leave the first view uncached.
 */
import { builtInMapById, type BuiltInMapId } from '../assets/manifest';

/** The map of the lesson's first step (src/exercise/resume.ts FIRST_STEP), the address's opening view. */
export const FIRST_VIEW_MAP: BuiltInMapId = 'wavy';

/**
 * What that view fetches: its map's colour texture and figures. It reads no normal map and shows
 * no error picture (tests/unit/first-view.test.ts holds this to the step's own plan).
 */
export const OPENING_ASSETS: readonly string[] = [builtInMapById(FIRST_VIEW_MAP).colour, builtInMapById(FIRST_VIEW_MAP).figures];

const escaped = (name: string) => name.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');

/** The first view's files, as paths in the built site (Vite's chunks by their name before the hash). */
export const FIRST_VIEW_FILES: readonly RegExp[] = [
  /^index\.html$/,
  /^manifest\.webmanifest$/,
  /^favicon\.svg$/,
  // The page's entry and its style.
  /^assets\/index-[\w-]+\.(?:js|css)$/,
  // The page's texts, in either language: the Language select switches without the network.
  /^assets\/(?:en|es)-[\w-]+\.js$/,
  // The editor, loaded right after the first frame in every view.
  /^assets\/editor-[\w-]+\.js$/,
  // The service worker's registration and the offline control (src/app/offline.ts).
  /^assets\/offline-[\w-]+\.js$/,
  /^assets\/virtual_pwa-register-[\w-]+\.js$/,
  /^assets\/workbox-window\.prod\.es5-[\w-]+\.js$/,
  ...OPENING_ASSETS.map((name) => new RegExp(`^assets/${escaped(name)}$`)),
];

export function isFirstView(path: string): boolean {
  return FIRST_VIEW_FILES.some((pattern) => pattern.test(path));
}
