/**
 * The lesson's files for offline use, as the page and its service worker (src/offline/sw.ts)
 * speak of them: every file of the built site, with its size, in two parts. The first view's
 * (src/offline/first-view.ts) are installed with the service worker; the rest ("later") are kept
 * in a cache of their own the first time the page fetches them, under a key that carries the
 * file's revision, so a file a new version of the lesson changed is fetched again and one it
 * kept stays offline.
 */

/** One file of the built site, as the build lists it for the service worker. */
export interface ManifestFile {
  /** Its path in the built site, e.g. `assets/wavy-bc1.dds`. */
  url: string;
  /** A hash of its content, or null where the name carries one (Vite's chunks). */
  revision: string | null;
  bytes: number;
  /** Not installed with the page: cached the first time it is used. */
  later: boolean;
}

/** What the page is told of a file: where it is, its size, the key it is kept under, and whether this device holds it. */
export interface LessonFile {
  url: string;
  bytes: number;
  key: string;
  cached: boolean;
}

/** The page's request to the service worker for every file of the lesson; the answer (`{ files }`) comes on the message's port. */
export interface LessonFilesRequest {
  type: 'lesson-files';
}

/**
 * The header on the page's own fetches of files it keeps itself (the whole lesson, or what it
 * fetched before the service worker controlled it): the service worker lets them through to the
 * network, and the page puts each in the cache once it is whole, with its progress and its Cancel.
 */
export const DOWNLOAD_HEADER = 'X-Normal-Map-Lab-Download';

/** The one cache of the lesson's files, the first view's and the later ones alike. */
export const LESSON_CACHE = 'normal-map-lab-files';

/**
 * The header on the service worker's answer for a file of the lesson that is not on this device
 * while the network is gone: the page says it needs the network once, rather than a bare failure.
 */
export const NOT_OFFLINE_HEADER = 'X-Normal-Map-Lab-Offline';

/** The key a file is kept under: its address and, where its name carries no hash, its revision. */
export function fileKey(file: Pick<ManifestFile, 'url' | 'revision'>, base: string): string {
  const url = new URL(file.url, base);
  if (file.revision) url.searchParams.set('__revision', file.revision);
  return url.href;
}

/** What is not on this device yet: how many files, how many bytes. */
export function stillToFetch(files: readonly LessonFile[]): { files: LessonFile[]; bytes: number } {
  const missing = files.filter((file) => !file.cached);
  return { files: missing, bytes: missing.reduce((sum, file) => sum + file.bytes, 0) };
}
